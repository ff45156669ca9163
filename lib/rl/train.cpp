#include "rl/train.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>

#include "core/error.h"
#include "core/log.h"
#include "core/options.h"
#include "core/run_tool.h"
#include "rl/calm.h"
#include "rl/distributed.h"
#include "rl/losses.h"
#include "rl/skill_velocity.h"
#include "rl/trainer.h"

namespace csi::rl {

void TrainOptions::Register(CLI::App& app) {
  app.add_option("--dataset", dataset, "labelled dataset .npz (csi-label)")->required();
  app.add_option("--robot", robot, "robot yaml (default data/robots/NAME/NAME.yaml of the dataset)");
  app.add_option("-o,--run_dir", run_dir, "run directory to create")->required();
  app_ = &app;
  app.add_option("--method", method, "csi, baseline-i, baseline-ii, camp or calm");
  app.add_option("--iterations", iterations, "training iterations");
  app.add_option("--num_envs", num_envs, "parallel environments");
  core::AddThreadsOption(app, &threads, "environment and torch threads");
  app.add_option("--horizon", horizon, "steps per environment per iteration");
  core::AddSeedOption(app, &seed);
  app.add_option("--learning_rate", learning_rate, "Adam learning rate of every network");
  app.add_option("--gamma", gamma, "discount");
  app.add_option("--lambda", lambda, "GAE lambda");
  app.add_option("--clip", clip, "PPO clip");
  app.add_option("--epochs", epochs, "PPO epochs per iteration");
  app.add_option("--desired_kl", desired_kl,
                 "adapt the PPO learning rate to keep the policy's KL per minibatch near this (0: fixed rate)");
  app.add_option("--desired_kl_start", desired_kl_start,
                 "iteration from which the rate adapts (before it: the fixed --learning_rate)");
  app.add_option("--entropy_coefficient", entropy_coefficient,
                 "PPO entropy bonus: the loss gains -c * sum(log std) (0: none, the paper's)");
  app.add_option("--action_std_fixed", action_std_fixed,
                 "hold every action standard deviation at this value (ASE/CALM: 0.055; 0: learned)");
  app.add_option("--action_std_floor", action_std_floor,
                 "no action standard deviation falls below this (0: no floor)");
  app.add_option("--minibatch_size", minibatch_size, "PPO minibatch size");
  app.add_option("--discriminator_batch", discriminator_batch, "discriminator batch (real and fake each)");
  app.add_option("--discriminator_updates", discriminator_updates, "discriminator steps per iteration");
  app.add_option("--replay_size", replay_size, "policy transitions kept for the discriminator");
  app.add_option("--discriminator_states", discriminator_states,
                 "consecutive states the discriminator sees (2: the paper's transition; ASE and CALM use 10)");
  app.add_option("--discriminator_history", discriminator_history,
                 "an episode's first windows: repeat (its first state) or reference (the frames of the clip it "
                 "starts in before its start, ASE's)");
  app.add_option("--style_termination_steps", style_termination_steps,
                 "end an episode as a fall after this many steps in a row of a style reward below "
                 "--style_termination_reward (0: never; ProtoMotions uses 10)");
  app.add_option("--style_termination_reward", style_termination_reward,
                 "the style reward below which a step counts towards --style_termination_steps");
  app.add_option("--fall_start_share", fall_start_share,
                 "share of the reference starts drawn where episodes fall: by the running fall rate of each bin of "
                 "a clip and skill commanded from it (0: the paper's draw for all)");
  app.add_option("--fall_start_bin_s", fall_start_bin_s, "seconds of a clip in one bin of --fall_start_share");
  app.add_option("--w_style", w_style, "style reward weight");
  app.add_option("--w_weight_decay", w_weight_decay,
                 "discriminator weight-decay loss weight (the paper's 1e-4; Baseline-II has none)");
  app.add_option("--w_joint_velocity", w_joint_velocity, "joint-velocity change penalty weight");
  app.add_option("--w_energy", w_energy, "energy penalty weight");
  app.add_option("--w_action_rate", w_action_rate, "action-rate penalty weight");
  app.add_option("--w_torque", w_torque, "torque penalty weight");
  app.add_option("--checkpoint_every", checkpoint_every, "iterations between checkpoints");
  app.add_option("--max_episode_steps", max_episode_steps, "episode time limit in steps");
  app.add_option("--penalty_ramp_start", penalty_ramp_start, "iteration before which the four penalties are off");
  app.add_option("--penalty_ramp_iterations", penalty_ramp_iterations,
                 "iterations over which the penalties then rise linearly to their weights (0: at once)");
  app.add_option("--w_skill_velocity", w_skill_velocity,
                 "weight of the skill-velocity warm-start reward (0: off, the paper's objective)");
  app.add_option("--skill_velocity_kernel", skill_velocity_kernel,
                 "gaussian exp(-e^2/s) (flat near the target) or laplace exp(-e/sqrt(s)) (a slope up to it)");
  app.add_option("--skill_velocity_width", skill_velocity_width,
                 "scale of both kernel widths' sqrt(s) (1: s_v = 0.25 (1 + |v_c|^2); 0.5 halves the tolerance)");
  app.add_option("--skill_velocity_yaw_width", skill_velocity_yaw_width,
                 "scale of the yaw half's sqrt(s_w) on top of --skill_velocity_width (0.5 halves its tolerance)");
  app.add_option("--skill_velocity_fade_start", skill_velocity_fade_start,
                 "iteration from which the skill-velocity reward fades");
  app.add_option("--skill_velocity_fade_iterations", skill_velocity_fade_iterations,
                 "iterations over which it fades to 0 (0: it never fades)");
  app.add_option("--skill_velocity_floor", skill_velocity_floor,
                 "the skill-velocity weight never falls below this from --skill_velocity_floor_start on (0: no floor)");
  app.add_option("--skill_velocity_floor_start", skill_velocity_floor_start,
                 "iteration from which --skill_velocity_floor holds");
  app.add_option("--w_tracking", w_tracking,
                 "weight of the tracking warm-start reward, DeepMimic's pose and joint-velocity terms against the "
                 "commanded skill's clip (0: off, the paper's objective)");
  app.add_option("--tracking_fade_start", tracking_fade_start, "iteration from which the tracking reward fades");
  app.add_option("--tracking_fade_iterations", tracking_fade_iterations,
                 "iterations over which it fades to 0 (0: it never fades)");
  app.add_option("--adjust_ratio", adjust_ratio,
                 "the paper's Adjust Ratio as we read it: share of episode skill draws weighted to the skills the "
                 "discriminator scores lowest (0: uniform)");
  app.add_flag("--blind_policy", blind_policy,
               "a control: policy and value get a zero skill input (the discriminator keeps the label)");
  app.add_option("--action_scale", action_scale, "PD target = default pose + action_scale * action");
  app.add_option("--reference_start_probability", reference_start_probability,
                 "share of episodes starting from a reference state (else the default pose)");
  app.add_option("--matched_start_probability", matched_start_probability,
                 "share of the reference starts drawn from a clip of the episode's commanded skill (0: any clip, "
                 "the paper's independent draw)");
  app.add_option("--gain_scale", gain_scale, "multiplies every PD gain of the robot yaml");
  app.add_flag("--estimator_free", estimator_free,
               "the policy and its critic observe no root linear velocity (no robot measures it directly); the "
               "discriminator keeps it; the deploy config's layout says so");
  app.add_option("--dr_friction", dr_friction, "domain randomisation: ground and robot friction drawn per episode in LO HI")
      ->expected(2);
  app.add_option("--dr_gain_scale", dr_gain_scale, "domain randomisation: PD gains times a factor in LO HI per episode")->expected(2);
  app.add_option("--dr_motor_strength", dr_motor_strength, "domain randomisation: applied torques times a factor in LO HI per episode")
      ->expected(2);
  app.add_option("--dr_mass_scale", dr_mass_scale, "domain randomisation: every link's mass and inertia times a factor in LO HI per episode")
      ->expected(2);
  app.add_option("--dr_com_offset", dr_com_offset,
                 "domain randomisation: the root's centre of mass moved by up to this many m per axis, per episode");
  app.add_option("--dr_max_delay_steps", dr_max_delay_steps,
                 "domain randomisation: the action reaches the PD loop 0..N control steps late (drawn per episode)");
  app.add_option("--dr_push_interval_s", dr_push_interval_s, "domain randomisation: a push every this many seconds (0: none)");
  app.add_option("--dr_push_velocity", dr_push_velocity, "domain randomisation: a push changes the root's x and y velocity by up to this, m/s");
  app.add_option("--dr_observation_noise", dr_observation_noise,
                 "domain randomisation: FIELD=SCALE uniform noise on policy observation fields (previous_action, "
                 "root_linear_velocity, root_angular_velocity, projected_gravity, joint_positions, joint_velocities)");
  app.add_option("--eval_trajectories", eval_trajectories,
                 "rollouts measured at every checkpoint into eval.csv (0: none)");
  app.add_option("--eval_steps", eval_steps, "steps of each evaluation rollout");
  app.add_option("--device", device, "cpu or cuda");
  app.add_flag("--resume", resume, "continue the run in --run_dir from its latest checkpoint up to --iterations");
  app.add_option("--init", init,
                 "start from this checkpoint's weights and normalisers (a shipped model's model.pt: fine-tuning); "
                 "the dataset may add skills");
  app.add_option("--init_new_skills", init_new_skills,
                 "with --init, a skill the model lacks starts as: nearest (the model's skill whose clips' root rates are "
                 "closest) or fresh");
}

TrainOptions TrainOptions::WithMethodDefaults(nlohmann::json* replaced) const {
  TrainOptions o = *this;
  nlohmann::json put = nlohmann::json::object();
  // Given on the command line: a config file's value does not count, or `--config
  // data/train/paper.yaml` (CSI's table) would silently replace CALM's own table. CLI11 lists
  // only command-line options in parse_order().
  auto method_default = [&](const std::string& name, auto* field, auto value) {
    if (app_) {
      for (const CLI::Option* option : app_->parse_order())
        if (option->check_name("--" + name)) return;
    }
    *field = value;
    put[name] = value;
  };
  if (ParseMethod(method) == Method::kCalm) {  // CALM's table (the paper's supplementary)
    method_default("learning_rate", &o.learning_rate, 2e-5);
    method_default("minibatch_size", &o.minibatch_size, 16384);
    method_default("gamma", &o.gamma, 0.99);
  }
  if (replaced) *replaced = put;
  return o;
}

namespace {

// One option's check: "--gamma 1.5 must be in (0, 1]" names the option and the value it got.
template <typename T>
void Require(bool ok, const char* option, const T& value, const char* rule) {
  if (ok) return;
  std::ostringstream text;
  text << "--" << option << " " << value << " " << rule;
  throw core::UsageError(text.str(), "see csi-train --help");
}

}  // namespace

void TrainOptions::Check() const {
  ParseMethod(method);
  for (auto [option, count] : std::initializer_list<std::pair<const char*, long>>{
           {"iterations", iterations}, {"num_envs", num_envs}, {"threads", threads}, {"horizon", horizon},
           {"epochs", epochs}, {"minibatch_size", minibatch_size}, {"discriminator_batch", discriminator_batch},
           {"replay_size", replay_size}, {"checkpoint_every", checkpoint_every},
           {"discriminator_updates", discriminator_updates}, {"max_episode_steps", max_episode_steps}}) {
    Require(count >= 1, option, count, "must be >= 1");
  }
  // Sizes bounded before anything is allocated from them (1e9 environments, threads or batches
  // ended in std::bad_alloc after a long wait); the replay's memory is checked where it is built.
  for (auto [option, count, most] : std::initializer_list<std::tuple<const char*, long, long>>{
           {"num_envs", num_envs, 65536}, {"threads", threads, 1024}, {"horizon", horizon, 100000},
           {"discriminator_batch", discriminator_batch, 1 << 22}, {"minibatch_size", minibatch_size, 1 << 26},
           {"discriminator_updates", discriminator_updates, 100000}, {"replay_size", replay_size, 1000000000},
           {"iterations", iterations, 100000000}, {"max_episode_steps", max_episode_steps, 10000000}}) {
    Require(count <= most, option, count, ("must be at most " + std::to_string(most)).c_str());
  }
  Require(discriminator_states >= 2 && discriminator_states <= 600, "discriminator_states", discriminator_states,
          "must be in [2, 600] (2: the paper's (s_t, s_t+1))");
  if (discriminator_history != "repeat" && discriminator_history != "reference") {
    throw core::UsageError("--discriminator_history '" + discriminator_history + "' is neither repeat nor reference",
                           "repeat starts an episode's windows with its first state, reference with its clip's frames");
  }
  Require(style_termination_steps >= 0 && style_termination_steps <= 100000, "style_termination_steps",
          style_termination_steps, "must be in [0, 100000] (0: no early termination)");
  Require(std::isfinite(style_termination_reward), "style_termination_reward", style_termination_reward, "must be finite");
  if (init_new_skills != "nearest" && init_new_skills != "fresh") {
    throw core::UsageError("--init_new_skills '" + init_new_skills + "' is neither nearest nor fresh",
                           "nearest starts a new skill as the model's most similar one, fresh from scratch");
  }
  if (!init.empty() && method == "calm") {
    throw core::UsageError("--init '" + init + "' with --method calm", "CALM's latents have no labels to carry over; train it afresh");
  }
  if (style_termination_steps > 0 && method == "calm") {
    throw core::UsageError("--style_termination_steps " + std::to_string(style_termination_steps) + " with --method calm",
                           "the early termination reads the label-conditioned style reward; CALM has latents");
  }
  Require(w_weight_decay >= 0, "w_weight_decay", w_weight_decay, "must be >= 0");
  Require(adjust_ratio >= 0 && adjust_ratio <= 1, "adjust_ratio", adjust_ratio, "must be in [0, 1] (0: uniform skills)");
  Require(fall_start_share >= 0 && fall_start_share <= 1, "fall_start_share", fall_start_share,
          "must be in [0, 1] (0: the paper's draw)");
  Require(fall_start_bin_s > 0 && fall_start_bin_s <= 60, "fall_start_bin_s", fall_start_bin_s, "must be in (0, 60] s");
  if (method == "calm" && fall_start_share > 0) {
    throw core::UsageError("--fall_start_share " + std::to_string(fall_start_share) + " with --method calm",
                           "CALM commands latents, not the skills the fall rates are kept by");
  }
  if (method == "calm" && adjust_ratio > 0) {
    throw core::UsageError("--adjust_ratio " + std::to_string(adjust_ratio) + " with --method calm",
                           "CALM commands latents, not labels: its skill draw cannot be weighted");
  }
  if (method == "baseline-ii" && app_ && app_->count("--w_weight_decay") > 0 && w_weight_decay > 0) {
    throw core::UsageError("--w_weight_decay " + std::to_string(w_weight_decay) + " with --method baseline-ii",
                           "Baseline-II is CSI without the weight decay: use --method csi for a weight");
  }
  Require(learning_rate > 0, "learning_rate", learning_rate, "must be > 0");
  Require(gamma > 0 && gamma <= 1, "gamma", gamma, "must be in (0, 1]");
  Require(lambda >= 0 && lambda <= 1, "lambda", lambda, "must be in [0, 1]");
  Require(clip > 0, "clip", clip, "must be > 0");
  Require(desired_kl >= 0, "desired_kl", desired_kl, "must be >= 0 (0 keeps the learning rate fixed)");
  Require(desired_kl_start >= 0, "desired_kl_start", desired_kl_start, "must be >= 0");
  Require(entropy_coefficient >= 0 && entropy_coefficient <= 1, "entropy_coefficient", entropy_coefficient,
          "must be in [0, 1] (0: no entropy bonus)");
  Require(action_std_fixed >= 0 && action_std_fixed <= 10, "action_std_fixed", action_std_fixed,
          "must be in [0, 10] (0: learned)");
  Require(action_std_floor >= 0 && action_std_floor <= 10, "action_std_floor", action_std_floor,
          "must be in [0, 10] (0: no floor)");
  if (action_std_fixed > 0 && action_std_floor > 0) {
    throw core::UsageError("--action_std_fixed " + std::to_string(action_std_fixed) + " with --action_std_floor " +
                               std::to_string(action_std_floor),
                           "a fixed standard deviation needs no floor: give one of them");
  }
  Require(eval_trajectories >= 0, "eval_trajectories", eval_trajectories, "must be >= 0 (0: no evaluation)");
  Require(eval_steps >= 2, "eval_steps", eval_steps, "must be >= 2");
  Require(w_skill_velocity >= 0, "w_skill_velocity", w_skill_velocity, "must be >= 0");
  ParseVelocityKernel(skill_velocity_kernel);
  Require(skill_velocity_width > 0, "skill_velocity_width", skill_velocity_width, "must be > 0 (1: the default widths)");
  Require(skill_velocity_yaw_width > 0, "skill_velocity_yaw_width", skill_velocity_yaw_width,
          "must be > 0 (1: the yaw half as wide as the linear one)");
  Require(skill_velocity_fade_start >= 0, "skill_velocity_fade_start", skill_velocity_fade_start, "must be >= 0");
  Require(skill_velocity_fade_iterations >= 0, "skill_velocity_fade_iterations", skill_velocity_fade_iterations,
          "must be >= 0");
  Require(skill_velocity_floor >= 0 && skill_velocity_floor <= w_skill_velocity, "skill_velocity_floor",
          skill_velocity_floor, "must be in [0, --w_skill_velocity] (0: no floor)");
  Require(skill_velocity_floor_start >= 0, "skill_velocity_floor_start", skill_velocity_floor_start, "must be >= 0");
  Require(w_tracking >= 0, "w_tracking", w_tracking, "must be >= 0");
  Require(tracking_fade_start >= 0, "tracking_fade_start", tracking_fade_start, "must be >= 0");
  Require(tracking_fade_iterations >= 0, "tracking_fade_iterations", tracking_fade_iterations, "must be >= 0");
  Require(penalty_ramp_start >= 0, "penalty_ramp_start", penalty_ramp_start, "must be >= 0");
  Require(penalty_ramp_iterations >= 0, "penalty_ramp_iterations", penalty_ramp_iterations, "must be >= 0");
  // The environment's values against the bounds every reader of them applies (env::kBounds).
  if (std::string problem = env::EnvOptionsProblem(EnvOptionsFrom(*this)); !problem.empty()) {
    throw core::UsageError("--" + problem, "see csi-train --help");
  }
  if (device != "cpu" && device != "cuda") throw core::UsageError("--device '" + device + "' is neither cpu nor cuda");
}

double PenaltyScale(const TrainOptions& options, int iteration) {
  if (iteration < options.penalty_ramp_start) return 0.0;
  if (options.penalty_ramp_iterations == 0) return 1.0;
  return std::min(1.0, double(iteration - options.penalty_ramp_start + 1) / options.penalty_ramp_iterations);
}

double DesiredKl(const TrainOptions& options, int iteration) {
  return iteration < options.desired_kl_start ? 0.0 : options.desired_kl;
}

namespace {
// `weight` until `start`, then down linearly to 0 over `iterations` (0: never).
double Faded(double weight, int start, int iterations, int iteration) {
  if (iterations == 0 || iteration < start) return weight;
  return weight * std::max(0.0, 1.0 - double(iteration - start + 1) / iterations);
}
}  // namespace

double SkillVelocityWeight(const TrainOptions& options, int iteration) {
  const double faded = Faded(options.w_skill_velocity, options.skill_velocity_fade_start,
                             options.skill_velocity_fade_iterations, iteration);
  if (iteration < options.skill_velocity_floor_start) return faded;
  return std::max(faded, options.skill_velocity_floor);
}

double TrackingWeight(const TrainOptions& options, int iteration) {
  return Faded(options.w_tracking, options.tracking_fade_start, options.tracking_fade_iterations, iteration);
}

void RunTraining(const TrainOptions& options) {
  const Distributed& ranks = Distributed::World();
  try {
    TrainOnThisRank(options, ranks);
  } catch (const core::Error& e) {
    // One rank's failure ends the job (the others would wait in the next allreduce forever).
    if (ranks.size() == 1) throw;
    core::ReportError(e.what(), "rank " + std::to_string(ranks.rank()) + ": " + e.hint(), static_cast<int>(e.code()));
    ranks.Abort(static_cast<int>(e.code()));
  } catch (const std::exception& e) {
    if (ranks.size() == 1) throw;
    core::ReportError(e.what(), "rank " + std::to_string(ranks.rank()), 1);
    ranks.Abort(1);
  }
}

}  // namespace csi::rl
