// The paper's claims judged from hand-built metrics: each verdict follows the numbers, a rival
// that was not run is named, and APD is judged without falls where both runs have it.
#include <gtest/gtest.h>

#include <cmath>

#include "report/claims.h"

namespace csi::report {
namespace {

nlohmann::json Metrics(double entropy, std::vector<std::vector<double>> transitions, double apd, double apd_standing) {
  nlohmann::json run;
  run["coverage"] = {{"coverage", {{"normalized_entropy", entropy}}}, {"label_names", {"a", "b", "c"}}};
  run["transitions"] = {{"transitions", {{"matrix", transitions}}}};
  run["apd"] = {{"apd_mean", apd}, {"without_falls", {{"apd_mean", apd_standing}}}};
  return run;
}

const std::vector<std::vector<double>> kEven = {{0, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 0.5, 0}};
const std::vector<std::vector<double>> kOneWay = {{0, 1, 0}, {1, 0, 0}, {0.5, 0.5, 0}};

TEST(Claims, TransitionBalanceIsOneWhenEveryPairIsEquallyLikely) {
  EXPECT_NEAR(TransitionBalance({{"transitions", {{"matrix", kEven}}}}), 1.0, 1e-12);
  // Cells 1, 1, 0.5, 0.5 of 6: p = 1/3, 1/3, 1/6, 1/6; H / log 6.
  const double h = -(2 * (1.0 / 3) * std::log(1.0 / 3) + 2 * (1.0 / 6) * std::log(1.0 / 6));
  EXPECT_NEAR(TransitionBalance({{"transitions", {{"matrix", kOneWay}}}}), h / std::log(6.0), 1e-12);
  EXPECT_TRUE(std::isnan(TransitionBalance(nlohmann::json::object())));
}

TEST(Claims, VerdictsFollowTheNumbers) {
  nlohmann::json metrics;
  metrics["csi"] = Metrics(0.9, kEven, 10, 9);
  metrics["baseline-i"] = Metrics(0.8, kOneWay, 12, 11);
  metrics["baseline-ii"] = Metrics(0.95, kOneWay, 8, 10);  // its APD over all trajectories is below CSI's, without falls above
  metrics["camp"] = Metrics(0.7, kOneWay, 5, 5);
  std::vector<ClaimVerdict> v = CheckClaims(metrics);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].verdict, "agrees");  // 0.9 above baseline-i 0.8 and camp 0.7 (baseline-ii is not in this claim)
  EXPECT_NE(v[0].evidence.find("not measured: calm"), std::string::npos) << v[0].evidence;
  EXPECT_EQ(v[1].verdict, "agrees");
  // APD: CSI 10 above Baseline-II's 8 over all trajectories, but 9 below 10 without falls: judged without.
  EXPECT_EQ(v[2].verdict, "disagrees");
  EXPECT_NE(v[2].evidence.find("APD without falls"), std::string::npos) << v[2].evidence;
  metrics["camp"]["coverage"]["coverage"]["normalized_entropy"] = 0.91;
  EXPECT_EQ(CheckClaims(metrics)[0].verdict, "disagrees");
}

TEST(Claims, NothingToCompareIsNotMeasured) {
  nlohmann::json metrics;
  metrics["csi"] = Metrics(0.9, kEven, 10, 9);
  for (const ClaimVerdict& v : CheckClaims(metrics)) EXPECT_EQ(v.verdict, "not measured") << v.claim;
  nlohmann::json no_csi;
  no_csi["camp"] = Metrics(0.9, kEven, 10, 9);
  EXPECT_EQ(CheckClaims(no_csi)[0].evidence, "no coverage entropy of csi");
  // Older apd.json without without_falls: judged over all trajectories.
  metrics["baseline-ii"] = Metrics(0.5, kOneWay, 8, 0);
  metrics["baseline-ii"]["apd"].erase("without_falls");
  EXPECT_EQ(CheckClaims(metrics)[2].verdict, "agrees");
  EXPECT_EQ(CheckClaims(metrics)[2].evidence.rfind("APD: ", 0), 0u);
}

}  // namespace
}  // namespace csi::report
