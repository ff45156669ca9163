#include "report/report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"
#include "core/version.h"
#include "report/claims.h"
#include "formats/artifact.h"

namespace csi::report {
namespace fs = std::filesystem;

void ReportOptions::Register(CLI::App& app) {
  app.add_option("--run", runs, "METHOD=DIR with coverage.json, transitions.json, apd.json (repeat per method)")->required();
  app.add_option("--title", title, "report title (the task)");
  app.add_option("--paper_task", paper_task, "H-Locomotion, H-WalkStyle, Q-Locomotion or H-Interaction: the paper's APD beside ours");
  app.add_option("-o,--output", output, "report .md to write")->required();
  app.add_option("--json", json, "metrics .json to write (default: the report with .json)");
  app.add_option("--extra", extra, "NAME=FILE: a further section (Markdown or JSON), e.g. a language command");
}

void ReportOptions::Check() const {
  if (output.size() < 3 || output.substr(output.size() - 3) != ".md") throw core::UsageError("output '" + output + "' must end in .md");
  for (const auto& list : {runs, extra}) {
    for (const std::string& r : list) {
      if (r.find('=') == std::string::npos || r.front() == '=' || r.back() == '=') {
        throw core::UsageError("'" + r + "' is not NAME=PATH", "e.g. --run csi=exp/h_locomotion/csi");
      }
    }
  }
  if (!paper_task.empty() && PaperApd(paper_task).empty()) {
    throw core::UsageError("--paper_task '" + paper_task + "' is not one of the paper's tasks",
                           "H-Locomotion, H-WalkStyle, Q-Locomotion or H-Interaction");
  }
}

std::map<std::string, double> PaperApd(const std::string& task) {
  // "Skill diversity of different methods" (the paper's APD table; H-WalkStyle is its H-MultiWalk).
  static const std::map<std::string, std::map<std::string, double>> kTable = {
      {"H-Locomotion", {{"camp", 1542.61}, {"calm", 1392.18}, {"baseline-i", 1634.51}, {"baseline-ii", 1582.40}, {"csi", 1743.63}}},
      {"H-WalkStyle", {{"camp", 2023.37}, {"calm", 2334.03}, {"baseline-i", 1951.50}, {"baseline-ii", 2249.88}, {"csi", 2377.82}}},
      {"Q-Locomotion", {{"camp", 1716.21}, {"calm", 1486.08}, {"baseline-i", 1397.09}, {"baseline-ii", 1724.76}, {"csi", 1952.63}}},
      {"H-Interaction", {{"camp", 1629.36}, {"calm", 1790.76}, {"baseline-i", 1794.07}, {"baseline-ii", 1775.34}, {"csi", 1796.92}}},
  };
  auto it = kTable.find(task);
  return it == kTable.end() ? std::map<std::string, double>{} : it->second;
}

namespace {

nlohmann::json ReadJson(const std::string& path) {
  nlohmann::json j = core::ParseJson(core::ReadFile(path), path);
  if (!j.is_object()) throw core::FormatError(path + ": not a JSON object", "was it written by csi-match / csi-apd?");
  return j;
}

std::string Fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

std::pair<std::string, std::string> Split(const std::string& s) {
  const size_t eq = s.find('=');
  return {s.substr(0, eq), s.substr(eq + 1)};
}

}  // namespace

nlohmann::json LoadRunMetrics(const std::string& dir) {
  if (!fs::is_directory(dir)) throw core::InputError("run directory '" + dir + "' not found", "run the task's pipeline first");
  nlohmann::json out = nlohmann::json::object();
  for (const char* name : {"coverage", "transitions", "apd"}) {
    const std::string path = dir + "/" + name + ".json";
    if (core::FileExists(path)) out[name] = ReadJson(path);
  }
  if (out.empty()) throw core::InputError("'" + dir + "' holds none of coverage.json, transitions.json, apd.json");
  if (out.contains("coverage") && (!out["coverage"].contains("coverage") || !out["coverage"].contains("label_names"))) {
    throw core::FormatError(dir + "/coverage.json: no coverage or label_names (not csi-match output)");
  }
  if (out.contains("apd") && !out["apd"].contains("apd_mean")) throw core::FormatError(dir + "/apd.json: no apd_mean (not csi-apd output)");
  return out;
}

std::string RenderReport(const ReportOptions& options, const std::vector<std::pair<std::string, std::string>>& runs,
                         const nlohmann::json& metrics, const std::string& report_dir) {
  const std::map<std::string, double> paper = PaperApd(options.paper_task);
  std::ostringstream md;
  md << "# " << options.title << "\n\n";
  md << "Written by csi-report " << core::kVersion << ". Accuracy: share of trajectories whose matched skill (csi-match) is "
        "the commanded one; coverage entropy: normalised entropy of the matched skills (1 = every skill equally often); "
        "transitions: ordered skill pairs (c1 -> c2) that a switch rollout performs, of all L(L-1); APD: average pairwise "
        "distance of trajectories (csi-apd), mean +- std over samples (separate rollouts, or random subsets of one: "
        "the protocol beside the value); without falls: the same over the trajectories that never fell, so that "
        "falling buys no diversity; falls: share of trajectories that terminated.\n\n";
  // The matching protocol behind the accuracies: csi-match's distance (files before it say
  // "standardized": true/false).
  std::set<std::string> protocols;
  for (const auto& [method, dir] : runs) {
    if (!metrics[method].contains("coverage")) continue;
    const auto& c = metrics[method]["coverage"];
    protocols.insert(c.contains("distance")  ? c["distance"].get<std::string>()
                     : c.value("standardized", false) ? "standardized"
                                                       : "raw");
  }
  if (!protocols.empty()) {
    md << "Matching protocol: ";
    for (auto it = protocols.begin(); it != protocols.end(); ++it) md << (it == protocols.begin() ? "" : " and ") << *it;
    md << " distance (csi-match --distance)" << (protocols.size() > 1 ? "; the runs differ, so their accuracies do not compare" : "")
       << ".\n\n";
  }
  md << "| method | accuracy | falls | coverage entropy | skills covered | transitions | APD | APD without falls |"
     << (paper.empty() ? "" : " paper APD |") << "\n";
  md << "|---|---|---|---|---|---|---|---|" << (paper.empty() ? "" : "---|") << "\n";
  auto dash = std::string("-");
  for (const auto& [method, dir] : runs) {
    const nlohmann::json& m = metrics[method];
    std::string accuracy = dash, falls = dash, entropy = dash, covered = dash, transitions = dash, apd = dash,
                standing = dash;
    if (m.contains("coverage")) {
      const auto& c = m["coverage"];
      if (c.contains("accuracy") && c["accuracy"].is_number()) accuracy = Fixed(100.0 * c["accuracy"].get<double>(), 1) + " %";
      entropy = Fixed(c["coverage"].value("normalized_entropy", 0.0), 3);
      if (c["coverage"].contains("without_falls")) {
        entropy += " (" + Fixed(c["coverage"]["without_falls"].value("normalized_entropy", 0.0), 3) + " without falls)";
      }
      if (c.contains("motion")) falls = Fixed(100.0 * c["motion"].value("fall_rate", 0.0), 1) + " %";
      int n = 0, total = 0;
      for (const auto& f : c["coverage"]["fractions"]) {
        n += f.get<double>() > 0 ? 1 : 0;
        ++total;
      }
      covered = std::to_string(n) + " / " + std::to_string(total);
    }
    if (m.contains("transitions") && m["transitions"].contains("transitions")) {
      const auto& t = m["transitions"]["transitions"];
      transitions = std::to_string(t.value("occurring", 0)) + " / " + std::to_string(t.value("possible", 0));
    }
    if (m.contains("apd")) {
      const nlohmann::json& a = m["apd"];
      apd = Fixed(a["apd_mean"].get<double>(), 2) + " +- " + Fixed(a.value("apd_std", 0.0), 2);
      if (a.contains("protocol")) apd += " (" + a["protocol"].get<std::string>() + ")";
      if (a.contains("without_falls") && a["without_falls"].is_object()) {
        const nlohmann::json& w = a["without_falls"];
        standing = Fixed(w.value("apd_mean", 0.0), 2) + " +- " + Fixed(w.value("apd_std", 0.0), 2);
      }
    }
    md << "| " << method << " | " << accuracy << " | " << falls << " | " << entropy << " | " << covered << " | " << transitions
       << " | " << apd << " | " << standing << " |";
    if (!paper.empty()) md << " " << (paper.count(method) ? Fixed(paper.at(method), 2) : dash) << " |";
    md << "\n";
  }
  if (!paper.empty()) {
    md << "\nPaper APD: the paper's table of skill diversity for " << options.paper_task
       << " (Isaac Gym, 2e9 environment steps); ours come from this run's budget, so compare the order of the methods "
          "more than the values.\n";
  }
  // The paper's claims, judged from these numbers (report/claims.h).
  md << "\n## The paper's claims against these numbers\n\n| claim | verdict | evidence |\n|---|---|---|\n";
  for (const ClaimVerdict& v : CheckClaims(metrics)) md << "| " << v.claim << " | " << v.verdict << " | " << v.evidence << " |\n";
  // Per-skill coverage, skills as rows.
  std::vector<std::string> names;
  for (const auto& [method, dir] : runs) {
    if (metrics[method].contains("coverage")) {
      names = metrics[method]["coverage"]["label_names"].get<std::vector<std::string>>();
      break;
    }
  }
  if (!names.empty()) {
    md << "\n## Coverage by skill (share of trajectories matched to each skill)\n\n| skill |";
    for (const auto& r : runs) md << " " << r.first << " |";
    md << "\n|---|";
    for (size_t k = 0; k < runs.size(); ++k) md << "---|";
    md << "\n";
    for (size_t s = 0; s < names.size(); ++s) {
      md << "| " << names[s] << " |";
      for (const auto& [method, dir] : runs) {
        const nlohmann::json& m = metrics[method];
        if (m.contains("coverage") && s < m["coverage"]["coverage"]["fractions"].size()) {
          md << " " << Fixed(m["coverage"]["coverage"]["fractions"][s].get<double>(), 3) << " |";
        } else {
          md << " - |";
        }
      }
      md << "\n";
    }
  }
  // Whether each skill moves as its references do (csi-match's motion check).
  for (const auto& [method, dir] : runs) {
    const nlohmann::json& m = metrics[method];
    if (!m.contains("coverage") || !m["coverage"].contains("motion")) continue;
    const auto& motion = m["coverage"]["motion"];
    md << "\n## Motion by skill: " << method << "\n\nMean root velocity in the heading frame (forward, lateral, m/s) "
       << "and yaw rate (rad/s) under each commanded skill, policy against its reference clips; within "
       << Fixed(100.0 * motion["tolerance"].value("relative", 0.25), 0) << " % or "
       << Fixed(motion["tolerance"].value("speed_m_s", 0.1), 2) << " m/s / "
       << Fixed(motion["tolerance"].value("yaw_rate_rad_s", 0.1), 2) << " rad/s; drift: a stationary skill's mean "
       << "largest distance from its start (at most " << Fixed(motion["tolerance"].value("stand_radius_m", 0.3), 2)
       << " m). Fall rate " << Fixed(100.0 * motion.value("fall_rate", 0.0), 1) << " %. Margin: how far inside "
       << "those tolerances the skill moves (1 on its references, 0 on the edge, negative outside).\n\n";
    md << "| skill | forward | lateral | yaw rate | drift | falls | margin | passed |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& skill : motion["skills"]) {
      const auto &p = skill["policy"], &r = skill["reference"];
      auto cell = [&](const char* key, const char* ok) {
        return Fixed(p[key].get<double>(), 2) + " (" + Fixed(r[key].get<double>(), 2) + ")" +
               (skill["ok"].value(ok, true) ? "" : " !");
      };
      const std::string drift = skill["drift_m"].is_number() ? Fixed(skill["drift_m"].get<double>(), 2) + " m" : dash;
      md << "| " << skill.value("name", std::string()) << " | " << cell("forward", "forward") << " | "
         << cell("lateral", "lateral") << " | " << cell("yaw_rate", "yaw_rate") << " | " << drift
         << (skill["ok"].value("drift", true) ? "" : " !") << " | " << Fixed(100.0 * skill.value("fall_rate", 0.0), 1)
         << " % | " << (skill.value("margin", nlohmann::json()).is_number() ? Fixed(skill["margin"].get<double>(), 2) : dash)
         << " | " << (skill.value("passed", false) ? "yes" : "no") << " |\n";
    }
  }
  for (const char* kind : {"coverage", "transitions"}) {
    bool heading = false;
    for (const auto& [method, dir] : runs) {
      const std::string png = dir + "/" + kind + "_" + kind + ".png";
      if (!core::FileExists(png)) continue;
      if (!heading) md << "\n## " << (std::string(kind) == "coverage" ? "Coverage" : "Transition probabilities") << "\n\n";
      heading = true;
      md << "**" << method << "**\n\n![" << method << " " << kind << "](" << fs::relative(png, report_dir).string() << ")\n\n";
    }
  }
  for (const std::string& e : options.extra) {
    auto [name, path] = Split(e);
    md << "\n## " << name << "\n\n";
    if (path.size() > 4 && path.substr(path.size() - 4) == ".npz") {
      // A csi-command rollout: its commands and the skills they selected.
      formats::Artifact a = formats::ReadArtifact(path, "trajectories");
      const nlohmann::json commands = a.meta().value("commands", nlohmann::json::array());
      if (commands.empty()) throw core::FormatError(path + ": no commands in its meta (not written by csi-command)");
      md << "Backend: " << a.meta().value("language_backend", std::string("?")) << ". Video: `"
         << fs::relative(path.substr(0, path.size() - 4) + ".mp4", report_dir).string() << "`.\n\n";
      md << "| time (s) | step | command | skill | confidence |\n|---|---|---|---|---|\n";
      for (const auto& c : commands) {
        md << "| " << Fixed(c.value("time_s", 0.0), 2) << " | " << c.value("step", 0) << " | " << c.value("text", std::string())
           << " | " << c.value("name", std::string()) << " | " << Fixed(c.value("confidence", 0.0), 3) << " |\n";
      }
      continue;
    }
    const std::string text = core::ReadFile(path);
    if (path.size() > 5 && path.substr(path.size() - 5) == ".json") md << "```json\n" << text << (text.back() == '\n' ? "" : "\n") << "```\n";
    else md << text << "\n";
  }
  return md.str();
}

void RunReport(const ReportOptions& options) {
  options.Check();
  std::vector<std::pair<std::string, std::string>> runs;
  nlohmann::json metrics = nlohmann::json::object();
  for (const std::string& r : options.runs) {
    auto [method, dir] = Split(r);
    if (metrics.contains(method)) throw core::UsageError("method '" + method + "' is given twice");
    metrics[method] = LoadRunMetrics(dir);
    runs.emplace_back(method, dir);
  }
  for (const std::string& e : options.extra) {
    const std::string path = Split(e).second;
    if (!core::FileExists(path)) throw core::InputError("--extra file '" + path + "' not found");
  }
  const std::string report_dir = fs::absolute(options.output).parent_path().string();
  std::string md = RenderReport(options, runs, metrics, report_dir);
  std::string json_path = options.json.empty() ? options.output.substr(0, options.output.size() - 3) + ".json" : options.json;
  nlohmann::json summary = {{"title", options.title}, {"paper_task", options.paper_task}, {"methods", metrics},
                            {"claims", ToJson(CheckClaims(metrics))}};
  if (!options.paper_task.empty()) summary["paper_apd"] = PaperApd(options.paper_task);
  core::WriteFileAtomically(json_path, summary.dump(2) + "\n");
  core::WriteFileAtomically(options.output, md);
  std::printf("%s\n", options.output.c_str());
}

}  // namespace csi::report
