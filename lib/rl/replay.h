// The discriminator's replay of policy windows: a ring buffer whose rows are the fake samples
// (ASE's replay; csi-train --replay_size), with each row's label.
#pragma once

#include <torch/torch.h>

namespace csi::rl {

struct Replay {
  // Uninitialised: only the first `size` rows are ever read, and 1e6 rows of zeros would fault
  // in half a GB for H1 before the first iteration.
  Replay(int64_t capacity, int64_t width);
  // Adds whole slices, wrapping at the end (a copy per row cost a tensor index per transition);
  // with more rows than the capacity only the newest `capacity` survive.
  void Add(const torch::Tensor& rows, const torch::Tensor& row_labels);
  int64_t capacity() const { return data.size(0); }

  torch::Tensor data, labels;  // [capacity, width], [capacity] long
  int64_t next = 0, size = 0;  // the row written next; the rows filled
};

}  // namespace csi::rl
