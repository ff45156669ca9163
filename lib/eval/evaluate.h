// csi-match (skill coverage, commanded-vs-matched confusion, transition matrices) and csi-apd
// (average pairwise distance) over a trajectories artifact and its dataset.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include <CLI/CLI.hpp>

#include "formats/artifact.h"

namespace csi::eval {

struct MatchOptions {
  std::string trajectories, dataset, robot;
  std::string output;        // metrics .json
  std::string plots;         // PNG prefix: PREFIX_coverage.png, PREFIX_confusion.png, PREFIX_transitions.png
  bool standardize = false;  // per-feature standardised distances instead of the paper's raw ones
  void Register(CLI::App& app);
  void Check() const;
};

struct ApdOptions {
  std::string trajectories, output;
  int samplings = 10;
  int sample_size = 0;  // trajectories per sampling; 0: all of them
  uint64_t seed = 1;
  void Register(CLI::App& app);
  void Check() const;
};

// The metrics (everything csi-match writes); tests call it on hand-built artifacts.
nlohmann::json MatchMetrics(const formats::Artifact& trajectories, const formats::Artifact& dataset,
                            const std::string& robot_path, bool standardize);
// APD of trajectories [N, T, ds]: mean over i != j of ||tau_i - tau_j||, over `samplings` random
// subsets of `sample_size`; {mean, std, samplings}.
nlohmann::json ApdMetrics(const formats::Artifact& trajectories, int samplings, int sample_size, uint64_t seed);

void RunMatch(const MatchOptions& options);
void RunApd(const ApdOptions& options);

}  // namespace csi::eval
