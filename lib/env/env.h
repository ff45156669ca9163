// One training environment: a simulated robot, episode starts (reference states or the default
// pose), an independently drawn skill label, termination and time-outs.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>
#include <string>

#include <nlohmann/json.hpp>

#include "env/fall_starts.h"
#include "features/reference.h"
#include "sim/simulation.h"

namespace csi::env {

// Domain randomisation (as legged_gym, AMP_for_hardware and human2humanoid train), each part off
// by default (the paper has none). Drawn per environment at every reset from the environment's
// own second random stream, so a run without it draws nothing new and steps as before.
struct DomainRandomization {
  std::array<double, 2> friction = {0, 0};        // ground and robot friction in [lo, hi]; {0, 0}: sim.friction
  std::array<double, 2> gain_scale = {1, 1};      // kp and kd times a factor in [lo, hi]
  std::array<double, 2> motor_strength = {1, 1};  // applied torques times a factor in [lo, hi]
  std::array<double, 2> mass_scale = {1, 1};      // every link's mass and inertia times a factor in [lo, hi]
  double com_offset = 0;                          // the root's centre of mass moved by up to this, m, per axis
  int max_delay_steps = 0;                        // the policy's action reaches the PD loop 0..N control steps late
  double push_interval_s = 0;                     // every this many seconds (0: never) a push changes
  double push_velocity = 0;                       // the root's horizontal velocity by up to this, m/s, per axis
  // Uniform noise of +-scale on named fields of the policy's observation (names of
  // features::ObservationLayout), drawn every step; the critic sees the same observation, the
  // discriminator the exact state.
  std::vector<std::pair<std::string, double>> observation_noise;
  bool Any() const;
  // The first value out of its range ("dr_friction -1 2 is no range (...)"), or "".
  std::string RangeProblem() const;
  // UsageError (csi-train's options) naming the value when a range is reversed or negative, a field unknown.
  void Check(const robot::Robot& robot, bool linear_velocity = true) const;
};

struct EnvOptions {
  sim::SimOptions sim;
  DomainRandomization randomization;
  double reference_start_probability = 0.7;  // else the default pose
  // Share of the reference starts drawn from a clip of the episode's own skill (else from any
  // clip, the paper's independent draw). Training only: rollouts keep the paper's draw.
  double matched_start_probability = 0.0;
  int max_episode_steps = 300;               // time-out (6 s at 50 Hz)
  double min_height_fraction = 0.4;          // terminate when the root drops below this x base_height
  double action_scale = 1.0;                 // PD target = default pose + action_scale * action
  // false: the estimator-free observation (csi-train --estimator_free): the policy and its
  // critic observe no root linear velocity, which no robot measures directly; the
  // discriminator's state keeps it.
  bool policy_linear_velocity = true;
  // The world: "bullet" (training, and what a checkpoint header's options describe) or
  // "mujoco" (csi-sim2sim's check of an exported policy). Not in the header: training is Bullet's.
  std::string simulator = "bullet";
};

// The options as a checkpoint header records them ("env"), so that rollouts simulate what the
// policy was trained in; keys a header lacks keep their defaults (checkpoints before them).
nlohmann::json EnvOptionsToJson(const EnvOptions& options);
nlohmann::json DomainRandomizationToJson(const DomainRandomization& randomization);
DomainRandomization DomainRandomizationFromJson(const nlohmann::json& json);
// FormatError from EnvOptionsFromJson when a value is outside what it can mean.
EnvOptions EnvOptionsFromJson(const nlohmann::json& json);
// "physics_dt 0 is outside [1e-05, 0.1]": the first value of `options` outside what a simulation
// of a robot can mean, or "" (csi-train's options, through rl::EnvOptionsFrom, and the readers).
std::string EnvOptionsProblem(const EnvOptions& options);
// FormatError "`source` physics_dt 0 is outside [1e-05, 0.1]" with `hint` when a value of `options`
// is outside what a simulation of a robot can mean (a checkpoint sidecar's, a deploy config's).
void CheckEnvOptions(const EnvOptions& options, const std::string& source, const std::string& hint);
// CheckEnvOptions' bounds as the Markdown table docs/errors.md holds (tests/env checks it).
std::string EnvOptionBoundsTable();
// Policy steps per second (Hz): the physics rate over the physics steps of one control step.
double ControlRate(const EnvOptions& options);

struct StepResult {
  bool terminated = false;  // fell: no bootstrapping
  bool timed_out = false;   // time limit: PPO bootstraps
  bool blew_up = false;     // numerical failure (counted, reset like a termination)
  // The paper's regularisers of this step: sum (qd_t - qd_t+1)^2, sum |tau qd|,
  // sum (a_t - a_t-1)^2, sum |tau|.
  double joint_velocity_change = 0, energy = 0, action_rate = 0, torque = 0;
  // TrackingReward of the state reached against the reference frame the episode tracks (0 when
  // the commanded skill has no clip): csi-train --w_tracking's term.
  double tracking = 0;
};

// DeepMimic's pose and joint-velocity rewards (Peng et al. 2018, eq. 7-8, their weights 0.65 and
// 0.1 rescaled to sum to 1): (0.65 exp(-2 sum (q - q^)^2) + 0.1 exp(-0.1 sum (qd - qd^)^2)) / 0.75,
// in [0, 1], 1 on the reference frame. Joints only: the root's rates are the skill-velocity
// reward's, and a heading-free error needs no alignment of the clip to the robot.
double TrackingReward(const features::KinematicState& state, const features::KinematicState& reference);
// The exponents' sum 2 sum (q - q^)^2 + 0.1 sum (qd - qd^)^2: what the nearest frame minimises.
double TrackingDistance(const features::KinematicState& state, const features::KinematicState& reference);

// Everything an environment carries from one step to the next: with it, training continues
// exactly in another process (csi-train --resume).
struct EnvSnapshot {
  sim::RobotState robot;
  Eigen::VectorXd previous_action;
  int label = 0, steps = 0;
  // The reference the episode tracks: a clip (-1: none) and the time into it, s.
  int tracked_clip = -1;
  double tracked_time = 0;
  // Where the episode started: its reference frame (-1: the default pose, or unknown in states
  // from before it was kept) and the skill it was commanded then.
  int start_frame = -1, start_label = 0;
  std::string rng;  // the mt19937_64 in its standard text form
  // Domain randomisation's state (empty without it): the episode's draws, the actions on their
  // way to the PD loop, the observation noise of this step and its random stream, as JSON.
  std::string randomization;
};

// The simulator's state as the features see it (end-effectors by forward kinematics).
features::KinematicState ReadKinematicState(const robot::Robot& robot, const sim::Physics& simulation);

class Env {
 public:
  // `references` may be null (default-pose starts only); `num_labels` >= 1.
  Env(const robot::Robot& robot, const features::ReferenceMotions* references, int num_labels, const EnvOptions& options,
      uint64_t seed);

  void Reset();
  StepResult Step(const Eigen::VectorXd& action);

  int label() const { return label_; }
  // Commands another skill from now on (rollout schedules, language commands); the tracked
  // reference moves to that skill's frame nearest the robot's state.
  void set_label(int label);
  // The probabilities (summing to 1, one per label) with which later episodes draw their
  // skill; empty: uniform (csi-train --adjust_ratio).
  void set_label_weights(const std::vector<double>& weights) { label_weights_ = weights; }
  // From now on `share` of the reference starts are drawn by `starts` (env/fall_starts.h), which
  // the caller owns and updates between steps; null: none.
  void set_fall_starts(const FallStarts* starts, double share) {
    fall_starts_ = starts;
    fall_start_share_ = share;
  }
  int steps() const { return steps_; }
  // The reference frame this episode started from (into references' frames), -1 for a start in
  // the default pose.
  int start_frame() const { return start_frame_; }
  // The skill this episode was commanded at its start (label() may have changed since).
  int start_label() const { return start_label_; }
  // Moves the episode a uniformly random number of steps, in [0, max_episode_steps), into its
  // time limit (from this env's stream), as legged_gym's init_at_random_ep_len: environments
  // that restart together would otherwise time out together for as long as none falls.
  void RandomizeElapsedSteps();
  const features::KinematicState& state() const { return state_; }
  // The reference frame the episode tracks now (into references' frames), -1 when none. An
  // episode tracks the commanded skill's clip from its start frame when it starts in one, else
  // from the skill's frame nearest its start (TrackingDistance); the clock advances one control
  // step per step, looping clips wrap and a clip that ends hands over to the nearest frame again.
  // Nothing the policy observes: the reward alone (StepResult::tracking) carries it.
  int tracked_frame() const;
  void Observation(float* out) const;
  void DiscState(float* out) const { features::DiscriminatorState(robot_, state_, out); }
  sim::Physics& simulation() { return *sim_; }

  EnvSnapshot Snapshot() const;
  // Continues from a snapshot in a freshly built world. Bullet keeps contact caches
  // (warm-start impulses) and broadphase pairs that no state setter resets, so an unbroken run
  // that restores its own snapshot and a resumed run step identical worlds from here on.
  void Restore(const EnvSnapshot& snapshot);
  // FormatError when a snapshot does not fit this robot (Restore checks it too).
  void CheckSnapshot(const EnvSnapshot& snapshot) const;

 private:
  const robot::Robot& robot_;
  const features::ReferenceMotions* references_;
  int num_labels_;
  EnvOptions options_;
  std::mt19937_64 rng_;
  std::unique_ptr<sim::Physics> sim_;
  features::KinematicState state_;
  Eigen::VectorXd previous_action_;
  int label_ = 0, steps_ = 0;
  std::vector<double> label_weights_;
  const FallStarts* fall_starts_ = nullptr;
  double fall_start_share_ = 0;
  int tracked_clip_ = -1;
  double tracked_time_ = 0;
  int start_frame_ = -1, start_label_ = 0;
  // Domain randomisation: its random stream, the episode's draws, the actions waiting out the
  // delay (oldest first), the policy observation's noise of this step.
  std::mt19937_64 randomization_rng_;
  double friction_ = 0, gain_ = 1, strength_ = 1, mass_ = 1;
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
  int delay_ = 0;
  std::deque<Eigen::VectorXd> pending_;
  Eigen::VectorXf observation_noise_;
  struct NoisySpan {  // a field of the observation under noise: its values [offset, offset + size)
    int offset, size;
    double scale;
  };
  std::vector<NoisySpan> noisy_spans_;  // from the options and the layout, once

  void DrawDynamics();
  void DrawObservationNoise();
  int DrawLabel();
  // A random frame of a random clip; of a clip of `label` when one exists and label >= 0.
  const features::KinematicState& DrawReferenceFrame(int label);
  // Tracks `frame` (into references' frames) when it lies in a clip of the current label, else
  // that label's frame nearest the current state; nothing when the label has no clip.
  void Track(int frame);
  // After the clock moved: wraps a looping clip, hands an ended one over to the nearest frame.
  void KeepTrackInClip();
};

}  // namespace csi::env
