// The networks of CSI (libtorch, device-agnostic): MLPs with ReLU, a Gaussian policy with a
// learned state-independent log-std, the label encoder (one-hot -> z), the value function and
// the conditional discriminator D(s_t, s_t+1 | c), plus running mean/std normalisers.
#pragma once

#include <torch/torch.h>

#include <set>
#include <string>
#include <vector>

namespace csi::policy {

// Linear + ReLU hidden layers and a linear output.
struct MlpImpl : torch::nn::Module {
  MlpImpl(int64_t in, const std::vector<int64_t>& hidden, int64_t out);
  torch::Tensor forward(torch::Tensor x);
  // The weight matrices (not biases) of every layer: what weight decay sums over.
  std::vector<torch::Tensor> weights() const;
  // The parameter whose columns are the MLP's inputs (its first layer's weight), by name.
  static constexpr const char* kInputWeight = "layers.0.weight";
  torch::nn::Sequential layers;
};
TORCH_MODULE(Mlp);

// Running mean and variance of observations (Welford / Chan merge), applied as (x - mu) / sigma.
struct RunningNormalizer {
  explicit RunningNormalizer(int64_t size = 0);
  // Adds a batch [B, size] (several ranks' batches: rl::UpdateNormalizer).
  void Update(const torch::Tensor& batch);
  // Adds the moments of `n` rows (mean and biased variance, [size]); n = 0 changes nothing.
  void Merge(double n, const torch::Tensor& batch_mean, const torch::Tensor& batch_var);
  torch::Tensor Normalize(const torch::Tensor& x) const;
  torch::Tensor mean, var;
  double count = 1e-4;
};

struct PolicyImpl : torch::nn::Module {
  PolicyImpl(int64_t observation, int64_t latent, int64_t action, const std::vector<int64_t>& hidden, double init_std);
  // Mean of the action distribution for observations and latents.
  torch::Tensor forward(torch::Tensor observation, torch::Tensor latent);
  // Log-probability of `action` under N(mean, exp(log_std)^2), summed over dimensions.
  torch::Tensor LogProb(const torch::Tensor& mean, const torch::Tensor& action) const;
  Mlp mlp{nullptr};
  torch::Tensor log_std;
};
TORCH_MODULE(Policy);

// The actor-critic: encoder(c) -> z; policy(o, z); value(o, z). With `one_hot_conditions`
// (CAMP) the label goes straight in and there is no encoder.
struct ActorCriticImpl : torch::nn::Module {
  ActorCriticImpl(int64_t observation, int64_t labels, int64_t action, bool one_hot_conditions, int64_t latent = 8,
                  std::vector<int64_t> hidden = {512, 256}, std::vector<int64_t> encoder_hidden = {128, 128},
                  double init_std = 0.3);
  torch::Tensor Latent(const torch::Tensor& conditions);
  torch::Tensor Mean(const torch::Tensor& observations, const torch::Tensor& conditions);
  torch::Tensor Value(const torch::Tensor& observations, const torch::Tensor& conditions);
  // The parameters, by name, whose last input columns are the label: the encoder's first layer,
  // or with one-hot conditions the policy's and the value's (what fine-tuning grows, checkpoint.h).
  std::set<std::string> LabelInputParameters() const;
  Policy policy{nullptr};
  Mlp value{nullptr}, encoder{nullptr};
  bool one_hot;
};
TORCH_MODULE(ActorCritic);

// The actor-critic's skill input for `labels` (CSI, the baselines, CAMP): one-hot over
// `num_labels`, as float. CALM's input is a latent instead (calm.h). csi-train, csi-rollout and
// csi-command build it here, so a policy sees in rollouts what it was trained on.
torch::Tensor LabelConditions(const torch::Tensor& labels, int64_t num_labels);
// What the policy and the value see of `conditions`: zeros for a blind policy (csi-train
// --blind_policy, the control; the discriminator keeps the label).
torch::Tensor PolicyInput(const torch::Tensor& conditions, bool blind);

}  // namespace csi::policy
