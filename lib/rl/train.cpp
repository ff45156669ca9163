#include "rl/train.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"
#include "core/options.h"
#include "core/progress.h"
#include "core/random_state.h"
#include "core/run_tool.h"
#include "formats/artifact.h"
#include "rl/calm.h"
#include "rl/checkpoint.h"
#include "rl/discriminator_learner.h"
#include "rl/discriminator_windows.h"
#include "rl/distributed.h"
#include "rl/env/vec_env.h"
#include "rl/losses.h"
#include "rl/numerical_health.h"
#include "rl/ppo.h"
#include "rl/replay.h"
#include "rl/skill_sampling.h"
#include "rl/rollout_storage.h"
#include "rl/skill_velocity.h"
#include "rl/train_state.h"
#include "rl/training_eval.h"
#include "rl/training_health.h"

namespace csi::rl {
namespace fs = std::filesystem;
namespace {

torch::Tensor FromVector(const std::vector<float>& v, int64_t rows, int64_t cols) {
  return torch::from_blob(const_cast<float*>(v.data()), {rows, cols}, torch::kFloat).clone();
}

}  // namespace

void TrainOptions::Register(CLI::App& app) {
  app.add_option("--dataset", dataset, "labelled dataset .npz (csi-label)")->required();
  app.add_option("--robot", robot, "robot yaml (default data/robots/NAME/NAME.yaml of the dataset)");
  app.add_option("-o,--run_dir", run_dir, "run directory to create")->required();
  app_ = &app;
  app.add_option("--method", method, "csi, baseline-i, baseline-ii, camp or calm");
  app.add_option("--iterations", iterations, "training iterations");
  app.add_option("--num_envs", num_envs, "parallel environments");
  app.add_option("--threads", threads, "environment and torch threads");
  app.add_option("--horizon", horizon, "steps per environment per iteration");
  app.add_option("--seed", seed, "random seed");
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
  app.add_option("--minibatch_size", minibatch_size, "PPO minibatch size");
  app.add_option("--discriminator_batch", discriminator_batch, "discriminator batch (real and fake each)");
  app.add_option("--discriminator_updates", discriminator_updates, "discriminator steps per iteration");
  app.add_option("--replay_size", replay_size, "policy transitions kept for the discriminator");
  app.add_option("--discriminator_states", discriminator_states,
                 "consecutive states the discriminator sees (2: the paper's transition; ASE and CALM use 10)");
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
  app.add_option("--skill_velocity_fade_start", skill_velocity_fade_start,
                 "iteration from which the skill-velocity reward fades");
  app.add_option("--skill_velocity_fade_iterations", skill_velocity_fade_iterations,
                 "iterations over which it fades to 0 (0: it never fades)");
  app.add_option("--adjust_ratio", adjust_ratio,
                 "the paper's Adjust Ratio as we read it: share of episode skill draws weighted to the skills the "
                 "discriminator scores lowest (0: uniform)");
  app.add_flag("--blind_policy", blind_policy,
               "a control: policy and value get a zero skill input (the discriminator keeps the label)");
  app.add_option("--action_scale", action_scale, "PD target = default pose + action_scale * action");
  app.add_option("--reference_start_probability", reference_start_probability,
                 "share of episodes starting from a reference state (else the default pose)");
  app.add_option("--gain_scale", gain_scale, "multiplies every PD gain of the robot yaml");
  app.add_option("--eval_trajectories", eval_trajectories,
                 "rollouts measured at every checkpoint into eval.csv (0: none)");
  app.add_option("--eval_steps", eval_steps, "steps of each evaluation rollout");
  app.add_option("--device", device, "cpu or cuda");
  app.add_flag("--resume", resume, "continue the run in --run_dir from its latest checkpoint up to --iterations");
}

TrainOptions TrainOptions::WithMethodDefaults() const {
  TrainOptions o = *this;
  // Given on the command line: a config file's value does not count, or `--config
  // data/train/paper.yaml` (CSI's table) would silently replace CALM's own table. CLI11 lists
  // only command-line options in parse_order().
  auto given = [&](const char* name) {
    if (!app_) return false;
    for (const CLI::Option* option : app_->parse_order())
      if (option->check_name(name)) return true;
    return false;
  };
  if (ParseMethod(method) == Method::kCalm) {  // CALM's table (the paper's supplementary)
    if (!given("--learning_rate")) o.learning_rate = 2e-5;
    if (!given("--minibatch_size")) o.minibatch_size = 16384;
    if (!given("--gamma")) o.gamma = 0.99;
  }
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
           {"replay_size", replay_size}, {"checkpoint_every", checkpoint_every}}) {
    Require(count >= 1, option, count, "must be >= 1");
  }
  Require(discriminator_states >= 2 && discriminator_states <= 600, "discriminator_states", discriminator_states,
          "must be in [2, 600] (2: the paper's (s_t, s_t+1))");
  Require(w_weight_decay >= 0, "w_weight_decay", w_weight_decay, "must be >= 0");
  Require(adjust_ratio >= 0 && adjust_ratio <= 1, "adjust_ratio", adjust_ratio, "must be in [0, 1] (0: uniform skills)");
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
  Require(eval_trajectories >= 0, "eval_trajectories", eval_trajectories, "must be >= 0 (0: no evaluation)");
  Require(eval_steps >= 2, "eval_steps", eval_steps, "must be >= 2");
  Require(w_skill_velocity >= 0, "w_skill_velocity", w_skill_velocity, "must be >= 0");
  ParseVelocityKernel(skill_velocity_kernel);
  Require(skill_velocity_fade_start >= 0, "skill_velocity_fade_start", skill_velocity_fade_start, "must be >= 0");
  Require(skill_velocity_fade_iterations >= 0, "skill_velocity_fade_iterations", skill_velocity_fade_iterations,
          "must be >= 0");
  Require(penalty_ramp_start >= 0, "penalty_ramp_start", penalty_ramp_start, "must be >= 0");
  Require(penalty_ramp_iterations >= 0, "penalty_ramp_iterations", penalty_ramp_iterations, "must be >= 0");
  Require(action_scale > 0, "action_scale", action_scale, "must be > 0");
  Require(gain_scale > 0, "gain_scale", gain_scale, "must be > 0");
  Require(reference_start_probability >= 0 && reference_start_probability <= 1, "reference_start_probability",
          reference_start_probability, "must be in [0, 1]");
  if (device != "cpu" && device != "cuda") throw core::UsageError("--device '" + device + "' is neither cpu nor cuda");
}

// log.csv's columns, one row per iteration. Columns are only ever appended: an older run's
// header must stay a prefix of this one when it is resumed (TruncateRunCsv pads its rows).
core::CsvTable TrainingLogTable(int64_t labels) {
  core::CsvTable table({{"iteration", 0}, {"env_steps", 0}, {"steps_per_s", 1}});
  for (const char* reward :
       {"reward_style", "reward_joint_velocity", "reward_energy", "reward_action_rate", "reward_torque"}) {
    table.Add(reward, 5);
  }
  table.Add("episode_length", 2);
  for (const char* d : {"d_real", "d_fake", "d_mismatched"}) table.Add(d, 4);  // mean D (sigmoid) on each batch
  for (const char* loss : {"loss_imitation", "loss_condition_aware", "loss_weight_decay", "loss_gradient_penalty",
                           "policy_loss", "value_loss"}) {
    table.Add(loss, 5);
  }
  for (const char* column : {"seconds_env", "seconds_inference", "seconds_ppo", "seconds_discriminator",
                             "seconds_allreduce", "penalty_scale", "reward_skill_velocity", "w_skill_velocity",
                             "approx_kl", "learning_rate"}) {
    table.Add(column);
  }
  // Mean D on policy samples, per commanded skill.
  for (int64_t l = 0; l < labels; ++l) table.Add("d_policy_skill_" + std::to_string(l));
  table.Add("action_std");
  return table;
}

double PenaltyScale(const TrainOptions& options, int iteration) {
  if (iteration < options.penalty_ramp_start) return 0.0;
  if (options.penalty_ramp_iterations == 0) return 1.0;
  return std::min(1.0, double(iteration - options.penalty_ramp_start + 1) / options.penalty_ramp_iterations);
}

double DesiredKl(const TrainOptions& options, int iteration) {
  return iteration < options.desired_kl_start ? 0.0 : options.desired_kl;
}

double SkillVelocityWeight(const TrainOptions& options, int iteration) {
  if (options.skill_velocity_fade_iterations == 0 || iteration < options.skill_velocity_fade_start) {
    return options.w_skill_velocity;
  }
  const double left = 1.0 - double(iteration - options.skill_velocity_fade_start + 1) / options.skill_velocity_fade_iterations;
  return options.w_skill_velocity * std::max(0.0, left);
}

namespace {

// The checkpoint with the most iterations in a run directory, with that count; ("", 0) if none.
std::pair<std::string, int> LatestCheckpoint(const std::string& run_dir) {
  std::pair<std::string, int> latest{"", 0};
  for (const auto& entry : fs::directory_iterator(run_dir)) {
    const std::string name = entry.path().filename().string();
    int done = 0;
    char tail = 0;
    if (std::sscanf(name.c_str(), "checkpoint_%d.p%c", &done, &tail) == 2 && tail == 't' &&
        name == "checkpoint_" + std::to_string(done) + ".pt" && done > latest.second) {
      latest = {entry.path().string(), done};
    }
  }
  return latest;
}

// The run directory as --resume needs it: with --resume the checkpoint to continue from (with
// its iteration count), which must be fewer than --iterations; without, ("", 0) and the
// directory must be new or empty (nothing a user trained is overwritten).
std::pair<std::string, int> CheckRunDirectory(const TrainOptions& options) {
  if (!options.resume) {
    if (fs::exists(options.run_dir) && !fs::is_empty(options.run_dir)) {
      throw core::UsageError("run directory '" + options.run_dir + "' exists and is not empty",
                             "pick a new --run_dir, or pass --resume to continue it");
    }
    return {"", 0};
  }
  if (!fs::is_directory(options.run_dir)) {
    throw core::UsageError("--resume: run directory '" + options.run_dir + "' does not exist", "drop --resume to start it");
  }
  const std::pair<std::string, int> latest = LatestCheckpoint(options.run_dir);
  if (latest.second == 0) {
    throw core::UsageError("--resume: no checkpoint_N.pt in '" + options.run_dir + "'", "start a new run without --resume");
  }
  if (latest.second >= options.iterations) {
    throw core::UsageError("--resume: the run already has " + std::to_string(latest.second) + " iterations (--iterations " +
                               std::to_string(options.iterations) + ")",
                           "pass --iterations larger than " + std::to_string(latest.second));
  }
  return latest;
}

// A checkpoint's header against what this command would train: the same method, robot, labels,
// action size and discriminator window (the observation size CheckObservationSize tests).
void CheckResumable(const nlohmann::json& h, const std::string& path, const TrainOptions& options,
                    const std::string& robot_name, const std::vector<std::string>& label_names, int64_t action_size) {
  if (h.value("method", std::string()) == options.method && h.value("robot", std::string()) == robot_name &&
      h["label_names"] == nlohmann::json(label_names) && h["action_size"] == action_size &&
      h.value("discriminator_states", 2) == options.discriminator_states) {
    return;
  }
  throw core::UsageError(path + " is a " + h.value("method", std::string("?")) + " run of " +
                             h.value("robot", std::string("?")) + " with labels " + h["label_names"].dump() +
                             "; this command trains " + options.method + " on " + robot_name + " with " +
                             nlohmann::json(label_names).dump() + " (or another --discriminator_states: it was " +
                             std::to_string(h.value("discriminator_states", 2)) + ")",
                         "resume with the run's own --dataset, --method and --discriminator_states");
}

EnvOptions EnvOptionsFrom(const TrainOptions& options) {
  EnvOptions env;
  env.max_episode_steps = options.max_episode_steps;
  env.action_scale = options.action_scale;
  env.reference_start_probability = options.reference_start_probability;
  env.sim.gain_scale = options.gain_scale;
  return env;
}

PpoOptions PpoOptionsFrom(const TrainOptions& options) {
  PpoOptions ppo;
  ppo.clip = options.clip;
  ppo.learning_rate = options.learning_rate;
  ppo.epochs = options.epochs;
  ppo.desired_kl = options.desired_kl;
  ppo.entropy_coefficient = options.entropy_coefficient;
  ppo.minibatch_size = options.minibatch_size;
  return ppo;
}

// The discriminator's step as the method has it; `labels` skills, windows of `window_width`
// floats, the batch split over the ranks (their gradients are averaged).
DiscriminatorLearnerOptions DiscriminatorOptionsFrom(const TrainOptions& options, Method method, int64_t labels,
                                                     int64_t window_width, const Distributed& ranks) {
  DiscriminatorLearnerOptions disc;
  disc.method = method;
  disc.weights = DiscriminatorWeights::For(method);
  if (method != Method::kBaselineII) disc.weights.weight_decay = options.w_weight_decay;
  disc.learning_rate = options.learning_rate;
  disc.updates = options.discriminator_updates;
  disc.batch = options.discriminator_batch / ranks.size();
  disc.labels = labels;
  disc.window_width = window_width;
  return disc;
}

void TrainOnThisRank(const TrainOptions& given_options, const Distributed& ranks) {
  given_options.Check();
  const std::optional<NanInjection> inject = NanInjectionFromEnvironment();  // before anything is written
  const TrainOptions options = given_options.WithMethodDefaults();
  const Method method = ParseMethod(options.method);
  const bool calm = method == Method::kCalm;
  const CalmOptions calm_options;
  if (options.num_envs % ranks.size() != 0 || options.discriminator_batch < ranks.size() ||
      options.minibatch_size < ranks.size()) {
    throw core::UsageError("--num_envs " + std::to_string(options.num_envs) + " does not split evenly over " +
                               std::to_string(ranks.size()) + " ranks (or a batch is smaller than the rank count)",
                           "--num_envs, --minibatch_size and --discriminator_batch are totals over all ranks");
  }
  if (!ranks.is_root()) core::SetLogLevel(std::max(core::GetLogLevel(), core::LogLevel::kError));
  const std::pair<std::string, int> resume_from = CheckRunDirectory(options);
  ranks.Barrier();  // every rank checked the run directory before rank 0 writes into it
  torch::Device device(options.device == "cuda" ? torch::kCUDA : torch::kCPU);
  if (device.is_cuda() && !torch::cuda::is_available()) {
    throw core::UsageError("--device cuda but this libtorch has no CUDA device", "use --device cpu");
  }
  torch::set_num_threads(options.threads);
  // Every rank has its own streams. A resumed run restores them from the checkpoint's training
  // state; without one it draws fresh streams (hence the offset).
  const uint64_t seed = options.seed + static_cast<uint64_t>(resume_from.second) + 1000003ull * ranks.rank();
  torch::manual_seed(seed);
  auto generator = torch::make_generator<torch::CPUGeneratorImpl>(seed);

  core::LogHeading("loading");
  formats::Artifact dataset = formats::ReadArtifact(options.dataset, "dataset");
  std::string robot_path = options.robot;
  const std::string robot_name = dataset.meta().value("robot", std::string());
  if (robot_path.empty()) robot_path = robot::ShippedRobotPath(robot_name);
  robot::Robot robot = robot::LoadRobot(robot_path, {}, false);
  ReferenceMotions refs(robot, dataset);
  const int64_t labels = static_cast<int64_t>(refs.label_names().size());
  const int window_states = options.discriminator_states;
  ReferenceTransitions reference = BuildReferenceTransitions(robot, refs, window_states);
  const torch::Tensor real = reference.windows;
  const torch::Tensor skill_rates = SkillRootRates(robot, refs, labels);
  const VelocityKernel velocity_kernel = ParseVelocityKernel(options.skill_velocity_kernel);
  core::LogInfo(robot.config.name, ": ", labels, " skills, ", real.size(0), " reference windows of ", window_states, " states");

  const EnvOptions env_options = EnvOptionsFrom(options);
  VecEnv envs(robot, &refs, static_cast<int>(labels), options.num_envs / ranks.size(), options.threads, env_options, seed);
  const int64_t n = envs.num_envs(), na = envs.action_size(), no = envs.observation_size(), ds = envs.state_size();

  // What policy, value and discriminator are conditioned on: a label (one-hot for CAMP, through
  // the encoder for CSI and its baselines) or, for CALM, a motion latent.
  nlohmann::json sizes = {{"observation_size", no}, {"action_size", na}, {"label_names", refs.label_names()},
                          {"state_layout", StateLayout(robot)}, {"method", options.method},
                          {"env", EnvOptionsToJson(env_options)}, {"blind_policy", options.blind_policy},
                          {"discriminator_states", window_states}};
  if (calm) {
    sizes["latent_size"] = calm_options.latent;
    sizes["window"] = calm_options.window;
    core::LogInfo("calm: learning rate ", options.learning_rate, ", minibatch ", options.minibatch_size, ", gamma ",
                  options.gamma, ", latent ", calm_options.latent, ", window ", calm_options.window);
  }
  ActorCritic model{nullptr};
  Mlp discriminator{nullptr};
  MotionEncoder encoder{nullptr};
  BuildNetworks(sizes, &model, &discriminator, &encoder);
  std::unique_ptr<ReferenceWindows> windows;
  if (calm) windows = std::make_unique<ReferenceWindows>(robot, refs, calm_options.window);
  PpoLearner ppo(model, PpoOptionsFrom(options), ranks);
  const int64_t window_width = window_states * ds;
  DiscriminatorLearnerOptions disc_options = DiscriminatorOptionsFrom(options, method, labels, window_width, ranks);
  disc_options.calm = calm_options;
  DiscriminatorLearner disc(discriminator, calm ? encoder : MotionEncoder{nullptr}, windows.get(), reference, disc_options,
                            ranks);
  RunningNormalizer obs_norm(no), state_norm(ds);
  state_norm.Update(real.slice(1, 0, ds));
  Replay replay(options.replay_size, window_width + (calm ? calm_options.latent : 0));  // CALM keeps each window's latent
  StateHistory history(n, ds, window_states);
  std::vector<double> label_weights;  // --adjust_ratio: the skill draw of later episodes (empty: uniform)

  long env_steps = 0;
  if (options.resume) {
    Checkpoint saved = LoadCheckpoint(resume_from.first);
    const nlohmann::json& h = saved.header;
    CheckObservationSize(h, no, resume_from.first);
    CheckResumable(h, resume_from.first, options, robot.config.name, refs.label_names(), na);
    if (!RestoreTrainingState(resume_from.first, saved, model, discriminator, ppo.optimizer(), disc.optimizer(),
                              calm ? &encoder : nullptr)) {
      core::LogWarning(resume_from.first, " holds no optimiser states: Adam restarts from zero moments");
    }
    obs_norm = saved.observations;
    state_norm = saved.states;
    env_steps = h.value("env_steps", 0L);
    core::LogInfo("resuming ", options.run_dir, " after iteration ", resume_from.second, " (", env_steps, " env steps)");
  }
  // Every rank starts from rank 0's parameters (a resumed run's are equal anyway).
  {
    std::vector<torch::Tensor> shared = model->parameters();
    for (const auto& p : disc.parameters()) shared.push_back(p);
    ranks.Broadcast(shared);
  }
  if (ranks.size() > 1) core::LogInfo(ranks.size(), " ranks x ", options.num_envs / ranks.size(), " environments");

  // Rank 0 alone writes the run directory.
  const std::string log_path = options.run_dir + "/log.csv";
  const core::CsvTable log_table = TrainingLogTable(labels);
  std::ofstream log;
  if (ranks.is_root()) {
  fs::create_directories(options.run_dir);
  if (options.resume) TruncateRunCsv(log_path, resume_from.second, log_table.Header());  // first: it may refuse
  core::WriteFileAtomically(options.run_dir + (options.resume ? "/config_resume_" + std::to_string(resume_from.second) : "/config") +
                                ".json",
                            core::Invocation().dump(2) + "\n");
  log.open(log_path, options.resume ? std::ios::app : std::ios::trunc);
  if (!options.resume) log << log_table.Header() << "\n";
  }
  TrainingEvaluator evaluator({options.eval_trajectories, options.eval_steps, options.threads, 7}, options.run_dir,
                              options.dataset, robot_path, refs.label_names());
  if (ranks.is_root()) evaluator.Start(options.resume, resume_from.second);

  auto normalize_transition = [&](const torch::Tensor& t) { return NormalizeWindows(t, state_norm); };
  auto one_hot = [&](const torch::Tensor& l) { return torch::one_hot(l.to(torch::kLong), labels).to(torch::kFloat); };

  // CALM commands latents instead of labels (rl/calm.h).
  std::unique_ptr<CalmLatents> latents;
  if (calm) {
    latents = std::make_unique<CalmLatents>(*windows, encoder, calm_options, n, seed ^ 0x9e3779b97f4a7c15ull);
    latents->RefreshAll(state_norm);
  }

  // What the checkpoint leaves out (environments, random streams, replay, CALM's latents), as
  // this rank has it now.
  auto current_state = [&](int done) {
    TrainState st;
    st.header = {{"iteration", done}, {"num_envs", n}, {"ranks", ranks.size()}, {"rank", ranks.rank()},
                 {"replay_size", options.replay_size}, {"method", options.method}};
    st.envs = envs.Snapshot();
    st.blow_ups = envs.blow_ups();
    st.generator = generator.get_state();
    st.default_generator = at::detail::getDefaultCPUGenerator().get_state();
    // Copies of the filled rows: a view would drag the whole capacity's storage into the file.
    st.replay = replay.data.slice(0, 0, replay.size).clone();
    st.replay_labels = replay.labels.slice(0, 0, replay.size).clone();
    st.replay_next = replay.next;
    st.label_weights = label_weights;
    if (window_states > 2) {  // K = 2 needs no history: each window is (s_t, s_t+1)
      st.history = history.history().clone();
      st.history_fresh = history.fresh();
    }
    if (calm) {
      CalmLatents::Snapshot calm_state = latents->Save();
      st.latents = calm_state.latents;
      st.hold = calm_state.hold;
      st.latent_labels = calm_state.labels;
      st.latent_rng = calm_state.rng;
    }
    return st;
  };
  // Why a state file cannot continue this run exactly ("" when it can).
  auto mismatch = [&](const TrainState& st) -> std::string {
    const std::pair<const char*, int64_t> now[] = {{"num_envs", n}, {"ranks", ranks.size()}, {"replay_size", options.replay_size}};
    for (const auto& [key, want] : now) {
      if (st.header.value(key, int64_t{-1}) != want) {
        return std::string(key) + " was " + st.header.value(key, nlohmann::json()).dump() + ", now " + std::to_string(want);
      }
    }
    if (st.replay.size(1) != replay.data.size(1)) return "the replay width differs";
    if (st.replay.size(0) > options.replay_size) return "it holds more replay rows than --replay_size";
    if (calm != st.latents.defined()) return "the method differs";
    if (window_states > 2 && (!st.history.defined() || st.history.sizes() != history.history().sizes())) {
      return "it holds no state history of this --discriminator_states";
    }
    return "";
  };
  auto restore_state = [&](const TrainState& st) {
    envs.Restore(st.envs);
    envs.set_blow_ups(st.blow_ups);
    generator.set_state(st.generator);
    at::Generator global = at::detail::getDefaultCPUGenerator();  // a handle on the global one
    global.set_state(st.default_generator);
    replay.data.slice(0, 0, st.replay.size(0)).copy_(st.replay);
    replay.labels.slice(0, 0, st.replay.size(0)).copy_(st.replay_labels);
    replay.size = st.replay.size(0);
    replay.next = st.replay_next;
    if (window_states > 2) history.Restore(st.history, st.history_fresh);
    label_weights = st.label_weights;
    envs.SetLabelWeights(label_weights);
    if (calm) latents->Restore({st.latents, st.hold, st.latent_labels, st.latent_rng});
  };

  // Checkpoints: the networks and normalisers (libtorch archive) with a JSON sidecar header from
  // rank 0, and every rank's training state beside it. The environments then continue from
  // their own snapshot in rebuilt Bullet worlds, as a run resumed from this checkpoint does, so
  // that both go on identically. Older state files go once the new checkpoint is complete.
  auto checkpoint = [&](int done) {
    TrainState st = current_state(done);
    SaveTrainState(TrainStatePath(options.run_dir, done, ranks.rank(), ranks.size()), st);
    ranks.Barrier();
    if (ranks.is_root()) {
      Checkpoint c;
      c.model = model;
      c.discriminator = discriminator;
      c.motion_encoder = encoder;
      c.observations = obs_norm;
      c.states = state_norm;
      c.policy_optimizer = &ppo.optimizer();
      c.discriminator_optimizer = &disc.optimizer();
      c.header = sizes;
      c.header.update({{"format", "checkpoint"}, {"format_version", 1}, {"producer", core::Invocation()},
                       {"iteration", done}, {"env_steps", env_steps}, {"robot", robot.config.name},
                       {"dataset", options.dataset}});
      SaveCheckpoint(options.run_dir + "/checkpoint_" + std::to_string(done) + ".pt", c);
    }
    ranks.Barrier();
    for (const auto& entry : fs::directory_iterator(options.run_dir)) {
      int older = 0;
      const std::string name = entry.path().filename().string();
      if (std::sscanf(name.c_str(), "checkpoint_%d.state", &older) == 1 && older < done &&
          entry.path().string() == TrainStatePath(options.run_dir, older, ranks.rank(), ranks.size())) {
        fs::remove(entry.path());
      }
    }
    envs.Restore(st.envs);
  };

  // A resumed run continues exactly when its checkpoint's training state is there and fits.
  if (options.resume) {
    const std::string state_path = TrainStatePath(options.run_dir, resume_from.second, ranks.rank(), ranks.size());
    std::string why = core::FileExists(state_path) ? "" : "there is no " + state_path;
    TrainState st;
    if (why.empty()) {
      st = LoadTrainState(state_path);
      why = mismatch(st);
    }
    if (why.empty()) {
      restore_state(st);
      core::LogInfo("continuing exactly from ", state_path);
    } else {
      core::LogWarning("resuming approximately (", why, "): environments restart, the replay buffer starts empty "
                       "and the random streams are fresh");
    }
  }

  core::LogHeading("training");
  const int first = resume_from.second;
  const long first_env_steps = env_steps;
  // Counted in env steps (all ranks), so the line shows steps/s beside the ETA.
  core::Progress progress("train", long(options.iterations - first) * options.horizon * n * ranks.size(), "env steps");
  long episodes = 0;  // ended in this iteration: the mean episode length is steps / episodes
  // Numerical health (rl/numerical_health.h): observations, reward terms, losses and the PPO
  // gradient are checked every iteration, before the iteration writes anything.
  int last_saved = first;
  auto health_hint = [&] {
    return last_saved > 0 ? "the last good state is " + options.run_dir + "/checkpoint_" + std::to_string(last_saved) +
                                ".pt: --resume goes on from it (a lower --learning_rate, or check the robot model)"
                          : std::string("no checkpoint was written: lower --learning_rate, or check the robot model");
  };
  auto require_finite = [&](torch::Tensor values, const char* term, int iteration) {
    if (inject && inject->Hits(term, iteration)) {
      torch::Tensor first_value = values;
      while (first_value.dim() > 0) first_value = first_value[0];
      first_value.fill_(std::numeric_limits<float>::quiet_NaN());
    }
    RequireFinite(values, term, iteration, health_hint());
  };
  auto require_finite_value = [&](double value, const char* term, int iteration) {
    RequireFinite(inject && inject->Hits(term, iteration) ? std::numeric_limits<double>::quiet_NaN() : value, term,
                  iteration, health_hint());
  };
  auto start = std::chrono::steady_clock::now();
  int completed = first;
  for (int it = first; it < options.iterations; ++it) {
    if (ranks.Any(core::InterruptRequested())) {  // all ranks stop at the same iteration
      if (completed > first) checkpoint(completed);
      throw core::InterruptedError("interrupted after " + std::to_string(completed) + " iterations",
                                   completed > 0 ? "the run's last state is in " + options.run_dir + "/checkpoint_" +
                                                       std::to_string(completed) + ".pt"
                                                 : "no iteration had finished; nothing was saved");
    }
    episodes = 0;
    // Seconds of this iteration by phase: stepping the environments (physics, features),
    // network inference during the rollout, the PPO update, the discriminator update.
    double t_env = 0, t_inference = 0, t_ppo = 0, t_disc = 0;
    const double communication_before = ranks.communication_seconds();
    auto clock = [] { return std::chrono::steady_clock::now(); };
    auto since = [](std::chrono::steady_clock::time_point t0) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    RolloutStorage storage;
    for (int step = 0; step < options.horizon; ++step) {
      torch::Tensor obs = FromVector(envs.observations(), n, no);
      require_finite(obs, "observation", it + 1);
      obs_norm.Update(obs, ranks);
      torch::Tensor obs_n = obs_norm.Normalize(obs);
      torch::Tensor label = calm ? torch::tensor(latents->labels(), torch::kLong) : torch::tensor(envs.labels(), torch::kLong);
      torch::Tensor cond = calm ? latents->latents().clone() : one_hot(label);
      torch::Tensor policy_cond = options.blind_policy ? torch::zeros_like(cond) : cond;
      torch::Tensor state = FromVector(envs.states(), n, ds);
      torch::Tensor action, log_prob, value;
      auto t0 = clock();
      {
        torch::NoGradGuard no_grad;
        torch::Tensor mean = model->Mean(obs_n, policy_cond);
        action = mean + model->policy->log_std.exp() * torch::randn(mean.sizes(), generator);
        log_prob = model->policy->LogProb(mean, action);
        value = model->Value(obs_n, policy_cond);
      }
      t_inference += since(t0);
      std::vector<float> actions(action.data_ptr<float>(), action.data_ptr<float>() + n * na);
      t0 = clock();
      envs.Step(actions.data());
      t_env += since(t0);
      env_steps += n * ranks.size();
      torch::Tensor next_state = FromVector(envs.next_states(), n, ds);
      torch::Tensor terminated = torch::tensor(std::vector<float>(envs.terminated().begin(), envs.terminated().end()));
      torch::Tensor timed_out = torch::tensor(std::vector<float>(envs.timed_out().begin(), envs.timed_out().end()));
      // Time-outs bootstrap: their value is added to the reward of the last step.
      torch::Tensor bootstrap = torch::zeros({n});
      if (timed_out.sum().item<float>() > 0) {
        torch::NoGradGuard no_grad;
        torch::Tensor next_obs = obs_norm.Normalize(FromVector(envs.next_observations(), n, no));
        bootstrap = options.gamma * model->Value(next_obs, policy_cond) * timed_out;
      }
      std::vector<uint8_t> ended(n);
      for (int i = 0; i < n; ++i) ended[i] = envs.terminated()[i] || envs.timed_out()[i];
      for (int i = 0; i < n; ++i) episodes += ended[i];
      if (calm) latents->Step(ended, state_norm);
      storage.Add({obs_n, cond, policy_cond, action, log_prob, value, history.Step(state, next_state, ended), label,
                   FromVector(envs.regularizers(), n, 4), torch::clamp_max(terminated + timed_out, 1.0), bootstrap});
    }
    torch::Tensor transitions = storage.Transitions(), transition_labels = storage.Labels();
    torch::Tensor transition_conditions = storage.Conditions();
    // Rewards: the conditional style reward plus the paper's regularisers.
    torch::Tensor style, policy_d;
    {
      torch::NoGradGuard no_grad;
      torch::Tensor output =
          discriminator->forward(torch::cat({normalize_transition(transitions), transition_conditions}, -1)).squeeze(-1);
      style = StyleReward(output, method).view({options.horizon, n});
      policy_d = method == Method::kCamp ? output : torch::sigmoid(output);
    }
    std::vector<double> skill_d(labels, 0.0);
    for (int64_t l = 0; l < labels; ++l) {
      torch::Tensor mask = transition_labels == l;
      skill_d[l] = mask.any().item<bool>() ? policy_d.masked_select(mask).mean().item<double>() : 0.0;
    }
    if (options.adjust_ratio > 0) {  // episodes from the next reset on
      std::vector<double> scores = skill_d;  // CAMP's least-squares D aims at -1 (fake) .. 1 (real)
      if (method == Method::kCamp) for (double& d : scores) d = (d + 1) / 2;
      label_weights = SkillSamplingWeights(scores, options.adjust_ratio);
      envs.SetLabelWeights(label_weights);
    }
    torch::Tensor reg = storage.Regularizers();  // [T, N, 4]
    const double penalty = PenaltyScale(options, it), w_velocity = SkillVelocityWeight(options, it);
    torch::Tensor velocity_reward =
        SkillVelocityReward(robot, LastTransition(transitions, ds), transition_labels, skill_rates, velocity_kernel)
            .view({options.horizon, n});
    for (auto [term, values] : {std::pair<const char*, torch::Tensor>{"reward_style", style},
                                {"reward_skill_velocity", velocity_reward}, {"reward_joint_velocity", reg.select(2, 0)},
                                {"reward_energy", reg.select(2, 1)}, {"reward_action_rate", reg.select(2, 2)},
                                {"reward_torque", reg.select(2, 3)}}) {
      require_finite(values, term, it + 1);
    }
    torch::Tensor rewards = options.w_style * style + w_velocity * velocity_reward +
                            penalty * (options.w_joint_velocity * reg.select(2, 0) + options.w_energy * reg.select(2, 1) +
                                       options.w_action_rate * reg.select(2, 2) + options.w_torque * reg.select(2, 3));
    torch::Tensor last_values;
    {
      torch::NoGradGuard no_grad;
      torch::Tensor last_cond = calm ? latents->latents() : one_hot(torch::tensor(envs.labels(), torch::kLong));
      if (options.blind_policy) last_cond = torch::zeros_like(last_cond);
      last_values = model->Value(obs_norm.Normalize(FromVector(envs.observations(), n, no)), last_cond);
    }
    const PpoBatch batch = storage.Batch(rewards, last_values, options.gamma, options.lambda);
    auto t_update = clock();
    ppo.set_desired_kl(DesiredKl(options, it));
    PpoStats stats = ppo.Update(batch, generator);
    require_finite_value(stats.policy_loss, "policy_loss", it + 1);
    require_finite_value(stats.value_loss, "value_loss", it + 1);
    require_finite_value(stats.gradient_norm, "policy_gradient", it + 1);

    t_ppo = since(t_update);
    t_update = clock();
    // Discriminator: reference transitions real, replayed policy transitions fake, mismatched labels.
    replay.Add(calm ? torch::cat({transitions, transition_conditions}, -1) : transitions, transition_labels);
    state_norm.Update(transitions.slice(1, window_width - ds, window_width), ranks);
    const DiscriminatorLoss last = disc.Update(replay, state_norm, generator, [&](const torch::Tensor& total) {
      require_finite(total, "discriminator_loss", it + 1);
    });
    t_disc = since(t_update);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto sigmoid_mean = [&](const torch::Tensor& logit) {
      if (!logit.defined()) return 0.0;
      return (method == Method::kCamp ? logit : torch::sigmoid(logit)).mean().item<double>();
    };
    std::vector<double> row = {double(it + 1),
                               double(env_steps),
                               (env_steps - first_env_steps) / seconds,
                               style.mean().item<double>(),
                               reg.select(2, 0).mean().item<double>(),
                               reg.select(2, 1).mean().item<double>(),
                               reg.select(2, 2).mean().item<double>(),
                               reg.select(2, 3).mean().item<double>(),
                               episodes ? double(options.horizon * n) / episodes : double(options.horizon),
                               sigmoid_mean(last.real_logit),
                               sigmoid_mean(last.fake_logit),
                               sigmoid_mean(last.mismatched_logit),
                               last.imitation.item<double>(),
                               last.condition_aware.item<double>(),
                               last.weight_decay.item<double>(),
                               last.gradient_penalty.item<double>(),
                               stats.policy_loss,
                               stats.value_loss,
                               t_env,
                               t_inference,
                               t_ppo,
                               t_disc,
                               ranks.communication_seconds() - communication_before,
                               penalty,
                               velocity_reward.mean().item<double>(),
                               w_velocity,
                               stats.approx_kl,
                               stats.learning_rate};
    row.insert(row.end(), skill_d.begin(), skill_d.end());
    row.push_back(model->policy->log_std.detach().exp().mean().item<double>());
    if (ranks.is_root()) log << log_table.Row(row) << "\n" << std::flush;
    if (method != Method::kCamp) {  // CAMP's least-squares D is not a probability
      if (auto w = ModeCollapseWarning(skill_d, refs.label_names())) core::LogWarning("iteration ", it + 1, ": ", *w);
      if (auto w = DiscriminatorWinsWarning(sigmoid_mean(last.real_logit), sigmoid_mean(last.fake_logit))) {
        core::LogWarning("iteration ", it + 1, ": ", *w);
      }
    }
    if ((it + 1) % options.checkpoint_every == 0 || it + 1 == options.iterations) {
      checkpoint(it + 1);
      last_saved = it + 1;
      if (evaluator.enabled() && ranks.is_root()) {
        evaluator.Evaluate(options.run_dir + "/checkpoint_" + std::to_string(it + 1) + ".pt", it + 1, env_steps);
      }
      ranks.Barrier();
    }
    completed = it + 1;
    progress.Update(env_steps - first_env_steps);
  }
  progress.Finish();
  core::LogInfo(env_steps, " env steps, ", envs.blow_ups(), " blow-ups (rank 0), run in ", options.run_dir);
  if (ranks.is_root()) std::printf("%s\n", options.run_dir.c_str());
}

}  // namespace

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
