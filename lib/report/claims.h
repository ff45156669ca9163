// The paper's claims about every task, checked against our metrics by csi-report: CSI covers
// the skills more evenly than Baseline-I, CAMP and CALM (coverage figure); its transitions are
// more balanced (transition matrices); its APD is above Baseline-II's (diversity table, the
// paper's argument for L_WD). Each gets a verdict from the JSON, never by hand.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace csi::report {

struct ClaimVerdict {
  std::string claim;
  std::string verdict;   // "agrees", "disagrees" or "not measured"
  std::string evidence;  // the numbers behind it, or what is missing
};

// How evenly a switch rollout's transitions spread: the normalised entropy of the L(L-1)
// off-diagonal cells of csi-match's row-normalised transition matrix (each row's shares of
// going from that skill to each other one, renormalised over all rows): 1 when every ordered
// pair occurs equally often, 0 when one does or none. NaN without a matrix.
double TransitionBalance(const nlohmann::json& transitions_metrics);

// metrics: method -> LoadRunMetrics (report.h). APD is judged without fallen trajectories where
// both runs report it (a method that falls buys no diversity), else over all.
std::vector<ClaimVerdict> CheckClaims(const nlohmann::json& metrics);

nlohmann::json ToJson(const std::vector<ClaimVerdict>& verdicts);

}  // namespace csi::report
