#include "deploy/deployed_world.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/yaml_util.h"
#include "deploy/deploy_format.h"
#include "features/features.h"
#include "robot/robot_paths.h"

namespace csi::deploy {

namespace {

const char* const kHint = "export it again with csi-export";

// A required key of the deploy config, or FormatError naming it.
YAML::Node Key(const YAML::Node& node, const std::string& key, const std::string& path) {
  const YAML::Node value = node[key];
  if (!value) throw core::FormatError("deploy config '" + path + "' has no '" + key + "'", kHint);
  return value;
}

// A required key of the deploy config as a T, or FormatError naming the key, its line and value.
template <typename T>
T Read(const YAML::Node& node, const std::string& key, const std::string& path) {
  const YAML::Node value = Key(node, key, path);
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    core::YamlError(path, core::YamlLine(value), "key '" + key + "' has a value of the wrong type: " + YAML::Dump(value), kHint);
  }
}

// The robot as the deploy config runs it: its joints' order checked, their default pose, gains
// and torque limits taken from the config.
void ApplyJoints(const YAML::Node& joints, const std::string& path, robot::Robot* robot) {
  if (!joints.IsSequence() || static_cast<int>(joints.size()) != robot->model.nq()) {
    throw core::FormatError("deploy config '" + path + "' has " + std::to_string(joints.size()) + " joints, robot '" + robot->config.name +
                                "' " + std::to_string(robot->model.nq()),
                            "pass the robot it was exported for with --robot");
  }
  for (size_t q = 0; q < joints.size(); ++q) {
    robot::JointConfig& j = robot->config.joints[q];
    const std::string name = Read<std::string>(joints[q], "name", path);
    if (name != j.name) {
      throw core::FormatError("deploy config '" + path + "': joint " + std::to_string(q) + " is '" + name + "', the robot's is '" + j.name + "'",
                              "pass the robot it was exported for with --robot");
    }
    j.default_pos = Read<double>(joints[q], "default_position", path);
    j.kp = Read<double>(joints[q], "kp", path);
    j.kd = Read<double>(joints[q], "kd", path);
    if (joints[q]["torque_limit"] && joints[q]["torque_limit"].IsScalar()) j.torque_limit = Read<double>(joints[q], "torque_limit", path);
    if (std::string problem = robot::JointValuesProblem(j); !problem.empty()) core::YamlError(path, core::YamlLine(joints[q]), problem, kHint);
  }
}

DeployedWorld ReadFrom(const YAML::Node& config, const std::string& path, const std::string& robot_override, const std::string& simulator) {
  if (!config.IsMap() || !config["format"] || config["format"].as<std::string>() != kDeployConfigFormat) {
    throw core::FormatError("'" + path + "' is no deploy config (format: " + kDeployConfigFormat + ")", "pass csi-export's policy.yaml");
  }
  if (Read<int>(config, "format_version", path) != kDeployConfigVersion) {
    throw core::FormatError("deploy config '" + path + "' is version " + config["format_version"].as<std::string>() + ", this csi reads " +
                                std::to_string(kDeployConfigVersion),
                            "export the policy again with this csi-export");
  }
  if (Read<std::string>(config, "skill_input", path) != "one_hot") {
    throw core::UsageError("'" + path + "' takes a CALM latent, not a one-hot skill", "drive a CALM policy with csi-rollout");
  }
  const YAML::Node robot_node = Key(config, "robot", path);
  const YAML::Node recorded = robot_node["config"];  // absent from configs before it
  const std::string robot_path = robot_override.empty()
                                     ? robot::RecordedRobotPath(Read<std::string>(robot_node, "name", path),
                                                                recorded && recorded.IsScalar() ? recorded.as<std::string>() : "")
                                     : robot_override;
  DeployedWorld world{robot::LoadRobot(robot_path, {}, false), robot_path, {}, 0, 0.0, {}, {}};
  ApplyJoints(Key(config, "joints", path), path, &world.robot);

  // The layout the graph expects: the estimator-free one lacks root_linear_velocity.
  const YAML::Node observation = Key(config, "observation", path);
  bool linear_velocity = false;
  for (const auto& field : Key(observation, "fields", path)) {
    linear_velocity = linear_velocity || Read<std::string>(field, "name", path) == "root_linear_velocity";
  }
  world.observation_size = features::ObservationSize(world.robot, linear_velocity);
  if (Read<int>(observation, "size", path) != world.observation_size) {
    throw core::FormatError("deploy config '" + path + "': observations of " + observation["size"].as<std::string>() + " values, robot '" +
                                world.robot.config.name + "' gives " + std::to_string(world.observation_size),
                            "pass the robot it was exported for with --robot");
  }

  const YAML::Node control = Key(config, "control", path), simulation = Key(config, "simulation", path);
  env::EnvOptions& e = world.env;
  e.sim.physics_dt = Read<double>(control, "physics_dt", path);
  e.sim.physics_steps_per_control = Read<int>(control, "pd_steps_per_policy_step", path);
  e.sim.friction = Read<double>(simulation, "friction", path);
  e.sim.armature = Read<double>(simulation, "armature", path);
  e.sim.self_collision = Read<bool>(simulation, "self_collision", path);
  e.sim.gain_scale = 1.0;  // the config's gains are the ones applied
  e.action_scale = Read<double>(Key(config, "action", path), "scale", path);
  e.simulator = simulator;
  e.policy_linear_velocity = linear_velocity;
  env::CheckEnvOptions(e, "deploy config '" + path + "'", kHint);
  // A start above the robot's own size is a drop, not a stand (and a 1e20 one never lands).
  world.start_height = simulation["start_height"] ? Read<double>(simulation, "start_height", path) : features::MountHeight(world.robot);
  if (!(world.start_height > 0 && world.start_height <= 10)) {
    core::YamlError(path, core::YamlLine(simulation["start_height"]),
                    "start_height " + std::to_string(world.start_height) + " is outside (0, 10] m", kHint);
  }
  for (const auto& skill : Key(config, "skills", path)) world.skills.push_back(Read<std::string>(skill, "name", path));
  if (world.skills.empty()) throw core::FormatError("deploy config '" + path + "' lists no skills", kHint);
  world.dataset = Read<std::string>(Key(config, "producer", path), "dataset", path);
  return world;
}

}  // namespace

DeployedWorld ReadDeployedWorld(const std::string& config_path, const std::string& robot_override, const std::string& simulator) {
  if (!std::filesystem::is_regular_file(config_path)) throw core::InputError("'" + config_path + "' does not exist", "export the policy with csi-export");
  const YAML::Node config = core::LoadYamlFile(config_path, kHint);
  return core::YamlGuard(config_path, kHint, [&] { return ReadFrom(config, config_path, robot_override, simulator); });
}

}  // namespace csi::deploy
