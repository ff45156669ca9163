// The discriminator's side of an iteration (what PpoLearner is for the policy): each update
// draws reference windows as real samples and replayed policy windows as fake ones, with
// mismatched labels for L_CA (CSI and the baselines) or, for CALM, the motion encoder's
// latents as the condition and its regulariser, then one Adam step on the discriminator (and
// CALM's encoder, which learns through this loss). Gradients are averaged over ranks.
#pragma once

#include <torch/torch.h>

#include <functional>
#include <vector>

#include "rl/calm.h"
#include "rl/discriminator_windows.h"
#include "rl/distributed.h"
#include "rl/losses.h"
#include "policy/networks.h"
#include "rl/replay.h"

namespace csi::rl {

struct DiscriminatorLearnerOptions {
  Method method = Method::kCsi;
  DiscriminatorWeights weights;
  double learning_rate = 5e-5;
  int updates = 1;          // Adam steps per iteration (csi-train --discriminator_updates)
  int64_t batch = 512;      // real and fake samples per step on this rank
  int64_t labels = 0;       // the skill count (one-hot width)
  int64_t window_width = 0; // K x ds: a replay row's window, before CALM's latent
  policy::CalmOptions calm;         // CALM's window, shifts and encoder coefficient
};

class DiscriminatorLearner {
 public:
  // `encoder` and `windows` are CALM's (nullptr otherwise); `reference` the real windows.
  DiscriminatorLearner(policy::Mlp discriminator, policy::MotionEncoder encoder, const policy::ReferenceWindows* windows,
                       ReferenceTransitions reference, const DiscriminatorLearnerOptions& options,
                       const Distributed& ranks = Distributed::Single());
  // The iteration's updates against the replay's filled rows; `check_total` sees each step's
  // loss before its backward pass (csi-train's numerical health check). Returns the last loss.
  DiscriminatorLoss Update(const Replay& replay, const policy::RunningNormalizer& states, torch::Generator& generator,
                           const std::function<void(const torch::Tensor&)>& check_total);

  torch::optim::Adam& optimizer() { return optimizer_; }
  // The discriminator's parameters, then CALM's encoder's: what the optimiser steps.
  const std::vector<torch::Tensor>& parameters() const { return parameters_; }

 private:
  policy::Mlp discriminator_;
  policy::MotionEncoder encoder_;
  const policy::ReferenceWindows* windows_;
  ReferenceTransitions reference_;
  DiscriminatorLearnerOptions options_;
  const Distributed& ranks_;
  std::vector<torch::Tensor> parameters_;
  torch::optim::Adam optimizer_;
};

}  // namespace csi::rl
