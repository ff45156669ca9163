// onnx-drive: runs an exported controller (csi-export's policy.onnx) on the simulated robot
// using only what a deployer has: the ONNX file, its deploy config (policy.yaml) and the robot's
// model. The observation is assembled here from the config's documented layout, the graph runs
// in OpenCV's DNN module, and its joint targets go to a PD loop at the config's rates. The robot
// starts standing in the default pose, as on hardware; one row per control step is written:
//   step, root x, y, z (m), then q in the config's joint order (rad).
// csi-rollout --default_start --schedule list --labels K records the same trajectory from the
// checkpoint (tests/tools/csi_export_test.sh compares the two). The deploy config is read, every
// value checked, by csi::deploy::ReadDeployedWorld (as csi-sim2sim reads it), and errors leave
// through csi's one wrapper: exit codes as docs/errors.md documents them, no partial file.
//
//   onnx-drive policy.onnx policy.yaml data/robots/bruce/bruce.yaml --skill "Walk Forward" --steps 200 -o drive.csv
#include <opencv2/dnn.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run_tool.h"
#include "deploy/deployed_world.h"
#include "sim/simulation.h"

namespace {

struct Args {
  std::string policy, config, robot, skill, output;
  int steps = 200;
};

// The skill's one-hot row; by name or index, the first skill when none is given.
std::vector<float> SkillRow(const std::vector<std::string>& skills, const std::string& skill) {
  std::vector<float> row(skills.size(), 0.0f);
  for (size_t i = 0; i < skills.size(); ++i) {
    if (skill.empty() || skills[i] == skill || std::to_string(i) == skill) {
      row[i] = 1.0f;
      return row;
    }
  }
  throw csi::core::UsageError("--skill '" + skill + "' is not in the deploy config's skills", "pass a skill name or index from policy.yaml's skills");
}

// The observation of the deploy config's layout: previous action, root linear (unless the layout
// is the estimator-free one, without root_linear_velocity) and angular velocity in the heading
// frame, gravity in the root frame, joint positions, joint velocities.
std::vector<float> Observation(const csi::sim::RobotState& s, const std::vector<float>& previous_action, bool linear_velocity) {
  const Eigen::Matrix3d& r = s.world_from_root.linear();
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const Eigen::Matrix3d heading = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d v = heading.transpose() * s.root_lin_vel, w = heading.transpose() * s.root_ang_vel;
  const Eigen::Vector3d gravity = r.transpose() * Eigen::Vector3d(0, 0, -1);
  std::vector<float> o(previous_action);
  if (linear_velocity) {
    for (int i = 0; i < 3; ++i) o.push_back(static_cast<float>(v[i]));
  }
  for (int i = 0; i < 3; ++i) o.push_back(static_cast<float>(w[i]));
  for (int i = 0; i < 3; ++i) o.push_back(static_cast<float>(gravity[i]));
  for (int i = 0; i < s.q.size(); ++i) o.push_back(static_cast<float>(s.q[i]));
  for (int i = 0; i < s.qd.size(); ++i) o.push_back(static_cast<float>(s.qd[i]));
  return o;
}

void Run(const Args& a) {
  if (!std::filesystem::is_regular_file(a.policy)) throw csi::core::InputError("'" + a.policy + "' does not exist", "export the policy with csi-export");
  csi::deploy::DeployedWorld world = csi::deploy::ReadDeployedWorld(a.config, a.robot, "bullet");
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromONNX(a.policy);
  } catch (const cv::Exception& e) {
    throw csi::core::FormatError("OpenCV cannot read '" + a.policy + "' as ONNX: " + e.msg, "export it again with csi-export");
  }
  const int nq = world.robot.model.nq();
  const std::vector<float> skill = SkillRow(world.skills, a.skill);
  csi::sim::Simulation simulation(world.robot, world.env.sim);
  csi::sim::RobotState start;
  start.world_from_root.translation().z() = world.start_height;
  start.q = world.robot.DefaultPose();
  start.qd = Eigen::VectorXd::Zero(nq);
  simulation.SetState(start);

  std::vector<float> previous_action(nq, 0.0f);
  // The layout assembled here against csi's (features::ObservationSize, through the config
  // reader): the robot and the config fix it, so once before any step is enough.
  const size_t observation_size = Observation(start, previous_action, world.env.policy_linear_velocity).size();
  if (observation_size != static_cast<size_t>(world.observation_size)) {
    throw csi::core::FormatError("onnx-drive assembles " + std::to_string(observation_size) + " observation values, the deploy config's layout has " +
                                     std::to_string(world.observation_size),
                                 "build onnx-drive from the csi that exported the policy");
  }
  // Rows are kept in memory and written once the whole drive succeeded: a failing drive leaves
  // no file, not even a partial .tmp.
  std::ostringstream out;
  for (int t = 0; t < a.steps; ++t) {
    const csi::sim::RobotState s = simulation.GetState();
    out << t;
    for (int k = 0; k < 3; ++k) out << ',' << std::to_string(s.world_from_root.translation()[k]);
    for (int q = 0; q < nq; ++q) out << ',' << std::to_string(s.q[q]);
    out << '\n';
    std::vector<float> o = Observation(s, previous_action, world.env.policy_linear_velocity);
    std::vector<cv::Mat> outputs;
    try {
      net.setInput(cv::Mat(1, static_cast<int>(o.size()), CV_32F, o.data()).clone(), "observation");
      net.setInput(cv::Mat(1, static_cast<int>(skill.size()), CV_32F, const_cast<float*>(skill.data())).clone(), "skill");
      net.forward(outputs, std::vector<cv::String>{"action", "joint_targets"});
    } catch (const cv::Exception& e) {
      throw csi::core::FormatError("'" + a.policy + "' does not run on this deploy config's inputs: " + e.msg,
                                   "pass the policy.onnx the config was exported with");
    }
    if (outputs.size() != 2 || outputs[0].total() != static_cast<size_t>(nq) || outputs[1].total() != static_cast<size_t>(nq)) {
      throw csi::core::FormatError("'" + a.policy + "' does not give " + std::to_string(nq) + " actions and joint targets",
                                   "pass the policy.onnx the config was exported with");
    }
    Eigen::VectorXd targets(nq);
    for (int q = 0; q < nq; ++q) {
      previous_action[q] = outputs[0].ptr<float>()[q];
      targets[q] = outputs[1].ptr<float>()[q];
      if (!std::isfinite(previous_action[q]) || !std::isfinite(targets[q])) {
        throw csi::core::FormatError("'" + a.policy + "' gives a non-finite action at step " + std::to_string(t), "export it again with csi-export");
      }
    }
    if (!simulation.Step(targets)) throw csi::core::FormatError("the simulation blew up at step " + std::to_string(t), "check the deploy config's gains and rates");
  }
  csi::core::WriteFileAtomically(a.output, out.str());
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  return csi::core::RunTool(
      argc, argv, {"onnx-drive", "Drive the Bullet robot with an exported policy.onnx and its policy.yaml alone: one CSV row per control step"},
      [&](CLI::App& app) {
        app.add_option("policy", a.policy, "policy.onnx of csi-export")->required();
        app.add_option("deploy_yaml", a.config, "its deploy config (policy.yaml)")->required();
        app.add_option("robot", a.robot, "the robot's yaml (data/robots/NAME/NAME.yaml)")->required();
        app.add_option("--skill", a.skill, "the skill commanded, by name or index (default: the first)");
        app.add_option("--steps", a.steps, "control steps to drive")->check(CLI::Range(1, 10000000));
        app.add_option("-o", a.output, "the CSV written: step, root x y z (m), q in the config's joint order (rad)")->required();
      },
      [&] { Run(a); });
}
