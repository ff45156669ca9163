// PPO (clipped surrogate, value regression, Adam, gradient clipping) over a policy, a value
// function and the label encoder whose latent both see; minibatches and epochs configurable.
#pragma once

#include <torch/torch.h>

#include <memory>

#include "rl/distributed.h"
#include "policy/networks.h"

namespace csi::rl {

struct PpoOptions {
  double clip = 0.2;
  double learning_rate = 5e-5;  // Adam, for every network
  double value_coefficient = 1.0;
  double entropy_coefficient = 0.0;
  double max_grad_norm = 1.0;
  int epochs = 5;
  int64_t minibatch_size = 32768;
  // > 0: after every minibatch the learning rate is divided by 1.5 when the policy's KL from the
  // one that acted exceeds twice this, and multiplied by 1.5 when it is under half of it, within
  // [1e-5, 1e-2] (rsl_rl's adaptive schedule, used by legged_gym and AMP_for_hardware). The rate
  // lives in the optimizer's state, so a resumed run continues with the rate it had.
  double desired_kl = 0.0;
  // The action noise (ours to expose; the lineage's choice): > 0 holds every action standard
  // deviation at this value (ASE and CALM fix it, about exp(-2.9)); else, > 0, no standard
  // deviation falls below action_std_floor. Both 0: learned freely (rsl_rl, AMP_for_hardware).
  double action_std_fixed = 0.0;
  double action_std_floor = 0.0;
};

// The policy's log standard deviations held as PpoOptions says (fixed, floored or untouched).
void ConstrainActionStd(const PpoOptions& options, torch::Tensor& log_std);

// KL(acting policy || current) of PPO samples by the always-positive estimator (r - 1) - log r
// (Schulman's k3), from the log-ratios log r: a ratio that underflows to 0 in float still gives
// a finite KL (through log r itself it gave inf, 127 of 3000 iterations of a humanoid run).
double ApproxKl(const torch::Tensor& log_ratio);

// The adaptive schedule's step: the learning rate after a minibatch whose KL was `kl`.
double AdaptLearningRate(double learning_rate, double kl, double desired_kl);

// The samples of one rollout, flattened over time and environments.
struct PpoBatch {
  torch::Tensor observations;  // [M, no], normalised
  torch::Tensor conditions;    // [M, L] one-hot labels
  torch::Tensor actions;       // [M, na]
  torch::Tensor log_probs;     // [M] under the policy that acted
  torch::Tensor advantages;    // [M]
  torch::Tensor returns;       // [M]
};

struct PpoStats {
  double policy_loss = 0, value_loss = 0, approx_kl = 0, clip_fraction = 0;
  // The largest gradient norm before clipping over the minibatches; NaN when any was not finite
  // (the update has then poisoned the networks: csi-train stops, rl/numerical_health.h).
  double gradient_norm = 0;
  double learning_rate = 0;  // the policy optimizer's rate after the update
};

// With several ranks every rank updates on its own samples: the advantages are normalised with
// the statistics of all ranks, each minibatch takes minibatch_size / ranks rows per rank and
// its gradients are averaged before clipping, so the update equals one rank's on all samples.
class PpoLearner {
 public:
  PpoLearner(policy::ActorCritic model, const PpoOptions& options, const Distributed& ranks = Distributed::Single());
  PpoStats Update(const PpoBatch& batch, torch::Generator& generator);
  policy::ActorCritic& model() { return model_; }
  torch::optim::Adam& optimizer() { return optimizer_; }
  double learning_rate();
  // A schedule that starts late (TrainOptions::desired_kl_start) switches the adaptive rate on.
  void set_desired_kl(double desired_kl) { options_.desired_kl = desired_kl; }

 private:
  policy::ActorCritic model_;
  PpoOptions options_;
  torch::optim::Adam optimizer_;
  const Distributed& ranks_;
};

}  // namespace csi::rl
