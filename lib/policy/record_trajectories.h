// The trajectory recorder behind csi-rollout, csi-command and csi-sim2sim: whoever drives the
// robot (a checkpoint's networks, an exported ONNX graph), the same environments, starts,
// schedule and artifact. libtorch (the batch's tensors); rollout.h stays free of it for
// lib/command.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "env/env.h"
#include "features/reference.h"
#include "formats/artifact.h"
#include "policy/rollout.h"

namespace csi::policy {

// What a rollout steps and records, whoever drives it: the robot, its references (starts), the
// world as trained, and what the artifact records of its sources.
struct RolloutWorld {
  const robot::Robot* robot = nullptr;
  const features::ReferenceMotions* references = nullptr;
  env::EnvOptions env;
  nlohmann::json label_names;   // the policy's skills, in label order
  std::string policy_path;      // recorded as meta.checkpoint and as an input
  std::string robot_config;     // the robot yaml (robot::PortableRobotPath), meta.robot_config
  std::string dataset_path;
};
// The controller of a batch at step t of its trajectories (t = 0: a new batch begins): raw
// observations [B, no] and each environment's commanded label -> actions [B, na].
using BatchPolicy = std::function<torch::Tensor(const torch::Tensor& observations, const std::vector<int>& labels, int64_t t)>;
// The trajectories artifact of `policy` in `world` under `schedule` (csi-rollout's protocol).
formats::Artifact RecordTrajectories(const RolloutOptions& options, const RolloutWorld& world, const LabelSchedule& schedule,
                                     const BatchPolicy& policy);

}  // namespace csi::policy
