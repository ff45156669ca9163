// The locomotion checks' verdict, in one place: from csi-match's metrics of a random-label
// rollout, whether a policy performs every skill on command (csi-check, the pipelines'
// summary.json, csi-train's choice of checkpoint_best.pt), and over several seeds whether a
// recipe does (seeds.json).
//
// Criteria (the issues "Locomotion learns" and "CSI itself carries the locomotion"): accuracy
// of the commanded skill >= 0.95; every skill >= 0.85 on its own row of the confusion; fewer
// than 5 % of the trajectories fall (with --falls: of a separate, larger rollout); every skill's root rates within csi-match's tolerance of
// its references and a stationary skill's drift within its radius (`motion`); every moving
// skill's gait as csi-match judges it (`gait`: swing >= 0.6 of its clips', cadence <= 1.5
// times theirs).
//
// The control (csi-train --blind_policy): a policy that cannot see its label does the same
// whatever it is told, so with uniform labels each trajectory matches its own label with
// probability 1/K and the accuracy of N trajectories is Binomial(N, 1/K) / N; the control passes
// at no more than that distribution's 99th percentile.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace csi::eval {

inline constexpr double kCheckAccuracy = 0.95, kCheckRow = 0.85, kCheckFalls = 0.05;
inline constexpr double kControlQuantile = 0.99;

// The smallest accuracy c/N with P(Binomial(N, 1/K) <= c) >= quantile.
double ChanceBound(int trajectories, int skills, double quantile = kControlQuantile);

// The falls of a rollout of its own (csi-check --falls): a trajectory falls when any of its
// steps terminated. The check's 60 trajectories put 1.7 points on one fall, as much as the
// criterion's whole margin for a policy that falls 3 % of the time; a rollout of 600 measures
// the rate to 0.7 points (binomial standard error at 3 %).
struct FallCount {
  int falls = 0, trajectories = 0;
  std::string source;
  nlohmann::json label_names;  // the rollout's skills: those of the metrics it stands beside
};
// FormatError on a file that is not csi-rollout's trajectories.
FallCount CountFalls(const std::string& trajectories_path);

// The summary of csi-match's `metrics` (its coverage.json): {coverage, distance, passed,
// criteria: {accuracy, every_row, fall_rate, motion, gait}, skills: [...], tolerance} and, with
// `control`, {control: {accuracy, chance, bound, quantile, trajectories, passed}} whose verdict
// is then the summary's. With `falls` the fall_rate criterion judges that rollout's rate and
// records {falls, trajectories, rollout, matched_rollout: the metrics' own rate}. FormatError
// on metrics that are not csi-match's of a rollout.
nlohmann::json LocomotionVerdict(const nlohmann::json& metrics, const std::string& source, bool control,
                                 const FallCount* falls = nullptr);

// The verdict over seeds: {seeds: [{seed, passed, summary, criteria, skills} or {seed, passed:
// false, error} for a seed whose summary is missing], passed_count, of, required, passed,
// skills: [{name, passed_seeds, smallest_margin}]}. `required` 0: two thirds, rounded up.
nlohmann::json SeedsVerdict(const std::vector<std::pair<long, std::string>>& summaries, int required);

struct CheckOptions {
  std::string coverage;               // csi-match's metrics .json
  std::string falls;                  // a rollout's trajectories .npz whose fall rate is judged
  std::vector<std::string> seeds;     // or SEED=SUMMARY pairs: the verdict over seeds
  std::string output;                 // summary.json / seeds.json
  bool enforce = false;               // exit 1 when the verdict is "failed"
  bool control = false;
  int required = 0;                   // seeds that must pass (0: two thirds)
  void Register(CLI::App& app);
  void Check() const;
};

void RunCheck(const CheckOptions& options);

}  // namespace csi::eval
