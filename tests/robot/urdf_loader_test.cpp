#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "robot/robot_config.h"
#include "robot/urdf_loader.h"
#include "robot/urdf_values.h"
#include "test_util.h"

namespace csi::robot {
namespace {

std::string RobotUrdf(const std::string& name) { return csi::testing::SourcePath("data/robots/" + name + "/" + name + ".urdf"); }

TEST(UrdfLoader, LoadsTheShippedRobots) {
  struct Expect {
    const char* name;
    int nq;
    double mass;
  };
  for (const Expect& e : {Expect{"h1", 19, 59.34}, Expect{"bruce", 10, 4.65}, Expect{"aliengo", 12, 24.94}}) {
    RobotModel model = LoadUrdf(RobotUrdf(e.name), {});
    EXPECT_EQ(model.nq(), e.nq) << e.name;
    EXPECT_NEAR(model.TotalMass(), e.mass, 0.01) << e.name;
    EXPECT_EQ(model.nv(), e.nq + 6);
    for (const Link& link : model.links()) {
      EXPECT_FALSE(link.collisions.empty()) << e.name << " " << link.name << " has no collision geometry";
      if (link.inertial.mass > 0) {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(link.inertial.inertia);
        EXPECT_GT(eig.eigenvalues().minCoeff(), 0) << link.name << " inertia is not positive definite";
      }
    }
  }
}

TEST(UrdfLoader, ParsesEveryJointTypeGeometryAndCapsules) {
  csi::testing::TempDir dir;
  std::ofstream(dir / "toy.urdf") << R"(<?xml version="1.0"?>
<robot name="toy">
  <link name="base"><inertial><origin xyz="0 0 0.1" rpy="0 0 1.5707963"/><mass value="2"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/></inertial>
    <collision><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
    <collision><origin xyz="0 0 0.5"/><geometry><capsule radius="0.05" length="0.2"/></geometry></collision></link>
  <link name="a"><visual><geometry><cylinder radius="0.1" length="0.4"/></geometry></visual></link>
  <link name="b"><visual><geometry><sphere radius="0.2"/></geometry></visual></link>
  <link name="c"/>
  <link name="d"/>
  <joint name="j_rev" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 2"/>
    <limit lower="-1" upper="1" effort="10" velocity="5"/></joint>
  <joint name="j_cont" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint>
  <joint name="j_pris" type="prismatic"><parent link="b"/><child link="c"/><origin xyz="0 0 1"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="100" velocity="1"/></joint>
  <joint name="j_fix" type="fixed"><parent link="base"/><child link="d"/></joint>
</robot>)";
  RobotModel model = LoadUrdf(dir / "toy.urdf", {});
  ASSERT_EQ(model.nq(), 3);
  EXPECT_EQ(model.ActuatedJointNames(), (std::vector<std::string>{"j_rev", "j_cont", "j_pris"}));
  const Joint& rev = model.actuated_joint(0);
  EXPECT_EQ(rev.type, JointType::kRevolute);
  EXPECT_TRUE(rev.axis.isApprox(Eigen::Vector3d::UnitZ()));  // normalised
  EXPECT_DOUBLE_EQ(rev.limits.upper, 1.0);
  EXPECT_EQ(model.actuated_joint(1).type, JointType::kContinuous);
  EXPECT_FALSE(model.actuated_joint(1).limits.has_position_limits);
  EXPECT_EQ(model.actuated_joint(2).type, JointType::kPrismatic);
  const Link& base = model.links()[0];
  ASSERT_EQ(base.collisions.size(), 2u);
  EXPECT_EQ(base.collisions[0].shape, Geometry::Shape::kBox);
  EXPECT_EQ(base.collisions[1].shape, Geometry::Shape::kCapsule);
  EXPECT_DOUBLE_EQ(base.collisions[1].size.y(), 0.2);
  // Inertia rotated by the inertial frame's yaw of 90 degrees: ixx and iyy swap.
  EXPECT_NEAR(base.inertial.inertia(0, 0), 2.0, 1e-6);
  EXPECT_NEAR(base.inertial.inertia(1, 1), 1.0, 1e-6);
  EXPECT_EQ(model.links()[model.FindLink("a")].visuals[0].shape, Geometry::Shape::kCylinder);
  EXPECT_EQ(model.links()[model.FindLink("b")].visuals[0].shape, Geometry::Shape::kSphere);

  UrdfOptions order;
  order.actuated_joints = {"j_pris", "j_rev"};  // j_cont is locked
  RobotModel locked = LoadUrdf(dir / "toy.urdf", order);
  EXPECT_EQ(locked.ActuatedJointNames(), (std::vector<std::string>{"j_pris", "j_rev"}));
  EXPECT_EQ(locked.joints()[locked.FindJoint("j_cont")].type, JointType::kFixed);
  order.actuated_joints = {"j_fix"};
  EXPECT_THROW(LoadUrdf(dir / "toy.urdf", order), core::FormatError);
  order.actuated_joints = {"nope"};
  EXPECT_THROW(LoadUrdf(dir / "toy.urdf", order), core::FormatError);
}

// Values, not bytes: each number a URDF gives is finite and physical, or the file is refused by
// the line, the attribute and the value (urdfdom alone dropped an unparsable mass silently).
TEST(UrdfLoader, NumbersOutsideTheirBoundsAreRefusedByValue) {
  csi::testing::TempDir dir;
  const std::string good = core::ReadFile(csi::testing::SourcePath("data/robots/aliengo/aliengo.urdf"));
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"<mass value=\"11.644\"/>", "<mass value=\"nan\"/>", "<mass value=\"nan\"> is not a number in [0, 100000]"},
      {"<mass value=\"11.644\"/>", "<mass value=\"inf\"/>", "mass value=\"inf\""},
      {"<mass value=\"11.644\"/>", "<mass value=\"1e308\"/>", "mass value=\"1e308\""},
      {"<mass value=\"11.644\"/>", "<mass value=\"abc\"/>", "mass value=\"abc\""},
      {"ixx=\"0.0340044\"", "ixx=\"nan\"", "inertia ixx=\"nan\""},
      // Principal moments 0.034, 0.418 and 5.0: 5.0 > 0.034 + 0.418 breaks the triangle inequality.
      {"izz=\"0.428023\"", "izz=\"5.0\"", "principal moments"},
      {"<origin xyz=\"0.008 0 0\"", "<origin xyz=\"0.008 nan 0\"", "origin xyz=\"0.008 nan 0\"> is not 3 numbers"},
      {"<origin xyz=\"0.008 0 0\"", "<origin xyz=\"0.008 0\"", "is not 3 numbers"},
      {"<box size=\"0.647 0.15 0.112\"/>", "<box size=\"0.647 -0.15 0.112\"/>", "box size=\"0.647 -0.15 0.112\"> is not 3 numbers in (0, 1000]"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    core::WriteFileAtomically(dir / "bad.urdf", text);
    try {
      LoadUrdf(dir / "bad.urdf", {});
      ADD_FAILURE() << "accepted: " << c.to;
    } catch (const core::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.to << ": " << e.what();
    }
  }
  // Spheres: a NaN radius, and one of 1e300 m (which made a render take 45 s).
  for (const char* radius : {"nan", "1e300", "0"}) {
    std::ofstream(dir / "sphere.urdf") << "<robot name=\"x\"><link name=\"a\"><collision><geometry><sphere radius=\""
                                      << radius << "\"/></geometry></collision></link></robot>";
    EXPECT_THROW(LoadUrdf(dir / "sphere.urdf", {}), core::FormatError) << radius;
  }
}

TEST(UrdfLoader, TheValueBoundsAreTheTableInTheDocs) {
  const std::string docs = core::ReadFile(csi::testing::SourcePath("docs/errors.md"));
  EXPECT_NE(docs.find(UrdfValueTable()), std::string::npos) << "docs/errors.md lacks, verbatim:\n" << UrdfValueTable();
}

TEST(UrdfLoader, BadFilesGiveTheirExitCodes) {
  csi::testing::TempDir dir;
  EXPECT_THROW(LoadUrdf(dir / "missing.urdf", {}), core::InputError);
  std::ofstream(dir / "broken.urdf") << "<robot name='x'><link name='a'></robot>";
  EXPECT_THROW(LoadUrdf(dir / "broken.urdf", {}), core::FormatError);
  std::ofstream(dir / "cycle.urdf") << R"(<robot name="x"><link name="a"/><link name="b"/>
    <joint name="j" type="fixed"><parent link="a"/><child link="zzz"/></joint></robot>)";
  EXPECT_THROW(LoadUrdf(dir / "cycle.urdf", {}), core::FormatError);
  std::ofstream(dir / "mesh.urdf") << R"(<robot name="x"><link name="a"><visual><geometry>
    <mesh filename="package://nowhere/m.stl"/></geometry></visual></link></robot>)";
  EXPECT_THROW(LoadUrdf(dir / "mesh.urdf", {}), core::InputError);
  std::ofstream(dir / "local.urdf") << R"(<robot name="x"><link name="a"><visual><geometry>
    <mesh filename="m.stl"/></geometry></visual></link></robot>)";
  std::ofstream(dir / "m.stl") << "this is not an stl file";
  EXPECT_THROW(LoadUrdf(dir / "local.urdf", {}), core::FormatError);
  // 100 000 nested elements overflowed tinyxml's recursion: refused before it parses.
  std::string deep = "<robot name='x'>";
  for (int i = 0; i < 100000; ++i) deep += "<link name='a'>";
  std::ofstream(dir / "deep.urdf") << deep;
  try {
    LoadUrdf(dir / "deep.urdf", {});
    ADD_FAILURE() << "a URDF nesting 100001 elements was read";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("nests XML elements 100001 deep"), std::string::npos) << e.what();
  }
}

// Values that parse but are no robot: the physics would take them and diverge without a word.
TEST(UrdfLoader, UnphysicalValuesAreFormatErrorsNamingThem) {
  csi::testing::TempDir dir;
  auto robot = [](const std::string& inertial, const std::string& joint) {
    return "<robot name='x'><link name='a'><inertial><mass value='1'/>" + inertial +
           "</inertial></link><link name='b'/><joint name='j' type='revolute'><parent link='a'/>"
           "<child link='b'/>" + joint + "</joint></robot>";
  };
  const std::string inertia = "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/>";
  const std::string limit = "<axis xyz='0 1 0'/><limit lower='-1' upper='1' effort='10' velocity='5'/>";
  struct Case {
    std::string urdf, message;
  };
  const std::vector<Case> cases = {
      {robot(inertia, limit), ""},
      {robot(inertia, limit).replace(robot(inertia, limit).find("value='1'"), 9, "value='-2'"), "<mass value=\"-2\"> is not a number in [0, 100000]"},
      {robot("<inertia ixx='1' ixy='5' ixz='0' iyy='1' iyz='0' izz='1'/>", limit), "principal moments"},
      {robot("<inertia ixx='-1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/>", limit), "<inertia ixx=\"-1\">"},
      {robot(inertia, "<axis xyz='0 0 0'/><limit lower='-1' upper='1' effort='10' velocity='5'/>"), "has axis 0 0 0"},
      {robot(inertia, "<axis xyz='0 1 0'/><limit lower='-1' upper='1' effort='-3' velocity='5'/>"), "<limit effort=\"-3\">"},
      {robot(inertia, "<axis xyz='0 1 0'/><limit lower='1' upper='-1' effort='10' velocity='5'/>"), "limits [1, -1]"},
  };
  for (const Case& c : cases) {
    std::ofstream(dir / "x.urdf", std::ios::trunc) << c.urdf;
    try {
      LoadUrdf(dir / "x.urdf", {});
      EXPECT_TRUE(c.message.empty()) << "accepted: " << c.urdf;
    } catch (const core::FormatError& e) {
      EXPECT_FALSE(c.message.empty()) << "refused the sane robot: " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

TEST(ResolveUri, PackagePathsAndRelativeUris) {
  csi::testing::TempDir dir;
  std::filesystem::create_directories(dir / "pkgs/my_robot/meshes");
  EXPECT_EQ(ResolveUri("package://my_robot/meshes/a.stl", "/x", {dir / "pkgs"}), dir / "pkgs/my_robot/meshes/a.stl");
  EXPECT_EQ(ResolveUri("package://my_robot/meshes/a.stl", "/x", {dir / "pkgs/my_robot"}),
            dir / "pkgs/my_robot/meshes/a.stl");
  EXPECT_EQ(ResolveUri("file:///abs/a.stl", "/x", {}), "/abs/a.stl");
  EXPECT_EQ(ResolveUri("meshes/a.stl", "/x", {}), "/x/meshes/a.stl");
  EXPECT_THROW(ResolveUri("package://other/a.stl", "/x", {dir / "pkgs"}), core::InputError);
  setenv("ROS_PACKAGE_PATH", (dir / "pkgs").c_str(), 1);
  EXPECT_EQ(ResolveUri("package://my_robot/a.stl", "/x", {}), dir / "pkgs/my_robot/a.stl");
  unsetenv("ROS_PACKAGE_PATH");
}

}  // namespace
}  // namespace csi::robot
