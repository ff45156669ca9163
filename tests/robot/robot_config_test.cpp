#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "core/atomic_file.h"
#include "core/error.h"
#include "robot/kinematics.h"
#include "robot/robot_config.h"
#include "test_util.h"

namespace csi::robot {
namespace {

std::string Yaml(const std::string& name) { return csi::testing::SourcePath("data/robots/" + name + "/" + name + ".yaml"); }

TEST(RobotConfig, ShippedRobotPathWorksFromAnyDirectory) {
  const std::filesystem::path before = std::filesystem::current_path();
  csi::testing::TempDir elsewhere;
  std::filesystem::current_path(elsewhere.path());
  const std::string path = ShippedRobotPath("bruce");
  const std::string missing = ShippedRobotPath("no_such_robot");
  std::filesystem::current_path(before);
  EXPECT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_EQ(LoadRobot(path, {}).config.name, "bruce");
  EXPECT_EQ(missing, "data/robots/no_such_robot/no_such_robot.yaml");  // the error names the usual place
}

TEST(RobotConfig, ShippedRobotsAreConsistent) {
  for (const char* name : {"h1", "bruce", "aliengo"}) {
    Robot robot = LoadRobot(Yaml(name), {});
    EXPECT_EQ(robot.model.nq(), static_cast<int>(robot.config.joints.size()));
    EXPECT_TRUE(MirrorProblems(robot).empty()) << name << ": " << MirrorProblems(robot).front();
    for (const auto& joint : robot.config.joints) {
      EXPECT_GT(joint.kp, 0) << joint.name;
      EXPECT_GT(joint.kd, 0) << joint.name;
      EXPECT_GT(joint.torque_limit, 0) << joint.name;
    }
    // base_height is the root's height above the ground (the lowest geometry) in the default
    // pose, and the feet are what touches it.
    RobotData data(robot.model);
    ForwardKinematics(robot.model, data, Eigen::Isometry3d::Identity(), robot.DefaultPose());
    Eigen::Vector3d lower, upper;
    ASSERT_TRUE(GeometryBounds(robot.model, data, &lower, &upper));
    EXPECT_NEAR(robot.config.base_height, -lower.z(), 0.005) << name;
    ASSERT_FALSE(robot.config.feet.empty());
    for (const auto& foot : robot.config.feet) {
      const auto& ee = robot.config.end_effectors[robot.EndEffectorIndex(foot)];
      double z = (data.world_from_link[robot.model.FindLink(ee.link)] * ee.offset_in_link).z();
      EXPECT_NEAR(z, lower.z(), 0.03) << name << " " << foot << " is not at the ground";
    }
  }
}

TEST(RobotConfig, MirrorMapMapsLeftToRight) {
  Robot robot = LoadRobot(Yaml("h1"), {});
  for (const auto& joint : robot.config.joints) {
    if (joint.name.rfind("left_", 0) == 0) EXPECT_EQ(joint.mirror, "right_" + joint.name.substr(5));
  }
  EXPECT_EQ(robot.config.end_effectors[robot.EndEffectorIndex("left_hand")].mirror, "right_hand");
}

// Each case edits the shipped h1.yaml and expects FormatError with a telling message.
TEST(RobotConfig, BadYamlIsAFormatErrorNamingTheProblem) {
  std::string good = core::ReadFile(Yaml("h1"));
  csi::testing::TempDir dir;
  std::filesystem::copy(csi::testing::SourcePath("data/robots/h1/h1.urdf"), dir / "h1.urdf");
  struct Case {
    std::string from, to, message;
  };
  std::vector<Case> cases = {
      {"floating_base: true", "floating_base: true\ncolour: red", "unknown key 'colour'"},
      {"mirror: right_hip_yaw_joint", "mirror: right_knee_joint", "not symmetric"},
      {"default: 0.3", "default: 3.5", "outside its limits"},
      {"link: left_elbow_link", "link: left_hand_link", "not in the URDF"},
      {"name: torso_joint", "name: waist_joint", "not in"},
      {"kp: 300", "kp: -1", "has kp -1, expected in [0, 1e+06]"},
      {"kp: 300", "kp: 1e308", "has kp 1e+308"},
      {"kp: 300", "kp: .nan", "has kp nan"},
      {"default: 0.3", "default: .inf", "non-finite default"},
      {"mirror_sign: -1", "mirror_sign: 2", "mirror_sign 2"},
      {"feet: [left_foot, right_foot]", "feet: [left_foot, left_paw]", "foot 'left_paw'"},
      {"feet: [left_foot, right_foot]", "feet: []", "feet: [] but a floating-base robot"},
      {"base_height: 1.034", "base_height: -1", "base_height -1 m, expected in [0, 10]"},
      {"base_height: 1.034", "base_height: 1e20", "base_height 1e+20 m"},
      {"base_height: 1.034", "base_height: 0", "base_height 0.000000 but a floating-base robot"},
      {"urdf: h1.urdf", "urdf: [1, 2]", "wrong type"},
  };
  for (const Case& c : cases) {
    std::string text = std::regex_replace(good, std::regex(std::regex_replace(c.from, std::regex(R"([\[\]])"), R"(\$&)")),
                                          c.to, std::regex_constants::format_first_only);
    ASSERT_NE(text, good) << "case did not apply: " << c.from;
    core::WriteFileAtomically(dir / "h1.yaml", text);
    try {
      LoadRobot(dir / "h1.yaml", {});
      ADD_FAILURE() << "accepted: " << c.to;
    } catch (const core::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(LoadRobot(dir / "missing.yaml", {}), core::InputError);
}

TEST(MirrorProblems, CatchAWrongSign) {
  csi::testing::TempDir dir;
  std::filesystem::copy(csi::testing::SourcePath("data/robots/h1/h1.urdf"), dir / "h1.urdf");
  std::string text = core::ReadFile(Yaml("h1"));
  for (const char* side : {"left", "right"}) {
    std::string entry = std::string("mirror: ") + (side[0] == 'l' ? "right" : "left") + "_knee_joint, mirror_sign: 1";
    size_t at = text.find(entry);
    ASSERT_NE(at, std::string::npos) << entry;
    text.replace(at, entry.size(), std::string("mirror: ") + (side[0] == 'l' ? "right" : "left") + "_knee_joint, mirror_sign: -1");
  }
  core::WriteFileAtomically(dir / "h1.yaml", text);
  std::vector<std::string> problems = MirrorProblems(LoadRobot(dir / "h1.yaml", {}));
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("left_knee_joint' mirror_sign is -1, the geometry says 1"), std::string::npos) << problems[0];
}

TEST(LoadRobot, BareUrdfActuatesEveryJointWithDefaultsInsideLimits) {
  csi::testing::TempDir dir;
  std::filesystem::copy(csi::testing::SourcePath("data/robots/aliengo/aliengo.urdf"), dir / "a.urdf");
  Robot robot = LoadRobot(dir / "a.urdf", {});
  EXPECT_EQ(robot.model.nq(), 12);
  EXPECT_TRUE(robot.config.yaml_path.empty());
  Eigen::VectorXd q = robot.DefaultPose();
  for (int i = 0; i < robot.model.nq(); ++i) {
    EXPECT_GE(q[i], robot.model.actuated_joint(i).limits.lower);
    EXPECT_LE(q[i], robot.model.actuated_joint(i).limits.upper);
  }
  EXPECT_THROW(LoadRobot(dir / "a.txt", {}), core::UsageError);
}

}  // namespace
}  // namespace csi::robot
