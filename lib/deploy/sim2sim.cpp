#include "deploy/sim2sim.h"

#include <opencv2/dnn.hpp>

#include <filesystem>

#include "core/error.h"
#include "deploy/deploy_format.h"
#include "deploy/deployed_world.h"
#include "features/features.h"
#include "policy/record_trajectories.h"
#include "robot/robot_paths.h"

namespace csi::deploy {

void Sim2SimOptions::Register(CLI::App& app) {
  app.add_option("--policy", policy, "policy.onnx of csi-export")->required();
  app.add_option("--deploy_config", deploy_config, "its deploy config (default: the policy's path with .yaml)");
  app.add_option("--simulator", simulator, "mujoco (the second simulator) or bullet (the one it was trained in)");
  rollout.RegisterTrajectoryOptions(app);
}

namespace {

// The rollout in the world the deploy config describes.
formats::Artifact Sim2SimIn(const Sim2SimOptions& options, DeployedWorld deployed) {
  const std::string dataset_path = options.rollout.dataset.empty() ? deployed.dataset : options.rollout.dataset;
  const formats::Artifact dataset = formats::ReadArtifact(dataset_path, "dataset");
  const features::ReferenceMotions refs(deployed.robot, dataset);

  policy::RolloutWorld world;
  world.robot = &deployed.robot;
  world.references = &refs;
  world.env = deployed.env;
  world.label_names = deployed.skills;
  if (world.label_names.size() != refs.label_names().size()) {
    throw core::FormatError("dataset '" + dataset_path + "' has " + std::to_string(refs.label_names().size()) + " skills, the policy " +
                            std::to_string(world.label_names.size()));
  }
  const int labels = static_cast<int>(world.label_names.size());
  for (int l : options.rollout.labels) {
    if (l < 0 || l >= labels) throw core::UsageError("--labels " + std::to_string(l) + " is not a skill index (0.." + std::to_string(labels - 1) + ")");
  }
  world.policy_path = options.policy;
  world.robot_config = robot::PortableRobotPath(deployed.robot_path);
  world.dataset_path = dataset_path;

  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromONNX(options.policy);
  } catch (const cv::Exception& e) {
    throw core::FormatError("OpenCV cannot read '" + options.policy + "' as ONNX: " + e.msg, "export it again with csi-export");
  }
  const int no = deployed.observation_size, na = deployed.robot.model.nq();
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
  const std::string config_path = options.deploy_config.empty() ? DefaultDeployConfigPath(options.policy) : options.deploy_config;
  if (!std::filesystem::is_regular_file(options.policy)) {
    throw core::InputError("'" + options.policy + "' does not exist", "export the policy with csi-export");
  }
  formats::Artifact out = Sim2SimIn(options, ReadDeployedWorld(config_path, options.rollout.robot, options.simulator));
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
