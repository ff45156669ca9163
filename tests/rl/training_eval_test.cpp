#include "rl/training_eval.h"

#include <gtest/gtest.h>

namespace csi::rl {
namespace {

// csi-match's metrics for two skills: their rows' diagonal, whether each moves as its references.
nlohmann::json Metrics(double row0, double row1, bool moves0, bool moves1, double accuracy, double fall_rate) {
  return {{"accuracy", accuracy},
          {"confusion", {{row0, 1 - row0}, {1 - row1, row1}}},
          {"motion", {{"fall_rate", fall_rate}, {"skills", {{{"passed", moves0}}, {{"passed", moves1}}}}}}};
}

TEST(CheckpointScore, CountsSkillsThatAreMatchedAndMoveAsTheirReferences) {
  EXPECT_EQ(ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0)).skills_passed, 2);
  EXPECT_EQ(ScoreOf(Metrics(1.0, 0.84, true, true, 0.92, 0.0)).skills_passed, 1);  // row under 0.85
  EXPECT_EQ(ScoreOf(Metrics(1.0, 1.0, true, false, 1.0, 0.0)).skills_passed, 1);   // too slow
  const CheckpointScore s = ScoreOf(Metrics(1.0, 1.0, true, true, 0.97, 0.06));
  EXPECT_FALSE(s.falls_ok);
  EXPECT_DOUBLE_EQ(s.accuracy, 0.97);
  EXPECT_DOUBLE_EQ(s.fall_rate, 0.06);
}

TEST(CheckpointScore, PassingSkillsOutrankAccuracyAndFallsOutrankAccuracy) {
  // Every skill passing with 4 % falls beats a perfect confusion where one skill is too slow.
  EXPECT_TRUE(AtLeastAsGood(ScoreOf(Metrics(0.9, 0.9, true, true, 0.9, 0.04)),
                            ScoreOf(Metrics(1.0, 1.0, true, false, 1.0, 0.0))));
  EXPECT_FALSE(AtLeastAsGood(ScoreOf(Metrics(1.0, 1.0, true, false, 1.0, 0.0)),
                             ScoreOf(Metrics(0.9, 0.9, true, true, 0.9, 0.04))));
  // At equal skills, falls under 5 % beat higher accuracy.
  EXPECT_TRUE(AtLeastAsGood(ScoreOf(Metrics(0.9, 0.9, true, true, 0.9, 0.03)),
                            ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.07))));
  // Then accuracy, then fewer falls.
  EXPECT_FALSE(AtLeastAsGood(ScoreOf(Metrics(0.9, 0.9, true, true, 0.9, 0.0)),
                             ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.03))));
  EXPECT_FALSE(AtLeastAsGood(ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.03)),
                             ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0))));
  // A tie goes to the later checkpoint: equal scores rank as at least as good.
  EXPECT_TRUE(AtLeastAsGood(ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0)),
                            ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0))));
}

}  // namespace
}  // namespace csi::rl
