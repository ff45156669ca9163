#include "core/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace csi::core {
namespace {

TEST(CsvTable, HeaderAndRowsComeFromTheSameColumns) {
  CsvTable table({{"iteration", 0}, {"env_steps", 0}, {"steps_per_s", 1}});
  table.Add("reward", 5);
  table.Add("d_policy_skill_0");
  EXPECT_EQ(table.Header(), "iteration,env_steps,steps_per_s,reward,d_policy_skill_0");
  EXPECT_EQ(table.size(), 5u);
  // As printf's %d / %ld / %.1f / %.5f / %f would write them (log.csv's old rows).
  EXPECT_EQ(table.Row({12, 24576000, 6321.87, -0.123456789, 0.5}), "12,24576000,6321.9,-0.12346,0.500000");
  EXPECT_EQ(table.Row({1, 8192, 0, NAN, INFINITY}), "1,8192,0.0,nan,inf");
}

TEST(CsvTable, ARowOfTheWrongWidthIsRefused) {
  CsvTable table({{"a", 0}, {"b", 2}});
  EXPECT_THROW(table.Row({1}), std::logic_error);
  EXPECT_THROW(table.Row({1, 2, 3}), std::logic_error);
}

}  // namespace
}  // namespace csi::core
