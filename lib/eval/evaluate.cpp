#include "eval/evaluate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "charts/charts.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/options.h"
#include "eval/matching.h"
#include "features/reference.h"
#include "robot/robot_paths.h"

namespace csi::eval {
namespace {

double NormalizedEntropy(const std::vector<double>& p) {
  double h = 0;
  for (double x : p)
    if (x > 0) h -= x * std::log(x);
  return p.size() > 1 ? h / std::log(static_cast<double>(p.size())) : 0.0;
}

}  // namespace

void MatchOptions::Register(CLI::App& app) {
  app.add_option("--trajectories", trajectories,
                 "trajectories .npz (csi-rollout); several files: one APD sample per file")->required();
  app.add_option("--dataset", dataset, "the reference dataset .npz (default: the one the trajectories record, their policy's)");
  app.add_option("--robot", robot, "robot yaml (default data/robots/NAME/NAME.yaml)");
  app.add_option("-o,--output", output, "metrics .json to write")->required();
  app.add_option("--plots", plots, "PNG prefix for the coverage, confusion and transition plots");
  app.add_option("--distance", distance,
                 "grouped (default: each feature group of s over its reference spread), standardized (each "
                 "feature over its own) or raw (the paper's squared distance)");
  app.add_option("--speed_tolerance", motion.relative, "relative tolerance of each skill's root rates");
  app.add_option("--settle_s", motion.settle_s, "seconds after a start, reset or switch left out of the root rates");
  app.add_option("--stand_radius", motion.stand_radius, "largest mean drift of a stationary skill, m");
  app.add_option("--gait_amplitude", motion.gait_amplitude,
                 "least joint swing of a moving skill as a share of its clips' (0: not judged)");
  app.add_option("--gait_cadence", motion.gait_cadence,
                 "largest cadence of a moving skill as a multiple of its clips' (0: not judged)");
}

Distance ParseDistance(const std::string& name) {
  if (name == "grouped") return Distance::kGrouped;
  if (name == "standardized") return Distance::kStandardized;
  if (name == "raw") return Distance::kRaw;
  throw core::UsageError("--distance '" + name + "' is not grouped, standardized or raw");
}

std::string DistanceName(Distance distance) {
  return distance == Distance::kRaw ? "raw" : distance == Distance::kGrouped ? "grouped" : "standardized";
}

void MatchOptions::Check() const {
  ParseDistance(distance);
  if (!(motion.relative >= 0) || !(motion.settle_s >= 0) || !(motion.stand_radius > 0)) {
    throw core::UsageError("--speed_tolerance and --settle_s must be >= 0 and --stand_radius > 0");
  }
  if (!(motion.gait_amplitude >= 0 && motion.gait_amplitude <= 1e3) || !(motion.gait_cadence >= 0 && motion.gait_cadence <= 1e3)) {
    throw core::UsageError("--gait_amplitude " + std::to_string(motion.gait_amplitude) + " and --gait_cadence " +
                               std::to_string(motion.gait_cadence) + " must be in [0, 1000]",
                           "0 switches the gait test off; the check uses 0.6 and 1.5");
  }
  if (output.size() < 5 || output.substr(output.size() - 5) != ".json") throw core::UsageError("output must end in .json");
}

void ApdOptions::Register(CLI::App& app) {
  app.add_option("--trajectories", trajectories,
                 "trajectories .npz (csi-rollout); several files: one APD sample per file")->required();
  app.add_option("-o,--output", output, "metrics .json to write")->required();
  app.add_option("--samplings", samplings, "random subsets of one file averaged (several files: one sample each)");
  app.add_option("--sample_size", sample_size, "trajectories per sample (0: all)");
  core::AddSeedOption(app, &seed);
}

void ApdOptions::Check() const {
  if (samplings < 1 || sample_size < 0) throw core::UsageError("--samplings must be positive and --sample_size >= 0");
  if (output.size() < 5 || output.substr(output.size() - 5) != ".json") throw core::UsageError("output must end in .json");
}

nlohmann::json MatchMetrics(const formats::Artifact& trajectories, const formats::Artifact& dataset,
                            const std::string& robot_path, const MatchProtocol& protocol) {
  if (trajectories.meta().value("robot", std::string()) != dataset.meta().value("robot", std::string())) {
    throw core::FormatError("trajectories are of robot '" + trajectories.meta().value("robot", std::string()) +
                                "', the dataset of '" + dataset.meta().value("robot", std::string()) + "'",
                            "match rollouts against the dataset their policy was trained on");
  }
  robot::Robot robot = robot::LoadRobot(robot_path, {}, false);
  features::ReferenceMotions refs(robot, dataset);
  const int ds = features::DiscriminatorStateSize(robot);
  const auto& shape = trajectories.Get("states").shape;
  if (shape[2] != ds) {
    throw core::FormatError("trajectory states have " + std::to_string(shape[2]) + " features, the robot's layout " +
                            std::to_string(ds), "roll out with the same robot and csi version");
  }
  const int64_t n = shape[0], steps = shape[1];
  const int labels = static_cast<int>(refs.label_names().size());
  // Reference transitions and their clips.
  features::ReferenceWindowRows reference_rows = features::BuildReferenceWindowRows(robot, refs, 2);
  const std::vector<int>& clip_of = reference_rows.clip;
  Matrix references =
      Eigen::Map<Matrix>(reference_rows.data.data(), static_cast<Eigen::Index>(reference_rows.rows()), 2 * ds);
  const auto states = trajectories.Get("states").Values<float>();
  const auto commanded = trajectories.Get("labels").Values<int32_t>();
  const auto terminated = trajectories.Get("terminated").Values<bool>();
  const std::vector<bool> fell = FellTrajectories(trajectories);
  // Every usable transition of every trajectory (none across a termination), tagged by half.
  std::vector<float> query;
  std::vector<int64_t> owner;
  std::vector<uint8_t> second_half;
  for (int64_t i = 0; i < n; ++i) {
    for (int64_t t = 0; t + 1 < steps; ++t) {
      if (terminated[i * steps + t]) continue;
      const float* a = &states[(i * steps + t) * ds];
      query.insert(query.end(), a, a + 2 * ds);
      owner.push_back(i);
      second_half.push_back(t >= steps / 2);
    }
  }
  Matrix queries = Eigen::Map<Matrix>(query.data(), static_cast<Eigen::Index>(owner.size()), 2 * ds);
  if (protocol.distance == Distance::kStandardized) Standardize(references, &queries, &references);
  if (protocol.distance == Distance::kGrouped) {
    std::vector<int> group(2 * ds, 0);  // [s_t, s_t+1]: the same groups in both halves
    int g = 0;
    for (const auto& segment : features::StateLayout(robot)) {
      for (int k = 0; k < segment["size"].get<int>(); ++k) {
        group[segment["offset"].get<int>() + k] = g;
        group[ds + segment["offset"].get<int>() + k] = g;
      }
      ++g;
    }
    Standardize(references, GroupScales(references, group), &queries, &references);
  }
  std::vector<int> nearest = NearestRows(queries, references);
  // Which features decide: per commanded skill, the mean squared distance each feature group of
  // the state layout adds between a policy transition and the reference transition it matched.
  const nlohmann::json layout = features::StateLayout(robot);
  std::vector<std::vector<double>> group_distance(labels, std::vector<double>(layout.size(), 0.0));
  std::vector<long> group_rows(labels, 0);
  for (size_t k = 0; k < nearest.size(); ++k) {
    const int l = commanded[owner[k] * steps];
    ++group_rows[l];
    for (size_t g = 0; g < layout.size(); ++g) {
      const int offset = layout[g]["offset"].get<int>(), size = layout[g]["size"].get<int>();
      for (int half : {0, ds}) {
        group_distance[l][g] += (queries.row(static_cast<Eigen::Index>(k)).segment(half + offset, size) -
                                 references.row(nearest[k]).segment(half + offset, size))
                                    .squaredNorm();
      }
    }
  }
  auto label_of_clip = [&](int c) { return refs.clips()[c].label; };
  // Whole trajectories and halves: the clip with most matches.
  std::vector<std::vector<int>> votes(n, std::vector<int>(refs.clips().size(), 0)), first_votes = votes, second_votes = votes;
  for (size_t k = 0; k < nearest.size(); ++k) {
    int c = clip_of[nearest[k]];
    ++votes[owner[k]][c];
    ++(second_half[k] ? second_votes : first_votes)[owner[k]][c];
  }
  auto winner = [&](const std::vector<int>& v) {
    int best = static_cast<int>(std::max_element(v.begin(), v.end()) - v.begin());
    return v[best] > 0 ? label_of_clip(best) : -1;
  };
  // Coverage also over the trajectories that never fell: a fallen one's states after the fall
  // and the reset would otherwise count as coverage.
  std::vector<double> counts(labels, 0), standing_counts(labels, 0);
  std::vector<std::vector<double>> confusion(labels, std::vector<double>(labels, 0)), switches = confusion;
  int correct = 0, classified = 0;
  bool two_labels = false;
  for (int64_t i = 0; i < n; ++i) {
    int matched = winner(votes[i]);
    if (matched < 0) continue;
    counts[matched] += 1;
    if (!fell[i]) standing_counts[matched] += 1;
    int first = commanded[i * steps], last = commanded[i * steps + steps - 1];
    two_labels = two_labels || first != last;
    confusion[first][matched] += 1;
    correct += first == matched;
    ++classified;
    int a = winner(first_votes[i]), b = winner(second_votes[i]);
    if (first != last && a >= 0 && b >= 0) switches[a][b] += 1;
  }
  nlohmann::json out;
  std::vector<double> fractions(labels);
  for (int l = 0; l < labels; ++l) fractions[l] = classified ? counts[l] / classified : 0.0;
  out["label_names"] = refs.label_names();
  out["trajectories"] = n;
  out["transitions_matched"] = nearest.size();
  out["reference_transitions"] = clip_of.size();
  out["distance"] = DistanceName(protocol.distance);
  out["coverage"] = {{"counts", counts}, {"fractions", fractions}, {"normalized_entropy", NormalizedEntropy(fractions)}};
  double standing = 0;
  for (double c : standing_counts) standing += c;
  std::vector<double> standing_fractions(labels);
  for (int l = 0; l < labels; ++l) standing_fractions[l] = standing > 0 ? standing_counts[l] / standing : 0.0;
  out["coverage"]["without_falls"] = {{"counts", standing_counts}, {"fractions", standing_fractions},
                                      {"normalized_entropy", NormalizedEntropy(standing_fractions)},
                                      {"trajectories", standing}};
  for (auto& row : confusion) {
    double total = 0;
    for (double x : row) total += x;
    if (total > 0)
      for (double& x : row) x /= total;
  }
  out["confusion"] = confusion;  // rows commanded, columns matched, row-normalised
  std::vector<std::string> group_names;
  for (const auto& segment : layout) group_names.push_back(segment["name"].get<std::string>());
  for (int l = 0; l < labels; ++l) {
    for (double& d : group_distance[l]) d = group_rows[l] ? d / group_rows[l] : 0.0;
  }
  out["feature_groups"] = {{"names", group_names}, {"distance_per_skill", group_distance}};
  out["accuracy"] = classified ? double(correct) / classified : 0.0;
  if (two_labels) {
    int occurring = 0;
    for (int a = 0; a < labels; ++a) {
      double total = 0;
      for (double x : switches[a]) total += x;
      for (int b = 0; b < labels; ++b) {
        if (a != b && switches[a][b] > 0) ++occurring;
        if (total > 0) switches[a][b] /= total;
      }
    }
    out["transitions"] = {{"matrix", switches}, {"occurring", occurring}, {"possible", labels * (labels - 1)}};
  }
  out["motion"] = SkillMotionMetrics(trajectories, robot, refs, protocol.motion);
  return out;
}

namespace {

// One file's trajectories as rows [N, T * ds], and which of them fell (terminated at any step).
struct TrajectoryRows {
  Matrix rows;
  std::vector<int64_t> all, standing;  // row indices: every trajectory, those that never fell
};

}  // namespace

std::vector<bool> FellTrajectories(const formats::Artifact& trajectories) {
  const auto& shape = trajectories.Get("terminated").shape;
  const int64_t n = shape[0], steps = shape[1];
  const auto terminated = trajectories.Get("terminated").Values<bool>();
  std::vector<bool> fell(n, false);
  for (int64_t i = 0; i < n; ++i) {
    for (int64_t t = 0; t < steps && !fell[i]; ++t) fell[i] = terminated[i * steps + t];
  }
  return fell;
}

namespace {

TrajectoryRows RowsOf(const formats::Artifact& trajectories) {
  const auto& shape = trajectories.Get("states").shape;
  const int64_t n = shape[0], steps = shape[1], width = shape[1] * shape[2];
  auto states = trajectories.Get("states").Values<float>();
  const std::vector<bool> fell = FellTrajectories(trajectories);
  TrajectoryRows out{Eigen::Map<Matrix>(states.data(), n, width), {}, {}};
  for (int64_t i = 0; i < n; ++i) {
    out.all.push_back(i);
    if (!fell[i]) out.standing.push_back(i);
  }
  return out;
}

// Mean over i != j of ||x_i - x_j|| of the chosen rows, from the Gram matrix (one BLAS product):
// ||a - b||^2 = |a|^2 + |b|^2 - 2 a.b.
double MeanPairwiseDistance(const Matrix& all, const std::vector<int64_t>& chosen) {
  const int64_t size = static_cast<int64_t>(chosen.size());
  Matrix x(size, all.cols());
  for (int64_t i = 0; i < size; ++i) x.row(i) = all.row(chosen[i]);
  Eigen::MatrixXf gram = x * x.transpose();
  Eigen::VectorXd norms = gram.diagonal().cast<double>();
  double sum = 0;
  for (int64_t i = 0; i < size; ++i)
    for (int64_t j = 0; j < size; ++j)
      if (i != j) sum += std::sqrt(std::max(0.0, norms[i] + norms[j] - 2.0 * gram(i, j)));
  return sum / (size * (size - 1));
}

// `sample_size` (0: all) of `candidates`, drawn without replacement.
std::vector<int64_t> Draw(std::vector<int64_t> candidates, int sample_size, std::mt19937_64& rng) {
  std::shuffle(candidates.begin(), candidates.end(), rng);
  if (sample_size > 0 && static_cast<size_t>(sample_size) < candidates.size()) candidates.resize(sample_size);
  return candidates;
}

nlohmann::json Spread(const std::vector<double>& values, const std::vector<int64_t>& sizes) {
  double mean = 0, var = 0;
  for (double v : values) mean += v / values.size();
  for (double v : values) var += (v - mean) * (v - mean) / values.size();
  return {{"apd_mean", mean}, {"apd_std", std::sqrt(var)}, {"samplings", values}, {"sample_sizes", sizes}};
}

}  // namespace

nlohmann::json ApdMetrics(const std::vector<formats::Artifact>& files, int samplings, int sample_size, uint64_t seed) {
  if (files.empty()) throw core::UsageError("APD of no trajectories file");
  std::vector<TrajectoryRows> rows;
  int64_t trajectories = 0, falls = 0;
  for (const formats::Artifact& f : files) {
    rows.push_back(RowsOf(f));
    trajectories += static_cast<int64_t>(rows.back().all.size());
    falls += static_cast<int64_t>(rows.back().all.size() - rows.back().standing.size());
    if (rows.back().all.size() < 2) {
      throw core::FormatError(f.source() + ": APD needs at least 2 trajectories, the file has " +
                              std::to_string(rows.back().all.size()));
    }
    if (rows.back().rows.cols() != rows.front().rows.cols()) {
      throw core::FormatError(f.source() + ": its trajectories have another length or state size than " +
                                  files.front().source() + "'s",
                              "compare rollouts of one policy with the same --steps");
    }
  }
  // One file: `samplings` random subsets of it; several: one sample per file (the paper's "10
  // different samples" read as separate rollouts), each a random subset when sample_size > 0.
  const bool per_file = files.size() > 1;
  const int samples = per_file ? static_cast<int>(files.size()) : samplings;
  std::mt19937_64 rng(seed);
  std::vector<double> all_values, standing_values;
  std::vector<int64_t> all_sizes, standing_sizes;
  for (int s = 0; s < samples; ++s) {
    const TrajectoryRows& r = rows[per_file ? s : 0];
    std::vector<int64_t> chosen = Draw(r.all, sample_size, rng);
    all_values.push_back(MeanPairwiseDistance(r.rows, chosen));
    all_sizes.push_back(static_cast<int64_t>(chosen.size()));
    // Without falls: a fallen trajectory (lying, then restarted from a reference state) is far
    // from every other and would buy diversity; the same draw minus its fallen trajectories.
    std::vector<int64_t> standing;
    for (int64_t i : chosen)
      if (std::binary_search(r.standing.begin(), r.standing.end(), i)) standing.push_back(i);
    if (standing.size() >= 2) {
      standing_values.push_back(MeanPairwiseDistance(r.rows, standing));
      standing_sizes.push_back(static_cast<int64_t>(standing.size()));
    }
  }
  nlohmann::json out = Spread(all_values, all_sizes);
  out["protocol"] = per_file ? "files" : "subsets";
  out["files"] = static_cast<int64_t>(files.size());
  out["trajectories"] = trajectories;
  out["falls"] = falls;
  out["fall_rate"] = double(falls) / trajectories;
  // null when fewer than 2 trajectories of every sample stood.
  out["without_falls"] = standing_values.empty() ? nlohmann::json() : Spread(standing_values, standing_sizes);
  return out;
}

void RunMatch(const MatchOptions& options) {
  options.Check();
  formats::Artifact trajectories = formats::ReadArtifact(options.trajectories, "trajectories");
  // csi-rollout and csi-sim2sim record the dataset their policy trained on, as its run gave it.
  std::string dataset_path = options.dataset;
  if (dataset_path.empty()) {
    dataset_path = trajectories.meta().value("dataset", std::string());
    if (dataset_path.empty()) throw core::UsageError("'" + options.trajectories + "' records no dataset", "pass --dataset");
    if (!std::filesystem::is_regular_file(dataset_path)) {
      throw core::InputError("the dataset '" + dataset_path + "' that '" + options.trajectories + "' records does not exist",
                             "pass --dataset where it is now");
    }
  }
  formats::Artifact dataset = formats::ReadArtifact(dataset_path, "dataset");
  std::string robot = options.robot;
  if (robot.empty()) {
    // The robot the rollouts ran (the mounted H1 of a fixed-base policy), else the dataset's.
    robot = robot::RecordedRobotPath(dataset.meta().value("robot", std::string()), trajectories.meta().value("robot_config", std::string()));
  }
  nlohmann::json metrics = MatchMetrics(trajectories, dataset, robot, {ParseDistance(options.distance), options.motion});
  core::LogInfo("coverage entropy ", metrics["coverage"]["normalized_entropy"].get<double>(), ", accuracy ",
                metrics["accuracy"].get<double>(), " (", options.distance, " distance), fall rate ",
                metrics["motion"]["fall_rate"].get<double>());
  for (const auto& skill : metrics["motion"]["skills"]) {
    const auto &p = skill["policy"], &r = skill["reference"];
    core::LogInfo(skill["name"].get<std::string>(), ": forward ", p["forward"].get<double>(), " (ref ",
                  r["forward"].get<double>(), ") m/s, lateral ", p["lateral"].get<double>(), " (",
                  r["lateral"].get<double>(), "), yaw ", p["yaw_rate"].get<double>(), " (", r["yaw_rate"].get<double>(),
                  ") rad/s", skill["passed"].get<bool>() ? "" : "  <- off");
  }
  if (!options.plots.empty()) {
    std::vector<std::string> names = metrics["label_names"];
    charts::WritePng(options.plots + "_coverage.png",
                     charts::BarChart(names, metrics["coverage"]["fractions"], "skill coverage"));
    charts::WritePng(options.plots + "_confusion.png",
                     charts::Heatmap(names, metrics["confusion"], "confusion", "commanded", "matched"));
    if (metrics.contains("transitions")) {
      charts::WritePng(options.plots + "_transitions.png",
                       charts::Heatmap(names, metrics["transitions"]["matrix"], "transitions", "from", "to"));
    }
  }
  core::WriteFileAtomically(options.output, metrics.dump(2) + "\n");
  std::printf("%s\n", options.output.c_str());
}

void RunApd(const ApdOptions& options) {
  options.Check();
  std::vector<formats::Artifact> files;
  for (const std::string& path : options.trajectories) files.push_back(formats::ReadArtifact(path, "trajectories"));
  nlohmann::json metrics = ApdMetrics(files, options.samplings, options.sample_size, options.seed);
  const nlohmann::json& standing = metrics["without_falls"];
  core::LogInfo("APD ", metrics["apd_mean"].get<double>(), " +- ", metrics["apd_std"].get<double>(), " over ",
                metrics["protocol"].get<std::string>(), "; without falls ",
                standing.is_null() ? std::string("-") : std::to_string(standing["apd_mean"].get<double>()),
                "; fall rate ", metrics["fall_rate"].get<double>());
  core::WriteFileAtomically(options.output, metrics.dump(2) + "\n");
  std::printf("%s\n", options.output.c_str());
}

}  // namespace csi::eval
