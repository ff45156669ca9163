#include "deploy/sim2sim.h"

#include <opencv2/dnn.hpp>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "core/error.h"
#include "core/yaml_util.h"
#include "deploy/deploy_config.h"
#include "env/env.h"
#include "features/features.h"
#include "policy/record_trajectories.h"
#include "robot/robot_config.h"
#include "robot/robot_paths.h"

namespace csi::deploy {

void Sim2SimOptions::Register(CLI::App& app) {
  app.add_option("--policy", policy, "policy.onnx of csi-export")->required();
  app.add_option("--deploy_config", deploy_config, "its deploy config (default: the policy's path with .yaml)");
  app.add_option("--simulator", simulator, "mujoco (the second simulator) or bullet (the one it was trained in)");
  rollout.RegisterTrajectoryOptions(app);
}

namespace {

std::string DefaultConfigPath(const std::string& policy) { return std::filesystem::path(policy).replace_extension(".yaml").string(); }

// A required key of the deploy config, or FormatError naming it.
YAML::Node Key(const YAML::Node& node, const std::string& key, const std::string& path) {
  const YAML::Node value = node[key];
  if (!value) throw core::FormatError("deploy config '" + path + "' has no '" + key + "'", "export it again with csi-export");
  return value;
}

// A required key of the deploy config as a T, or FormatError naming the key, its line and value.
template <typename T>
T Read(const YAML::Node& node, const std::string& key, const std::string& path) {
  const YAML::Node value = Key(node, key, path);
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    core::YamlError(path, core::YamlLine(value), "key '" + key + "' has a value of the wrong type: " + YAML::Dump(value),
                    "export it again with csi-export");
  }
}

// The robot as the deploy config runs it: its joints' order checked, their default pose, gains
// and torque limits taken from the config.
void ApplyJoints(const YAML::Node& joints, const std::string& path, robot::Robot* robot) {
  if (static_cast<int>(joints.size()) != robot->model.nq()) {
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
    if (std::string problem = robot::JointValuesProblem(j); !problem.empty()) {
      core::YamlError(path, core::YamlLine(joints[q]), problem, "export it again with csi-export");
    }
  }
}

// The rollout in the world `config` describes; a yaml-cpp conversion error (a list where a
// number belongs) escapes to Sim2Sim's YamlGuard.
formats::Artifact Sim2SimWith(const Sim2SimOptions& options, const std::string& config_path, const YAML::Node& config) {
  if (!config.IsMap() || !config["format"] || config["format"].as<std::string>() != kDeployConfigFormat) {
    throw core::FormatError("'" + config_path + "' is no deploy config (format: " + kDeployConfigFormat + ")", "pass csi-export's policy.yaml");
  }
  if (Read<int>(config, "format_version", config_path) != kDeployConfigVersion) {
    throw core::FormatError("deploy config '" + config_path + "' is version " + config["format_version"].as<std::string>() + ", this csi reads " +
                                std::to_string(kDeployConfigVersion),
                            "export the policy again with this csi-export");
  }
  if (Read<std::string>(config, "skill_input", config_path) != "one_hot") {
    throw core::UsageError("'" + config_path + "' takes a CALM latent: csi-sim2sim commands one-hot skills", "check a CALM policy with csi-rollout");
  }

  const std::string robot_name = Read<std::string>(Key(config, "robot", config_path), "name", config_path);
  const YAML::Node recorded = Key(config, "robot", config_path)["config"];  // absent from configs before it
  const std::string robot_path = options.rollout.robot.empty()
                                     ? robot::RecordedRobotPath(robot_name, recorded && recorded.IsScalar() ? recorded.as<std::string>() : "")
                                     : options.rollout.robot;
  robot::Robot robot = robot::LoadRobot(robot_path, {}, false);
  ApplyJoints(Key(config, "joints", config_path), config_path, &robot);
  // The layout the graph expects: the estimator-free one lacks root_linear_velocity.
  const YAML::Node observation = Key(config, "observation", config_path);
  bool linear_velocity = false;
  for (const auto& field : Key(observation, "fields", config_path)) {
    linear_velocity = linear_velocity || Read<std::string>(field, "name", config_path) == "root_linear_velocity";
  }
  const int observation_size = features::ObservationSize(robot, linear_velocity);
  if (Read<int>(observation, "size", config_path) != observation_size) {
    throw core::FormatError("deploy config '" + config_path + "': observations of " + observation["size"].as<std::string>() + " values, robot '" +
                                robot.config.name + "' gives " + std::to_string(observation_size),
                            "pass the robot it was exported for with --robot");
  }
  const std::string dataset_path = options.rollout.dataset.empty()
                                       ? Read<std::string>(Key(config, "producer", config_path), "dataset", config_path)
                                       : options.rollout.dataset;
  const formats::Artifact dataset = formats::ReadArtifact(dataset_path, "dataset");
  const features::ReferenceMotions refs(robot, dataset);

  policy::RolloutWorld world;
  world.robot = &robot;
  world.references = &refs;
  const YAML::Node control = Key(config, "control", config_path), simulation = Key(config, "simulation", config_path);
  world.env.sim.physics_dt = Read<double>(control, "physics_dt", config_path);
  world.env.sim.physics_steps_per_control = Read<int>(control, "pd_steps_per_policy_step", config_path);
  world.env.sim.friction = Read<double>(simulation, "friction", config_path);
  world.env.sim.armature = Read<double>(simulation, "armature", config_path);
  world.env.sim.self_collision = Read<bool>(simulation, "self_collision", config_path);
  world.env.sim.gain_scale = 1.0;  // the config's gains are the ones applied
  world.env.action_scale = Read<double>(Key(config, "action", config_path), "scale", config_path);
  world.env.simulator = options.simulator;
  world.env.policy_linear_velocity = linear_velocity;
  env::CheckEnvOptions(world.env, "deploy config '" + config_path + "'", "export it again with csi-export");
  world.label_names = nlohmann::json::array();
  for (const auto& skill : Key(config, "skills", config_path)) world.label_names.push_back(Read<std::string>(skill, "name", config_path));
  if (world.label_names.size() != refs.label_names().size()) {
    throw core::FormatError("dataset '" + dataset_path + "' has " + std::to_string(refs.label_names().size()) + " skills, the policy " +
                            std::to_string(world.label_names.size()));
  }
  const int labels = static_cast<int>(world.label_names.size());
  for (int l : options.rollout.labels) {
    if (l < 0 || l >= labels) throw core::UsageError("--labels " + std::to_string(l) + " is not a skill index (0.." + std::to_string(labels - 1) + ")");
  }
  world.policy_path = options.policy;
  world.robot_config = robot::PortableRobotPath(robot_path);
  world.dataset_path = dataset_path;

  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromONNX(options.policy);
  } catch (const cv::Exception& e) {
    throw core::FormatError("OpenCV cannot read '" + options.policy + "' as ONNX: " + e.msg, "export it again with csi-export");
  }
  const int no = observation_size, na = robot.model.nq();
  return policy::RecordTrajectories(
      options.rollout, world, policy::OptionsSchedule(options.rollout), [&](const torch::Tensor& raw, const std::vector<int>& now, int64_t) {
        const int batch = static_cast<int>(raw.size(0));
        cv::Mat observations(batch, no, CV_32F, raw.data_ptr<float>()), skills = cv::Mat::zeros(batch, labels, CV_32F);
        for (int i = 0; i < batch; ++i) skills.at<float>(i, now[i]) = 1.0f;
        net.setInput(observations.clone(), "observation");
        net.setInput(skills, "skill");
        const cv::Mat action = net.forward("action");
        if (action.total() != static_cast<size_t>(batch) * na) {
          throw core::FormatError("'" + options.policy + "' gives " + std::to_string(action.total()) + " action values for " + std::to_string(batch) +
                                  " observations of a robot with " + std::to_string(na) + " joints");
        }
        return torch::from_blob(const_cast<float*>(action.ptr<float>()), {batch, na}, torch::kFloat).clone();
      });
}

}  // namespace

formats::Artifact Sim2Sim(const Sim2SimOptions& options) {
  options.rollout.Check();
  if (options.simulator != "mujoco" && options.simulator != "bullet") {
    throw core::UsageError("--simulator '" + options.simulator + "' is neither mujoco nor bullet");
  }
  const std::string config_path = options.deploy_config.empty() ? DefaultConfigPath(options.policy) : options.deploy_config;
  for (const std::string& path : {options.policy, config_path}) {
    if (!std::filesystem::is_regular_file(path)) throw core::InputError("'" + path + "' does not exist", "export the policy with csi-export");
  }
  const std::string hint = "export it again with csi-export";
  const YAML::Node config = core::LoadYamlFile(config_path, hint);
  formats::Artifact out = core::YamlGuard(config_path, hint, [&] { return Sim2SimWith(options, config_path, config); });
  out.meta()["deploy_config"] = config_path;
  out.AddInput(config_path);
  return out;
}

void RunSim2Sim(const Sim2SimOptions& options) {
  formats::Artifact trajectories = Sim2Sim(options);
  formats::WriteArtifact(options.rollout.output, trajectories);
  std::printf("%s\n", options.rollout.output.c_str());
}

}  // namespace csi::deploy
