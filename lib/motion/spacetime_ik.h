// Humanoid retargeting as one spacetime inverse-kinematics problem per clip: root pose and
// joint angles of every frame at once, Levenberg-Marquardt over a sparse (block-banded)
// Jacobian, normal equations factorised with CHOLMOD.
#pragma once

#include <string>

#include "motion/robot_motion.h"
#include "motion/skeleton_map.h"
#include "motion/targets.h"

namespace csi::motion {

struct SpacetimeOptions {
  int iterations = 12;          // LM iterations (after a per-frame start that finds the contacts)
  double keypoint = 1.0;        // weight per metre of keypoint error (times the map's weight)
  double root_rotation = 0.5;   // per radian of root orientation error
  double root_position = 0.2;   // per metre of root position error
  double posture = 0.02;        // per radian away from the default pose (resolves redundancy)
  double joint_limit = 20.0;    // per radian beyond a limit
  double acceleration = 2.0;    // per unit of second difference, referenced to 30 fps
  double ground = 20.0;         // per metre of sole penetration
  double contact = 3.0;         // per metre of contact-foot height and per-frame slide
  // Which feet are held in contact (their sole within `contact_height` of the ground and
  // slower than `contact_speed`, after the per-frame pass). The defaults suit a human-sized
  // step; a small robot turning on the spot lifts its feet less (a clip's `contact_height`).
  double contact_height = 0.03;  // m
  double contact_speed = 0.5;    // m/s

  static SpacetimeOptions WithIterations(int n) {
    SpacetimeOptions options;
    options.iterations = n;
    return options;
  }
};

// Empty when `options`' contact thresholds are usable (height in (0, 1) m, speed in (0, 10) m/s),
// else what is wrong, naming the option as csi-retarget and a manifest spell it.
std::string ContactThresholdProblem(const SpacetimeOptions& options);

// Solves the problem and returns the motion; `quality` gets the keypoint errors and the rest.
// Throws NumericalError when the factorisation fails or the result is not finite.
RobotMotion SolveSpacetimeIk(const robot::Robot& robot, const SkeletonMap& map, Targets targets, double fps,
                             const SpacetimeOptions& options, Quality* quality);

}  // namespace csi::motion
