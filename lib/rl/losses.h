// The discriminator's objective (the paper's L_D = w_i L_I + w_ca L_CA + w_wd L_WD + w_gp L_GP,
// and CAMP's least-squares variant), the style reward, and GAE. Free functions over tensors.
#pragma once

#include <torch/torch.h>

#include "policy/networks.h"

namespace csi::rl {

// CALM conditions on motion-encoder latents instead of labels (rl/calm.h); its discriminator
// loss is CSI's without L_CA.
enum class Method { kCsi, kBaselineI, kBaselineII, kCamp, kCalm };
Method ParseMethod(const std::string& name);  // csi, baseline-i, baseline-ii, camp, calm (UsageError else)

struct DiscriminatorWeights {
  double imitation = 1.0;         // w_i
  double condition_aware = 1.0;   // w_ca (0 for Baseline-I)
  double weight_decay = 1e-4;     // w_wd (0 for Baseline-II; csi-train --w_weight_decay)
  double gradient_penalty = 5.0;  // w_gp
  static DiscriminatorWeights For(Method method);
};

struct DiscriminatorLoss {
  torch::Tensor imitation, condition_aware, weight_decay, gradient_penalty, total;
  torch::Tensor real_logit, fake_logit, mismatched_logit;  // for the log
};

// Inputs: [B, K ds] windows of states (K = 2: transitions (s_t, s_t+1)) already normalised,
// [B, L] one-hot labels (or CALM's latents).
// `mismatched` are one-hot labels that differ from `real_labels` row by row.
DiscriminatorLoss ComputeDiscriminatorLoss(policy::Mlp& discriminator, const torch::Tensor& real, const torch::Tensor& real_labels,
                                           const torch::Tensor& fake, const torch::Tensor& fake_labels,
                                           const torch::Tensor& mismatched, Method method,
                                           const DiscriminatorWeights& weights);

// One-hot labels different from `labels` (integers [B]), drawn uniformly among the others.
torch::Tensor MismatchedLabels(const torch::Tensor& labels, int64_t num_labels, torch::Generator& generator);

// Style reward from discriminator outputs: CSI -log(1 - sigmoid(logit)) = softplus(logit)
// (finite for any logit); CAMP max(0, 1 - 0.25 (D - 1)^2) on the raw output.
torch::Tensor StyleReward(const torch::Tensor& output, Method method);

// GAE over [T, N] rewards, values (with `last_values` [N] for step T), and `dones` (episode
// ended: no bootstrap across it). Time-outs are handled by the caller adding gamma V(s_T) to the
// reward. Returns {advantages, returns}.
std::pair<torch::Tensor, torch::Tensor> ComputeGae(const torch::Tensor& rewards, const torch::Tensor& values,
                                                   const torch::Tensor& last_values, const torch::Tensor& dones,
                                                   double gamma, double lambda);

}  // namespace csi::rl
