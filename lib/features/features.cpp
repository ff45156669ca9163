#include "features/features.h"

#include <cmath>

#include "math/rotation.h"
#include "robot/kinematics.h"

namespace csi::features {

int DiscriminatorStateSize(const robot::Robot& robot) {
  return 1 + 6 + 3 + 3 + 2 * robot.model.nq() + 3 * static_cast<int>(robot.config.end_effectors.size());
}

int ObservationSize(const robot::Robot& robot, bool linear_velocity) { return 3 * robot.model.nq() + (linear_velocity ? 9 : 6); }

nlohmann::json StateLayout(const robot::Robot& robot) {
  const int nq = robot.model.nq(), ne = static_cast<int>(robot.config.end_effectors.size());
  nlohmann::json layout = nlohmann::json::array();
  int offset = 0;
  for (auto [name, size] : std::vector<std::pair<const char*, int>>{
           {"h", 1}, {"R_r", 6}, {"v_r", 3}, {"w_r", 3}, {"q", nq}, {"qd", nq}, {"p_ee", 3 * ne}}) {
    layout.push_back({{"name", name}, {"offset", offset}, {"size", size}});
    offset += size;
  }
  return layout;
}

Eigen::Matrix3d HeadingFrame(const Eigen::Matrix3d& world_from_root) {
  double yaw = std::atan2(world_from_root(1, 0), world_from_root(0, 0));
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

void DiscriminatorState(const robot::Robot& robot, const KinematicState& state, float* out) {
  const Eigen::Matrix3d& r = state.world_from_root.linear();
  const Eigen::Matrix3d heading = HeadingFrame(r);
  const Eigen::Matrix3d local = heading.transpose() * r;  // the rotation without its yaw
  int k = 0;
  out[k++] = static_cast<float>(state.world_from_root.translation().z());
  math::EncodeTangentNormal(local, out + k);
  k += 6;
  const Eigen::Vector3d v = heading.transpose() * state.root_lin_vel, w = heading.transpose() * state.root_ang_vel;
  for (int i = 0; i < 3; ++i) out[k++] = static_cast<float>(v[i]);
  for (int i = 0; i < 3; ++i) out[k++] = static_cast<float>(w[i]);
  for (int i = 0; i < state.q.size(); ++i) out[k++] = static_cast<float>(state.q[i]);
  for (int i = 0; i < state.qd.size(); ++i) out[k++] = static_cast<float>(state.qd[i]);
  const Eigen::Isometry3d root_from_world = state.world_from_root.inverse();
  for (const Eigen::Vector3d& p : state.ee_pos) {
    Eigen::Vector3d local_p = root_from_world * p;
    for (int i = 0; i < 3; ++i) out[k++] = static_cast<float>(local_p[i]);
  }
}

void PolicyObservation(const robot::Robot& robot, const KinematicState& state, const Eigen::VectorXd& previous_action,
                       float* out, bool linear_velocity) {
  const Eigen::Matrix3d& r = state.world_from_root.linear();
  const Eigen::Matrix3d heading = HeadingFrame(r);
  const Eigen::Vector3d v = heading.transpose() * state.root_lin_vel, w = heading.transpose() * state.root_ang_vel;
  const Eigen::Vector3d gravity = r.transpose() * Eigen::Vector3d(0, 0, -1);
  int k = 0;
  for (int i = 0; i < previous_action.size(); ++i) out[k++] = static_cast<float>(previous_action[i]);
  if (linear_velocity) {
    for (int i = 0; i < 3; ++i) out[k++] = static_cast<float>(v[i]);
  }
  for (int i = 0; i < 3; ++i) out[k++] = static_cast<float>(w[i]);
  for (int i = 0; i < 3; ++i) out[k++] = static_cast<float>(gravity[i]);
  for (int i = 0; i < state.q.size(); ++i) out[k++] = static_cast<float>(state.q[i]);
  for (int i = 0; i < state.qd.size(); ++i) out[k++] = static_cast<float>(state.qd[i]);
}

nlohmann::json ObservationLayout(const robot::Robot& robot, bool linear_velocity) {
  const int nq = robot.model.nq();
  nlohmann::json layout = nlohmann::json::array();
  int offset = 0;
  for (const auto& [name, size] : std::vector<std::pair<const char*, int>>{{"previous_action", nq},
                                                                          {"root_linear_velocity", linear_velocity ? 3 : 0},
                                                                          {"root_angular_velocity", 3},
                                                                          {"projected_gravity", 3},
                                                                          {"joint_positions", nq},
                                                                          {"joint_velocities", nq}}) {
    if (size == 0) continue;  // root_linear_velocity of the estimator-free observation
    layout.push_back({{"name", name}, {"offset", offset}, {"size", size}});
    offset += size;
  }
  return layout;
}

double MountHeight(const robot::Robot& robot) { return robot.config.base_height + 0.005; }

std::vector<Eigen::Vector3d> EndEffectorPositions(const robot::Robot& robot, const Eigen::Isometry3d& world_from_root,
                                                  const Eigen::VectorXd& q) {
  robot::RobotData data(robot.model);
  robot::ForwardKinematics(robot.model, data, world_from_root, q);
  std::vector<Eigen::Vector3d> out;
  for (const auto& ee : robot.config.end_effectors) {
    out.push_back(data.world_from_link[robot.model.FindLink(ee.link)] * ee.offset_in_link);
  }
  return out;
}

}  // namespace csi::features
