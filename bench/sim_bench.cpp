// Physics throughput of lib/sim: control steps/s (4 PD + physics steps each) and physics
// steps/s per robot and simulator (Bullet, which trains; MuJoCo, which checks exported
// policies, where built), one thread, random PD targets around the default pose.
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sim/simulation.h"
#ifdef CSI_HAVE_MUJOCO
#include "sim/mujoco_simulation.h"
#endif

using namespace csi;

// Control steps/s of `sim` over 5000 steps in episodes of 10 s.
double ControlStepsPerSecond(sim::Physics& sim, const robot::Robot& robot) {
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.1);
  const int steps = 5000;
  auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    Eigen::VectorXd target = robot.DefaultPose();
    for (int i = 0; i < target.size(); ++i) target[i] += noise(rng);
    if (!sim.Step(target) || k % 500 == 499) {
      sim::RobotState s;
      s.world_from_root.translation().z() = robot.config.base_height + 0.005;
      s.q = robot.DefaultPose();
      s.qd = Eigen::VectorXd::Zero(robot.model.nq());
      sim.SetState(s);
    }
  }
  return steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int main(int argc, char** argv) {
  std::string root = argc > 1 ? argv[1] : ".";
  std::printf("%-8s %-8s %14s %14s\n", "robot", "sim", "control/s", "physics/s");
  for (const char* name : {"h1", "bruce", "aliengo"}) {
    robot::Robot robot = robot::LoadRobot(root + "/data/robots/" + name + "/" + name + ".yaml", {}, false);
    sim::SimOptions options;
    std::vector<std::pair<std::string, std::unique_ptr<sim::Physics>>> simulators;
    simulators.emplace_back("bullet", std::make_unique<sim::Simulation>(robot, options));
#ifdef CSI_HAVE_MUJOCO
    simulators.emplace_back("mujoco", std::make_unique<sim::MujocoSimulation>(robot, options));
#endif
    for (auto& [simulator, physics] : simulators) {
      const double rate = ControlStepsPerSecond(*physics, robot);
      std::printf("%-8s %-8s %14.0f %14.0f\n", name, simulator.c_str(), rate, rate * options.physics_steps_per_control);
    }
  }
  return 0;
}
