// csi-match and csi-apd on hand-built trajectories with known answers.
#include <gtest/gtest.h>

#include "core/error.h"
#include "eval/evaluate.h"
#include "rl/env/reference.h"
#include "skills/label.h"
#include "test_util.h"

namespace csi::eval {
namespace {

const std::string kRobot = csi::testing::SourcePath("data/robots/bruce/bruce.yaml");

formats::Artifact Dataset() {
  static formats::Artifact dataset = [] {
    skills::Options options;
    options.manifest = csi::testing::SourcePath("data/skills/demo_bruce.yaml");
    options.output = "unused.npz";
    return skills::BuildDataset(options);
  }();
  return dataset;
}

// Trajectories whose states are reference frames: `plan[i]` lists (clip, commanded label) per half.
formats::Artifact Trajectories(const std::vector<std::pair<int, int>>& first, const std::vector<std::pair<int, int>>& second,
                               int steps = 40) {
  robot::Robot robot = robot::LoadRobot(kRobot, {}, false);
  rl::ReferenceMotions refs(robot, Dataset());
  const int ds = rl::DiscriminatorStateSize(robot);
  const int64_t n = static_cast<int64_t>(first.size());
  std::vector<float> states(n * steps * ds);
  std::vector<int32_t> labels(n * steps);
  for (int64_t i = 0; i < n; ++i) {
    for (int t = 0; t < steps; ++t) {
      auto [clip, label] = t < steps / 2 ? first[i] : second[i];
      const auto& c = refs.clips()[clip];
      int frame = c.start + (t % (c.length - 1));
      rl::DiscriminatorState(robot, refs.frames()[frame], &states[(i * steps + t) * ds]);
      labels[i * steps + t] = label;
    }
  }
  formats::Artifact a("trajectories");
  a.meta()["robot"] = "bruce";
  a.meta()["fps"] = 50;
  a.meta()["state_layout"] = rl::StateLayout(robot);
  a.meta()["label_names"] = refs.label_names();
  a.Set("states", formats::Array::From<float>({n, steps, ds}, states));
  a.Set("labels", formats::Array::From<int32_t>({n, steps}, labels));
  a.Set("terminated", formats::Array::From<bool>({n, steps}, std::vector<bool>(n * steps, false)));
  a.Set("seeds", formats::Array::From<uint64_t>({n}, std::vector<uint64_t>(n, 1)));
  return a;
}

TEST(Match, ATrajectoryCopiedFromClipKMatchesClipK) {
  // demo_bruce: clips 0..3 with labels 0..3 (walk, march, stand, turn).
  std::vector<std::pair<int, int>> plan = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {1, 1}};
  nlohmann::json m = MatchMetrics(Trajectories(plan, plan), Dataset(), kRobot, false);
  EXPECT_EQ(m["accuracy"], 1.0);
  EXPECT_EQ(m["coverage"]["counts"], nlohmann::json::array({1.0, 2.0, 1.0, 1.0}));
  EXPECT_NEAR(m["coverage"]["normalized_entropy"].get<double>(), 0.9609, 1e-3);  // fractions .2 .4 .2 .2
  EXPECT_FALSE(m.contains("transitions"));
  // Commanded wrongly: the confusion matrix says so.
  std::vector<std::pair<int, int>> wrong = {{0, 1}, {0, 1}};
  nlohmann::json w = MatchMetrics(Trajectories(wrong, wrong), Dataset(), kRobot, true);
  EXPECT_EQ(w["accuracy"], 0.0);
  EXPECT_EQ(w["confusion"][1][0], 1.0);
}

TEST(Match, SwitchesGiveTheConstructedTransitionMatrix) {
  std::vector<std::pair<int, int>> first = {{0, 0}, {0, 0}, {1, 1}, {2, 2}}, second = {{1, 1}, {2, 2}, {0, 0}, {3, 3}};
  nlohmann::json m = MatchMetrics(Trajectories(first, second), Dataset(), kRobot, false);
  ASSERT_TRUE(m.contains("transitions"));
  const auto& t = m["transitions"]["matrix"];
  EXPECT_EQ(t[0][1], 0.5);
  EXPECT_EQ(t[0][2], 0.5);
  EXPECT_EQ(t[1][0], 1.0);
  EXPECT_EQ(t[2][3], 1.0);
  EXPECT_EQ(m["transitions"]["occurring"], 4);
  EXPECT_EQ(m["transitions"]["possible"], 12);
}

TEST(Match, BadInputsAreFormatErrors) {
  std::vector<std::pair<int, int>> plan = {{0, 0}};
  formats::Artifact t = Trajectories(plan, plan);
  t.meta()["robot"] = "h1";
  EXPECT_THROW(MatchMetrics(t, Dataset(), kRobot, false), core::FormatError);  // dataset of another robot
  formats::Artifact narrow("trajectories");
  narrow.meta() = Trajectories(plan, plan).meta();
  narrow.Set("states", formats::Array::From<float>({1, 2, 3}, std::vector<float>(6, 0.f)));
  narrow.Set("labels", formats::Array::From<int32_t>({1, 2}, {0, 0}));
  narrow.Set("terminated", formats::Array::From<bool>({1, 2}, {false, false}));
  narrow.Set("seeds", formats::Array::From<uint64_t>({1}, {1}));
  EXPECT_THROW(MatchMetrics(narrow, Dataset(), kRobot, false), core::FormatError);  // mismatched state layout
}

TEST(Apd, IdenticalTrajectoriesGiveZeroAndTwoKnownOnesTheirDistance) {
  formats::Artifact same("trajectories");
  same.meta() = {{"robot", "x"}, {"fps", 50}, {"state_layout", nlohmann::json::array()}, {"label_names", {"a"}}};
  same.meta()["state_layout"] = {{{"name", "h"}, {"offset", 0}, {"size", 2}}};
  same.Set("states", formats::Array::From<float>({3, 4, 2}, std::vector<float>(24, 1.5f)));
  same.Set("labels", formats::Array::From<int32_t>({3, 4}, std::vector<int32_t>(12, 0)));
  same.Set("terminated", formats::Array::From<bool>({3, 4}, std::vector<bool>(12, false)));
  same.Set("seeds", formats::Array::From<uint64_t>({3}, {1, 2, 3}));
  EXPECT_NEAR(ApdMetrics(same, 10, 0, 1)["apd_mean"].get<double>(), 0.0, 1e-9);
  // Two trajectories whose every state differs by (3, 4): distance 5 per step, sqrt(T) * 5 in all.
  std::vector<float> two(2 * 4 * 2, 0.0f);
  for (int t = 0; t < 4; ++t) {
    two[(4 + t) * 2] = 3;
    two[(4 + t) * 2 + 1] = 4;
  }
  formats::Artifact pair = same;
  pair.Set("states", formats::Array::From<float>({2, 4, 2}, two));
  pair.Set("labels", formats::Array::From<int32_t>({2, 4}, std::vector<int32_t>(8, 0)));
  pair.Set("terminated", formats::Array::From<bool>({2, 4}, std::vector<bool>(8, false)));
  pair.Set("seeds", formats::Array::From<uint64_t>({2}, {1, 2}));
  nlohmann::json apd = ApdMetrics(pair, 3, 0, 1);
  EXPECT_NEAR(apd["apd_mean"].get<double>(), 5.0 * 2.0, 1e-6);
  EXPECT_NEAR(apd["apd_std"].get<double>(), 0.0, 1e-9);
  formats::Artifact one = same;
  one.Set("states", formats::Array::From<float>({1, 4, 2}, std::vector<float>(8, 0.f)));
  EXPECT_THROW(ApdMetrics(one, 1, 0, 1), core::FormatError);
}

}  // namespace
}  // namespace csi::eval
