#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>

#include "core/error.h"
#include "core/interrupt.h"
#include "core/run_tool.h"

namespace csi::core {
namespace {

int RunWith(std::vector<std::string> args, const std::function<void()>& body, int* value = nullptr) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  static int option = 0;
  return RunTool(static_cast<int>(argv.size()), argv.data(), {"csi-test", "test tool"},
                 [&](CLI::App& app) { app.add_option("--value", value ? *value : option, "a number"); }, body);
}

TEST(RunTool, MapsEveryErrorKindToItsExitCode) {
  EXPECT_EQ(RunWith({"t"}, [] {}), 0);
  EXPECT_EQ(RunWith({"t"}, [] { throw FailureError("x"); }), 1);
  EXPECT_EQ(RunWith({"t"}, [] { throw UsageError("x"); }), 2);
  EXPECT_EQ(RunWith({"t"}, [] { throw InputError("x"); }), 3);
  EXPECT_EQ(RunWith({"t"}, [] { throw FormatError("x"); }), 4);
  EXPECT_EQ(RunWith({"t"}, [] { throw NumericalError("x"); }), 5);
  EXPECT_EQ(RunWith({"t"}, [] { throw InterruptedError("x"); }), 130);
  EXPECT_EQ(RunWith({"t"}, [] { throw std::runtime_error("x"); }), 1);
  EXPECT_EQ(RunWith({"t"}, [] { throw std::bad_alloc(); }), 1);
}

TEST(RunTool, HelpExitsZeroAndBadOptionsExitTwo) {
  bool ran = false;
  EXPECT_EQ(RunWith({"t", "--help"}, [&] { ran = true; }), 0);
  EXPECT_FALSE(ran);
  EXPECT_EQ(RunWith({"t", "--no_such_option"}, [&] { ran = true; }), 2);
  EXPECT_EQ(RunWith({"t", "--value", "abc"}, [&] { ran = true; }), 2);
  EXPECT_EQ(RunWith({"t", "--log_level", "loud"}, [&] { ran = true; }), 2);
  EXPECT_FALSE(ran);
}

TEST(RunTool, PrintsTheHouseErrorShape) {
  testing::internal::CaptureStderr();
  RunWith({"t"}, [] { throw FormatError("joint count mismatch: expected 19, got 23", "use the robot of the dataset"); });
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("csi-test: error: joint count mismatch: expected 19, got 23\nhint: use the robot of the dataset\n"),
            std::string::npos)
      << err;
}

TEST(Interrupt, FlagTurnsIntoExit130) {
  SetInterruptRequested(true);
  EXPECT_EQ(RunWith({"t"}, [] { ThrowIfInterrupted(); }), 130);
  SetInterruptRequested(false);
  EXPECT_EQ(RunWith({"t"}, [] { ThrowIfInterrupted(); }), 0);
}

TEST(Interrupt, RealSigintIsObserved) {
  InstallInterruptHandler();
  std::raise(SIGINT);
  EXPECT_TRUE(InterruptRequested());
  EXPECT_THROW(ThrowIfInterrupted(), InterruptedError);
  SetInterruptRequested(false);
  InstallInterruptHandler();
}

}  // namespace
}  // namespace csi::core
