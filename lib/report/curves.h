// csi-curves: a run directory's learning curves as one PNG, from log.csv (per iteration: the
// reward terms, D outputs, episode length, penalty scale) and, when the run evaluated itself
// (csi-train --eval_trajectories), eval.csv (per checkpoint: accuracy, fall rate, per-skill
// matched share). Curves are drawn against env steps. Given several run directories, one figure
// compares them instead, each run a series named by its seed (config.json) or its directory.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace csi::report {

// A CSV of numbers with a header row: columns by name, in file order. Empty cells are NaN.
struct CsvTable {
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> values;
  size_t rows() const { return values.empty() ? 0 : values.begin()->second.size(); }
};
// FormatError naming the file and line on a ragged row or a cell that is no number.
CsvTable ReadCsvTable(const std::string& path);

struct CurvesOptions {
  std::string run_dir;
  // Further run directories: with any, one figure comparing the runs (seeds of a check), a
  // series per run in each panel (accuracy, falls, motion margin, style reward, episode length).
  std::vector<std::string> more_runs;
  // A comparison's series names, one per run in order; empty: RunLabels' defaults.
  std::vector<std::string> labels;
  std::string output;  // .png
  void Register(CLI::App& app);
  void Check() const;
};

// The series name of each run of a comparison (run_dir, then more_runs): the options' labels
// where given, else "seed N" from each run's config.json, else (no seed, or seeds that repeat:
// an ablation) its directory's name, or its parent's where it is the pipelines' `run`.
std::vector<std::string> RunLabels(const CurvesOptions& options);

void RunCurves(const CurvesOptions& options);

}  // namespace csi::report
