#include "motion/quality_gates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace csi::motion {
namespace {

std::string Format(const char* format, double a, double b = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

GateResult Named(const std::string& name) {
  GateResult g;
  g.name = name;
  return g;
}

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

GateResult RootTilt(const RobotMotion& motion) {
  int tilted = 0;
  for (const auto& root : motion.world_from_root) {
    tilted += std::acos(std::clamp(root.linear()(2, 2), -1.0, 1.0)) > kTiltLimitRad;
  }
  GateResult g = Named("root_tilt");
  g.value = motion.num_frames() ? double(tilted) / motion.num_frames() : 0.0;
  g.passed = g.value <= kTiltedFractionMax;
  g.threshold = Format("<= %.2f", kTiltedFractionMax);
  g.detail = Format("root more than %.0f deg from upright in %.0f %% of frames", kTiltLimitRad * 180 / M_PI, 100 * g.value);
  return g;
}

GateResult FeetInAir(const robot::Robot& robot, const RobotMotion& motion, const Targets& targets) {
  auto heights = SoleHeights(robot, motion, FootSolePoints(robot));
  int in_air = 0, source_standing = 0;
  const int frames = std::min<int>(motion.num_frames(), targets.source_foot_height_m.size());
  for (int t = 0; t < frames; ++t) {
    double lowest = INFINITY;
    for (double h : heights[t]) lowest = std::min(lowest, h);
    bool standing = targets.source_foot_height_m[t] <= kGroundM;
    source_standing += standing;
    in_air += standing && lowest > kGroundM;
  }
  GateResult g = Named("feet_in_air");
  g.value = frames ? double(in_air) / frames : 0.0;
  g.passed = g.value <= kFeetInAirFractionMax;
  g.threshold = Format("<= %.2f", kFeetInAirFractionMax);
  g.detail = Format("no robot foot on the ground while the source stands in %.0f %% of frames (the source stands in %.0f %%)",
                    100 * g.value, frames ? 100.0 * source_standing / frames : 0.0);
  return g;
}

GateResult Height(const robot::Robot& robot, const RobotMotion& motion, const Targets& targets) {
  robot::RobotData data(robot.model);
  std::vector<double> extents;
  for (int t = 0; t < motion.num_frames(); ++t) {
    robot::ForwardKinematics(robot.model, data, motion.world_from_root[t], motion.q[t]);
    double lowest = INFINITY, highest = -INFINITY;
    for (int l : targets.mapped_links) {
      lowest = std::min(lowest, data.world_from_link[l].translation().z());
      highest = std::max(highest, data.world_from_link[l].translation().z());
    }
    extents.push_back(highest - lowest);
  }
  double robot_extent = Median(extents), source_extent = Median(targets.source_extent_m);
  GateResult g = Named("height");
  g.value = source_extent > 0 ? robot_extent / source_extent : INFINITY;
  g.passed = g.value >= kHeightRatioMin && g.value <= kHeightRatioMax;
  g.threshold = Format("%.1f..%.1f", kHeightRatioMin, kHeightRatioMax);
  g.detail = Format("robot %.2f m tall against the scaled source's %.2f m", robot_extent, source_extent);
  return g;
}

GateResult Mirror(const Targets& targets) {
  int measured = 0, mirrored = 0;
  for (double c : targets.facing_agreement) {
    if (std::isnan(c)) continue;
    ++measured;
    mirrored += c < 0;
  }
  GateResult g = Named("mirror");
  g.threshold = Format("<= %.2f", kMirroredFractionMax);
  if (measured == 0) {
    g.checked = false;
    g.detail = "not measured: the map names no feet ([ankle, toe] pairs)";
    return g;
  }
  g.value = double(mirrored) / measured;
  g.passed = g.value <= kMirroredFractionMax;
  g.detail = Format("the source faces against the root target (left and right swapped) in %.0f %% of frames", 100 * g.value);
  return g;
}

GateResult JointLimits(const robot::Robot& robot, const RobotMotion& motion) {
  GateResult g = Named("joint_limits");
  g.threshold = Format("<= %.1f s", kSaturatedSpanS);
  int worst_joint = -1, worst_span = 0;
  for (int i = 0; i < robot.model.nq(); ++i) {
    const auto& limits = robot.model.actuated_joint(i).limits;
    if (!limits.has_position_limits || !(limits.upper > limits.lower)) continue;
    const double margin = kLimitMarginFraction * (limits.upper - limits.lower);
    int span = 0;
    for (int t = 0; t < motion.num_frames(); ++t) {
      double q = motion.q[t][i];
      span = q <= limits.lower + margin || q >= limits.upper - margin ? span + 1 : 0;
      if (span > worst_span) worst_span = span, worst_joint = i;
    }
  }
  g.value = motion.fps > 0 ? worst_span / motion.fps : 0.0;
  g.passed = g.value <= kSaturatedSpanS;
  g.detail = worst_joint < 0 ? "no joint reaches a limit"
                             : robot.model.actuated_joint(worst_joint).name +
                                   Format(" at a limit for %.2f s without a break", g.value);
  return g;
}

}  // namespace

nlohmann::json GateResult::ToJson() const {
  nlohmann::json j = {{"name", name}, {"checked", checked}, {"passed", passed}, {"threshold", threshold}, {"detail", detail}};
  j["value"] = std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
  return j;
}

std::vector<GateResult> CheckQualityGates(const robot::Robot& robot, const RobotMotion& motion, const Targets& targets) {
  return {RootTilt(motion), FeetInAir(robot, motion, targets), Height(robot, motion, targets), Mirror(targets),
          JointLimits(robot, motion)};
}

std::string FailedGates(const std::vector<GateResult>& gates) {
  std::string failed;
  for (const auto& g : gates) {
    if (g.checked && !g.passed) failed += (failed.empty() ? "" : ", ") + g.name;
  }
  return failed;
}

}  // namespace csi::motion
