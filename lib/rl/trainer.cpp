#include "rl/trainer.h"

#include <cstdlib>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>

#include "core/atomic_file.h"
#include "core/cpu_load.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"
#include "core/options.h"
#include "core/progress.h"
#include "core/run_tool.h"
#include "formats/artifact.h"
#include "formats/checkpoint_header.h"
#include "rl/calm.h"
#include "policy/checkpoint.h"
#include "rl/discriminator_learner.h"
#include "rl/discriminator_windows.h"
#include "env/vec_env.h"
#include "rl/losses.h"
#include "rl/numerical_health.h"
#include "rl/ppo.h"
#include "rl/replay.h"
#include "rl/rollout_storage.h"
#include "rl/skill_sampling.h"
#include "rl/skill_velocity.h"
#include "rl/train_state.h"
#include "rl/training_eval.h"
#include "rl/training_health.h"
#include "rl/training_log.h"
#include "robot/robot_paths.h"

namespace csi::rl {
namespace fs = std::filesystem;
using env::EnvOptions;
using env::VecEnv;
namespace {

torch::Tensor FromVector(const std::vector<float>& v, int64_t rows, int64_t cols) {
  return torch::from_blob(const_cast<float*>(v.data()), {rows, cols}, torch::kFloat).clone();
}

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

// What a checkpoint's model must share with the networks this command trains, resumed or
// fine-tuned: method, robot, action size and discriminator window (the observation size
// policy::CheckObservationSize tests). The first difference ("a camp model, this run trains
// csi"), or "".
std::string ModelMismatch(const nlohmann::json& h, const TrainOptions& options, const std::string& robot_name, int64_t action_size) {
  if (h.value("method", std::string()) != options.method) return "a " + h.value("method", std::string("?")) + " model, this run trains " + options.method;
  if (h.value("robot", std::string()) != robot_name) return "a model of " + h.value("robot", std::string("?")) + ", this run trains " + robot_name;
  if (h["action_size"] != action_size) return "the model drives " + h["action_size"].dump() + " joints, this robot " + std::to_string(action_size);
  if (h.value("discriminator_states", 2) != options.discriminator_states) {
    return "the model's discriminator sees " + std::to_string(h.value("discriminator_states", 2)) + "-state windows, this run " +
           std::to_string(options.discriminator_states);
  }
  return "";
}

// A resumed run goes on with its own model and its own skills, in their order.
void CheckResumable(const nlohmann::json& h, const std::string& path, const TrainOptions& options,
                    const std::string& robot_name, const std::vector<std::string>& label_names, int64_t action_size) {
  std::string mismatch = ModelMismatch(h, options, robot_name, action_size);
  if (mismatch.empty() && h["label_names"] != nlohmann::json(label_names)) {
    mismatch = "its skills are " + h["label_names"].dump() + ", this dataset's " + nlohmann::json(label_names).dump();
  }
  if (!mismatch.empty()) {
    throw core::UsageError("--resume " + path + ": " + mismatch, "resume with the run's own --dataset, --method and --discriminator_states");
  }
}


PpoOptions PpoOptionsFrom(const TrainOptions& options) {
  PpoOptions ppo;
  ppo.clip = options.clip;
  ppo.learning_rate = options.learning_rate;
  ppo.epochs = options.epochs;
  ppo.desired_kl = options.desired_kl;
  ppo.entropy_coefficient = options.entropy_coefficient;
  ppo.action_std_fixed = options.action_std_fixed;
  ppo.action_std_floor = options.action_std_floor;
  ppo.minibatch_size = options.minibatch_size;
  return ppo;
}

// The discriminator's step as the method has it; `labels` skills, windows of `window_width`
// floats, the batch split over the ranks (their gradients are averaged).
DiscriminatorLearnerOptions DiscriminatorOptionsFrom(const TrainOptions& options, Method method, const policy::CalmOptions& calm,
                                                     int64_t labels, int64_t window_width, const Distributed& ranks) {
  DiscriminatorLearnerOptions disc;
  disc.method = method;
  disc.weights = DiscriminatorWeights::For(method);
  if (method != Method::kBaselineII) disc.weights.weight_decay = options.w_weight_decay;
  disc.learning_rate = options.learning_rate;
  disc.updates = options.discriminator_updates;
  disc.batch = options.discriminator_batch / ranks.size();
  disc.labels = labels;
  disc.window_width = window_width;
  disc.calm = calm;
  return disc;
}

// What a run settles before it builds anything: the options checked and resolved, the run
// directory checked on every rank, the thread count and the seeds.
struct RunStart {
  TrainOptions options;
  std::optional<NanInjection> inject;
  std::pair<std::string, int> resume_from;  // ("", 0) for a new run
  uint64_t seed = 0;
};

// config.json and every checkpoint's producer record say what the run used: the method's own
// defaults (CALM's table) in place of the values the command line left alone.
void RecordOptionsUsed(const nlohmann::json& method_defaults) {
  const nlohmann::json& invocation = core::Invocation();
  nlohmann::json used = invocation.value("options", nlohmann::json::object());
  if (!used.is_object() || method_defaults.empty()) return;
  used.update(method_defaults);
  core::SetInvocation(invocation.value("tool", std::string("csi-train")), used);
}

RunStart PrepareRun(const TrainOptions& given_options, const Distributed& ranks) {
  given_options.Check();
  RunStart start;
  start.inject = NanInjectionFromEnvironment();  // before anything is written
  nlohmann::json method_defaults;
  start.options = given_options.WithMethodDefaults(&method_defaults);
  const TrainOptions& options = start.options;
  RecordOptionsUsed(method_defaults);
  if (options.num_envs % ranks.size() != 0 || options.discriminator_batch < ranks.size() ||
      options.minibatch_size < ranks.size()) {
    throw core::UsageError("--num_envs " + std::to_string(options.num_envs) + " does not split evenly over " +
                               std::to_string(ranks.size()) + " ranks (or a batch is smaller than the rank count)",
                           "--num_envs, --minibatch_size and --discriminator_batch are totals over all ranks");
  }
  if (!ranks.is_root()) core::SetLogLevel(std::max(core::GetLogLevel(), core::LogLevel::kError));
  start.resume_from = CheckRunDirectory(options);
  ranks.Barrier();  // every rank checked the run directory before rank 0 writes into it
  if (options.device == "cuda" && !torch::cuda::is_available()) {
    throw core::UsageError("--device cuda but this libtorch has no CUDA device", "use --device cpu");
  }
  torch::set_num_threads(options.threads);
  if (ranks.is_root()) core::WarnIfOversubscribed(options.threads);
  // Every rank has its own streams. A resumed run restores them from the checkpoint's training
  // state; without one it draws fresh streams (hence the offset).
  start.seed = options.seed + static_cast<uint64_t>(start.resume_from.second) + 1000003ull * ranks.rank();
  torch::manual_seed(start.seed);
  core::LogHeading("loading");
  return start;
}

// What one iteration measured, beside the log's record: the tensors its phases hand on.
struct Iteration {
  int number = 0;  // 1-based: the iteration this one completes
  IterationRecord record;
  torch::Tensor transitions, labels, conditions;  // the rollout's flattened windows
};

// The run, as members in the order they are built (the order fixes the random streams, so that
// a resumed or repeated run is identical).
class Trainer {
 public:
  Trainer(RunStart start, const Distributed& ranks);
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;
  void Run();

 private:
  // Phases of an iteration.
  RolloutStorage Collect(Iteration& iteration);
  torch::Tensor Rewards(const RolloutStorage& storage, Iteration& iteration);
  void UpdatePolicy(const RolloutStorage& storage, const torch::Tensor& rewards, Iteration& iteration);
  void UpdateDiscriminator(Iteration& iteration);
  void Log(Iteration& iteration, double seconds, long first_env_steps);

  // The commanded skills now (CALM: its windows' clips), and what the policy is conditioned on:
  // their one-hot labels, or CALM's latents; zeros for a blind policy.
  torch::Tensor Labels() const;
  torch::Tensor Conditions(const torch::Tensor& labels) const;
  torch::Tensor PolicyConditions(const torch::Tensor& conditions) const;
  double DMean(const torch::Tensor& logit) const;  // mean D as a probability (CAMP's as it is)
  // --discriminator_history reference: the windows of episodes that `started` (a reference start)
  // begin with their clip's frames.
  void SeedHistories(const std::vector<uint8_t>& started);
  // --fall_start_share: each ended episode's outcome into the fall rate of its start's cell
  // (VecEnv::ended_episode_starts).
  void RecordFallStarts(const std::vector<uint8_t>& ended);
  // --style_termination_steps: ends (as falls) the episodes whose style reward on `windows` has
  // been low for that many steps in a row; marks them in `ended` and `terminated`.
  void EndLowStyleEpisodes(const torch::Tensor& windows, const torch::Tensor& conditions, std::vector<uint8_t>& ended,
                           torch::Tensor& terminated);

  // The run directory.
  void Resume();
  void InitialiseFromModel();
  void OpenRunDirectory();
  TrainState CaptureState(int done);
  std::string Mismatch(const TrainState& st) const;
  void RestoreState(const TrainState& st);
  void ContinueExactly();
  void WriteCheckpoint(int done);
  [[noreturn]] void StopInterrupted(int completed, int first);

  // Numerical health (rl/numerical_health.h), with the NaN injection of the tests.
  std::string HealthHint() const;
  void CheckFinite(torch::Tensor values, const char* term, int iteration) const;
  void CheckFiniteValue(double value, const char* term, int iteration) const;

  const TrainOptions options_;
  const Distributed& ranks_;
  const Method method_;
  const bool calm_;
  const policy::CalmOptions calm_options_;
  const std::optional<NanInjection> inject_;
  const std::pair<std::string, int> resume_from_;
  const uint64_t seed_;
  at::Generator generator_;
  formats::Artifact dataset_;
  const std::string robot_path_;
  robot::Robot robot_;
  features::ReferenceMotions refs_;
  const int64_t labels_;
  const int window_states_;
  ReferenceTransitions reference_;
  const torch::Tensor skill_rates_;
  const VelocityKernel velocity_kernel_;
  const EnvOptions env_options_;
  VecEnv envs_;
  const int64_t n_, na_, no_, ds_, window_width_;
  nlohmann::json sizes_;  // the checkpoint header's network part
  policy::Networks nets_;
  std::unique_ptr<policy::ReferenceWindows> windows_;  // CALM's
  PpoLearner ppo_;
  DiscriminatorLearner disc_;
  policy::RunningNormalizer obs_norm_, state_norm_;
  Replay replay_;
  StateHistory history_;
  std::unique_ptr<ReferenceHistory> reference_history_;  // --discriminator_history reference
  std::vector<int64_t> low_style_steps_;                  // --style_termination_steps: each env's run
  std::vector<double> label_weights_;  // --adjust_ratio: the skill draw of later episodes (empty: uniform)
  // --fall_start_share: the fall rates the environments draw starts by.
  std::unique_ptr<env::FallStarts> fall_starts_;
  long env_steps_ = 0;
  RecentEpisodes recent_episodes_;  // log.csv's episode length (not kept by checkpoints)
  const TrainingLog log_table_;
  std::ofstream log_;  // rank 0's log.csv
  TrainingEvaluator evaluator_;
  std::unique_ptr<CalmLatents> latents_;  // CALM commands latents instead of labels (rl/calm.h)
  int last_saved_ = 0;
};

nlohmann::json NetworkSizes(const TrainOptions& options, const VecEnv& envs, const features::ReferenceMotions& refs,
                            const robot::Robot& robot, const EnvOptions& env_options, const policy::CalmOptions& calm,
                            bool is_calm) {
  nlohmann::json sizes = {{"observation_size", envs.observation_size()}, {"action_size", envs.action_size()},
                          {"label_names", refs.label_names()}, {"state_layout", features::StateLayout(robot)},
                          {"method", options.method}, {"env", EnvOptionsToJson(env_options)},
                          {"blind_policy", options.blind_policy}, {"discriminator_states", options.discriminator_states}};
  if (is_calm) {
    sizes["latent_size"] = calm.latent;
    sizes["window"] = calm.window;
  }
  return sizes;
}

Trainer::Trainer(RunStart start, const Distributed& ranks)
    : options_(std::move(start.options)),
      ranks_(ranks),
      method_(ParseMethod(options_.method)),
      calm_(method_ == Method::kCalm),
      inject_(start.inject),
      resume_from_(start.resume_from),
      seed_(start.seed),
      generator_(torch::make_generator<torch::CPUGeneratorImpl>(seed_)),
      dataset_(formats::ReadArtifact(options_.dataset, "dataset")),
      robot_path_(options_.robot.empty() ? robot::ShippedRobotPath(dataset_.meta().value("robot", std::string()))
                                         : options_.robot),
      robot_(robot::LoadRobot(robot_path_, {}, false)),
      refs_(robot_, dataset_),
      labels_(static_cast<int64_t>(refs_.label_names().size())),
      window_states_(options_.discriminator_states),
      reference_(BuildReferenceTransitions(robot_, refs_, window_states_)),
      skill_rates_(SkillRootRates(robot_, refs_, labels_)),
      velocity_kernel_(ParseVelocityKernel(options_.skill_velocity_kernel)),
      env_options_(EnvOptionsFrom(options_)),
      envs_(robot_, &refs_, static_cast<int>(labels_), options_.num_envs / ranks.size(), options_.threads, env_options_,
            seed_),
      n_(envs_.num_envs()),
      na_(envs_.action_size()),
      no_(envs_.observation_size()),
      ds_(envs_.state_size()),
      window_width_(window_states_ * ds_),
      sizes_(NetworkSizes(options_, envs_, refs_, robot_, env_options_, calm_options_, calm_)),
      nets_(policy::BuildNetworks(sizes_)),
      windows_(calm_ ? std::make_unique<policy::ReferenceWindows>(robot_, refs_, calm_options_.window) : nullptr),
      ppo_(nets_.model, PpoOptionsFrom(options_), ranks),
      disc_(nets_.discriminator, nets_.motion_encoder, windows_.get(), reference_,
            DiscriminatorOptionsFrom(options_, method_, calm_options_, labels_, window_width_, ranks), ranks),
      obs_norm_(no_),
      state_norm_(ds_),
      replay_(options_.replay_size, window_width_ + (calm_ ? calm_options_.latent : 0)),  // CALM keeps each window's latent
      history_(n_, ds_, window_states_),
      reference_history_(options_.discriminator_history == "reference" && window_states_ > 2
                             ? std::make_unique<ReferenceHistory>(robot_, refs_, window_states_)
                             : nullptr),
      low_style_steps_(n_, 0),
      log_table_(labels_),
      evaluator_({options_.eval_trajectories, options_.eval_steps, options_.threads, 7}, options_.run_dir,
                 options_.dataset, robot_path_, refs_.label_names()) {
  core::LogInfo(robot_.config.name, ": ", labels_, " skills, ", reference_.windows.size(0), " reference windows of ",
                window_states_, " states");
  if (calm_) {
    core::LogInfo("calm: learning rate ", options_.learning_rate, ", minibatch ", options_.minibatch_size, ", gamma ",
                  options_.gamma, ", latent ", calm_options_.latent, ", window ", calm_options_.window);
  }
  state_norm_.Update(reference_.windows.slice(1, 0, ds_));
  SeedHistories(std::vector<uint8_t>(n_, 1));  // the first episodes (an exact resume restores its own)
  if (options_.fall_start_share > 0) {
    const int bin_frames = std::max(1, static_cast<int>(std::lround(options_.fall_start_bin_s * refs_.fps())));
    fall_starts_ = std::make_unique<env::FallStarts>(refs_, static_cast<int>(labels_), bin_frames);
    for (int i = 0; i < n_; ++i) envs_.env(i).set_fall_starts(fall_starts_.get(), options_.fall_start_share);
    core::LogInfo("fall starts: ", options_.fall_start_share, " of the reference starts from ",
                  fall_starts_->cells() / labels_, " bins of ", bin_frames, " frames x ", labels_, " skills");
  }
  if (options_.resume) {
    Resume();
  } else if (!options_.init.empty()) {
    InitialiseFromModel();
  }
  // Every rank starts from rank 0's parameters (a resumed run's are equal anyway).
  std::vector<torch::Tensor> shared = nets_.model->parameters();
  for (const auto& p : disc_.parameters()) shared.push_back(p);
  ranks_.Broadcast(shared);
  if (ranks_.size() > 1) core::LogInfo(ranks_.size(), " ranks x ", n_, " environments");
  if (ranks_.is_root()) OpenRunDirectory();
  if (calm_) {
    latents_ = std::make_unique<CalmLatents>(*windows_, nets_.motion_encoder, calm_options_, n_, seed_ ^ 0x9e3779b97f4a7c15ull);
    latents_->RefreshAll(state_norm_);
  }
  if (options_.resume) ContinueExactly();
  last_saved_ = resume_from_.second;
}

// The networks, optimisers, normalisers and step count from the checkpoint resumed.
void Trainer::Resume() {
  const std::string& path = resume_from_.first;
  policy::Checkpoint saved = policy::LoadCheckpoint(path);
  const nlohmann::json& h = saved.header;
  policy::CheckObservationSize(h, no_, path);
  CheckResumable(h, path, options_, robot_.config.name, refs_.label_names(), na_);
  if (!policy::RestoreTrainingState(path, saved, nets_.model, nets_.discriminator, ppo_.optimizer(), disc_.optimizer(),
                            calm_ ? &nets_.motion_encoder : nullptr)) {
    core::LogWarning(path, " holds no optimiser states: Adam restarts from zero moments");
  }
  obs_norm_ = saved.observations;
  state_norm_ = saved.states;
  env_steps_ = h.value("env_steps", 0L);
  if (h.contains("init")) sizes_["init"] = h["init"];  // a fine-tuning run stays one
  core::LogInfo("resuming ", options_.run_dir, " after iteration ", resume_from_.second, " (", env_steps_, " env steps)");
}

// --init: the model's weights and normalisers, its skills found by name among this run's (a
// fine-tuning run may add skills). What it must share with this run: method, robot, action and
// observation sizes, discriminator window.
void Trainer::InitialiseFromModel() {
  const std::string& path = options_.init;
  policy::Checkpoint saved = policy::LoadCheckpoint(path);
  const nlohmann::json& h = saved.header;
  policy::CheckObservationSize(h, no_, path);
  const std::vector<std::string> model_labels = h["label_names"].get<std::vector<std::string>>();
  const std::vector<std::string>& labels = refs_.label_names();
  const std::string hint = "--init starts from a model of this run's method, robot and --discriminator_states whose skills the dataset keeps";
  auto refuse = [&](const std::string& what) { throw core::UsageError("--init " + path + ": " + what, hint); };
  if (std::string mismatch = ModelMismatch(h, options_, robot_.config.name, na_); !mismatch.empty()) refuse(mismatch);
  std::vector<int64_t> new_index;
  for (const std::string& name : model_labels) {
    const auto at = std::find(labels.begin(), labels.end(), name);
    if (at == labels.end()) refuse("its skill '" + name + "' is not in the dataset's " + nlohmann::json(labels).dump());
    new_index.push_back(at - labels.begin());
  }
  // --init_new_skills nearest: each new skill starts as the model's skill whose clips move most
  // like its clips (mean forward, lateral and yaw rates of the references, this dataset's).
  std::vector<int64_t> start_as(labels_, -1);
  nlohmann::json started = nlohmann::json::object();
  for (int64_t k = 0; k < labels_ && options_.init_new_skills == "nearest"; ++k) {
    if (std::find(new_index.begin(), new_index.end(), k) != new_index.end()) continue;
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < new_index.size(); ++j) {
      const double d = (skill_rates_[k] - skill_rates_[new_index[j]]).norm().item<double>();
      if (d < best) best = d, start_as[k] = static_cast<int64_t>(j);
    }
    started[labels[k]] = model_labels[start_as[k]];
  }
  policy::InitialiseFrom(saved, new_index, labels_, nets_.model, nets_.discriminator, start_as);
  obs_norm_ = saved.observations;
  state_norm_ = saved.states;
  sizes_["init"] = {{"checkpoint", path}, {"label_names", model_labels}, {"env_steps", h.value("env_steps", 0L)},
                    {"new_skills", options_.init_new_skills}, {"started_as", started}};
  core::LogInfo("starting from ", path, " (", model_labels.size(), " skills, ", h.value("env_steps", 0L), " env steps); ",
                labels_ - static_cast<int64_t>(model_labels.size()), " new skill(s)", started.empty() ? "" : ", started as " + started.dump());
}

// Rank 0's part: config.json (config_resume_N.json), log.csv and the evaluation's eval.csv.
void Trainer::OpenRunDirectory() {
  const std::string log_path = options_.run_dir + "/log.csv";
  fs::create_directories(options_.run_dir);
  if (options_.resume) TruncateRunCsv(log_path, resume_from_.second, log_table_.Header());  // first: it may refuse
  const std::string config = options_.resume ? "/config_resume_" + std::to_string(resume_from_.second) : "/config";
  core::WriteFileAtomically(options_.run_dir + config + ".json", core::Invocation().dump(2) + "\n");
  log_.open(log_path, options_.resume ? std::ios::app : std::ios::trunc);
  if (!options_.resume) log_ << log_table_.Header() << "\n";
  evaluator_.Start(options_.resume, resume_from_.second);
}

// What the checkpoint leaves out (environments, random streams, replay, CALM's latents), as
// this rank has it now.
TrainState Trainer::CaptureState(int done) {
  TrainState st;
  st.header = {{"iteration", done}, {"num_envs", n_}, {"ranks", ranks_.size()}, {"rank", ranks_.rank()},
               {"replay_size", options_.replay_size}, {"method", options_.method}};
  st.envs = envs_.Snapshot();
  st.blow_ups = envs_.blow_ups();
  st.generator = generator_.get_state();
  st.default_generator = at::detail::getDefaultCPUGenerator().get_state();
  // Copies of the filled rows: a view would drag the whole capacity's storage into the file.
  st.replay = replay_.data.slice(0, 0, replay_.size).clone();
  st.replay_labels = replay_.labels.slice(0, 0, replay_.size).clone();
  st.replay_next = replay_.next;
  st.label_weights = label_weights_;
  if (window_states_ > 2) {  // K = 2 needs no history: each window is (s_t, s_t+1)
    st.history = history_.history().clone();
    st.history_fresh = history_.fresh();
  }
  if (calm_) st.calm = latents_->Save();
  if (options_.style_termination_steps > 0) st.low_style_steps = torch::tensor(low_style_steps_, torch::kLong);
  if (fall_starts_) st.fall_start_rates = fall_starts_->rates();
  return st;
}

// Why a state file cannot continue this run exactly ("" when it can).
std::string Trainer::Mismatch(const TrainState& st) const {
  const std::pair<const char*, int64_t> now[] = {{"num_envs", n_}, {"ranks", ranks_.size()}, {"replay_size", options_.replay_size}};
  for (const auto& [key, want] : now) {
    if (st.header.value(key, int64_t{-1}) != want) {
      return std::string(key) + " was " + st.header.value(key, nlohmann::json()).dump() + ", now " + std::to_string(want);
    }
  }
  if (st.replay.size(1) != replay_.data.size(1)) return "the replay width differs";
  if (st.replay.size(0) > options_.replay_size) return "it holds more replay rows than --replay_size";
  if (calm_ != st.calm.has_value()) return "the method differs";
  if (window_states_ > 2 && (!st.history.defined() || st.history.sizes() != history_.history().sizes())) {
    return "it holds no state history of this --discriminator_states";
  }
  if (options_.style_termination_steps > 0 &&
      (!st.low_style_steps.defined() || st.low_style_steps.numel() != n_)) {
    return "it holds no low-style step counts (--style_termination_steps)";
  }
  if (fall_starts_ && static_cast<int>(st.fall_start_rates.size()) != fall_starts_->cells()) {
    return "it holds no fall rates of this dataset and --fall_start_bin_s (--fall_start_share)";
  }
  return "";
}

void Trainer::RestoreState(const TrainState& st) {
  envs_.Restore(st.envs);
  envs_.set_blow_ups(st.blow_ups);
  generator_.set_state(st.generator);
  at::Generator global = at::detail::getDefaultCPUGenerator();  // a handle on the global one
  global.set_state(st.default_generator);
  replay_.data.slice(0, 0, st.replay.size(0)).copy_(st.replay);
  replay_.labels.slice(0, 0, st.replay.size(0)).copy_(st.replay_labels);
  replay_.size = st.replay.size(0);
  replay_.next = st.replay_next;
  if (window_states_ > 2) history_.Restore(st.history, st.history_fresh);
  label_weights_ = st.label_weights;
  envs_.SetLabelWeights(label_weights_);
  if (calm_) latents_->Restore(*st.calm);
  if (options_.style_termination_steps > 0) {
    torch::Tensor counts = st.low_style_steps.to(torch::kLong).contiguous();
    low_style_steps_.assign(counts.data_ptr<int64_t>(), counts.data_ptr<int64_t>() + counts.numel());
  }
  if (fall_starts_) fall_starts_->Restore(st.fall_start_rates);
}

// A resumed run continues exactly when its checkpoint's training state is there and fits.
void Trainer::ContinueExactly() {
  const std::string state_path = TrainStatePath(options_.run_dir, resume_from_.second, ranks_.rank(), ranks_.size());
  std::string why = core::FileExists(state_path) ? "" : "there is no " + state_path;
  TrainState st;
  if (why.empty()) {
    st = LoadTrainState(state_path);
    why = Mismatch(st);
  }
  if (why.empty()) {
    RestoreState(st);
    core::LogInfo("continuing exactly from ", state_path);
  } else {
    core::LogWarning("resuming approximately (", why, "): environments restart (at random points of their time "
                     "limit), the replay buffer starts empty and the random streams are fresh");
    envs_.StaggerTimeLimits();
  }
}

// Checkpoints: the networks and normalisers (libtorch archive) with a JSON sidecar header from
// rank 0, and every rank's training state beside it. The environments then continue from
// their own snapshot in rebuilt Bullet worlds, as a run resumed from this checkpoint does, so
// that both go on identically. Older state files go once the new checkpoint is complete.
void Trainer::WriteCheckpoint(int done) {
  TrainState st = CaptureState(done);
  SaveTrainState(TrainStatePath(options_.run_dir, done, ranks_.rank(), ranks_.size()), st);
  ranks_.Barrier();
  if (ranks_.is_root()) {
    policy::Checkpoint c;
    c.model = nets_.model;
    c.discriminator = nets_.discriminator;
    c.motion_encoder = nets_.motion_encoder;
    c.observations = obs_norm_;
    c.states = state_norm_;
    c.policy_optimizer = &ppo_.optimizer();
    c.discriminator_optimizer = &disc_.optimizer();
    c.header = sizes_;
    c.header.update({{"format", formats::kCheckpointFormat}, {"format_version", formats::kCheckpointVersion}, {"producer", core::Invocation()},
                     {"iteration", done}, {"env_steps", env_steps_}, {"robot", robot_.config.name},
                     {"robot_config", robot::PortableRobotPath(robot_path_)}, {"dataset", options_.dataset}});
    policy::SaveCheckpoint(options_.run_dir + "/checkpoint_" + std::to_string(done) + ".pt", c);
  }
  ranks_.Barrier();
  for (const auto& entry : fs::directory_iterator(options_.run_dir)) {
    int older = 0;
    const std::string name = entry.path().filename().string();
    if (std::sscanf(name.c_str(), "checkpoint_%d.state", &older) == 1 && older < done &&
        entry.path().string() == TrainStatePath(options_.run_dir, older, ranks_.rank(), ranks_.size())) {
      fs::remove(entry.path());
    }
  }
  envs_.Restore(st.envs);
  last_saved_ = done;
}

void Trainer::StopInterrupted(int completed, int first) {
  if (completed > first) WriteCheckpoint(completed);
  throw core::InterruptedError("interrupted after " + std::to_string(completed) + " iterations",
                               completed > 0 ? "the run's last state is in " + options_.run_dir + "/checkpoint_" +
                                                   std::to_string(completed) + ".pt"
                                             : "no iteration had finished; nothing was saved");
}

std::string Trainer::HealthHint() const {
  return last_saved_ > 0 ? "the last good state is " + options_.run_dir + "/checkpoint_" + std::to_string(last_saved_) +
                               ".pt: --resume goes on from it (a lower --learning_rate, or check the robot model)"
                         : std::string("no checkpoint was written: lower --learning_rate, or check the robot model");
}

void Trainer::CheckFinite(torch::Tensor values, const char* term, int iteration) const {
  if (inject_ && inject_->Hits(term, iteration)) {
    torch::Tensor first_value = values;
    while (first_value.dim() > 0) first_value = first_value[0];
    first_value.fill_(std::numeric_limits<float>::quiet_NaN());
  }
  RequireFinite(values, term, iteration, HealthHint());
}

void Trainer::CheckFiniteValue(double value, const char* term, int iteration) const {
  RequireFinite(inject_ && inject_->Hits(term, iteration) ? std::numeric_limits<double>::quiet_NaN() : value, term,
                iteration, HealthHint());
}

torch::Tensor Trainer::Labels() const {
  return torch::tensor(calm_ ? latents_->labels() : envs_.labels(), torch::kLong);
}

torch::Tensor Trainer::Conditions(const torch::Tensor& labels) const {
  if (calm_) return latents_->latents().clone();
  return policy::LabelConditions(labels, labels_);
}

torch::Tensor Trainer::PolicyConditions(const torch::Tensor& conditions) const {
  return policy::PolicyInput(conditions, options_.blind_policy);
}

double Trainer::DMean(const torch::Tensor& logit) const {
  if (!logit.defined()) return 0.0;
  return (method_ == Method::kCamp ? logit : torch::sigmoid(logit)).mean().item<double>();
}

void Trainer::EndLowStyleEpisodes(const torch::Tensor& windows, const torch::Tensor& conditions,
                                  std::vector<uint8_t>& ended, torch::Tensor& terminated) {
  if (options_.style_termination_steps <= 0) return;
  torch::Tensor style;
  {
    torch::NoGradGuard no_grad;
    style = StyleReward(nets_.discriminator->forward(torch::cat({NormalizeWindows(windows, state_norm_), conditions}, -1))
                            .squeeze(-1),
                        method_)
                .contiguous();
  }
  const float* reward = style.data_ptr<float>();
  for (int i = 0; i < n_; ++i) {
    low_style_steps_[i] = ended[i] ? 0 : reward[i] < options_.style_termination_reward ? low_style_steps_[i] + 1 : 0;
    if (low_style_steps_[i] < options_.style_termination_steps) continue;
    envs_.Terminate(i);
    history_.Restart(i);
    low_style_steps_[i] = 0;
    ended[i] = 1;
    terminated[i] = 1.0f;
  }
}

void Trainer::RecordFallStarts(const std::vector<uint8_t>& ended) {
  if (!fall_starts_) return;
  for (int i = 0; i < n_; ++i) {
    if (!ended[i]) continue;
    const auto [frame, label] = envs_.ended_episode_starts()[i];
    fall_starts_->Record(frame, label, envs_.terminated()[i]);
  }
}

void Trainer::SeedHistories(const std::vector<uint8_t>& started) {
  if (!reference_history_) return;
  for (int i = 0; i < n_; ++i) {
    const int frame = envs_.env(i).start_frame();
    if (started[i] && frame >= 0) history_.Seed(i, reference_history_->Before(frame));
  }
}

// The horizon's steps: act, step the environments, record (rsl_rl's act / process_env_step).
RolloutStorage Trainer::Collect(Iteration& iteration) {
  IterationRecord& r = iteration.record;
  RolloutStorage storage;
  for (int step = 0; step < options_.horizon; ++step) {
    torch::Tensor obs = FromVector(envs_.observations(), n_, no_);
    CheckFinite(obs, "observation", iteration.number);
    UpdateNormalizer(&obs_norm_, obs, ranks_);
    torch::Tensor obs_n = obs_norm_.Normalize(obs);
    torch::Tensor label = Labels();
    torch::Tensor cond = Conditions(label);
    torch::Tensor policy_cond = PolicyConditions(cond);
    torch::Tensor state = FromVector(envs_.states(), n_, ds_);
    torch::Tensor action, log_prob, value;
    auto t0 = std::chrono::steady_clock::now();
    {
      torch::NoGradGuard no_grad;
      torch::Tensor mean = nets_.model->Mean(obs_n, policy_cond);
      action = mean + nets_.model->policy->log_std.exp() * torch::randn(mean.sizes(), generator_);
      log_prob = nets_.model->policy->LogProb(mean, action);
      value = nets_.model->Value(obs_n, policy_cond);
    }
    r.seconds_inference += SecondsSince(t0);
    std::vector<float> actions(action.data_ptr<float>(), action.data_ptr<float>() + n_ * na_);
    t0 = std::chrono::steady_clock::now();
    envs_.Step(actions.data());
    r.seconds_env += SecondsSince(t0);
    env_steps_ += n_ * ranks_.size();
    torch::Tensor next_state = FromVector(envs_.next_states(), n_, ds_);
    torch::Tensor terminated = torch::tensor(std::vector<float>(envs_.terminated().begin(), envs_.terminated().end()));
    torch::Tensor timed_out = torch::tensor(std::vector<float>(envs_.timed_out().begin(), envs_.timed_out().end()));
    // Time-outs bootstrap: their value is added to the reward of the last step.
    torch::Tensor bootstrap = torch::zeros({n_});
    if (timed_out.sum().item<float>() > 0) {
      torch::NoGradGuard no_grad;
      torch::Tensor next_obs = obs_norm_.Normalize(FromVector(envs_.next_observations(), n_, no_));
      bootstrap = options_.gamma * nets_.model->Value(next_obs, policy_cond) * timed_out;
    }
    std::vector<uint8_t> ended(n_);
    for (int i = 0; i < n_; ++i) ended[i] = envs_.terminated()[i] || envs_.timed_out()[i];
    torch::Tensor windows = history_.Step(state, next_state, ended);
    EndLowStyleEpisodes(windows, cond, ended, terminated);
    for (int i = 0; i < n_; ++i) {
      if (ended[i]) recent_episodes_.Add(envs_.ended_episode_steps()[i]);
    }
    RecordFallStarts(ended);
    if (calm_) latents_->Step(ended, state_norm_);
    storage.Add({obs_n, cond, policy_cond, action, log_prob, value, windows, label,
                 FromVector(envs_.regularizers(), n_, 4), FromVector(envs_.tracking(), n_, 1).squeeze(1),
                 torch::clamp_max(terminated + timed_out, 1.0), bootstrap});
    SeedHistories(ended);
  }
  // Before any episode has ended: the running episodes' mean age, a lower bound.
  if (recent_episodes_.empty()) {
    double age = 0;
    for (int i = 0; i < n_; ++i) age += envs_.env(i).steps();
    r.episode_length = age / n_;
  } else {
    r.episode_length = recent_episodes_.Mean();
  }
  iteration.transitions = storage.Transitions();
  iteration.labels = storage.Labels();
  iteration.conditions = storage.Conditions();
  return storage;
}

// The conditional style reward plus the skill-velocity and tracking rewards and the paper's regularisers,
// [T, N]; with --adjust_ratio the skill draw of the next episodes from the per-skill D.
torch::Tensor Trainer::Rewards(const RolloutStorage& storage, Iteration& iteration) {
  IterationRecord& r = iteration.record;
  const int it = iteration.number - 1;
  torch::Tensor style, policy_d;
  {
    torch::NoGradGuard no_grad;
    torch::Tensor output =
        nets_.discriminator->forward(torch::cat({NormalizeWindows(iteration.transitions, state_norm_), iteration.conditions}, -1))
            .squeeze(-1);
    style = StyleReward(output, method_).view({options_.horizon, n_});
    policy_d = method_ == Method::kCamp ? output : torch::sigmoid(output);
  }
  r.d_policy_skill.assign(labels_, 0.0);
  for (int64_t l = 0; l < labels_; ++l) {
    torch::Tensor mask = iteration.labels == l;
    r.d_policy_skill[l] = mask.any().item<bool>() ? policy_d.masked_select(mask).mean().item<double>() : 0.0;
  }
  if (options_.adjust_ratio > 0) {  // episodes from the next reset on
    std::vector<double> scores = r.d_policy_skill;  // CAMP's least-squares D aims at -1 (fake) .. 1 (real)
    if (method_ == Method::kCamp) for (double& d : scores) d = (d + 1) / 2;
    label_weights_ = SkillSamplingWeights(scores, options_.adjust_ratio);
    envs_.SetLabelWeights(label_weights_);
  }
  torch::Tensor reg = storage.Regularizers();  // [T, N, 4]
  r.penalty_scale = PenaltyScale(options_, it);
  r.w_skill_velocity = SkillVelocityWeight(options_, it);
  torch::Tensor velocity_reward = SkillVelocityReward(robot_, LastTransition(iteration.transitions, ds_),
                                                      iteration.labels, skill_rates_, velocity_kernel_,
                                                      options_.skill_velocity_width,
                                                      options_.skill_velocity_yaw_width)
                                      .view({options_.horizon, n_});
  r.w_tracking = TrackingWeight(options_, it);
  torch::Tensor tracking = storage.Tracking();  // [T, N]
  for (auto [term, values] : {std::pair<const char*, torch::Tensor>{"reward_style", style},
                              {"reward_skill_velocity", velocity_reward}, {"reward_tracking", tracking},
                              {"reward_joint_velocity", reg.select(2, 0)},
                              {"reward_energy", reg.select(2, 1)}, {"reward_action_rate", reg.select(2, 2)},
                              {"reward_torque", reg.select(2, 3)}}) {
    CheckFinite(values, term, iteration.number);
  }
  r.reward_style = style.mean().item<double>();
  r.reward_skill_velocity = velocity_reward.mean().item<double>();
  r.reward_tracking = tracking.mean().item<double>();
  r.reward_joint_velocity = reg.select(2, 0).mean().item<double>();
  r.reward_energy = reg.select(2, 1).mean().item<double>();
  r.reward_action_rate = reg.select(2, 2).mean().item<double>();
  r.reward_torque = reg.select(2, 3).mean().item<double>();
  return options_.w_style * style + r.w_skill_velocity * velocity_reward + r.w_tracking * tracking +
         r.penalty_scale * (options_.w_joint_velocity * reg.select(2, 0) + options_.w_energy * reg.select(2, 1) +
                            options_.w_action_rate * reg.select(2, 2) + options_.w_torque * reg.select(2, 3));
}

// PPO on the rollout: GAE from the value after the last step, then the epochs.
void Trainer::UpdatePolicy(const RolloutStorage& storage, const torch::Tensor& rewards, Iteration& iteration) {
  IterationRecord& r = iteration.record;
  torch::Tensor last_values;
  {
    torch::NoGradGuard no_grad;
    last_values = nets_.model->Value(obs_norm_.Normalize(FromVector(envs_.observations(), n_, no_)),
                                     PolicyConditions(Conditions(Labels())));
  }
  const PpoBatch batch = storage.Batch(rewards, last_values, options_.gamma, options_.lambda);
  const auto t0 = std::chrono::steady_clock::now();
  ppo_.set_desired_kl(DesiredKl(options_, iteration.number - 1));
  const PpoStats stats = ppo_.Update(batch, generator_);
  CheckFiniteValue(stats.policy_loss, "policy_loss", iteration.number);
  CheckFiniteValue(stats.value_loss, "value_loss", iteration.number);
  CheckFiniteValue(stats.gradient_norm, "policy_gradient", iteration.number);
  r.seconds_ppo = SecondsSince(t0);
  r.policy_loss = stats.policy_loss;
  r.value_loss = stats.value_loss;
  r.approx_kl = stats.approx_kl;
  r.learning_rate = stats.learning_rate;
}

// Reference windows real, replayed policy windows fake, mismatched labels (the method's losses).
void Trainer::UpdateDiscriminator(Iteration& iteration) {
  IterationRecord& r = iteration.record;
  const auto t0 = std::chrono::steady_clock::now();
  replay_.Add(calm_ ? torch::cat({iteration.transitions, iteration.conditions}, -1) : iteration.transitions,
              iteration.labels);
  UpdateNormalizer(&state_norm_, iteration.transitions.slice(1, window_width_ - ds_, window_width_), ranks_);
  const DiscriminatorLoss last = disc_.Update(replay_, state_norm_, generator_, [&](const torch::Tensor& total) {
    CheckFinite(total, "discriminator_loss", iteration.number);
  });
  r.seconds_discriminator = SecondsSince(t0);
  r.d_real = DMean(last.real_logit);
  r.d_fake = DMean(last.fake_logit);
  r.d_mismatched = DMean(last.mismatched_logit);
  r.loss_imitation = last.imitation.item<double>();
  r.loss_condition_aware = last.condition_aware.item<double>();
  r.loss_weight_decay = last.weight_decay.item<double>();
  r.loss_gradient_penalty = last.gradient_penalty.item<double>();
}

// The iteration's log.csv row (rank 0) and the training-health warnings.
void Trainer::Log(Iteration& iteration, double seconds, long first_env_steps) {
  IterationRecord& r = iteration.record;
  r.iteration = iteration.number;
  r.env_steps = double(env_steps_);
  r.steps_per_s = (env_steps_ - first_env_steps) / seconds;
  r.action_std = nets_.model->policy->log_std.detach().exp().mean().item<double>();
  if (ranks_.is_root()) log_ << log_table_.Row(r) << "\n" << std::flush;
  if (method_ == Method::kCamp) return;  // CAMP's least-squares D is not a probability
  if (auto w = ModeCollapseWarning(r.d_policy_skill, refs_.label_names())) {
    core::LogWarning("iteration ", iteration.number, ": ", *w);
  }
  if (auto w = DiscriminatorWinsWarning(r.d_real, r.d_fake)) core::LogWarning("iteration ", iteration.number, ": ", *w);
}

void Trainer::Run() {
  core::LogHeading("training");
  const int first = resume_from_.second;
  const long first_env_steps = env_steps_;
  // Counted in env steps (all ranks), so the line shows steps/s beside the ETA.
  core::Progress progress("train", long(options_.iterations - first) * options_.horizon * n_ * ranks_.size(), "env steps");
  const auto start = std::chrono::steady_clock::now();
  for (int it = first; it < options_.iterations; ++it) {
    if (ranks_.Any(core::InterruptRequested())) StopInterrupted(it, first);  // all ranks stop at the same iteration
    Iteration iteration;
    iteration.number = it + 1;
    const double communication_before = ranks_.communication_seconds();
    const RolloutStorage storage = Collect(iteration);
    const torch::Tensor rewards = Rewards(storage, iteration);
    UpdatePolicy(storage, rewards, iteration);
    UpdateDiscriminator(iteration);
    iteration.record.seconds_allreduce = ranks_.communication_seconds() - communication_before;
    Log(iteration, SecondsSince(start), first_env_steps);
    if (iteration.number % options_.checkpoint_every == 0 || iteration.number == options_.iterations) {
      WriteCheckpoint(iteration.number);
      if (evaluator_.enabled() && ranks_.is_root()) {
        evaluator_.Evaluate(options_.run_dir + "/checkpoint_" + std::to_string(iteration.number) + ".pt",
                            iteration.number, env_steps_);
      }
      ranks_.Barrier();
    }
    progress.Update(env_steps_ - first_env_steps);
  }
  progress.Finish();
  core::LogInfo(env_steps_, " env steps, ", envs_.blow_ups(), " blow-ups (rank 0), run in ", options_.run_dir);
  if (ranks_.is_root()) std::printf("%s\n", options_.run_dir.c_str());
}

}  // namespace

env::EnvOptions EnvOptionsFrom(const TrainOptions& options) {
  env::EnvOptions env;
  env.max_episode_steps = options.max_episode_steps;
  env.action_scale = options.action_scale;
  env.reference_start_probability = options.reference_start_probability;
  env.matched_start_probability = options.matched_start_probability;
  env.sim.gain_scale = options.gain_scale;
  env.policy_linear_velocity = !options.estimator_free;
  env::DomainRandomization& dr = env.randomization;
  if (!options.dr_friction.empty()) dr.friction = {options.dr_friction[0], options.dr_friction[1]};
  if (!options.dr_gain_scale.empty()) dr.gain_scale = {options.dr_gain_scale[0], options.dr_gain_scale[1]};
  if (!options.dr_motor_strength.empty()) dr.motor_strength = {options.dr_motor_strength[0], options.dr_motor_strength[1]};
  if (!options.dr_mass_scale.empty()) dr.mass_scale = {options.dr_mass_scale[0], options.dr_mass_scale[1]};
  dr.com_offset = options.dr_com_offset;
  dr.max_delay_steps = options.dr_max_delay_steps;
  dr.push_interval_s = options.dr_push_interval_s;
  dr.push_velocity = options.dr_push_velocity;
  for (const std::string& entry : options.dr_observation_noise) {
    const size_t eq = entry.find('=');
    const std::string number = eq == std::string::npos ? std::string() : entry.substr(eq + 1);
    char* end = nullptr;
    const double scale = number.empty() ? 0.0 : std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size()) {
      throw core::UsageError("--dr_observation_noise '" + entry + "' is not FIELD=SCALE", "e.g. --dr_observation_noise joint_velocities=1.5");
    }
    dr.observation_noise.emplace_back(entry.substr(0, eq), scale);
  }
  return env;
}

namespace {

// A new run that fails before its first checkpoint leaves nothing: the files csi-train began
// (config.json, log.csv, eval.csv) go, and the directory too when this run created it. Only
// from a directory that was new or empty: a user's files and a resumed run's are never touched.
void RemoveFailedStart(const TrainOptions& options, bool created, bool was_empty) {
  std::error_code ignored;
  if (options.resume || !was_empty || !fs::is_directory(options.run_dir, ignored)) return;
  if (!LatestCheckpoint(options.run_dir).first.empty()) return;
  for (const char* name : {"config.json", "log.csv", "eval.csv", "best.json"}) {
    fs::remove(fs::path(options.run_dir) / name, ignored);
  }
  if (created && fs::is_empty(options.run_dir, ignored)) fs::remove(options.run_dir, ignored);
}

}  // namespace

void TrainOnThisRank(const TrainOptions& options, const Distributed& ranks) {
  std::error_code ignored;
  const bool created = !fs::exists(options.run_dir, ignored);
  const bool was_empty = created || (fs::is_directory(options.run_dir, ignored) && fs::is_empty(options.run_dir, ignored));
  try {
    Trainer trainer(PrepareRun(options, ranks), ranks);
    trainer.Run();
  } catch (...) {
    if (ranks.is_root()) RemoveFailedStart(options, created, was_empty);
    throw;
  }
}

}  // namespace csi::rl
