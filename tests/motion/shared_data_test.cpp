// Retargeting real third-party mocap (../shared/data) onto the shipped robots.
//
// Thresholds. Humanoid targets copy each source segment's direction with the robot's own
// segment length, so what remains of the keypoint error is what the robot cannot do: H1 and
// BRUCE lack ankle roll, wrist and waist pitch/roll, contacts pin the feet and limits clip
// poses. Mean errors measured here are 1.7-2.9 cm on H1 (1.74 m) and 2.2 cm on BRUCE (0.63 m);
// the bounds are 4 cm (2.3 % of H1's height) and 3 cm, tight enough that a wrong map, swapped
// sides or a broken solver fail them. Quadruped toes are solved per leg and reach their targets
// to < 1 mm unless out of reach; 2 cm is the bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include "mocap/mocap_io.h"
#include "motion/interop.h"
#include "motion/retarget_clip.h"
#include "motion/quadruped_ik.h"
#include "motion/spacetime_ik.h"
#include "motion/targets.h"
#include "test_util.h"

namespace csi::motion {
namespace {

struct Case {
  const char* mocap;
  const char* map;
  const char* robot;
  double max_mean_error_m;
  double fps = 50.0;
  double end_s = -1.0;
};

struct Result {
  robot::Robot robot;
  Targets targets;
  RobotMotion motion;
  Quality quality;
  SkeletonMap map;
};

Result Retarget(const Case& c) {
  Result r{robot::LoadRobot(csi::testing::SourcePath(std::string("data/robots/") + c.robot + "/" + c.robot + ".yaml"), {},
                            false),
           {}, {}, {}, LoadSkeletonMap(csi::testing::SourcePath(std::string("data/maps/") + c.map + ".yaml"))};
  mocap::Clip clip = LoadSourceClip(csi::testing::SharedData(c.mocap), r.map.path, c.robot).clip;
  if (c.end_s > 0) clip = mocap::Crop(clip, 0, std::min(clip.num_frames - 1, static_cast<int>(c.end_s * clip.fps)));
  clip = mocap::Resample(clip, c.fps);
  r.targets = ComputeTargets(clip, r.robot, r.map);
  if (r.map.method == "humanoid") {
    r.motion = SolveSpacetimeIk(r.robot, r.map, r.targets, c.fps, SpacetimeOptions(), &r.quality);
  } else {
    r.motion = SolveQuadrupedIk(r.robot, r.map, r.targets, c.fps, QuadrupedOptions(), &r.quality);
  }
  return r;
}

// The robot point of the first keypoint on `link` without an offset (an ankle, a toe link).
Eigen::Vector3d LinkPoint(const Result& r, int frame, const std::string& link) {
  const int index = r.robot.model.FindLink(link);
  if (index < 0) {
    ADD_FAILURE() << "no link '" << link << "' on " << r.robot.config.name;
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  robot::RobotData data(r.robot.model);
  robot::ForwardKinematics(r.robot.model, data, r.motion.world_from_root[frame], r.motion.q[frame]);
  return data.world_from_link[index].translation();
}

// The same link on the robot's other side: an "_l" / "_r" suffix (BRUCE's ankle_pitch_link_l,
// whose "_link" is no side) or a "left" / "right" in the name (H1's left_ankle_link).
std::string OtherSide(std::string name) {
  const size_t n = name.size();
  if (n > 2 && name[n - 2] == '_' && (name[n - 1] == 'l' || name[n - 1] == 'r')) {
    name[n - 1] = name[n - 1] == 'l' ? 'r' : 'l';
    return name;
  }
  for (auto [a, b] : {std::pair<std::string, std::string>{"left", "right"}, {"right", "left"}}) {
    const size_t at = name.find(a);
    if (at != std::string::npos) return name.replace(at, a.size(), b);
  }
  return name;
}

void Check(const Case& c) {
  Result r = Retarget(c);
  const Quality& q = r.quality;
  std::printf("  %s -> %s: %d frames, scale %.3f, keypoint error mean %.2f cm max %.2f cm, penetration %.3f cm, "
              "sliding %.3f m/s, jerk %.0f rad/s^3\n",
              c.mocap, c.robot, r.motion.num_frames(), r.targets.scale, 100 * q.keypoint_error_mean_m,
              100 * q.keypoint_error_max_m, 100 * q.foot_penetration_max_m, q.foot_sliding_mean_m_s, q.jerk_mean_rad_s3);
  ASSERT_GT(r.motion.num_frames(), 10);
  for (int t = 0; t < r.motion.num_frames(); ++t) {
    ASSERT_TRUE(r.motion.q[t].allFinite()) << "NaN at frame " << t;
    ASSERT_TRUE(r.motion.world_from_root[t].matrix().allFinite()) << "NaN root at frame " << t;
  }
  EXPECT_EQ(q.joint_limit_violations, 0);
  EXPECT_LT(q.foot_penetration_max_m, 0.01);
  EXPECT_LT(q.keypoint_error_mean_m, c.max_mean_error_m);

  // Left is left: each left-side target is tracked by the robot's left leg, not its right.
  double same = 0, crossed = 0;
  for (int t = 0; t < r.motion.num_frames(); ++t) {
    if (r.map.method == "humanoid") {
      for (size_t k = 0; k < r.map.keypoints.size(); ++k) {
        const auto& kp = r.map.keypoints[k];
        if (kp.offset_in_link.norm() > 0 || kp.link.find("ankle") == std::string::npos) continue;
        const std::string other = OtherSide(kp.link);
        ASSERT_NE(other, kp.link) << "a side in the link's name";
        same += (LinkPoint(r, t, kp.link) - r.targets.keypoints[t][k]).norm();
        crossed += (LinkPoint(r, t, other) - r.targets.keypoints[t][k]).norm();
      }
    } else {
      // Each source hip and the robot leg that follows it lie on the same side of the body.
      for (size_t l = 0; l < r.map.legs.size(); ++l) {
        Eigen::Vector3d source_hip = r.targets.root[t].inverse() * r.targets.hips[t][l];
        Eigen::Vector3d robot_hip = r.motion.world_from_root[t].inverse() * LinkPoint(r, t, r.map.legs[l].hip_link);
        (source_hip.y() * robot_hip.y() > 0 ? same : crossed) += 1;
      }
    }
  }
  if (r.map.method == "humanoid") {
    EXPECT_LT(same, 0.5 * crossed) << "left and right look swapped";
  } else {
    // A dog's spine bends in turns, so a narrow shoulder may cross the root's midline briefly.
    EXPECT_LT(crossed, 0.05 * (same + crossed)) << "legs on the wrong side in " << crossed << " of " << same + crossed
                                               << " leg-frames";
  }
}

TEST(RetargetSharedData, CgspeedBvh131ToH1) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  Check({"mocap/cmu/bvh_cgspeed_subject131/131_01.bvh", "cmu_cgspeed_bvh_h1", "h1", 0.04});
}

TEST(RetargetSharedData, CgspeedBvh131ToBruce) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  Check({"mocap/cmu/bvh_cgspeed_subject131/131_01.bvh", "cmu_cgspeed_bvh_bruce", "bruce", 0.03});
}

TEST(RetargetSharedData, AsfAmc02ToH1) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  Check({"mocap/cmu/asf_amc/02_01.amc", "cmu_asf_h1", "h1", 0.04});
}

TEST(RetargetSharedData, Fbx07ToH1) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  Check({"mocap/cmu/fbx/07_01_cmu.fbx", "cmu_fbx_h1", "h1", 0.04});
}

TEST(RetargetSharedData, CharacterCreator002ToH1) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  Check({"mocap/cmu/bvh_iclone_rig/002_01.bvh", "character_creator_h1", "h1", 0.04});
}

TEST(RetargetSharedData, DogBvhToAlienGo) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  Check({"mocap/dog/mann_zhang2018_bvh/D1_009_KAN01_001.bvh", "zhang2018_dog_aliengo", "aliengo", 0.02, 50.0, 6.0});
}

// Dominant period of the joint trajectories: the sinusoid period (0.2-1.5 s) that explains the
// most variance, summed over joints; works on clips of about one cycle.
double GaitPeriod(const Eigen::MatrixXd& q, double dt) {
  const int frames = static_cast<int>(q.rows());
  double best = 0, best_period = 0;
  for (double period = 0.2; period <= 1.5; period += 0.005) {
    Eigen::MatrixXd basis(frames, 3);
    for (int t = 0; t < frames; ++t) {
      basis(t, 0) = std::cos(2 * M_PI * t * dt / period);
      basis(t, 1) = std::sin(2 * M_PI * t * dt / period);
      basis(t, 2) = 1.0;
    }
    Eigen::MatrixXd fit = basis * basis.colPivHouseholderQr().solve(q);
    double explained = (fit.rowwise() - q.colwise().mean()).squaredNorm();
    if (explained > best) {
      best = explained;
      best_period = period;
    }
  }
  return best_period;
}

// Against a reference nobody here made: AMP_for_hardware's AlienGo motions, retargeted by its
// authors from the same dog recordings (trot from dog_walk03, pace from dog_walk00).
void CompareWithAmpForHardware(const std::string& gait) {
  Case c{nullptr, "motion_imitation_dog_aliengo", "aliengo", 0.02, 60.0};
  std::string source = "mocap/dog/motion_imitation_dog_joint_pos/dog_" + gait + "_joint_pos.txt";
  c.mocap = source.c_str();
  Result ours = Retarget(c);
  Eigen::MatrixXd q(ours.motion.num_frames(), ours.robot.model.nq());
  double root_height = 0;
  for (int t = 0; t < ours.motion.num_frames(); ++t) {
    q.row(t) = ours.motion.q[t].transpose();
    root_height += ours.motion.world_from_root[t].translation().z() / ours.motion.num_frames();
  }
  double our_period = GaitPeriod(q, 1.0 / 60.0);
  double ref_period = 0, ref_height = 0;
  Eigen::VectorXd ref_min = Eigen::VectorXd::Constant(12, INFINITY), ref_max = -ref_min;
  int clips = 0;
  for (int i = 0; i < 3; ++i) {
    FramesJson ref = ReadFramesJson(csi::testing::SharedData("reference/amp_for_hardware_aliengo/mocap_motions_aliengo/" +
                                                             gait + std::to_string(i) + ".txt"));
    ASSERT_EQ(ref.frames.cols(), 61);
    Eigen::MatrixXd joints = ref.frames.middleCols(7, 12);
    ref_period += GaitPeriod(joints, ref.frame_duration_s);
    ref_height += ref.frames.col(2).mean();
    ref_min = ref_min.cwiseMin(joints.colwise().minCoeff().transpose());
    ref_max = ref_max.cwiseMax(joints.colwise().maxCoeff().transpose());
    ++clips;
  }
  ref_period /= clips;
  ref_height /= clips;
  std::printf("  %s: gait period %.3f s vs reference %.3f s (%+.1f %%); root height %.3f m vs %.3f m (%+.1f cm)\n",
              gait.c_str(), our_period, ref_period, 100 * (our_period / ref_period - 1), root_height, ref_height,
              100 * (root_height - ref_height));
  EXPECT_NEAR(our_period, ref_period, 0.10 * ref_period);
  EXPECT_NEAR(root_height, ref_height, 0.03);
  Eigen::VectorXd our_min = q.colwise().minCoeff().transpose(), our_max = q.colwise().maxCoeff().transpose();
  for (int j = 0; j < 12; ++j) {
    std::printf("    %-16s ours [%6.2f, %6.2f]  reference [%6.2f, %6.2f]\n",
                ours.robot.model.actuated_joint(j).name.c_str(), our_min[j], our_max[j], ref_min[j], ref_max[j]);
    EXPECT_LT(std::max(our_min[j], ref_min[j]), std::min(our_max[j], ref_max[j]) + 0.05)
        << ours.robot.model.actuated_joint(j).name << " ranges do not overlap";
  }
}

TEST(RetargetSharedData, DogTrotMatchesAmpForHardware) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  CompareWithAmpForHardware("trot");
}

TEST(RetargetSharedData, DogPaceMatchesAmpForHardware) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  CompareWithAmpForHardware("pace");
}


// Every real file in ../shared/data/mocap with --map auto: a shipped map fits it for every
// robot of its kind, and every quality gate passes except where the clip itself is what a gate
// flags (listed with the reason). The README's table is `build/bench/retarget_table`.
// CMU 06_10's turn on the spot steps with 3-4 cm lifts; at BRUCE's scale (0.42) they are
// 1.5-2.5 cm, under the default contact height (3 cm), so the feet are held on the floor and
// slide round with the body (docs/notebook/2026-12-16-learning-locomotion-on-a-cpu.md). A lower contact height keeps the steps.
TEST(RetargetSharedData, ContactHeightKeepsSmallStepsOfATurnOnBruce) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  robot::Robot bruce = robot::LoadRobot(csi::testing::SourcePath("data/robots/bruce/bruce.yaml"), {}, false);
  SourceClip source = LoadSourceClip(csi::testing::SharedData("mocap/cmu/bvh_iclone_rig/006_10.bvh"), "auto", "bruce");
  mocap::Clip turn = mocap::Crop(source.clip, static_cast<int>(2.0 * source.clip.fps), static_cast<int>(7.5 * source.clip.fps));
  auto highest_lift = [&](double contact_height) {
    SpacetimeOptions options;
    options.contact_height = contact_height;
    RobotMotion motion = RetargetClip(bruce, source.map, turn, 50, options).motion;
    auto heights = SoleHeights(bruce, motion, FootSolePoints(bruce));
    double lift = 0.0;
    for (const auto& frame : heights)
      for (double h : frame) lift = std::max(lift, h);
    return lift;
  };
  EXPECT_LT(highest_lift(SpacetimeOptions().contact_height), 0.006) << "the default pins the small steps";
  EXPECT_GT(highest_lift(0.01), 0.02) << "a 1 cm contact height keeps them";
}

TEST(RetargetSharedData, EveryRealFileWithMapAuto) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  const std::map<std::string, std::string> expected_failures = {
      {"49_08_cmu.fbx", "root_tilt"},         // a cartwheel: upside down for half of it
      {"D1_008_KAN01_001.bvh", "joint_limits"},  // the dog lies down: AlienGo's calf stays folded at its limit
  };
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(csi::testing::SharedData("mocap"))) {
    const std::string name = entry.path().filename().string(), ext = entry.path().extension().string();
    if (ext == ".bvh" || ext == ".fbx" || ext == ".amc" || name.find("_joint_pos.txt") != std::string::npos) {
      files.push_back(entry.path().string());
    }
  }
  ASSERT_GE(files.size(), 30u);
  std::map<std::string, robot::Robot> robots;
  for (const char* name : {"h1", "bruce", "aliengo"}) {
    robots.emplace(name, robot::LoadRobot(csi::testing::SourcePath(std::string("data/robots/") + name + "/" + name + ".yaml"), {}, false));
  }
  for (const auto& path : files) {
    const std::string file = std::filesystem::path(path).filename().string();
    const bool dog = path.find("/dog/") != std::string::npos;
    for (const char* robot_name : dog ? std::vector<const char*>{"aliengo"} : std::vector<const char*>{"h1", "bruce"}) {
      SCOPED_TRACE(file + " -> " + robot_name);
      SourceClip source = LoadSourceClip(path, "auto", robot_name);
      RetargetedClip solved = RetargetClip(robots.at(robot_name), source.map, source.clip, 50, SpacetimeOptions::WithIterations(6));
      auto expected = expected_failures.find(file);
      EXPECT_EQ(FailedGates(solved.gates), expected == expected_failures.end() ? "" : expected->second);
      EXPECT_LT(solved.quality.keypoint_error_mean_m, dog ? 0.02 : std::string(robot_name) == "h1" ? 0.05 : 0.03);
      EXPECT_EQ(solved.quality.joint_limit_violations, 0);
    }
  }
}

// Every clip of ../shared/data with its map inferred (--map infer) retargets to within 1 cm of
// its shipped map's keypoint error or better: the human clips on H1 and on BRUCE, the dog BVHs on
// AlienGo (each clip's first 2 s). Keypoint files have no hierarchy to infer from: refused.
TEST(RetargetSharedData, EveryClipWithAnInferredMapMatchesItsShippedMap) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  std::vector<std::string> human, dog, keypoints;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(csi::testing::SharedData("mocap"))) {
    const std::string ext = entry.path().extension().string(), path = entry.path().string();
    const bool is_dog = path.find("/dog/") != std::string::npos;
    if (ext == ".bvh" || ext == ".fbx" || ext == ".amc") (is_dog ? dog : human).push_back(path);
    if (path.find("_joint_pos.txt") != std::string::npos) keypoints.push_back(path);
  }
  std::sort(human.begin(), human.end());
  std::sort(dog.begin(), dog.end());
  ASSERT_GE(human.size(), 20u);
  ASSERT_GE(dog.size(), 10u);
  for (const char* robot_name : {"h1", "bruce", "aliengo"}) {
    const robot::Robot robot = robot::LoadRobot(csi::testing::SourcePath(std::string("data/robots/") + robot_name + "/" + robot_name + ".yaml"), {}, false);
    for (const auto& path : std::string(robot_name) == "aliengo" ? dog : human) {
      SCOPED_TRACE(std::filesystem::path(path).filename().string() + " -> " + robot_name);
      double error[2];
      for (int k = 0; k < 2; ++k) {
        SourceClip source = LoadSourceClip(path, k == 0 ? "auto" : "infer", robot_name);
        if (k == 1) EXPECT_EQ(source.map.family, "inferred");
        const mocap::Clip clip = mocap::Crop(source.clip, 0, std::min(source.clip.num_frames - 1, static_cast<int>(2 * source.clip.fps)));
        error[k] = RetargetClip(robot, source.map, clip, 50, SpacetimeOptions::WithIterations(6)).quality.keypoint_error_mean_m;
      }
      // No worse than 1 cm; it may be better (005_02, a spin, on H1: 2.7 cm against the shipped 4.7).
      EXPECT_LE(error[1], error[0] + 0.01) << "shipped " << error[0] << " m, inferred " << error[1] << " m";
    }
  }
  for (const auto& path : keypoints) {
    try {
      LoadSourceClip(path, "infer", "aliengo");
      ADD_FAILURE() << path << ": a keypoint file was inferred";
    } catch (const core::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("keypoint file"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace csi::motion
