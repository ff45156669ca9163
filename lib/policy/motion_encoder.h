// CALM's motion encoder (Tessler et al. 2023): a window of reference discriminator states ->
// a latent on the unit sphere, the skill input of a `--method calm` policy. What a rollout needs
// to command a skill lives here (a latent of a random window of that skill's clips); the hold
// times of training and the encoder's regulariser are rl/calm.h's.
#pragma once

#include <random>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "features/reference.h"
#include "policy/networks.h"

namespace csi::policy {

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

// CALM's command: the latents of `count` random reference windows, each ending at a random frame
// of a uniformly drawn clip of skill `label` (< 0: of any clip), and the clip of each. Training
// (rl::CalmLatents) and rollouts (a latent per commanded skill) draw them here.
struct EncodedWindows {
  torch::Tensor latents;  // [count, latent]
  torch::Tensor clips;    // [count], long
};
EncodedWindows EncodeRandomWindows(const ReferenceWindows& windows, MotionEncoder encoder,
                                   const RunningNormalizer& states, int64_t count, int label, std::mt19937_64& rng);

}  // namespace csi::policy
