#include "eval/skill_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"

namespace csi::eval {
namespace {

int SegmentOffset(const nlohmann::json& layout, const std::string& name) {
  for (const auto& segment : layout) {
    if (segment.value("name", std::string()) == name) return segment["offset"].get<int>();
  }
  throw core::FormatError("the state layout has no '" + name + "' segment", "roll out with this csi version");
}

nlohmann::json RatesJson(const RootRates& r) {
  return {{"forward", r.forward}, {"lateral", r.lateral}, {"yaw_rate", r.yaw_rate}, {"samples", r.samples}};
}

// Mean and variance of each joint position over the rows `use` selects (every row without it).
struct JointMoments {
  std::vector<double> mean, variance;
};
JointMoments MomentsOf(const float* states, int64_t rows, int ds, int q_offset, int joints,
                       const uint8_t* use = nullptr) {
  JointMoments m{std::vector<double>(joints, 0.0), std::vector<double>(joints, 0.0)};
  long count = 0;
  for (int64_t r = 0; r < rows; ++r) {
    if (use && !use[r]) continue;
    for (int j = 0; j < joints; ++j) {
      const double x = states[r * ds + q_offset + j];
      m.mean[j] += x;
      m.variance[j] += x * x;
    }
    ++count;
  }
  for (int j = 0; j < joints && count > 0; ++j) {
    m.mean[j] /= count;
    m.variance[j] = std::max(0.0, m.variance[j] / count - m.mean[j] * m.mean[j]);
  }
  return m;
}

}  // namespace

RootRates MeanRootRates(const std::vector<float>& states, int ds, const nlohmann::json& layout,
                        const std::vector<uint8_t>& use) {
  const int v = SegmentOffset(layout, "v_r"), w = SegmentOffset(layout, "w_r");
  RootRates r;
  double f = 0, l = 0, y = 0;
  for (size_t row = 0; row < use.size(); ++row) {
    if (!use[row]) continue;
    const float* s = &states[row * ds];
    f += s[v];
    l += s[v + 1];
    y += s[w + 2];
    ++r.samples;
  }
  if (r.samples > 0) {
    r.forward = f / r.samples;
    r.lateral = l / r.samples;
    r.yaw_rate = y / r.samples;
  }
  return r;
}

Gait MeasureGait(const float* states, int64_t rows, int ds, int q_offset, int joints, int joint, double fps) {
  Gait gait;
  if (rows < 2) return gait;
  const JointMoments moments = MomentsOf(states, rows, ds, q_offset, joints);
  double variance_sum = 0;
  for (double v : moments.variance) variance_sum += v;
  const double joint_mean = moments.mean[joint], joint_std = std::sqrt(moments.variance[joint]);
  gait.amplitude = std::sqrt(variance_sum / joints);
  // Sign changes of the joint's deviation from its mean, each counted once the deviation has
  // passed the hysteresis on the other side (so that noise around the mean does not count).
  const double band = 0.25 * joint_std;
  int side = 0;
  long changes = 0;
  for (int64_t r = 0; r < rows && joint_std > 0; ++r) {
    const double d = states[r * ds + q_offset + joint] - joint_mean;
    const int now = d > band ? 1 : d < -band ? -1 : 0;
    if (now != 0 && side != 0 && now != side) ++changes;
    if (now != 0) side = now;
  }
  gait.cycles_per_s = 0.5 * changes / (rows / fps);
  return gait;
}

bool WithinTolerance(double policy, double reference, double relative, double floor) {
  return std::abs(policy - reference) <= std::max(relative * std::abs(reference), floor);
}

double ToleranceMargin(double policy, double reference, double relative, double floor) {
  return 1.0 - std::abs(policy - reference) / std::max(relative * std::abs(reference), floor);
}

nlohmann::json SkillMotionMetrics(const formats::Artifact& trajectories, const robot::Robot& robot,
                                  const features::ReferenceMotions& references, const MotionTolerance& tol) {
  const nlohmann::json layout = features::StateLayout(robot);
  const int ds = features::DiscriminatorStateSize(robot);
  const int labels = static_cast<int>(references.label_names().size());
  const auto& shape = trajectories.Get("states").shape;
  const int64_t n = shape[0], steps = shape[1];
  const std::vector<float> states = trajectories.Get("states").Values<float>();
  const auto commanded = trajectories.Get("labels").Values<int32_t>();
  const auto terminated = trajectories.Get("terminated").Values<bool>();
  const bool has_root = trajectories.Has("root_pos");
  const std::vector<float> root = has_root ? trajectories.Get("root_pos").Values<float>() : std::vector<float>();
  const double fps = trajectories.meta().value("fps", 50.0);
  const int settle = static_cast<int>(std::lround(tol.settle_s * fps));
  const int q_offset = SegmentOffset(layout, "q"), nq = robot.model.nq();
  const std::vector<std::string> joint_names = robot.model.ActuatedJointNames();

  // Reference rates of each skill over every frame of its clips.
  std::vector<float> ref_states(references.frames().size() * ds);
  for (size_t f = 0; f < references.frames().size(); ++f) {
    features::DiscriminatorState(robot, references.frames()[f], &ref_states[f * ds]);
  }
  nlohmann::json skills = nlohmann::json::array();
  // A policy step counts for its commanded skill once `settle` steps have passed since the
  // trajectory's start, its last label change or its last reset (after a fall).
  std::vector<uint8_t> settled(static_cast<size_t>(n * steps), 0);
  std::vector<uint8_t> fell(n, 0);
  for (int64_t i = 0; i < n; ++i) {
    int64_t segment_start = 0;
    for (int64_t t = 0; t < steps; ++t) {
      const int64_t k = i * steps + t;
      if (t > 0 && (commanded[k] != commanded[k - 1] || terminated[k - 1])) segment_start = t;
      settled[k] = !terminated[k] && t - segment_start >= settle;
      fell[i] = fell[i] || terminated[k];
    }
  }
  long falls = 0;
  for (uint8_t f : fell) falls += f;
  bool all_passed = true;
  double all_margin = std::numeric_limits<double>::infinity();
  bool every_skill_measured = true;
  for (int l = 0; l < labels; ++l) {
    std::vector<uint8_t> ref_use(references.frames().size(), 0);
    for (const auto& clip : references.clips()) {
      if (clip.label != l) continue;
      for (int f = clip.start; f < clip.start + clip.length; ++f) ref_use[f] = 1;
    }
    const RootRates reference = MeanRootRates(ref_states, ds, layout, ref_use);
    std::vector<uint8_t> use(settled.size(), 0);
    for (size_t k = 0; k < use.size(); ++k) use[k] = settled[k] && commanded[k] == l;
    const RootRates policy = MeanRootRates(states, ds, layout, use);
    // Trajectories commanded this skill throughout: their falls and, for a stationary skill,
    // the largest horizontal distance of the root from where it started.
    long count = 0, skill_falls = 0, measured = 0;
    double drift = 0;
    for (int64_t i = 0; i < n; ++i) {
      bool constant = true;
      for (int64_t t = 0; t < steps && constant; ++t) constant = commanded[i * steps + t] == l;
      if (!constant) continue;
      ++count;
      skill_falls += fell[i];
      if (!has_root || fell[i]) continue;
      const float* start = &root[i * steps * 3];
      double largest = 0;
      for (int64_t t = 0; t < steps; ++t) {
        const float* p = &root[(i * steps + t) * 3];
        largest = std::max(largest, std::hypot(double(p[0] - start[0]), double(p[1] - start[1])));
      }
      drift += largest;
      ++measured;
    }
    // The gait: the reference's per clip (a clip's own mean, not the skill's), the policy's per
    // upright trajectory commanded the skill throughout, after the settling steps.
    const std::vector<double> spread =
        MomentsOf(ref_states.data(), int64_t(ref_use.size()), ds, q_offset, nq, ref_use.data()).variance;
    const int swing_joint = static_cast<int>(std::max_element(spread.begin(), spread.end()) - spread.begin());
    Gait reference_gait, policy_gait;
    long reference_clips = 0, policy_trajectories = 0;
    for (const auto& clip : references.clips()) {
      if (clip.label != l) continue;
      const Gait g = MeasureGait(&ref_states[size_t(clip.start) * ds], clip.length, ds, q_offset, nq, swing_joint, fps);
      reference_gait.amplitude += g.amplitude, reference_gait.cycles_per_s += g.cycles_per_s, ++reference_clips;
    }
    for (int64_t i = 0; i < n && steps > settle + 1; ++i) {
      bool constant = !fell[i];
      for (int64_t t = 0; t < steps && constant; ++t) constant = commanded[i * steps + t] == l;
      if (!constant) continue;
      const Gait g = MeasureGait(&states[size_t(i * steps + settle) * ds], steps - settle, ds, q_offset, nq, swing_joint, fps);
      policy_gait.amplitude += g.amplitude, policy_gait.cycles_per_s += g.cycles_per_s, ++policy_trajectories;
    }
    if (reference_clips) reference_gait.amplitude /= reference_clips, reference_gait.cycles_per_s /= reference_clips;
    nlohmann::json gait_policy_amplitude, gait_ratio, gait_policy_rate, cadence_ratio;  // null without a trajectory
    if (policy_trajectories) {
      gait_policy_amplitude = policy_gait.amplitude / policy_trajectories;
      gait_policy_rate = policy_gait.cycles_per_s / policy_trajectories;
      if (reference_gait.amplitude > 0) gait_ratio = gait_policy_amplitude.get<double>() / reference_gait.amplitude;
      if (reference_gait.cycles_per_s > 0) cadence_ratio = gait_policy_rate.get<double>() / reference_gait.cycles_per_s;
    }
    const nlohmann::json gait = {
        {"joint", joint_names[swing_joint]},
        {"amplitude", {{"policy", gait_policy_amplitude}, {"reference", reference_gait.amplitude}, {"ratio", gait_ratio}}},
        {"cycles_per_s",
         {{"policy", gait_policy_rate}, {"reference", reference_gait.cycles_per_s}, {"ratio", cadence_ratio}}}};
    const bool stationary = std::abs(reference.forward) < tol.speed && std::abs(reference.lateral) < tol.speed &&
                            std::abs(reference.yaw_rate) < tol.yaw_rate;
    nlohmann::json ok = {
        {"forward", WithinTolerance(policy.forward, reference.forward, tol.relative, tol.speed)},
        {"lateral", WithinTolerance(policy.lateral, reference.lateral, tol.relative, tol.speed)},
        {"yaw_rate", WithinTolerance(policy.yaw_rate, reference.yaw_rate, tol.relative, tol.yaw_rate)},
    };
    nlohmann::json drift_json = measured ? nlohmann::json(drift / measured) : nlohmann::json();
    if (stationary && measured) ok["drift"] = drift / measured <= tol.stand_radius;
    if (!stationary && policy.samples > 0) {
      if (tol.gait_amplitude > 0) ok["gait_amplitude"] = !gait_ratio.is_null() && gait_ratio.get<double>() >= tol.gait_amplitude;
      if (tol.gait_cadence > 0 && reference_gait.cycles_per_s > 0) {
        ok["gait_cadence"] = !cadence_ratio.is_null() && cadence_ratio.get<double>() <= tol.gait_cadence;
      }
    }
    bool passed = policy.samples > 0;
    for (const auto& [key, value] : ok.items()) passed = passed && value.get<bool>();
    all_passed = all_passed && passed;
    nlohmann::json margin;  // null: nothing to measure
    if (policy.samples > 0) {
      double smallest = std::min({ToleranceMargin(policy.forward, reference.forward, tol.relative, tol.speed),
                                  ToleranceMargin(policy.lateral, reference.lateral, tol.relative, tol.speed),
                                  ToleranceMargin(policy.yaw_rate, reference.yaw_rate, tol.relative, tol.yaw_rate)});
      if (stationary && measured) smallest = std::min(smallest, 1.0 - drift / measured / tol.stand_radius);
      margin = smallest;
    }
    every_skill_measured = every_skill_measured && !margin.is_null();
    if (!margin.is_null()) all_margin = std::min(all_margin, margin.get<double>());
    skills.push_back({{"name", references.label_names()[l]}, {"policy", RatesJson(policy)},
                      {"reference", RatesJson(reference)}, {"stationary", stationary}, {"trajectories", count},
                      {"fall_rate", count ? double(skill_falls) / count : 0.0}, {"drift_m", drift_json}, {"ok", ok},
                      {"passed", passed}, {"margin", margin}, {"gait", gait}});
  }
  return {{"tolerance",
           {{"relative", tol.relative}, {"speed_m_s", tol.speed}, {"yaw_rate_rad_s", tol.yaw_rate},
            {"stand_radius_m", tol.stand_radius}, {"settle_s", tol.settle_s},
            {"gait_amplitude", tol.gait_amplitude}, {"gait_cadence", tol.gait_cadence}}},
          {"trajectories", n}, {"falls", falls}, {"fall_rate", n ? double(falls) / n : 0.0}, {"skills", skills},
          {"passed", all_passed}, {"margin", labels && every_skill_measured ? nlohmann::json(all_margin) : nlohmann::json()}};
}

}  // namespace csi::eval
