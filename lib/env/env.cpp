#include "env/env.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/json.h"
#include "core/random_state.h"

namespace csi::env {

Env::Env(const robot::Robot& robot, const features::ReferenceMotions* references, int num_labels, const EnvOptions& options,
         uint64_t seed)
    : robot_(robot), references_(references), num_labels_(std::max(1, num_labels)), options_(options), rng_(seed),
      sim_(sim::MakePhysics(options.simulator, robot, options.sim)), randomization_rng_(seed ^ 0x5bd1e9955bd1e995ull) {
  options_.randomization.Check(robot, options.policy_linear_velocity);
  const nlohmann::json layout = features::ObservationLayout(robot, options.policy_linear_velocity);
  for (const auto& [field, scale] : options_.randomization.observation_noise) {
    for (const auto& f : layout) {
      if (f["name"] == field) noisy_spans_.push_back({f["offset"].get<int>(), f["size"].get<int>(), scale});
    }
  }
  if (!noisy_spans_.empty()) observation_noise_ = Eigen::VectorXf::Zero(features::ObservationSize(robot, options.policy_linear_velocity));
  previous_action_ = Eigen::VectorXd::Zero(robot.model.nq());
  Reset();
}

bool DomainRandomization::Any() const {
  return friction[1] > 0 || gain_scale != std::array<double, 2>{1, 1} || motor_strength != std::array<double, 2>{1, 1} ||
         mass_scale != std::array<double, 2>{1, 1} || com_offset > 0 || max_delay_steps > 0 || (push_interval_s > 0 && push_velocity > 0) || !observation_noise.empty();
}

std::string DomainRandomization::RangeProblem() const {
  auto range = [](const char* name, const std::array<double, 2>& r, double lowest) -> std::string {
    if (std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] >= lowest && r[0] <= r[1]) return "";
    std::ostringstream text;
    text << name << " " << r[0] << " " << r[1] << " is no range (lo <= hi, lo >= " << lowest << ")";
    return text.str();
  };
  for (const std::string& problem :
       {range("dr_friction", friction, 0.0), range("dr_gain_scale", gain_scale, 1e-6), range("dr_motor_strength", motor_strength, 1e-6),
        range("dr_mass_scale", mass_scale, 0.1)}) {
    if (!problem.empty()) return problem;
  }
  if (!(com_offset >= 0 && com_offset <= 0.5)) return "dr_com_offset " + std::to_string(com_offset) + " is not in [0, 0.5] m";
  if (mass_scale[1] > 10) return "dr_mass_scale " + std::to_string(mass_scale[1]) + " is over 10 (a robot ten times its weight)";
  if (max_delay_steps < 0 || max_delay_steps > 100) return "dr_max_delay_steps " + std::to_string(max_delay_steps) + " is not in [0, 100] control steps";
  if (!(push_interval_s >= 0 && push_velocity >= 0 && std::isfinite(push_interval_s) && std::isfinite(push_velocity))) {
    return "dr_push_interval_s and dr_push_velocity must be finite and >= 0";
  }
  for (const auto& [field, scale] : observation_noise) {
    if (!(scale >= 0 && std::isfinite(scale))) return "dr_observation_noise " + field + "=" + std::to_string(scale) + " must be finite and >= 0";
  }
  return "";
}

void DomainRandomization::Check(const robot::Robot& robot, bool linear_velocity) const {
  if (std::string problem = RangeProblem(); !problem.empty()) throw core::UsageError("--" + problem, "e.g. --dr_friction 0.5 1.25");
  const nlohmann::json layout = features::ObservationLayout(robot, linear_velocity);
  for (const auto& [field, scale] : observation_noise) {
    const bool known = std::any_of(layout.begin(), layout.end(), [&](const nlohmann::json& f) { return f["name"] == field; });
    if (!known) {
      std::string names;
      for (const auto& f : layout) names += (names.empty() ? "" : ", ") + f["name"].get<std::string>();
      throw core::UsageError("--dr_observation_noise: '" + field + "' is no observation field", "the fields: " + names);
    }
  }
}

namespace {

// Each recorded option's JSON key beside its field, in one list that both directions walk, so
// that what a checkpoint's header writes and what a loader reads cannot drift apart. `R` is a
// DomainRandomization or a const one; observation_noise (a map) is written and read by hand.
template <typename R, typename Visit>
void VisitRandomization(R& r, Visit&& visit) {
  visit("friction", r.friction);
  visit("gain_scale", r.gain_scale);
  visit("motor_strength", r.motor_strength);
  visit("mass_scale", r.mass_scale);
  visit("com_offset", r.com_offset);
  visit("max_delay_steps", r.max_delay_steps);
  visit("push_interval_s", r.push_interval_s);
  visit("push_velocity", r.push_velocity);
}

// The same for EnvOptions, its simulation's options flattened beside its own; randomization
// nests under its own key.
template <typename E, typename Visit>
void VisitEnvOptions(E& o, Visit&& visit) {
  visit("reference_start_probability", o.reference_start_probability);
  visit("matched_start_probability", o.matched_start_probability);
  visit("max_episode_steps", o.max_episode_steps);
  visit("min_height_fraction", o.min_height_fraction);
  visit("action_scale", o.action_scale);
  visit("policy_linear_velocity", o.policy_linear_velocity);
  visit("physics_dt", o.sim.physics_dt);
  visit("physics_steps_per_control", o.sim.physics_steps_per_control);
  visit("friction", o.sim.friction);
  visit("self_collision", o.sim.self_collision);
  visit("armature", o.sim.armature);
  visit("gain_scale", o.sim.gain_scale);
  visit("max_joint_speed", o.sim.max_joint_speed);
}

// Visitors: one writes a field under its key, the other reads it back where the key is present.
struct WriteKey {
  nlohmann::json* json;
  template <typename T>
  void operator()(const char* key, const T& value) const { (*json)[key] = value; }
};
struct ReadKey {
  const nlohmann::json* json;
  template <typename T>
  void operator()(const char* key, T& value) const { value = json->value(key, value); }
};

}  // namespace

nlohmann::json DomainRandomizationToJson(const DomainRandomization& r) {
  nlohmann::json json = nlohmann::json::object(), noise = nlohmann::json::object();
  VisitRandomization(r, WriteKey{&json});
  for (const auto& [field, scale] : r.observation_noise) noise[field] = scale;
  json["observation_noise"] = noise;
  return json;
}

DomainRandomization DomainRandomizationFromJson(const nlohmann::json& json) {
  DomainRandomization r;
  if (!json.is_object()) return r;
  VisitRandomization(r, ReadKey{&json});
  const nlohmann::json noise = json.value("observation_noise", nlohmann::json::object());  // items() of a temporary dangles
  for (const auto& [field, scale] : noise.items()) r.observation_noise.emplace_back(field, scale.get<double>());
  return r;
}

nlohmann::json EnvOptionsToJson(const EnvOptions& o) {
  nlohmann::json json = nlohmann::json::object();
  VisitEnvOptions(o, WriteKey{&json});
  json["randomization"] = DomainRandomizationToJson(o.randomization);
  return json;
}

namespace {

// Each value within what a simulation of a robot can mean (a 1e8 physics steps per control
// step hung csi-rollout; a physics_dt of 0 gave a deploy config an infinite PD rate, one of
// 1e-308 a control rate no artifact can record).
struct Bound {
  const char* key;
  double lower, upper;
  bool open;  // lower bound exclusive
  double (*value)(const EnvOptions&);
};
const Bound kBounds[] = {
    {"reference_start_probability", 0, 1, false, [](const EnvOptions& o) { return o.reference_start_probability; }},
    {"matched_start_probability", 0, 1, false, [](const EnvOptions& o) { return o.matched_start_probability; }},
    {"max_episode_steps", 1, 1e7, false, [](const EnvOptions& o) { return double(o.max_episode_steps); }},
    {"min_height_fraction", 0, 1, false, [](const EnvOptions& o) { return o.min_height_fraction; }},
    {"action_scale", 0, 100, true, [](const EnvOptions& o) { return o.action_scale; }},
    {"physics_dt", 1e-5, 0.1, false, [](const EnvOptions& o) { return o.sim.physics_dt; }},
    {"physics_steps_per_control", 1, 1000, false, [](const EnvOptions& o) { return double(o.sim.physics_steps_per_control); }},
    {"friction", 0, 100, false, [](const EnvOptions& o) { return o.sim.friction; }},
    {"armature", 0, 100, false, [](const EnvOptions& o) { return o.sim.armature; }},
    {"gain_scale", 0, 100, true, [](const EnvOptions& o) { return o.sim.gain_scale; }},
    {"max_joint_speed", 0, 1e4, true, [](const EnvOptions& o) { return o.sim.max_joint_speed; }},
};

std::string Interval(const Bound& b) {
  std::ostringstream text;
  text << (b.open ? "(" : "[") << b.lower << ", " << b.upper << "]";
  return text.str();
}

}  // namespace

std::string EnvOptionsProblem(const EnvOptions& o) {
  for (const Bound& b : kBounds) {
    const double value = b.value(o);
    if (std::isfinite(value) && value <= b.upper && (b.open ? value > b.lower : value >= b.lower)) continue;
    std::ostringstream text;
    text << b.key << " " << value << " is outside " << Interval(b);
    return text.str();
  }
  return "";
}

void CheckEnvOptions(const EnvOptions& o, const std::string& source, const std::string& hint) {
  if (std::string problem = EnvOptionsProblem(o); !problem.empty()) throw core::FormatError(source + " " + problem, hint);
  if (std::string problem = o.randomization.RangeProblem(); !problem.empty()) throw core::FormatError(source + " randomization " + problem, hint);
}

std::string EnvOptionBoundsTable() {
  std::ostringstream table;
  table << "| option | bound |\n|---|---|\n";
  for (const Bound& b : kBounds) table << "| `" << b.key << "` | " << Interval(b) << " |\n";
  return table.str();
}

EnvOptions EnvOptionsFromJson(const nlohmann::json& json) {
  EnvOptions o;
  if (!json.is_object()) return o;
  try {
    VisitEnvOptions(o, ReadKey{&json});
    o.randomization = DomainRandomizationFromJson(json.value("randomization", nlohmann::json::object()));
  } catch (const nlohmann::json::exception& e) {
    throw core::FormatError(std::string("checkpoint 'env' options: ") + e.what(), "the checkpoint's sidecar is damaged");
  }
  CheckEnvOptions(o, "checkpoint 'env' option", "the checkpoint's sidecar is damaged; csi-train writes these values itself");
  return o;
}

double ControlRate(const EnvOptions& options) {
  return 1.0 / (options.sim.physics_dt * options.sim.physics_steps_per_control);
}

features::KinematicState ReadKinematicState(const robot::Robot& robot, const sim::Physics& simulation) {
  sim::RobotState s = simulation.GetState();
  features::KinematicState state;
  state.world_from_root = s.world_from_root;
  state.root_lin_vel = s.root_lin_vel;
  state.root_ang_vel = s.root_ang_vel;
  state.q = s.q;
  state.qd = s.qd;
  state.ee_pos = features::EndEffectorPositions(robot, s.world_from_root, s.q);
  return state;
}

double TrackingDistance(const features::KinematicState& state, const features::KinematicState& reference) {
  return 2.0 * (state.q - reference.q).squaredNorm() + 0.1 * (state.qd - reference.qd).squaredNorm();
}

double TrackingReward(const features::KinematicState& state, const features::KinematicState& reference) {
  return (0.65 * std::exp(-2.0 * (state.q - reference.q).squaredNorm()) +
          0.1 * std::exp(-0.1 * (state.qd - reference.qd).squaredNorm())) /
         0.75;
}

int Env::DrawLabel() {
  return label_weights_.empty()
             ? std::uniform_int_distribution<int>(0, num_labels_ - 1)(rng_)
             : std::discrete_distribution<int>(label_weights_.begin(), label_weights_.end())(rng_);
}

const features::KinematicState& Env::DrawReferenceFrame(int label) {
  const auto& clips = references_->clips();
  std::vector<size_t> of_label;
  if (label >= 0) {
    for (size_t i = 0; i < clips.size(); ++i) {
      if (clips[i].label == label) of_label.push_back(i);
    }
  }
  const features::ReferenceClip& clip =
      of_label.empty() ? clips[std::uniform_int_distribution<size_t>(0, clips.size() - 1)(rng_)]
                       : clips[of_label[std::uniform_int_distribution<size_t>(0, of_label.size() - 1)(rng_)]];
  return references_->frames()[clip.start + std::uniform_int_distribution<int>(0, clip.length - 1)(rng_)];
}

void Env::Track(int frame) {
  tracked_clip_ = -1;
  tracked_time_ = 0;
  if (!references_) return;
  const auto& clips = references_->clips();
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t c = 0; c < clips.size(); ++c) {
    const features::ReferenceClip& clip = clips[c];
    if (clip.label != label_) continue;
    if (frame >= clip.start && frame < clip.start + clip.length) {  // the start's own clip
      tracked_clip_ = static_cast<int>(c);
      tracked_time_ = (frame - clip.start) / references_->fps();
      return;
    }
    for (int f = clip.start; f < clip.start + clip.length; ++f) {
      const double d = TrackingDistance(state_, references_->frames()[f]);
      if (d < nearest) {
        nearest = d;
        tracked_clip_ = static_cast<int>(c);
        tracked_time_ = (f - clip.start) / references_->fps();
      }
    }
  }
}

namespace {
// The frame of a clip at `time` s into it (the margin keeps n / fps on frame n).
int FrameOffset(double time, double fps) { return static_cast<int>(std::floor(time * fps + 1e-6)); }
}  // namespace

int Env::tracked_frame() const {
  if (tracked_clip_ < 0) return -1;
  const features::ReferenceClip& clip = references_->clips()[tracked_clip_];
  return clip.start + std::min(FrameOffset(tracked_time_, references_->fps()), clip.length - 1);
}

void Env::KeepTrackInClip() {
  if (tracked_clip_ < 0) return;
  const features::ReferenceClip& clip = references_->clips()[tracked_clip_];
  if (FrameOffset(tracked_time_, references_->fps()) < clip.length) return;
  if (clip.loop) {
    tracked_time_ = std::max(0.0, tracked_time_ - clip.length / references_->fps());
  } else {
    Track(-1);
  }
}

void Env::set_label(int label) {
  if (label == label_) return;
  label_ = label;
  Track(-1);
}

void Env::Reset() {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  sim::RobotState start;
  bool from_reference = references_ && !references_->clips().empty() && unit(rng_) < options_.reference_start_probability;
  // A matched start draws the skill first and starts from one of its clips; otherwise the label
  // is drawn independently of the start state (after it: the random stream of runs without
  // matched starts is unchanged), which is what teaches switching.
  int label = -1, frame = -1;
  // A start where episodes fall (csi-train --fall_start_share) brings its skill; drawn only with
  // the option, so that the random stream of runs without it is unchanged.
  if (from_reference && fall_starts_ && unit(rng_) < fall_start_share_) fall_starts_->Draw(rng_, &frame, &label);
  if (frame < 0 && from_reference && options_.matched_start_probability > 0 &&
      unit(rng_) < options_.matched_start_probability) {
    label = DrawLabel();
  }
  // Drawn before either start is built: the same random stream for floating and fixed bases.
  const features::KinematicState* ref =
      !from_reference ? nullptr : frame >= 0 ? &references_->frames()[frame] : &DrawReferenceFrame(label);
  if (ref && robot_.config.floating_base) {
    start.world_from_root = ref->world_from_root;
    // Episodes start over the origin whatever the clip's position: only its height matters.
    start.world_from_root.translation().head<2>().setZero();
    start.root_lin_vel = ref->root_lin_vel;
    start.root_ang_vel = ref->root_ang_vel;
    start.q = ref->q;
    start.qd = ref->qd;
  } else if (ref) {
    // A fixed base stays where it is mounted; only the joints start from the reference.
    start.world_from_root.translation().z() = features::MountHeight(robot_);
    start.q = ref->q;
    start.qd = ref->qd;
  } else {
    // Floating bases drop 5 mm onto their feet; fixed ones are mounted there.
    start.world_from_root.translation().z() = features::MountHeight(robot_);
    start.q = robot_.DefaultPose();
    start.qd = Eigen::VectorXd::Zero(robot_.model.nq());
  }
  sim_->SetState(start);
  label_ = label >= 0 ? label : DrawLabel();
  previous_action_.setZero();
  steps_ = 0;
  state_ = ReadKinematicState(robot_, *sim_);
  start_frame_ = ref ? static_cast<int>(ref - references_->frames().data()) : -1;
  start_label_ = label_;
  Track(start_frame_);
  if (options_.randomization.Any()) {
    DrawDynamics();
    DrawObservationNoise();
  }
}

void Env::DrawDynamics() {
  const DomainRandomization& r = options_.randomization;
  auto draw = [&](const std::array<double, 2>& range) { return std::uniform_real_distribution<double>(range[0], range[1])(randomization_rng_); };
  friction_ = r.friction[1] > 0 ? draw(r.friction) : options_.sim.friction;
  gain_ = draw(r.gain_scale);
  strength_ = draw(r.motor_strength);
  delay_ = std::uniform_int_distribution<int>(0, r.max_delay_steps)(randomization_rng_);
  sim_->SetDynamics(friction_, gain_, strength_);
  // Drawn only when asked for, so that the other draws of a run without them stay as they were.
  mass_ = r.mass_scale != std::array<double, 2>{1, 1} ? draw(r.mass_scale) : 1.0;
  for (int k = 0; k < 3; ++k) com_[k] = r.com_offset > 0 ? draw({-r.com_offset, r.com_offset}) : 0.0;
  if (r.mass_scale != std::array<double, 2>{1, 1} || r.com_offset > 0) sim_->SetMassProperties(mass_, com_);
  // The delay's queue starts holding "no action" (the default pose), as a robot's bus does.
  pending_.assign(delay_, Eigen::VectorXd::Zero(robot_.model.nq()));
}

void Env::DrawObservationNoise() {
  for (const NoisySpan& span : noisy_spans_) {
    std::uniform_real_distribution<double> u(-span.scale, span.scale);
    for (int k = 0; k < span.size; ++k) observation_noise_[span.offset + k] = static_cast<float>(u(randomization_rng_));
  }
}

void Env::Observation(float* out) const {
  features::PolicyObservation(robot_, state_, previous_action_, out, options_.policy_linear_velocity);
  for (int k = 0; k < observation_noise_.size(); ++k) out[k] += observation_noise_[k];
}

void Env::RandomizeElapsedSteps() {
  steps_ = std::uniform_int_distribution<int>(0, std::max(0, options_.max_episode_steps - 1))(rng_);
}

EnvSnapshot Env::Snapshot() const {
  EnvSnapshot s;
  s.robot = sim_->GetState();
  s.previous_action = previous_action_;
  s.label = label_;
  s.steps = steps_;
  s.tracked_clip = tracked_clip_;
  s.tracked_time = tracked_time_;
  s.start_frame = start_frame_;
  s.start_label = start_label_;
  s.rng = core::RandomStateText(rng_);
  if (options_.randomization.Any()) {
    nlohmann::json pending = nlohmann::json::array();
    for (const Eigen::VectorXd& a : pending_) pending.push_back(std::vector<double>(a.data(), a.data() + a.size()));
    s.randomization = nlohmann::json{{"friction", friction_},
                                     {"gain", gain_},
                                     {"strength", strength_},
                                     {"mass", mass_},
                                     {"com", std::vector<double>(com_.data(), com_.data() + 3)},
                                     {"delay", delay_},
                                     {"pending", pending},
                                     {"noise", std::vector<float>(observation_noise_.data(), observation_noise_.data() + observation_noise_.size())},
                                     {"rng", core::RandomStateText(randomization_rng_)}}
                          .dump();
  }
  return s;
}

void Env::CheckSnapshot(const EnvSnapshot& s) const {
  const int nq = robot_.model.nq();
  if (s.robot.q.size() != nq || s.robot.qd.size() != nq || s.previous_action.size() != nq) {
    throw core::FormatError("environment snapshot of " + std::to_string(s.robot.q.size()) + " joints for a robot with " +
                                std::to_string(nq),
                            "the snapshot is from another robot");
  }
  core::RandomStateFromText(s.rng, "environment snapshot");
}

void Env::Restore(const EnvSnapshot& s) {
  CheckSnapshot(s);
  sim_ = sim::MakePhysics(options_.simulator, robot_, options_.sim);
  sim_->SetState(s.robot);
  rng_ = core::RandomStateFromText(s.rng, "environment snapshot");
  previous_action_ = s.previous_action;
  label_ = s.label;
  steps_ = s.steps;
  state_ = ReadKinematicState(robot_, *sim_);
  if (options_.randomization.Any()) {
    if (s.randomization.empty()) {  // a snapshot from a run without it: this episode draws anew
      DrawDynamics();
      DrawObservationNoise();
    } else {
      const nlohmann::json r = core::ParseJson(s.randomization, "environment snapshot's randomisation");
      friction_ = r.at("friction"), gain_ = r.at("gain"), strength_ = r.at("strength"), delay_ = r.at("delay");
      sim_->SetDynamics(friction_, gain_, strength_);
      mass_ = r.value("mass", 1.0);  // snapshots before mass randomisation: the URDF's
      const std::vector<double> com = r.value("com", std::vector<double>{0, 0, 0});
      if (com.size() != 3) throw core::FormatError("environment snapshot: a centre-of-mass offset of " + std::to_string(com.size()) + " values");
      com_ = Eigen::Vector3d(com[0], com[1], com[2]);
      if (mass_ != 1.0 || !com_.isZero()) sim_->SetMassProperties(mass_, com_);
      pending_.clear();
      for (const auto& a : r.at("pending")) {
        const std::vector<double> v = a;
        if (static_cast<int>(v.size()) != robot_.model.nq()) {
          throw core::FormatError("environment snapshot: a delayed action of " + std::to_string(v.size()) + " values for " +
                                  std::to_string(robot_.model.nq()) + " joints");
        }
        pending_.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
      }
      const std::vector<float> noise = r.at("noise");
      if (static_cast<Eigen::Index>(noise.size()) != observation_noise_.size()) {
        throw core::FormatError("environment snapshot: observation noise of " + std::to_string(noise.size()) + " values, this run's " +
                                std::to_string(observation_noise_.size()));
      }
      observation_noise_ = Eigen::Map<const Eigen::VectorXf>(noise.data(), static_cast<Eigen::Index>(noise.size()));
      randomization_rng_ = core::RandomStateFromText(r.at("rng").get<std::string>(), "environment snapshot");
    }
  }
  // A start the references do not hold counts as unknown (FallStarts records no outcome for it).
  const bool known_start = references_ && s.start_frame >= 0 && s.start_frame < static_cast<int>(references_->frames().size());
  start_frame_ = known_start ? s.start_frame : -1;
  start_label_ = s.start_label >= 0 && s.start_label < num_labels_ ? s.start_label : label_;
  // A snapshot from before tracking (or of an episode tracking nothing) finds its frame anew.
  const bool tracks = references_ && s.tracked_clip >= 0 &&
                      s.tracked_clip < static_cast<int>(references_->clips().size()) &&
                      references_->clips()[s.tracked_clip].label == label_;
  if (tracks) {
    tracked_clip_ = s.tracked_clip;
    tracked_time_ = s.tracked_time;
  } else {
    Track(-1);
  }
}

StepResult Env::Step(const Eigen::VectorXd& action) {
  StepResult result;
  // With a delay the PD loop gets the action of delay_ steps ago (pending_ holds them).
  Eigen::VectorXd applied = action;
  if (delay_ > 0) {
    pending_.push_back(action);
    applied = pending_.front();
    pending_.pop_front();
  }
  Eigen::VectorXd targets = robot_.DefaultPose() + options_.action_scale * applied;
  const Eigen::VectorXd qd_before = state_.qd;
  result.blew_up = !sim_->Step(targets);
  result.action_rate = (action - previous_action_).squaredNorm();
  previous_action_ = action;
  ++steps_;
  state_ = ReadKinematicState(robot_, *sim_);
  const Eigen::VectorXd& tau = sim_->last_torques();
  if (!result.blew_up) {
    result.joint_velocity_change = (state_.qd - qd_before).squaredNorm();
    result.energy = tau.cwiseProduct(state_.qd).cwiseAbs().sum();
    result.torque = tau.cwiseAbs().sum();
  }
  if (result.blew_up) {
    result.terminated = true;
    return result;
  }
  const DomainRandomization& r = options_.randomization;
  if (r.push_interval_s > 0 && r.push_velocity > 0 && robot_.config.floating_base) {
    const int every = std::max(1, static_cast<int>(std::lround(r.push_interval_s * ControlRate(options_))));
    if (steps_ % every == 0) {
      sim::RobotState pushed = sim_->GetState();
      std::uniform_real_distribution<double> kick(-r.push_velocity, r.push_velocity);
      pushed.root_lin_vel.x() += kick(randomization_rng_);
      pushed.root_lin_vel.y() += kick(randomization_rng_);
      sim_->SetState(pushed);
      state_ = ReadKinematicState(robot_, *sim_);
    }
  }
  if (r.Any()) DrawObservationNoise();
  tracked_time_ += 1.0 / ControlRate(options_);
  KeepTrackInClip();
  if (tracked_clip_ >= 0) result.tracking = TrackingReward(state_, references_->frames()[tracked_frame()]);
  if (state_.world_from_root.translation().z() < options_.min_height_fraction * robot_.config.base_height) {
    result.terminated = true;
  }
  for (const auto& link : robot_.config.termination_contacts) {
    if (result.terminated) break;
    result.terminated = sim_->TouchesGround(robot_.model.FindLink(link));
  }
  result.timed_out = !result.terminated && steps_ >= options_.max_episode_steps;
  return result;
}

}  // namespace csi::env
