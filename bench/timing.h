// Wall-clock timing shared by the benchmark programs.
#pragma once

#include <chrono>
#include <functional>

namespace csi::bench {

// Seconds that one call of `f` takes.
inline double Seconds(const std::function<void()>& f) {
  auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace csi::bench
