// csi-label: a skill manifest -> a labelled `dataset` artifact.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "formats/artifact.h"

namespace csi::skills {

struct Options {
  std::string manifest;                    // skill manifest .yaml
  std::string output;                      // dataset .npz
  std::string data_dir = "data/external";  // what {data_dir} in sources expands to
  std::string suggest_captions;            // cmu_index.csv: captions for clips named by CMU trial
  std::vector<std::string> package_paths;  // for the robot's package:// URIs

  void Register(CLI::App& app);
  void Check() const;
};

// Builds the dataset in memory (tests call this); Run writes it.
formats::Artifact BuildDataset(const Options& options);
void Run(const Options& options);

}  // namespace csi::skills
