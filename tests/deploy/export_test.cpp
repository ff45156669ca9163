// csi-export's graphs compute what csi's own policy computes: the ONNX through OpenCV's DNN
// module and the TorchScript through torch::jit::load, on random raw observations of every
// skill, for each way a skill enters the policy (label encoder, one-hot, CALM latent, blind).
#include <gtest/gtest.h>

#include <opencv2/dnn.hpp>
#include <torch/script.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "deploy/deploy_config.h"
#include "deploy/exported_policy.h"
#include "deploy/onnx_summary.h"
#include "deploy/onnx_writer.h"
#include "deploy/torchscript_writer.h"
#include "robot/robot_config.h"

namespace csi::deploy {
namespace {

constexpr int64_t kLabels = 4;

struct Fixture {
  robot::Robot robot = robot::LoadRobot(std::string(CSI_SOURCE_DIR) + "/data/robots/bruce/bruce.yaml", {}, false);
  policy::Checkpoint checkpoint;
  int64_t no = 0, na = 0, skill_size = kLabels;

  // method: csi (label encoder), camp (one-hot straight in) or calm (a 16-D latent).
  explicit Fixture(const std::string& method, bool blind = false) {
    torch::manual_seed(11);
    na = robot.model.nq();
    no = 3 * na + 6;
    const bool calm = method == "calm";
    if (calm) skill_size = 16;
    checkpoint.model = policy::ActorCritic(no, skill_size, na, /*one_hot_conditions=*/method != "csi");
    // Weights large enough that every ReLU switches across the batch.
    torch::NoGradGuard no_grad;
    for (auto& p : checkpoint.model->parameters()) p.mul_(3.0);
    checkpoint.observations = policy::RunningNormalizer(no);
    checkpoint.observations.Update(torch::randn({500, no}) * 2.0 + 0.5);
    checkpoint.header = {{"method", method}, {"observation_size", no}, {"action_size", na},
                         {"label_names", {"a", "b", "c", "d"}}, {"blind_policy", blind},
                         {"env", {{"action_scale", 0.7}}}, {"robot", "bruce"}};
    if (calm) checkpoint.header["latent_size"] = skill_size;
  }

  // Observations that reach the normaliser's clamp in some entries.
  torch::Tensor Observations(int64_t rows) const { return torch::randn({rows, no}) * 6.0; }

  torch::Tensor Skill(int64_t rows, int64_t label) const {
    if (checkpoint.header["method"] == "calm") return torch::nn::functional::normalize(torch::randn({rows, skill_size}));
    return torch::one_hot(torch::full({rows}, label, torch::kLong), kLabels).to(torch::kFloat);
  }

  // What csi-rollout computes: normalise, the policy's mean, the env's PD targets.
  PolicyOutputs Csi(const torch::Tensor& o, torch::Tensor c) {
    torch::NoGradGuard no_grad;
    if (checkpoint.header["blind_policy"].get<bool>()) c = torch::zeros_like(c);
    torch::Tensor action = checkpoint.model->Mean(checkpoint.observations.Normalize(o), c);
    torch::Tensor pose = torch::from_blob(robot.DefaultPose().data(), {na}, torch::kDouble).to(torch::kFloat);
    return {action, pose + 0.7 * action};
  }
};

std::string TempPath(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

cv::Mat ToMat(const torch::Tensor& t) {
  torch::Tensor c = t.contiguous();
  return cv::Mat(static_cast<int>(c.size(0)), static_cast<int>(c.size(1)), CV_32F, c.data_ptr<float>()).clone();
}

torch::Tensor FromMat(const cv::Mat& m) {
  return torch::from_blob(const_cast<float*>(m.ptr<float>()), {m.size[0], m.size[1]}, torch::kFloat).clone();
}

double MaxAbs(const torch::Tensor& a, const torch::Tensor& b) { return (a - b).abs().max().item<double>(); }

void ExpectOnnxMatches(Fixture&& f, const std::string& name) {
  const ExportedPolicy policy = ExportPolicy(f.checkpoint, f.robot.DefaultPose());
  const std::string path = TempPath(name + ".onnx");
  WriteOnnx(policy, {{"csi_deploy_config", "format: csi-deploy\n"}}, "test", path);
  cv::dnn::Net net = cv::dnn::readNetFromONNX(path);
  for (int64_t label = 0; label < kLabels; ++label) {
    const torch::Tensor o = f.Observations(64), c = f.Skill(64, label);
    net.setInput(ToMat(o), kObservationInput);
    net.setInput(ToMat(c), kSkillInput);
    std::vector<cv::Mat> out;
    net.forward(out, std::vector<cv::String>{kActionOutput, kTargetsOutput});
    const PolicyOutputs expected = f.Csi(o, c);
    EXPECT_LT(MaxAbs(FromMat(out[0]), expected.action), 1e-4) << name << " skill " << label;
    EXPECT_LT(MaxAbs(FromMat(out[1]), expected.joint_targets), 1e-4) << name << " skill " << label;
    // The reference semantics agree with csi to the bit: the graph is what csi runs.
    const PolicyOutputs reference = Evaluate(policy, o, c);
    EXPECT_TRUE(torch::equal(reference.action, expected.action)) << name;
    // And the action is not trivially the same for every observation.
    EXPECT_GT(expected.action.std().item<double>(), 0.1);
  }
  std::filesystem::remove(path);
}

TEST(Export, OnnxMatchesCsiThroughTheLabelEncoder) { ExpectOnnxMatches(Fixture("csi"), "csi"); }
TEST(Export, OnnxMatchesCsiWithOneHotSkills) { ExpectOnnxMatches(Fixture("camp"), "camp"); }
TEST(Export, OnnxMatchesCsiWithCalmLatents) { ExpectOnnxMatches(Fixture("calm"), "calm"); }
TEST(Export, OnnxMatchesABlindPolicy) { ExpectOnnxMatches(Fixture("csi", /*blind=*/true), "blind"); }

TEST(Export, TorchScriptLoadsBackAndMatches) {
  Fixture f("csi");
  const std::string path = TempPath("csi_export_test.pt");
  WriteTorchScript(ExportPolicy(f.checkpoint, f.robot.DefaultPose()), {{"policy.yaml", "format: csi-deploy\n"}}, path);
  torch::jit::ExtraFilesMap extra{{"policy.yaml", ""}};
  torch::jit::Module module = torch::jit::load(path, c10::nullopt, extra);
  EXPECT_EQ(extra["policy.yaml"], "format: csi-deploy\n");
  for (int64_t label = 0; label < kLabels; ++label) {
    const torch::Tensor o = f.Observations(32), c = f.Skill(32, label);
    auto out = module.forward({o, c}).toTuple();
    const PolicyOutputs expected = f.Csi(o, c);
    EXPECT_LT(MaxAbs(out->elements()[0].toTensor(), expected.action), 1e-4);
    EXPECT_LT(MaxAbs(out->elements()[1].toTensor(), expected.joint_targets), 1e-4);
  }
  std::filesystem::remove(path);
}

TEST(Export, OnnxSummaryListsTheInterface) {
  Fixture f("csi");
  const std::string path = TempPath("csi_export_summary.onnx");
  WriteOnnx(ExportPolicy(f.checkpoint, f.robot.DefaultPose()), {{"csi_deploy_config", "x: 1\n"}}, "0.1", path);
  const OnnxSummary s = ReadOnnxSummary(path);
  EXPECT_EQ(s.opset, kOnnxOpset);
  EXPECT_EQ(s.producer, "csi-export");
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_EQ(s.inputs[0].name, kObservationInput);
  EXPECT_EQ(s.inputs[0].shape, (std::vector<std::string>{"batch", std::to_string(f.no)}));
  EXPECT_EQ(s.inputs[1].shape, (std::vector<std::string>{"batch", std::to_string(kLabels)}));
  ASSERT_EQ(s.outputs.size(), 2u);
  EXPECT_EQ(s.outputs[1].name, kTargetsOutput);
  ASSERT_EQ(s.metadata.size(), 1u);
  EXPECT_EQ(s.metadata[0].second, "x: 1\n");
  core::WriteFileAtomically(path, "not a model");
  EXPECT_THROW(ReadOnnxSummary(path), core::FormatError);
  std::filesystem::remove(path);
}

TEST(Export, ARobotOfAnotherSizeIsRefused) {
  Fixture f("csi");
  EXPECT_THROW(ExportPolicy(f.checkpoint, Eigen::VectorXd::Zero(f.na + 1)), core::FormatError);
}

TEST(Export, DeployConfigYamlRoundTripsNumbers) {
  const nlohmann::json json = {{"a", 0.1}, {"b", {1.0 / 3.0, -2.5e-7}}, {"c", nullptr}, {"d", "text: with colon"}};
  const YAML::Node node = YAML::Load(ToYaml(json));
  EXPECT_EQ(node["a"].as<double>(), 0.1);
  EXPECT_EQ(node["b"][0].as<double>(), 1.0 / 3.0);
  EXPECT_EQ(node["b"][1].as<double>(), -2.5e-7);
  EXPECT_TRUE(node["c"].IsNull());
  EXPECT_EQ(node["d"].as<std::string>(), "text: with colon");
}

}  // namespace
}  // namespace csi::deploy
