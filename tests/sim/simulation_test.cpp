#include <gtest/gtest.h>

#include <random>

#include "mocap/mocap_io.h"
#include "motion/retarget_clip.h"
#include "motion/spacetime_ik.h"
#include "motion/targets.h"
#include "robot/kinematics.h"
#include "sim/simulation.h"
#include "standing.h"
#include "test_util.h"

namespace csi::sim {
namespace {

struct Outcome {
  double final_height = 0, min_upright = 1;
  bool blew_up = false, termination_contact = false;
};

// Ten seconds holding the default pose from a standing start.
Outcome Stand(const robot::Robot& robot, double gain_scale) {
  SimOptions options;
  options.gain_scale = gain_scale;
  Simulation sim(robot, options);
  sim.SetState(StandingStart(robot));
  Outcome out;
  const Eigen::VectorXd targets = robot.DefaultPose();
  const int steps = static_cast<int>(10.0 / (options.physics_dt * options.physics_steps_per_control));
  for (int k = 0; k < steps; ++k) {
    if (!sim.Step(targets)) {
      out.blew_up = true;
      break;
    }
    RobotState s = sim.GetState();
    out.min_upright = std::min(out.min_upright, s.world_from_root.linear()(2, 2));
    for (const auto& link : robot.config.termination_contacts) {
      out.termination_contact = out.termination_contact || sim.TouchesGround(robot.model.FindLink(link));
    }
  }
  out.final_height = sim.GetState().world_from_root.translation().z();
  return out;
}

void CheckStands(const char* name) {
  robot::Robot robot = LoadShippedRobot(name);
  Outcome held = Stand(robot, 1.0);
  std::printf("  %s with gains: height %.3f of %.3f m, min upright %.3f\n", name, held.final_height,
              robot.config.base_height, held.min_upright);
  EXPECT_FALSE(held.blew_up);
  EXPECT_FALSE(held.termination_contact);
  EXPECT_GT(held.final_height, 0.9 * robot.config.base_height);
  EXPECT_GT(held.min_upright, 0.95);
  Outcome limp = Stand(robot, 0.0);
  std::printf("  %s without gains: height %.3f m, min upright %.3f, termination contact %d\n", name,
              limp.final_height, limp.min_upright, limp.termination_contact);
  EXPECT_FALSE(limp.blew_up);
  EXPECT_TRUE(limp.termination_contact || limp.final_height < 0.6 * robot.config.base_height) << "a limp robot stood";
}

TEST(Stand, H1StandsTenSecondsUnderPdAndFallsWithoutGains) { CheckStands("h1"); }
TEST(Stand, BruceStandsTenSecondsUnderPdAndFallsWithoutGains) { CheckStands("bruce"); }
TEST(Stand, AlienGoStandsTenSecondsUnderPdAndFallsWithoutGains) { CheckStands("aliengo"); }

// A csi-play style check: with the root held (fixed base), PD tracking of the retargeted demo
// walk keeps the joints close to the reference.
TEST(Simulation, PdTracksARetargetedWalkWithTheRootHeld) {
  robot::Robot robot = LoadShippedRobot("h1");
  motion::SkeletonMap map = motion::LoadSkeletonMap(csi::testing::SourcePath("data/maps/cmu_cgspeed_bvh_h1.yaml"));
  mocap::Clip clip = mocap::Resample(motion::LoadSourceClip(csi::testing::SourcePath("data/mocap/demo/walk.bvh"), map.path, "h1").clip, 50);
  motion::Quality quality;
  motion::RobotMotion walk =
      motion::SolveSpacetimeIk(robot, map, motion::ComputeTargets(clip, robot, map), 50, motion::SpacetimeOptions(), &quality);
  robot.config.floating_base = false;  // the root held in the air: the feet swing freely
  SimOptions options;
  Simulation sim(robot, options);
  RobotState start;
  start.world_from_root.translation().z() = 1.5;
  start.q = walk.q[0];
  start.qd = Eigen::VectorXd::Zero(robot.model.nq());
  sim.SetState(start);
  double error = 0, worst = 0;
  int samples = 0;
  for (int k = 0; k < walk.num_frames(); ++k) {
    ASSERT_TRUE(sim.Step(walk.q[k]));
    Eigen::VectorXd e = (sim.GetState().q - walk.q[k]).cwiseAbs();
    error += e.mean();
    worst = std::max(worst, e.maxCoeff());
    ++samples;
  }
  std::printf("  tracking error mean %.4f rad, worst %.3f rad over %d frames\n", error / samples, worst, samples);
  EXPECT_LT(error / samples, 0.05);
  EXPECT_LT(worst, 0.3);
  EXPECT_NEAR(sim.GetState().world_from_root.translation().z(), 1.5, 1e-6) << "the root moved";
}

TEST(Simulation, SetStateIsExact) {
  for (const char* name : {"h1", "aliengo"}) {
    robot::Robot robot = LoadShippedRobot(name);
    Simulation sim(robot, SimOptions());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    RobotState in;
    in.world_from_root.linear() = Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized()).toRotationMatrix();
    in.world_from_root.translation() = Eigen::Vector3d(u(rng), u(rng), 1 + u(rng));
    in.root_lin_vel = Eigen::Vector3d(u(rng), u(rng), u(rng));
    in.root_ang_vel = Eigen::Vector3d(u(rng), u(rng), u(rng));
    in.q = robot.DefaultPose();
    in.qd = Eigen::VectorXd::Zero(robot.model.nq());
    for (int i = 0; i < robot.model.nq(); ++i) {
      in.q[i] += 0.1 * u(rng);
      in.qd[i] = u(rng);
    }
    sim.SetState(in);
    // The multibody's links sit where the kinematic model puts them.
    robot::RobotData data(robot.model);
    robot::ForwardKinematics(robot.model, data, in.world_from_root, in.q);
    std::vector<Eigen::Isometry3d> poses = sim.LinkPoses();
    for (size_t l = 0; l < poses.size(); ++l) {
      EXPECT_TRUE(poses[l].isApprox(data.world_from_link[l], 1e-5))
          << name << " link " << robot.model.links()[l].name << "\n" << poses[l].matrix() << "\n" << data.world_from_link[l].matrix();
    }
    RobotState out = sim.GetState();
    // Bullet is built in single precision here: 1e-5 relative.
    EXPECT_TRUE(out.world_from_root.isApprox(in.world_from_root, 1e-5)) << name << "\n" << out.world_from_root.matrix() << "\n" << in.world_from_root.matrix();
    EXPECT_TRUE(out.root_lin_vel.isApprox(in.root_lin_vel, 1e-5)) << name << " " << out.root_lin_vel.transpose();
    EXPECT_TRUE(out.root_ang_vel.isApprox(in.root_ang_vel, 1e-5)) << name;
    EXPECT_TRUE(out.q.isApprox(in.q, 1e-6)) << name;
    EXPECT_TRUE(out.qd.isApprox(in.qd, 1e-6)) << name;
  }
}

}  // namespace
}  // namespace csi::sim
