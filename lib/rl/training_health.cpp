#include "rl/training_health.h"

#include <algorithm>
#include <cstdio>

namespace csi::rl {
namespace {

constexpr double kFooledD = 0.3, kCollapseGap = 0.25;
constexpr double kRealWins = 0.99, kFakeLoses = 0.01;

std::string Fixed(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", x);
  return text;
}

}  // namespace

std::optional<std::string> ModeCollapseWarning(const std::vector<double>& skill_d, const std::vector<std::string>& names) {
  if (skill_d.size() < 2 || names.size() != skill_d.size()) return std::nullopt;
  std::vector<double> sorted = skill_d;
  std::sort(sorted.rbegin(), sorted.rend());
  if (sorted[0] <= kFooledD || sorted[0] - sorted[1] <= kCollapseGap) return std::nullopt;
  const size_t best = std::max_element(skill_d.begin(), skill_d.end()) - skill_d.begin();
  return "policy samples fool the discriminator only for skill '" + names[best] + "' (D " + Fixed(sorted[0]) +
         " vs " + Fixed(sorted[1]) + " next): mode collapse?";
}

std::optional<std::string> DiscriminatorWinsWarning(double d_real, double d_fake) {
  if (d_real <= kRealWins || d_fake >= kFakeLoses) return std::nullopt;
  return "the discriminator wins completely (D real " + Fixed(d_real) + ", fake " + Fixed(d_fake) +
         "): the style reward no longer guides the policy";
}

}  // namespace csi::rl
