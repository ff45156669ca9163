// Whether each skill moves as its label says: the mean root velocity in the heading frame
// (forward, lateral) and yaw rate of the policy under each commanded skill against the same
// means over that skill's reference clips, the fall rate, and how far stationary skills drift.
// Motion matching says which clip a trajectory resembles; this says whether it goes where the
// clip goes, at the clip's speed.
#pragma once

#include <nlohmann/json.hpp>

#include "formats/artifact.h"
#include "features/reference.h"

namespace csi::eval {

struct MotionTolerance {
  double relative = 0.25;     // |policy - reference| <= relative |reference| ...
  double speed = 0.1;         // ... or this many m/s where that is larger (references near zero)
  double yaw_rate = 0.1;      // the same floor for the yaw rate, rad/s
  double stand_radius = 0.3;  // stationary skills: mean largest distance from the start, m
  double settle_s = 0.5;      // steps this soon after a start, a reset or a label change are left out
  // The gait of a moving skill (issue "CSI itself carries the locomotion"): its joint swing at
  // least this share of its clips' and its cadence at most this multiple of theirs, so that a
  // shuffle sliding at the reference's speed fails. 0 switches either test off.
  double gait_amplitude = 0.6;
  double gait_cadence = 1.5;
};

// One mean of the three root rates over a set of discriminator states.
struct RootRates {
  double forward = 0, lateral = 0, yaw_rate = 0;
  long samples = 0;
};

// The means of v_r (x, y) and w_r (z) over the rows of `states` (ds floats each) that `use`
// selects, with the layout's offsets.
RootRates MeanRootRates(const std::vector<float>& states, int ds, const nlohmann::json& layout,
                        const std::vector<uint8_t>& use);

// The gait of a stretch of states (`rows` of ds floats, joint positions at q_offset):
// `amplitude`, the root mean square over the joints of each joint position's standard deviation
// (rad), and `cycles_per_s`, how often joint `joint` swings through its mean and back (sign
// changes beyond a hysteresis of a quarter of its own standard deviation, halved, per second).
// Root rates cannot tell a walk from a shuffle that slides at the same speed; these can: the
// shuffle's amplitude is a fraction of its references' and its rate a multiple.
struct Gait {
  double amplitude = 0, cycles_per_s = 0;
};
Gait MeasureGait(const float* states, int64_t rows, int ds, int q_offset, int joints, int joint, double fps);

// Whether a policy value is within tolerance of its reference: |p - r| <= max(relative |r|,
// floor). For |r| >= floor that also means the same sign.
bool WithinTolerance(double policy, double reference, double relative, double floor);
// How far inside that tolerance: 1 - |p - r| / max(relative |r|, floor), 1 on the reference, 0
// on the tolerance's edge, negative outside (-1: off by twice the tolerance). A skill's margin
// is its rates' (and a stationary skill's drift's, 1 - drift / stand_radius) smallest, so a
// checkpoint passing by 0.01 m/s can be told from one passing by 0.1.
double ToleranceMargin(double policy, double reference, double relative, double floor);

// {tolerance, fall_rate, falls, trajectories, skills: [{name, policy, reference, stationary,
// trajectories, fall_rate, drift_m (null without root_pos), ok: {forward, lateral, yaw_rate,
// drift, gait_amplitude, gait_cadence}, passed, margin (null when no step was commanded the
// skill), gait: {joint, amplitude: {policy, reference, ratio}, cycles_per_s: {policy,
// reference, ratio}}}], passed, margin (the skills' smallest; null when one is null)}. A
// trajectory falls when any of its steps terminated. The gait's policy side is the mean over the
// upright trajectories commanded the skill throughout (null when there are none), its reference
// side the mean over the skill's clips, and its joint the one that swings most in them. A moving
// skill is judged on it (ok.gait_amplitude, ok.gait_cadence; false without an upright
// trajectory; the cadence only where its clips swing through their mean at all); a stationary
// one is not (its clips' swing is noise).
nlohmann::json SkillMotionMetrics(const formats::Artifact& trajectories, const robot::Robot& robot,
                                  const features::ReferenceMotions& references, const MotionTolerance& tolerance);

}  // namespace csi::eval
