// core::cpu_load: the runnable-thread count read from /proc/stat's text, and the warning a
// multi-threaded stage gives when its threads and the other processes' outnumber the cores.
#include "core/cpu_load.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace csi::core {
namespace {

TEST(CpuLoad, ReadsProcsRunningFromProcStat) {
  const std::string stat =
      "cpu  10 0 20 300 0 0 0 0 0 0\ncpu0 5 0 10 150 0 0 0 0 0 0\nctxt 12345\nbtime 1700000000\n"
      "processes 4242\nprocs_running 3\nprocs_blocked 0\n";
  EXPECT_EQ(ProcsRunning(stat), 3);
  EXPECT_EQ(ProcsRunning("cpu 1 2 3\nprocs_blocked 1\n"), std::nullopt);
  EXPECT_EQ(ProcsRunning("procs_running many\n"), std::nullopt);
  EXPECT_EQ(ProcsRunning("procs_running -2\n"), std::nullopt);
  // a key that only starts like it is another key
  EXPECT_EQ(ProcsRunning("procs_running_total 9\nprocs_running 1\n"), 1);
}

TEST(CpuLoad, CountsThreadsThatKeepRunning) {
  // Two threads spinning for the whole measurement are runnable in every sample (procs_running
  // counts threads, queued or on a core), so at least two besides the reader, however loaded.
  std::atomic<bool> stop{false};
  std::vector<std::thread> spinners;
  for (int i = 0; i < 2; ++i) {
    spinners.emplace_back([&stop] {
      while (!stop.load(std::memory_order_relaxed)) {
      }
    });
  }
  const std::optional<int> others = OtherRunnableThreads();
  stop = true;
  for (std::thread& spinner : spinners) spinner.join();
  ASSERT_TRUE(others.has_value()) << "/proc/stat unreadable on a Linux machine";
  EXPECT_GE(*others, 2);
}

TEST(CpuLoad, WarnsOnlyWhenThreadsAndOthersOutnumberTheCores) {
  EXPECT_EQ(OversubscriptionWarning(2, 2, 0), std::nullopt);  // alone
  EXPECT_EQ(OversubscriptionWarning(1, 2, 1), std::nullopt);  // two single-threaded runs
  EXPECT_EQ(OversubscriptionWarning(1, 1, 3), std::nullopt);  // one thread has no barrier to miss
  EXPECT_EQ(OversubscriptionWarning(4, 16, 12), std::nullopt);
  const std::optional<std::string> beside = OversubscriptionWarning(2, 2, 1);
  ASSERT_TRUE(beside.has_value());
  EXPECT_NE(beside->find("--threads 2 on 2 cores beside 1 busy"), std::string::npos) << *beside;
  EXPECT_NE(beside->find("hint: --threads 1"), std::string::npos) << *beside;
  // every core taken: the hint is still one thread, never zero
  const std::optional<std::string> full = OversubscriptionWarning(8, 8, 8);
  ASSERT_TRUE(full.has_value());
  EXPECT_NE(full->find("hint: --threads 1 "), std::string::npos) << *full;
  EXPECT_NE(OversubscriptionWarning(8, 16, 12)->find("hint: --threads 4 "), std::string::npos);
}

}  // namespace
}  // namespace csi::core
