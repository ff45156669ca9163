// The skill-velocity reward (csi-train --w_skill_velocity), ours and off by default: a warm
// start that tells the policy how fast each skill goes, which the discriminator teaches only
// slowly (with style alone, AlienGo stood still at 1.2M steps). Targets are the means over
// each skill's reference frames, so nothing is hand-set per skill.
#pragma once

#include <torch/torch.h>

#include "rl/env/reference.h"

namespace csi::rl {

// Per skill, the mean forward and lateral root velocity and yaw rate of its reference frames,
// in the heading frame as s has them: [labels, 3].
torch::Tensor SkillRootRates(const robot::Robot& robot, const ReferenceMotions& refs, int64_t labels);

// (exp(-|v_xy - v_c|^2 / (0.25 (1 + |v_c|^2))) + exp(-(w_z - w_c)^2 / (0.25 (1 + w_c^2)))) / 2
// of each transition row [s_t, s_t+1] (v_r, w_r of s_t+1) under its label c; in [0, 1].
torch::Tensor SkillVelocityReward(const robot::Robot& robot, const torch::Tensor& transitions, const torch::Tensor& labels,
                                  const torch::Tensor& rates);

}  // namespace csi::rl
