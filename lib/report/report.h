// csi-report: the metrics of every method of one task (csi-match coverage and transitions,
// csi-apd) in a Markdown report with the paper's tables and figures, beside the paper's
// published APD numbers, plus a JSON with every number.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace csi::report {

struct ReportOptions {
  // NAME=DIR: DIR holds coverage.json (csi-match of a random-label rollout), transitions.json
  // (csi-match of a switch rollout), apd.json (csi-apd) and the plots coverage_*.png,
  // transitions_*.png; a file that is absent shows as "-".
  std::vector<std::string> runs;
  std::string title = "csi report";
  std::string paper_task;  // H-Locomotion, H-WalkStyle, Q-Locomotion, H-Interaction: adds the paper's APD
  std::string output;      // report .md
  std::string json;        // every number (default: the report's path with .json)
  std::vector<std::string> extra;  // NAME=FILE: further Markdown or JSON sections (e.g. a language command)

  void Register(CLI::App& app);
  void Check() const;
};

// The paper's Table (skill diversity, APD) by task and method; empty when not published.
std::map<std::string, double> PaperApd(const std::string& task);

// The numbers of one run directory: {"coverage": ..., "transitions": ..., "apd": ...}.
nlohmann::json LoadRunMetrics(const std::string& dir);

// The Markdown text; image links relative to `report_dir`.
std::string RenderReport(const ReportOptions& options, const std::vector<std::pair<std::string, std::string>>& runs,
                         const nlohmann::json& metrics, const std::string& report_dir);

void RunReport(const ReportOptions& options);

}  // namespace csi::report
