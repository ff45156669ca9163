// The weighted skill draw (--adjust_ratio): hand values, the uniform limits, and episodes that
// really draw their skills with the weights.
#include <gtest/gtest.h>

#include <numeric>

#include "env/vec_env.h"
#include "rl/skill_sampling.h"
#include "test_util.h"

namespace csi::rl {
namespace {
using env::EnvOptions;
using env::VecEnv;

TEST(SkillSampling, WeightsMixUniformWithTheShortfall) {
  // Shortfalls 0.1 and 0.9: r = 1 gives (0.1, 0.9), r = 0.5 gives (0.3, 0.7), r = 0 uniform.
  auto w = SkillSamplingWeights({0.9, 0.1}, 1.0);
  EXPECT_NEAR(w[0], 0.1, 1e-12);
  EXPECT_NEAR(w[1], 0.9, 1e-12);
  w = SkillSamplingWeights({0.9, 0.1}, 0.5);
  EXPECT_NEAR(w[0], 0.3, 1e-12);
  EXPECT_NEAR(w[1], 0.7, 1e-12);
  w = SkillSamplingWeights({0.9, 0.1}, 0.0);
  EXPECT_NEAR(w[0], 0.5, 1e-12);
  // Perfect scores everywhere: uniform; scores outside [0, 1] are clamped.
  w = SkillSamplingWeights({1.0, 1.0, 1.0}, 0.5);
  for (double p : w) EXPECT_NEAR(p, 1.0 / 3, 1e-12);
  w = SkillSamplingWeights({1.7, -2.0}, 1.0);
  EXPECT_NEAR(w[0], 0.0, 1e-12);
  EXPECT_NEAR(w[1], 1.0, 1e-12);
  EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12);
}

TEST(SkillSampling, EpisodesDrawTheirSkillsWithTheWeights) {
  robot::Robot robot = robot::LoadRobot(csi::testing::SourcePath("data/robots/bruce/bruce.yaml"), {}, false);
  EnvOptions options;
  options.max_episode_steps = 1;  // every step ends an episode and draws a new skill
  VecEnv envs(robot, nullptr, 3, 16, 1, options, 5);
  envs.SetLabelWeights({0.0, 0.25, 0.75});
  std::vector<int> count(3, 0);
  std::vector<float> zero(16 * envs.action_size(), 0.0f);
  for (int step = 0; step < 40; ++step) {
    envs.Step(zero.data());
    for (int label : envs.labels()) ++count[label];
  }
  EXPECT_EQ(count[0], 0);
  EXPECT_NEAR(count[2] / 640.0, 0.75, 0.06);
  envs.SetLabelWeights({});  // uniform again
  std::fill(count.begin(), count.end(), 0);
  for (int step = 0; step < 40; ++step) {
    envs.Step(zero.data());
    for (int label : envs.labels()) ++count[label];
  }
  EXPECT_GT(count[0], 150);
}

}  // namespace
}  // namespace csi::rl
