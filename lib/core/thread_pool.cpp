#include "core/thread_pool.h"

#include <algorithm>

namespace csi::core {

ThreadPool::ThreadPool(int threads) {
  for (int w = 1; w < std::max(1, threads); ++w) workers_.emplace_back([this, w] { Work(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::ParallelFor(int n, const std::function<void(int, int)>& fn) {
  const int slices = size();
  if (slices == 1) {
    fn(0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &fn;
    n_ = n;
    pending_ = slices - 1;
    ++generation_;
  }
  start_.notify_all();
  std::exception_ptr caller_error;
  try {
    fn(0, n / slices);  // the caller's own slice
  } catch (...) {
    caller_error = std::current_exception();  // the workers still run `fn`: wait for them first
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
  std::exception_ptr error = caller_error ? caller_error : worker_error_;
  worker_error_ = nullptr;
  if (error) std::rethrow_exception(error);
}

void ThreadPool::Work(int worker) {
  long seen = 0;
  for (;;) {
    const std::function<void(int, int)>* job;
    int n;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
      n = n_;
    }
    const int slices = size();
    std::exception_ptr error;
    try {
      (*job)(static_cast<int>(static_cast<long>(n) * worker / slices), static_cast<int>(static_cast<long>(n) * (worker + 1) / slices));
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (error && !worker_error_) worker_error_ = error;
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

}  // namespace csi::core
