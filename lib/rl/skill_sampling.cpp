#include "rl/skill_sampling.h"

#include <algorithm>

namespace csi::rl {

std::vector<double> SkillSamplingWeights(const std::vector<double>& skill_scores, double ratio) {
  const size_t labels = skill_scores.size();
  std::vector<double> shortfall(labels);
  double total = 0;
  for (size_t c = 0; c < labels; ++c) {
    shortfall[c] = 1.0 - std::clamp(skill_scores[c], 0.0, 1.0);
    total += shortfall[c];
  }
  std::vector<double> weights(labels);
  for (size_t c = 0; c < labels; ++c) {
    const double focal = total > 0 ? shortfall[c] / total : 1.0 / labels;
    weights[c] = (1.0 - ratio) / labels + ratio * focal;
  }
  return weights;
}

}  // namespace csi::rl
