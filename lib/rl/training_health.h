// Early signs that an adversarial training run is failing, read off one iteration's
// discriminator outputs; csi-train logs them as warnings.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace csi::rl {

// Mode collapse shows early as the policy fooling D for one commanded skill while the others
// do not: the best skill's mean D on policy samples is above 0.3 and 0.25 above the next.
// `skill_d[k]` is that mean for skill `names[k]`; fewer than two skills never warn.
std::optional<std::string> ModeCollapseWarning(const std::vector<double>& skill_d, const std::vector<std::string>& names);

// The discriminator wins completely: D above 0.99 on reference samples and below 0.01 on the
// policy's, so the style reward carries no gradient towards the references.
std::optional<std::string> DiscriminatorWinsWarning(double d_real, double d_fake);

}  // namespace csi::rl
