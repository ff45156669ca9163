#include "rl/losses.h"

#include "core/error.h"

namespace csi::rl {

Method ParseMethod(const std::string& name) {
  if (name == "csi") return Method::kCsi;
  if (name == "baseline-i") return Method::kBaselineI;
  if (name == "baseline-ii") return Method::kBaselineII;
  if (name == "camp") return Method::kCamp;
  if (name == "calm") return Method::kCalm;
  throw core::UsageError("unknown method '" + name + "'", "use csi, baseline-i, baseline-ii, camp or calm");
}

DiscriminatorWeights DiscriminatorWeights::For(Method method) {
  DiscriminatorWeights w;
  if (method == Method::kBaselineI || method == Method::kCamp || method == Method::kCalm) w.condition_aware = 0.0;
  // CAMP keeps L_WD: the paper gives CAMP "the same hyper-parameter settings as CSI" (its
  // table's weight decay 1e-4), and AMP_for_hardware, which it builds on, decays its
  // discriminator's weights too. Baseline-II is CSI without it by definition.
  if (method == Method::kBaselineII) w.weight_decay = 0.0;
  return w;
}

DiscriminatorLoss ComputeDiscriminatorLoss(policy::Mlp& discriminator, const torch::Tensor& real, const torch::Tensor& real_labels,
                                           const torch::Tensor& fake, const torch::Tensor& fake_labels,
                                           const torch::Tensor& mismatched, Method method,
                                           const DiscriminatorWeights& weights) {
  DiscriminatorLoss loss;
  torch::Tensor real_input = real.detach().clone().requires_grad_(true);
  loss.real_logit = discriminator->forward(torch::cat({real_input, real_labels}, -1)).squeeze(-1);
  loss.fake_logit = discriminator->forward(torch::cat({fake, fake_labels}, -1)).squeeze(-1);
  auto zero = torch::zeros({}, real.options());
  if (method == Method::kCamp) {
    loss.imitation = (loss.real_logit - 1).pow(2).mean() + (loss.fake_logit + 1).pow(2).mean();
  } else {
    // -E log D(real) - E log(1 - D(fake)), with D = sigmoid(logit), in the stable logit form.
    loss.imitation = torch::nn::functional::binary_cross_entropy_with_logits(loss.real_logit, torch::ones_like(loss.real_logit)) +
                     torch::nn::functional::binary_cross_entropy_with_logits(loss.fake_logit, torch::zeros_like(loss.fake_logit));
  }
  loss.condition_aware = zero;
  if (weights.condition_aware > 0 && mismatched.defined() && mismatched.numel() > 0) {
    loss.mismatched_logit = discriminator->forward(torch::cat({real, mismatched}, -1)).squeeze(-1);
    loss.condition_aware = torch::nn::functional::binary_cross_entropy_with_logits(
        loss.mismatched_logit, torch::zeros_like(loss.mismatched_logit));
  }
  loss.weight_decay = zero;
  if (weights.weight_decay > 0) {
    for (const auto& w : discriminator->weights()) loss.weight_decay = loss.weight_decay + w.pow(2).sum();
  }
  // ||grad_x D||^2 on every real sample, with respect to the transition (not the label).
  torch::Tensor gradient = torch::autograd::grad({loss.real_logit.sum()}, {real_input}, {}, /*retain_graph=*/true,
                                                 /*create_graph=*/true)[0];
  loss.gradient_penalty = gradient.pow(2).sum(-1).mean();
  loss.total = weights.imitation * loss.imitation + weights.condition_aware * loss.condition_aware +
               weights.weight_decay * loss.weight_decay + weights.gradient_penalty * loss.gradient_penalty;
  return loss;
}

torch::Tensor MismatchedLabels(const torch::Tensor& labels, int64_t num_labels, torch::Generator& generator) {
  if (num_labels < 2) return torch::Tensor();
  // An offset in [1, L-1] added modulo L never lands on the true label, and is uniform over the rest.
  torch::Tensor offset = torch::randint(1, num_labels, labels.sizes(), generator, torch::kLong);
  torch::Tensor other = (labels.to(torch::kLong) + offset).remainder(num_labels);
  return policy::LabelConditions(other, num_labels);
}

torch::Tensor StyleReward(const torch::Tensor& output, Method method) {
  if (method == Method::kCamp) return torch::clamp_min(1 - 0.25 * (output - 1).pow(2), 0.0);
  return torch::nn::functional::softplus(output);
}

std::pair<torch::Tensor, torch::Tensor> ComputeGae(const torch::Tensor& rewards, const torch::Tensor& values,
                                                   const torch::Tensor& last_values, const torch::Tensor& dones,
                                                   double gamma, double lambda) {
  const int64_t steps = rewards.size(0);
  torch::Tensor advantages = torch::zeros_like(rewards);
  torch::Tensor running = torch::zeros_like(last_values);
  for (int64_t t = steps - 1; t >= 0; --t) {
    torch::Tensor next_value = t == steps - 1 ? last_values : values[t + 1];
    torch::Tensor not_done = 1.0 - dones[t];
    torch::Tensor delta = rewards[t] + gamma * next_value * not_done - values[t];
    running = delta + gamma * lambda * not_done * running;
    advantages[t] = running;
  }
  return {advantages, advantages + values};
}

}  // namespace csi::rl
