#include <gtest/gtest.h>

#include <random>

#include "math/rotation.h"
#include "robot/kinematics.h"
#include "robot/urdf_loader.h"
#include "test_util.h"

namespace csi::robot {
namespace {

RobotModel Load(const std::string& name, bool floating = true) {
  UrdfOptions options;
  options.floating_base = floating;
  return LoadUrdf(csi::testing::SourcePath("data/robots/" + name + "/" + name + ".urdf"), options);
}

TEST(ForwardKinematics, H1ZeroPoseMatchesTheJointOffsets) {
  RobotModel model = Load("h1");
  RobotData data(model);
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  root.translation() = Eigen::Vector3d(1, 2, 3);
  ForwardKinematics(model, data, root, Eigen::VectorXd::Zero(model.nq()));
  Eigen::Vector3d ankle = data.world_from_link[model.FindLink("left_ankle_link")].translation();
  EXPECT_TRUE(ankle.isApprox(Eigen::Vector3d(1 + 0.039468, 2 + 0.0875 + 0.11536, 3 - 0.1742 - 0.8), 1e-12)) << ankle;
}

TEST(ForwardKinematics, KneeFlexionMovesTheFootBackAndUp) {
  RobotModel model = Load("h1");
  RobotData data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  q[model.joints()[model.FindJoint("left_knee_joint")].q_idx] = M_PI / 2;
  ForwardKinematics(model, data, Eigen::Isometry3d::Identity(), q);
  Eigen::Vector3d knee = data.world_from_link[model.FindLink("left_knee_link")].translation();
  Eigen::Vector3d ankle = data.world_from_link[model.FindLink("left_ankle_link")].translation();
  EXPECT_TRUE((ankle - knee).isApprox(Eigen::Vector3d(-0.4, 0, 0), 1e-9)) << (ankle - knee).transpose();
}

// Every column of the analytic Jacobian against central differences, on random configurations.
void CheckJacobian(const RobotModel& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  RobotData data(model), moved(model);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(model.nq());
    for (int i = 0; i < model.nq(); ++i) q[i] = uniform(rng);
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.linear() = math::RotationFromRpy(uniform(rng), uniform(rng), uniform(rng));
    root.translation() = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
    ForwardKinematics(model, data, root, q);
    int link = 1 + static_cast<int>(rng() % (model.links().size() - 1));
    Eigen::Vector3d point(uniform(rng) * 0.1, uniform(rng) * 0.1, uniform(rng) * 0.1);
    Eigen::MatrixXd jacobian = FrameJacobian(model, data, link, point);
    const double h = 1e-6;
    auto pose_of = [&](const Eigen::Isometry3d& r, const Eigen::VectorXd& qq) {
      ForwardKinematics(model, moved, r, qq);
      return moved.world_from_link[link];
    };
    for (int col = 0; col < model.nv(); ++col) {
      Eigen::Isometry3d plus_root = root, minus_root = root;
      Eigen::VectorXd plus_q = q, minus_q = q;
      int offset = model.floating_base() ? 6 : 0;
      if (col < 3 && offset) {
        plus_root.translation()[col] += h;
        minus_root.translation()[col] -= h;
      } else if (col < 6 && offset) {
        Eigen::Vector3d axis = Eigen::Vector3d::Unit(col - 3);  // world-frame rotation about the root origin
        plus_root.linear() = Eigen::AngleAxisd(h, axis) * root.linear();
        minus_root.linear() = Eigen::AngleAxisd(-h, axis) * root.linear();
      } else {
        plus_q[col - offset] += h;
        minus_q[col - offset] -= h;
      }
      Eigen::Isometry3d plus = pose_of(plus_root, plus_q), minus = pose_of(minus_root, minus_q);
      Eigen::Vector3d linear = (plus * point - minus * point) / (2 * h);
      Eigen::AngleAxisd delta(plus.linear() * minus.linear().transpose());
      Eigen::Vector3d angular = delta.axis() * delta.angle() / (2 * h);
      EXPECT_TRUE(linear.isApprox(jacobian.block<3, 1>(0, col), 1e-5) || (linear - jacobian.block<3, 1>(0, col)).norm() < 1e-7)
          << model.name() << " link " << model.links()[link].name << " col " << col << "\n"
          << linear.transpose() << "\n" << jacobian.block<3, 1>(0, col).transpose();
      EXPECT_LT((angular - jacobian.block<3, 1>(3, col)).norm(), 1e-6)
          << model.name() << " link " << model.links()[link].name << " col " << col;
    }
  }
}

TEST(FrameJacobian, MatchesFiniteDifferencesFloatingBase) {
  for (const char* name : {"h1", "bruce", "aliengo"}) CheckJacobian(Load(name), 11);
}

TEST(FrameJacobian, MatchesFiniteDifferencesFixedBase) {
  RobotModel model = Load("aliengo", false);
  EXPECT_EQ(model.nv(), model.nq());
  CheckJacobian(model, 5);
}

TEST(GeometryBounds, BoxAtKnownPose) {
  RobotModel model = Load("aliengo");
  RobotData data(model);
  ForwardKinematics(model, data, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(model.nq()));
  Eigen::Vector3d lower, upper;
  ASSERT_TRUE(GeometryBounds(model, data, &lower, &upper));
  // Legs straight down: the foot spheres (r 0.0265) end 0.5 m below the hips.
  EXPECT_NEAR(lower.z(), -0.5 - 0.0265, 1e-3);
  EXPECT_NEAR(upper.z(), 0.056, 1e-3);  // trunk box top 0.056 (0.112 / 2)
}

}  // namespace
}  // namespace csi::robot
