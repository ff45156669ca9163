// A robot in MuJoCo (Debian's libmujoco 2.2.2): the second simulator every exported policy is
// checked in before it goes near a robot. The world is written as MJCF from the same RobotModel
// the Bullet world is built from (the URDF as csi reads it: MuJoCo's own URDF compiler rejects
// the `<capsule>` our robots use and has no floating base), with the same PD law at the same
// rates. Where the two differ (soft contacts, rotor armature as MuJoCo's joint armature, each
// link its own body) is documented in docs/sim2sim.md. MuJoCo stays inside this file's .cpp.
#pragma once

#include <memory>
#include <string>

#include "sim/simulation.h"

namespace csi::sim {

// The MJCF of `robot` standing on a plane as `options` say: one body per link (fixed joints
// weld), a free joint at the root of a floating base, hinge and slide joints with their limits
// and the rotor armature, primitive collision shapes and meshes (MuJoCo takes their convex hulls),
// robot-ground contacts only unless options.self_collision. PD torques are not in it: the caller
// applies them (MujocoSimulation::Step), as a deployer's loop would.
std::string MujocoXml(const robot::Robot& robot, const SimOptions& options);

class MujocoSimulation : public Physics {
 public:
  // FormatError (exit 4) with MuJoCo's message when its compiler refuses the model.
  MujocoSimulation(const robot::Robot& robot, const SimOptions& options);
  ~MujocoSimulation() override;
  MujocoSimulation(const MujocoSimulation&) = delete;
  MujocoSimulation& operator=(const MujocoSimulation&) = delete;

  void SetState(const RobotState& state) override;
  RobotState GetState() const override;
  bool Step(const Eigen::VectorXd& targets) override;
  void StepPhysicsOnly(int physics_steps) override;
  bool TouchesGround(int link_idx) const override;
  std::vector<Eigen::Isometry3d> LinkPoses() const override;
  const Eigen::VectorXd& last_torques() const override { return torques_; }
  void SetDynamics(double friction, double gain_scale, double torque_scale) override;
  // MuJoCo keeps each body's inertial frame apart from its frame: the offset moves the root's.
  void SetMassProperties(double mass_scale, const Eigen::Vector3d& root_com_offset) override;

 private:
  struct Impl;
  const robot::Robot& robot_;
  SimOptions options_;
  std::unique_ptr<Impl> impl_;
  Eigen::VectorXd torques_;
};

}  // namespace csi::sim
