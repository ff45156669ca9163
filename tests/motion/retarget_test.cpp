// Retargeting on the shipped demo clips (no third-party data needed).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "core/atomic_file.h"
#include "core/error.h"
#include "formats/artifact.h"
#include "mocap/mocap_io.h"
#include "motion/interop.h"
#include "motion/retarget_clip.h"
#include "motion/quadruped_ik.h"
#include "motion/spacetime_ik.h"
#include "motion/targets.h"
#include "shipped_robot.h"
#include "test_util.h"

namespace csi::motion {
namespace {

robot::Robot Robot(const std::string& name) { return csi::testing::LoadShippedRobot(name); }

SkeletonMap Map(const std::string& name) { return LoadSkeletonMap(csi::testing::SourcePath("data/maps/" + name + ".yaml")); }

RobotMotion RetargetDemo(const std::string& clip_name, const robot::Robot& robot, const SkeletonMap& map, Quality* quality) {
  mocap::Clip clip = mocap::Resample(LoadSourceClip(csi::testing::SourcePath("data/mocap/demo/" + clip_name + ".bvh"), map.path, map.robot).clip, 50);
  return SolveSpacetimeIk(robot, map, ComputeTargets(clip, robot, map), 50, SpacetimeOptions(), quality);
}

TEST(Retarget, DemoWalkOntoH1MeetsTheQualityBounds) {
  robot::Robot h1 = Robot("h1");
  Quality quality;
  RobotMotion motion = RetargetDemo("walk", h1, Map("cmu_cgspeed_bvh_h1"), &quality);
  EXPECT_EQ(motion.num_frames(), 201);
  EXPECT_LT(quality.keypoint_error_mean_m, 0.04);
  EXPECT_EQ(quality.joint_limit_violations, 0);
  EXPECT_LT(quality.foot_penetration_max_m, 0.01);
  EXPECT_GT(quality.contact_fraction, 0.2);  // walking: feet on the ground a good part of the time
  // It walks forward (the clip moves +Z in the file, +X in the world) about 1 m/s.
  double distance = motion.world_from_root.back().translation().x() - motion.world_from_root.front().translation().x();
  EXPECT_NEAR(distance / 4.0, 1.0, 0.15);
  formats::Artifact artifact = MotionArtifact(h1, motion, quality);
  artifact.meta()["source"] = "walk.bvh";
  artifact.meta()["map"] = "cmu_cgspeed_bvh_h1";
  EXPECT_TRUE(formats::ValidateArtifact(artifact).empty()) << formats::ValidateArtifact(artifact).front();
  // Stored velocities are the derivatives of the stored positions.
  auto q = artifact.Get("joint_pos").Values<double>();
  auto qd = artifact.Get("joint_vel").Values<double>();
  const int nq = h1.model.nq();
  for (int t = 1; t + 1 < motion.num_frames(); t += 17) {
    for (int i = 0; i < nq; ++i) EXPECT_NEAR(qd[t * nq + i], (q[(t + 1) * nq + i] - q[(t - 1) * nq + i]) * 25.0, 1e-9);
  }
}

TEST(Retarget, WaveRaisesTheRightHandNotTheLeft) {
  for (const char* robot_name : {"h1"}) {
    robot::Robot robot = Robot(robot_name);
    Quality quality;
    RobotMotion motion = RetargetDemo("wave", robot, Map(std::string("cmu_cgspeed_bvh_") + robot_name), &quality);
    robot::RobotData data(robot.model);
    int right = robot.EndEffectorIndex("right_hand"), left = robot.EndEffectorIndex("left_hand");
    for (int t = 0; t < motion.num_frames(); t += 20) {
      robot::ForwardKinematics(robot.model, data, motion.world_from_root[t], motion.q[t]);
      auto ee = [&](int e) {
        return data.world_from_link[robot.model.FindLink(robot.config.end_effectors[e].link)] *
               robot.config.end_effectors[e].offset_in_link;
      };
      EXPECT_GT(ee(right).z(), ee(left).z() + 0.3) << "frame " << t;
      Eigen::Vector3d right_in_root = motion.world_from_root[t].inverse() * ee(right);
      EXPECT_LT(right_in_root.y(), 0) << "the right hand is on the robot's right (-y)";
    }
  }
}

TEST(Retarget, DemoClipsOntoBruce) {
  robot::Robot bruce = Robot("bruce");
  for (const char* clip : {"walk", "march", "stand"}) {
    Quality quality;
    RetargetDemo(clip, bruce, Map("cmu_cgspeed_bvh_bruce"), &quality);
    EXPECT_LT(quality.keypoint_error_mean_m, 0.03) << clip;
    EXPECT_EQ(quality.joint_limit_violations, 0) << clip;
    EXPECT_LT(quality.foot_penetration_max_m, 0.01) << clip;
  }
}

TEST(Retarget, MapAndSkeletonMismatchesAreFormatErrors) {
  robot::Robot h1 = Robot("h1"), bruce = Robot("bruce");
  SkeletonMap map = Map("cmu_cgspeed_bvh_h1");
  mocap::Clip clip = LoadSourceClip(csi::testing::SourcePath("data/mocap/demo/walk.bvh"), map.path, "h1").clip;
  EXPECT_THROW(ComputeTargets(clip, bruce, map), core::FormatError);  // written for another robot
  SkeletonMap missing_joint = map;
  missing_joint.keypoints[1].source = "LeftShin";
  try {
    ComputeTargets(clip, h1, missing_joint);
    ADD_FAILURE();
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("names joint 'LeftShin'"), std::string::npos) << e.what();
  }
  SkeletonMap missing_link = map;
  missing_link.keypoints[0].link = "left_thigh_link";
  EXPECT_THROW(ComputeTargets(clip, h1, missing_link), core::FormatError);

  csi::testing::TempDir dir;
  std::string text = core::ReadFile(csi::testing::SourcePath("data/maps/cmu_cgspeed_bvh_h1.yaml"));
  for (auto [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"method: humanoid", "method: hexapod"},
           {"robot: h1", "robot: h1\ncolour: red"},
           {"parent: LeftHip,", "parent: LeftElbow,"},
           {"weight: 1.5", "weight: -1"},
           {"skeleton: cmu_cgspeed_bvh", "skeleton: cmu_cgspeed_bvh\n  units_m: -2"},
           {"skeleton: cmu_cgspeed_bvh", "skeleton: cmu_cgspeed_bvh\n  up_axis: up"},
       }) {
    std::string edited = std::regex_replace(text, std::regex(from), to, std::regex_constants::format_first_only);
    ASSERT_NE(edited, text) << from;
    core::WriteFileAtomically(dir / "map.yaml", edited);
    EXPECT_THROW(LoadSkeletonMap(dir / "map.yaml"), core::FormatError) << to;
  }
}

TEST(Interop, AmpForHardwareLayoutRoundTrips) {
  robot::Robot aliengo = Robot("aliengo");
  SkeletonMap map = Map("motion_imitation_dog_aliengo");
  csi::testing::TempDir dir;
  // Four toes stepping in place under a still body, as keypoints (Y up).
  std::ofstream txt(dir / "dog.txt");
  for (int f = 0; f < 60; ++f) {
    std::vector<double> kp(27 * 3, 0.0);
    auto set = [&](int k, double x, double y, double z) { kp[3 * k] = x; kp[3 * k + 1] = y; kp[3 * k + 2] = z; };
    set(0, -0.2, 0.45, 0);
    set(3, 0.25, 0.45, 0);
    set(6, 0.22, 0.42, -0.07);
    set(11, 0.22, 0.42, 0.07);
    set(16, -0.22, 0.42, -0.07);
    set(20, -0.22, 0.42, 0.07);
    double lift = 0.05 * std::max(0.0, std::sin(2 * M_PI * f / 30.0));
    set(10, 0.22, 0.02 + lift, -0.08);
    set(15, 0.22, 0.02, 0.08);
    set(19, -0.22, 0.02, -0.08);
    set(23, -0.22, 0.02 + lift, 0.08);
    for (size_t i = 0; i < kp.size(); ++i) txt << kp[i] << (i + 1 < kp.size() ? ", " : "\n");
  }
  txt.close();
  // --map auto finds the keypoint family, and its units (metres) and up axis (Y) from the data.
  SourceClip automatic = LoadSourceClip(dir / "dog.txt", "auto", "aliengo");
  EXPECT_EQ(automatic.map.family, "motion_imitation_dog");
  EXPECT_EQ(automatic.detected.units_m, 1.0);
  EXPECT_EQ(automatic.detected.up_axis, "+y");
  mocap::Clip clip = LoadSourceClip(dir / "dog.txt", map.path, "aliengo").clip;
  Quality quality;
  RobotMotion motion = SolveQuadrupedIk(aliengo, map, ComputeTargets(clip, aliengo, map), 60, QuadrupedOptions(), &quality);
  EXPECT_LT(quality.keypoint_error_mean_m, 0.01);
  EXPECT_LT(quality.foot_penetration_max_m, 1e-6);
  formats::Artifact artifact = MotionArtifact(aliengo, motion, quality);
  WriteFramesJson(dir / "amp.txt", aliengo, artifact, FramesLayout::kAmpForHardware);
  WriteFramesJson(dir / "mi.txt", aliengo, artifact, FramesLayout::kMotionImitation);
  FramesJson amp = ReadFramesJson(dir / "amp.txt"), mi = ReadFramesJson(dir / "mi.txt");
  ASSERT_EQ(amp.frames.cols(), 61);
  ASSERT_EQ(mi.frames.cols(), 19);
  ASSERT_EQ(amp.frames.rows(), 60);
  EXPECT_NEAR(amp.frame_duration_s, 1.0 / 60, 1e-12);
  auto q = artifact.Get("joint_pos").Values<double>();
  for (int t = 0; t < 60; ++t) {
    for (int i = 0; i < 12; ++i) {
      EXPECT_NEAR(amp.frames(t, 7 + i), q[t * 12 + i], 1e-12);
      EXPECT_NEAR(mi.frames(t, 7 + i), q[t * 12 + i], 1e-12);
    }
    // Feet in the root frame lie below the trunk.
    for (int f = 0; f < 4; ++f) EXPECT_LT(amp.frames(t, 19 + 3 * f + 2), -0.25);
  }
  // Theirs feed ours: both layouts read back into the same motion.
  for (const FramesJson* frames : {&amp, &mi}) {
    RobotMotion imported = MotionFromFramesJson(aliengo, *frames, "x");
    ASSERT_EQ(imported.num_frames(), motion.num_frames());
    EXPECT_NEAR(imported.fps, 60, 1e-9);
    for (int t = 0; t < motion.num_frames(); t += 7) {
      EXPECT_TRUE(imported.q[t].isApprox(motion.q[t], 1e-12));
      EXPECT_TRUE(imported.world_from_root[t].isApprox(motion.world_from_root[t], 1e-9));
    }
  }
  EXPECT_THROW(MotionFromFramesJson(Robot("h1"), mi, "x"), core::FormatError);  // 19 values, H1 needs 26
  core::WriteFileAtomically(dir / "bad.txt", "{\"FrameDuration\": 0.02, \"Frames\": [[1, 2], [3]]}");
  EXPECT_THROW(ReadFramesJson(dir / "bad.txt"), core::FormatError);
  core::WriteFileAtomically(dir / "bad2.txt", "not json");
  EXPECT_THROW(ReadFramesJson(dir / "bad2.txt"), core::FormatError);
  // A frame time that is damage, not a recording: 1e9 s resampled to nothing, 1e5 s to
  // millions of frames, a string or none at all.
  for (const char* duration : {"1e9", "1e5", "0", "-0.02", "1e-9", "\"0.02\"", "null"}) {
    core::WriteFileAtomically(dir / "bad3.txt", std::string("{\"FrameDuration\": ") + duration +
                                                    ", \"Frames\": [[0, 0, 0, 0, 0, 0, 1]]}");
    try {
      ReadFramesJson(dir / "bad3.txt");
      ADD_FAILURE() << "FrameDuration " << duration << " was accepted";
    } catch (const core::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("is not a frame time in [0.0001, 1] s"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace csi::motion
