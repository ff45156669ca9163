// PPO learns a small continuous-control problem: a contextual bandit where the best action is
// the observation itself (reward -(a - x)^2). Broken ratios, advantages or gradients leave the
// reward near its starting value; the threshold is far below what chance reaches.
#include <gtest/gtest.h>

#include "rl/losses.h"
#include "rl/ppo.h"

namespace csi::rl {
namespace {

double Train(bool learn, double desired_kl = 0.0, double* final_rate = nullptr) {
  torch::manual_seed(0);
  auto generator = torch::make_generator<torch::CPUGeneratorImpl>(0);
  ActorCritic model(int64_t{2}, int64_t{1}, int64_t{2}, /*one_hot_conditions=*/false, int64_t{4}, std::vector<int64_t>{32, 32},
                    std::vector<int64_t>{8}, 0.5);
  PpoOptions options;
  options.learning_rate = 3e-3;
  options.minibatch_size = 128;
  options.epochs = 4;
  options.desired_kl = desired_kl;
  PpoLearner ppo(model, options);
  double reward = 0;
  for (int iteration = 0; iteration < 150; ++iteration) {
    torch::Tensor x = torch::rand({512, 2}, generator) * 2 - 1;
    torch::Tensor c = torch::ones({512, 1});
    torch::Tensor action, log_prob, value;
    {
      torch::NoGradGuard no_grad;
      torch::Tensor mean = model->Mean(x, c);
      action = mean + model->policy->log_std.exp() * torch::randn(mean.sizes(), generator);
      log_prob = model->policy->LogProb(mean, action);
      value = model->Value(x, c);
    }
    torch::Tensor r = -(action - x).pow(2).sum(-1);
    // One-step episodes: the return is the reward.
    auto [adv, ret] = ComputeGae(r.unsqueeze(0), value.unsqueeze(0), torch::zeros({512}), torch::ones({1, 512}), 0.95, 0.95);
    if (learn) ppo.Update({x, c, action, log_prob, adv.squeeze(0), ret.squeeze(0)}, generator);
    torch::NoGradGuard no_grad;
    reward = -(model->Mean(x, c) - x).pow(2).sum(-1).mean().item<double>();
  }
  if (final_rate) *final_rate = ppo.learning_rate();
  return reward;
}

TEST(Ppo, LearnsAContextualBandit) {
  double before = Train(false), after = Train(true);
  std::printf("  deterministic reward: untrained %.3f, after 150 PPO iterations %.4f\n", before, after);
  EXPECT_LT(before, -0.3);
  EXPECT_GT(after, -0.02);
}

TEST(Ppo, AdaptiveScheduleStepsTheRateTowardsTheDesiredKl) {
  EXPECT_DOUBLE_EQ(AdaptLearningRate(3e-4, 0.05, 0.01), 2e-4);    // too far: slower
  EXPECT_DOUBLE_EQ(AdaptLearningRate(2e-4, 0.001, 0.01), 3e-4);   // too timid: faster
  EXPECT_DOUBLE_EQ(AdaptLearningRate(2e-4, 0.012, 0.01), 2e-4);   // in the band: kept
  EXPECT_DOUBLE_EQ(AdaptLearningRate(1.2e-5, 1.0, 0.01), 1e-5);   // floor
  EXPECT_DOUBLE_EQ(AdaptLearningRate(9e-3, 0.0, 0.01), 1e-2);     // ceiling
  EXPECT_DOUBLE_EQ(AdaptLearningRate(2e-4, 1.0, 0.0), 2e-4);      // off
}

// With the schedule on, the optimiser's rate moves off its start (3e-3 overshoots the desired
// KL on this bandit, so it falls) and learning still works.
TEST(Ppo, AdaptiveLearningRateChangesTheOptimizersRateAndStillLearns) {
  double rate = 0;
  double after = Train(true, 0.01, &rate);
  std::printf("  adaptive: reward %.4f, final rate %.2e\n", after, rate);
  EXPECT_GT(after, -0.02);
  EXPECT_NE(rate, 3e-3);
  EXPECT_GE(rate, 1e-5);
  EXPECT_LE(rate, 1e-2);
}

}  // namespace
}  // namespace csi::rl
