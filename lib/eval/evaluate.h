// csi-match (skill coverage, commanded-vs-matched confusion, transition matrices) and csi-apd
// (average pairwise distance) over a trajectories artifact and its dataset.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "eval/skill_motion.h"
#include "formats/artifact.h"

namespace csi::eval {

// How transitions are compared. Standardised: every feature divided by its standard deviation
// over the reference transitions, so that each counts alike; raw: the paper's squared distance,
// where the widest-ranging features (joint velocities, in rad/s) decide and a low-velocity
// clip such as standing becomes every slow trajectory's neighbour.
// Grouped (the default): each feature group of s (h, R_r, v_r, w_r, q, qd, p_ee) over the root
// mean square of its features' standard deviations, so that no group outweighs another by its
// units while within a group the features that vary most lead.
enum class Distance { kGrouped, kStandardized, kRaw };
Distance ParseDistance(const std::string& name);  // "grouped", "standardized" or "raw"; UsageError otherwise
std::string DistanceName(Distance distance);

struct MatchProtocol {
  Distance distance = Distance::kGrouped;
  MotionTolerance motion;
};

struct MatchOptions {
  std::string trajectories, dataset, robot;
  std::string output;         // metrics .json
  std::string plots;          // PNG prefix: PREFIX_coverage.png, PREFIX_confusion.png, PREFIX_transitions.png
  std::string distance = "grouped";
  MotionTolerance motion;
  void Register(CLI::App& app);
  void Check() const;
};

struct ApdOptions {
  std::vector<std::string> trajectories;
  std::string output;
  int samplings = 10;
  int sample_size = 0;  // trajectories per sampling; 0: all of them
  uint64_t seed = 1;
  void Register(CLI::App& app);
  void Check() const;
};

// The metrics (everything csi-match writes: coverage, confusion, accuracy, transitions, the
// protocol, and each skill's motion against its references); tests call it on hand-built
// artifacts.
nlohmann::json MatchMetrics(const formats::Artifact& trajectories, const formats::Artifact& dataset,
                            const std::string& robot_path, const MatchProtocol& protocol = {});
// APD of trajectories [N, T, ds]: the mean over i != j of ||tau_i - tau_j|| of a sample, then the
// mean and std over samples. One file: `samplings` random subsets of `sample_size` (0: all) of it
// (protocol "subsets"); several (rollouts of one policy with different seeds): one sample per
// file (protocol "files"). {apd_mean, apd_std, samplings, sample_sizes, protocol, files,
// trajectories, falls, fall_rate, without_falls: the same over each sample's trajectories that
// never terminated, null when fewer than 2 stood}. FormatError on a file of fewer than 2
// trajectories or of another trajectory shape.
nlohmann::json ApdMetrics(const std::vector<formats::Artifact>& files, int samplings, int sample_size, uint64_t seed);

// Per trajectory of a csi-rollout file: whether it fell (terminated at any step).
std::vector<bool> FellTrajectories(const formats::Artifact& trajectories);

void RunMatch(const MatchOptions& options);
void RunApd(const ApdOptions& options);

}  // namespace csi::eval
