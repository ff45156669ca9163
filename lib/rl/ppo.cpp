#include "rl/ppo.h"

#include <cmath>
#include <limits>

namespace csi::rl {

PpoLearner::PpoLearner(policy::ActorCritic model, const PpoOptions& options, const Distributed& ranks)
    : model_(std::move(model)), options_(options),
      optimizer_(model_->parameters(), torch::optim::AdamOptions(options.learning_rate)), ranks_(ranks) {
  ConstrainActionStd(options_, model_->policy->log_std);
}

void ConstrainActionStd(const PpoOptions& options, torch::Tensor& log_std) {
  torch::NoGradGuard no_grad;
  if (options.action_std_fixed > 0) {
    log_std.fill_(std::log(options.action_std_fixed));
  } else if (options.action_std_floor > 0) {
    log_std.clamp_min_(std::log(options.action_std_floor));
  }
}

double AdaptLearningRate(double learning_rate, double kl, double desired_kl) {
  if (!(desired_kl > 0)) return learning_rate;
  if (kl > 2.0 * desired_kl) return std::max(1e-5, learning_rate / 1.5);
  if (kl < 0.5 * desired_kl) return std::min(1e-2, learning_rate * 1.5);
  return learning_rate;
}

double ApproxKl(const torch::Tensor& log_ratio) {
  torch::NoGradGuard no_grad;
  return (log_ratio.exp() - 1 - log_ratio).mean().item<double>();
}

double PpoLearner::learning_rate() {
  return static_cast<torch::optim::AdamOptions&>(optimizer_.param_groups().front().options()).lr();
}

PpoStats PpoLearner::Update(const PpoBatch& batch, torch::Generator& generator) {
  const int64_t m = batch.observations.size(0);
  const int64_t size = std::min<int64_t>(std::max<int64_t>(1, options_.minibatch_size / ranks_.size()), m);
  const auto [adv_mean, adv_std] = ranks_.MeanStd(batch.advantages);
  torch::Tensor advantages = (batch.advantages - adv_mean) / (adv_std + 1e-8);
  PpoStats stats;
  int updates = 0;
  for (int epoch = 0; epoch < options_.epochs; ++epoch) {
    torch::Tensor order = torch::randperm(m, generator, torch::kLong);
    for (int64_t begin = 0; begin + size <= m; begin += size) {
      torch::Tensor index = order.slice(0, begin, begin + size);
      torch::Tensor obs = batch.observations.index_select(0, index), cond = batch.conditions.index_select(0, index);
      torch::Tensor mean = model_->Mean(obs, cond);
      torch::Tensor log_prob = model_->policy->LogProb(mean, batch.actions.index_select(0, index));
      torch::Tensor log_ratio = log_prob - batch.log_probs.index_select(0, index);
      torch::Tensor ratio = log_ratio.exp();
      torch::Tensor adv = advantages.index_select(0, index);
      torch::Tensor surrogate = torch::min(ratio * adv, ratio.clamp(1 - options_.clip, 1 + options_.clip) * adv);
      torch::Tensor policy_loss = -surrogate.mean();
      torch::Tensor value_loss = (model_->Value(obs, cond) - batch.returns.index_select(0, index)).pow(2).mean();
      torch::Tensor entropy = (model_->policy->log_std + 0.5 * std::log(2 * M_PI * M_E)).sum();
      torch::Tensor loss = policy_loss + options_.value_coefficient * value_loss - options_.entropy_coefficient * entropy;
      if (options_.desired_kl > 0) {
        // Over every rank's rows, so that all ranks keep the same rate.
        std::vector<double> kl{ApproxKl(log_ratio) / ranks_.size()};
        ranks_.Sum(&kl);
        const double rate = AdaptLearningRate(learning_rate(), kl[0], options_.desired_kl);
        for (auto& group : optimizer_.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(rate);
      }
      optimizer_.zero_grad();
      loss.backward();
      ranks_.AverageGradients(model_->parameters());
      const double norm = torch::nn::utils::clip_grad_norm_(model_->parameters(), options_.max_grad_norm);
      stats.gradient_norm = std::isfinite(norm) && std::isfinite(stats.gradient_norm)
                                ? std::max(stats.gradient_norm, norm)
                                : std::numeric_limits<double>::quiet_NaN();
      optimizer_.step();
      ConstrainActionStd(options_, model_->policy->log_std);
      torch::NoGradGuard no_grad;
      stats.policy_loss += policy_loss.item<double>();
      stats.value_loss += value_loss.item<double>();
      stats.approx_kl += ApproxKl(log_ratio);  // as the schedule measures it
      stats.clip_fraction += ((ratio - 1).abs() > options_.clip).to(torch::kFloat).mean().item<double>();
      ++updates;
    }
  }
  if (updates > 0) {
    stats.policy_loss /= updates;
    stats.value_loss /= updates;
    stats.approx_kl /= updates;
    stats.clip_fraction /= updates;
  }
  stats.learning_rate = learning_rate();
  return stats;
}

}  // namespace csi::rl
