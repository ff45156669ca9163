// csi-rollout: trajectories of a trained policy under a label schedule, in discriminator states.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "formats/artifact.h"

namespace csi::rl {

struct RolloutOptions {
  std::string checkpoint;        // checkpoint_N.pt (its .json sidecar beside it)
  std::string dataset;           // reference starts; default: the checkpoint's dataset
  std::string robot;             // default: data/robots/NAME/NAME.yaml of the checkpoint's robot
  std::string output;            // trajectories .npz
  int num_trajectories = 2000;
  int steps = 200;
  // random: one uniform label per trajectory; switch: label c1 for the first half, c2 after, all
  // ordered pairs evenly; list: --labels in turn.
  std::string schedule = "random";
  std::vector<int> labels;
  bool stochastic = false;       // sample actions instead of the mean
  int batch = 256;               // environments stepped together
  int threads = 2;
  uint64_t seed = 1;

  void Register(CLI::App& app);
  void Check() const;
};

// The trajectories artifact (states, commanded labels, terminations, seeds) in memory.
formats::Artifact Rollout(const RolloutOptions& options);
void RunRollout(const RolloutOptions& options);

}  // namespace csi::rl
