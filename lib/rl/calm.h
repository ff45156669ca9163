// CALM's conditioning (Tessler et al. 2023, pre-training stage only), the module that
// `--method calm` swaps in for the label encoder: a motion encoder maps a window of reference
// discriminator states to a latent on the unit sphere; the policy, the value and the
// discriminator see that latent instead of a label; each environment holds a latent for a
// random number of steps, then encodes a new random window. The encoder learns through the
// discriminator loss and a regulariser that keeps overlapping windows of one clip close and
// different clips apart. PPO, replay, the discriminator loss and checkpoints are csi-train's.
#pragma once

#include <random>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "policy/motion_encoder.h"

namespace csi::rl {

// CALM's command while training: every environment holds a latent (an encoded random reference
// window) for a random number of steps in [hold_min, hold_max], and draws a new one then or when
// its episode ends. `labels()` are the skills of the windows' clips (the per-skill log columns).
class CalmLatents {
 public:
  // What a training state keeps of it, to continue exactly.
  struct Snapshot {
    torch::Tensor latents;                 // [N, latent]
    std::vector<int64_t> hold, labels;     // steps left, the clip's skill
    std::string rng;                       // the draw stream (core/random_state.h)
  };
  CalmLatents(const policy::ReferenceWindows& windows, policy::MotionEncoder encoder, const policy::CalmOptions& options, int64_t envs,
              uint64_t seed);
  // A new latent for every environment (the start of a run).
  void RefreshAll(const policy::RunningNormalizer& states);
  // One step on: every hold counts down; environments whose hold ran out or whose episode
  // `ended` draw a new latent.
  void Step(const std::vector<uint8_t>& ended, const policy::RunningNormalizer& states);
  const torch::Tensor& latents() const { return latents_; }
  const std::vector<int>& labels() const { return labels_; }
  Snapshot Save() const;
  void Restore(const Snapshot& snapshot);

 private:
  void Refresh(const std::vector<int64_t>& which, const policy::RunningNormalizer& states);
  const policy::ReferenceWindows& windows_;
  policy::MotionEncoder encoder_;
  policy::CalmOptions options_;
  torch::Tensor latents_;
  std::vector<int> hold_, labels_;
  std::mt19937_64 rng_;
};

// The encoder regulariser: alignment (mean squared distance between the latents of
// overlapping windows of one clip) plus uniformity (log of the mean exp(-2 |z_i - z_j|^2)
// over pairs from different clips; Wang and Isola 2020). Zero pairs from different clips: 0.
torch::Tensor EncoderRegularization(const torch::Tensor& z, const torch::Tensor& z_overlap, const torch::Tensor& clips);

}  // namespace csi::rl
