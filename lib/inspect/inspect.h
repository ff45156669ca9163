// csi-inspect: human-readable summaries of robots and artifacts, and validation.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace csi::inspect {

struct Options {
  std::string path;                        // ROBOT.urdf, ROBOT.yaml, FILE.npz or a mocap file
  std::vector<std::string> package_paths;  // for package:// URIs of a URDF
  bool validate = false;                   // exit 4 when the file has any problem
  bool skip_meshes = false;                // do not load mesh files (faster; no geometry bounds)
  std::string robot;                       // --validate of an artifact: its robot's yaml (default: shipped)
  // Mocap files: the file's units and axes (a skeleton map gives them for retargeting).
  // (0 / empty: found from the data through the shipped map that fits, motion/source_frame.h).
  double units_m = 0.0;
  std::string up_axis;
  std::string forward_axis;
  std::string asf;
  // --validate of a checkpoint: reads the .pt itself (its tensors against the header, every value
  // finite). Set by csi-inspect's main to policy::LoadCheckpoint, so that this module needs no
  // libtorch; unset, only the sidecar is checked.
  std::function<void(const std::string& archive)> verify_checkpoint;

  void Register(CLI::App& app);
  void Check() const;
};

// Prints the summary on stdout; throws core errors (docs/errors.md, exit codes).
void Run(const Options& options);

}  // namespace csi::inspect
