// The robot .yaml beside each URDF: actuated joint order, PD gains, torque limits, default pose,
// end-effectors, feet, termination contacts and the left/right mirror map.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace csi::robot {

struct JointConfig {
  std::string name;
  double kp = 0.0;             // N m / rad
  double kd = 0.0;             // N m s / rad
  double torque_limit = 0.0;   // N m; 0 takes the URDF effort limit
  double default_pos = 0.0;    // rad, the default (standing) pose
  std::string mirror;          // joint that plays this one's role on the other side (itself if central)
  int mirror_sign = 1;         // q_mirror = mirror_sign * q under the sagittal (x-z plane) reflection
};

// What makes a joint's gains, torque limit or default no motor's ("joint 'x' has kp nan,
// expected in [0, 1e+06]"), or "" when they hold: robot yamls and deploy configs are read by it.
std::string JointValuesProblem(const JointConfig& joint);

struct EndEffectorConfig {
  std::string name;            // "left_foot"
  std::string link;            // URDF link it is fixed to
  Eigen::Vector3d offset_in_link = Eigen::Vector3d::Zero();
  std::string mirror;          // the end-effector on the other side (itself if central)
};

struct RobotConfig {
  std::string yaml_path;                   // empty when loaded from a bare URDF
  std::string name;
  std::string urdf;                        // resolved path (the yaml's `urdf:` is relative to the yaml)
  std::vector<std::string> package_paths;  // resolved, searched before --package_path
  bool floating_base = true;
  double base_height = 0.0;                // root height above the ground in the default pose, m
  std::vector<JointConfig> joints;         // q order
  std::vector<EndEffectorConfig> end_effectors;
  std::vector<std::string> feet;           // end-effector names that touch the ground when walking
  std::vector<std::string> termination_contacts;  // links whose ground contact ends an episode
};

// Where a shipped robot's yaml lies: data/robots/NAME/NAME.yaml under the working directory, or
// else under the source tree this build came from (the default of every tool's --robot, from
// the robot name an artifact or checkpoint records; tools run from any directory).
std::string ShippedRobotPath(const std::string& name);

// Parses a robot yaml; FormatError (exit 4) on a bad key or value, InputError when missing.
RobotConfig LoadRobotConfig(const std::string& path);

struct Robot {
  RobotModel model;
  RobotConfig config;
  Eigen::VectorXd DefaultPose() const;
  // The torque limit the PD loop clamps joint q to: the yaml's, else the URDF effort limit, else
  // +infinity (N m).
  double TorqueLimit(int q) const;
  int EndEffectorIndex(const std::string& name) const;  // -1 when absent
};

// Loads a robot from its .yaml (which names the URDF) or from a .urdf (using NAME.yaml beside it
// when present, else every movable joint actuated with zero gains). Cross-checks the yaml
// against the URDF: FormatError naming the first mismatch.
Robot LoadRobot(const std::string& path, const std::vector<std::string>& package_paths, bool load_meshes = true);

// Mirror-map entries whose sign disagrees with the geometry at the zero pose: a revolute joint
// with world axis a mirrors onto a joint with axis +-M a (M = diag(1, -1, 1)) and sign -(a_m . M a).
std::vector<std::string> MirrorProblems(const Robot& robot);

}  // namespace csi::robot
