// The vendor's BRUCE URDF has mesh collision geometry (STL through package://): it becomes
// convex hulls, and the robot simulates without blowing up.
#include <gtest/gtest.h>

#include "robot/urdf_loader.h"
#include "sim/simulation.h"
#include "test_util.h"

namespace csi::sim {
namespace {

TEST(VendorSimulation, BruceMeshCollisionsBecomeConvexHulls) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  robot::Robot ours = robot::LoadRobot(csi::testing::SourcePath("data/robots/bruce/bruce.yaml"), {}, false);
  robot::UrdfOptions urdf;
  urdf.package_paths = {csi::testing::SharedData("robots")};
  urdf.actuated_joints = ours.model.ActuatedJointNames();  // the arms are locked
  robot::Robot vendor{robot::LoadUrdf(csi::testing::SharedData("robots/bruce/urdf/bruce.urdf"), urdf), ours.config};
  Simulation sim(vendor, SimOptions());
  RobotState start = sim.GetState();
  start.world_from_root.translation().z() = 0.6;  // dropped from above its standing height
  sim.SetState(start);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(sim.Step(vendor.DefaultPose())) << "blew up at step " << k;
  RobotState end = sim.GetState();
  EXPECT_LT(end.world_from_root.translation().z(), 0.6) << "it fell onto the ground";
  EXPECT_GT(end.world_from_root.translation().z(), 0.05) << "it stands on its mesh feet, not through the floor";
}

}  // namespace
}  // namespace csi::sim
