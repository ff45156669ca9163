#include "eval/locomotion_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"
#include "eval/evaluate.h"
#include "formats/artifact.h"

namespace csi::eval {
namespace {

bool IsGaitTest(const std::string& key) { return key.rfind("gait", 0) == 0; }

// csi-match's gait tests of a skill (none for a stationary skill or with the tests off).
bool GaitPassed(const nlohmann::json& ok) {
  for (const auto& [key, value] : ok.items()) {
    if (IsGaitTest(key) && !value.get<bool>()) return false;
  }
  return true;
}

// Whether a skill moves at its references' rates (and drift), whatever its gait.
bool RatesPassed(const nlohmann::json& skill) {
  if (GaitPassed(skill["ok"])) return skill["passed"].get<bool>();
  for (const auto& [key, value] : skill["ok"].items()) {
    if (!IsGaitTest(key) && !value.get<bool>()) return false;
  }
  return true;
}

std::string Margin(const nlohmann::json& margin, const char* before, const char* after) {
  if (!margin.is_number()) return "";
  char text[48];
  std::snprintf(text, sizeof text, "%s margin %+.2f%s", before, margin.get<double>(), after);
  return text;
}

void PrintSkill(const nlohmann::json& s) {
  const nlohmann::json &p = s["policy"], &r = s["reference"], &g = s["gait"];
  std::string extra;
  char text[160];
  if (s["drift_m"].is_number()) {
    std::snprintf(text, sizeof text, ", drift %.2f m", s["drift_m"].get<double>());
    extra += text;
  }
  if (g.is_object() && g["amplitude"]["ratio"].is_number()) {
    std::snprintf(text, sizeof text, ", swing x%.2f at %.1f (%.1f) /s", g["amplitude"]["ratio"].get<double>(),
                  g["cycles_per_s"]["policy"].get<double>(), g["cycles_per_s"]["reference"].get<double>());
    extra += text;
  }
  std::string failed;
  for (const auto& [key, value] : s["motion_ok"].items()) {
    if (!value.get<bool>()) failed += (failed.empty() ? "" : ", ") + key;
  }
  if (!failed.empty()) extra += " [" + failed + "]";
  const bool ok = s["row_passed"].get<bool>() && s["motion_passed"].get<bool>();
  std::printf("  %-16s matched %.2f  forward %+.2f (%+.2f)  lateral %+.2f (%+.2f)  yaw %+.2f (%+.2f)%s%s  %s\n",
              s["name"].get<std::string>().c_str(), s["matched"].get<double>(), p["forward"].get<double>(),
              r["forward"].get<double>(), p["lateral"].get<double>(), r["lateral"].get<double>(),
              p["yaw_rate"].get<double>(), r["yaw_rate"].get<double>(), extra.c_str(),
              Margin(s["margin"], ",", "").c_str(), ok ? "ok" : "FAIL");
}

}  // namespace

double ChanceBound(int trajectories, int skills, double quantile) {
  const double p = 1.0 / skills;
  double total = 0.0;
  for (int c = 0; c <= trajectories; ++c) {
    // C(N, c) p^c (1 - p)^(N - c) through logarithms: exact enough, no overflow for large N.
    total += std::exp(std::lgamma(trajectories + 1.0) - std::lgamma(c + 1.0) - std::lgamma(trajectories - c + 1.0) +
                      c * std::log(p) + (trajectories - c) * std::log1p(-p));
    if (total >= quantile - 1e-12) return double(c) / trajectories;
  }
  return 1.0;
}

FallCount CountFalls(const std::string& path) {
  const formats::Artifact trajectories = formats::ReadArtifact(path, "trajectories");
  const std::vector<bool> fell = FellTrajectories(trajectories);
  FallCount count{static_cast<int>(std::count(fell.begin(), fell.end(), true)), static_cast<int>(fell.size()),
                  std::filesystem::absolute(path).string(),
                  trajectories.meta().value("label_names", nlohmann::json::array())};
  return count;
}

nlohmann::json LocomotionVerdict(const nlohmann::json& m, const std::string& source, bool control,
                                 const FallCount* fall_count) {
  if (fall_count && fall_count->label_names != m.value("label_names", nlohmann::json())) {
    throw core::FormatError("the falls rollout '" + fall_count->source + "' has the skills " +
                                fall_count->label_names.dump() + ", the metrics '" + source + "' " +
                                m.value("label_names", nlohmann::json()).dump(),
                            "roll out the checkpoint the metrics measured, on its dataset");
  }
  nlohmann::json summary;
  try {
    const nlohmann::json &names = m.at("label_names"), &confusion = m.at("confusion"), &motion = m.at("motion");
    const int trajectories = m.at("trajectories").get<int>();
    if (trajectories < 1 || names.empty()) {
      throw core::FormatError(std::to_string(trajectories) + " trajectories of " + std::to_string(names.size()) + " skills");
    }
    nlohmann::json skills = nlohmann::json::array();
    bool rows = true, rates = true, gait = true;
    double lowest_row = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < names.size(); ++i) {
      const nlohmann::json& s = motion.at("skills").at(i);
      const double matched = confusion.at(i).at(i).get<double>();
      skills.push_back({{"name", names[i]}, {"matched", matched}, {"row_passed", matched >= kCheckRow},
                        {"policy", s.at("policy")}, {"reference", s.at("reference")}, {"motion_ok", s.at("ok")},
                        {"motion_passed", s.at("passed")}, {"drift_m", s.value("drift_m", nlohmann::json())},
                        {"fall_rate", s.at("fall_rate")}, {"margin", s.value("margin", nlohmann::json())},
                        {"gait", s.value("gait", nlohmann::json())}});
      rows = rows && matched >= kCheckRow;
      lowest_row = std::min(lowest_row, matched);
      rates = rates && RatesPassed(s);
      gait = gait && GaitPassed(s.at("ok"));
    }
    const double accuracy = m.at("accuracy").get<double>(), matched_falls = motion.at("fall_rate").get<double>();
    const double falls =
        fall_count ? static_cast<double>(fall_count->falls) / fall_count->trajectories : matched_falls;
    nlohmann::json fall_rate = {{"value", falls}, {"threshold", kCheckFalls}, {"passed", falls < kCheckFalls}};
    if (fall_count) {
      fall_rate.update({{"falls", fall_count->falls}, {"trajectories", fall_count->trajectories},
                        {"rollout", fall_count->source}, {"matched_rollout", matched_falls}});
    }
    const nlohmann::json& tolerance = motion.at("tolerance");
    nlohmann::json criteria = {
        {"accuracy", {{"value", accuracy}, {"threshold", kCheckAccuracy}, {"passed", accuracy >= kCheckAccuracy}}},
        {"every_row", {{"value", lowest_row}, {"threshold", kCheckRow}, {"passed", rows}}},
        {"fall_rate", fall_rate},
        // margin: how far inside its tolerances the closest skill moves (csi-match's; 0 the edge)
        {"motion", {{"passed", rates}, {"margin", motion.value("margin", nlohmann::json())}}},
        {"gait",
         {{"passed", gait}, {"amplitude", tolerance.value("gait_amplitude", nlohmann::json())},
          {"cadence", tolerance.value("gait_cadence", nlohmann::json())}}}};
    bool passed = true;
    for (const auto& [key, c] : criteria.items()) passed = passed && c["passed"].get<bool>();
    summary = {{"coverage", source}, {"distance", m.value("distance", "?")}, {"passed", passed},
               {"criteria", criteria}, {"skills", skills}, {"tolerance", tolerance}};
    if (control) {
      const double bound = ChanceBound(trajectories, static_cast<int>(names.size()));
      summary["control"] = {{"accuracy", accuracy}, {"chance", 1.0 / names.size()}, {"bound", bound},
                            {"quantile", kControlQuantile}, {"trajectories", trajectories},
                            {"passed", accuracy <= bound + 1e-12}};
      summary["passed"] = summary["control"]["passed"];
    }
  } catch (const nlohmann::json::exception& e) {
    throw core::FormatError("cannot read csi-match metrics from '" + source + "': " + e.what(),
                            "give the coverage.json that csi-match wrote for a random-label rollout");
  } catch (const core::FormatError& e) {
    throw core::FormatError("cannot read csi-match metrics from '" + source + "': " + e.what(),
                            "give the coverage.json that csi-match wrote for a random-label rollout");
  }
  return summary;
}

nlohmann::json SeedsVerdict(const std::vector<std::pair<long, std::string>>& summaries, int required) {
  const int n = static_cast<int>(summaries.size());
  if (required <= 0) required = (2 * n + 2) / 3;  // two thirds, rounded up
  nlohmann::json seeds = nlohmann::json::array(), per_skill = nlohmann::json::array();
  int passed = 0;
  for (const auto& [seed, path] : summaries) {
    if (!core::FileExists(path)) {
      seeds.push_back({{"seed", seed}, {"passed", false}, {"summary", path}, {"error", "no summary: the run did not finish"}});
      continue;
    }
    const nlohmann::json s = core::ParseJson(core::ReadFile(path), path);
    nlohmann::json skills = nlohmann::json::array();
    try {
      for (const auto& k : s.at("skills")) {
        skills.push_back({{"name", k.at("name")}, {"matched", k.at("matched")}, {"margin", k.value("margin", nlohmann::json())},
                          {"passed", k.at("row_passed").get<bool>() && k.at("motion_passed").get<bool>()},
                          {"gait", k.value("gait", nlohmann::json())}});
      }
      seeds.push_back({{"seed", seed}, {"passed", s.at("passed")}, {"summary", path}, {"criteria", s.at("criteria")},
                       {"skills", skills}});
    } catch (const nlohmann::json::exception& e) {
      throw core::FormatError("'" + path + "' is not a check's summary.json: " + e.what(), "give csi-check's summaries");
    }
    passed += seeds.back()["passed"].get<bool>();
  }
  const nlohmann::json* names = nullptr;
  for (const auto& s : seeds) {
    if (s.contains("skills")) names = &s["skills"];
  }
  for (size_t i = 0; names && i < names->size(); ++i) {
    int skill_passed = 0;
    nlohmann::json smallest;
    for (const auto& s : seeds) {
      if (!s.contains("skills") || i >= s["skills"].size()) continue;
      const nlohmann::json& k = s["skills"][i];
      skill_passed += k["passed"].get<bool>();
      if (k["margin"].is_number() && (smallest.is_null() || k["margin"].get<double>() < smallest.get<double>())) {
        smallest = k["margin"];
      }
    }
    per_skill.push_back({{"name", (*names)[i]["name"]}, {"passed_seeds", skill_passed}, {"smallest_margin", smallest}});
  }
  return {{"seeds", seeds}, {"passed_count", passed}, {"of", n}, {"required", required}, {"passed", passed >= required},
          {"skills", per_skill}};
}

void CheckOptions::Register(CLI::App& app) {
  app.add_option("coverage", coverage, "csi-match's metrics .json of a random-label rollout");
  app.add_option("--falls", falls,
                 "csi-rollout trajectories .npz of the same checkpoint whose fall rate the falls criterion judges "
                 "(the pipelines: 600 trajectories; default: the matched rollout's)");
  app.add_option("--seeds", seeds, "SEED=SUMMARY pairs instead: the verdict over seeds (seeds.json)");
  app.add_option("-o,--output", output, "summary.json (or seeds.json) to write")->required();
  app.add_flag("--enforce", enforce, "exit 1 when the verdict is failed");
  app.add_flag("--control", control, "judge a label-blind control run: passes at no more than chance accuracy");
  app.add_option("--required", required, "with --seeds: the seeds that must pass (0: two thirds, rounded up)");
}

void CheckOptions::Check() const {
  if (coverage.empty() == seeds.empty()) {
    throw core::UsageError("give either a coverage.json or --seeds SEED=SUMMARY ...", "see csi-check --help");
  }
  if (output.size() < 5 || output.substr(output.size() - 5) != ".json") {
    throw core::UsageError("output '" + output + "' must end in .json");
  }
  if (required < 0) throw core::UsageError("--required " + std::to_string(required) + " must be >= 0");
  if (!falls.empty() && coverage.empty()) {
    throw core::UsageError("--falls " + falls + " needs a coverage.json to judge", "--falls goes with one check, not --seeds");
  }
}

void RunCheck(const CheckOptions& options) {
  options.Check();
  nlohmann::json verdict;
  if (!options.seeds.empty()) {
    std::vector<std::pair<long, std::string>> summaries;
    for (const std::string& pair : options.seeds) {
      const size_t eq = pair.find('=');
      char* end = nullptr;
      const long seed = eq == std::string::npos ? 0 : std::strtol(pair.c_str(), &end, 10);
      if (eq == std::string::npos || end != pair.c_str() + eq || eq == 0) {
        throw core::UsageError("--seeds '" + pair + "' is not SEED=SUMMARY", "e.g. --seeds 62=out/seed_62/summary.json");
      }
      summaries.push_back({seed, pair.substr(eq + 1)});
    }
    verdict = SeedsVerdict(summaries, options.required);
    for (const auto& s : verdict["seeds"]) {
      std::string why;
      if (s.contains("error")) {
        why = " " + s["error"].get<std::string>();
      } else if (!s["passed"].get<bool>()) {
        for (const auto& [key, c] : s["criteria"].items()) {
          if (!c["passed"].get<bool>()) why += (why.empty() ? " failed: " : ", ") + key;
        }
      }
      std::printf("  seed %ld: %s%s\n", s["seed"].get<long>(), s["passed"].get<bool>() ? "passed" : "FAILED", why.c_str());
    }
    std::printf("recipe %s: %d of %d seeds (needs %d)\n", verdict["passed"].get<bool>() ? "passed" : "FAILED",
                verdict["passed_count"].get<int>(), verdict["of"].get<int>(), verdict["required"].get<int>());
  } else {
    const std::string source = std::filesystem::absolute(options.coverage).string();
    FallCount falls;
    if (!options.falls.empty()) falls = CountFalls(options.falls);
    verdict = LocomotionVerdict(core::ParseJson(core::ReadFile(options.coverage), options.coverage), source,
                                options.control, options.falls.empty() ? nullptr : &falls);
    const nlohmann::json& c = verdict["criteria"];
    const std::string of = options.falls.empty() ? "" : " of " + std::to_string(falls.trajectories) + " trajectories";
    std::printf("accuracy %.3f (>= %g), fall rate %.3f%s (< %g), %s distance\n", c["accuracy"]["value"].get<double>(),
                kCheckAccuracy, c["fall_rate"]["value"].get<double>(), of.c_str(), kCheckFalls,
                verdict["distance"].get<std::string>().c_str());
    for (const auto& s : verdict["skills"]) PrintSkill(s);
    if (options.control) {
      const nlohmann::json& k = verdict["control"];
      std::printf("control (label input zeroed): accuracy %.3f, chance %.3f, at most %.3f for %d trajectories (p %g): %s\n",
                  k["accuracy"].get<double>(), k["chance"].get<double>(), k["bound"].get<double>(),
                  k["trajectories"].get<int>(), k["quantile"].get<double>(),
                  k["passed"].get<bool>() ? "passed" : "FAILED: the policy tells the skills apart without their label");
    } else {
      std::printf("learning check %s%s\n", verdict["passed"].get<bool>() ? "passed" : "FAILED",
                  Margin(c["motion"]["margin"], " (motion", ")").c_str());
    }
  }
  // Written once the report is printed: a metrics file whose values the report cannot read (a
  // rate that is a list) fails before any output exists.
  core::WriteFileAtomically(options.output, verdict.dump(2) + "\n");
  std::fflush(stdout);
  if (options.enforce && !verdict["passed"].get<bool>()) {
    throw core::FailureError(std::string(options.seeds.empty() ? "the check" : "the recipe") + " failed (" +
                                 options.output + ")",
                             "the lines above say which criterion and skill");
  }
}

}  // namespace csi::eval
