// PPO learns a small continuous-control problem: a contextual bandit where the best action is
// the observation itself (reward -(a - x)^2). Broken ratios, advantages or gradients leave the
// reward near its starting value; the threshold is far below what chance reaches.
#include <gtest/gtest.h>

#include "rl/losses.h"
#include "rl/ppo.h"

namespace csi::rl {
namespace {

double Train(bool learn) {
  torch::manual_seed(0);
  auto generator = torch::make_generator<torch::CPUGeneratorImpl>(0);
  ActorCritic model(int64_t{2}, int64_t{1}, int64_t{2}, /*one_hot_conditions=*/false, int64_t{4}, std::vector<int64_t>{32, 32},
                    std::vector<int64_t>{8}, 0.5);
  PpoOptions options;
  options.learning_rate = 3e-3;
  options.minibatch_size = 128;
  options.epochs = 4;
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
  return reward;
}

TEST(Ppo, LearnsAContextualBandit) {
  double before = Train(false), after = Train(true);
  std::printf("  deterministic reward: untrained %.3f, after 150 PPO iterations %.4f\n", before, after);
  EXPECT_LT(before, -0.3);
  EXPECT_GT(after, -0.02);
}

}  // namespace
}  // namespace csi::rl
