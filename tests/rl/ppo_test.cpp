// PPO learns a small continuous-control problem: a contextual bandit where the best action is
// the observation itself (reward -(a - x)^2). Broken ratios, advantages or gradients leave the
// reward near its starting value; the threshold is far below what chance reaches.
#include <gtest/gtest.h>

#include <cmath>

#include "rl/losses.h"
#include "rl/ppo.h"

namespace csi::rl {
namespace {

struct TrainResult {
  double reward = 0, rate = 0, action_std = 0;
};

TrainResult Train(bool learn, double desired_kl = 0.0, double entropy_coefficient = 0.0, double std_fixed = 0.0,
                  double std_floor = 0.0) {
  torch::manual_seed(0);
  auto generator = torch::make_generator<torch::CPUGeneratorImpl>(0);
  policy::ActorCritic model(int64_t{2}, int64_t{1}, int64_t{2}, /*one_hot_conditions=*/false, int64_t{4}, std::vector<int64_t>{32, 32},
                    std::vector<int64_t>{8}, 0.5);
  PpoOptions options;
  options.learning_rate = 3e-3;
  options.minibatch_size = 128;
  options.epochs = 4;
  options.desired_kl = desired_kl;
  options.entropy_coefficient = entropy_coefficient;
  options.action_std_fixed = std_fixed;
  options.action_std_floor = std_floor;
  PpoLearner ppo(model, options);
  TrainResult result;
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
    result.reward = -(model->Mean(x, c) - x).pow(2).sum(-1).mean().item<double>();
  }
  result.rate = ppo.learning_rate();
  result.action_std = model->policy->log_std.detach().exp().mean().item<double>();
  return result;
}

TEST(Ppo, LearnsAContextualBandit) {
  double before = Train(false).reward, after = Train(true).reward;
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
TEST(Ppo, ApproxKlStaysFiniteWhenTheRatioUnderflows) {
  // (r - 1) - log r by hand: r = e^0.5 -> 0.14872, r = e^-0.5 -> 0.10653; mean 0.12763.
  EXPECT_NEAR(ApproxKl(torch::tensor({0.5f, -0.5f})), 0.5 * (std::exp(0.5) - 1.5 + std::exp(-0.5) - 0.5), 1e-6);
  EXPECT_NEAR(ApproxKl(torch::zeros({4})), 0.0, 1e-12);
  // exp(-200) is 0 in float: through the ratio this was inf, through the log-ratio it is 199.
  const double kl = ApproxKl(torch::tensor({-200.0f}));
  EXPECT_TRUE(std::isfinite(kl));
  EXPECT_NEAR(kl, 199.0, 1e-3);
}

TEST(Ppo, AdaptiveLearningRateChangesTheOptimizersRateAndStillLearns) {
  const TrainResult r = Train(true, 0.01);
  std::printf("  adaptive: reward %.4f, final rate %.2e\n", r.reward, r.rate);
  EXPECT_GT(r.reward, -0.02);
  EXPECT_NE(r.rate, 3e-3);
  EXPECT_GE(r.rate, 1e-5);
  EXPECT_LE(r.rate, 1e-2);
}

// On the bandit a narrower action distribution is always better, so without a bonus the noise
// shrinks from its start (0.5); the entropy bonus holds it up while the mean still learns (0.5:
// on this one-step problem the advantages pull the std down hard; the humanoid check needs 0.01).
TEST(Ppo, EntropyBonusKeepsTheActionNoiseUp) {
  const TrainResult plain = Train(true), bonus = Train(true, 0.0, 0.5);
  std::printf("  action std after 150 iterations: no bonus %.3f, bonus 0.5 %.3f\n", plain.action_std,
              bonus.action_std);
  EXPECT_LT(plain.action_std, 0.5);
  EXPECT_GT(bonus.action_std, 1.5 * plain.action_std);
  EXPECT_GT(bonus.reward, -0.05);
}

// ASE and CALM hold the action noise fixed; a floor keeps it from collapsing below a value while
// it stays learned above it. On the bandit the noise shrinks below 0.5 unconstrained (above).
TEST(Ppo, ActionStdFixedOrFlooredHoldsWhileTheMeanLearns) {
  const TrainResult fixed = Train(true, 0.0, 0.0, 0.2), floored = Train(true, 0.0, 0.0, 0.0, 0.4);
  std::printf("  action std after 150 iterations: fixed 0.2 -> %.4f, floor 0.4 -> %.4f\n", fixed.action_std,
              floored.action_std);
  EXPECT_NEAR(fixed.action_std, 0.2, 1e-6);
  EXPECT_GE(floored.action_std, 0.4 - 1e-6);
  EXPECT_LT(floored.action_std, 0.5);  // it did move down to the floor: still learned above it
  EXPECT_GT(fixed.reward, -0.02);
  EXPECT_GT(floored.reward, -0.05);
  torch::Tensor log_std = torch::full({3}, std::log(0.1));
  PpoOptions none;
  ConstrainActionStd(none, log_std);  // both 0: untouched
  EXPECT_NEAR(log_std.exp().mean().item<double>(), 0.1, 1e-6);
}

// The one skill input of csi-train, csi-rollout and csi-command: one-hot rows whatever the labels'
// integer type, and zeros of the same shape for a blind policy.
TEST(Conditions, LabelsOneHotAndABlindPolicySeesZeros) {
  const torch::Tensor c = policy::LabelConditions(torch::tensor({2, 0}, torch::kInt), 3);
  ASSERT_EQ(c.sizes(), (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(c.scalar_type(), torch::kFloat);
  EXPECT_TRUE(torch::equal(c, torch::tensor({{0.f, 0.f, 1.f}, {1.f, 0.f, 0.f}})));
  EXPECT_TRUE(torch::equal(policy::PolicyInput(c, false), c));
  EXPECT_TRUE(torch::equal(policy::PolicyInput(c, true), torch::zeros({2, 3})));
}

}  // namespace
}  // namespace csi::rl
