#include <gtest/gtest.h>

#include <cmath>

#include "rl/losses.h"

namespace csi::rl {
namespace {

// A discriminator whose every weight is zero and whose output bias is b: D = sigmoid(b) for
// every input, so each loss term has a closed form.
policy::Mlp ConstantDiscriminator(int64_t in, double bias) {
  policy::Mlp d(in, std::vector<int64_t>{4}, 1);
  torch::NoGradGuard no_grad;
  for (auto& p : d->parameters()) p.zero_();
  d->named_parameters()["layers.2.bias"].fill_(bias);
  return d;
}

double Sigmoid(double x) { return 1 / (1 + std::exp(-x)); }

TEST(DiscriminatorLoss, TermsMatchHandComputedValues) {
  const double b = 0.7;
  policy::Mlp d = ConstantDiscriminator(6 + 3, b);
  torch::Tensor real = torch::randn({5, 6}), fake = torch::randn({7, 6});
  torch::Tensor labels = torch::one_hot(torch::tensor({0, 1, 2, 0, 1}), 3).to(torch::kFloat);
  torch::Tensor fake_labels = torch::one_hot(torch::tensor({0, 1, 2, 0, 1, 2, 0}), 3).to(torch::kFloat);
  torch::Tensor mismatched = torch::one_hot(torch::tensor({1, 2, 0, 2, 0}), 3).to(torch::kFloat);
  DiscriminatorLoss loss = ComputeDiscriminatorLoss(d, real, labels, fake, fake_labels, mismatched, Method::kCsi,
                                                    DiscriminatorWeights::For(Method::kCsi));
  EXPECT_NEAR(loss.imitation.item<double>(), -std::log(Sigmoid(b)) - std::log(1 - Sigmoid(b)), 1e-5);
  EXPECT_NEAR(loss.condition_aware.item<double>(), -std::log(1 - Sigmoid(b)), 1e-5);
  EXPECT_NEAR(loss.weight_decay.item<double>(), 0.0, 1e-12);  // every weight is zero
  EXPECT_NEAR(loss.gradient_penalty.item<double>(), 0.0, 1e-12);
  // CAMP: (b - 1)^2 + (b + 1)^2 on the raw output.
  DiscriminatorLoss camp = ComputeDiscriminatorLoss(d, real, labels, fake, fake_labels, mismatched, Method::kCamp,
                                                    DiscriminatorWeights::For(Method::kCamp));
  EXPECT_NEAR(camp.imitation.item<double>(), (b - 1) * (b - 1) + (b + 1) * (b + 1), 1e-5);
  EXPECT_NEAR(camp.condition_aware.item<double>(), 0.0, 1e-12) << "CAMP has no condition-aware term";
}

TEST(DiscriminatorLoss, WeightDecayIsTheSumOfSquaredWeights) {
  torch::manual_seed(1);
  policy::Mlp d(9, std::vector<int64_t>{8, 4}, 1);
  torch::Tensor real = torch::randn({4, 6}), labels = torch::one_hot(torch::tensor({0, 1, 2, 0}), 3).to(torch::kFloat);
  DiscriminatorLoss loss = ComputeDiscriminatorLoss(d, real, labels, real, labels, torch::Tensor(), Method::kCsi,
                                                    DiscriminatorWeights::For(Method::kCsi));
  double sum = 0;
  for (const auto& p : d->named_parameters()) {
    if (p.key().find("weight") != std::string::npos) sum += p.value().pow(2).sum().item<double>();
  }
  EXPECT_NEAR(loss.weight_decay.item<double>(), sum, 1e-4 * sum);
  EXPECT_EQ(DiscriminatorWeights::For(Method::kBaselineII).weight_decay, 0.0);
  EXPECT_EQ(DiscriminatorWeights::For(Method::kCamp).weight_decay, 1e-4);  // the shared table (issue 21)
  EXPECT_EQ(DiscriminatorWeights::For(Method::kBaselineI).condition_aware, 0.0);
  EXPECT_GT(DiscriminatorWeights::For(Method::kCsi).condition_aware, 0.0);
}

TEST(DiscriminatorLoss, GradientPenaltyMatchesFiniteDifferencesAndIsDifferentiable) {
  torch::manual_seed(2);
  policy::Mlp d(4 + 2, std::vector<int64_t>{16}, 1);
  torch::Tensor real = torch::randn({3, 4}, torch::kDouble), labels = torch::one_hot(torch::tensor({0, 1, 1}), 2).to(torch::kDouble);
  d->to(torch::kDouble);
  DiscriminatorLoss loss = ComputeDiscriminatorLoss(d, real, labels, real, labels, torch::Tensor(), Method::kBaselineI,
                                                    DiscriminatorWeights::For(Method::kBaselineI));
  // Finite differences of D's logit with respect to each input coordinate.
  double expected = 0;
  const double h = 1e-6;
  for (int64_t i = 0; i < real.size(0); ++i) {
    double norm = 0;
    for (int64_t k = 0; k < real.size(1); ++k) {
      torch::Tensor plus = real.clone(), minus = real.clone();
      plus[i][k] += h;
      minus[i][k] -= h;
      double fp = d->forward(torch::cat({plus[i].unsqueeze(0), labels[i].unsqueeze(0)}, -1)).item<double>();
      double fm = d->forward(torch::cat({minus[i].unsqueeze(0), labels[i].unsqueeze(0)}, -1)).item<double>();
      norm += std::pow((fp - fm) / (2 * h), 2);
    }
    expected += norm / real.size(0);
  }
  EXPECT_GT(loss.gradient_penalty.item<double>(), 1e-6);
  EXPECT_NEAR(loss.gradient_penalty.item<double>(), expected, 1e-6 * (1 + expected));
  // Double backward: the penalty has gradients on the weights.
  loss.gradient_penalty.backward();
  double grad = 0;
  for (const auto& p : d->parameters()) grad += p.grad().defined() ? p.grad().abs().sum().item<double>() : 0.0;
  EXPECT_GT(grad, 0.0);
}

TEST(MismatchedLabels, NeverTheTrueLabelAndUniformOverTheOthers) {
  auto generator = torch::make_generator<torch::CPUGeneratorImpl>(7);
  torch::Tensor labels = torch::randint(0, 4, {20000}, generator, torch::kLong);
  torch::Tensor mismatched = MismatchedLabels(labels, 4, generator).argmax(-1);
  EXPECT_EQ((mismatched == labels).sum().item<int64_t>(), 0);
  for (int64_t l = 0; l < 4; ++l) {
    torch::Tensor given = mismatched.masked_select(labels == 0);
    if (l == 0) continue;
    double fraction = (given == l).sum().item<double>() / given.size(0);
    EXPECT_NEAR(fraction, 1.0 / 3, 0.03);
  }
}

TEST(StyleReward, IsFiniteWhereDApproachesOne) {
  torch::Tensor logits = torch::tensor({-50.0, 0.0, 50.0, 200.0});
  torch::Tensor r = StyleReward(logits, Method::kCsi);
  EXPECT_TRUE(torch::isfinite(r).all().item<bool>());
  EXPECT_NEAR(r[1].item<double>(), std::log(2.0), 1e-6);  // -log(1 - 1/2)
  EXPECT_NEAR(r[3].item<double>(), 200.0, 1e-3);
  torch::Tensor camp = StyleReward(torch::tensor({1.0, -1.0, 4.0}), Method::kCamp);
  EXPECT_NEAR(camp[0].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(camp[1].item<double>(), 0.0, 1e-6);
  EXPECT_NEAR(camp[2].item<double>(), 0.0, 1e-6);  // clamped at 0
}

TEST(Gae, MatchesAHandWorkedExample) {
  // One env, three steps, the episode ends after step 1 (index 1).
  torch::Tensor rewards = torch::tensor({{1.0}, {2.0}, {3.0}});
  torch::Tensor values = torch::tensor({{0.5}, {1.0}, {1.5}});
  torch::Tensor last = torch::tensor({2.0});
  torch::Tensor dones = torch::tensor({{0.0}, {1.0}, {0.0}});
  const double g = 0.9, l = 0.8;
  auto [adv, ret] = ComputeGae(rewards, values, last, dones, g, l);
  double d2 = 3.0 + g * 2.0 - 1.5;  // step 2 bootstraps from the last value
  double a2 = d2;
  double d1 = 2.0 - 1.0;            // done: no bootstrap
  double a1 = d1;
  double d0 = 1.0 + g * 1.0 - 0.5;
  double a0 = d0 + g * l * a1;
  EXPECT_NEAR(adv[2][0].item<double>(), a2, 1e-6);
  EXPECT_NEAR(adv[1][0].item<double>(), a1, 1e-6);
  EXPECT_NEAR(adv[0][0].item<double>(), a0, 1e-6);
  EXPECT_NEAR(ret[0][0].item<double>(), a0 + 0.5, 1e-6);
}

}  // namespace
}  // namespace csi::rl
