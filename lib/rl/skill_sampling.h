// The skill draw of each new episode, weighted towards the skills the policy performs worst:
// our reading of the "Adjust Ratio 0.5" in the paper's hyper-parameter table, which its text
// never explains. The row sits among the reward weights, the method ablates a "DSW" in a
// commented-out sentence, and C-ASE (Dou et al. 2023, cited for APD) samples skills by how
// hard they are to imitate ("focal skill sampling"): a ratio r mixes the uniform draw with one
// proportional to each skill's shortfall 1 - D, D the discriminator's mean score on the
// policy's samples of that skill in the last iteration. r = 0 is the uniform draw (the
// default; csi-train --adjust_ratio).
#pragma once

#include <vector>

namespace csi::rl {

// p_c = (1 - r) / L + r (1 - D_c) / sum_k (1 - D_k), D clamped to [0, 1]; uniform when every
// D_c is 1. Sums to 1.
std::vector<double> SkillSamplingWeights(const std::vector<double>& skill_scores, double ratio);

}  // namespace csi::rl
