#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mocap/mocap_io.h"
#include "test_util.h"

namespace csi::mocap {
namespace {

ImportOptions ZUp(double units = 1.0) {
  ImportOptions o;
  o.units_m = units;
  o.up_axis = "+z";
  o.forward_axis = "+x";
  return o;
}

Eigen::Matrix3d R(char axis, double deg) {
  Eigen::Vector3d a = axis == 'X' ? Eigen::Vector3d::UnitX() : axis == 'Y' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(deg * M_PI / 180, a).toRotationMatrix();
}

// A three-joint chain whose joints use different channel orders; the end positions computed by
// hand with R = R(ch1) R(ch2) R(ch3) per joint must match the importer's.
TEST(Bvh, EveryChannelOrderIsHonoured) {
  csi::testing::TempDir dir;
  core::WriteFileAtomically(dir / "chain.bvh", R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT A
  {
    OFFSET 0 0 1
    CHANNELS 3 Xrotation Yrotation Zrotation
    JOINT B
    {
      OFFSET 1 0 0
      CHANNELS 3 Yrotation Zrotation Xrotation
      End Site
      {
        OFFSET 0 1 0
      }
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.01
0 0 0 0 0 0 0 0 0 0 0 0
1 2 3 30 40 50 10 20 30 25 35 45
)");
  Clip clip = LoadMocap(dir / "chain.bvh", ZUp());
  ASSERT_EQ(clip.num_frames, 2);
  EXPECT_NEAR(clip.fps, 100.0, 1e-4);  // assimp stores the rate as float
  int end = clip.skeleton.size() - 1;
  std::vector<Eigen::Isometry3d> pose;
  GlobalPose(clip, 0, &pose);
  EXPECT_TRUE(pose[end].translation().isApprox(Eigen::Vector3d(1, 1, 1), 1e-6)) << pose[end].translation().transpose();
  GlobalPose(clip, 1, &pose);
  Eigen::Matrix3d hips = R('Z', 30) * R('X', 40) * R('Y', 50);
  Eigen::Matrix3d a = R('X', 10) * R('Y', 20) * R('Z', 30);
  Eigen::Matrix3d b = R('Y', 25) * R('Z', 35) * R('X', 45);
  Eigen::Vector3d expected = Eigen::Vector3d(1, 2, 3) + hips * (Eigen::Vector3d(0, 0, 1) + a * (Eigen::Vector3d(1, 0, 0) + b * Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(pose[end].translation().isApprox(expected, 1e-5)) << pose[end].translation().transpose() << " vs "
                                                                 << expected.transpose();
}

TEST(Bvh, UnitsAndAxesNormaliseToMetresZUp) {
  csi::testing::TempDir dir;
  // Y up, facing +Z, centimetres: a 100 cm tall stick.
  core::WriteFileAtomically(dir / "stick.bvh", R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Head
  {
    OFFSET 0 100 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 0 10
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.0333333
10 0 0 0 0 0 0 0 0
)");
  ImportOptions options;
  options.units_m = 0.01;
  options.up_axis = "+y";
  options.forward_axis = "+z";
  Clip clip = LoadMocap(dir / "stick.bvh", options);
  std::vector<Eigen::Isometry3d> pose;
  GlobalPose(clip, 0, &pose);
  // File +x (the subject's left when facing +z with y up) becomes world +y... or -y: x = up x fwd.
  EXPECT_TRUE(pose[1].translation().isApprox(Eigen::Vector3d(0, 0.1, 1.0), 1e-9)) << pose[1].translation().transpose();
  EXPECT_TRUE(pose[2].translation().isApprox(Eigen::Vector3d(0.1, 0.1, 1.0), 1e-9)) << pose[2].translation().transpose();
  EXPECT_THROW(FileToWorld("+y", "-y"), core::UsageError);
  EXPECT_THROW(FileToWorld("up", "+x"), core::UsageError);
}

TEST(Bvh, TruncatedAndMalformedFilesAreFormatErrors) {
  csi::testing::TempDir dir;
  std::string good = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  End Site
  {
    OFFSET 0 1 0
  }
}
MOTION
Frames: 3
Frame Time: 0.01
0 0 0 0 0 0
1 0 0 0 0 0
2 0 0 0 0 0
)";
  core::WriteFileAtomically(dir / "ok.bvh", good);
  EXPECT_NO_THROW(LoadMocap(dir / "ok.bvh", ZUp()));
  for (size_t cut : {good.size() / 4, good.size() / 2, good.find("MOTION") + 3}) {
    core::WriteFileAtomically(dir / "cut.bvh", good.substr(0, cut));
    EXPECT_THROW(LoadMocap(dir / "cut.bvh", ZUp()), core::FormatError) << "cut at " << cut;
  }
  std::string garbage = good;
  garbage.replace(garbage.find("2 0 0 0"), 1, "x");
  core::WriteFileAtomically(dir / "garbage.bvh", garbage);
  EXPECT_THROW(LoadMocap(dir / "garbage.bvh", ZUp()), core::FormatError);
  EXPECT_THROW(LoadMocap(dir / "missing.bvh", ZUp()), core::InputError);
  core::WriteFileAtomically(dir / "clip.xyz", "");
  EXPECT_THROW(LoadMocap(dir / "clip.xyz", ZUp()), core::UsageError);
}

// Values, not bytes (the issue "Hostile input, round 2"): every lie a BVH can tell about its own
// sizes and rates is refused before assimp believes it, naming the line and the value.
TEST(Bvh, LyingCountsRatesAndRowsAreRefusedByValue) {
  csi::testing::TempDir dir;
  const std::string good = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 1 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 1 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.01
0 0 0 0 0 0 0 0 0
1 0 0 0 0 0 0 0 0
)";
  core::WriteFileAtomically(dir / "ok.bvh", good);
  EXPECT_NO_THROW(LoadMocap(dir / "ok.bvh", ZUp()));
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"Frame Time: 0.01", "Frame Time: 0", "Frame Time: 0 s is outside"},
      {"Frame Time: 0.01", "Frame Time: 1e-308", "Frame Time: 1e-308"},
      {"Frame Time: 0.01", "Frame Time: nan", "Frame Time: nan"},
      {"Frame Time: 0.01", "Frame Time: inf", "Frame Time: inf"},
      {"Frame Time: 0.01", "Frame Time: -1", "Frame Time: -1"},
      {"Frame Time: 0.01", "Frame Time: 1e308", "Frame Time: 1e308"},
      {"Frames: 2", "Frames: 1000000000", "Frames: 1000000000 is not a count"},
      {"Frames: 2", "Frames: 0", "Frames: 0 is not a count"},
      {"Frames: 2", "Frames: 3", "only 2 frame rows where Frames: 3"},
      {"Frames: 2", "Frames: 1", "more frame rows where Frames: 1"},
      {"1 0 0 0 0 0 0 0 0", "1 0 0 0 0 0 0 0 0 7", "a frame of 10 values; the hierarchy declares 9"},
      {"CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation Yrotation",
       "a frame of 9 values; the hierarchy declares 6"},
      {"CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 0", "declares CHANNELS 0, not 1-6"},
      {"CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation", "declares CHANNELS 3 but names 1"},
      {"JOINT Spine", "JOINT Hips", "joint name 'Hips' is used twice"},
      {"JOINT Spine", std::string("JOINT Sp\0ine", 12), "no printable name"},
      {"1 0 0 0 0 0 0 0 0", "1 0 0 nan 0 0 0 0 0", "'nan' is not a finite number"},
      {"1 0 0 0 0 0 0 0 0", "1 1e300 0 0 0 0 0 0 0", "value 1e300 is beyond +-1e6"},
      {"OFFSET 0 1 0\n    CHANNELS", "OFFSET 0 1e300 0\n    CHANNELS", "OFFSET value '1e300' of joint 'Spine'"},
      {"OFFSET 0 1 0\n    CHANNELS", "OFFSET 0 1\n    CHANNELS", "OFFSET of joint 'Spine' has 2 values"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    core::WriteFileAtomically(dir / "bad.bvh", text);
    try {
      LoadMocap(dir / "bad.bvh", ZUp());
      ADD_FAILURE() << "accepted: " << c.to;
    } catch (const core::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.to << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("line "), std::string::npos) << e.what();
    }
  }
}

constexpr const char* kAsf = R"(:version 1.10
:name test
:units
  mass 1.0
  length 0.45
  angle deg
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name thigh
     direction 0 -1 0
     length 9
     axis 0 0 90 XYZ
    dof rx rz
  end
  begin
     id 2
     name shin
     direction 0 -1 0
     length 4.5
     axis 0 0 0 XYZ
    dof rx
  end
:hierarchy
  begin
    root thigh
    thigh shin
  end
)";

TEST(AsfAmc, UnitsAxesAndDofSubsets) {
  csi::testing::TempDir dir;
  core::WriteFileAtomically(dir / "07.asf", kAsf);
  core::WriteFileAtomically(dir / "07_01.amc", ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 3 0 0 0\nthigh 0 0\nshin 0\n"
                                               "2\nroot 1 2 3 0 0 90\nthigh 30 0\nshin 90\n");
  Clip clip = LoadMocap(dir / "07_01.amc", ZUp());  // finds 07.asf beside it
  ASSERT_EQ(clip.num_frames, 2);
  ASSERT_EQ(clip.skeleton.size(), 4);  // root, thigh, shin, shin_end
  const double inch = 0.0254 / 0.45;   // length 0.45: lengths are inches x 0.45
  std::vector<Eigen::Isometry3d> pose;
  GlobalPose(clip, 0, &pose);
  EXPECT_TRUE(pose[0].translation().isApprox(Eigen::Vector3d(1, 2, 3) * inch, 1e-9));
  EXPECT_TRUE(pose[2].translation().isApprox(Eigen::Vector3d(1, 2 - 9, 3) * inch, 1e-9)) << pose[2].translation().transpose();
  EXPECT_TRUE(pose[3].translation().isApprox(Eigen::Vector3d(1, 2 - 13.5, 3) * inch, 1e-9));
  // Frame 2: root yaw 90 about Z; thigh rx 30 in its own axis frame (rotated 90 about Z), so
  // the thigh swings about the world Y axis (before the root yaw): W = Rroot * C Rx(30) C^-1.
  GlobalPose(clip, 1, &pose);
  Eigen::Matrix3d c = R('Z', 90);
  Eigen::Matrix3d thigh = R('Z', 90) * c * R('X', 30) * c.transpose();
  Eigen::Matrix3d shin = thigh * R('X', 90);
  Eigen::Vector3d knee = Eigen::Vector3d(1, 2, 3) * inch + thigh * Eigen::Vector3d(0, -9, 0) * inch;
  Eigen::Vector3d tip = knee + shin * Eigen::Vector3d(0, -4.5, 0) * inch;
  EXPECT_TRUE(pose[2].translation().isApprox(knee, 1e-9)) << pose[2].translation().transpose() << " vs " << knee.transpose();
  EXPECT_TRUE(pose[3].translation().isApprox(tip, 1e-9)) << pose[3].translation().transpose() << " vs " << tip.transpose();
}

TEST(AsfAmc, BadFilesNameTheLine) {
  csi::testing::TempDir dir;
  // Each case rewrites the skeleton (07.asf) and the motion (07_02.amc) that LoadMocap pairs.
  auto expect_format_error = [&](const std::string& asf, const std::string& amc, const std::string& message) {
    core::WriteFileAtomically(dir / "07.asf", asf);
    core::WriteFileAtomically(dir / "07_02.amc", amc);
    try {
      LoadMocap(dir / "07_02.amc", ZUp());
      ADD_FAILURE() << "accepted: " << message;
    } catch (const core::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  const std::string asf = kAsf;
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = asf;
    return s.replace(s.find(from), from.size(), to);
  };
  expect_format_error(asf, "1\nroot 1 2 3 0 0 0\nthigh 0 0 0\n", "07_02.amc:3: 'thigh' has 3 values, the ASF declares 2");
  expect_format_error(asf, "1\nroot 1 2 3 0 0 0\nfemur 0 0\n", "unknown bone 'femur'");
  expect_format_error(asf, "1\nroot 1 2 3 0 0 0\n3\nroot 1 2 3 0 0 0\n", "frame 3 follows frame 1");
  expect_format_error(asf, "1\nroot 1 2 x 0 0 0\n", "non-numeric");
  expect_format_error(asf, "", "no frames");
  const std::string one_frame = "1\nroot 0 0 0 0 0 0\n";
  expect_format_error(asf.substr(0, asf.find(":hierarchy")), one_frame, "no :hierarchy below root");
  expect_format_error(asf.substr(0, asf.find("  end\n  begin")), one_frame, "unterminated bone block");
  // A root channel the ASF grammar does not have ("R"; fuzzing): it once indexed past the root's
  // three coordinates.
  expect_format_error(replaced("order TX TY TZ RX RY RZ", "order TX TY R RX RY RZ"), one_frame,
                      "07.asf:8: unknown root order channel 'R' (expected TX TY TZ RX RY RZ)");
  expect_format_error(replaced("dof rx rz", "dof rx rw"), one_frame, "unknown dof 'rw' (expected rx ry rz tx ty tz l)");
  core::WriteFileAtomically(dir / "10_01.amc", "1\n");
  EXPECT_THROW(LoadMocap(dir / "10_01.amc", ZUp()), core::InputError);  // no 10.asf
}

TEST(KeypointText, ReadsPointsAndRejectsRaggedLines) {
  csi::testing::TempDir dir;
  core::WriteFileAtomically(dir / "dog.txt", "0, 0.5, 0, 1, 0.5, 0\n0.1, 0.5, 0, 1.1, 0.5, 0\n");
  ImportOptions options;
  options.up_axis = "+y";
  options.forward_axis = "+x";
  options.amc_fps = 60;
  Clip clip = LoadMocap(dir / "dog.txt", options);
  EXPECT_EQ(clip.num_frames, 2);
  EXPECT_EQ(clip.skeleton.Find("kp1"), 2);
  std::vector<Eigen::Isometry3d> pose;
  GlobalPose(clip, 1, &pose);
  EXPECT_TRUE(pose[2].translation().isApprox(Eigen::Vector3d(1.1, 0, 0.5), 1e-12)) << pose[2].translation().transpose();
  core::WriteFileAtomically(dir / "bad.txt", "0, 0.5, 0\n0, 0.5\n");
  EXPECT_THROW(LoadMocap(dir / "bad.txt", options), core::FormatError);
  core::WriteFileAtomically(dir / "bad2.txt", "0, 0.5, zero\n");
  EXPECT_THROW(LoadMocap(dir / "bad2.txt", options), core::FormatError);
  // A finite value past +-1e6 (its velocities would overflow downstream) is damage.
  core::WriteFileAtomically(dir / "huge.txt", "0, 0.5, 0, 1, 0.5, 0\n0.1, 1e300, 0, 1.1, 0.5, 0\n");
  EXPECT_THROW(LoadMocap(dir / "huge.txt", options), core::FormatError);
  // A row of a million values is refused at its 3001st, before any skeleton is built.
  std::string wide;
  for (int k = 0; k < 1000000; ++k) wide += k ? ", 0" : "0";
  core::WriteFileAtomically(dir / "wide.txt", wide + "\n");
  try {
    LoadMocap(dir / "wide.txt", options);
    FAIL() << "a million-value row was read";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("wide.txt:1: more than 3000 values, 1000 keypoints at most"), std::string::npos) << e.what();
  }
}

TEST(Bvh, JointsNestedBeyondAnySkeletonAreRefusedBeforeAssimpRecursesIntoThem) {
  csi::testing::TempDir dir;
  std::string bvh = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (int i = 0; i < 50000; ++i) bvh += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n";
  core::WriteFileAtomically(dir / "deep.bvh", bvh);
  try {
    LoadMocap(dir / "deep.bvh", {});
    ADD_FAILURE() << "a BVH nesting 50001 joints was read";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("nests joints 50001 deep"), std::string::npos) << e.what();
  }
}

TEST(Crop, SecondsBeyondAnyClipSaturateToAFrameOutsideIt) {
  EXPECT_EQ(FrameAtSeconds(1.0, 30), 30);
  EXPECT_EQ(FrameAtSeconds(0.49 / 30, 30), 0);
  EXPECT_EQ(FrameAtSeconds(1e308, 30), std::numeric_limits<int>::max());
  EXPECT_EQ(FrameAtSeconds(std::nan(""), 30), std::numeric_limits<int>::max());
  EXPECT_EQ(FrameAtSeconds(-1e308, 30), std::numeric_limits<int>::min());
}

TEST(Resample, SlerpsRotationsAndKeepsDuration) {
  Clip clip;
  clip.fps = 120;
  clip.num_frames = 121;
  clip.skeleton.joints.push_back({"root", -1, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()});
  for (int f = 0; f < clip.num_frames; ++f) {
    clip.translations.push_back(Eigen::Vector3d(f / 120.0, 0, 0));
    clip.rotations.push_back(Eigen::Quaterniond(Eigen::AngleAxisd(f / 120.0, Eigen::Vector3d::UnitZ())));
  }
  Clip out = Resample(clip, 50);
  EXPECT_EQ(out.num_frames, 51);
  EXPECT_NEAR(out.duration_s(), 1.0, 1e-12);
  for (int f = 0; f < out.num_frames; ++f) {
    EXPECT_NEAR(out.translation(f, 0).x(), f / 50.0, 1e-9);
    EXPECT_NEAR(Eigen::AngleAxisd(out.rotation(f, 0)).angle(), f / 50.0, 1e-9);
  }
  EXPECT_THROW(Resample(clip, 0), core::UsageError);
  EXPECT_THROW(Crop(clip, 10, 200), core::UsageError);
  EXPECT_EQ(Crop(clip, 10, 19).num_frames, 10);
}

}  // namespace
}  // namespace csi::mocap
