// Environment throughput: env steps/s of the VecEnv (random actions, auto-reset) for H1, BRUCE
// and AlienGo at 1 and 2 threads (random actions of 0.05 rad around the default pose, so no
// robot falls and both sides simulate the same contacts), beside the raw rate of the same worlds: Simulation::Step alone
// (4 PD + physics steps, the robots standing, so the contacts match), without observations,
// features, contact queries or resets. Goals: env >= 85 % of raw physics; 2 threads >= 1.8x one
// thread. Run it on an otherwise idle machine.
#include <chrono>
#include <cstdio>
#include <random>

#include "core/thread_pool.h"
#include "env/vec_env.h"
#include "timing.h"

using namespace csi;
using bench::Seconds;

int main(int argc, char** argv) {
  std::string root = argc > 1 ? argv[1] : ".";
  const int envs = 16, steps = 300;
  std::printf("%-8s %7s %12s %12s %8s %10s\n", "robot", "threads", "env steps/s", "raw steps/s", "env/raw", "scaling");
  for (const char* name : {"h1", "bruce", "aliengo"}) {
    robot::Robot robot = robot::LoadRobot(root + "/data/robots/" + name + "/" + name + ".yaml", {}, false);
    double one_thread = 0;
    for (int threads : {1, 2}) {
      env::EnvOptions options;
      options.max_episode_steps = 100000;  // no time-outs: both sides simulate the same states
      // Two identical sets of worlds (same seed): one stepped raw, one through the VecEnv, with
      // the same random action sequence.
      env::VecEnv raw(robot, nullptr, 1, envs, threads, options, 1), vec(robot, nullptr, 1, envs, threads, options, 1);
      std::vector<std::vector<float>> sequence(steps, std::vector<float>(envs * vec.action_size()));
      std::mt19937 rng(1);
      std::normal_distribution<float> noise(0.0f, 0.05f);  // small enough that nobody falls
      for (auto& actions : sequence)
        for (float& a : actions) a = noise(rng);
      core::ThreadPool pool(threads);
      const int nq = vec.action_size();
      double raw_s = Seconds([&] {
        pool.ParallelFor(envs, [&](int begin, int end) {
          Eigen::VectorXd target(nq);
          for (int k = 0; k < steps; ++k) {
            for (int i = begin; i < end; ++i) {
              for (int j = 0; j < nq; ++j) target[j] = robot.DefaultPose()[j] + sequence[k][i * nq + j];
              raw.env(i).simulation().Step(target);
            }
          }
        });
      });
      double env_s = Seconds([&] {
        for (int k = 0; k < steps; ++k) vec.Step(sequence[k].data());
      });
      double env_rate = envs * steps / env_s, raw_rate = envs * steps / raw_s;
      if (threads == 1) one_thread = env_rate;
      char scaling[32] = "-";
      if (threads == 2) std::snprintf(scaling, sizeof scaling, "%.2fx", env_rate / one_thread);
      long resets = 0;
      for (int i = 0; i < envs; ++i) resets += vec.env(i).steps() < steps;
      std::printf("%-8s %7d %12.0f %12.0f %7.0f%% %10s  (%ld envs reset)\n", name, threads, env_rate, raw_rate,
                  100 * env_rate / raw_rate, scaling, resets);
    }
  }
  std::printf("goals: env/raw >= 85%%, 2-thread scaling >= 1.8x\n");
  // What csi-train pays at each checkpoint for an exact --resume: snapshot every environment
  // and rebuild its Bullet world from the snapshot; 256 environments, as train_bench's default
  // (the cost grows linearly, so the paper's 4096 pay 16 times this).
  {
    robot::Robot robot = robot::LoadRobot(root + "/data/robots/h1/h1.yaml", {}, false);
    env::VecEnv vec(robot, nullptr, 1, 256, 2, env::EnvOptions{}, 1);
    std::vector<float> zero(256 * vec.action_size(), 0.0f);
    for (int k = 0; k < 10; ++k) vec.Step(zero.data());
    double round_trip = Seconds([&] { vec.Restore(vec.Snapshot()); });
    std::printf("checkpoint round trip (snapshot + rebuild) of 256 H1 worlds, 2 threads: %.2f s\n", round_trip);
  }
  return 0;
}
