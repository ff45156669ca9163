#include <gtest/gtest.h>

#include "core/progress.h"

namespace csi::core {
namespace {

TEST(Progress, LineShowsPercentRateAndEta) {
  EXPECT_EQ(Progress::FormatLine("train", 820, 2000, "it", 100.0), "[train] 41% 820/2000 it  8.20 it/s  eta 0:02:24");
}

TEST(Progress, Formats) {
  EXPECT_EQ(FormatDuration(2530), "0:42:10");
  EXPECT_EQ(FormatDuration(-1), "--:--");
  EXPECT_EQ(FormatRate(5200), "5.20k");
  EXPECT_EQ(FormatRate(12e6), "12.0M");
  EXPECT_EQ(FormatRate(250), "250");
}

}  // namespace
}  // namespace csi::core
