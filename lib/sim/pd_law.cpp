#include "sim/pd_law.h"

#include <algorithm>

namespace csi::sim {

PdLaw::PdLaw(const robot::Robot& robot, double gain_scale) {
  for (int q = 0; q < robot.model.nq(); ++q) {
    const robot::JointConfig& c = robot.config.joints[q];
    nominal_kp_.push_back(c.kp * gain_scale);
    nominal_kd_.push_back(c.kd * gain_scale);
    torque_limit_.push_back(robot.TorqueLimit(q));
  }
  kp_ = nominal_kp_;
  kd_ = nominal_kd_;
}

double PdLaw::Torque(int q, double target, double position, double velocity) const {
  const double tau = kp_[q] * (target - position) - kd_[q] * velocity;
  return torque_scale_ * std::clamp(tau, -torque_limit_[q], torque_limit_[q]);
}

void PdLaw::Scale(double gain_scale, double torque_scale) {
  for (size_t q = 0; q < kp_.size(); ++q) kp_[q] = nominal_kp_[q] * gain_scale, kd_[q] = nominal_kd_[q] * gain_scale;
  torque_scale_ = torque_scale;
}

}  // namespace csi::sim
