#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "env/env.h"
#include "test_util.h"

namespace csi::env {
namespace {

robot::Robot AlienGo() { return robot::LoadRobot(csi::testing::SourcePath("data/robots/aliengo/aliengo.yaml"), {}, false); }

// Default-pose starts only (no references), one label.
Env Make(const robot::Robot& robot, const DomainRandomization& dr, uint64_t seed = 5) {
  EnvOptions options;
  options.randomization = dr;
  return Env(robot, nullptr, 1, options, seed);
}

nlohmann::json Draws(const Env& env) { return nlohmann::json::parse(env.Snapshot().randomization); }

std::vector<float> Observe(const Env& env, const robot::Robot& robot) {
  std::vector<float> o(features::ObservationSize(robot));
  env.Observation(o.data());
  return o;
}

TEST(DomainRandomization, OffItDrawsNothingAndStepsAsBefore) {
  const robot::Robot robot = AlienGo();
  EXPECT_FALSE(DomainRandomization().Any());
  Env plain = Make(robot, DomainRandomization());
  EXPECT_TRUE(plain.Snapshot().randomization.empty());
  DomainRandomization nothing;
  nothing.friction = {0, 0};
  Env same = Make(robot, nothing);
  for (int t = 0; t < 20; ++t) {
    const Eigen::VectorXd a = Eigen::VectorXd::Constant(robot.model.nq(), 0.1 * std::sin(t));
    plain.Step(a);
    same.Step(a);
  }
  EXPECT_TRUE(plain.state().q == same.state().q);
}

// Each episode draws its friction, gains and motor strength in their ranges, and the world uses
// them: a robot at a hundredth of its motor strength cannot stand.
TEST(DomainRandomization, DynamicsAreDrawnInTheirRangesAndApplied) {
  const robot::Robot robot = AlienGo();
  DomainRandomization dr;
  dr.friction = {0.4, 1.2};
  dr.gain_scale = {0.8, 1.2};
  dr.motor_strength = {0.9, 1.1};
  Env env = Make(robot, dr);
  std::vector<double> frictions;
  for (int episode = 0; episode < 10; ++episode) {
    env.Reset();
    const nlohmann::json d = Draws(env);
    EXPECT_GE(d["friction"].get<double>(), 0.4);
    EXPECT_LE(d["friction"].get<double>(), 1.2);
    EXPECT_GE(d["gain"].get<double>(), 0.8);
    EXPECT_LE(d["gain"].get<double>(), 1.2);
    EXPECT_GE(d["strength"].get<double>(), 0.9);
    EXPECT_LE(d["strength"].get<double>(), 1.1);
    frictions.push_back(d["friction"]);
  }
  EXPECT_GT(*std::max_element(frictions.begin(), frictions.end()) - *std::min_element(frictions.begin(), frictions.end()), 0.2);
  DomainRandomization weak;
  weak.motor_strength = {0.01, 0.01};
  Env limp = Make(robot, weak), strong = Make(robot, DomainRandomization());
  for (int t = 0; t < 100; ++t) {
    limp.Step(Eigen::VectorXd::Zero(robot.model.nq()));
    strong.Step(Eigen::VectorXd::Zero(robot.model.nq()));
  }
  EXPECT_LT(limp.state().world_from_root.translation().z(), 0.7 * strong.state().world_from_root.translation().z());
}

// With a delay of d steps the PD loop gets the action of d steps ago: the joints answer a step
// in the action d control steps later than without it.
TEST(DomainRandomization, ADelayedActionReachesTheJointsLater) {
  const robot::Robot robot = AlienGo();
  DomainRandomization dr;
  dr.max_delay_steps = 4;
  int delayed_episodes = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    Env env = Make(robot, dr, seed), prompt = Make(robot, DomainRandomization(), seed);
    const int delay = Draws(env)["delay"];
    EXPECT_GE(delay, 0);
    EXPECT_LE(delay, 4);
    if (delay == 0) continue;
    ++delayed_episodes;
    Eigen::VectorXd kick = Eigen::VectorXd::Zero(robot.model.nq());
    kick[1] = 0.5;  // FR thigh
    Env still = Make(robot, DomainRandomization(), seed);
    for (int t = 0; t < delay; ++t) {
      env.Step(kick);
      still.Step(Eigen::VectorXd::Zero(robot.model.nq()));
    }
    EXPECT_NEAR(env.state().q[1], still.state().q[1], 1e-9) << "the kick arrived before its delay of " << delay;
    env.Step(kick);
    still.Step(Eigen::VectorXd::Zero(robot.model.nq()));
    EXPECT_GT(std::abs(env.state().q[1] - still.state().q[1]), 1e-4) << "the kick never arrived";
    prompt.Step(kick);
    EXPECT_GT(std::abs(prompt.state().q[1] - robot.DefaultPose()[1]), 1e-4) << "without a delay the kick acts at once";
  }
  EXPECT_GE(delayed_episodes, 1);
}

TEST(DomainRandomization, PushesKickTheRootAtTheirInterval) {
  const robot::Robot robot = AlienGo();
  DomainRandomization dr;
  dr.push_interval_s = 0.2;  // every 10 control steps at 50 Hz
  dr.push_velocity = 1.0;
  Env pushed = Make(robot, dr), calm = Make(robot, DomainRandomization());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.model.nq());
  for (int t = 0; t < 9; ++t) pushed.Step(zero), calm.Step(zero);
  EXPECT_LT((pushed.state().root_lin_vel - calm.state().root_lin_vel).norm(), 1e-9) << "pushed before the interval";
  pushed.Step(zero), calm.Step(zero);
  EXPECT_GT((pushed.state().root_lin_vel - calm.state().root_lin_vel).head<2>().norm(), 0.05);
}

// Noise lands on the named fields of the policy's observation only, within its scale; the
// discriminator's state stays exact.
TEST(DomainRandomization, ObservationNoiseOnTheNamedFieldsOnly) {
  const robot::Robot robot = AlienGo();
  DomainRandomization dr;
  dr.observation_noise = {{"joint_velocities", 1.5}, {"projected_gravity", 0.05}};
  Env noisy = Make(robot, dr), exact = Make(robot, DomainRandomization());
  const int nq = robot.model.nq();
  for (int t = 0; t < 3; ++t) {
    noisy.Step(Eigen::VectorXd::Zero(nq));
    exact.Step(Eigen::VectorXd::Zero(nq));
    const std::vector<float> a = Observe(noisy, robot), b = Observe(exact, robot);
    float velocity_noise = 0;
    for (int k = 0; k < static_cast<int>(a.size()); ++k) {
      const float d = std::abs(a[k] - b[k]);
      if (k >= nq + 6 && k < nq + 9) {
        EXPECT_LE(d, 0.05f + 1e-6f);
      } else if (k >= 2 * nq + 9) {
        EXPECT_LE(d, 1.5f + 1e-6f);
        velocity_noise = std::max(velocity_noise, d);
      } else {
        EXPECT_EQ(d, 0.0f) << "noise on observation value " << k;
      }
    }
    EXPECT_GT(velocity_noise, 0.1f);
    std::vector<float> sa(features::DiscriminatorStateSize(robot)), sb(sa.size());
    noisy.DiscState(sa.data());
    exact.DiscState(sb.data());
    EXPECT_EQ(sa, sb);
  }
}

// A snapshot carries the episode's draws, the actions in flight and the random stream: a
// restored environment steps exactly as the one it came from.
TEST(DomainRandomization, ARestoredEnvironmentContinuesExactly) {
  const robot::Robot robot = AlienGo();
  DomainRandomization dr;
  dr.friction = {0.5, 1.0};
  dr.gain_scale = {0.8, 1.2};
  dr.max_delay_steps = 3;
  dr.push_interval_s = 0.1;
  dr.push_velocity = 0.5;
  dr.observation_noise = {{"joint_velocities", 1.0}};
  Env a = Make(robot, dr, 9);
  const int nq = robot.model.nq();
  for (int t = 0; t < 7; ++t) a.Step(Eigen::VectorXd::Constant(nq, 0.05 * t));
  // Both continue in freshly built worlds (Bullet's contact caches are in no snapshot).
  const EnvSnapshot snapshot = a.Snapshot();
  a.Restore(snapshot);
  Env b = Make(robot, dr, 123);
  b.Restore(snapshot);
  for (int t = 0; t < 15; ++t) {
    const Eigen::VectorXd action = Eigen::VectorXd::Constant(nq, 0.02 * t);
    a.Step(action);
    b.Step(action);
    ASSERT_TRUE(a.state().q == b.state().q) << "step " << t;
    ASSERT_EQ(Observe(a, robot), Observe(b, robot)) << "step " << t;
  }
}

TEST(DomainRandomization, BadRangesAndUnknownFieldsAreUsageErrors) {
  const robot::Robot robot = AlienGo();
  DomainRandomization reversed;
  reversed.friction = {1.2, 0.4};
  EXPECT_THROW(reversed.Check(robot), core::UsageError);
  DomainRandomization unknown;
  unknown.observation_noise = {{"joint_speed", 1.0}};
  try {
    unknown.Check(robot);
    ADD_FAILURE() << "an unknown field was taken";
  } catch (const core::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'joint_speed'"), std::string::npos) << e.what();
    EXPECT_NE(e.hint().find("joint_velocities"), std::string::npos) << e.hint();
  }
  DomainRandomization delayed;
  delayed.max_delay_steps = -1;
  EXPECT_THROW(delayed.Check(robot), core::UsageError);
  for (const std::array<double, 2> masses : {std::array<double, 2>{0.01, 1}, {1.2, 0.8}, {1, 50}}) {
    DomainRandomization heavy;
    heavy.mass_scale = masses;
    EXPECT_THROW(heavy.Check(robot), core::UsageError) << masses[0] << " " << masses[1];
  }
  DomainRandomization shifted;
  shifted.com_offset = 2;
  EXPECT_THROW(shifted.Check(robot), core::UsageError);
  // Recorded and read back (the checkpoint header, the deploy config).
  DomainRandomization dr;
  dr.friction = {0.5, 1.25};
  dr.mass_scale = {0.9, 1.2};
  dr.com_offset = 0.05;
  dr.max_delay_steps = 2;
  dr.observation_noise = {{"joint_velocities", 1.5}};
  const DomainRandomization back = DomainRandomizationFromJson(DomainRandomizationToJson(dr));
  EXPECT_EQ(back.friction, dr.friction);
  EXPECT_EQ(back.mass_scale, dr.mass_scale);
  EXPECT_EQ(back.com_offset, dr.com_offset);
  EXPECT_EQ(back.max_delay_steps, 2);
  EXPECT_EQ(back.observation_noise, dr.observation_noise);
}

// Each episode draws its masses and centre-of-mass offset in their ranges, and a snapshot
// carries them: the restored environment steps as the original does.
TEST(DomainRandomization, MassesAreDrawnInTheirRangesAndSnapshotted) {
  const robot::Robot robot = AlienGo();
  DomainRandomization dr;
  dr.mass_scale = {0.8, 1.3};
  dr.com_offset = 0.05;
  Env env = Make(robot, dr);
  for (int episode = 0; episode < 8; ++episode) {
    env.Reset();
    const nlohmann::json d = Draws(env);
    EXPECT_GE(d["mass"].get<double>(), 0.8);
    EXPECT_LE(d["mass"].get<double>(), 1.3);
    for (const double c : d["com"].get<std::vector<double>>()) EXPECT_LE(std::abs(c), 0.05);
  }
  Env copy = Make(robot, dr, 99);
  copy.Restore(env.Snapshot());
  for (int t = 0; t < 30; ++t) {
    const Eigen::VectorXd a = Eigen::VectorXd::Constant(robot.model.nq(), 0.2 * std::sin(0.3 * t));
    env.Step(a);
    copy.Step(a);
  }
  EXPECT_TRUE(env.state().q == copy.state().q);
}

// The estimator-free observation: the policy's observation without the root's linear velocity
// (three values fewer, every other field as before), the discriminator's state unchanged.
TEST(EstimatorFree, ThePolicyObservesNoLinearVelocity) {
  const robot::Robot robot = AlienGo();
  EnvOptions options;
  options.policy_linear_velocity = false;
  Env blind(robot, nullptr, 1, options, 5), full(robot, nullptr, 1, EnvOptions(), 5);
  const int nq = robot.model.nq();
  for (int t = 0; t < 5; ++t) blind.Step(Eigen::VectorXd::Constant(nq, 0.1)), full.Step(Eigen::VectorXd::Constant(nq, 0.1));
  ASSERT_EQ(features::ObservationSize(robot, false), features::ObservationSize(robot) - 3);
  std::vector<float> a(features::ObservationSize(robot, false)), b(features::ObservationSize(robot));
  blind.Observation(a.data());
  full.Observation(b.data());
  for (int k = 0; k < nq; ++k) EXPECT_EQ(a[k], b[k]);                                       // previous action
  for (int k = nq; k < static_cast<int>(a.size()); ++k) EXPECT_EQ(a[k], b[k + 3]) << k;   // the rest, shifted
  const nlohmann::json layout = features::ObservationLayout(robot, false);
  for (const auto& f : layout) EXPECT_NE(f["name"], "root_linear_velocity");
  EXPECT_EQ(layout.back()["offset"].get<int>() + layout.back()["size"].get<int>(), static_cast<int>(a.size()));
  std::vector<float> sa(features::DiscriminatorStateSize(robot)), sb(sa.size());
  blind.DiscState(sa.data());
  full.DiscState(sb.data());
  EXPECT_EQ(sa, sb);
  DomainRandomization noise;
  noise.observation_noise = {{"root_linear_velocity", 0.1}};
  EXPECT_THROW(noise.Check(robot, false), core::UsageError) << "noise on a field the observation lacks";
}

}  // namespace
}  // namespace csi::env
