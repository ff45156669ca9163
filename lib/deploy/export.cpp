#include "deploy/export.h"

#include <filesystem>

#include "core/error.h"
#include "core/log.h"
#include "core/atomic_file.h"
#include "core/version.h"
#include "deploy/deploy_config.h"
#include "deploy/deploy_format.h"
#include "deploy/onnx_writer.h"
#include "deploy/torchscript_writer.h"
#include "formats/artifact.h"
#include "policy/checkpoint.h"
#include "robot/robot_paths.h"
#include "features/features.h"

namespace csi::deploy {

namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Labels with their captions from the dataset's meta; names alone (and a warning) without it.
std::vector<DeploySkill> Skills(const nlohmann::json& header, const std::string& dataset_path) {
  std::vector<DeploySkill> skills;
  for (const auto& name : header.at("label_names")) skills.push_back({name.get<std::string>(), {}});
  if (dataset_path.empty() || !std::filesystem::exists(dataset_path)) {
    core::LogWarning("dataset '" + dataset_path + "' not found: the deploy config lists the skills without captions (--dataset)");
    return skills;
  }
  const std::vector<DeploySkill> named = formats::SkillsOfDataset(formats::ReadArtifact(dataset_path, "dataset"));
  if (named.size() != skills.size()) {
    throw core::FormatError("dataset '" + dataset_path + "' has " + std::to_string(named.size()) +
                                " skills, the checkpoint " + std::to_string(skills.size()),
                            "pass the dataset the checkpoint was trained on (--dataset)");
  }
  for (size_t i = 0; i < skills.size(); ++i) {
    if (named[i].name != skills[i].name) {
      throw core::FormatError("dataset '" + dataset_path + "' skill " + std::to_string(i) + " is '" + named[i].name +
                                  "', the checkpoint's '" + skills[i].name + "'",
                              "pass the dataset the checkpoint was trained on (--dataset)");
    }
  }
  return named;
}

}  // namespace

void Options::Register(CLI::App& app) {
  app.add_option("--checkpoint", checkpoint, "checkpoint_N.pt of csi-train")->required();
  app.add_option("-o,--output", output, "policy file to write: .onnx (--format onnx) or .pt (--format torchscript)")->required();
  app.add_option("--format", format, "onnx or torchscript");
  app.add_option("--deploy_config", config, "deploy config .yaml to write (default: the output with .yaml)");
  app.add_option("--robot", robot, "robot yaml (default data/robots/NAME/NAME.yaml of the checkpoint's robot)");
  app.add_option("--dataset", dataset, "dataset for the skills' captions (default: the checkpoint's)");
  app.add_option("--slim_checkpoint", slim_checkpoint, "also write the checkpoint without its optimiser states here (.pt; a shipped model's)");
  app.add_option("--retrain", retrain,
                 "with --slim_checkpoint: the command that retrains it, named when a later csi cannot read it");
}

void Options::Check() const {
  if (format != "onnx" && format != "torchscript") {
    throw core::UsageError("--format '" + format + "' is not onnx or torchscript");
  }
  const std::string suffix = format == "onnx" ? ".onnx" : ".pt";
  if (!EndsWith(output, suffix)) {
    throw core::UsageError("output '" + output + "' must end in " + suffix + " for --format " + format,
                           format == "onnx" ? "e.g. -o policy.onnx" : "e.g. -o policy.pt");
  }
  if (!config.empty() && !EndsWith(config, ".yaml")) throw core::UsageError("--deploy_config '" + config + "' must end in .yaml");
  if (ConfigPath() == output) throw core::UsageError("--deploy_config must differ from the output");
  if (!retrain.empty() && slim_checkpoint.empty()) throw core::UsageError("--retrain needs --slim_checkpoint", "it is recorded there");
  if (!slim_checkpoint.empty()) {
    if (!EndsWith(slim_checkpoint, ".pt")) throw core::UsageError("--slim_checkpoint '" + slim_checkpoint + "' must end in .pt");
    if (slim_checkpoint == output || slim_checkpoint == checkpoint) {
      throw core::UsageError("--slim_checkpoint '" + slim_checkpoint + "' must differ from the output and the checkpoint");
    }
  }
}

std::string Options::ConfigPath() const {
  if (!config.empty()) return config;
  return DefaultDeployConfigPath(output);
}

void Run(const Options& options) {
  options.Check();
  const policy::Checkpoint checkpoint = policy::LoadCheckpoint(options.checkpoint);
  const nlohmann::json& header = checkpoint.header;
  const std::string robot_name = header.value("robot", std::string());
  const std::string robot_path =
      options.robot.empty() ? robot::RecordedRobotPath(robot_name, header.value("robot_config", std::string())) : options.robot;
  const robot::Robot robot = robot::LoadRobot(robot_path, {}, false);
  if (robot.config.name != robot_name) {
    throw core::UsageError("robot '" + robot_path + "' is " + robot.config.name + ", the checkpoint was trained on " + robot_name,
                           "pass the checkpoint's robot with --robot");
  }
  const bool linear_velocity = header.value("env", nlohmann::json::object()).value("policy_linear_velocity", true);
  policy::CheckObservationSize(header, features::ObservationSize(robot, linear_velocity), options.checkpoint);
  const ExportedPolicy policy = ExportPolicy(checkpoint, robot.DefaultPose());
  const std::string dataset = options.dataset.empty() ? header.value("dataset", std::string()) : options.dataset;

  DeployConfigInputs inputs;
  inputs.checkpoint_header = &header;
  inputs.checkpoint_path = options.checkpoint;
  inputs.robot = &robot;
  inputs.robot_config = robot::PortableRobotPath(robot_path);
  inputs.policy = &policy;
  inputs.skills = Skills(header, dataset);
  inputs.policy_file = std::filesystem::path(options.output).filename().string();
  inputs.policy_format = options.format;
  const std::string yaml = ToYaml(DeployConfig(inputs));

  // The config is staged first and committed last, so a failure leaves neither file.
  core::AtomicFile config_file(options.ConfigPath());
  config_file.Write(yaml);
  if (options.format == "onnx") {
    WriteOnnx(policy, {{"csi_deploy_config", yaml}}, core::kVersion, options.output);
  } else {
    WriteTorchScript(policy, {{"policy.yaml", yaml}}, options.output);
  }
  if (!options.slim_checkpoint.empty()) {
    try {
      policy::Checkpoint slim = checkpoint;  // LoadCheckpoint gives no optimisers: SaveCheckpoint writes none
      slim.header["slim"] = true;
      slim.header["robot_config"] = inputs.robot_config;  // the robot exported for (--robot), also for older checkpoints
      if (!options.retrain.empty()) slim.header["retrain"] = options.retrain;
      policy::SaveCheckpoint(options.slim_checkpoint, slim);
    } catch (...) {
      std::filesystem::remove(options.output);  // nothing of a failed export stays
      throw;
    }
  }
  config_file.Commit();
  core::LogInfo(options.output + " (" + options.format + ", " + std::to_string(policy.observation_size) +
             " observations + " + std::to_string(policy.skill_size) + " skill inputs -> " +
             std::to_string(policy.action_size) + " joint targets) and " + options.ConfigPath());
}

}  // namespace csi::deploy
