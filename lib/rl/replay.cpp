#include "rl/replay.h"

#include <algorithm>
#include <string>

#include "core/memory.h"

namespace csi::rl {

namespace {
int64_t Checked(int64_t capacity, int64_t width) {
  core::RequireMemory(double(capacity) * double(width * 4 + 8), "--replay_size " + std::to_string(capacity) + " of " +
                          std::to_string(width) + "-float windows",
                      "lower --replay_size (ASE keeps 200000 windows)");
  return capacity;
}
}  // namespace

Replay::Replay(int64_t capacity, int64_t width)
    : data(torch::empty({Checked(capacity, width), width})), labels(torch::empty({capacity}, torch::kLong)) {}

void Replay::Add(const torch::Tensor& rows, const torch::Tensor& row_labels) {
  torch::NoGradGuard no_grad;
  const int64_t cap = capacity();
  int64_t n = rows.size(0), from = 0;
  if (n > cap) {  // only the newest `cap` rows survive
    from = n - cap;
    n = cap;
  }
  for (int64_t done = 0; done < n;) {
    const int64_t chunk = std::min(n - done, cap - next);
    data.slice(0, next, next + chunk).copy_(rows.slice(0, from + done, from + done + chunk));
    labels.slice(0, next, next + chunk).copy_(row_labels.slice(0, from + done, from + done + chunk));
    next = (next + chunk) % cap;
    done += chunk;
  }
  size = std::min(size + n, cap);
}

}  // namespace csi::rl
