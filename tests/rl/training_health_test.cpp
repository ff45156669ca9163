#include "rl/training_health.h"

#include <gtest/gtest.h>

namespace csi::rl {
namespace {

const std::vector<std::string> kNames = {"walk", "run", "wave"};

TEST(ModeCollapse, OneSkillFoolingDWhileTheOthersDoNotWarnsAndNamesIt) {
  auto w = ModeCollapseWarning({0.10, 0.62, 0.20}, kNames);
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(w->find("'run'"), std::string::npos) << *w;
  EXPECT_NE(w->find("0.620 vs 0.200"), std::string::npos) << *w;
}

TEST(ModeCollapse, EvenScoresLowScoresOrOneSkillDoNotWarn) {
  EXPECT_FALSE(ModeCollapseWarning({0.50, 0.45, 0.40}, kNames));  // all fooled alike
  EXPECT_FALSE(ModeCollapseWarning({0.29, 0.01, 0.01}, kNames));  // nobody fools D yet
  EXPECT_FALSE(ModeCollapseWarning({0.55, 0.31, 0.01}, kNames));  // gap under 0.25
  EXPECT_FALSE(ModeCollapseWarning({0.9}, {"walk"}));
}

TEST(DiscriminatorWins, OnlyWhenRealIsCertainAndFakeIsRejected) {
  auto w = DiscriminatorWinsWarning(0.995, 0.004);
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(w->find("0.995"), std::string::npos) << *w;
  EXPECT_FALSE(DiscriminatorWinsWarning(0.98, 0.004));
  EXPECT_FALSE(DiscriminatorWinsWarning(0.995, 0.02));
  EXPECT_FALSE(DiscriminatorWinsWarning(0.5, 0.5));
}

}  // namespace
}  // namespace csi::rl
