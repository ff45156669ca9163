// csi-match and csi-apd on hand-built trajectories with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.h"
#include "eval/evaluate.h"
#include "eval/locomotion_check.h"
#include "eval/matching.h"
#include "eval/skill_motion.h"
#include "features/reference.h"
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
// `edit` may change each state (ds floats) before it is stored.
formats::Artifact Trajectories(const std::vector<std::pair<int, int>>& first, const std::vector<std::pair<int, int>>& second,
                               int steps = 40, const std::function<void(float*)>& edit = nullptr) {
  robot::Robot robot = robot::LoadRobot(kRobot, {}, false);
  features::ReferenceMotions refs(robot, Dataset());
  const int ds = features::DiscriminatorStateSize(robot);
  const int64_t n = static_cast<int64_t>(first.size());
  std::vector<float> states(n * steps * ds);
  std::vector<int32_t> labels(n * steps);
  for (int64_t i = 0; i < n; ++i) {
    for (int t = 0; t < steps; ++t) {
      auto [clip, label] = t < steps / 2 ? first[i] : second[i];
      const auto& c = refs.clips()[clip];
      int frame = c.start + (t % (c.length - 1));
      features::DiscriminatorState(robot, refs.frames()[frame], &states[(i * steps + t) * ds]);
      if (edit) edit(&states[(i * steps + t) * ds]);
      labels[i * steps + t] = label;
    }
  }
  formats::Artifact a("trajectories");
  a.meta()["robot"] = "bruce";
  a.meta()["fps"] = 50;
  a.meta()["state_layout"] = features::StateLayout(robot);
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
  nlohmann::json m = MatchMetrics(Trajectories(plan, plan), Dataset(), kRobot, {Distance::kRaw});
  EXPECT_EQ(m["accuracy"], 1.0);
  EXPECT_EQ(m["coverage"]["counts"], nlohmann::json::array({1.0, 2.0, 1.0, 1.0}));
  EXPECT_NEAR(m["coverage"]["normalized_entropy"].get<double>(), 0.9609, 1e-3);  // fractions .2 .4 .2 .2
  EXPECT_FALSE(m.contains("transitions"));
  // Copies of the clips lie on their references: no feature group adds any distance.
  const nlohmann::json& groups = m["feature_groups"];
  ASSERT_EQ(groups["names"].size(), features::StateLayout(robot::LoadRobot(kRobot, {}, false)).size());
  for (const auto& skill : groups["distance_per_skill"]) {
    for (const auto& d : skill) EXPECT_NEAR(d.get<double>(), 0.0, 1e-6) << groups.dump();
  }
  // Commanded wrongly: the confusion matrix says so.
  std::vector<std::pair<int, int>> wrong = {{0, 1}, {0, 1}};
  nlohmann::json w = MatchMetrics(Trajectories(wrong, wrong), Dataset(), kRobot);
  EXPECT_EQ(w["accuracy"], 0.0);
  EXPECT_EQ(w["confusion"][1][0], 1.0);
  // A walk commanded as March matches its own walk clip: nothing to add either.
  for (const auto& d : w["feature_groups"]["distance_per_skill"][1]) EXPECT_NEAR(d.get<double>(), 0.0, 1e-6);
}

TEST(Match, CoverageWithoutFallsLeavesOutTrajectoriesThatFell) {
  // Walk, march, stand, turn, and a fallen march: coverage counts 1 2 1 1, without falls 1 1 1 1.
  std::vector<std::pair<int, int>> plan = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {1, 1}};
  formats::Artifact t = Trajectories(plan, plan);
  std::vector<bool> terminated(5 * 40, false);
  terminated[4 * 40 + 39] = true;
  t.Set("terminated", formats::Array::From<bool>({5, 40}, terminated));
  nlohmann::json c = MatchMetrics(t, Dataset(), kRobot, {Distance::kRaw})["coverage"];
  EXPECT_EQ(c["counts"], nlohmann::json::array({1.0, 2.0, 1.0, 1.0}));
  EXPECT_EQ(c["without_falls"]["counts"], nlohmann::json::array({1.0, 1.0, 1.0, 1.0}));
  EXPECT_EQ(c["without_falls"]["trajectories"], 4.0);
  EXPECT_NEAR(c["without_falls"]["normalized_entropy"].get<double>(), 1.0, 1e-9);
}

TEST(Match, SwitchesGiveTheConstructedTransitionMatrix) {
  std::vector<std::pair<int, int>> first = {{0, 0}, {0, 0}, {1, 1}, {2, 2}}, second = {{1, 1}, {2, 2}, {0, 0}, {3, 3}};
  nlohmann::json m = MatchMetrics(Trajectories(first, second), Dataset(), kRobot);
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
  EXPECT_THROW(MatchMetrics(t, Dataset(), kRobot), core::FormatError);  // dataset of another robot
  formats::Artifact narrow("trajectories");
  narrow.meta() = Trajectories(plan, plan).meta();
  narrow.Set("states", formats::Array::From<float>({1, 2, 3}, std::vector<float>(6, 0.f)));
  narrow.Set("labels", formats::Array::From<int32_t>({1, 2}, {0, 0}));
  narrow.Set("terminated", formats::Array::From<bool>({1, 2}, {false, false}));
  narrow.Set("seeds", formats::Array::From<uint64_t>({1}, {1}));
  EXPECT_THROW(MatchMetrics(narrow, Dataset(), kRobot), core::FormatError);  // mismatched state layout
}

// The probe's failure, built by hand: a walk whose joints move at a fifth of the clip's speed
// (a policy that walks, slowly) stays nearest the walk in every feature but the joint
// velocities, whose raw range outweighs the rest. Raw distance calls it Stand Still; the
// standardised default calls it Walk.
TEST(Match, StandardizedDistanceKnowsASlowWalkThatRawDistanceTakesForStanding) {
  robot::Robot robot = robot::LoadRobot(kRobot, {}, false);
  const nlohmann::json layout = features::StateLayout(robot);
  int qd = 0, size = 0;
  for (const auto& segment : layout) {
    if (segment["name"] == "qd") {
      qd = segment["offset"];
      size = segment["size"];
    }
  }
  auto slow = [&](float* s) {
    for (int k = qd; k < qd + size; ++k) s[k] *= 0.2f;
  };
  std::vector<std::pair<int, int>> plan = {{0, 0}, {0, 0}, {0, 0}};
  formats::Artifact walks = Trajectories(plan, plan, 40, slow);
  nlohmann::json raw = MatchMetrics(walks, Dataset(), kRobot, {Distance::kRaw});
  nlohmann::json standardized = MatchMetrics(walks, Dataset(), kRobot);
  const auto names = raw["label_names"].get<std::vector<std::string>>();
  EXPECT_EQ(names[2], "Stand Still");
  EXPECT_EQ(raw["confusion"][0][2], 1.0) << "raw distance should take the slow walk for Stand Still";
  EXPECT_EQ(standardized["confusion"][0][0], 1.0);
  EXPECT_EQ(standardized["distance"], "grouped");
  nlohmann::json per_feature = MatchMetrics(walks, Dataset(), kRobot, {Distance::kStandardized});
  EXPECT_EQ(per_feature["confusion"][0][0], 1.0);
  EXPECT_EQ(raw["distance"], "raw");
}

TEST(Match, GroupScalesAreTheRmsOfTheirFeaturesSpreads) {
  Matrix refs(2, 3);
  refs << -1, -3, 5, 1, 3, 5;  // spreads 1, 3, 0
  const Eigen::RowVectorXf scales = GroupScales(refs, {0, 0, 1});
  EXPECT_NEAR(scales[0], std::sqrt(5.0f), 1e-5);  // sqrt((1 + 9) / 2)
  EXPECT_NEAR(scales[1], std::sqrt(5.0f), 1e-5);
  EXPECT_NEAR(scales[2], 1e-3f, 1e-9);
}

TEST(Match, AFeatureTheReferencesKeepConstantDoesNotDominate) {
  // Column 0 varies (std 1); column 1 is constant in the references: its scale is floored at
  // a tenth of the median scale, not 1e-6.
  Matrix refs(4, 2);
  refs << -1, 5, 1, 5, -1, 5, 1, 5;
  const Eigen::RowVectorXf scales = FeatureScales(refs);
  EXPECT_NEAR(scales[0], 1.0f, 1e-6);
  EXPECT_NEAR(scales[1], 0.1f, 1e-6);
  // A query off by 0.01 in the constant feature still matches by the varying one.
  Matrix q(1, 2);
  q << 0.9f, 5.01f;
  Matrix r = refs;
  Standardize(refs, &q, &r);
  EXPECT_EQ(NearestRows(q, r)[0], 1);
}

TEST(SkillMotion, ReferenceCopiesMatchTheirClipsRatesAndReversedOnesFail) {
  // One trajectory per skill, each a copy of its clip: the policy's rates are the reference's.
  std::vector<std::pair<int, int>> plan = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  nlohmann::json m = MatchMetrics(Trajectories(plan, plan, 60), Dataset(), kRobot)["motion"];
  ASSERT_EQ(m["skills"].size(), 4u);
  const auto& walk = m["skills"][0];
  EXPECT_GT(walk["reference"]["forward"].get<double>(), 0.2);  // the demo walk goes forward
  EXPECT_TRUE(walk["passed"].get<bool>()) << walk.dump();
  EXPECT_TRUE(m["skills"][2]["stationary"].get<bool>()) << m["skills"][2].dump();  // Stand Still
  EXPECT_TRUE(m["skills"][3]["reference"]["yaw_rate"].get<double>() > 0.1);       // Turn Left turns left
  EXPECT_EQ(m["fall_rate"], 0.0);
  // Walking backwards and turning the other way: the wrong direction fails.
  robot::Robot robot = robot::LoadRobot(kRobot, {}, false);
  int v = 0, w = 0;
  for (const auto& segment : features::StateLayout(robot)) {
    if (segment["name"] == "v_r") v = segment["offset"];
    if (segment["name"] == "w_r") w = segment["offset"];
  }
  auto reversed = [&](float* s) {
    s[v] = -s[v];
    s[w + 2] = -s[w + 2];
  };
  nlohmann::json bad = MatchMetrics(Trajectories(plan, plan, 60, reversed), Dataset(), kRobot)["motion"];
  EXPECT_FALSE(bad["skills"][0]["ok"]["forward"].get<bool>());
  EXPECT_FALSE(bad["skills"][3]["ok"]["yaw_rate"].get<bool>());
  EXPECT_FALSE(bad["passed"].get<bool>());
  // The margins: a skill's is its rates' smallest, 1 - |p - r| / tolerance. The copies' rates are
  // near their clips' (after the settling steps, a part of the clip), so every skill's margin is
  // positive; reversed, the walk is off by about twice its speed, some eight tolerances.
  auto rates_margin = [](const nlohmann::json& skill) {
    double smallest = 1.0;
    for (const char* rate : {"forward", "lateral", "yaw_rate"}) {
      smallest = std::min(smallest, ToleranceMargin(skill["policy"][rate].get<double>(),
                                                    skill["reference"][rate].get<double>(), 0.25, 0.1));
    }
    return smallest;
  };
  EXPECT_NEAR(walk["margin"].get<double>(), rates_margin(walk), 1e-9) << walk.dump();
  EXPECT_GT(walk["margin"].get<double>(), 0.5) << walk.dump();
  EXPECT_GT(m["margin"].get<double>(), 0.0) << m.dump();
  EXPECT_NEAR(bad["skills"][0]["margin"].get<double>(), rates_margin(bad["skills"][0]), 1e-9);
  EXPECT_LT(bad["skills"][0]["margin"].get<double>(), -6.0) << bad["skills"][0].dump();
  EXPECT_LE(bad["margin"].get<double>(), bad["skills"][0]["margin"].get<double>());
}

TEST(SkillMotion, FallsAndDriftAreCounted) {
  std::vector<std::pair<int, int>> plan = {{2, 2}, {2, 2}, {2, 2}, {2, 2}};
  formats::Artifact t = Trajectories(plan, plan, 50);
  // One of four falls; of the three upright ones two drift 0.2 m and one 0.5 m.
  std::vector<bool> terminated(4 * 50, false);
  terminated[1 * 50 + 30] = true;
  t.Set("terminated", formats::Array::From<bool>({4, 50}, terminated));
  std::vector<float> root(4 * 50 * 3, 0.f);
  for (int t_ = 0; t_ < 50; ++t_) {
    root[(0 * 50 + t_) * 3] = 0.2f * t_ / 49;      // 0.2 m in x
    root[(2 * 50 + t_) * 3 + 1] = 0.2f * t_ / 49;  // 0.2 m in y
    root[(3 * 50 + t_) * 3] = 0.5f * t_ / 49;      // 0.5 m: mean (0.2 + 0.2 + 0.5) / 3 = 0.3
  }
  t.Set("root_pos", formats::Array::From<float>({4, 50, 3}, root));
  MatchProtocol protocol;
  nlohmann::json m = MatchMetrics(t, Dataset(), kRobot, protocol)["motion"];
  EXPECT_EQ(m["falls"], 1);
  EXPECT_EQ(m["fall_rate"], 0.25);
  const auto& stand = m["skills"][2];
  EXPECT_EQ(stand["trajectories"], 4);
  EXPECT_NEAR(stand["drift_m"].get<double>(), 0.3, 1e-5);
  protocol.motion.stand_radius = 0.29;
  EXPECT_FALSE(MatchMetrics(t, Dataset(), kRobot, protocol)["motion"]["skills"][2]["ok"]["drift"].get<bool>());
  protocol.motion.stand_radius = 0.31;
  const nlohmann::json wider = MatchMetrics(t, Dataset(), kRobot, protocol)["motion"]["skills"][2];
  EXPECT_TRUE(wider["ok"]["drift"].get<bool>());
  // Its margin is the drift's, 1 - 0.3 / 0.31, where the copied clip's rates have margin 1.
  EXPECT_NEAR(wider["margin"].get<double>(), 1.0 - 0.3 / 0.31, 1e-4) << wider.dump();
  // Skills no step was commanded have no margin, nor then has the check.
  EXPECT_TRUE(m["skills"][0]["margin"].is_null());
  EXPECT_TRUE(m["margin"].is_null());
}

TEST(Gait, ASineGivesItsSpreadAndRateAndNoiseAroundTheMeanDoesNotCount) {
  // Two joints at q_offset 1 of 3-float states, 4 s at 50 Hz: joint 0 swings 0.4 rad at 1.5 Hz
  // under a small alternating jitter, joint 1 holds still.
  const int rows = 200, ds = 3;
  std::vector<float> states(rows * ds, 0.f);
  for (int r = 0; r < rows; ++r) {
    states[r * ds + 1] = 0.4f * std::sin(2 * M_PI * 1.5 * r / 50.0) + (r % 2 ? 0.01f : -0.01f);
    states[r * ds + 2] = 0.3f;
  }
  const Gait gait = MeasureGait(states.data(), rows, ds, 1, 2, 0, 50.0);
  EXPECT_NEAR(gait.amplitude, 0.2, 0.005);  // sqrt((0.4^2 / 2 + 0) / 2)
  EXPECT_NEAR(gait.cycles_per_s, 1.5, 0.13);
  EXPECT_EQ(MeasureGait(states.data(), 1, ds, 1, 2, 0, 50.0).amplitude, 0.0);         // one row: no spread
  EXPECT_EQ(MeasureGait(states.data(), rows, ds, 1, 2, 1, 50.0).cycles_per_s, 0.0);  // a still joint does not cycle
}

TEST(SkillMotion, AShuffleAtTheReferenceSpeedShowsInItsGait) {
  // The walk's own frames, and the same frames with every joint's swing cut to a fifth: the root
  // rates are the same (both pass), the amplitude ratio is not.
  std::vector<std::pair<int, int>> plan = {{0, 0}, {0, 0}};
  robot::Robot robot = robot::LoadRobot(kRobot, {}, false);
  int q = 0;
  for (const auto& segment : features::StateLayout(robot)) {
    if (segment["name"] == "q") q = segment["offset"];
  }
  features::ReferenceMotions refs(robot, Dataset());
  const auto& clip = refs.clips()[0];
  std::vector<float> mean(robot.model.nq(), 0.f), state(features::DiscriminatorStateSize(robot));
  for (int f = clip.start; f < clip.start + clip.length; ++f) {
    features::DiscriminatorState(robot, refs.frames()[f], state.data());
    for (int j = 0; j < robot.model.nq(); ++j) mean[j] += state[q + j] / clip.length;
  }
  auto shuffle = [&](float* s) {
    for (int j = 0; j < robot.model.nq(); ++j) s[q + j] = mean[j] + 0.2f * (s[q + j] - mean[j]);
  };
  const auto walk = MatchMetrics(Trajectories(plan, plan, 120), Dataset(), kRobot)["motion"]["skills"][0];
  const auto shuffled = MatchMetrics(Trajectories(plan, plan, 120, shuffle), Dataset(), kRobot)["motion"]["skills"][0];
  const double ratio = walk["gait"]["amplitude"]["ratio"].get<double>();
  EXPECT_NEAR(ratio, 1.0, 0.25) << walk["gait"].dump();
  EXPECT_NEAR(shuffled["gait"]["amplitude"]["ratio"].get<double>(), 0.2 * ratio, 0.01) << shuffled["gait"].dump();
  EXPECT_NEAR(walk["gait"]["cycles_per_s"]["policy"].get<double>(), walk["gait"]["cycles_per_s"]["reference"].get<double>(),
              0.5) << walk["gait"].dump();
  // Judged: the walk keeps its clips' swing and cadence, the shuffle's swing fails its gait
  // (0.2 of the clips' against the 0.6 it needs) while its rates still pass.
  EXPECT_TRUE(walk["ok"]["gait_amplitude"].get<bool>()) << walk.dump();
  EXPECT_TRUE(walk["ok"]["gait_cadence"].get<bool>()) << walk.dump();
  EXPECT_TRUE(walk["passed"].get<bool>()) << walk.dump();
  EXPECT_FALSE(shuffled["ok"]["gait_amplitude"].get<bool>()) << shuffled.dump();
  EXPECT_TRUE(shuffled["ok"]["forward"].get<bool>()) << shuffled.dump();
  EXPECT_FALSE(shuffled["passed"].get<bool>());
  // Switched off (csi-match --gait_amplitude 0 --gait_cadence 0) the shuffle passes on its rates.
  MatchProtocol lenient;
  lenient.motion.gait_amplitude = 0;
  lenient.motion.gait_cadence = 0;
  const auto ungraded =
      MatchMetrics(Trajectories(plan, plan, 120, shuffle), Dataset(), kRobot, lenient)["motion"]["skills"][0];
  EXPECT_FALSE(ungraded["ok"].contains("gait_amplitude")) << ungraded.dump();
  EXPECT_TRUE(ungraded["passed"].get<bool>()) << ungraded.dump();
  // A stationary skill is not judged on its gait.
  std::vector<std::pair<int, int>> stand = {{2, 2}};
  const auto still = MatchMetrics(Trajectories(stand, stand, 120, shuffle), Dataset(), kRobot)["motion"]["skills"][2];
  EXPECT_FALSE(still["ok"].contains("gait_amplitude")) << still.dump();
}

// The control's bound: the accuracy a label-blind policy exceeds in at most 1 % of rollouts.
TEST(LocomotionCheck, TheControlsBoundIsTheBinomialsQuantile) {
  EXPECT_NEAR(ChanceBound(60, 2), 39.0 / 60, 1e-12);  // Binomial(60, 1/2)'s 99th percentile
  EXPECT_NEAR(ChanceBound(60, 6), 17.0 / 60, 1e-12);  // six skills: 0.28 against chance 0.17
  EXPECT_NEAR(ChanceBound(1, 1), 1.0, 1e-12);
}


// csi-check --falls: the falls criterion counts the rollout of its own, whatever the matched
// rollout's rate, and says so; a rollout of other skills, or a file that is none, is refused.
TEST(LocomotionCheck, AFallsRolloutOfItsOwnDecidesTheFallCriterion) {
  std::vector<std::pair<int, int>> plan = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  const nlohmann::json metrics = MatchMetrics(Trajectories(plan, plan, 50), Dataset(), kRobot);
  ASSERT_EQ(metrics["motion"]["fall_rate"], 0.0);
  csi::testing::TempDir dir;
  // 20 trajectories, 1 falling: 5 %, not under the threshold; 19 of them with that one: 0 %.
  std::vector<std::pair<int, int>> twenty(20, {0, 0});
  formats::Artifact falls = Trajectories(twenty, twenty, 10);
  std::vector<bool> terminated(20 * 10, false);
  terminated[7 * 10 + 4] = true;
  falls.Set("terminated", formats::Array::From<bool>({20, 10}, terminated));
  formats::WriteArtifact(dir / "falls.npz", falls);
  const FallCount count = CountFalls(dir / "falls.npz");
  EXPECT_EQ(count.falls, 1);
  EXPECT_EQ(count.trajectories, 20);
  const nlohmann::json judged = LocomotionVerdict(metrics, "coverage.json", false, &count)["criteria"]["fall_rate"];
  EXPECT_DOUBLE_EQ(judged["value"].get<double>(), 0.05);
  EXPECT_FALSE(judged["passed"].get<bool>());
  EXPECT_EQ(judged["falls"], 1);
  EXPECT_EQ(judged["trajectories"], 20);
  EXPECT_EQ(judged["matched_rollout"], 0.0);
  EXPECT_TRUE(LocomotionVerdict(metrics, "coverage.json", false)["criteria"]["fall_rate"]["passed"].get<bool>());
  FallCount none = count;
  none.falls = 0;
  EXPECT_TRUE(LocomotionVerdict(metrics, "coverage.json", false, &none)["criteria"]["fall_rate"]["passed"].get<bool>());

  FallCount other = count;
  other.label_names = {"Walk"};
  EXPECT_THROW(LocomotionVerdict(metrics, "coverage.json", false, &other), core::FormatError);
  formats::Artifact dataset = Dataset();
  formats::WriteArtifact(dir / "dataset.npz", dataset);
  EXPECT_THROW(CountFalls(dir / "dataset.npz"), core::FormatError);
  EXPECT_THROW(CountFalls(dir / "missing.npz"), core::InputError);
}
TEST(SkillMotion, ToleranceIsRelativeWithAFloorAndKeepsTheDirection) {
  EXPECT_TRUE(WithinTolerance(0.8, 1.0, 0.25, 0.1));
  EXPECT_FALSE(WithinTolerance(0.7, 1.0, 0.25, 0.1));
  EXPECT_TRUE(WithinTolerance(0.05, -0.02, 0.25, 0.1));  // near zero: the floor
  EXPECT_FALSE(WithinTolerance(-0.01, 0.2, 0.25, 0.1));  // the wrong way
  EXPECT_NEAR(ToleranceMargin(1.0, 1.0, 0.25, 0.1), 1.0, 1e-12);
  EXPECT_NEAR(ToleranceMargin(0.8, 1.0, 0.25, 0.1), 0.2, 1e-12);   // 0.2 of a 0.25 tolerance
  EXPECT_NEAR(ToleranceMargin(0.7, 1.0, 0.25, 0.1), -0.2, 1e-12);  // outside
  EXPECT_NEAR(ToleranceMargin(0.05, -0.02, 0.25, 0.1), 0.3, 1e-12);
}

TEST(Apd, IdenticalTrajectoriesGiveZeroAndTwoKnownOnesTheirDistance) {
  formats::Artifact same("trajectories");
  same.meta() = {{"robot", "x"}, {"fps", 50}, {"state_layout", nlohmann::json::array()}, {"label_names", {"a"}}};
  same.meta()["state_layout"] = {{{"name", "h"}, {"offset", 0}, {"size", 2}}};
  same.Set("states", formats::Array::From<float>({3, 4, 2}, std::vector<float>(24, 1.5f)));
  same.Set("labels", formats::Array::From<int32_t>({3, 4}, std::vector<int32_t>(12, 0)));
  same.Set("terminated", formats::Array::From<bool>({3, 4}, std::vector<bool>(12, false)));
  same.Set("seeds", formats::Array::From<uint64_t>({3}, {1, 2, 3}));
  EXPECT_NEAR(ApdMetrics({same}, 10, 0, 1)["apd_mean"].get<double>(), 0.0, 1e-9);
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
  nlohmann::json apd = ApdMetrics({pair}, 3, 0, 1);
  EXPECT_NEAR(apd["apd_mean"].get<double>(), 5.0 * 2.0, 1e-6);
  EXPECT_NEAR(apd["apd_std"].get<double>(), 0.0, 1e-9);
  formats::Artifact one = same;
  one.Set("states", formats::Array::From<float>({1, 4, 2}, std::vector<float>(8, 0.f)));
  EXPECT_THROW(ApdMetrics({one}, 1, 0, 1), core::FormatError);
}

// Trajectories of T = 4 steps of a 2-D state, trajectory i at the constant state (x_i, 0), with
// the given ones terminated at their last step.
formats::Artifact ConstantTrajectories(const std::vector<float>& x, const std::vector<int>& fallen = {}) {
  const int64_t n = static_cast<int64_t>(x.size());
  formats::Artifact a("trajectories");
  a.meta() = {{"robot", "x"}, {"fps", 50}, {"label_names", {"a"}}};
  a.meta()["state_layout"] = {{{"name", "h"}, {"offset", 0}, {"size", 2}}};
  std::vector<float> states(n * 4 * 2, 0.0f);
  std::vector<bool> terminated(n * 4, false);
  for (int64_t i = 0; i < n; ++i)
    for (int t = 0; t < 4; ++t) states[(i * 4 + t) * 2] = x[i];
  for (int i : fallen) terminated[i * 4 + 3] = true;
  a.Set("states", formats::Array::From<float>({n, 4, 2}, states));
  a.Set("labels", formats::Array::From<int32_t>({n, 4}, std::vector<int32_t>(n * 4, 0)));
  a.Set("terminated", formats::Array::From<bool>({n, 4}, terminated));
  a.Set("seeds", formats::Array::From<uint64_t>({n}, std::vector<uint64_t>(n, 1)));
  return a;
}

TEST(Apd, AFallenTrajectoryBuysNoDiversityWithoutFalls) {
  // Two standing trajectories 1 apart (distance sqrt(4) * 1 = 2 over T = 4) and one fallen 100
  // away: with it the mean over the 6 ordered pairs is (2 + 2 * 200 + 2 * 198) / 6 = 133.
  nlohmann::json apd = ApdMetrics({ConstantTrajectories({0, 1, 100}, {2})}, 2, 0, 1);
  EXPECT_NEAR(apd["apd_mean"].get<double>(), (2.0 * 2 + 2 * 200 + 2 * 198) / 6, 1e-4);
  EXPECT_NEAR(apd["without_falls"]["apd_mean"].get<double>(), 2.0, 1e-5);
  EXPECT_EQ(apd["falls"].get<int>(), 1);
  EXPECT_NEAR(apd["fall_rate"].get<double>(), 1.0 / 3, 1e-12);
  EXPECT_EQ(apd["protocol"], "subsets");
  // Everyone fell but one: no APD without falls.
  EXPECT_TRUE(ApdMetrics({ConstantTrajectories({0, 1, 100}, {0, 2})}, 2, 0, 1)["without_falls"].is_null());
}

TEST(Apd, SeveralFilesAreOneSampleEach) {
  // Pairs 1 and 2 apart: per-file APD 2 and 4 (sqrt(T) = 2), mean 3, std 1.
  nlohmann::json apd = ApdMetrics({ConstantTrajectories({0, 1}), ConstantTrajectories({5, 7})}, 10, 0, 1);
  EXPECT_EQ(apd["protocol"], "files");
  EXPECT_EQ(apd["files"].get<int>(), 2);
  EXPECT_EQ(apd["samplings"].size(), 2u);
  EXPECT_NEAR(apd["apd_mean"].get<double>(), 3.0, 1e-5);
  EXPECT_NEAR(apd["apd_std"].get<double>(), 1.0, 1e-5);
  EXPECT_EQ(apd["trajectories"].get<int>(), 4);
  // Files of other trajectory lengths are not one policy's comparable samples.
  formats::Artifact longer = ConstantTrajectories({0, 1});
  longer.Set("states", formats::Array::From<float>({2, 3, 2}, std::vector<float>(12, 0.f)));
  longer.Set("terminated", formats::Array::From<bool>({2, 3}, std::vector<bool>(6, false)));
  EXPECT_THROW(ApdMetrics({ConstantTrajectories({0, 1}), longer}, 1, 0, 1), core::FormatError);
}

}  // namespace
}  // namespace csi::eval
