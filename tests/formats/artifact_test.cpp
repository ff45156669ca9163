#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "formats/artifact.h"
#include "formats/schema.h"
#include "formats/zip.h"
#include "test_util.h"

namespace csi::formats {
namespace {

// A two-frame motion of a 2-DoF robot with one end-effector that is a foot.
Artifact SampleMotion() {
  Artifact a("motion");
  a.meta()["fps"] = 30;
  a.meta()["robot"] = "toy";
  a.meta()["joint_names"] = {"hip", "knee"};
  a.meta()["ee_names"] = {"foot"};
  a.meta()["foot_names"] = {"foot"};
  a.meta()["source"] = "toy.bvh";
  a.meta()["map"] = "toy_map.yaml";
  a.meta()["quality"] = {{"keypoint_error_mean_m", 0.01}};
  a.Set("root_pos", Array::From<double>({2, 3}, {0, 0, 1, 0.1, 0, 1}));
  a.Set("root_quat", Array::From<double>({2, 4}, {0, 0, 0, 1, 0, 0, 0, 1}));
  a.Set("joint_pos", Array::From<double>({2, 2}, {0.1, -0.2, 0.3, -0.4}));
  a.Set("joint_vel", Array::From<double>({2, 2}, {6, -6, 6, -6}));
  a.Set("root_lin_vel", Array::From<double>({2, 3}, {3, 0, 0, 3, 0, 0}));
  a.Set("root_ang_vel", Array::From<double>({2, 3}, {0, 0, 0, 0, 0, 0}));
  a.Set("ee_pos", Array::From<double>({2, 1, 3}, {0, 0, 0, 0.1, 0, 0}));
  a.Set("foot_contact", Array::From<bool>({2, 1}, {true, false}));
  return a;
}

TEST(Artifact, RoundTripsArraysAndMeta) {
  csi::testing::TempDir dir;
  for (bool compress : {false, true}) {
    Artifact a = SampleMotion();
    WriteArtifact(dir / "m.npz", a, compress);
    Artifact b = ReadArtifact(dir / "m.npz", "motion");
    EXPECT_EQ(b.format(), "motion");
    EXPECT_EQ(b.format_version(), 1);
    EXPECT_EQ(b.meta()["joint_names"], a.meta()["joint_names"]);
    EXPECT_EQ(b.meta()["producer"]["tool"], "csi-test");
    EXPECT_EQ(b.meta()["fields"]["ee_pos"]["shape"], nlohmann::json::array({2, 1, 3}));
    EXPECT_EQ(b.Get("joint_pos").Values<double>(), a.Get("joint_pos").Values<double>());
    EXPECT_EQ(b.Get("foot_contact").Values<bool>(), (std::vector<bool>{true, false}));
    EXPECT_EQ(b.Get("foot_contact").AsDoubles(), (std::vector<double>{1, 0}));
  }
}

TEST(Artifact, RecordsInputHashes) {
  csi::testing::TempDir dir;
  core::WriteFileAtomically(dir / "in.bvh", "abc");
  Artifact a = SampleMotion();
  a.AddInput(dir / "in.bvh");
  EXPECT_EQ(a.meta()["inputs"][0]["sha256"], "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_THROW(a.AddInput(dir / "missing.bvh"), core::InputError);
}

TEST(Artifact, WriterRefusesInvalidContentAndLeavesNoFile) {
  csi::testing::TempDir dir;
  Artifact a = SampleMotion();
  a.Set("joint_pos", Array::From<double>({2, 3}, {0, 0, 0, 0, 0, 0}));  // nq 3 vs joint_names 2
  EXPECT_THROW(WriteArtifact(dir / "m.npz", a), core::FailureError);
  EXPECT_FALSE(std::filesystem::exists(dir / "m.npz"));
  EXPECT_FALSE(std::filesystem::exists(dir / "m.npz.tmp"));
}

TEST(Artifact, ValidationNamesEachProblem) {
  Artifact a = SampleMotion();
  EXPECT_TRUE(ValidateArtifact(a).empty());
  a.Set("root_quat", Array::From<float>({2, 4}, std::vector<float>(8, 0.f)));
  a.Set("joint_vel", Array::From<double>({3, 2}, std::vector<double>(6, 0.0)));
  a.meta().erase("fps");
  std::vector<std::string> problems = ValidateArtifact(a);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("lacks 'fps'"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("root_quat' has dtype float32, expected float64"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("dimension T is 3"), std::string::npos) << problems[2];
}

std::string Rewrite(const std::string& path, const std::function<void(std::vector<ZipMember>&)>& edit) {
  std::vector<ZipMember> members = ReadZip(core::ReadFile(path), path);
  edit(members);
  std::string out = path + ".edited.npz";
  core::WriteFileAtomically(out, WriteZip(members, false));
  return out;
}

int ExitCodeOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::Error& e) {
    return static_cast<int>(e.code());
  }
  return 0;
}

TEST(Artifact, NewerVersionsWrongFormatsAndBrokenFilesAreExit4) {
  csi::testing::TempDir dir;
  Artifact a = SampleMotion();
  WriteArtifact(dir / "m.npz", a);
  auto set_meta = [&](const std::string& key, nlohmann::json value) {
    return Rewrite(dir / "m.npz", [&](std::vector<ZipMember>& members) {
      for (auto& m : members) {
        if (m.name != "meta.json") continue;
        auto meta = nlohmann::json::parse(m.data);
        meta[key] = value;
        m.data = meta.dump();
      }
    });
  };
  EXPECT_EQ(ExitCodeOf([&] { ReadArtifact(set_meta("format_version", 2)); }), 4);
  EXPECT_EQ(ExitCodeOf([&] { ReadArtifact(set_meta("format_version", "1")); }), 4);
  EXPECT_EQ(ExitCodeOf([&] { ReadArtifact(set_meta("format", "nonsense")); }), 4);
  EXPECT_EQ(ExitCodeOf([&] { ReadArtifact(dir / "m.npz", "dataset"); }), 4);
  std::string no_meta = Rewrite(dir / "m.npz", [](std::vector<ZipMember>& members) { members.pop_back(); });
  EXPECT_EQ(ExitCodeOf([&] { ReadArtifact(no_meta); }), 4);
  EXPECT_EQ(ExitCodeOf([&] { ReadNpz(no_meta); }), 0);  // a plain .npz is still readable
  std::string bad_json = Rewrite(dir / "m.npz", [](std::vector<ZipMember>& members) { members.back().data = "{"; });
  EXPECT_EQ(ExitCodeOf([&] { ReadArtifact(bad_json); }), 4);
  // A million nested brackets parse, then overflow the stack when copied: refused at depth 65.
  std::string deep = Rewrite(dir / "m.npz", [](std::vector<ZipMember>& members) {
    members.back().data = "{\"deep\": " + std::string(1000000, '[') + std::string(1000000, ']') + "}";
  });
  try {
    ReadArtifact(deep);
    ADD_FAILURE() << "a million nested brackets were read";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("meta.json: JSON nested deeper than 64 levels"), std::string::npos) << e.what();
  }
  std::string bytes = core::ReadFile(dir / "m.npz");
  for (size_t cut = 0; cut < bytes.size(); cut += 53) {
    core::WriteFileAtomically(dir / "cut.npz", bytes.substr(0, cut));
    EXPECT_EQ(ExitCodeOf([&] { ReadArtifact(dir / "cut.npz"); }), 4) << "cut at " << cut;
  }
  EXPECT_EQ(ExitCodeOf([&] { ReadArtifact(dir / "missing.npz"); }), 3);
}

// The frozen v1 file: an older build's output must stay readable by every newer build.
// Regenerate only with a format_version bump: CSI_WRITE_GOLDEN=1 ctest -R Golden.
TEST(Artifact, GoldenMotionV1StillReads) {
  std::string golden = csi::testing::SourcePath("tests/formats/golden/motion_v1.npz");
  if (std::getenv("CSI_WRITE_GOLDEN")) {
    Artifact a = SampleMotion();
    WriteArtifact(golden, a);
  }
  Artifact b = ReadArtifact(golden, "motion");
  EXPECT_EQ(b.format_version(), 1);
  EXPECT_EQ(b.meta()["fps"], 30);
  EXPECT_EQ(b.Get("joint_pos").Values<double>(), (std::vector<double>{0.1, -0.2, 0.3, -0.4}));
  EXPECT_EQ(b.Get("ee_pos").shape, (std::vector<int64_t>{2, 1, 3}));
}

TEST(Schema, EveryFormatIsDocumentedInTheReadme) {
  std::string readme = core::ReadFile(csi::testing::SourcePath("lib/formats/README.md"));
  for (const FormatSchema& format : KnownFormats()) {
    std::string heading = "## " + format.name + " (format_version " + std::to_string(format.version) + ")";
    EXPECT_NE(readme.find(heading), std::string::npos) << "missing heading: " << heading;
    for (const FieldSpec& field : format.fields) {
      std::string row = "| `" + field.name + "` | " + DTypeName(field.dtype) + " |";
      EXPECT_NE(readme.find(row), std::string::npos) << format.name << " field row missing: " << row;
    }
  }
}

}  // namespace
}  // namespace csi::formats
