#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/run_tool.h"
#include "formats/artifact.h"
#include "robot/kinematics.h"
#include "robot/robot_config.h"
#include "skills/cmu_index.h"
#include "skills/label.h"
#include "skills/manifest.h"
#include "motion/skeleton_map.h"
#include "test_util.h"

namespace csi::skills {
namespace {

std::string Repo(const std::string& p) { return csi::testing::SourcePath(p); }

formats::Artifact Build(const std::string& manifest, const std::string& extra = "") {
  Options options;
  options.manifest = manifest;
  options.output = "unused.npz";
  options.suggest_captions = extra;
  return BuildDataset(options);
}

TEST(Label, MirroredWaveIsTheReflectionOfTheWave) {
  formats::Artifact d = Build(Repo("data/skills/demo_h1.yaml"));
  EXPECT_TRUE(formats::ValidateArtifact(d).empty());
  robot::Robot robot = robot::LoadRobot(Repo("data/robots/h1/h1.yaml"), {}, false);
  const auto& labels = d.meta()["labels"];
  ASSERT_EQ(labels[2]["name"], "Wave Right Hand");
  ASSERT_EQ(labels[3]["name"], "Wave Left Hand");
  EXPECT_EQ(labels[3]["captions"][0], "wave hello with the left hand");
  auto start = d.Get("clip_start").Values<int64_t>();
  auto length = d.Get("clip_length").Values<int64_t>();
  auto clip_label = d.Get("clip_label").Values<int32_t>();
  ASSERT_EQ(clip_label[2], 2);
  ASSERT_EQ(clip_label[3], 3);
  ASSERT_EQ(length[2], length[3]);
  auto ee = d.Get("ee_pos").Values<double>();
  auto q = d.Get("joint_pos").Values<double>();
  const int ne = static_cast<int>(robot.config.end_effectors.size()), nq = robot.model.nq();
  const int left = robot.EndEffectorIndex("left_hand"), right = robot.EndEffectorIndex("right_hand");
  double raised = 0;
  for (int64_t t = 0; t < length[2]; ++t) {
    int64_t a = start[2] + t, b = start[3] + t;
    // The mirrored left hand is the original right hand reflected across the x-z plane.
    EXPECT_NEAR(ee[(b * ne + left) * 3 + 0], ee[(a * ne + right) * 3 + 0], 1e-9);
    EXPECT_NEAR(ee[(b * ne + left) * 3 + 1], -ee[(a * ne + right) * 3 + 1], 1e-9);
    EXPECT_NEAR(ee[(b * ne + left) * 3 + 2], ee[(a * ne + right) * 3 + 2], 1e-9);
    raised += ee[(b * ne + left) * 3 + 2] - ee[(b * ne + right) * 3 + 2];
    // Joint values follow the mirror map and its signs.
    for (int i = 0; i < nq; ++i) {
      const auto& joint = robot.config.joints[i];
      int m = robot.model.joints()[robot.model.FindJoint(joint.mirror)].q_idx;
      EXPECT_NEAR(q[b * nq + i], joint.mirror_sign * q[a * nq + m], 1e-12) << joint.name;
    }
  }
  EXPECT_GT(raised / length[2], 0.3) << "the mirrored clip waves with the left hand";
}

class ManifestErrors : public ::testing::Test {
 protected:
  void SetUp() override { base_ = "robot: " + Repo("data/robots/h1/h1.yaml") + "\nfps: 50\n"; }
  std::string Clip(const std::string& source, const std::string& extra = "", const std::string& label = "Walk") {
    return "  - {source: " + source + ", map: " + Repo("data/maps/cmu_cgspeed_bvh_h1.yaml") + ", label: " + label +
           (extra.empty() ? "" : ", " + extra) + "}\n";
  }
  // Runs csi-label's Run through RunTool and returns its exit code; the output must not exist.
  int ExitCode(const std::string& manifest_text) {
    core::WriteFileAtomically(dir_ / "m.yaml", manifest_text);
    std::vector<std::string> args = {"csi-label", dir_ / "m.yaml", "-o", dir_ / "out.npz", "--log_level", "quiet"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    Options options;
    int rc = core::RunTool(static_cast<int>(argv.size()), argv.data(), {"csi-label", ""},
                           [&](CLI::App& app) { options.Register(app); }, [&] { skills::Run(options); });
    if (rc != 0) {
      EXPECT_FALSE(std::filesystem::exists(dir_ / "out.npz")) << "a failed run left its output";
    }
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out.npz.tmp"));
    return rc;
  }
  csi::testing::TempDir dir_;
  std::string base_;
  std::string walk_ = Repo("data/mocap/demo/walk.bvh");
};

TEST_F(ManifestErrors, EachHasItsExitCodeAndNoOutput) {
  EXPECT_EQ(ExitCode(base_ + "clips:\n" + Clip(walk_, "end: 1.0")), 0);
  std::filesystem::remove(dir_ / "out.npz");
  EXPECT_EQ(ExitCode(base_ + "clips: []\n"), 4) << "empty manifest";
  EXPECT_EQ(ExitCode(""), 4) << "empty file";
  EXPECT_EQ(ExitCode(base_ + "clips:\n" + Clip(dir_ / "nowhere.bvh")), 3) << "unknown source";
  EXPECT_EQ(ExitCode(base_ + "clips:\n" + Clip(walk_, "start: 2.0, end: 9.0")), 4) << "crop out of range";
  EXPECT_EQ(ExitCode(base_ + "clips:\n" + Clip(walk_, "start: 1.0e308")), 4) << "crop at 1e308 s";
  EXPECT_EQ(ExitCode(base_ + "clips:\n" + Clip(walk_, "end: 1.0, captions: [walk]") +
                     Clip(walk_, "end: 2.0, captions: [stroll]")),
            4)
      << "duplicate label with different captions";
  EXPECT_EQ(ExitCode(base_ + "clips:\n" + Clip(walk_, "end: 1.0, colour: red")), 4) << "unknown key";
  EXPECT_EQ(ExitCode(base_ + "clips:\n" + Clip(walk_, "end: 1.0, mirror: {label: Walk}")), 4) << "mirror onto its label";
  EXPECT_EQ(ExitCode(base_ + "clips:\n" + Clip(walk_, "end: 1.0, contact_height: 0")), 4) << "contact height 0";
  EXPECT_EQ(ExitCode(base_ + "clips:\n" + Clip(walk_, "end: 1.0, contact_speed: .nan")), 4) << "contact speed NaN";

  // A dataset is not a motion: listing one as a source is a format error.
  Options bruce;
  bruce.manifest = Repo("data/skills/demo_bruce.yaml");
  bruce.output = dir_ / "bruce.npz";
  formats::Artifact d = BuildDataset(bruce);
  formats::WriteArtifact(dir_ / "bruce.npz", d);
  EXPECT_EQ(ExitCode(base_ + "clips:\n  - {source: " + (dir_ / "bruce.npz") + ", label: Walk}\n"), 4) << "a dataset as source";
}

TEST_F(ManifestErrors, MotionOfAnotherRobotIsRejected) {
  // Write a BRUCE motion artifact through the library, then list it in an H1 manifest.
  core::WriteFileAtomically(dir_ / "b.yaml", "robot: " + Repo("data/robots/bruce/bruce.yaml") +
                                                 "\nclips:\n  - {source: " + walk_ + ", map: " +
                                                 Repo("data/maps/cmu_cgspeed_bvh_bruce.yaml") + ", end: 1.0, label: Walk}\n");
  Options options;
  options.manifest = dir_ / "b.yaml";
  options.output = "x.npz";
  formats::Artifact dataset = BuildDataset(options);
  // Cut the dataset's single clip into a motion artifact.
  formats::Artifact motion("motion");
  for (const char* key : {"fps", "robot", "joint_names", "ee_names", "foot_names"}) motion.meta()[key] = dataset.meta()[key];
  motion.meta()["source"] = "walk.bvh";
  motion.meta()["map"] = "cmu_cgspeed_bvh_bruce";
  motion.meta()["quality"] = nlohmann::json::object();
  for (const char* field : {"root_pos", "root_quat", "joint_pos", "joint_vel", "root_lin_vel", "root_ang_vel", "ee_pos",
                            "foot_contact"}) {
    motion.Set(field, dataset.Get(field));
  }
  formats::WriteArtifact(dir_ / "walk_bruce.npz", motion);
  EXPECT_EQ(ExitCode(base_ + "clips:\n  - {source: " + (dir_ / "walk_bruce.npz") + ", label: Walk}\n"), 4);
  // The same motion in a BRUCE manifest is accepted, cropped by frames and reversed.
  core::WriteFileAtomically(dir_ / "ok.yaml", "robot: " + Repo("data/robots/bruce/bruce.yaml") + "\nclips:\n  - {source: " +
                                                  (dir_ / "walk_bruce.npz") +
                                                  ", start_frame: 10, end_frame: 29, reverse: true, label: Walk Back}\n");
  options.manifest = dir_ / "ok.yaml";
  formats::Artifact reversed = BuildDataset(options);
  EXPECT_EQ(reversed.Get("clip_length").Values<int64_t>()[0], 20);
  auto original = dataset.Get("root_pos").Values<double>();
  auto backwards = reversed.Get("root_pos").Values<double>();
  EXPECT_NEAR(backwards[0], original[29 * 3], 1e-9);   // first frame is the crop's last
  EXPECT_NEAR(backwards[19 * 3], original[10 * 3], 1e-9);
}

// A manifest source in motion_imitation's JSON layout (root pos, root quat x y z w, 12 joints a
// frame) needs no map: it is the robot's motion already, resampled to the manifest's rate.
TEST(Label, FrameworkJsonMotionsAreSourcesWithoutAMap) {
  csi::testing::TempDir dir;
  std::string frames;
  for (int f = 0; f < 31; ++f) {  // 1 s at 30 fps, walking forward at 0.6 m/s
    frames += std::string(f ? "," : "") + "[" + std::to_string(0.02 * f) + ", 0, 0.39, 0, 0, 0, 1";
    for (int j = 0; j < 12; ++j) frames += j % 3 == 1 ? ", 0.8" : j % 3 == 2 ? ", -1.5" : ", 0";
    frames += "]";
  }
  core::WriteFileAtomically(dir.path() + "/walk.txt",
                            "{\"LoopMode\": \"Wrap\", \"FrameDuration\": " + std::to_string(1.0 / 30) +
                                ", \"Frames\": [" + frames + "]}");
  core::WriteFileAtomically(dir.path() + "/m.yaml", "robot: " + Repo("data/robots/aliengo/aliengo.yaml") +
                                                        "\nfps: 50\nclips:\n  - {name: walk, source: walk.txt, "
                                                        "loop: true, label: Walk, captions: [walk]}\n");
  formats::Artifact d = Build(dir.path() + "/m.yaml");
  EXPECT_TRUE(formats::ValidateArtifact(d).empty());
  ASSERT_NEAR(d.Get("clip_length").Values<int64_t>()[0], 50, 1);  // 1 s at 50 fps
  auto v = d.Get("root_lin_vel").Values<double>();
  EXPECT_NEAR(v[25 * 3], 0.6, 1e-4);  // FrameDuration is written to 6 digits
  // Without a map, a BVH is still refused with the hint.
  core::WriteFileAtomically(dir.path() + "/bad.yaml", "robot: " + Repo("data/robots/aliengo/aliengo.yaml") +
                                                          "\nfps: 50\nclips:\n  - {name: w, source: " +
                                                          Repo("data/mocap/demo/walk.bvh") +
                                                          ", label: W, captions: [w]}\n");
  EXPECT_THROW(Build(dir.path() + "/bad.yaml"), core::FormatError);
}

// Every shipped manifest parses, names existing maps and robots, and its maps are for its robot.
TEST(Manifests, ShippedManifestsAreConsistent) {
  int manifests = 0;
  for (const auto& file : std::filesystem::directory_iterator(Repo("data/skills"))) {
    if (file.path().extension() != ".yaml") continue;
    ++manifests;
    Manifest m = LoadManifest(file.path().string(), "/data");
    robot::RobotConfig robot = robot::LoadRobotConfig(m.robot);
    EXPECT_FALSE(m.clips.empty()) << file.path();
    for (const ManifestEntry& e : m.clips) {
      if (e.map.empty()) {  // a robot motion (framework JSON) needs none
        EXPECT_EQ(std::filesystem::path(e.source).extension(), ".txt") << file.path() << " " << e.name;
        EXPECT_FALSE(e.captions.empty()) << file.path() << " " << e.name << " has no caption";
        continue;
      }
      EXPECT_EQ(motion::LoadSkeletonMap(e.map).robot, robot.name) << file.path() << " " << e.name;
      EXPECT_FALSE(e.captions.empty()) << file.path() << " " << e.name << " has no caption";
    }
  }
  EXPECT_EQ(manifests, 11);  // demo_h1, demo_bruce, the three checks, the paper's five, the fine-tuning one
  Manifest scalability = LoadManifest(Repo("data/skills/scalability_h1.yaml"), "/data");
  int mirrored = 0;
  for (const auto& e : scalability.clips) mirrored += !e.mirror_label.empty();
  EXPECT_EQ(mirrored, 3);
}

TEST(CmuIndex, ParsesQuotedCsvAndFindsTrials) {
  csi::testing::TempDir dir;
  core::WriteFileAtomically(dir / "index.csv", "\"Subject\",\"Trial #\",\"Motion Description\",\"framerate\"\n"
                                               "2,1,\"walk\",120\n131,3,\"start, hop, stop\",120\n7,12,\"brisk walk\",120\n");
  CmuIndex index = CmuIndex::Load(dir / "index.csv");
  EXPECT_EQ(index.DescriptionForFile("/x/02_01.amc"), "walk");
  EXPECT_EQ(index.DescriptionForFile("131_03.bvh"), "start, hop, stop");
  EXPECT_EQ(index.DescriptionForFile("07_12_cmu.fbx"), "brisk walk");
  EXPECT_EQ(index.DescriptionForFile("walk.bvh"), "");
  core::WriteFileAtomically(dir / "bad.csv", "a,b,c\n");
  EXPECT_THROW(CmuIndex::Load(dir / "bad.csv"), core::FormatError);
}

}  // namespace
}  // namespace csi::skills
