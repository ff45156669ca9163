#include "rl/training_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"
#include "core/log.h"
#include "eval/evaluate.h"
#include "policy/rollout.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

namespace csi::rl {

void TruncateRunCsv(const std::string& path, int iteration, const std::string& header) {
  std::istringstream in(core::FileExists(path) ? core::ReadFile(path) : std::string());
  std::string old_header, line;
  std::getline(in, old_header);
  if (!old_header.empty() && old_header != header &&
      (old_header.size() > header.size() || header.compare(0, old_header.size() + 1, old_header + ",") != 0)) {
    throw core::FormatError(path + ": its columns are not this csi-train's (nor an older one's, which would be a "
                                "prefix of them)",
                            "resume it with the csi-train that began it, or move the file away");
  }
  const std::string padding(std::count(header.begin(), header.end(), ',') -
                                std::count(old_header.begin(), old_header.end(), ','),
                            ',');
  std::string kept = header + "\n";
  while (std::getline(in, line)) {
    if (!line.empty() && std::atoi(line.c_str()) <= iteration) kept += line + (old_header.empty() ? "" : padding) + "\n";
  }
  core::WriteFileAtomically(path, kept);
}

CheckpointScore ScoreOf(const nlohmann::json& metrics) {
  CheckpointScore score;
  const auto& skills = metrics["motion"]["skills"];
  for (size_t l = 0; l < skills.size(); ++l) {
    score.skills_passed += metrics["confusion"][l][l].get<double>() >= eval::kCheckRow && skills[l]["passed"].get<bool>();
  }
  score.fall_rate = metrics["motion"]["fall_rate"].get<double>();
  score.falls_ok = score.fall_rate < eval::kCheckFalls;
  score.accuracy = metrics["accuracy"].get<double>();
  const nlohmann::json margin = metrics["motion"].value("margin", nlohmann::json());
  if (margin.is_number()) score.margin = margin.get<double>();
  return score;
}

bool AtLeastAsGood(const CheckpointScore& a, const CheckpointScore& b) {
  return std::make_tuple(a.skills_passed, a.falls_ok, a.accuracy >= eval::kCheckAccuracy, a.margin, a.accuracy, -a.fall_rate) >=
         std::make_tuple(b.skills_passed, b.falls_ok, b.accuracy >= eval::kCheckAccuracy, b.margin, b.accuracy, -b.fall_rate);
}

std::string CheckpointRule() {
  std::ostringstream rule;
  rule << "most skills passing (row >= " << eval::kCheckRow << " and motion as the references), then falls < "
       << eval::kCheckFalls * 100 << " %, then accuracy >= " << eval::kCheckAccuracy
       << ", then the motion's margin to its tolerances, then accuracy, then fewer falls; ties to the later checkpoint";
  return rule.str();
}

namespace {

constexpr const char* kBestCheckpoint = "/checkpoint_best.pt";
constexpr const char* kBestRecord = "/best.json";

}  // namespace

TrainingEvaluator::TrainingEvaluator(const TrainingEvalOptions& options, std::string run_dir, std::string dataset_path,
                                     std::string robot_path, std::vector<std::string> label_names)
    : options_(options), run_dir_(std::move(run_dir)), dataset_path_(std::move(dataset_path)),
      robot_path_(std::move(robot_path)), label_names_(std::move(label_names)) {
  table_ = core::CsvTable({{"iteration", 0}, {"env_steps", 0}, {"accuracy", 4}, {"fall_rate", 4},
                           {"coverage_entropy", 4}, {"motion_passed", 0}});
  for (size_t l = 0; l < label_names_.size(); ++l) {
    for (const char* column : {"matched", "forward", "lateral", "yaw_rate"}) {
      table_.Add(std::string(column) + "_" + std::to_string(l), 3);
    }
  }
  table_.Add("motion_margin", 3);  // csi-match's motion.margin; appended, so older eval.csv files resume
}

void TrainingEvaluator::Start(bool resume, int iteration) {
  if (!enabled()) return;
  const std::string record = run_dir_ + kBestRecord;
  if (core::FileExists(record)) {
    nlohmann::json best;
    try {
      best = core::ParseJson(core::ReadFile(record), record);
    } catch (const core::FormatError&) {
      // a damaged record is dropped with the checkpoint it names, below
    }
    const bool readable = best.is_object() && best.value("skills_passed", nlohmann::json()).is_number() &&
                          best.value("accuracy", nlohmann::json()).is_number() &&
                          best.value("fall_rate", nlohmann::json()).is_number() &&
                          best.value("iteration", nlohmann::json()).is_number();
    if (resume && readable && best["iteration"].get<int>() <= iteration) {
      best_ = CheckpointScore{best["skills_passed"].get<int>(), best["fall_rate"].get<double>() < eval::kCheckFalls,
                              best["accuracy"].get<double>(), best["fall_rate"].get<double>()};
      // A record from before the margin had none: any margin then beats it at equal passes.
      if (best.value("margin", nlohmann::json()).is_number()) best_->margin = best["margin"].get<double>();
    } else {
      for (const std::string& stale : {record, run_dir_ + kBestCheckpoint, run_dir_ + kBestCheckpoint + ".json"}) {
        std::filesystem::remove(stale);
      }
    }
  }
  const std::string path = run_dir_ + "/eval.csv";
  if (resume && core::FileExists(path)) {
    TruncateRunCsv(path, iteration, table_.Header());
  } else {
    core::WriteFileAtomically(path, table_.Header() + "\n");
  }
}

void TrainingEvaluator::KeepIfBest(const std::string& checkpoint, int iteration, long env_steps,
                                   const CheckpointScore& score) {
  if (best_ && !AtLeastAsGood(score, *best_)) return;
  // The copies first, the record last: a crash in between leaves a record naming the older best
  // beside newer files, never a record without its checkpoint.
  core::WriteFileAtomically(run_dir_ + kBestCheckpoint + ".json", core::ReadFile(checkpoint + ".json"));
  core::WriteFileAtomically(run_dir_ + kBestCheckpoint, core::ReadFile(checkpoint));
  nlohmann::json record = {{"checkpoint", std::filesystem::path(checkpoint).filename().string()},
                           {"iteration", iteration},
                           {"env_steps", env_steps},
                           {"skills", label_names_.size()},
                           {"skills_passed", score.skills_passed},
                           {"accuracy", score.accuracy},
                           {"fall_rate", score.fall_rate},
                           {"margin", std::isfinite(score.margin) ? nlohmann::json(score.margin) : nlohmann::json()},
                           {"rule", CheckpointRule()}};
  core::WriteFileAtomically(run_dir_ + kBestRecord, record.dump(2) + "\n");
  best_ = score;
}

std::string TrainingEvaluator::Evaluate(const std::string& checkpoint, int iteration, long env_steps) {
  policy::RolloutOptions rollout;
  rollout.checkpoint = checkpoint;
  rollout.dataset = dataset_path_;
  rollout.robot = robot_path_;
  rollout.output = "unused.npz";
  rollout.num_trajectories = options_.trajectories;
  rollout.steps = options_.steps;
  rollout.threads = options_.threads;
  rollout.seed = options_.seed;
  const core::LogLevel level = core::GetLogLevel();
  core::SetLogLevel(std::max(level, core::LogLevel::kWarning));  // no progress lines of the inner rollout
  // Rollout seeds torch's global generator: training's own state of it (saved in the checkpoint
  // just written) must continue as if no evaluation had run, or a resumed run would differ.
  at::Generator global = at::detail::getDefaultCPUGenerator();
  const at::Tensor saved_state = global.get_state();
  formats::Artifact trajectories = policy::Rollout(rollout);
  global.set_state(saved_state);
  nlohmann::json m = eval::MatchMetrics(trajectories, formats::ReadArtifact(dataset_path_, "dataset"), robot_path_);
  core::SetLogLevel(level);
  std::vector<double> values = {double(iteration), double(env_steps), m["accuracy"].get<double>(),
                                m["motion"]["fall_rate"].get<double>(), m["coverage"]["normalized_entropy"].get<double>(),
                                m["motion"]["passed"].get<bool>() ? 1.0 : 0.0};
  for (size_t l = 0; l < label_names_.size(); ++l) {
    const auto& p = m["motion"]["skills"][l]["policy"];
    values.push_back(m["confusion"][l][l].get<double>());
    for (const char* rate : {"forward", "lateral", "yaw_rate"}) values.push_back(p[rate].get<double>());
  }
  const CheckpointScore score = ScoreOf(m);
  // No margin (a skill never commanded) is nan in the CSV, a gap in csi-curves.
  values.push_back(std::isfinite(score.margin) ? score.margin : std::numeric_limits<double>::quiet_NaN());
  const std::string row = table_.Row(values);
  std::ofstream(run_dir_ + "/eval.csv", std::ios::app) << row << "\n" << std::flush;
  KeepIfBest(checkpoint, iteration, env_steps, score);
  core::LogInfo("iteration ", iteration, ": accuracy ", m["accuracy"].get<double>(), ", fall rate ",
                m["motion"]["fall_rate"].get<double>());
  return row;
}

}  // namespace csi::rl
