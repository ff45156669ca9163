// Learning curves while a run goes: at every checkpoint, a few short rollouts of the policy just
// saved (one uniform label per trajectory, mean actions, a fixed seed) measured as csi-match
// measures them, one row per checkpoint in the run directory's eval.csv: commanded-skill
// accuracy, fall rate, coverage entropy, whether every skill moves as its references do, and
// per skill the matched share, forward speed and yaw rate. log.csv keeps the per-iteration
// training terms; csi-report --curves plots both.
#pragma once

#include <string>
#include <vector>

namespace csi::rl {

// Keeps a run CSV's header and its rows up to `iteration` (its first column): rows written
// after the checkpoint by a run that then died would otherwise repeat on --resume.
void TruncateRunCsv(const std::string& path, int iteration);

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
  // Writes the header (a new run) or keeps the rows up to `iteration` (a resumed one).
  void Start(bool resume, int iteration) const;
  // Rolls out `checkpoint`, measures it and appends its row; returns the row.
  std::string Evaluate(const std::string& checkpoint, int iteration, long env_steps) const;

 private:
  TrainingEvalOptions options_;
  std::string run_dir_, dataset_path_, robot_path_;
  std::vector<std::string> label_names_;
};

}  // namespace csi::rl
