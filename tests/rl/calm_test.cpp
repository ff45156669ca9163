// CALM's conditioning module: latent normalisation, the encoder regulariser against hand
// values, reference windows clamped to their clip, and CALM's loss weights.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "rl/calm.h"
#include "rl/losses.h"
#include "skills/label.h"
#include "test_util.h"

namespace csi::rl {
namespace {

TEST(Calm, LatentsLieOnTheUnitSphere) {
  torch::Tensor z = policy::NormalizeLatent(torch::tensor({{3.0f, 4.0f}, {0.0f, -2.0f}, {0.0f, 0.0f}}));
  EXPECT_NEAR(z[0][0].item<float>(), 0.6f, 1e-6);
  EXPECT_NEAR(z[0][1].item<float>(), 0.8f, 1e-6);
  EXPECT_NEAR(z[1][1].item<float>(), -1.0f, 1e-6);
  EXPECT_TRUE(torch::isfinite(z[2]).all().item<bool>());  // a zero vector stays finite
  policy::CalmOptions options;
  options.encoder_hidden = {8};
  policy::MotionEncoder encoder(12, options);
  torch::Tensor out = encoder->forward(torch::randn({5, 12}));
  ASSERT_EQ(out.sizes(), (std::vector<int64_t>{5, 64}));
  EXPECT_TRUE(torch::allclose(out.norm(2, -1), torch::ones({5}), 1e-5, 1e-5));
}

TEST(Calm, EncoderRegularizationMatchesHandValues) {
  // Two unit latents 90 degrees apart: |z0 - z1|^2 = 2.
  torch::Tensor z = torch::tensor({{1.0f, 0.0f}, {0.0f, 1.0f}});
  torch::Tensor clips_apart = torch::tensor({0, 1}, torch::kLong), one_clip = torch::tensor({3, 3}, torch::kLong);
  // Identical overlapping latents: no alignment term; uniformity log(exp(-2 * 2)) = -4.
  EXPECT_NEAR(EncoderRegularization(z, z, clips_apart).item<float>(), -4.0f, 1e-5);
  // Pairs from one clip do not count for uniformity.
  EXPECT_NEAR(EncoderRegularization(z, z, one_clip).item<float>(), 0.0f, 1e-6);
  // Alignment: mean squared distance to the overlapping windows' latents, (2 + 0) / 2 = 1.
  torch::Tensor overlap = torch::tensor({{0.0f, 1.0f}, {0.0f, 1.0f}});
  EXPECT_NEAR(EncoderRegularization(z, overlap, one_clip).item<float>(), 1.0f, 1e-5);
  // Its gradient pulls overlapping latents together.
  torch::Tensor zg = z.clone().requires_grad_(true);
  EncoderRegularization(zg, overlap, one_clip).backward();
  EXPECT_NEAR(zg.grad()[0][0].item<float>(), 1.0f, 1e-5);  // d/dz0x (z0x - 0)^2 / 2 = z0x = 1
  EXPECT_NEAR(zg.grad()[0][1].item<float>(), -1.0f, 1e-5);  // d/dz0y (z0y - 1)^2 / 2 = z0y - 1 = -1
}

TEST(Calm, WindowsStayInsideTheirClip) {
  robot::Robot robot = robot::LoadRobot(csi::testing::SourcePath("data/robots/bruce/bruce.yaml"), {}, false);
  skills::Options options;
  options.manifest = csi::testing::SourcePath("data/skills/demo_bruce.yaml");
  options.output = "unused.npz";
  formats::Artifact dataset = skills::BuildDataset(options);
  features::ReferenceMotions refs(robot, dataset);
  policy::ReferenceWindows windows(robot, refs, 5);
  const int ds = features::DiscriminatorStateSize(robot);
  policy::RunningNormalizer identity(ds);  // mean 0, var 1: Normalize only clamps to [-5, 5]
  const features::ReferenceClip& second = refs.clips()[1];
  // A window ending at a clip's second frame repeats its first frame: none from the previous clip.
  torch::Tensor w = windows.Windows(torch::tensor({static_cast<int64_t>(second.start + 1)}), identity).view({5, ds});
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(torch::equal(w[k], w[0]));
  EXPECT_FALSE(torch::equal(w[4], w[0]));
  EXPECT_EQ(windows.Shifted(torch::tensor({static_cast<int64_t>(second.start + 2)}), torch::tensor({10}))[0].item<int64_t>(),
            second.start);
  std::mt19937_64 rng(1);
  auto [ends, clips] = windows.RandomEnds(50, refs.clips()[2].label, rng);
  for (int64_t i = 0; i < 50; ++i) EXPECT_EQ(refs.clips()[clips[i].item<int64_t>()].label, refs.clips()[2].label);
}

TEST(Calm, LatentsAreHeldThenRedrawnAndASnapshotContinuesExactly) {
  robot::Robot robot = robot::LoadRobot(csi::testing::SourcePath("data/robots/bruce/bruce.yaml"), {}, false);
  skills::Options label;
  label.manifest = csi::testing::SourcePath("data/skills/demo_bruce.yaml");
  label.output = "unused.npz";
  features::ReferenceMotions refs(robot, skills::BuildDataset(label));
  policy::ReferenceWindows windows(robot, refs, 3);
  policy::CalmOptions options;
  options.latent = 4;
  options.encoder_hidden = {8};
  options.hold_min = 2;
  options.hold_max = 3;
  policy::RunningNormalizer states(features::DiscriminatorStateSize(robot));
  CalmLatents latents(windows, policy::MotionEncoder(windows.window_width(), options), options, 6, 11);
  latents.RefreshAll(states);
  ASSERT_EQ(latents.latents().sizes(), (std::vector<int64_t>{6, 4}));
  EXPECT_TRUE(torch::allclose(latents.latents().norm(2, -1), torch::ones({6}), 1e-5, 1e-5));
  for (int l : latents.labels()) EXPECT_LT(l, static_cast<int>(refs.label_names().size()));
  // Every hold is at least 2: one step on, only the environment whose episode ended draws anew.
  torch::Tensor before = latents.latents().clone();
  latents.Step({0, 0, 1, 0, 0, 0}, states);
  for (int64_t i = 0; i < 6; ++i) EXPECT_EQ(torch::equal(latents.latents()[i], before[i]), i != 2) << i;
  // At most 3 steps later every hold has run out.
  const CalmLatents::Snapshot saved = latents.Save();
  std::vector<torch::Tensor> straight;
  for (int step = 0; step < 3; ++step) {
    latents.Step(std::vector<uint8_t>(6, 0), states);
    straight.push_back(latents.latents().clone());
  }
  for (int64_t i = 0; i < 6; ++i) EXPECT_FALSE(torch::equal(straight.back()[i], saved.latents[i])) << i;
  // Restored from the snapshot it draws the same latents again.
  latents.Restore(saved);
  EXPECT_TRUE(torch::equal(latents.latents(), saved.latents));
  for (int step = 0; step < 3; ++step) {
    latents.Step(std::vector<uint8_t>(6, 0), states);
    EXPECT_TRUE(torch::equal(latents.latents(), straight[step])) << step;
  }
  CalmLatents::Snapshot wrong = saved;
  wrong.hold.pop_back();
  EXPECT_THROW(latents.Restore(wrong), core::FormatError);
}

TEST(Calm, DiscriminatorLossHasNoConditionAwareTerm) {
  DiscriminatorWeights w = DiscriminatorWeights::For(Method::kCalm);
  EXPECT_EQ(w.condition_aware, 0.0);
  EXPECT_EQ(w.gradient_penalty, 5.0);
  EXPECT_EQ(ParseMethod("calm"), Method::kCalm);
}

}  // namespace
}  // namespace csi::rl
