// Quality gates: checks that see wrong targets. The keypoint error measures how well the robot
// follows its targets, so a wrong axis, swapped sides or wrong units (all of which move the
// targets) pass it; each gate compares the retargeted motion with what a correct one must look
// like. Thresholds are fixed here and documented in docs/tools/csi-retarget.md ("Quality gates").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motion/robot_motion.h"
#include "motion/targets.h"

namespace csi::motion {

// root_tilt: the robot's root more than kTiltLimitRad from upright in more than this share of frames.
constexpr double kTiltLimitRad = 1.0471975511965976;  // 60 degrees
constexpr double kTiltedFractionMax = 0.5;
// feet_in_air: frames where the source stands on a foot (lowest floor joint within kGroundM of its
// floor) and no robot sole is within kGroundM of the ground, as a share of all frames.
constexpr double kGroundM = 0.05;
constexpr double kFeetInAirFractionMax = 0.5;
// height: the height extent (highest minus lowest) of the robot links the map drives over that of
// the source joints it names (scaled), medians over the clip; a robot's proportions differ from
// a person's or a dog's, so the band is wide: it catches units or scale off by a factor.
constexpr double kHeightRatioMin = 0.5, kHeightRatioMax = 2.0;
// mirror: frames whose source faces against the root target (Targets::facing_agreement < 0),
// as a share of the frames where it is measured: left and right swapped.
constexpr double kMirroredFractionMax = 0.5;
// joint_limits: a joint within kLimitMarginFraction of its range from a limit for longer than
// kSaturatedSpanS without a break: the solver is pinned against a limit, chasing a target
// the robot cannot reach.
constexpr double kLimitMarginFraction = 0.01;
constexpr double kSaturatedSpanS = 2.0;

struct GateResult {
  std::string name;       // root_tilt, feet_in_air, height, mirror, joint_limits
  bool checked = true;    // false: the map gives no way to measure it (e.g. mirror without feet)
  bool passed = true;
  double value = 0.0;     // the measured figure, in the threshold's units
  std::string threshold;  // e.g. "<= 0.5"
  std::string detail;     // one line: what was measured
  nlohmann::json ToJson() const;
};

std::vector<GateResult> CheckQualityGates(const robot::Robot& robot, const RobotMotion& motion, const Targets& targets);

// The names of the failed gates, comma-separated ("" when all passed).
std::string FailedGates(const std::vector<GateResult>& gates);

}  // namespace csi::motion
