// What the simulation tests share (simulation_test, mujoco_test): a shipped robot, and the start
// each world stands it up from.
#pragma once

#include <string>

#include "shipped_robot.h"
#include "sim/simulation.h"

namespace csi::sim {

using csi::testing::LoadShippedRobot;

// The default pose at rest, its feet 5 mm above the ground.
inline RobotState StandingStart(const robot::Robot& robot) {
  RobotState start;
  start.world_from_root.translation().z() = robot.config.base_height + 0.005;
  start.q = robot.DefaultPose();
  start.qd = Eigen::VectorXd::Zero(robot.model.nq());
  return start;
}

}  // namespace csi::sim
