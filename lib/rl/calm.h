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

#include "features/reference.h"
#include "rl/networks.h"

namespace csi::rl {

struct CalmOptions {
  int64_t latent = 64;
  int window = 60;                                  // reference states per encoder input
  std::vector<int64_t> encoder_hidden = {1024, 512};
  std::vector<int64_t> hidden = {256, 256};         // policy, value and discriminator
  double encoder_coefficient = 0.1;                 // weight of the encoder regulariser
  int hold_min = 1, hold_max = 150;                 // steps a latent is held
};

// z / |z|: latents live on the unit sphere.
torch::Tensor NormalizeLatent(const torch::Tensor& z);

struct MotionEncoderImpl : torch::nn::Module {
  MotionEncoderImpl(int64_t window_width, const CalmOptions& options);
  // Normalised windows [B, window * ds] -> unit latents [B, latent].
  torch::Tensor forward(const torch::Tensor& windows);
  Mlp mlp{nullptr};
};
TORCH_MODULE(MotionEncoder);

// Every reference frame's discriminator state, for windows ending at a frame of its clip
// (clamped at the clip's first frame: short clips repeat it).
class ReferenceWindows {
 public:
  ReferenceWindows(const robot::Robot& robot, const features::ReferenceMotions& references, int window);
  // Windows ending at the given frames, each state normalised: [B, window * ds].
  torch::Tensor Windows(const torch::Tensor& end_frames, const RunningNormalizer& states) const;
  // Random end frames of uniformly drawn clips (label < 0) or of clips of `label`, with the
  // clip of each.
  std::pair<torch::Tensor, torch::Tensor> RandomEnds(int64_t count, int label, std::mt19937_64& rng) const;
  // The same clip's end frame `shift` frames earlier (clamped to the clip): an overlapping window.
  torch::Tensor Shifted(const torch::Tensor& end_frames, const torch::Tensor& shifts) const;
  int64_t window_width() const { return static_cast<int64_t>(window_) * states_.size(1); }
  int clip_of(int64_t frame) const { return clip_of_frame_[frame]; }
  int label_of_clip(int clip) const { return clips_[clip].label; }

 private:
  torch::Tensor states_;  // [frames, ds]
  std::vector<features::ReferenceClip> clips_;
  std::vector<int> clip_of_frame_;
  int window_;
};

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
  CalmLatents(const ReferenceWindows& windows, MotionEncoder encoder, const CalmOptions& options, int64_t envs,
              uint64_t seed);
  // A new latent for every environment (the start of a run).
  void RefreshAll(const RunningNormalizer& states);
  // One step on: every hold counts down; environments whose hold ran out or whose episode
  // `ended` draw a new latent.
  void Step(const std::vector<uint8_t>& ended, const RunningNormalizer& states);
  const torch::Tensor& latents() const { return latents_; }
  const std::vector<int>& labels() const { return labels_; }
  Snapshot Save() const;
  void Restore(const Snapshot& snapshot);

 private:
  void Refresh(const std::vector<int64_t>& which, const RunningNormalizer& states);
  const ReferenceWindows& windows_;
  MotionEncoder encoder_;
  CalmOptions options_;
  torch::Tensor latents_;
  std::vector<int> hold_, labels_;
  std::mt19937_64 rng_;
};

// The encoder regulariser: alignment (mean squared distance between the latents of
// overlapping windows of one clip) plus uniformity (log of the mean exp(-2 |z_i - z_j|^2)
// over pairs from different clips; Wang and Isola 2020). Zero pairs from different clips: 0.
torch::Tensor EncoderRegularization(const torch::Tensor& z, const torch::Tensor& z_overlap, const torch::Tensor& clips);

}  // namespace csi::rl
