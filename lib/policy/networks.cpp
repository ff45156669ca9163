#include "policy/networks.h"

#include <cmath>

namespace csi::policy {

MlpImpl::MlpImpl(int64_t in, const std::vector<int64_t>& hidden, int64_t out) {
  int64_t width = in;
  for (int64_t h : hidden) {
    layers->push_back(torch::nn::Linear(width, h));
    layers->push_back(torch::nn::ReLU());
    width = h;
  }
  layers->push_back(torch::nn::Linear(width, out));
  register_module("layers", layers);
}

torch::Tensor MlpImpl::forward(torch::Tensor x) { return layers->forward(x); }

std::vector<torch::Tensor> MlpImpl::weights() const {
  std::vector<torch::Tensor> out;
  for (const auto& p : named_parameters()) {
    if (p.key().find("weight") != std::string::npos) out.push_back(p.value());
  }
  return out;
}

RunningNormalizer::RunningNormalizer(int64_t size)
    : mean(torch::zeros({size})), var(torch::ones({size})) {}

void RunningNormalizer::Update(const torch::Tensor& batch) {
  torch::NoGradGuard no_grad;
  if (batch.size(0) == 0) return;
  Merge(static_cast<double>(batch.size(0)), batch.mean(0), batch.var(0, /*unbiased=*/false));
}

void RunningNormalizer::Merge(double n, const torch::Tensor& batch_mean, const torch::Tensor& batch_var) {
  if (n == 0) return;
  torch::NoGradGuard no_grad;
  torch::Tensor delta = batch_mean - mean;
  const double total = count + n;
  mean = mean + delta * (n / total);
  var = (var * count + batch_var * n + delta.pow(2) * (count * n / total)) / total;
  count = total;
}

torch::Tensor RunningNormalizer::Normalize(const torch::Tensor& x) const {
  return ((x - mean.to(x.device())) / (var.to(x.device()) + 1e-8).sqrt()).clamp(-5.0, 5.0);
}

PolicyImpl::PolicyImpl(int64_t observation, int64_t latent, int64_t action, const std::vector<int64_t>& hidden,
                       double init_std) {
  mlp = register_module("mlp", Mlp(observation + latent, hidden, action));
  log_std = register_parameter("log_std", torch::full({action}, std::log(init_std)));
}

torch::Tensor PolicyImpl::forward(torch::Tensor observation, torch::Tensor latent) {
  return mlp->forward(torch::cat({observation, latent}, -1));
}

torch::Tensor PolicyImpl::LogProb(const torch::Tensor& mean, const torch::Tensor& action) const {
  torch::Tensor std = log_std.exp();
  torch::Tensor z = (action - mean) / std;
  return (-0.5 * z.pow(2) - log_std - 0.5 * std::log(2 * M_PI)).sum(-1);
}

ActorCriticImpl::ActorCriticImpl(int64_t observation, int64_t labels, int64_t action, bool one_hot_conditions,
                                 int64_t latent, std::vector<int64_t> hidden, std::vector<int64_t> encoder_hidden,
                                 double init_std)
    : one_hot(one_hot_conditions) {
  const int64_t z = one_hot ? labels : latent;
  if (!one_hot) encoder = register_module("encoder", Mlp(labels, encoder_hidden, latent));
  policy = register_module("policy", Policy(observation, z, action, hidden, init_std));
  value = register_module("value", Mlp(observation + z, hidden, 1));
}

std::set<std::string> ActorCriticImpl::LabelInputParameters() const {
  const std::string input = MlpImpl::kInputWeight;
  if (one_hot) return {"policy.mlp." + input, "value." + input};
  return {"encoder." + input};
}

torch::Tensor ActorCriticImpl::Latent(const torch::Tensor& conditions) {
  return one_hot ? conditions : encoder->forward(conditions);
}

torch::Tensor ActorCriticImpl::Mean(const torch::Tensor& observations, const torch::Tensor& conditions) {
  return policy->forward(observations, Latent(conditions));
}

torch::Tensor ActorCriticImpl::Value(const torch::Tensor& observations, const torch::Tensor& conditions) {
  return value->forward(torch::cat({observations, Latent(conditions)}, -1)).squeeze(-1);
}

torch::Tensor LabelConditions(const torch::Tensor& labels, int64_t num_labels) {
  return torch::one_hot(labels.to(torch::kLong), num_labels).to(torch::kFloat);
}

torch::Tensor PolicyInput(const torch::Tensor& conditions, bool blind) {
  return blind ? torch::zeros_like(conditions) : conditions;
}

}  // namespace csi::policy
