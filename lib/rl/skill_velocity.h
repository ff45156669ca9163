// The skill-velocity reward (csi-train --w_skill_velocity), ours and off by default: a warm
// start that tells the policy how fast each skill goes, which the discriminator teaches only
// slowly (with style alone, AlienGo stood still at 1.2M steps). Targets are the means over
// each skill's reference frames, so nothing is hand-set per skill.
#pragma once

#include <torch/torch.h>

#include <string>

#include "features/reference.h"

namespace csi::rl {

// Per skill, the mean forward and lateral root velocity and yaw rate of its reference frames,
// in the heading frame as s has them: [labels, 3].
torch::Tensor SkillRootRates(const robot::Robot& robot, const features::ReferenceMotions& refs, int64_t labels);

// The kernel that turns a rate error e into a reward, both with the width s that grows with the
// target (s_v = 0.25 (1 + |v_c|^2), s_w = 0.25 (1 + w_c^2)):
//   gaussian  exp(-e^2 / s), legged_gym's tracking kernel: flat near the target, so a walk at
//             75 % of its clip's speed keeps 94 % of the reward and nothing pulls it faster;
//   laplace   exp(-|e| / sqrt(s)): the same scale, a slope of 1 / sqrt(s) right up to the target
//             (that walk keeps 77 %), and a wider basin far from it.
// width (--skill_velocity_width) scales sqrt(s) of both halves: 0.5 halves the error at which the
// reward falls to 1/e and doubles the laplace kernel's slope. Measured on the humanoid check at
// 0.5 (seed 18, docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md): the walks kept their speed through the penalty ramp, but as
// shuffles (a fifth to a half of the clips' joint swing) and with more falls; 1 stays the default.
// yaw_width (--skill_velocity_yaw_width) scales the yaw half's sqrt(s_w) once more, for a policy
// that wanders in yaw at its clip's speed: the linear half, whose narrowing made the shuffles, keeps
// its width.
enum class VelocityKernel { kGaussian, kLaplace };
// "gaussian" or "laplace"; anything else is a UsageError naming it.
VelocityKernel ParseVelocityKernel(const std::string& name);

// (k(|v_xy - v_c|, s_v) + k(|w_z - w_c|, s_w)) / 2 of each transition row [s_t, s_t+1] (v_r, w_r of
// s_t+1) under its label c, k the kernel above with both widths times width^2 and s_w times
// yaw_width^2 as well; in [0, 1].
torch::Tensor SkillVelocityReward(const robot::Robot& robot, const torch::Tensor& transitions, const torch::Tensor& labels,
                                  const torch::Tensor& rates, VelocityKernel kernel = VelocityKernel::kGaussian,
                                  double width = 1.0, double yaw_width = 1.0);

}  // namespace csi::rl
