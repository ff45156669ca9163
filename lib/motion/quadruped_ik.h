// Quadruped retargeting after Peng et al. 2020 (motion_imitation): the root from the source's
// hips and shoulders, toe targets at the robot's hips plus the source's hip-to-toe vectors, one
// small inverse-kinematics problem per leg and frame, then a height offset to the ground.
#pragma once

#include "motion/robot_motion.h"
#include "motion/skeleton_map.h"
#include "motion/targets.h"

namespace csi::motion {

struct QuadrupedOptions {
  int iterations = 30;     // damped least-squares iterations per leg and frame
  double damping = 1e-3;
};

RobotMotion SolveQuadrupedIk(const robot::Robot& robot, const SkeletonMap& map, const Targets& targets, double fps,
                             const QuadrupedOptions& options, Quality* quality);

}  // namespace csi::motion
