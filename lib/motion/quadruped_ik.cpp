#include "motion/quadruped_ik.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/interrupt.h"

namespace csi::motion {

RobotMotion SolveQuadrupedIk(const robot::Robot& robot, const SkeletonMap& map, const Targets& targets, double fps,
                             const QuadrupedOptions& options, Quality* quality) {
  const robot::RobotModel& model = robot.model;
  struct LegRef {
    int toe_link, hip_link;
    std::vector<int> q_idx;  // the joints between the root and the toe
  };
  std::vector<LegRef> legs;
  for (const Leg& leg : map.legs) {
    LegRef ref{model.FindLink(leg.toe_link), model.FindLink(leg.hip_link), {}};
    for (int link = ref.toe_link; model.links()[link].parent_joint >= 0;) {
      const robot::Joint& joint = model.joints()[model.links()[link].parent_joint];
      if (joint.q_idx >= 0) ref.q_idx.insert(ref.q_idx.begin(), joint.q_idx);
      link = joint.parent_link;
    }
    if (ref.q_idx.empty()) throw core::FormatError("leg '" + leg.toe_link + "' has no actuated joints");
    legs.push_back(ref);
  }
  RobotMotion motion;
  motion.fps = fps;
  robot::RobotData data(model);
  Eigen::VectorXd q = robot.DefaultPose();
  std::vector<double> errors;
  for (int t = 0; t < targets.num_frames(); ++t) {
    core::ThrowIfInterrupted();
    const Eigen::Isometry3d& root = targets.root[t];
    robot::ForwardKinematics(model, data, root, q);
    std::vector<Eigen::Vector3d> goals;
    for (size_t l = 0; l < legs.size(); ++l) {
      Eigen::Vector3d hip = data.world_from_link[legs[l].hip_link].translation();
      Eigen::Vector3d goal = hip + (targets.toes[t][l] - targets.hips[t][l]);
      goal.z() = targets.toes[t][l].z();  // the source's toe height, as Peng et al.
      goals.push_back(goal);
    }
    for (size_t l = 0; l < legs.size(); ++l) {
      const LegRef& leg = legs[l];
      for (int it = 0; it < options.iterations; ++it) {
        robot::ForwardKinematics(model, data, root, q);
        Eigen::Vector3d error = goals[l] - data.world_from_link[leg.toe_link].translation();
        if (error.norm() < 1e-5) break;
        Eigen::MatrixXd full = robot::FrameJacobian(model, data, leg.toe_link, Eigen::Vector3d::Zero());
        Eigen::MatrixXd j(3, leg.q_idx.size());
        for (size_t k = 0; k < leg.q_idx.size(); ++k) j.col(k) = full.block<3, 1>(0, 6 + leg.q_idx[k]);
        Eigen::MatrixXd a = j.transpose() * j;
        a.diagonal().array() += options.damping;
        Eigen::VectorXd dq = a.ldlt().solve(j.transpose() * error);
        for (size_t k = 0; k < leg.q_idx.size(); ++k) {
          int i = leg.q_idx[k];
          q[i] += dq[k];
          const auto& limits = model.actuated_joint(i).limits;
          if (limits.has_position_limits) q[i] = std::clamp(q[i], limits.lower, limits.upper);
        }
      }
      robot::ForwardKinematics(model, data, root, q);
      errors.push_back((goals[l] - data.world_from_link[leg.toe_link].translation()).norm());
    }
    if (!q.allFinite()) throw core::NumericalError("quadruped IK diverged at frame " + std::to_string(t));
    motion.world_from_root.push_back(root);
    motion.q.push_back(q);
  }
  // Height offset: the feet's stance (the lowest tenth of each toe's heights) touches z = 0.
  std::vector<SolePoint> soles = FootSolePoints(robot);
  auto heights = SoleHeights(robot, motion, soles);
  double shift = INFINITY;
  for (size_t f = 0; f < robot.config.feet.size(); ++f) {
    std::vector<double> foot;
    for (const auto& frame : heights) foot.push_back(frame[f]);
    std::sort(foot.begin(), foot.end());
    shift = std::min(shift, foot[foot.size() / 10]);
  }
  for (auto& root : motion.world_from_root) root.translation().z() -= shift;
  LiftAboveGround(robot, soles, &motion);
  double sum = 0.0;
  for (double e : errors) sum += e;
  quality->keypoint_error_mean_m = errors.empty() ? 0.0 : sum / errors.size();
  quality->keypoint_error_max_m = errors.empty() ? 0.0 : *std::max_element(errors.begin(), errors.end());
  MeasureQuality(robot, motion, soles, quality);
  return motion;
}

}  // namespace csi::motion
