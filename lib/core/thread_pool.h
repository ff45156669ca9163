// A fixed set of worker threads that run ParallelFor over contiguous index ranges; the calling
// thread takes the first range, so a pool of one thread runs inline.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace csi::core {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // fn(begin, end) on size() contiguous slices of [0, n); returns when all are done. An exception
  // from a slice is rethrown here once every slice has finished (the caller's own first, else
  // the first a worker threw); the pool stays usable.
  void ParallelFor(int n, const std::function<void(int, int)>& fn);

 private:
  void Work(int worker);
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int n_ = 0;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::exception_ptr worker_error_;  // the first exception a worker's slice threw in this job
};

}  // namespace csi::core
