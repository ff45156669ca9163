#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <random>

#include "core/error.h"
#include "robot/kinematics.h"
#include "sim/mujoco_simulation.h"
#include "standing.h"
#include "test_util.h"

namespace csi::sim {
namespace {

// One second holding the default pose from a standing start; the root's final height and the
// least upright its trunk was.
std::pair<double, double> Stand(Physics& sim, const robot::Robot& robot, const SimOptions& options) {
  sim.SetState(StandingStart(robot));
  double upright = 1;
  const int steps = static_cast<int>(1.0 / (options.physics_dt * options.physics_steps_per_control));
  for (int k = 0; k < steps; ++k) {
    EXPECT_TRUE(sim.Step(robot.DefaultPose()));
    upright = std::min(upright, sim.GetState().world_from_root.linear()(2, 2));
  }
  return {sim.GetState().world_from_root.translation().z(), upright};
}

// Each shipped robot, loaded in MuJoCo from the URDF csi reads, holds its default pose under PD
// for a second on the ground and stands as high as in Bullet (2 cm), its feet on the ground.
TEST(Mujoco, EachShippedRobotStandsAsHighAsInBullet) {
  for (const char* name : {"h1", "bruce", "aliengo"}) {
    SCOPED_TRACE(name);
    const robot::Robot robot = LoadShippedRobot(name);
    const SimOptions options;
    Simulation bullet(robot, options);
    MujocoSimulation mujoco(robot, options);
    const auto [bullet_height, bullet_upright] = Stand(bullet, robot, options);
    const auto [mujoco_height, mujoco_upright] = Stand(mujoco, robot, options);
    std::printf("  %s: standing height Bullet %.4f m, MuJoCo %.4f m (upright %.3f, %.3f)\n", name, bullet_height, mujoco_height,
                bullet_upright, mujoco_upright);
    EXPECT_NEAR(mujoco_height, bullet_height, 0.02);
    EXPECT_GT(mujoco_upright, 0.95);
    for (const std::string& foot : robot.config.feet) {
      for (const auto& ee : robot.config.end_effectors) {
        if (ee.name == foot) EXPECT_TRUE(mujoco.TouchesGround(robot.model.FindLink(ee.link))) << foot;
      }
    }
    for (const auto& link : robot.config.termination_contacts) EXPECT_FALSE(mujoco.TouchesGround(robot.model.FindLink(link))) << link;
  }
}

// Mass randomisation acts alike in both worlds: twice the mass sags the standing AlienGo under
// the same gains, and the root's centre of mass moved 8 cm forward pitches its nose down.
TEST(Mujoco, MassAndCentreOfMassOffsetsActAlikeInBothWorlds) {
  const robot::Robot robot = LoadShippedRobot("aliengo");
  const SimOptions options;
  Simulation bullet(robot, options);
  MujocoSimulation mujoco(robot, options);
  for (Physics* sim : std::initializer_list<Physics*>{&bullet, &mujoco}) {
    SCOPED_TRACE(sim == &bullet ? "bullet" : "mujoco");
    auto pitch_down = [&] { return -sim->GetState().world_from_root.linear()(2, 0); };  // the x axis's drop
    const double height = Stand(*sim, robot, options).first, pitch = pitch_down();
    sim->SetMassProperties(2.0, Eigen::Vector3d::Zero());
    const double heavy = Stand(*sim, robot, options).first;
    sim->SetMassProperties(1.0, Eigen::Vector3d(0.08, 0, 0));
    Stand(*sim, robot, options);
    const double forward = pitch_down();
    sim->SetMassProperties(1.0, Eigen::Vector3d::Zero());
    const double again = Stand(*sim, robot, options).first;
    std::printf("  height %.4f m, twice the mass %.4f m; nose drop %.4f, COM 8 cm forward %.4f\n", height, heavy, pitch, forward);
    EXPECT_LT(heavy, height - 0.005);
    EXPECT_GT(forward, pitch + 0.005);
    EXPECT_NEAR(again, height, 1e-6) << "the URDF's masses are not restored";
  }
}

// The MJCF places every link where csi's kinematics does, and the state reads back exactly.
TEST(Mujoco, SetStateIsExactAndLinksSitWhereTheKinematicsPutThem) {
  for (const char* name : {"h1", "aliengo"}) {
    SCOPED_TRACE(name);
    const robot::Robot robot = LoadShippedRobot(name);
    MujocoSimulation sim(robot, SimOptions());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    RobotState in;
    in.world_from_root.linear() = Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized()).toRotationMatrix();
    in.world_from_root.translation() = Eigen::Vector3d(u(rng), u(rng), 1 + u(rng));
    in.root_lin_vel = Eigen::Vector3d(u(rng), u(rng), u(rng));
    in.root_ang_vel = Eigen::Vector3d(u(rng), u(rng), u(rng));
    in.q = robot.DefaultPose();
    in.qd = Eigen::VectorXd::Zero(robot.model.nq());
    for (int i = 0; i < robot.model.nq(); ++i) in.q[i] += 0.1 * u(rng), in.qd[i] = u(rng);
    sim.SetState(in);
    robot::RobotData data(robot.model);
    robot::ForwardKinematics(robot.model, data, in.world_from_root, in.q);
    const std::vector<Eigen::Isometry3d> poses = sim.LinkPoses();
    for (size_t l = 0; l < poses.size(); ++l) {
      EXPECT_TRUE(poses[l].isApprox(data.world_from_link[l], 1e-9)) << robot.model.links()[l].name;
    }
    const RobotState out = sim.GetState();
    EXPECT_TRUE(out.world_from_root.isApprox(in.world_from_root, 1e-12));
    EXPECT_TRUE(out.root_lin_vel.isApprox(in.root_lin_vel, 1e-12));
    EXPECT_TRUE(out.root_ang_vel.isApprox(in.root_ang_vel, 1e-12));
    EXPECT_TRUE(out.q.isApprox(in.q, 1e-12));
    EXPECT_TRUE(out.qd.isApprox(in.qd, 1e-12));
  }
}

// Without gains the robot falls in MuJoCo as in Bullet: the PD law is what holds it up.
TEST(Mujoco, ALimpRobotFalls) {
  const robot::Robot robot = LoadShippedRobot("aliengo");
  SimOptions limp;
  limp.gain_scale = 0;
  MujocoSimulation sim(robot, limp);
  EXPECT_LT(Stand(sim, robot, limp).first, 0.6 * robot.config.base_height);
}

// An unstable state is a blow-up Step reports; MuJoCo's warning about it leaves no
// MUJOCO_LOG.TXT in the working directory (its default handler appends one there).
TEST(Mujoco, AnUnstableStepBlowsUpAndWritesNoLogFile) {
  const robot::Robot robot = LoadShippedRobot("aliengo");
  const std::filesystem::path before = std::filesystem::current_path();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("csi_mujoco_log_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::current_path(dir);
  {
    MujocoSimulation sim(robot, SimOptions());
    RobotState wild;
    wild.world_from_root.translation().z() = robot.config.base_height;
    wild.q = robot.DefaultPose();
    wild.qd = Eigen::VectorXd::Constant(robot.model.nq(), 1e200);
    sim.SetState(wild);
    bool stable = true;
    for (int k = 0; k < 5 && stable; ++k) stable = sim.Step(robot.DefaultPose());
    EXPECT_FALSE(stable);
  }
  const bool log_file = std::filesystem::exists(dir / "MUJOCO_LOG.TXT");
  std::filesystem::current_path(before);
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(log_file);
}

TEST(Mujoco, AnUnknownSimulatorIsAUsageError) {
  const robot::Robot robot = LoadShippedRobot("aliengo");
  EXPECT_NE(dynamic_cast<MujocoSimulation*>(MakePhysics("mujoco", robot, SimOptions()).get()), nullptr);
  EXPECT_NE(dynamic_cast<Simulation*>(MakePhysics("bullet", robot, SimOptions()).get()), nullptr);
  EXPECT_THROW(MakePhysics("ode", robot, SimOptions()), core::UsageError);
}

}  // namespace
}  // namespace csi::sim
