#include "rl/skill_velocity.h"

#include <array>

#include "core/error.h"

namespace csi::rl {
namespace {

// Columns of s holding v_r x, v_r y and w_r z, from the layout.
std::array<int, 3> RootRateColumns(const robot::Robot& robot) {
  int v = -1, w = -1;
  for (const auto& segment : features::StateLayout(robot)) {
    if (segment["name"] == "v_r") v = segment["offset"];
    if (segment["name"] == "w_r") w = segment["offset"];
  }
  if (v < 0 || w < 0) throw core::FailureError("the state layout has no v_r or w_r");
  return {v, v + 1, w + 2};
}

}  // namespace

VelocityKernel ParseVelocityKernel(const std::string& name) {
  if (name == "gaussian") return VelocityKernel::kGaussian;
  if (name == "laplace") return VelocityKernel::kLaplace;
  throw core::UsageError("--skill_velocity_kernel " + name + " is not a kernel", "use gaussian or laplace");
}

torch::Tensor SkillRootRates(const robot::Robot& robot, const features::ReferenceMotions& refs, int64_t labels) {
  const int ds = features::DiscriminatorStateSize(robot);
  const std::array<int, 3> columns = RootRateColumns(robot);
  std::vector<double> sums(labels * 3, 0.0), counts(labels, 0.0);
  std::vector<float> s(ds);
  for (const features::ReferenceClip& clip : refs.clips()) {
    for (int f = clip.start; f < clip.start + clip.length; ++f) {
      features::DiscriminatorState(robot, refs.frames()[f], s.data());
      for (int k = 0; k < 3; ++k) sums[clip.label * 3 + k] += s[columns[k]];
      counts[clip.label] += 1;
    }
  }
  torch::Tensor rates = torch::zeros({labels, 3});
  for (int64_t l = 0; l < labels; ++l)
    for (int k = 0; k < 3; ++k) rates[l][k] = counts[l] > 0 ? sums[l * 3 + k] / counts[l] : 0.0;
  return rates;
}

torch::Tensor SkillVelocityReward(const robot::Robot& robot, const torch::Tensor& transitions, const torch::Tensor& labels,
                                  const torch::Tensor& rates, VelocityKernel kernel, double width,
                                  double yaw_width) {
  const int64_t ds = features::DiscriminatorStateSize(robot);
  const std::array<int, 3> columns = RootRateColumns(robot);
  torch::Tensor next = transitions.slice(1, ds, 2 * ds);
  torch::Tensor target = rates.index_select(0, labels.to(torch::kLong));
  torch::Tensor v = next.slice(1, columns[0], columns[0] + 2);
  torch::Tensor w = next.select(1, columns[2]);
  torch::Tensor target_v = target.slice(1, 0, 2), target_w = target.select(1, 2);
  torch::Tensor velocity_error = (v - target_v).pow(2).sum(-1);
  torch::Tensor yaw_error = (w - target_w).pow(2);
  // The kernel widens with the target: with legged_gym's fixed 0.25 a 3 m/s canter earns
  // exp(-36) standing still and nothing guides the policy towards it.
  const double scale = 0.25 * width * width;
  torch::Tensor velocity_width = scale * (1 + target_v.pow(2).sum(-1));
  torch::Tensor yaw_scale = scale * yaw_width * yaw_width * (1 + target_w.pow(2));
  if (kernel == VelocityKernel::kLaplace) {
    return 0.5 * (torch::exp(-(velocity_error / velocity_width).sqrt()) + torch::exp(-(yaw_error / yaw_scale).sqrt()));
  }
  return 0.5 * (torch::exp(-velocity_error / velocity_width) + torch::exp(-yaw_error / yaw_scale));
}

}  // namespace csi::rl
