// Reference starts drawn where episodes fall (csi-train --fall_start_share, ours). The check's
// falls come from a few hard starts, a canter frame at 3.6 m/s commanded to trot backward
// (docs/results.md), which the paper's uniform draw gives a policy a handful of times a run.
// After BeyondMimic's adaptive sampling (Liao et al. 2025): every clip is cut into bins of
// `bin_frames` frames; a bin and the skill commanded from it are a cell, whose fall rate moves
// by `smoothing` toward each of its episodes' outcomes (1 it ended by a termination, 0 it timed
// out); a draw picks a cell in proportion to its rate and a frame of its bin uniformly. A cell
// no episode has fallen from is never drawn: the share of starts Env draws the paper's way
// keeps every cell in training, and so its rate up to date. Each rank of a run on several
// processes keeps its own rates, from its own episodes.
#pragma once

#include <random>
#include <vector>

#include "features/reference.h"

namespace csi::env {

class FallStarts {
 public:
  FallStarts(const features::ReferenceMotions& references, int num_labels, int bin_frames, double smoothing = 0.1);

  int cells() const { return static_cast<int>(rates_.size()); }
  // An episode that started from reference frame `frame` (-1, the default pose: not counted)
  // under `label` ended, by a termination (`fell`) or its time limit.
  void Record(int frame, int label, bool fell);
  // A start: false (and nothing drawn) while no cell has a rate above 0. Reads only: the
  // environments draw in parallel between the trainer's Records.
  bool Draw(std::mt19937_64& rng, int* frame, int* label) const;

  const std::vector<double>& rates() const { return rates_; }  // [bins x labels], row-major
  // A resumed run's rates; FormatError when their count is not cells() (another dataset).
  void Restore(const std::vector<double>& rates);

 private:
  int num_labels_;
  double smoothing_;
  std::vector<int> bin_of_frame_;          // per reference frame
  std::vector<std::pair<int, int>> bins_;  // first frame, frames
  std::vector<double> rates_;
  double total_ = 0;
};

}  // namespace csi::env
