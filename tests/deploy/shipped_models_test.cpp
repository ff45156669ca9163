// Every shipped controller (models/NAME/, pipelines/models.mk) loads from its slim checkpoint,
// rolls out on its recorded robot, and its ONNX gives the checkpoint's actions along the way:
// one environment per skill, 40 steps from the default pose, every action within 1e-4.
#include <gtest/gtest.h>

#include <opencv2/dnn.hpp>

#include <cstdio>
#include <filesystem>

#include "env/env.h"
#include "features/features.h"
#include "policy/checkpoint.h"
#include "robot/robot_config.h"
#include "robot/robot_paths.h"

namespace csi {
namespace {

namespace fs = std::filesystem;

// The largest |ONNX - checkpoint| action over the rollout of the model in `dir`.
double LargestActionDifference(const fs::path& dir) {
  policy::Checkpoint checkpoint = policy::LoadCheckpoint((dir / "model.pt").string());
  const nlohmann::json& header = checkpoint.header;
  const robot::Robot robot = robot::LoadRobot(
      robot::RecordedRobotPath(header.at("robot").get<std::string>(), header.value("robot_config", std::string())), {}, false);
  const env::EnvOptions options = env::EnvOptionsFromJson(header.value("env", nlohmann::json::object()));
  const int labels = static_cast<int>(header.at("label_names").size());
  const int no = features::ObservationSize(robot, options.policy_linear_velocity), na = robot.model.nq();
  EXPECT_EQ(header.at("observation_size").get<int>(), no) << dir;
  std::vector<std::unique_ptr<env::Env>> envs;
  for (int l = 0; l < labels; ++l) {
    envs.push_back(std::make_unique<env::Env>(robot, nullptr, labels, options, 7 + l));
    envs.back()->set_label(l);
  }
  cv::dnn::Net net = cv::dnn::readNetFromONNX((dir / "policy.onnx").string());
  const torch::Tensor conditions =
      policy::PolicyInput(policy::LabelConditions(torch::arange(labels, torch::kLong), labels), header.value("blind_policy", false));
  torch::NoGradGuard no_grad;
  double largest = 0;
  for (int t = 0; t < 40; ++t) {
    torch::Tensor raw = torch::zeros({labels, no});
    for (int l = 0; l < labels; ++l) envs[l]->Observation(raw[l].data_ptr<float>());
    const torch::Tensor action = checkpoint.model->Mean(checkpoint.observations.Normalize(raw), conditions).contiguous();
    cv::Mat observations(labels, no, CV_32F, raw.data_ptr<float>()), skills = cv::Mat::zeros(labels, labels, CV_32F);
    for (int l = 0; l < labels; ++l) skills.at<float>(l, l) = 1.0f;
    net.setInput(observations.clone(), "observation");
    net.setInput(skills, "skill");
    const cv::Mat onnx = net.forward("action");
    EXPECT_EQ(onnx.total(), static_cast<size_t>(labels * na)) << dir;
    for (int l = 0; l < labels; ++l) {
      Eigen::VectorXd a(na);
      for (int k = 0; k < na; ++k) {
        a[k] = action[l][k].item<float>();
        largest = std::max(largest, std::abs(static_cast<double>(onnx.ptr<float>()[l * na + k]) - a[k]));
      }
      if (envs[l]->Step(a).terminated) envs[l]->Reset();
      envs[l]->set_label(l);
    }
  }
  return largest;
}

TEST(ShippedModels, EachOnnxGivesItsCheckpointsActionsAlongARollout) {
  const fs::path models = fs::path(CSI_SOURCE_DIR) / "models";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(models)) {
    if (!fs::exists(entry.path() / "model.pt")) continue;
    EXPECT_TRUE(fs::exists(entry.path() / "MODEL_CARD.md")) << entry.path() << " has no model card";
    const double largest = LargestActionDifference(entry.path());
    std::printf("%s: largest |ONNX - checkpoint| action %.2e over 40 steps of each skill\n", entry.path().filename().c_str(), largest);
    EXPECT_LE(largest, 1e-4) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 1) << "no shipped model under " << models;
}

}  // namespace
}  // namespace csi
