// The discriminator's storage and update out of csi-train: the replay ring and the learner.
#include "rl/discriminator_learner.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "rl/replay.h"

namespace csi::rl {
namespace {

torch::Tensor Rows(int64_t first, int64_t count, int64_t width) {
  return torch::arange(first, first + count, torch::kFloat).unsqueeze(1).repeat({1, width});
}

TEST(Replay, WrapsAtTheEndAndKeepsTheNewestRows) {
  Replay replay(5, 2);
  replay.Add(Rows(0, 3, 2), torch::arange(0, 3, torch::kLong));
  EXPECT_EQ(replay.size, 3);
  EXPECT_EQ(replay.next, 3);
  replay.Add(Rows(3, 4, 2), torch::arange(3, 7, torch::kLong));  // rows 3, 4 at the end, 5, 6 wrap to the front
  EXPECT_EQ(replay.size, 5);
  EXPECT_EQ(replay.next, 2);
  const std::vector<float> want = {5, 6, 2, 3, 4};
  for (int64_t r = 0; r < 5; ++r) {
    EXPECT_EQ(replay.data[r][1].item<float>(), want[r]) << r;
    EXPECT_EQ(replay.labels[r].item<int64_t>(), static_cast<int64_t>(want[r])) << r;
  }
  replay.Add(Rows(100, 12, 2), torch::arange(100, 112, torch::kLong));  // more than the capacity: the newest 5
  std::vector<float> kept;
  for (int64_t r = 0; r < 5; ++r) kept.push_back(replay.data[r][0].item<float>());
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<float>{107, 108, 109, 110, 111}));
  EXPECT_EQ(replay.size, 5);
}

// Real windows at +1 and replayed ones at -1 (one skill, so no L_CA: its learning is the losses'
// test): the learner's updates make D tell them apart, and each step's loss goes through the check.
TEST(DiscriminatorLearner, LearnsToTellReferenceFromReplayAndChecksEveryStep) {
  torch::manual_seed(3);
  const int64_t ds = 3, window = 2 * ds, labels = 1;
  policy::Mlp discriminator(window + labels, std::vector<int64_t>{32, 32}, 1);
  ReferenceTransitions reference;
  reference.labels = torch::zeros({64}, torch::kLong);
  reference.windows = torch::ones({64, window});
  reference.frames = torch::arange(0, 64, torch::kLong);
  Replay replay(128, window);
  replay.Add(-torch::ones({128, window}), torch::zeros({128}, torch::kLong));
  DiscriminatorLearnerOptions options;
  options.learning_rate = 1e-3;
  options.updates = 4;
  options.batch = 32;
  options.labels = labels;
  options.window_width = window;
  DiscriminatorLearner learner(discriminator, policy::MotionEncoder{nullptr}, nullptr, reference, options);
  EXPECT_EQ(learner.parameters().size(), discriminator->parameters().size());
  policy::RunningNormalizer states(ds);
  auto generator = torch::make_generator<torch::CPUGeneratorImpl>(5);
  int checked = 0;
  DiscriminatorLoss last;
  for (int i = 0; i < 100; ++i) {
    last = learner.Update(replay, states, generator, [&](const torch::Tensor& total) {
      EXPECT_FALSE(total.requires_grad());
      ++checked;
    });
  }
  EXPECT_EQ(checked, 400);
  EXPECT_GT(torch::sigmoid(last.real_logit).mean().item<double>(), 0.8);
  EXPECT_LT(torch::sigmoid(last.fake_logit).mean().item<double>(), 0.2);
  EXPECT_FALSE(last.mismatched_logit.defined()) << "one skill has no other label to mismatch";
}

}  // namespace
}  // namespace csi::rl
