// The discriminator's windows of K states: reference windows inside their clip, the policy's
// state history across steps and episode ends, K = 2 as the paper's (s_t, s_t+1), and the
// history's snapshot for an exact resume.
#include <gtest/gtest.h>

#include "core/error.h"
#include "features/features.h"
#include "rl/discriminator_windows.h"
#include "skills/label.h"
#include "test_util.h"

namespace csi::rl {
namespace {

// BRUCE's demo dataset (its clips in the order of the manifest).
struct Demo {
  robot::Robot robot;
  formats::Artifact dataset;
};
Demo LoadDemo() {
  skills::Options options;
  options.manifest = csi::testing::SourcePath("data/skills/demo_bruce.yaml");
  options.output = "unused.npz";
  return {robot::LoadRobot(csi::testing::SourcePath("data/robots/bruce/bruce.yaml"), {}, false), skills::BuildDataset(options)};
}

TEST(DiscriminatorWindows, ReferenceWindowsAreConsecutiveFramesOfOneClip) {
  Demo demo = LoadDemo();
  const robot::Robot& robot = demo.robot;
  features::ReferenceMotions refs(robot, demo.dataset);
  const int ds = features::DiscriminatorStateSize(robot);
  ReferenceTransitions pairs = BuildReferenceTransitions(robot, refs, 2);
  ReferenceTransitions fours = BuildReferenceTransitions(robot, refs, 4);
  int64_t want_pairs = 0, want_fours = 0;
  for (const features::ReferenceClip& c : refs.clips()) {
    want_pairs += std::max(0, c.length - 1);
    want_fours += std::max(0, c.length - 3);
  }
  ASSERT_EQ(pairs.windows.size(0), want_pairs);
  ASSERT_EQ(fours.windows.size(0), want_fours);
  ASSERT_EQ(fours.windows.size(1), 4 * ds);
  // The second clip's first window: its frames start .. start + 3, s_t at start + 2.
  const features::ReferenceClip& second = refs.clips()[1];
  const int64_t row = refs.clips()[0].length - 3;
  EXPECT_EQ(fours.frames[row].item<int64_t>(), second.start + 2);
  EXPECT_EQ(fours.labels[row].item<int64_t>(), second.label);
  std::vector<float> s(ds);
  for (int k = 0; k < 4; ++k) {
    features::DiscriminatorState(robot, refs.frames()[second.start + k], s.data());
    torch::Tensor want = torch::from_blob(s.data(), {ds}, torch::kFloat);
    EXPECT_TRUE(torch::equal(fours.windows[row].slice(0, k * ds, (k + 1) * ds), want)) << "state " << k;
  }
  // Its last two states are the pair (s_t, s_t+1) of the same frame.
  torch::Tensor pair_row = pairs.windows[refs.clips()[0].length - 1 + 2];
  EXPECT_TRUE(torch::equal(LastTransition(fours.windows, ds)[row], pair_row));
}

TEST(DiscriminatorWindows, ASkillWithoutALongEnoughClipIsAUsageError) {
  Demo demo = LoadDemo();
  const robot::Robot& robot = demo.robot;
  features::ReferenceMotions refs(robot, demo.dataset);
  int shortest = 1 << 30;
  for (const features::ReferenceClip& c : refs.clips()) shortest = std::min(shortest, c.length);
  EXPECT_THROW(BuildReferenceTransitions(robot, refs, shortest + 1), core::UsageError);
  EXPECT_THROW(BuildReferenceTransitions(robot, refs, 1), core::UsageError);
  EXPECT_NO_THROW(BuildReferenceTransitions(robot, refs, shortest));
}

TEST(StateHistory, WindowsSlideAndRestartAtEpisodeEnds) {
  StateHistory history(2, 1, 3);
  auto column = [](float a, float b) { return torch::tensor({a, b}).view({2, 1}); };
  // Step 1: fresh episodes repeat their first state.
  torch::Tensor w = history.Step(column(1, 10), column(2, 20), {0, 1});
  EXPECT_TRUE(torch::equal(w, torch::tensor({{1.f, 1.f, 2.f}, {10.f, 10.f, 20.f}})));
  // Step 2: env 0 slides on; env 1's episode ended, its new one starts at 50.
  w = history.Step(column(2, 50), column(3, 51), {0, 0});
  EXPECT_TRUE(torch::equal(w, torch::tensor({{1.f, 2.f, 3.f}, {50.f, 50.f, 51.f}})));
  // Snapshot and restore give the same next window.
  StateHistory copy(2, 1, 3);
  copy.Restore(history.history(), history.fresh());
  torch::Tensor a = history.Step(column(3, 51), column(4, 52), {0, 0});
  torch::Tensor b = copy.Step(column(3, 51), column(4, 52), {0, 0});
  EXPECT_TRUE(torch::equal(a, b));
  EXPECT_TRUE(torch::equal(a, torch::tensor({{2.f, 3.f, 4.f}, {50.f, 51.f, 52.f}})));
}

// ASE's reference-filled history: an episode that starts at a reference frame sees the frames of
// its clip before it (the clip's first frame repeated before the clip starts), its own s_t last.
TEST(StateHistory, ASeededEpisodeStartsWithItsClipsFrames) {
  Demo demo = LoadDemo();
  const robot::Robot& robot = demo.robot;
  features::ReferenceMotions refs(robot, demo.dataset);
  const int ds = features::DiscriminatorStateSize(robot);
  const features::ReferenceClip& clip = refs.clips()[1];
  ReferenceHistory before(robot, refs, 4);
  auto state_of = [&](int frame) {
    std::vector<float> s(ds);
    features::DiscriminatorState(robot, refs.frames()[frame], s.data());
    return torch::from_blob(s.data(), {1, ds}, torch::kFloat).clone();
  };
  // Two frames into the clip: frames start, start + 1, start + 2.
  torch::Tensor h = before.Before(clip.start + 2);
  ASSERT_EQ(h.sizes(), (std::vector<int64_t>{3, ds}));
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(torch::equal(h[k], state_of(clip.start + k)[0])) << "state " << k;
  // At the clip's first frame the window reaches before it: the first frame repeated.
  h = before.Before(clip.start);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(torch::equal(h[k], state_of(clip.start)[0])) << "state " << k;
  // Seeded, the next window is the clip's frames with the environment's own s_t and s_t+1.
  StateHistory history(1, ds, 4);
  history.Seed(0, before.Before(clip.start + 2));
  torch::Tensor own = torch::randn({1, ds}), next = torch::randn({1, ds});
  torch::Tensor w = history.Step(own, next, {0});
  EXPECT_TRUE(torch::equal(w.slice(1, 0, 2 * ds), torch::cat({state_of(clip.start), state_of(clip.start + 1)}, -1)));
  EXPECT_TRUE(torch::equal(w.slice(1, 2 * ds), torch::cat({own, next}, -1)));
  // Restart: the episode ended after all, its next window repeats its first state.
  history.Restart(0);
  w = history.Step(next, own, {0});
  EXPECT_TRUE(torch::equal(w, torch::cat({next, next, next, own}, -1)));
}

TEST(StateHistory, TwoStatesAreThePapersTransition) {
  StateHistory history(3, 2, 2);
  torch::Tensor state = torch::randn({3, 2}), next = torch::randn({3, 2});
  for (int step = 0; step < 3; ++step) {
    EXPECT_TRUE(torch::equal(history.Step(state, next, {0, 1, 0}), torch::cat({state, next}, -1)));
    state = torch::randn({3, 2});  // whatever the environments report as s_t
    next = torch::randn({3, 2});
  }
}

TEST(NormalizeWindows, EachStateIsNormalisedAlike) {
  policy::RunningNormalizer states(2);
  states.Update(torch::tensor({{0.f, 10.f}, {2.f, 30.f}}));
  torch::Tensor windows = torch::tensor({{1.f, 20.f, 2.f, 30.f, 0.f, 10.f}});
  torch::Tensor got = NormalizeWindows(windows, states);
  torch::Tensor want = states.Normalize(windows.view({3, 2})).view({1, 6});
  EXPECT_TRUE(torch::allclose(got, want));
  EXPECT_NEAR(got[0][0].item<float>(), 0.0f, 1e-3);  // the mean of 0 and 2
}

}  // namespace
}  // namespace csi::rl
