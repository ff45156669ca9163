// Tracks from files: motion, dataset and trajectories artifacts (robot geometry) and mocap
// clips (stick figures).
#pragma once

#include <string>
#include <vector>

#include "render/scene.h"

namespace csi::render {

struct InputOptions {
  std::string robot;                       // robot yaml; default data/robots/NAME/NAME.yaml from meta
  std::vector<std::string> package_paths;
  int clip = -1;                           // dataset: one clip (-1: all, in sequence)
  std::vector<int> trajectories = {0};     // trajectories: which, shown one after another
  // trajectories: instead of indices, which ones the file's own labels say: "each_skill" (the
  // first commanded each skill, in skill order) or "switch_chain" (for each skill the first that
  // switches from it to the next, the last to the first); empty: `trajectories`.
  std::string play;
  std::string map;                         // mocap: a skeleton map gives units and axes
  double units_m = 0.0;                    // mocap without a map
  std::string up_axis = "+y", forward_axis = "+z";
};

// Throws InputError / FormatError / UsageError with the offending value.
Track LoadTrack(const std::string& path, const InputOptions& options);

}  // namespace csi::render
