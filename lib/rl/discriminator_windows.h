// What the discriminator sees: windows of K consecutive discriminator states, s_(t-K+2) ..
// s_(t+1). K = 2 is the paper's transition (s_t, s_t+1). One transition (20 ms at 50 Hz) cannot
// show a gait's amplitude or cadence: a biped's 4 Hz shuffle at the walk's speed scored the
// highest D of all skills (docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md, "The gait"). ASE and CALM show their
// discriminators 10 states; `csi-train --discriminator_states K` does the same here.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "features/reference.h"
#include "policy/networks.h"

namespace csi::rl {

// Every window of `states` consecutive frames inside one clip, with its clip's label and the
// frame of its s_t (the next-to-last state, where CALM's latent window ends minus one).
struct ReferenceTransitions {
  torch::Tensor windows;  // [M, states * ds]
  torch::Tensor labels;   // [M] long
  torch::Tensor frames;   // [M] long, into features::ReferenceMotions::frames
};
// UsageError naming the skill when one has no clip of `states` frames (its discriminator would
// see no real sample); clips shorter than `states` frames give no window.
ReferenceTransitions BuildReferenceTransitions(const robot::Robot& robot, const features::ReferenceMotions& refs, int states);

// The last two states of windows [B, K * ds]: the transition (s_t, s_t+1) the skill-velocity
// reward and the state normaliser read.
torch::Tensor LastTransition(const torch::Tensor& windows, int64_t state_size);

// Each state of windows [B, K * ds] normalised by `states` (the discriminator's input).
torch::Tensor NormalizeWindows(const torch::Tensor& windows, const policy::RunningNormalizer& states);

// Each environment's last K - 1 states, which turn a step's (s_t, s_t+1) into a window of K. An
// episode's window starts as its first state repeated, or, Seed, from the reference clip it
// starts in (ASE's way); either exists only for the first K - 2 steps of an episode.

// The K - 1 reference states ending in frame `frame` of its clip [(K - 1) * ds], the clip's
// first frame repeated where the window reaches before it: what an episode starting at `frame`
// would have seen had it been playing the clip (csi-train --discriminator_history reference).
class ReferenceHistory {
 public:
  ReferenceHistory(const robot::Robot& robot, const features::ReferenceMotions& refs, int states);
  torch::Tensor Before(int frame) const;

 private:
  int states_;
  torch::Tensor frame_states_;  // [F, ds]
  std::vector<int> clip_start_;  // of each frame
};
class StateHistory {
 public:
  StateHistory(int64_t envs, int64_t state_size, int states);
  // The windows [n, K * ds] ending in (state, next_state), then the histories shifted by one;
  // an environment whose episode `ended` in this step starts its next window afresh.
  torch::Tensor Step(const torch::Tensor& state, const torch::Tensor& next_state, const std::vector<uint8_t>& ended);
  int states() const { return states_; }
  // Starts environment i's next window from `states` [(K - 1) * ds] instead of its first state
  // repeated (ASE's reference-filled history at a reference start); the newest of them is
  // replaced by the environment's own s_t at its next Step, as every window's is.
  void Seed(int64_t i, const torch::Tensor& states);
  // Environment i's episode ended after the last Step after all: its next window starts afresh.
  void Restart(int64_t i) { fresh_[i] = 1; }
  // For an exact resume: the histories [n, (K - 1) * ds] and the fresh flags [n] (uint8).
  torch::Tensor history() const { return history_; }
  torch::Tensor fresh() const;
  // FormatError-free: the caller checks the shapes (TrainState's mismatch).
  void Restore(const torch::Tensor& history, const torch::Tensor& fresh);

 private:
  int64_t ds_;
  int states_;
  torch::Tensor history_;   // [n, (K - 1) * ds]
  std::vector<uint8_t> fresh_;
};

}  // namespace csi::rl
