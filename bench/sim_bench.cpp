// Physics throughput of lib/sim: control steps/s (4 PD + physics steps each) and physics
// steps/s per robot, one thread, random PD targets around the default pose.
#include <chrono>
#include <cstdio>
#include <random>

#include "sim/simulation.h"

using namespace csi;

int main(int argc, char** argv) {
  std::string root = argc > 1 ? argv[1] : ".";
  std::printf("%-8s %12s %14s %14s\n", "robot", "steps", "control/s", "physics/s");
  for (const char* name : {"h1", "bruce", "aliengo"}) {
    robot::Robot robot = robot::LoadRobot(root + "/data/robots/" + name + "/" + name + ".yaml", {}, false);
    sim::SimOptions options;
    sim::Simulation sim(robot, options);
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.1);
    const int steps = 5000;
    int resets = 0;
    auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
      Eigen::VectorXd target = robot.DefaultPose();
      for (int i = 0; i < target.size(); ++i) target[i] += noise(rng);
      if (!sim.Step(target) || k % 500 == 499) {  // episodes of 10 s
        sim::RobotState s;
        s.world_from_root.translation().z() = robot.config.base_height + 0.005;
        s.q = robot.DefaultPose();
        s.qd = Eigen::VectorXd::Zero(robot.model.nq());
        sim.SetState(s);
        ++resets;
      }
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-8s %12d %14.0f %14.0f\n", name, steps, steps / seconds, steps * options.physics_steps_per_control / seconds);
  }
  return 0;
}
