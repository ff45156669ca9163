// core::ThreadPool: every index visited once in contiguous slices, the caller's slice inline,
// many jobs in a row, and an exception from any slice rethrown after all slices finish. Also
// run under ThreadSanitizer (make test-sanitize).
#include "core/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace csi::core {
namespace {

TEST(ThreadPool, VisitsEveryIndexOnceInContiguousSlices) {
  for (int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int n : {0, 1, 2, 7, 100}) {
      std::vector<std::atomic<int>> visits(n);
      std::atomic<int> slices{0};
      pool.ParallelFor(n, [&](int begin, int end) {
        ASSERT_LE(0, begin);
        ASSERT_LE(begin, end);
        ASSERT_LE(end, n);
        for (int i = begin; i < end; ++i) visits[i]++;
        slices++;
      });
      EXPECT_EQ(slices.load(), threads) << "threads " << threads << ", n " << n;
      for (int i = 0; i < n; ++i) EXPECT_EQ(visits[i].load(), 1) << "index " << i << ", threads " << threads;
    }
  }
}

TEST(ThreadPool, OneThreadRunsOnTheCaller) {
  ThreadPool pool(1);
  std::thread::id ran_on;
  pool.ParallelFor(5, [&](int, int) { ran_on = std::this_thread::get_id(); });
  EXPECT_EQ(ran_on, std::this_thread::get_id());
}

TEST(ThreadPool, ManyJobsInARowSeeEachOthersWrites) {
  ThreadPool pool(4);
  std::vector<long> values(64, 0);
  for (int job = 0; job < 2000; ++job) {
    pool.ParallelFor(static_cast<int>(values.size()), [&](int begin, int end) {
      for (int i = begin; i < end; ++i) values[i] += i;
    });
  }
  for (size_t i = 0; i < values.size(); ++i) EXPECT_EQ(values[i], 2000L * static_cast<long>(i));
}

TEST(ThreadPool, AnExceptionFromAnySliceIsRethrownAfterAllFinish) {
  ThreadPool pool(3);
  for (int throwing_slice = 0; throwing_slice < 3; ++throwing_slice) {
    std::atomic<int> finished{0};
    auto job = [&](int begin, int) {
      const int slice = begin / 10;  // n = 30: slices start at 0, 10, 20
      if (slice == throwing_slice) throw std::runtime_error("slice " + std::to_string(slice));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      finished++;
    };
    try {
      pool.ParallelFor(30, job);
      FAIL() << "slice " << throwing_slice << " threw, ParallelFor returned normally";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "slice " + std::to_string(throwing_slice));
    }
    EXPECT_EQ(finished.load(), 2) << "the other slices had finished before the rethrow";
  }
  std::atomic<int> after{0};
  pool.ParallelFor(3, [&](int begin, int end) { after += end - begin; });
  EXPECT_EQ(after.load(), 3) << "the pool is usable after an exception";
}

}  // namespace
}  // namespace csi::core
