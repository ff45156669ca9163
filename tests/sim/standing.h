// What the simulation tests share (simulation_test, mujoco_test): a shipped robot, and the start
// each world stands it up from.
#pragma once

#include <string>

#include "robot/robot_config.h"
#include "sim/simulation.h"
#include "test_util.h"

namespace csi::sim {

inline robot::Robot LoadShippedRobot(const std::string& name) {
  return robot::LoadRobot(csi::testing::SourcePath("data/robots/" + name + "/" + name + ".yaml"), {}, false);
}

// The default pose at rest, its feet 5 mm above the ground.
inline RobotState StandingStart(const robot::Robot& robot) {
  RobotState start;
  start.world_from_root.translation().z() = robot.config.base_height + 0.005;
  start.q = robot.DefaultPose();
  start.qd = Eigen::VectorXd::Zero(robot.model.nq());
  return start;
}

}  // namespace csi::sim
