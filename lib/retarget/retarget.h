// csi-retarget: a mocap clip -> a robot `motion` artifact through a skeleton map.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "motion/spacetime_ik.h"

namespace csi::retarget {

struct Options {
  std::string input;                       // .bvh, .fbx or .amc
  std::string robot;                       // robot .yaml (or .urdf with its .yaml beside it)
  std::string map = "auto";                // skeleton map .yaml, auto (motion/map_choice.h) or infer (map_inference.h)
  std::string write_map;                   // also write the map used, for review
  std::string output;                      // motion .npz
  std::vector<std::string> package_paths;  // for the robot's package:// URIs
  std::string asf;                         // ASF of an AMC input (default SUBJECT.asf beside it)
  double fps = 50.0;                       // output rate; 50 Hz is the policy rate
  double start_s = 0.0;                    // crop start, s
  double end_s = -1.0;                     // crop end, s (negative: to the end)
  motion::SpacetimeOptions spacetime;      // iterations and contact thresholds of the humanoid solve
  bool accept_quality_warnings = false;    // write despite failed quality gates (marked in meta.json)
  std::string amp_json;                    // also write AMP_for_hardware's JSON (61 values a frame)
  std::string motion_imitation_json;       // also write motion_imitation's JSON (19 values a frame)

  void Register(CLI::App& app);
  void Check() const;
};

void Run(const Options& options);

}  // namespace csi::retarget
