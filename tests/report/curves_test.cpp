// A comparison's series names: the seeds where they tell the runs apart, the directories where
// they repeat (an ablation), the user's --labels over both; a label count that is not the run
// count is a usage error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "report/curves.h"
#include "test_util.h"

namespace csi::report {
namespace {

std::string MakeRun(const csi::testing::TempDir& dir, const std::string& name, int seed) {
  const std::string path = dir / name;
  std::filesystem::create_directories(path);
  std::ofstream(path + "/config.json") << "{\"options\": {\"seed\": " << seed << "}}";
  std::ofstream(path + "/log.csv") << "iteration,env_steps\n1,100\n";
  return path;
}

TEST(Curves, AComparisonNamesRunsBySeedElseByDirectoryElseAsTold) {
  csi::testing::TempDir dir;
  CurvesOptions options;
  options.output = dir / "c.png";
  options.run_dir = MakeRun(dir, "gamma97/run", 61);
  options.more_runs = {MakeRun(dir, "gamma99/run", 62)};
  EXPECT_EQ(RunLabels(options), (std::vector<std::string>{"seed 61", "seed 62"}));
  options.more_runs = {MakeRun(dir, "gamma99_again/run", 61)};
  EXPECT_EQ(RunLabels(options), (std::vector<std::string>{"gamma97/run", "gamma99_again/run"}));
  options.labels = {"gamma 0.97", "gamma 0.99"};
  options.Check();
  EXPECT_EQ(RunLabels(options), options.labels);
  options.labels = {"only one"};
  EXPECT_THROW(options.Check(), core::UsageError);
}

}  // namespace
}  // namespace csi::report
