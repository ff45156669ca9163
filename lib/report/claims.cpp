#include "report/claims.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

namespace csi::report {
namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

std::string Number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.3f", v);
  return buffer;
}

double CoverageEntropy(const nlohmann::json& run) {
  if (!run.contains("coverage")) return kMissing;
  return run["coverage"]["coverage"].value("normalized_entropy", kMissing);
}

double Balance(const nlohmann::json& run) {
  return run.contains("transitions") ? TransitionBalance(run["transitions"]) : kMissing;
}

// CSI's value above each rival's that was measured; "not measured" without CSI's or any rival's.
ClaimVerdict Beats(const nlohmann::json& metrics, const std::string& claim, const std::vector<std::string>& rivals,
                   const std::string& what, const std::function<double(const nlohmann::json&)>& value) {
  ClaimVerdict v{claim, "not measured", ""};
  if (!metrics.contains("csi") || std::isnan(value(metrics["csi"]))) {
    v.evidence = "no " + what + " of csi";
    return v;
  }
  const double ours = value(metrics["csi"]);
  v.evidence = what + ": csi " + Number(ours);
  bool compared = false, all = true;
  std::string missing;
  for (const std::string& rival : rivals) {
    const double theirs = metrics.contains(rival) ? value(metrics[rival]) : kMissing;
    if (std::isnan(theirs)) {
      missing += (missing.empty() ? "" : ", ") + rival;
      continue;
    }
    compared = true;
    all = all && ours > theirs;
    v.evidence += ", " + rival + " " + Number(theirs);
  }
  if (!missing.empty()) v.evidence += "; not measured: " + missing;
  if (compared) v.verdict = all ? "agrees" : "disagrees";
  return v;
}

}  // namespace

double TransitionBalance(const nlohmann::json& transitions_metrics) {
  if (!transitions_metrics.contains("transitions") || !transitions_metrics["transitions"].contains("matrix")) return kMissing;
  const nlohmann::json& matrix = transitions_metrics["transitions"]["matrix"];
  const size_t labels = matrix.size();
  if (labels < 2) return kMissing;
  std::vector<double> cells;
  double total = 0;
  for (size_t a = 0; a < labels; ++a) {
    for (size_t b = 0; b < labels; ++b) {
      if (a == b) continue;
      cells.push_back(matrix[a][b].get<double>());
      total += cells.back();
    }
  }
  if (total <= 0) return 0.0;
  double entropy = 0;
  for (double c : cells)
    if (c > 0) entropy -= (c / total) * std::log(c / total);
  return entropy / std::log(static_cast<double>(cells.size()));
}

std::vector<ClaimVerdict> CheckClaims(const nlohmann::json& metrics) {
  std::vector<ClaimVerdict> out;
  out.push_back(Beats(metrics, "CSI covers the skills more evenly than Baseline-I, CAMP and CALM",
                      {"baseline-i", "camp", "calm"}, "coverage entropy", CoverageEntropy));
  out.push_back(Beats(metrics, "CSI's skill transitions are more balanced than the other methods'",
                      {"baseline-i", "baseline-ii", "camp", "calm"}, "transition balance", Balance));
  // APD without falls where both have it.
  const bool standing = metrics.contains("csi") && metrics.contains("baseline-ii") && metrics["csi"].contains("apd") &&
                        metrics["baseline-ii"].contains("apd") && metrics["csi"]["apd"].value("without_falls", nlohmann::json()).is_object() &&
                        metrics["baseline-ii"]["apd"].value("without_falls", nlohmann::json()).is_object();
  out.push_back(Beats(metrics, "CSI's skill diversity (APD) is above Baseline-II's", {"baseline-ii"},
                      standing ? "APD without falls" : "APD", [standing](const nlohmann::json& run) {
                        if (!run.contains("apd")) return kMissing;
                        const nlohmann::json& a = standing ? run["apd"]["without_falls"] : run["apd"];
                        return a.value("apd_mean", kMissing);
                      }));
  return out;
}

nlohmann::json ToJson(const std::vector<ClaimVerdict>& verdicts) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : verdicts) out.push_back({{"claim", v.claim}, {"verdict", v.verdict}, {"evidence", v.evidence}});
  return out;
}

}  // namespace csi::report
