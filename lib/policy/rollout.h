// csi-rollout: trajectories of a trained policy under a label schedule, in discriminator states.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "formats/artifact.h"

namespace csi::policy {

struct RolloutOptions {
  std::string checkpoint;        // checkpoint_N.pt (its .json sidecar beside it)
  std::string dataset;           // reference starts; default: the checkpoint's dataset
  std::string robot;             // default: data/robots/NAME/NAME.yaml of the checkpoint's robot
  std::string output;            // trajectories .npz
  int num_trajectories = 2000;
  int steps = 200;
  // random: one uniform label per trajectory; switch: label c1 for the first half, c2 after, all
  // ordered pairs evenly; list: --labels in turn; each: every skill in turn (trajectory k: k mod L).
  std::string schedule = "random";
  std::vector<int> labels;
  bool stochastic = false;       // sample actions instead of the mean
  bool default_start = false;    // every trajectory from the default pose (no reference starts)
  int batch = 256;               // environments stepped together
  int threads = 2;
  uint64_t seed = 1;

  void Register(CLI::App& app);
  // The options every trajectory writer shares (all but --checkpoint and --stochastic):
  // csi-sim2sim registers these.
  void RegisterTrajectoryOptions(CLI::App& app);
  void Check() const;
};

// The trajectories artifact (states, commanded labels, terminations, seeds) in memory, under
// options.schedule.
formats::Artifact Rollout(const RolloutOptions& options);

// Before every step, fills the commanded label (0..num_labels-1, the checkpoint's) of each
// environment of the batch that starts at trajectory `first`; labels arrive holding the
// previous step's. Returning false ends the trajectories at `step` (only when they all fit in
// one batch). Language commands use this.
using LabelSchedule = std::function<bool(int64_t first, int64_t step, int num_labels, std::vector<int>* labels)>;
formats::Artifact Rollout(const RolloutOptions& options, const LabelSchedule& schedule);
void RunRollout(const RolloutOptions& options);

// The schedule of options.schedule (random, switch, list, each) as a LabelSchedule.
LabelSchedule OptionsSchedule(const RolloutOptions& options);

}  // namespace csi::policy
