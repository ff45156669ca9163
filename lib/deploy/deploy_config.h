// The deploy config written beside an exported policy (policy.yaml): what a deployer needs to
// run the graph on the robot without csi: joint order, default pose, PD gains, torque limits,
// control and PD rates, the observation layout (field, size, frame, units), the skills with
// their captions, and the producer record of the checkpoint.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deploy/deploy_format.h"
#include "deploy/exported_policy.h"
#include "formats/skill_labels.h"
#include "robot/robot_config.h"

namespace csi::deploy {

using DeploySkill = formats::SkillCaptions;

struct DeployConfigInputs {
  const nlohmann::json* checkpoint_header = nullptr;  // the checkpoint's sidecar
  std::string checkpoint_path;
  const robot::Robot* robot = nullptr;
  std::string robot_config;         // its yaml (robot::PortableRobotPath): robot.config
  const ExportedPolicy* policy = nullptr;
  std::vector<DeploySkill> skills;  // in label order; captions may be empty
  std::string policy_file;          // the graph's file name, as the config refers to it
  std::string policy_format;        // "onnx" or "torchscript"
};

// The config as JSON (the structure docs/tools/csi-export.md documents).
nlohmann::json DeployConfig(const DeployConfigInputs& inputs);
// JSON as block YAML, lists of numbers and strings in flow style; numbers round-trip exactly.
std::string ToYaml(const nlohmann::json& json);

}  // namespace csi::deploy
