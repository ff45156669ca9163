// Forward kinematics and frame Jacobians as free functions over RobotModel + RobotData.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "robot/robot_model.h"

namespace csi::robot {

// Scratch for one configuration: world_from_link per link, world_from_joint per joint.
struct RobotData {
  explicit RobotData(const RobotModel& model);
  std::vector<Eigen::Isometry3d> world_from_link;
  std::vector<Eigen::Isometry3d> world_from_joint;  // joint frame before the joint's motion
  Eigen::Isometry3d world_from_root = Eigen::Isometry3d::Identity();
};

// Fills `data` for root pose `world_from_root` and actuated joint positions q (size nq).
void ForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::Isometry3d& world_from_root,
                       const Eigen::VectorXd& q);

// 6 x nv Jacobian of the point `point_in_link` fixed to `link_idx`, after ForwardKinematics:
// rows 0-2 its world linear velocity, rows 3-5 the link's world angular velocity. With a floating
// base, columns 0-2 are the root origin's world linear velocity, 3-5 the root's world angular
// velocity, then one column per q; without, the q columns only.
Eigen::MatrixXd FrameJacobian(const RobotModel& model, const RobotData& data, int link_idx,
                              const Eigen::Vector3d& point_in_link);

// Axis-aligned world bounds of all geometry after ForwardKinematics: visuals where a link
// has them, else its collisions. Returns false when the robot has no geometry.
bool GeometryBounds(const RobotModel& model, const RobotData& data, Eigen::Vector3d* lower, Eigen::Vector3d* upper);

}  // namespace csi::robot
