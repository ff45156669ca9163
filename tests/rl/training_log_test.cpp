// log.csv's one column list: the header and a row agree, a value lands under its own name, and
// a record that does not fit the labels is refused.
#include "rl/training_log.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

namespace csi::rl {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

// The cell under `column` of a header / row pair.
std::string Cell(const std::string& header, const std::string& row, const std::string& column) {
  const std::vector<std::string> names = Split(header), values = Split(row);
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == column) return i < values.size() ? values[i] : "<missing>";
  }
  return "<no column " + column + ">";
}

TEST(TrainingLog, EachValueLandsUnderItsOwnColumn) {
  const TrainingLog log(3);
  IterationRecord r;
  r.iteration = 12;
  r.env_steps = 98304;
  r.steps_per_s = 5301.26;
  r.reward_style = 0.123456;
  r.reward_torque = -2.5;
  r.episode_length = 31.25;
  r.d_fake = 0.25;
  r.loss_gradient_penalty = 0.015;
  r.seconds_allreduce = 0.5;
  r.learning_rate = 1e-4;
  r.d_policy_skill = {0.1, 0.2, 0.3};
  r.action_std = 0.75;
  r.reward_tracking = 0.4;
  r.w_tracking = 0.25;
  const std::string header = log.Header(), row = log.Row(r);
  EXPECT_EQ(Split(header).size(), Split(row).size());
  EXPECT_EQ(Split(header).size(), 28u + 3u + 3u);
  EXPECT_EQ(Cell(header, row, "iteration"), "12");
  EXPECT_EQ(Cell(header, row, "env_steps"), "98304");
  EXPECT_EQ(Cell(header, row, "steps_per_s"), "5301.3");
  EXPECT_EQ(Cell(header, row, "reward_style"), "0.12346");
  EXPECT_EQ(Cell(header, row, "reward_torque"), "-2.50000");
  EXPECT_EQ(Cell(header, row, "episode_length"), "31.25");
  EXPECT_EQ(Cell(header, row, "d_fake"), "0.2500");
  EXPECT_EQ(Cell(header, row, "d_real"), "0.0000");
  EXPECT_EQ(Cell(header, row, "loss_gradient_penalty"), "0.01500");
  EXPECT_EQ(Cell(header, row, "seconds_allreduce"), "0.500000");
  EXPECT_EQ(Cell(header, row, "learning_rate"), "0.000100");
  EXPECT_EQ(Cell(header, row, "d_policy_skill_0"), "0.100000");
  EXPECT_EQ(Cell(header, row, "d_policy_skill_2"), "0.300000");
  EXPECT_EQ(Cell(header, row, "action_std"), "0.750000");
  EXPECT_EQ(Cell(header, row, "reward_tracking"), "0.400000");
  EXPECT_EQ(Cell(header, row, "w_tracking"), "0.250000");
}

TEST(TrainingLog, KeepsTheColumnOrderThatResumedRunsRelyOn) {
  // Columns are only ever appended (rl/training_eval.h TruncateRunCsv): the first ones and the
  // last stay where older runs have them.
  const std::vector<std::string> names = Split(TrainingLog(2).Header());
  ASSERT_EQ(names.size(), 33u);
  EXPECT_EQ(names[0], "iteration");
  EXPECT_EQ(names[3], "reward_style");
  EXPECT_EQ(names[17], "value_loss");
  EXPECT_EQ(names[27], "learning_rate");
  EXPECT_EQ(names[28], "d_policy_skill_0");
  EXPECT_EQ(names[29], "d_policy_skill_1");
  EXPECT_EQ(names[30], "action_std");
  EXPECT_EQ(names[31], "reward_tracking");
  EXPECT_EQ(names[32], "w_tracking");
}

TEST(TrainingLog, RefusesARecordWithAnotherSkillCount) {
  IterationRecord r;
  r.d_policy_skill = {0.5};
  EXPECT_THROW(TrainingLog(2).Row(r), std::logic_error);
  EXPECT_NO_THROW(TrainingLog(1).Row(r));
}

TEST(RecentEpisodes, MeanOfTheLastEpisodesThatEnded) {
  RecentEpisodes recent(3);
  EXPECT_TRUE(recent.empty());
  EXPECT_EQ(recent.Mean(), 0.0);
  recent.Add(300);
  EXPECT_FALSE(recent.empty());
  EXPECT_EQ(recent.Mean(), 300.0);
  recent.Add(30);
  recent.Add(60);
  EXPECT_EQ(recent.Mean(), 130.0);
  recent.Add(90);  // the oldest (300) leaves the window
  EXPECT_EQ(recent.Mean(), 60.0);
}

}  // namespace
}  // namespace csi::rl
