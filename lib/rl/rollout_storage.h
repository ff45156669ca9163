// One rollout's per-step tensors (rsl_rl's RolloutStorage): what each of the horizon's steps
// recorded, stacked time-major into [T, N, ...] and flattened to rows t * N + i for PPO and the
// discriminator, and the advantages by GAE over it.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "rl/ppo.h"

namespace csi::rl {

// What one step of N environments leaves behind.
struct RolloutStep {
  torch::Tensor observations;       // [N, no], normalised as the policy saw them
  torch::Tensor conditions;         // [N, L]: the one-hot label or CALM's latent
  torch::Tensor policy_conditions;  // [N, L]: what policy and value saw (zeros with --blind_policy)
  torch::Tensor actions;            // [N, na]
  torch::Tensor log_probs;          // [N] under the policy that acted
  torch::Tensor values;             // [N]
  torch::Tensor transitions;        // [N, window]: the discriminator's window ending at s_t+1
  torch::Tensor labels;             // [N] long
  torch::Tensor regularizers;       // [N, 4]: the paper's four penalty terms
  torch::Tensor tracking;           // [N]: env::StepResult::tracking
  torch::Tensor dones;              // [N]: 1 where the episode ended (terminated or timed out)
  torch::Tensor bootstrap;          // [N]: gamma V(s_t+1) where it timed out, else 0
};

class RolloutStorage {
 public:
  void Add(RolloutStep step) { steps_.push_back(std::move(step)); }
  int64_t steps() const { return static_cast<int64_t>(steps_.size()); }

  // Flattened [T * N, ...], row t * N + i.
  torch::Tensor Transitions() const;
  torch::Tensor Labels() const;
  torch::Tensor Conditions() const;
  // Stacked [T, N, 4].
  torch::Tensor Regularizers() const;
  // Stacked [T, N].
  torch::Tensor Tracking() const;

  // PPO's samples: `rewards` [T, N] (without the time-out bootstrap, which is added here) and
  // the value of the state after the last step `last_values` [N] give the advantages and
  // returns by GAE (rl/losses.h ComputeGae); everything flattened as above.
  PpoBatch Batch(const torch::Tensor& rewards, const torch::Tensor& last_values, double gamma, double lambda) const;

 private:
  std::vector<torch::Tensor> Column(torch::Tensor RolloutStep::*field) const;  // the field of every step
  torch::Tensor Flat(torch::Tensor RolloutStep::*field) const;
  torch::Tensor Stacked(torch::Tensor RolloutStep::*field) const;
  std::vector<RolloutStep> steps_;
};

}  // namespace csi::rl
