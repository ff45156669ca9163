// The joints' PD law both worlds (simulation.h's Bullet, mujoco_simulation.h's MuJoCo) run at the
// physics rate, so that a policy meets the same actuators in either: tau = kp (a - q) - kd qd,
// clamped to the joint's torque limit, then times the motor strength.
#pragma once

#include <vector>

#include "robot/robot_config.h"

namespace csi::sim {

class PdLaw {
 public:
  PdLaw() = default;
  // The robot yaml's gains times `gain_scale` (SimOptions::gain_scale): the nominal gains.
  PdLaw(const robot::Robot& robot, double gain_scale);
  // Joint q's torque towards `target` from `position` at `velocity`.
  double Torque(int q, double target, double position, double velocity) const;
  // Domain randomisation: the nominal gains times `gain_scale`, the clamped torques times
  // `torque_scale` (1, 1: the nominal law).
  void Scale(double gain_scale, double torque_scale);

 private:
  std::vector<double> kp_, kd_, torque_limit_;
  std::vector<double> nominal_kp_, nominal_kd_;
  double torque_scale_ = 1.0;
};

}  // namespace csi::sim
