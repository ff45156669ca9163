// Numerical health of a training run: a NaN or an Inf in an observation, a reward term, a loss
// or a gradient stops csi-train with exit 5 (core::NumericalError) naming the term and the
// iteration, before that iteration writes anything (log row, checkpoint), so the run directory
// ends at its last good checkpoint and --resume can go on from there with other settings.
#pragma once

#include <torch/torch.h>

#include <optional>
#include <string>

namespace csi::rl {

// Throws core::NumericalError when `values` holds a NaN or an Inf: "iteration 3: reward_style
// is not finite (1 of 8192 values, first NaN)"; `hint` says where the last good state is.
void RequireFinite(const torch::Tensor& values, const std::string& term, int iteration, const std::string& hint);
void RequireFinite(double value, const std::string& term, int iteration, const std::string& hint);

// The check's test hook: CSI_INJECT_NAN=TERM@ITERATION (e.g. reward_style@3) makes csi-train
// put a NaN into that term at that 1-based iteration, so that a test can watch it stop. Unset
// (every real run): nothing. A malformed value is a usage error, not silently ignored.
struct NanInjection {
  std::string term;
  int iteration = 0;
  bool Hits(const std::string& name, int at) const { return name == term && at == iteration; }
};
std::optional<NanInjection> NanInjectionFromEnvironment();

}  // namespace csi::rl
