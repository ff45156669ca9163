// A deploy config (csi-export's policy.yaml) read as a deployer runs it: the robot with the
// config's joints, gains, limits and default pose, the world's rates and contact values, the
// observation layout and the skills, every value checked as csi-train checks its options.
// csi-sim2sim and the onnx-drive example read deploy configs through this one reader.
#pragma once

#include <string>
#include <vector>

#include "env/env.h"
#include "robot/robot_config.h"

namespace csi::deploy {

struct DeployedWorld {
  robot::Robot robot;       // the config is the authority on its joints' default pose, gains and torque limits
  std::string robot_path;   // the robot yaml it was loaded from
  env::EnvOptions env;      // physics and PD rates, friction, armature, action scale, layout (policy_linear_velocity)
  int observation_size = 0; // the layout's size for this robot (checked against the config's)
  double start_height = 0;  // the root's height (m) a default-pose start is placed at
  std::vector<std::string> skills;  // in label order
  std::string dataset;      // the producer's dataset (its clips: the references)
};

// Reads `config_path`; the robot from `robot_override` when given, else the one the config
// records. InputError when the file is missing or not a regular file, FormatError (one line
// naming the key, its line and value) when a value is missing, of the wrong type or outside its
// bounds, UsageError for a CALM policy (a latent, not a one-hot skill). `simulator` goes into
// env.simulator.
DeployedWorld ReadDeployedWorld(const std::string& config_path, const std::string& robot_override, const std::string& simulator);

}  // namespace csi::deploy
