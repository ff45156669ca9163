// The discriminator state s = {h, R_r, v_r, w_r, q, qd, p_ee} and the policy observation
// {a_(t-1), v_r, w_r, g_proj, q, qd}, computed by one function each from a common kinematic state,
// whether it comes from the simulator or from a reference motion.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <vector>

#include "robot/robot_config.h"

namespace csi::features {

// A robot's kinematic state; end-effectors in the world frame (ne x 3).
struct KinematicState {
  Eigen::Isometry3d world_from_root = Eigen::Isometry3d::Identity();
  Eigen::Vector3d root_lin_vel = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d root_ang_vel = Eigen::Vector3d::Zero();  // world
  Eigen::VectorXd q, qd;
  std::vector<Eigen::Vector3d> ee_pos;
};

// Where a fixed-base robot is mounted in the environments: its standing root height plus 5 mm,
// so the feet clear the ground; also the root of its reference frames.
double MountHeight(const robot::Robot& robot);

// Sizes: ds = 1 + 6 + 3 + 3 + 2 nq + 3 ne; no = nq + 3 + 3 + 3 + nq + nq.
int DiscriminatorStateSize(const robot::Robot& robot);
// `linear_velocity` false: the estimator-free observation (csi-train --estimator_free), without
// v_r, which no robot measures directly: no - 3 values.
int ObservationSize(const robot::Robot& robot, bool linear_velocity = true);
// The trajectories artifact's `state_layout`: [{name, offset, size}] of s.
nlohmann::json StateLayout(const robot::Robot& robot);

// The heading frame: yaw of the root about world Z (the frame v_r and w_r are expressed in).
Eigen::Matrix3d HeadingFrame(const Eigen::Matrix3d& world_from_root);

// s: root height; the root rotation with its heading removed as 6-D tangent-normal (its x and z
// axes); root linear and angular velocity in the heading frame; q; qd; end-effectors in the
// root frame. Writes DiscriminatorStateSize floats.
void DiscriminatorState(const robot::Robot& robot, const KinematicState& state, float* out);

// o: previous action, v_r and w_r (heading frame), gravity in the root frame, q, qd. The
// paper's s_propri is {v_r, g_pro, q, qd}; w_r (what an IMU's gyro measures) is ours: without
// it the policy and its critic cannot tell how fast the robot turns, so the yaw half of the
// skill-velocity reward is noise to them, and BRUCE's turn in place never turned (docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md).
void PolicyObservation(const robot::Robot& robot, const KinematicState& state, const Eigen::VectorXd& previous_action,
                       float* out, bool linear_velocity = true);

// PolicyObservation's fields in order, [{name, offset, size}]: previous_action,
// root_linear_velocity, root_angular_velocity, projected_gravity, joint_positions,
// joint_velocities (the deploy config describes each; csi-train's observation noise names them).
nlohmann::json ObservationLayout(const robot::Robot& robot, bool linear_velocity = true);

// End-effector world positions from the root pose and q (forward kinematics).
std::vector<Eigen::Vector3d> EndEffectorPositions(const robot::Robot& robot, const Eigen::Isometry3d& world_from_root,
                                                  const Eigen::VectorXd& q);

}  // namespace csi::features
