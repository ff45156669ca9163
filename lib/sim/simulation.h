// A robot in Bullet: a btMultiBody built from a RobotModel (fixed joints merged, principal
// inertias, primitive and convex-hull collision shapes) on a ground plane, driven by PD torques
// tau = kp (a - q) - kd qd at the physics rate. Bullet stays inside lib/sim (pimpl).
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "robot/robot_config.h"

namespace csi::sim {

struct SimOptions {
  double physics_dt = 0.005;     // 200 Hz physics and PD
  int physics_steps_per_control = 4;  // policy at 50 Hz
  double friction = 1.0;         // ground and feet
  bool self_collision = false;
  double armature = 0.01;        // rotor inertia added at each actuated joint, kg m^2 (damps jitter)
  double gain_scale = 1.0;       // multiplies every kp and kd (0: limp, for tests)
  double max_joint_speed = 100;  // rad/s; above it (or any NaN) a state counts as blown up
};

// The state that episodes start from and that observations and features are computed from.
struct RobotState {
  Eigen::Isometry3d world_from_root = Eigen::Isometry3d::Identity();
  Eigen::Vector3d root_lin_vel = Eigen::Vector3d::Zero();  // world frame, m/s
  Eigen::Vector3d root_ang_vel = Eigen::Vector3d::Zero();  // world frame, rad/s
  Eigen::VectorXd q, qd;
};

// What a simulator offers a controller and an evaluator: exact state setting and reading, PD
// control steps, ground contact and link poses. Bullet (Simulation, below: training) and MuJoCo
// (mujoco_simulation.h: the second simulator policies are checked in) implement it.
class Physics {
 public:
  virtual ~Physics() = default;
  virtual void SetState(const RobotState& state) = 0;
  virtual RobotState GetState() const = 0;
  // One control step towards PD `targets` (size nq); false when the state blew up.
  virtual bool Step(const Eigen::VectorXd& targets) = 0;
  virtual void StepPhysicsOnly(int physics_steps) = 0;
  virtual bool TouchesGround(int link_idx) const = 0;
  virtual std::vector<Eigen::Isometry3d> LinkPoses() const = 0;
  virtual const Eigen::VectorXd& last_torques() const = 0;
  // Domain randomisation of one episode: the ground's and the robot's friction, the PD gains
  // times `gain_scale` (on top of SimOptions::gain_scale) and the applied torques times
  // `torque_scale` (motor strength; after the PD law's torque limits). (friction, 1, 1) is the
  // world SimOptions built.
  virtual void SetDynamics(double friction, double gain_scale, double torque_scale) = 0;
  // Domain randomisation of one episode's masses: every link's mass and inertia times
  // `mass_scale`, and the root's centre of mass displaced by `root_com_offset` (m, in the root
  // frame). (1, 0) is the robot as its URDF gives it.
  virtual void SetMassProperties(double mass_scale, const Eigen::Vector3d& root_com_offset) = 0;
};

// The simulator named: "bullet" (Simulation) or "mujoco" (MujocoSimulation; FailureError in a
// build without libmujoco-dev). UsageError naming any other value.
std::unique_ptr<Physics> MakePhysics(const std::string& simulator, const robot::Robot& robot, const SimOptions& options);

class Simulation : public Physics {
 public:
  Simulation(const robot::Robot& robot, const SimOptions& options);
  ~Simulation() override;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Sets every coordinate exactly (episode starts from reference states).
  void SetState(const RobotState& state) override;
  RobotState GetState() const override;

  // One control step: physics_steps_per_control PD + physics steps towards `targets` (size nq).
  // Returns false when the state blew up (NaN, absurd speeds); the caller resets.
  bool Step(const Eigen::VectorXd& targets) override;
  // Advances the physics alone, no control (benchmarks compare against it).
  void StepPhysicsOnly(int physics_steps) override;
  // Whether link `link_idx` (RobotModel index) touches the ground plane.
  bool TouchesGround(int link_idx) const override;
  // World pose of each model link as Bullet has it (for checks against ForwardKinematics).
  std::vector<Eigen::Isometry3d> LinkPoses() const override;
  // The torques applied in the last physics step (size nq).
  const Eigen::VectorXd& last_torques() const override { return torques_; }
  void SetDynamics(double friction, double gain_scale, double torque_scale) override;
  // A Bullet multibody's link frame is its centre of mass, so the root's offset is applied as
  // the moment gravity gives the displaced mass, r x m g, every physics step: its static effect
  // (the load moves between the legs), not the small change of the root's rotational inertia.
  void SetMassProperties(double mass_scale, const Eigen::Vector3d& root_com_offset) override;

  const robot::Robot& robot() const { return robot_; }
  const SimOptions& options() const { return options_; }

 private:
  struct Impl;
  const robot::Robot& robot_;
  SimOptions options_;
  std::unique_ptr<Impl> impl_;
  Eigen::VectorXd torques_;
};

}  // namespace csi::sim
