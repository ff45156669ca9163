#include "policy/rollout.h"

#include <random>

#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"
#include "core/options.h"
#include "core/progress.h"
#include "env/vec_env.h"
#include "policy/checkpoint.h"
#include "policy/motion_encoder.h"
#include "policy/record_trajectories.h"
#include "robot/robot_paths.h"

namespace csi::policy {

void RolloutOptions::Register(CLI::App& app) {
  app.add_option("--checkpoint", checkpoint, "checkpoint_N.pt of csi-train")->required();
  RegisterTrajectoryOptions(app);
  app.add_flag("--stochastic", stochastic, "sample actions (default: the mean action)");
}

void RolloutOptions::RegisterTrajectoryOptions(CLI::App& app) {
  app.add_option("--dataset", dataset, "dataset for reference starts (default: the checkpoint's)");
  app.add_option("--robot", robot, "robot yaml (default data/robots/NAME/NAME.yaml)");
  app.add_option("-o,--output", output, "trajectories .npz to write")->required();
  app.add_option("--num_trajectories", num_trajectories, "trajectories");
  app.add_option("--steps", steps, "steps per trajectory (50 Hz)");
  app.add_option("--schedule", schedule, "random, switch, list or each (trajectory k: skill k mod the skill count)");
  app.add_option("--labels", labels, "label indices for --schedule list");
  app.add_flag("--default_start", default_start,
               "start every trajectory standing in the default pose (default: the training mix of reference states and the default pose)");
  app.add_option("--batch", batch, "environments stepped together");
  core::AddThreadsOption(app, &threads, "environment threads");
  core::AddSeedOption(app, &seed);
}

void RolloutOptions::Check() const {
  if (num_trajectories < 1 || steps < 2 || batch < 1 || threads < 1) {
    throw core::UsageError("num_trajectories, steps (>= 2), batch and threads must be positive");
  }
  if (schedule != "random" && schedule != "switch" && schedule != "list" && schedule != "each") {
    throw core::UsageError("--schedule '" + schedule + "' is not random, switch, list or each");
  }
  if (schedule == "list" && labels.empty()) throw core::UsageError("--schedule list needs --labels");
  if (output.size() < 4 || output.substr(output.size() - 4) != ".npz") throw core::UsageError("output must end in .npz");
}

namespace {

// The checkpoint's labels, checked against the dataset and --labels.
int CheckedLabelCount(const nlohmann::json& header, const features::ReferenceMotions& refs, const std::string& dataset_path,
                      const RolloutOptions& options) {
  const int labels = static_cast<int>(header["label_names"].size());
  if (static_cast<int>(refs.label_names().size()) != labels) {
    throw core::FormatError("dataset '" + dataset_path + "' has " + std::to_string(refs.label_names().size()) +
                            " skills, the checkpoint " + std::to_string(labels));
  }
  for (int l : options.labels) {
    if (l < 0 || l >= labels) throw core::UsageError("--labels " + std::to_string(l) + " is not a skill index (0.." + std::to_string(labels - 1) + ")");
  }
  if (options.schedule == "switch" && labels < 2) throw core::UsageError("--schedule switch needs at least 2 skills");
  return labels;
}

}  // namespace

LabelSchedule OptionsSchedule(const RolloutOptions& options) {
  // The schedule: first and second label of every trajectory, drawn once the label count is known.
  auto first = std::make_shared<std::vector<int>>(), second = std::make_shared<std::vector<int>>();
  const int64_t n_traj = options.num_trajectories, half = options.steps / 2;
  return [=](int64_t begin, int64_t t, int labels, std::vector<int>* now) {
    if (first->empty()) {
      std::mt19937_64 rng(options.seed);
      std::vector<std::pair<int, int>> pairs;
      for (int a = 0; a < labels; ++a)
        for (int b = 0; b < labels; ++b)
          if (a != b) pairs.emplace_back(a, b);
      first->resize(n_traj);
      second->resize(n_traj);
      for (int64_t k = 0; k < n_traj; ++k) {
        if (options.schedule == "random") {
          (*first)[k] = (*second)[k] = std::uniform_int_distribution<int>(0, labels - 1)(rng);
        } else if (options.schedule == "switch") {
          std::tie((*first)[k], (*second)[k]) = pairs[k % pairs.size()];
        } else if (options.schedule == "each") {
          (*first)[k] = (*second)[k] = static_cast<int>(k % labels);
        } else {
          (*first)[k] = (*second)[k] = options.labels[k % options.labels.size()];
        }
      }
    }
    for (size_t i = 0; i < now->size(); ++i) {
      const int64_t k = std::min<int64_t>(begin + static_cast<int64_t>(i), n_traj - 1);
      (*now)[i] = t < half ? (*first)[k] : (*second)[k];
    }
    return true;
  };
}

formats::Artifact Rollout(const RolloutOptions& options) { return Rollout(options, OptionsSchedule(options)); }

formats::Artifact Rollout(const RolloutOptions& options, const LabelSchedule& schedule) {
  options.Check();
  Checkpoint checkpoint = LoadCheckpoint(options.checkpoint);
  const nlohmann::json& header = checkpoint.header;
  const std::string robot_name = header.value("robot", std::string());
  const std::string robot_path =
      options.robot.empty() ? robot::RecordedRobotPath(robot_name, header.value("robot_config", std::string())) : options.robot;
  robot::Robot robot = robot::LoadRobot(robot_path, {}, false);
  const std::string dataset_path = options.dataset.empty() ? header.value("dataset", std::string()) : options.dataset;
  formats::Artifact dataset = formats::ReadArtifact(dataset_path, "dataset");
  features::ReferenceMotions refs(robot, dataset);
  const int labels = CheckedLabelCount(header, refs, dataset_path, options);
  // CALM has no label input: a skill is commanded by encoding a random reference window of a
  // clip of that skill, held until the schedule commands another skill.
  const bool calm = header.value("method", std::string()) == "calm";
  const bool blind = header.value("blind_policy", false);  // the control of csi-train --blind_policy
  std::unique_ptr<ReferenceWindows> windows;
  if (calm) windows = std::make_unique<ReferenceWindows>(robot, refs, header.value("window", CalmOptions().window));
  std::mt19937_64 latent_rng(options.seed ^ 0x9e3779b97f4a7c15ull);
  RolloutWorld world;
  world.robot = &robot;
  world.references = &refs;
  world.env = env::EnvOptionsFromJson(header.value("env", nlohmann::json::object()));
  // before building the environments
  CheckObservationSize(header, features::ObservationSize(robot, world.env.policy_linear_velocity), options.checkpoint);
  world.label_names = header["label_names"];
  world.policy_path = options.checkpoint;
  world.robot_config = robot::PortableRobotPath(robot_path);
  world.dataset_path = dataset_path;
  torch::manual_seed(options.seed);
  const int batch = std::min(options.batch, options.num_trajectories);
  std::vector<int> latent_skill(batch, -1);
  torch::Tensor latents = calm ? torch::zeros({batch, header.value("latent_size", CalmOptions().latent)}) : torch::Tensor();
  return RecordTrajectories(options, world, schedule, [&](const torch::Tensor& raw, const std::vector<int>& now, int64_t t) {
    if (t == 0) std::fill(latent_skill.begin(), latent_skill.end(), -1);
    torch::Tensor obs = checkpoint.observations.Normalize(raw);
    torch::Tensor cond;
    if (calm) {
      for (int64_t i = 0; i < batch; ++i) {
        if (now[i] == latent_skill[i]) continue;
        const EncodedWindows one = EncodeRandomWindows(*windows, checkpoint.motion_encoder, checkpoint.states, 1, now[i], latent_rng);
        latents[i].copy_(one.latents[0]);
        latent_skill[i] = now[i];
      }
      cond = latents;
    } else {
      cond = LabelConditions(torch::tensor(now, torch::kLong), labels);
    }
    torch::Tensor action = checkpoint.model->Mean(obs, PolicyInput(cond, blind));
    if (options.stochastic) action = action + checkpoint.model->policy->log_std.exp() * torch::randn(action.sizes());
    return action;
  });
}

formats::Artifact RecordTrajectories(const RolloutOptions& options, const RolloutWorld& world, const LabelSchedule& schedule,
                                     const BatchPolicy& policy) {
  options.Check();
  const robot::Robot& robot = *world.robot;
  const int labels = static_cast<int>(world.label_names.size());
  env::EnvOptions env_options = world.env;
  env_options.max_episode_steps = options.steps + 1;  // no time-outs inside a trajectory
  if (options.default_start) env_options.reference_start_probability = 0.0;
  // Rollouts start as the paper's evaluation does, whatever training did (csi-train
  // --matched_start_probability): a start state independent of the commanded skill.
  env_options.matched_start_probability = 0.0;
  // and in the nominal world: a policy trained under domain randomisation is judged where the
  // others are (csi-sim2sim's second simulator is the check of robustness).
  env_options.randomization = env::DomainRandomization();
  const int batch = std::min(options.batch, options.num_trajectories);
  env::VecEnv envs(robot, world.references, labels, batch, options.threads, env_options, options.seed);
  const int64_t ds = envs.state_size(), no = envs.observation_size();
  const int64_t n_traj = options.num_trajectories;
  int64_t steps = options.steps;
  std::vector<float> states(static_cast<size_t>(n_traj) * steps * ds);
  std::vector<float> root_pos(static_cast<size_t>(n_traj) * steps * 3);  // the heading-free states lose it
  std::vector<int32_t> commanded(static_cast<size_t>(n_traj) * steps);
  std::vector<bool> terminated(static_cast<size_t>(n_traj) * steps, false);
  std::vector<uint64_t> seeds(n_traj);
  torch::NoGradGuard no_grad;
  core::Progress progress("rollout", n_traj, "trajectories");
  for (int64_t begin = 0; begin < n_traj; begin += batch) {
    core::ThrowIfInterrupted();
    const int64_t count = std::min<int64_t>(batch, n_traj - begin);
    envs.ResetAll();
    std::vector<int> now(batch, 0);
    for (int64_t t = 0; t < steps; ++t) {
      if (!schedule(begin, t, labels, &now)) {
        if (count != n_traj) throw core::UsageError("a schedule can end trajectories early only when they fit in one --batch");
        if (t < 2) throw core::UsageError("the schedule ended after " + std::to_string(t) + " steps; a trajectory needs 2");
        steps = t;
        break;
      }
      for (int l : now) {
        if (l < 0 || l >= labels) throw core::UsageError("scheduled label " + std::to_string(l) + " is not a skill index");
      }
      envs.SetLabels(now);  // also after auto-resets, which draw a random label
      for (int64_t i = 0; i < count; ++i) {
        std::copy(&envs.states()[i * ds], &envs.states()[(i + 1) * ds], &states[((begin + i) * options.steps + t) * ds]);
        commanded[(begin + i) * options.steps + t] = now[i];
        const Eigen::Vector3d p = envs.env(static_cast<int>(i)).state().world_from_root.translation();
        for (int k = 0; k < 3; ++k) root_pos[((begin + i) * options.steps + t) * 3 + k] = static_cast<float>(p[k]);
      }
      const torch::Tensor raw = torch::from_blob(const_cast<float*>(envs.observations().data()), {batch, no}, torch::kFloat).clone();
      const torch::Tensor action = policy(raw, now, t).to(torch::kFloat).contiguous();
      envs.Step(action.data_ptr<float>());
      for (int64_t i = 0; i < count; ++i) terminated[(begin + i) * options.steps + t] = envs.terminated()[i];
    }
    for (int64_t i = 0; i < count; ++i) seeds[begin + i] = options.seed * 1000003ull + static_cast<uint64_t>(begin + i);
    progress.Update(begin + count);
  }
  progress.Finish();
  if (steps < options.steps) {  // ended early: keep the steps taken (one batch, rows of options.steps)
    std::vector<float> kept_states, kept_root;
    std::vector<int32_t> kept_labels;
    std::vector<bool> kept_terminated;
    for (int64_t k = 0; k < n_traj; ++k) {
      const size_t row = static_cast<size_t>(k) * options.steps;
      kept_states.insert(kept_states.end(), states.begin() + row * ds, states.begin() + (row + steps) * ds);
      kept_root.insert(kept_root.end(), root_pos.begin() + row * 3, root_pos.begin() + (row + steps) * 3);
      kept_labels.insert(kept_labels.end(), commanded.begin() + row, commanded.begin() + row + steps);
      kept_terminated.insert(kept_terminated.end(), terminated.begin() + row, terminated.begin() + row + steps);
    }
    states.swap(kept_states);
    root_pos.swap(kept_root);
    commanded.swap(kept_labels);
    terminated.swap(kept_terminated);
  }
  formats::Artifact out("trajectories");
  out.meta()["robot"] = robot.config.name;
  if (!world.robot_config.empty()) out.meta()["robot_config"] = world.robot_config;
  out.meta()["fps"] = env::ControlRate(env_options);
  out.meta()["state_layout"] = features::StateLayout(robot);
  out.meta()["label_names"] = world.label_names;
  out.meta()["checkpoint"] = world.policy_path;
  out.meta()["dataset"] = world.dataset_path;
  out.meta()["schedule"] = options.schedule;
  out.meta()["deterministic"] = !options.stochastic;
  out.meta()["simulator"] = env_options.simulator;
  out.Set("states", formats::Array::From<float>({n_traj, steps, ds}, states));
  out.Set("root_pos", formats::Array::From<float>({n_traj, steps, 3}, root_pos));
  out.Set("labels", formats::Array::From<int32_t>({n_traj, steps}, commanded));
  out.Set("terminated", formats::Array::From<bool>({n_traj, steps}, terminated));
  out.Set("seeds", formats::Array::From<uint64_t>({n_traj}, seeds));
  out.AddInput(world.policy_path);
  out.AddInput(world.dataset_path);
  return out;
}

void RunRollout(const RolloutOptions& options) {
  formats::Artifact trajectories = Rollout(options);
  formats::WriteArtifact(options.output, trajectories);
  std::printf("%s\n", options.output.c_str());
}

}  // namespace csi::policy
