#include "rl/numerical_health.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace csi::rl {

namespace {

[[noreturn]] void Fail(const std::string& term, int iteration, const std::string& what, const std::string& hint) {
  throw core::NumericalError("iteration " + std::to_string(iteration) + ": " + term + " is not finite (" + what + ")",
                             hint);
}

}  // namespace

void RequireFinite(const torch::Tensor& values, const std::string& term, int iteration, const std::string& hint) {
  torch::NoGradGuard no_grad;
  const torch::Tensor bad = ~torch::isfinite(values.detach());
  const int64_t count = bad.sum().item<int64_t>();
  if (count == 0) return;
  const double first = values.detach().flatten().index({bad.flatten()})[0].item<double>();
  std::ostringstream what;
  what << count << " of " << values.numel() << " values, first " << (std::isnan(first) ? "NaN" : first > 0 ? "+Inf" : "-Inf");
  Fail(term, iteration, what.str(), hint);
}

void RequireFinite(double value, const std::string& term, int iteration, const std::string& hint) {
  if (std::isfinite(value)) return;
  Fail(term, iteration, std::isnan(value) ? "NaN" : value > 0 ? "+Inf" : "-Inf", hint);
}

std::optional<NanInjection> NanInjectionFromEnvironment() {
  const char* text = std::getenv("CSI_INJECT_NAN");
  if (!text || !*text) return std::nullopt;
  const std::string value = text;
  const size_t at = value.rfind('@');
  NanInjection injection;
  char* end = nullptr;
  if (at != std::string::npos && at > 0) {
    injection.term = value.substr(0, at);
    injection.iteration = static_cast<int>(std::strtol(value.c_str() + at + 1, &end, 10));
  }
  if (at == std::string::npos || at == 0 || !end || *end != '\0' || injection.iteration < 1) {
    throw core::UsageError("CSI_INJECT_NAN '" + value + "' is not TERM@ITERATION", "e.g. CSI_INJECT_NAN=reward_style@3, or unset it");
  }
  return injection;
}

}  // namespace csi::rl
