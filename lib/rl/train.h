// csi-train: CSI training (PPO + skill-conditioned discriminator) and its baselines Baseline-I
// (no L_CA), Baseline-II (no L_WD) and CAMP (one-hot labels, least-squares loss), one algorithm
// with switches. Writes a run directory: config.json (the resolved options), log.csv, eval.csv,
// checkpoints and the training state of the latest one.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace csi::rl {

struct TrainOptions {
  std::string dataset;           // labelled reference clips (csi-label)
  std::string robot;             // robot yaml (default data/robots/NAME/NAME.yaml of the dataset)
  std::string run_dir;           // output directory (created; an existing one needs --resume)
  std::string method = "csi";    // csi | baseline-i | baseline-ii | camp | calm
  int iterations = 100;
  int num_envs = 64;
  int threads = 2;               // environment threads (and torch intra-op threads)
  int horizon = 32;              // steps per env per iteration
  uint64_t seed = 1;
  // The paper's table.
  double learning_rate = 5e-5, gamma = 0.95, lambda = 0.95, clip = 0.2;
  int epochs = 5;
  double desired_kl = 0.0;        // > 0: adaptive PPO learning rate (PpoOptions::desired_kl)
  // Ours: the adaptive rate starts at this iteration; before it the rate is the fixed
  // learning_rate. A biped needs the larger fixed step to learn its skills at all, and the
  // schedule only later, when the shrinking exploration noise makes each fixed step move the
  // policy too far (docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md, BRUCE).
  int desired_kl_start = 0;
  // PPO's entropy bonus (rsl_rl's entropy_coef; 0 in the paper's table): the loss gains
  // -c * sum(log std), which keeps the exploration noise from collapsing once the policy's
  // mean is good enough that a narrower distribution always looks better.
  double entropy_coefficient = 0.0;
  // The action noise (rl/ppo.h PpoOptions): fixed at a standard deviation, or floored; 0: learned.
  double action_std_fixed = 0.0, action_std_floor = 0.0;
  int64_t minibatch_size = 32768;
  int64_t discriminator_batch = 512;
  int discriminator_updates = 4;  // discriminator minibatches per iteration
  int64_t replay_size = 1000000;
  // Ours (the paper's D sees (s_t, s_t+1)): the discriminator's samples are windows of this many
  // consecutive states (rl/discriminator_windows.h); the replay then holds windows.
  int discriminator_states = 2;
  // How an episode's first windows (K > 2) begin: "repeat" its first state, or "reference": an
  // episode started from a reference frame sees the K - 2 frames of its clip before it (ASE).
  std::string discriminator_history = "repeat";
  // Ours to expose, ProtoMotions' early termination, off at 0: an episode ends as a fall once
  // its style reward has stayed below style_termination_reward for style_termination_steps
  // steps in a row, so that the policy does not spend the rest of it far from every clip.
  int style_termination_steps = 0;
  double style_termination_reward = 0.0;
  // Ours, off at 0: this share of the reference starts is drawn where episodes fall, by the
  // running fall rate of each bin of fall_start_bin_s seconds of a clip and skill commanded from
  // it (env/fall_starts.h); the rest as the paper draws them.
  double fall_start_share = 0.0;
  double fall_start_bin_s = 0.5;
  // The weight of the discriminator's L_WD (the paper's table, for every method but Baseline-II,
  // which is CSI without it): `--method camp --w_weight_decay 0` is CAMP as AMP's loss alone.
  double w_weight_decay = 1e-4;
  double w_style = 1.0, w_joint_velocity = -1e-4, w_energy = -2e-5, w_action_rate = -1e-2, w_torque = -1e-4;
  int checkpoint_every = 50;
  int max_episode_steps = 300;
  // Ours, not the paper's. The penalty ramp: the four regularisers' weights are multiplied by 0
  // before iteration penalty_ramp_start and rise linearly to 1 over penalty_ramp_iterations
  // (0: at once), so that the style reward shapes the motion before the penalties, whose
  // early cost would otherwise make standing still optimal. Both 0: full weights throughout.
  int penalty_ramp_start = 0, penalty_ramp_iterations = 0;
  // Ours, not the paper's, and off by default: the skill-velocity reward, a warm start.
  // w_skill_velocity * (k(|v_xy - v_c|, s_v) + k(|w_z - w_c|, s_w)) / 2 with v_r, w_r of s_t+1
  // in the heading frame, v_c, w_c the means over the commanded skill's reference clips, widths
  // s_v = 0.25 (1 + |v_c|^2), s_w = 0.25 (1 + w_c^2) (both times skill_velocity_width^2, s_w
  // times skill_velocity_yaw_width^2 as well) and the kernel k skill_velocity_kernel,
  // "gaussian" exp(-e^2 / s) or "laplace" exp(-e / sqrt(s)) (rl/skill_velocity.h): it tells the
  // policy how fast each skill goes, which the discriminator teaches only slowly. Full until
  // skill_velocity_fade_start, then down linearly to 0 over skill_velocity_fade_iterations (0
  // there: it never fades). From skill_velocity_floor_start on, never below skill_velocity_floor
  // (0: no floor): the humanoid's run strides only once the weight is near 0, then needs some of
  // it back for its speed and heading (docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md, "A floor under the fade").
  double w_skill_velocity = 0.0;
  std::string skill_velocity_kernel = "gaussian";
  double skill_velocity_width = 1.0, skill_velocity_yaw_width = 1.0;
  int skill_velocity_fade_start = 0, skill_velocity_fade_iterations = 0;
  double skill_velocity_floor = 0.0;
  int skill_velocity_floor_start = 0;
  // Ours, not the paper's, and off by default: a tracking warm start, w_tracking x DeepMimic's
  // pose and joint-velocity reward (env::TrackingReward) against the reference frame each
  // episode tracks (env::Env::tracked_frame: the commanded skill's clip from its start, on a
  // clock), for gaits the style reward alone does not find in the budget (the humanoid's run).
  // Full until tracking_fade_start, then down linearly to 0 over tracking_fade_iterations (0:
  // it never fades), so that the style reward alone has the last word.
  double w_tracking = 0.0;
  int tracking_fade_start = 0, tracking_fade_iterations = 0;
  // The paper's "Adjust Ratio" as we read it (rl/skill_sampling.h): episodes draw their skill
  // with probability (1 - r) / L + r x the skill's share of the discriminator's shortfall on
  // the policy. 0: uniform (the default; the paper's table says 0.5). Not for CALM.
  double adjust_ratio = 0.0;
  // A control experiment: policy and value see a zero skill input (rollouts too, from the
  // checkpoint header), so a run that still scores above chance measures something else.
  bool blind_policy = false;
  // The environment: PD target = default pose + action_scale * action; the share of episodes
  // that start from a reference state; PD gains times gain_scale.
  double action_scale = 1.0, reference_start_probability = 0.7, gain_scale = 1.0;
  // Share of those reference starts taken from a clip of the episode's commanded skill, as
  // DeepMimic's reference state initialisation does for its one clip (0: the paper's independent
  // draw, where a skill of one clip out of N starts in its own motion 1/N of the time).
  double matched_start_probability = 0.0;
  // Domain randomisation (env::DomainRandomization; all off by default, the paper has none):
  // ranges [lo, hi] of friction (empty: none), gain scale, motor strength and link masses, the
  // root's centre-of-mass offset (m per axis), the most control steps of action delay, pushes
  // (interval s, velocity m/s), FIELD=SCALE observation noise.
  std::vector<double> dr_friction, dr_gain_scale, dr_motor_strength, dr_mass_scale;
  double dr_com_offset = 0;
  int dr_max_delay_steps = 0;
  double dr_push_interval_s = 0, dr_push_velocity = 0;
  std::vector<std::string> dr_observation_noise;
  // The estimator-free observation: policy and critic without the root's linear velocity.
  bool estimator_free = false;
  // Learning curves (rl/training_eval.h): at every checkpoint this many rollouts of eval_steps,
  // measured into eval.csv; 0: none.
  int eval_trajectories = 0, eval_steps = 150;
  std::string device = "cpu";     // cpu or cuda (a CUDA build of libtorch)
  // Continue the run in run_dir from its latest checkpoint up to `iterations` in all: networks,
  // Adam states, normalisers and counters from the checkpoint, environments, random streams,
  // replay buffer and CALM latents from its training state (rl/train_state.h), so that the
  // result equals an unbroken run's. Without a fitting training state (lost, or another
  // --num_envs) the environments restart and the replay starts empty: close, not identical.
  bool resume = false;
  // Fine-tuning (rl/trainer.cpp InitialiseFrom): a new run starts from this checkpoint's weights
  // and normalisers (a shipped models/NAME/model.pt) instead of fresh networks. The dataset may
  // add skills (matched by name; the label encoder's and the discriminator's label inputs grow,
  // the new skills' columns as init_new_skills says); Adam's moments, the replay buffer and the
  // counters start afresh. With --resume the run's own checkpoint decides instead.
  std::string init;
  // How a skill the model lacks starts: "nearest", as the model's skill whose reference clips'
  // mean root rates (forward, lateral, yaw) are closest to its clips' (its label columns copied),
  // or "fresh" (the networks' own initialisation).
  std::string init_new_skills = "nearest";

  void Register(CLI::App& app);
  void Check() const;
  // These options with CALM's table (lr 2e-5, minibatch 16384, discount 0.99) where the method
  // is calm and the command line did not set them; `replaced`, when given, receives each value
  // put in by name ({"gamma": 0.99, ...}; empty for the other methods), which config.json and
  // the producer records then hold.
  TrainOptions WithMethodDefaults(nlohmann::json* replaced = nullptr) const;

 private:
  const CLI::App* app_ = nullptr;  // which options the command line set
};

// The factor of the penalty weights in iteration `iteration` (0-based) under the ramp.
double PenaltyScale(const TrainOptions& options, int iteration);
// The KL target of the learning-rate schedule at `iteration`: 0 (fixed rate) before
// desired_kl_start, desired_kl from then on.
double DesiredKl(const TrainOptions& options, int iteration);
// The weight of the skill-velocity reward in iteration `iteration` (0-based).
double SkillVelocityWeight(const TrainOptions& options, int iteration);
// w_tracking at `iteration` (0-based) under its fade.
double TrackingWeight(const TrainOptions& options, int iteration);

void RunTraining(const TrainOptions& options);

}  // namespace csi::rl
