// A checkpoint's deterministic controller as plain arithmetic, everything a deployer would
// otherwise re-implement folded in: observation normaliser, label encoder, policy MLP (mean
// action) and the PD-target offset. The ONNX and TorchScript writers both serialise this one
// description, and Evaluate() is its reference semantics (the tests compare all three).
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "policy/checkpoint.h"

namespace csi::deploy {

// y = x W^T + b, then ReLU when `relu`.
struct DenseLayer {
  torch::Tensor weight;  // [out, in]
  torch::Tensor bias;    // [out]
  bool relu = false;
};

struct ExportedPolicy {
  int64_t observation_size = 0, skill_size = 0, action_size = 0;
  // "one_hot": a label's one-hot row (CSI, Baseline-I/II, CAMP); "latent": CALM's unit latent.
  std::string skill_input = "one_hot";
  bool blind = false;  // csi-train --blind_policy: the skill input is multiplied by 0
  // normalised = clamp((o - mean) / std, -clip, clip), std = sqrt(var + 1e-8) as csi computes it
  torch::Tensor observation_mean, observation_std;
  double observation_clip = 5.0;
  std::vector<DenseLayer> encoder;  // skill -> latent; empty when the skill enters as it is
  std::vector<DenseLayer> policy;   // [normalised o, latent] -> action
  torch::Tensor default_pose;       // [na]; joint_targets = default_pose + action_scale * action
  double action_scale = 1.0;
};

// The controller of a loaded checkpoint; `default_pose` from the robot it was trained on.
ExportedPolicy ExportPolicy(const policy::Checkpoint& checkpoint, const Eigen::VectorXd& default_pose);

struct PolicyOutputs {
  torch::Tensor action;         // [B, na]: what the next observation's previous-action field holds
  torch::Tensor joint_targets;  // [B, na]: PD position targets, rad
};
// Reference semantics for observations [B, no] (raw, as the robot measures them) and skills [B, skill_size].
PolicyOutputs Evaluate(const ExportedPolicy& policy, const torch::Tensor& observation, const torch::Tensor& skill);

// The graph's interface names, shared by the writers, csi-inspect and the deploy config.
inline constexpr const char* kObservationInput = "observation";
inline constexpr const char* kSkillInput = "skill";
inline constexpr const char* kActionOutput = "action";
inline constexpr const char* kTargetsOutput = "joint_targets";

}  // namespace csi::deploy
