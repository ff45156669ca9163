#include "report/curves.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "charts/charts.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"
#include "core/log.h"

#include <nlohmann/json.hpp>

namespace csi::report {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

struct Series {
  std::string name;
  std::vector<double> x, y;
};

const cv::Scalar kColors[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214}, {189, 103, 148},
                              {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};

// One panel: every series against env steps, a shared y range, a legend.
cv::Mat Panel(const std::string& title, const std::vector<Series>& series, int width = 640, int height = 360) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 64, right = 16, top = 30, bottom = 40;
  cv::putText(img, title, {left, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (!std::isfinite(x0)) {
    cv::putText(img, "no data", {left + 10, height / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    return img;
  }
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 - y0 < 1e-9) {
    y0 -= 0.5;
    y1 += 0.5;
  }
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad;
  y1 += pad;
  auto px = [&](double x, double y) {
    return cv::Point(left + static_cast<int>((x - x0) / (x1 - x0) * (width - left - right)),
                     top + static_cast<int>((y1 - y) / (y1 - y0) * (height - top - bottom)));
  };
  cv::rectangle(img, {left, top}, {width - right, height - bottom}, {200, 200, 200});
  for (int k = 0; k <= 4; ++k) {
    const double y = y0 + (y1 - y0) * k / 4, x = x0 + (x1 - x0) * k / 4;
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", y);
    cv::putText(img, text, {4, px(x0, y).y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {80, 80, 80}, 1, cv::LINE_AA);
    std::snprintf(text, sizeof text, "%.2gM", x / 1e6);
    cv::putText(img, text, {px(x, y0).x - 12, height - bottom + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {80, 80, 80}, 1,
                cv::LINE_AA);
  }
  cv::putText(img, "env steps", {width / 2 - 30, height - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {80, 80, 80}, 1,
              cv::LINE_AA);
  for (size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    const cv::Scalar color = kColors[k % 10];
    for (size_t i = 1; i < s.x.size(); ++i) {
      if (std::isfinite(s.y[i - 1]) && std::isfinite(s.y[i])) {
        cv::line(img, px(s.x[i - 1], s.y[i - 1]), px(s.x[i], s.y[i]), color, 2, cv::LINE_AA);
      }
    }
    if (s.x.size() == 1 && std::isfinite(s.y[0])) cv::circle(img, px(s.x[0], s.y[0]), 3, color, cv::FILLED);
    const cv::Point legend(left + 8 + static_cast<int>(k / 6) * 180, top + 14 + static_cast<int>(k % 6) * 14);
    cv::line(img, legend + cv::Point(0, -4), legend + cv::Point(14, -4), color, 2);
    cv::putText(img, s.name.substr(0, 26), legend + cv::Point(18, 0), cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1,
                cv::LINE_AA);
  }
  return img;
}

// The series of `names` (those the table has) against its env_steps column.
std::vector<Series> Pick(const CsvTable& table, const std::vector<std::pair<std::string, std::string>>& names) {
  std::vector<Series> out;
  auto x = table.values.find("env_steps");
  if (x == table.values.end()) return out;
  for (const auto& [column, label] : names) {
    auto y = table.values.find(column);
    if (y != table.values.end()) out.push_back({label, x->second, y->second});
  }
  return out;
}

// The skill names of a run (any checkpoint sidecar has them); empty when none is there yet.
std::vector<std::string> SkillNames(const std::string& run_dir) {
  for (const auto& entry : fs::directory_iterator(run_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("checkpoint_", 0) != 0 || entry.path().extension() != ".json") continue;
    try {
      return core::ParseJson(core::ReadFile(entry.path().string()), entry.path().string()).at("label_names").get<std::vector<std::string>>();
    } catch (const std::exception&) {
      continue;  // a damaged sidecar: try the next, else plot indices
    }
  }
  return {};
}

// The run's reward weights (config.json), csi-train's defaults where it has none.
std::map<std::string, double> RewardWeights(const std::string& run_dir) {
  std::map<std::string, double> w = {{"w_style", 1.0}, {"w_joint_velocity", -1e-4}, {"w_energy", -2e-5},
                                     {"w_action_rate", -1e-2}, {"w_torque", -1e-4}};
  const std::string path = run_dir + "/config.json";
  if (!core::FileExists(path)) return w;
  try {
    const nlohmann::json options = core::ParseJson(core::ReadFile(path), path).at("options");
    for (auto& [key, value] : w) value = options.value(key, value);
  } catch (const std::exception&) {
    core::LogWarning(path, " is unreadable; plotting csi-train's default reward weights");
  }
  return w;
}

// Panels two to a row (a blank one filling an odd count), rows stacked: one figure.
cv::Mat Grid(std::vector<cv::Mat> panels) {
  if (panels.size() % 2) panels.push_back(cv::Mat(panels[0].rows, panels[0].cols, CV_8UC3, cv::Scalar(255, 255, 255)));
  std::vector<cv::Mat> rows;
  for (size_t i = 0; i < panels.size(); i += 2) {
    cv::Mat row;
    cv::hconcat(panels[i], panels[i + 1], row);
    rows.push_back(row);
  }
  cv::Mat image;
  cv::vconcat(rows, image);
  return image;
}

// A run directory's own name, or its parent's where it is the pipelines' `run`.
std::string DirectoryName(const std::string& run_dir) {
  fs::path dir = fs::path(run_dir).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  if (dir.filename() == "run" && dir.has_parent_path()) return dir.parent_path().filename().string() + "/run";
  return dir.filename().string();
}

// A run's name in a comparison: "seed N" from its config.json, else its directory's name.
std::string RunName(const std::string& run_dir) {
  const std::string path = run_dir + "/config.json";
  try {
    if (core::FileExists(path)) {
      const nlohmann::json options = core::ParseJson(core::ReadFile(path), path).at("options");
      if (options.contains("seed")) return "seed " + options["seed"].dump();
    }
  } catch (const std::exception&) {
  }
  return DirectoryName(run_dir);
}

}  // namespace

std::vector<std::string> RunLabels(const CurvesOptions& options) {
  if (!options.labels.empty()) return options.labels;
  std::vector<std::string> runs = {options.run_dir};
  runs.insert(runs.end(), options.more_runs.begin(), options.more_runs.end());
  std::vector<std::string> names;
  for (const std::string& dir : runs) names.push_back(RunName(dir));
  // Runs of one seed (an ablation) are told apart by their directories instead.
  if (std::set<std::string>(names.begin(), names.end()).size() < names.size()) {
    for (size_t r = 0; r < runs.size(); ++r) names[r] = DirectoryName(runs[r]);
  }
  return names;
}

CsvTable ReadCsvTable(const std::string& path) {
  std::istringstream in(core::ReadFile(path));
  CsvTable table;
  std::string line;
  if (!std::getline(in, line)) throw core::FormatError(path + " is empty", "a run writes its header at the start");
  table.columns = SplitCells(line);
  for (const auto& c : table.columns) table.values[c];
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<std::string> cells = SplitCells(line);
    if (cells.size() != table.columns.size()) {
      throw core::FormatError(path + ":" + std::to_string(number) + " has " + std::to_string(cells.size()) +
                                  " cells, the header " + std::to_string(table.columns.size()),
                              "the file was cut or edited; delete the broken line");
    }
    for (size_t c = 0; c < cells.size(); ++c) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!cells[c].empty()) {
        char* end = nullptr;
        v = std::strtod(cells[c].c_str(), &end);
        if (end == cells[c].c_str() || *end != '\0') {
          throw core::FormatError(path + ":" + std::to_string(number) + ": '" + cells[c] + "' in column '" +
                                      table.columns[c] + "' is not a number",
                                  "the file was cut or edited; delete the broken line");
        }
      }
      table.values[table.columns[c]].push_back(v);
    }
  }
  return table;
}

void CurvesOptions::Register(CLI::App& app) {
  app.add_option("run_dir", run_dir, "csi-train run directory (log.csv, eval.csv)")->required();
  app.add_option("more_runs", more_runs, "further run directories: one figure comparing all the runs");
  app.add_option("-o,--output", output, "PNG to write")->required();
  app.add_option("--labels", labels,
                 "series names of a comparison, one per run in order (default: each run's seed, or its directory where "
                 "seeds repeat)");
}

void CurvesOptions::Check() const {
  if (output.size() < 5 || output.substr(output.size() - 4) != ".png") throw core::UsageError("output must end in .png");
  if (!labels.empty() && labels.size() != more_runs.size() + 1) {
    throw core::UsageError(std::to_string(labels.size()) + " --labels for " + std::to_string(more_runs.size() + 1) + " runs",
                           "give one label per run directory, in order");
  }
  for (const std::string& dir : more_runs) {
    if (!core::FileExists(dir + "/log.csv")) {
      throw core::InputError("'" + dir + "' holds no log.csv", "give csi-train run directories");
    }
  }
  if (!core::FileExists(run_dir + "/log.csv")) {
    throw core::InputError("'" + run_dir + "' holds no log.csv", "give a csi-train run directory");
  }
}

namespace {

// Several runs side by side: per panel, each run's series of one column.
void CompareRuns(const CurvesOptions& options) {
  std::vector<std::string> runs = {options.run_dir};
  runs.insert(runs.end(), options.more_runs.begin(), options.more_runs.end());
  std::vector<CsvTable> logs, evals;
  for (const std::string& dir : runs) {
    logs.push_back(ReadCsvTable(dir + "/log.csv"));
    evals.push_back(core::FileExists(dir + "/eval.csv") ? ReadCsvTable(dir + "/eval.csv") : CsvTable{});
  }
  const std::vector<std::string> names = RunLabels(options);
  auto across = [&](const std::vector<CsvTable>& tables, const std::string& column, double floor) {
    std::vector<Series> out;
    for (size_t r = 0; r < tables.size(); ++r) {
      for (Series& s : Pick(tables[r], {{column, names[r]}})) {
        for (double& y : s.y) y = std::isfinite(y) ? std::max(y, floor) : y;
        out.push_back(std::move(s));
      }
    }
    return out;
  };
  const double none = -std::numeric_limits<double>::infinity();
  std::vector<cv::Mat> panels = {
      Panel("evaluation: commanded-skill accuracy", across(evals, "accuracy", none)),
      Panel("evaluation: fall rate", across(evals, "fall_rate", none)),
      Panel("evaluation: worst skill's motion margin (clipped at -1)", across(evals, "motion_margin", -1.0)),
      Panel("evaluation: every skill moving as its references (1: yes)", across(evals, "motion_passed", none)),
      Panel("style reward per step (unweighted)", across(logs, "reward_style", none)),
      Panel("episode length (steps)", across(logs, "episode_length", none))};
  charts::WritePng(options.output, Grid(panels));
  core::LogInfo(runs.size(), " runs compared");
  std::printf("%s\n", options.output.c_str());
}

}  // namespace

void RunCurves(const CurvesOptions& options) {
  options.Check();
  if (!options.more_runs.empty()) return CompareRuns(options);
  CsvTable log = ReadCsvTable(options.run_dir + "/log.csv");
  const std::vector<std::string> skills = SkillNames(options.run_dir);
  auto skill = [&](const std::string& index) {
    const size_t i = std::strtoul(index.c_str(), nullptr, 10);
    return i < skills.size() ? skills[i] : "skill " + index;
  };
  // What each term adds to the per-step reward: its weight, times the ramp for the penalties.
  const std::map<std::string, double> weights = RewardWeights(options.run_dir);
  std::vector<std::pair<std::string, std::string>> contributions = {{"weighted_style", "style"}};
  if (log.values.count("reward_style")) {
    const size_t rows = log.rows();
    auto column = [&](const std::string& c, double fallback) {
      auto it = log.values.find(c);
      return it != log.values.end() ? it->second : std::vector<double>(rows, fallback);
    };
    const std::vector<double> scale = column("penalty_scale", 1.0);
    log.values["weighted_style"] = column("reward_style", 0.0);
    for (double& v : log.values["weighted_style"]) v *= weights.at("w_style");
    for (const char* term : {"joint_velocity", "energy", "action_rate", "torque"}) {
      const std::vector<double> raw = column(std::string("reward_") + term, 0.0);
      std::vector<double>& out = log.values[std::string("weighted_") + term];
      out.resize(rows);
      for (size_t r = 0; r < rows; ++r) out[r] = weights.at(std::string("w_") + term) * scale[r] * raw[r];
      contributions.push_back({std::string("weighted_") + term, term});
    }
    // The warm starts log their own (faded) weights.
    for (auto [term, name] : {std::pair<std::string, const char*>{"skill_velocity", "skill velocity"},
                              {"tracking", "tracking"}}) {
      if (!log.values.count("reward_" + term) || !log.values.count("w_" + term)) continue;
      std::vector<double>& out = log.values["weighted_" + term];
      out.resize(rows);
      for (size_t r = 0; r < rows; ++r) out[r] = log.values["reward_" + term][r] * log.values["w_" + term][r];
      contributions.push_back({"weighted_" + term, name});
    }
  }
  std::vector<cv::Mat> panels;
  const bool evaluated = core::FileExists(options.run_dir + "/eval.csv");
  if (evaluated) {
    const CsvTable eval = ReadCsvTable(options.run_dir + "/eval.csv");
    panels.push_back(Panel("evaluation rollouts: accuracy, falls, coverage",
                           Pick(eval, {{"accuracy", "accuracy"}, {"fall_rate", "fall rate"},
                                       {"coverage_entropy", "coverage entropy"}, {"motion_passed", "motion passed"}})));
    std::vector<std::pair<std::string, std::string>> matched;
    for (const auto& c : eval.columns) {
      if (c.rfind("matched_", 0) == 0) matched.push_back({c, skill(c.substr(8))});
    }
    panels.push_back(Panel("per skill: share matched to the commanded skill", Pick(eval, matched)));
    if (eval.values.count("motion_margin")) {
      // Drawn from -1 up (a skill off by twice its tolerance): the early margins of -10 and
      // below would flatten the part that decides, around 0.
      std::vector<Series> margin = Pick(eval, {{"motion_margin", "motion margin"}});
      for (Series& series : margin) {
        for (double& y : series.y) y = std::isfinite(y) ? std::max(y, -1.0) : y;
      }
      panels.push_back(Panel("worst skill's motion margin (0: its tolerance's edge; clipped at -1)", margin));
    }
  }
  panels.push_back(Panel("reward per step, by term (weighted, ramp applied)", Pick(log, contributions)));
  panels.push_back(Panel("penalty ramp and warm-start weights",
                         Pick(log, {{"penalty_scale", "penalty scale"}, {"w_skill_velocity", "skill-velocity weight"},
                                    {"w_tracking", "tracking weight"}})));
  std::vector<std::pair<std::string, std::string>> d = {{"d_real", "D real"}, {"d_fake", "D fake"},
                                                        {"d_mismatched", "D mismatched"}};
  for (const auto& c : log.columns) {
    if (c.rfind("d_policy_skill_", 0) == 0) d.push_back({c, "D policy: " + skill(c.substr(15))});
  }
  panels.push_back(Panel("discriminator outputs", Pick(log, d)));
  panels.push_back(Panel("episode length (steps)", Pick(log, {{"episode_length", "episode length"}})));
  charts::WritePng(options.output, Grid(panels));
  core::LogInfo(log.rows(), " iterations", evaluated ? " and the evaluation rows" : "", " plotted");
  std::printf("%s\n", options.output.c_str());
}

}  // namespace csi::report
