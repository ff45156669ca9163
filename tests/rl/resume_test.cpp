// csi-train --resume continues exactly: N iterations straight equal K iterations, then a resume
// to N, to the last bit of every network, normaliser and environment (one thread), for CSI,
// CALM and CSI with a discriminator over windows of states. Without the
// checkpoint's training state the continuation differs, which is what makes the test bite.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/log.h"
#include "formats/artifact.h"
#include "policy/checkpoint.h"
#include "rl/train.h"
#include "rl/train_state.h"
#include "skills/label.h"
#include "test_util.h"

namespace csi::rl {
namespace {

namespace fs = std::filesystem;

class Resume : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    core::SetLogLevel(core::LogLevel::kError);
    skills::Options label;
    label.manifest = csi::testing::SourcePath("data/skills/demo_bruce.yaml");
    label.output = (*dir_) / "demo.npz";
    formats::Artifact dataset = skills::BuildDataset(label);
    formats::WriteArtifact(label.output, dataset);
  }

  TrainOptions Options(const std::string& run, int iterations) const {
    TrainOptions o;
    o.dataset = (*dir_) / "demo.npz";
    o.robot = csi::testing::SourcePath("data/robots/bruce/bruce.yaml");
    o.run_dir = (*dir_) / (GetParam() + "_" + run);
    // "csi+window": CSI with a discriminator over windows of 4 states, weighted skill draws, the
    // tracking reward and starts where episodes fall (the state history, the skill weights, each
    // episode's tracked reference, the fall rates and the episodes' starts resume too).
    const bool window = GetParam() == "csi+window";
    o.method = window ? "csi" : GetParam();
    if (window) {
      o.discriminator_states = 4;
      o.adjust_ratio = 0.5;
      o.w_tracking = 0.5;
      o.fall_start_share = 0.5;
      // Every episode ends by a termination after 3 steps: the fall rates fill and are drawn from.
      o.style_termination_steps = 3;
      o.style_termination_reward = 1e9;
    }
    o.iterations = iterations;
    o.num_envs = 8;
    o.horizon = 8;
    o.threads = 1;
    o.minibatch_size = 32;
    o.discriminator_batch = 64;
    o.discriminator_updates = 2;
    o.replay_size = 100;      // wraps within the run
    o.max_episode_steps = 6;  // episodes end and restart within the run
    o.checkpoint_every = 2;
    return o;
  }

  static inline std::unique_ptr<csi::testing::TempDir> dir_ = std::make_unique<csi::testing::TempDir>();
};

bool SameModule(const torch::nn::Module& a, const torch::nn::Module& b) {
  auto pb = b.named_parameters();
  for (const auto& p : a.named_parameters()) {
    if (!torch::equal(p.value(), pb[p.key()])) return false;
  }
  return true;
}

bool SameRun(const std::string& a_dir, const std::string& b_dir, int iteration) {
  const std::string name = "/checkpoint_" + std::to_string(iteration) + ".pt";
  policy::Checkpoint a = policy::LoadCheckpoint(a_dir + name), b = policy::LoadCheckpoint(b_dir + name);
  bool same = SameModule(*a.model, *b.model) && SameModule(*a.discriminator, *b.discriminator) &&
              torch::equal(a.observations.mean, b.observations.mean) && torch::equal(a.states.var, b.states.var) &&
              a.observations.count == b.observations.count;
  if (a.motion_encoder) same = same && SameModule(*a.motion_encoder, *b.motion_encoder);
  TrainState sa = LoadTrainState(TrainStatePath(a_dir, iteration, 0, 1));
  TrainState sb = LoadTrainState(TrainStatePath(b_dir, iteration, 0, 1));
  same = same && torch::equal(sa.replay, sb.replay) && torch::equal(sa.generator, sb.generator) &&
         sa.envs.size() == 8 && sb.envs.size() == 8 && sa.history.defined() == sb.history.defined() &&
         sa.label_weights == sb.label_weights && sa.fall_start_rates == sb.fall_start_rates;
  if (sa.history.defined()) {
    same = same && torch::equal(sa.history, sb.history) && torch::equal(sa.history_fresh, sb.history_fresh);
  }
  for (size_t i = 0; i < sa.envs.size(); ++i) {
    same = same && sa.envs[i].robot.q == sb.envs[i].robot.q && sa.envs[i].rng == sb.envs[i].rng &&
           sa.envs[i].steps == sb.envs[i].steps && sa.envs[i].start_frame == sb.envs[i].start_frame &&
           sa.envs[i].start_label == sb.envs[i].start_label;
  }
  return same;
}

TEST_P(Resume, StraightEqualsCheckpointThenResume) {
  RunTraining(Options("straight", 4));
  RunTraining(Options("broken", 2));
  TrainOptions more = Options("broken", 4);
  more.resume = true;
  RunTraining(more);
  EXPECT_TRUE(SameRun(Options("straight", 4).run_dir, more.run_dir, 4));
  if (GetParam() == "csi+window") {
    const std::vector<double> rates = LoadTrainState(TrainStatePath(more.run_dir, 4, 0, 1)).fall_start_rates;
    EXPECT_TRUE(std::any_of(rates.begin(), rates.end(), [](double r) { return r > 0; })) << "no fall rate to draw from";
  }
  // Only the latest training state is kept (the replay buffer can be large).
  EXPECT_FALSE(fs::exists(TrainStatePath(more.run_dir, 2, 0, 1)));
}

TEST_P(Resume, WithoutTheTrainingStateItIsOnlyClose) {
  RunTraining(Options("lost", 2));
  fs::remove(TrainStatePath(Options("lost", 2).run_dir, 2, 0, 1));
  TrainOptions more = Options("lost", 4);
  more.resume = true;
  RunTraining(more);
  RunTraining(Options("reference", 4));
  EXPECT_FALSE(SameRun(Options("reference", 4).run_dir, more.run_dir, 4));
}

// Every field comes back with its own dtype and values, the skill weights of --adjust_ratio
// among them (read after long tensors, they once came back as their bit patterns, ~4.6e18).
TEST(TrainState, RoundTripsEveryFieldWithItsType) {
  csi::testing::TempDir dir;
  TrainState saved;
  saved.header = {{"format", "train_state"}, {"iteration", 3}};
  saved.blow_ups = 2;
  saved.generator = torch::make_generator<torch::CPUGeneratorImpl>(1).get_state();
  saved.default_generator = saved.generator;
  saved.replay = torch::rand({4, 3});
  saved.replay_labels = torch::tensor(std::vector<int64_t>{0, 1, 1, 0});
  saved.replay_next = 3;
  saved.history = torch::rand({2, 6});
  saved.history_fresh = torch::ones({2}, torch::kBool);
  saved.label_weights = {0.125, 0.25, 0.625};
  saved.fall_start_rates = {0.0, 0.1, 0.19};
  for (const auto& [frame, label] : {std::pair{-1, 2}, std::pair{40, 0}}) {
    env::EnvSnapshot env;
    env.robot.q = env.robot.qd = env.previous_action = Eigen::VectorXd::Constant(2, 0.5);
    env.rng = "7 8 9";
    env.start_frame = frame;
    env.start_label = label;
    saved.envs.push_back(env);
  }
  saved.calm = CalmLatents::Snapshot{torch::rand({2, 4}), {5, 1}, {0, 2}, "1 2 3"};
  const std::string path = dir / "s.state.pt";
  SaveTrainState(path, saved);
  const TrainState back = LoadTrainState(path);
  EXPECT_EQ(back.blow_ups, 2);
  EXPECT_EQ(back.replay_next, 3);
  EXPECT_TRUE(torch::equal(back.replay, saved.replay));
  EXPECT_TRUE(torch::equal(back.replay_labels, saved.replay_labels));
  EXPECT_TRUE(torch::equal(back.history, saved.history));
  EXPECT_TRUE(torch::equal(back.history_fresh, saved.history_fresh));
  EXPECT_EQ(back.label_weights, saved.label_weights);
  EXPECT_EQ(back.fall_start_rates, saved.fall_start_rates);
  ASSERT_EQ(back.envs.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.envs[i].start_frame, saved.envs[i].start_frame);
    EXPECT_EQ(back.envs[i].start_label, saved.envs[i].start_label);
    EXPECT_EQ(back.envs[i].robot.q, saved.envs[i].robot.q);
  }
  ASSERT_TRUE(back.calm.has_value());
  EXPECT_TRUE(torch::equal(back.calm->latents, saved.calm->latents));
  EXPECT_EQ(back.calm->hold, saved.calm->hold);
  EXPECT_EQ(back.calm->labels, saved.calm->labels);
  EXPECT_EQ(back.calm->rng, saved.calm->rng);
  saved.calm.reset();  // a CSI run's state holds none
  SaveTrainState(path, saved);
  EXPECT_FALSE(LoadTrainState(path).calm.has_value());
}

INSTANTIATE_TEST_SUITE_P(Methods, Resume, ::testing::Values("csi", "calm", "csi+window"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param == "csi+window" ? std::string("csi_window") : info.param;
                         });

}  // namespace
}  // namespace csi::rl
