#include "rl/training_eval.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "test_util.h"

namespace csi::rl {
namespace {

// csi-match's metrics for two skills: their rows' diagonal, whether each moves as its references.
// The motion's margin null unless given (csi-match's before it had one).
nlohmann::json Metrics(double row0, double row1, bool moves0, bool moves1, double accuracy, double fall_rate,
                       nlohmann::json margin = nullptr) {
  return {{"accuracy", accuracy},
          {"confusion", {{row0, 1 - row0}, {1 - row1, row1}}},
          {"motion",
           {{"fall_rate", fall_rate}, {"margin", margin}, {"skills", {{{"passed", moves0}}, {{"passed", moves1}}}}}}};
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

// best.json's rule states the thresholds the ranking applies, not a copy of them.
TEST(CheckpointScore, RuleStatesTheThresholds) {
  const std::string rule = CheckpointRule();
  EXPECT_NE(rule.find("row >= 0.85 "), std::string::npos) << rule;
  EXPECT_NE(rule.find("falls < 5 %"), std::string::npos) << rule;
  EXPECT_NE(rule.find("accuracy >= 0.95,"), std::string::npos) << rule;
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
  // Passing alike, an accuracy under 95 % (the check's criterion) loses to any margin; over it,
  // the larger margin wins over a higher accuracy, and a margin over none.
  EXPECT_FALSE(AtLeastAsGood(ScoreOf(Metrics(0.9, 0.9, true, true, 0.9, 0.0, 0.6)),
                             ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0, 0.1))));
  EXPECT_TRUE(AtLeastAsGood(ScoreOf(Metrics(0.95, 0.95, true, true, 0.95, 0.0, 0.3)),
                            ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0, 0.1))));
  EXPECT_FALSE(AtLeastAsGood(ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0, 0.1)),
                             ScoreOf(Metrics(0.95, 0.95, true, true, 0.95, 0.0, 0.3))));
  EXPECT_TRUE(AtLeastAsGood(ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0, -0.5)),
                            ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0))));
  EXPECT_DOUBLE_EQ(ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0, 0.25)).margin, 0.25);
  // A tie goes to the later checkpoint: equal scores rank as at least as good.
  EXPECT_TRUE(AtLeastAsGood(ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0)),
                            ScoreOf(Metrics(1.0, 1.0, true, true, 1.0, 0.0))));
}

}  // namespace
}  // namespace csi::rl

namespace csi::rl {
namespace {

class RunCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() / ("csi_run_csv_" + std::to_string(::getpid()) + ".csv")).string();
  }
  void TearDown() override { std::filesystem::remove(path_); }
  void Write(const std::string& text) { core::WriteFileAtomically(path_, text); }
  std::string Read() const { return core::ReadFile(path_); }
  std::string path_;
};

TEST_F(RunCsv, KeepsTheRowsUpToTheCheckpoint) {
  Write("iteration,loss\n1,0.5\n2,0.4\n3,0.3\n");
  TruncateRunCsv(path_, 2, "iteration,loss");
  EXPECT_EQ(Read(), "iteration,loss\n1,0.5\n2,0.4\n");
}

TEST_F(RunCsv, AnOlderRunsFewerColumnsGetTheNewHeaderAndEmptyCells) {
  Write("iteration,loss\n1,0.5\n2,0.4\n");
  TruncateRunCsv(path_, 2, "iteration,loss,approx_kl,learning_rate");
  EXPECT_EQ(Read(), "iteration,loss,approx_kl,learning_rate\n1,0.5,,\n2,0.4,,\n");
}

TEST_F(RunCsv, OtherColumnsAreRefusedAndTheFileKept) {
  const std::string text = "iteration,reward\n1,0.5\n";
  Write(text);
  EXPECT_THROW(TruncateRunCsv(path_, 1, "iteration,loss"), core::FormatError);
  EXPECT_THROW(TruncateRunCsv(path_, 1, "iteration,rewards"), core::FormatError);  // not a column prefix
  EXPECT_THROW(TruncateRunCsv(path_, 1, "iteration"), core::FormatError);          // fewer columns
  EXPECT_EQ(Read(), text);
}

}  // namespace
}  // namespace csi::rl
