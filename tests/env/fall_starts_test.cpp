// Starts where episodes fall (env/fall_starts.h, csi-train --fall_start_share): the cells'
// running rates, draws in proportion to them, and an environment starting where they point.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/error.h"
#include "env/env.h"
#include "skills/label.h"
#include "test_util.h"

namespace csi::env {
namespace {

struct Demo {
  robot::Robot robot = robot::LoadRobot(csi::testing::SourcePath("data/robots/bruce/bruce.yaml"), {}, false);
  formats::Artifact dataset = [] {
    skills::Options options;
    options.manifest = csi::testing::SourcePath("data/skills/demo_bruce.yaml");
    options.output = "unused.npz";
    return skills::BuildDataset(options);
  }();
  features::ReferenceMotions refs{robot, dataset};
  int labels = static_cast<int>(refs.label_names().size());
};

TEST(FallStarts, RatesRunTowardEachOutcomeAndOnlyFallenCellsAreDrawn) {
  Demo demo;
  const int bin = 25;
  FallStarts starts(demo.refs, demo.labels, bin);
  int bins = 0;
  for (const auto& clip : demo.refs.clips()) bins += (clip.length + bin - 1) / bin;
  EXPECT_EQ(starts.cells(), bins * demo.labels);
  std::mt19937_64 rng(3);
  int frame = -7, label = -7;
  EXPECT_FALSE(starts.Draw(rng, &frame, &label)) << "nothing has fallen: no draw";
  EXPECT_EQ(frame, -7);

  const auto& clip = demo.refs.clips()[1];
  const int fallen = clip.start + bin + 3;  // the clip's second bin
  starts.Record(fallen, 2, true);
  starts.Record(-1, 2, true);  // a default-pose start: not counted
  double sum = 0;
  for (double r : starts.rates()) sum += r;
  EXPECT_DOUBLE_EQ(sum, 0.1);
  starts.Record(fallen + 1, 2, false);  // the same cell: 0.1 + 0.1 (0 - 0.1)
  sum = 0;
  for (double r : starts.rates()) sum += r;
  EXPECT_NEAR(sum, 0.09, 1e-12);
  for (int i = 0; i < 200; ++i) {
    ASSERT_TRUE(starts.Draw(rng, &frame, &label));
    EXPECT_EQ(label, 2);
    EXPECT_GE(frame, clip.start + bin);
    EXPECT_LT(frame, std::min(clip.start + 2 * bin, clip.start + clip.length));
  }
}

TEST(FallStarts, CellsAreDrawnInProportionToTheirRates) {
  Demo demo;
  FallStarts starts(demo.refs, demo.labels, 25);
  const int a = demo.refs.clips()[0].start, b = demo.refs.clips().back().start;
  starts.Record(a, 0, true);  // 0.1
  for (int i = 0; i < 3; ++i) starts.Record(b, demo.labels - 1, true);  // 1 - 0.9^3 = 0.271
  std::mt19937_64 rng(5);
  std::map<int, int> by_label;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    int frame = 0, label = 0;
    ASSERT_TRUE(starts.Draw(rng, &frame, &label));
    ++by_label[label];
  }
  EXPECT_NEAR(by_label[0] / double(n), 0.1 / 0.371, 0.01);
  EXPECT_NEAR(by_label[demo.labels - 1] / double(n), 0.271 / 0.371, 0.01);
}

TEST(FallStarts, ARestoreKeepsTheRatesAndRefusesAnotherCount) {
  Demo demo;
  FallStarts starts(demo.refs, demo.labels, 25), copy(demo.refs, demo.labels, 25);
  starts.Record(demo.refs.clips()[0].start, 1, true);
  copy.Restore(starts.rates());
  std::mt19937_64 r1(9), r2(9);
  int f1, l1, f2, l2;
  ASSERT_TRUE(copy.Draw(r2, &f2, &l2));
  ASSERT_TRUE(starts.Draw(r1, &f1, &l1));
  EXPECT_EQ(f1, f2);
  EXPECT_EQ(l1, l2);
  EXPECT_THROW(copy.Restore({0.5}), core::FormatError);
}

// An environment given the rates starts share of its reference starts from their cells, with
// their skill; without them its random stream is the paper's draw, unchanged.
TEST(FallStarts, AnEnvironmentStartsWhereItsEpisodesFell) {
  Demo demo;
  FallStarts starts(demo.refs, demo.labels, 25);
  const auto& clip = demo.refs.clips()[0];
  starts.Record(clip.start, demo.labels - 1, true);
  EnvOptions options;
  options.reference_start_probability = 1.0;
  Env env(demo.robot, &demo.refs, demo.labels, options, 4), plain(demo.robot, &demo.refs, demo.labels, options, 4),
      off(demo.robot, &demo.refs, demo.labels, options, 4);
  env.set_fall_starts(&starts, 0.5);
  off.set_fall_starts(nullptr, 0.5);
  int in_cell = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    env.Reset();
    in_cell += env.start_frame() >= clip.start && env.start_frame() < clip.start + std::min(25, clip.length) &&
               env.label() == demo.labels - 1;
    plain.Reset();
    off.Reset();
    EXPECT_EQ(plain.start_frame(), off.start_frame());
    EXPECT_EQ(plain.label(), off.label());
  }
  // Half from the cell, and the other half's uniform draws land there now and then too.
  EXPECT_NEAR(in_cell / double(n), 0.5, 0.08);
}

}  // namespace
}  // namespace csi::env
