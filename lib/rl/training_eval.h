// Learning curves while a run goes: at every checkpoint, a few short rollouts of the policy just
// saved (one uniform label per trajectory, mean actions, a fixed seed) measured as csi-match
// measures them, one row per checkpoint in the run directory's eval.csv: commanded-skill
// accuracy, fall rate, coverage entropy, whether every skill moves as its references do, and
// per skill the matched share, forward speed and yaw rate. log.csv keeps the per-iteration
// training terms; csi-report --curves plots both.
//
// The evaluator also keeps the best checkpoint so far as checkpoint_best.pt (with best.json
// saying which iteration and why): adversarial training oscillates (a skill matched at one
// checkpoint drifts to its neighbour's style at the next and back), so the last checkpoint is a
// draw from that cycle, and a user evaluates or deploys the checkpoint the run measured best.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/csv_table.h"
#include "eval/locomotion_check.h"

namespace csi::rl {

// Keeps a run CSV's rows up to `iteration` (its first column): rows written after the
// checkpoint by a run that then died would otherwise repeat on --resume. `header` is the one
// this csi-train writes; a run begun by an older one whose columns are a prefix of it (columns
// are only ever appended) gets the new header and empty cells in its old rows (gaps for
// csi-curves); any other header is FormatError (exit 4), the file untouched.
void TruncateRunCsv(const std::string& path, int iteration, const std::string& header);

// The locomotion check's thresholds are eval::kCheckAccuracy, kCheckRow and kCheckFalls (the
// one verdict, eval/locomotion_check.h).

// How well one checkpoint did, by the locomotion check's criteria (eval/locomotion_check.h):
// compared first by the skills that pass (>= 0.85 on their own row of the confusion and moving
// as their references do), then by fewer than 5 % falls, then by an accuracy of at least 95 %,
// then by the motion's margin (csi-match's, the smallest over the skills of how far inside its
// tolerances each moves), then accuracy, then fewer falls. The margin before the accuracy:
// among checkpoints passing alike, the one passing by 0.1 m/s is the one that still passes on
// other rollouts, where one passing by 0.01 m/s is a coin toss (rollout noise is 0.03-0.04 m/s).
struct CheckpointScore {
  int skills_passed = 0;
  bool falls_ok = false;
  double accuracy = 0.0, fall_rate = 1.0;
  double margin = -std::numeric_limits<double>::infinity();  // none measured: the lowest
};
// From csi-match's metrics (eval::MatchMetrics).
CheckpointScore ScoreOf(const nlohmann::json& metrics);
// a ranks at least as high as b (so that on a tie the later checkpoint, trained longer, wins).
bool AtLeastAsGood(const CheckpointScore& a, const CheckpointScore& b);
// AtLeastAsGood as a sentence with the thresholds above, for best.json's readers.
std::string CheckpointRule();

struct TrainingEvalOptions {
  int trajectories = 0;  // 0: no evaluation
  int steps = 150;
  int threads = 2;
  uint64_t seed = 7;
};

class TrainingEvaluator {
 public:
  // `robot_path` and `dataset_path` as the run trains on them; label_names for the header.
  TrainingEvaluator(const TrainingEvalOptions& options, std::string run_dir, std::string dataset_path,
                    std::string robot_path, std::vector<std::string> label_names);
  bool enabled() const { return options_.trajectories > 0; }
  // Writes the header (a new run) or keeps the rows up to `iteration` (a resumed one), and the
  // best checkpoint when it is from before `iteration` (a later one belongs to a lost future).
  void Start(bool resume, int iteration);
  // Rolls out `checkpoint`, measures it and appends its row; copies it to checkpoint_best.pt
  // when it scores at least as well as the best so far. Returns the row.
  std::string Evaluate(const std::string& checkpoint, int iteration, long env_steps);

 private:
  void KeepIfBest(const std::string& checkpoint, int iteration, long env_steps, const CheckpointScore& score);

  TrainingEvalOptions options_;
  std::optional<CheckpointScore> best_;
  std::string run_dir_, dataset_path_, robot_path_;
  std::vector<std::string> label_names_;
  core::CsvTable table_;  // eval.csv's columns
};

}  // namespace csi::rl
