// RolloutStorage: time-major flattening and GAE with a termination and a bootstrapped time-out,
// against values worked by hand.
#include "rl/rollout_storage.h"

#include <gtest/gtest.h>

namespace csi::rl {
namespace {

// Step t of 2 environments: every per-row field holds 10 t + i so that the order shows.
RolloutStep Step(int t, std::vector<float> values, std::vector<float> dones, std::vector<float> bootstrap) {
  torch::Tensor rows = torch::tensor({10.0f * t, 10.0f * t + 1});
  RolloutStep s;
  s.observations = rows.unsqueeze(1).repeat({1, 3});
  s.conditions = rows.unsqueeze(1).repeat({1, 2});
  s.policy_conditions = torch::zeros({2, 2});
  s.actions = -rows.unsqueeze(1);
  s.log_probs = rows / 100;
  s.values = torch::tensor(values);
  s.transitions = rows.unsqueeze(1).repeat({1, 4});
  s.labels = torch::tensor({int64_t(t), int64_t(t + 1)});
  s.regularizers = rows.unsqueeze(1).repeat({1, 4});
  s.dones = torch::tensor(dones);
  s.bootstrap = torch::tensor(bootstrap);
  return s;
}

TEST(RolloutStorage, FlattensTimeMajor) {
  RolloutStorage storage;
  storage.Add(Step(0, {1, 2}, {0, 0}, {0, 0}));
  storage.Add(Step(1, {3, 4}, {0, 0}, {0, 0}));
  EXPECT_EQ(storage.steps(), 2);
  EXPECT_TRUE(torch::equal(storage.Transitions().select(1, 0), torch::tensor({0.0f, 1.0f, 10.0f, 11.0f})));
  EXPECT_TRUE(torch::equal(storage.Labels(), torch::tensor({int64_t(0), int64_t(1), int64_t(1), int64_t(2)})));
  EXPECT_EQ(storage.Conditions().sizes(), (std::vector<int64_t>{4, 2}));
  EXPECT_EQ(storage.Regularizers().sizes(), (std::vector<int64_t>{2, 2, 4}));
  EXPECT_EQ(storage.Regularizers()[1][0][3].item<float>(), 10.0f);
}

TEST(RolloutStorage, BatchRunsGaeOverTerminationsAndTimeOuts) {
  // gamma 0.9, lambda 0.5. Environment 1 terminates at step 0 (no bootstrap across it);
  // environment 0 times out at step 1, its gamma V(s') = 4.5 added to that reward.
  RolloutStorage storage;
  storage.Add(Step(0, {1, 2}, {0, 1}, {0, 0}));
  storage.Add(Step(1, {3, 4}, {1, 0}, {4.5, 0}));
  torch::Tensor rewards = torch::tensor({{1.0f, 0.0f}, {2.0f, 1.0f}});
  const PpoBatch batch = storage.Batch(rewards, torch::tensor({10.0f, 20.0f}), 0.9, 0.5);
  // t = 1: env 0: 2 + 4.5 - 3 = 3.5; env 1: 1 + 0.9 * 20 - 4 = 15.
  // t = 0: env 0: (1 + 0.9 * 3 - 1) + 0.9 * 0.5 * 3.5 = 4.275; env 1: 0 - 2 = -2.
  EXPECT_TRUE(torch::allclose(batch.advantages, torch::tensor({4.275f, -2.0f, 3.5f, 15.0f})));
  EXPECT_TRUE(torch::allclose(batch.returns, torch::tensor({5.275f, 0.0f, 6.5f, 19.0f})));
  EXPECT_TRUE(torch::equal(batch.observations.select(1, 2), torch::tensor({0.0f, 1.0f, 10.0f, 11.0f})));
  EXPECT_TRUE(torch::equal(batch.actions.squeeze(1), -torch::tensor({0.0f, 1.0f, 10.0f, 11.0f})));
  EXPECT_TRUE(torch::equal(batch.conditions, torch::zeros({4, 2})));  // the policy's, not the discriminator's
  EXPECT_TRUE(torch::allclose(batch.log_probs, torch::tensor({0.0f, 0.01f, 0.1f, 0.11f})));
}

}  // namespace
}  // namespace csi::rl
