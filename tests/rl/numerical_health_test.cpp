#include "rl/numerical_health.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <limits>

#include "core/error.h"

namespace csi::rl {
namespace {

// The message a failed check throws, or "" when it passed.
template <typename T>
std::string FailureOf(const T& values) {
  try {
    RequireFinite(values, "reward_style", 7, "the hint");
  } catch (const core::NumericalError& e) {
    EXPECT_EQ(e.code(), core::ExitCode::kNumerical);
    EXPECT_EQ(e.hint(), "the hint");
    return e.what();
  }
  return "";
}

TEST(RequireFinite, FiniteValuesPass) {
  EXPECT_EQ(FailureOf(torch::randn({32, 4})), "");
  EXPECT_EQ(FailureOf(torch::zeros({0})), "");
  EXPECT_EQ(FailureOf(1e300), "");
}

TEST(RequireFinite, NamesTheTermTheIterationHowManyAndWhich) {
  torch::Tensor values = torch::ones({4, 8});
  values[2][3] = std::numeric_limits<float>::infinity();
  values[3][1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(FailureOf(values), "iteration 7: reward_style is not finite (2 of 32 values, first +Inf)");
  // A strided view (one column of a [T, N, 4] regulariser tensor) is checked as it is.
  torch::Tensor reg = torch::zeros({2, 3, 4});
  reg[1][2][3] = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(FailureOf(reg.select(2, 3)), "iteration 7: reward_style is not finite (1 of 6 values, first -Inf)");
  EXPECT_EQ(FailureOf(reg.select(2, 0)), "");
  EXPECT_EQ(FailureOf(std::nan("")), "iteration 7: reward_style is not finite (NaN)");
}

TEST(NanInjection, ReadsTermAtIterationAndRefusesAnythingElse) {
  unsetenv("CSI_INJECT_NAN");
  EXPECT_FALSE(NanInjectionFromEnvironment().has_value());
  setenv("CSI_INJECT_NAN", "reward_style@3", 1);
  auto injection = NanInjectionFromEnvironment();
  ASSERT_TRUE(injection.has_value());
  EXPECT_TRUE(injection->Hits("reward_style", 3));
  EXPECT_FALSE(injection->Hits("reward_style", 2));
  EXPECT_FALSE(injection->Hits("reward_torque", 3));
  for (const char* bad : {"reward_style", "@3", "reward_style@", "reward_style@0", "reward_style@3x"}) {
    setenv("CSI_INJECT_NAN", bad, 1);
    EXPECT_THROW(NanInjectionFromEnvironment(), core::UsageError) << bad;
  }
  unsetenv("CSI_INJECT_NAN");
}

}  // namespace
}  // namespace csi::rl
