// onnx-drive: runs an exported controller (csi-export's policy.onnx) on the simulated robot
// using only what a deployer has: the ONNX file, its deploy config (policy.yaml) and the robot's
// model. The observation is assembled here from the config's documented layout, the graph runs
// in OpenCV's DNN module, and its joint targets go to a PD loop at the config's rates. The robot
// starts standing in the default pose, as on hardware; one row per control step is written:
//   step, root x, y, z (m), then q in the config's joint order (rad).
// csi-rollout --default_start --schedule list --labels K records the same trajectory from the
// checkpoint (tests/tools/csi_export_test.sh compares the two).
//
//   onnx-drive policy.onnx policy.yaml data/robots/bruce/bruce.yaml --skill "Walk Forward" --steps 200 -o drive.csv
#include <opencv2/dnn.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robot/robot_config.h"
#include "sim/simulation.h"

namespace {

struct Args {
  std::string policy, config, robot, skill, output;
  int steps = 200;
};

// A whole positive number, or an error naming the value (std::stoi would take "12abc" as 12 and
// say only "stoi" for "abc").
int StepCount(const std::string& text) {
  size_t used = 0;
  int steps = 0;
  try {
    steps = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || steps < 1) {
    throw std::invalid_argument("--steps '" + text + "' is not a whole number of steps >= 1");
  }
  return steps;
}

Args ParseArgs(int argc, char** argv) {
  Args a;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--skill") a.skill = value();
    else if (arg == "--steps") a.steps = StepCount(value());
    else if (arg == "-o") a.output = value();
    else positional.push_back(arg);
  }
  if (positional.size() != 3 || a.output.empty() || a.steps < 1) {
    throw std::invalid_argument("usage: onnx-drive POLICY.onnx POLICY.yaml ROBOT.yaml [--skill NAME|INDEX] [--steps N] -o OUT.csv");
  }
  a.policy = positional[0];
  a.config = positional[1];
  a.robot = positional[2];
  return a;
}

// The skill's one-hot row; by name or index, the first skill when none is given.
std::vector<float> SkillRow(const YAML::Node& config, const std::string& skill) {
  if (config["skill_input"].as<std::string>() != "one_hot") {
    throw std::invalid_argument("this example commands one-hot skills; the policy takes a CALM latent");
  }
  const YAML::Node skills = config["skills"];
  std::vector<float> row(skills.size(), 0.0f);
  for (size_t i = 0; i < skills.size(); ++i) {
    if (skill.empty() || skills[i]["name"].as<std::string>() == skill || std::to_string(i) == skill) {
      row[i] = 1.0f;
      return row;
    }
  }
  throw std::invalid_argument("skill '" + skill + "' is not in the deploy config's skills");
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

int Run(const Args& a) {
  const YAML::Node config = YAML::LoadFile(a.config);
  cv::dnn::Net net = cv::dnn::readNetFromONNX(a.policy);
  csi::robot::Robot robot = csi::robot::LoadRobot(a.robot, {}, false);
  // The deploy config is the authority on joints, gains, limits and rates.
  const YAML::Node joints = config["joints"];
  if (static_cast<int>(joints.size()) != robot.model.nq()) throw std::invalid_argument("the config's joints do not match the robot");
  for (size_t q = 0; q < joints.size(); ++q) {
    csi::robot::JointConfig& j = robot.config.joints[q];
    if (joints[q]["name"].as<std::string>() != j.name) throw std::invalid_argument("joint " + std::to_string(q) + " is not " + j.name);
    j.kp = joints[q]["kp"].as<double>();
    j.kd = joints[q]["kd"].as<double>();
    j.default_pos = joints[q]["default_position"].as<double>();
    if (joints[q]["torque_limit"].IsScalar()) j.torque_limit = joints[q]["torque_limit"].as<double>();
  }
  csi::sim::SimOptions sim;
  sim.physics_dt = config["control"]["physics_dt"].as<double>();
  sim.physics_steps_per_control = config["control"]["pd_steps_per_policy_step"].as<int>();
  sim.friction = config["simulation"]["friction"].as<double>();
  sim.armature = config["simulation"]["armature"].as<double>();
  sim.self_collision = config["simulation"]["self_collision"].as<bool>();
  csi::sim::Simulation simulation(robot, sim);
  csi::sim::RobotState start;
  start.world_from_root.translation().z() = config["simulation"]["start_height"].as<double>();
  start.q = robot.DefaultPose();
  start.qd = Eigen::VectorXd::Zero(robot.model.nq());
  simulation.SetState(start);

  const int nq = robot.model.nq();
  bool linear_velocity = false;
  for (const auto& field : config["observation"]["fields"]) {
    linear_velocity = linear_velocity || field["name"].as<std::string>() == "root_linear_velocity";
  }
  std::vector<float> skill = SkillRow(config, a.skill), previous_action(nq, 0.0f);
  // Rows are kept in memory and written once the whole drive succeeded: a failing drive leaves
  // no file, not even a partial .tmp.
  std::ostringstream out;
  for (int t = 0; t < a.steps; ++t) {
    const csi::sim::RobotState s = simulation.GetState();
    out << t;
    for (int k = 0; k < 3; ++k) out << ',' << std::to_string(s.world_from_root.translation()[k]);
    for (int q = 0; q < nq; ++q) out << ',' << std::to_string(s.q[q]);
    out << '\n';
    std::vector<float> o = Observation(s, previous_action, linear_velocity);
    net.setInput(cv::Mat(1, static_cast<int>(o.size()), CV_32F, o.data()).clone(), "observation");
    net.setInput(cv::Mat(1, static_cast<int>(skill.size()), CV_32F, skill.data()).clone(), "skill");
    std::vector<cv::Mat> outputs;
    net.forward(outputs, std::vector<cv::String>{"action", "joint_targets"});
    Eigen::VectorXd targets(nq);
    for (int q = 0; q < nq; ++q) {
      previous_action[q] = outputs[0].ptr<float>()[q];
      targets[q] = outputs[1].ptr<float>()[q];
    }
    if (!simulation.Step(targets)) throw std::runtime_error("the simulation blew up at step " + std::to_string(t));
  }
  const std::string tmp = a.output + ".tmp";
  std::ofstream file(tmp);
  file << out.str();
  file.close();
  if (!file || std::rename(tmp.c_str(), a.output.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + a.output);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(ParseArgs(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::cerr << "onnx-drive: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "onnx-drive: error: " << e.what() << "\n";
    return 1;
  }
}
