#include "rl/rollout_storage.h"

#include "rl/losses.h"

namespace csi::rl {

std::vector<torch::Tensor> RolloutStorage::Column(torch::Tensor RolloutStep::*field) const {
  std::vector<torch::Tensor> parts;
  parts.reserve(steps_.size());
  for (const RolloutStep& step : steps_) parts.push_back(step.*field);
  return parts;
}

torch::Tensor RolloutStorage::Flat(torch::Tensor RolloutStep::*field) const { return torch::cat(Column(field)); }
torch::Tensor RolloutStorage::Stacked(torch::Tensor RolloutStep::*field) const { return torch::stack(Column(field)); }

torch::Tensor RolloutStorage::Transitions() const { return Flat(&RolloutStep::transitions); }
torch::Tensor RolloutStorage::Labels() const { return Flat(&RolloutStep::labels); }
torch::Tensor RolloutStorage::Conditions() const { return Flat(&RolloutStep::conditions); }
torch::Tensor RolloutStorage::Regularizers() const { return Stacked(&RolloutStep::regularizers); }
torch::Tensor RolloutStorage::Tracking() const { return Stacked(&RolloutStep::tracking); }

PpoBatch RolloutStorage::Batch(const torch::Tensor& rewards, const torch::Tensor& last_values, double gamma,
                               double lambda) const {
  auto [advantages, returns] = ComputeGae(rewards + Stacked(&RolloutStep::bootstrap), Stacked(&RolloutStep::values),
                                          last_values, Stacked(&RolloutStep::dones), gamma, lambda);
  return {Flat(&RolloutStep::observations), Flat(&RolloutStep::policy_conditions),
          Flat(&RolloutStep::actions),      Flat(&RolloutStep::log_probs),
          advantages.flatten(),             returns.flatten()};
}

}  // namespace csi::rl
