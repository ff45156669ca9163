#include <gtest/gtest.h>

#include <fstream>

#include "core/options.h"
#include "core/run_tool.h"
#include "core/yaml_util.h"
#include "test_util.h"

namespace csi::core {
namespace {

struct Parsed {
  int rc;
  int iterations = 10;
  double rate = 0.5;
  std::vector<std::string> names;
  std::vector<int> picks = {0, 3};
  nlohmann::json resolved;
};

Parsed Parse(std::vector<std::string> args) {
  Parsed p;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  p.rc = RunTool(
      static_cast<int>(argv.size()), argv.data(), {"csi-test", "test"},
      [&](CLI::App& app) {
        app.add_option("--iterations", p.iterations);
        app.add_option("--rate", p.rate);
        app.add_option("--names", p.names);
        app.add_option("--picks", p.picks);
      },
      [&] { p.resolved = Invocation()["options"]; });
  return p;
}

TEST(YamlConfig, OverlaysDefaultsAndCommandLineWins) {
  csi::testing::TempDir dir;
  std::ofstream(dir / "c.yaml") << "iterations: 200\nrate: 0.25\nnames: [walk, run]\n";
  Parsed from_file = Parse({"t", "--config", dir / "c.yaml"});
  ASSERT_EQ(from_file.rc, 0);
  EXPECT_EQ(from_file.iterations, 200);
  EXPECT_DOUBLE_EQ(from_file.rate, 0.25);
  EXPECT_EQ(from_file.names, (std::vector<std::string>{"walk", "run"}));

  Parsed overridden = Parse({"t", "--config", dir / "c.yaml", "--iterations", "7"});
  ASSERT_EQ(overridden.rc, 0);
  EXPECT_EQ(overridden.iterations, 7);
  EXPECT_DOUBLE_EQ(overridden.rate, 0.25);
}

TEST(YamlConfig, UnknownKeysNestedMapsAndBadYamlAreUsageErrors) {
  csi::testing::TempDir dir;
  std::ofstream(dir / "unknown.yaml") << "iteratons: 200\n";
  std::ofstream(dir / "nested.yaml") << "iterations: {a: 1}\n";
  std::ofstream(dir / "bad.yaml") << "iterations: [1, 2\n";
  EXPECT_EQ(Parse({"t", "--config", dir / "unknown.yaml"}).rc, 2);
  EXPECT_EQ(Parse({"t", "--config", dir / "nested.yaml"}).rc, 2);
  EXPECT_EQ(Parse({"t", "--config", dir / "bad.yaml"}).rc, 2);
  EXPECT_NE(Parse({"t", "--config", dir / "missing.yaml"}).rc, 0);
  // A key that is not a name (a list, a map) was yaml-cpp's raw "bad conversion", exit 1.
  std::ofstream(dir / "list_key.yaml") << "? [a, b]\n: 3\n";
  std::ofstream(dir / "map_key.yaml") << "{a: 1}: 2\n";
  EXPECT_EQ(Parse({"t", "--config", dir / "list_key.yaml"}).rc, 2);
  EXPECT_EQ(Parse({"t", "--config", dir / "map_key.yaml"}).rc, 2);
}

// yaml-cpp keeps both of a repeated key and a lookup sees the first: the second value, often
// the one just edited, would be ignored without a word. Every YAML reader refuses it, naming both lines.
TEST(YamlConfig, ARepeatedKeyIsRefusedNamingBothLines) {
  csi::testing::TempDir dir;
  std::ofstream(dir / "twice.yaml") << "iterations: 200\nrate: 0.5\niterations: 300\n";
  EXPECT_EQ(Parse({"t", "--config", dir / "twice.yaml"}).rc, 2);
  try {
    std::ofstream(dir / "m.yaml") << "robot: r.yaml\nclips:\n  - {name: a, label: A, label: B}\n";
    LoadYamlFile(dir / "m.yaml", "hint");
    FAIL() << "a repeated key in a nested map was read";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:3: key 'label' appears twice in one map (first at line 3)"), std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "ok.yaml") << "a: {x: 1}\nb: {x: 2}\nc: [{x: 1}, {x: 2}]\n";
  EXPECT_NO_THROW(LoadYamlFile(dir / "ok.yaml", "hint"));  // the same key in different maps
}

// An exception without text still gives a line that says so, and a hint.
TEST(RunTool, AnErrorWithoutAMessageStillSaysWhatHappened) {
  char name[] = "t";
  char* argv[] = {name};
  ::testing::internal::CaptureStderr();
  const int rc = RunTool(1, argv, {"csi-test", "test"}, [](CLI::App&) {}, [] { throw std::runtime_error(""); });
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(rc, 1);
  EXPECT_NE(err.find("csi-test: error: failed without a message (exit 1)"), std::string::npos) << err;
  EXPECT_NE(err.find("hint: rerun with --log_level debug"), std::string::npos) << err;
}

TEST(ResolvedOptions, AreTypedJson) {
  Parsed p = Parse({"t", "--rate", "2.5", "--names", "a", "--names", "b"});
  ASSERT_EQ(p.rc, 0);
  EXPECT_EQ(p.resolved["iterations"], 10);
  EXPECT_EQ(p.resolved["rate"], 2.5);
  EXPECT_EQ(p.resolved["names"], nlohmann::json::array({"a", "b"}));
  // A list option not given is recorded with its default, not as an empty list.
  EXPECT_EQ(p.resolved["picks"], nlohmann::json::array({0, 3}));
  EXPECT_EQ(Parse({"t", "--picks", "5"}).resolved["picks"], nlohmann::json::array({5}));
  EXPECT_FALSE(p.resolved.contains("help"));
}

}  // namespace
}  // namespace csi::core
