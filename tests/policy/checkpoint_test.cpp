// Checkpoints round-trip the networks and the Adam states: after restoring into fresh networks
// and optimisers, one more identical step leaves both copies equal. A fresh Adam (zero moments,
// step 1) takes a different step, so the test fails if the states are not restored.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <limits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "policy/checkpoint.h"

namespace csi::policy {
namespace {

constexpr int64_t kObservations = 6, kLabels = 2, kActions = 3, kState = 4;

struct Learner {
  ActorCritic model{kObservations, kLabels, kActions, false};
  Mlp discriminator{2 * kState + kLabels, std::vector<int64_t>{512, 256}, 1};
  torch::optim::Adam policy_optimizer{model->parameters(), torch::optim::AdamOptions(1e-3)};
  torch::optim::Adam discriminator_optimizer{discriminator->parameters(), torch::optim::AdamOptions(1e-3)};

  void Step(uint64_t seed) {
    auto generator = torch::make_generator<torch::CPUGeneratorImpl>(seed);
    torch::Tensor x = torch::randn({16, kObservations}, generator);
    torch::Tensor c = torch::one_hot(torch::randint(0, kLabels, {16}, generator, torch::kLong), kLabels).to(torch::kFloat);
    torch::Tensor t = torch::randn({16, 2 * kState + kLabels}, generator);
    policy_optimizer.zero_grad();
    (model->Mean(x, c).square().sum() + model->Value(x, c).square().sum()).backward();
    policy_optimizer.step();
    discriminator_optimizer.zero_grad();
    discriminator->forward(t).square().sum().backward();
    discriminator_optimizer.step();
  }
};

// A header as csi-train writes it, for these sizes.
nlohmann::json Header() {
  return {{"format", "checkpoint"}, {"format_version", 1}, {"method", "csi"}, {"label_names", {"a", "b"}},
          {"robot", "toy"}, {"dataset", "toy.npz"}, {"iteration", 1}, {"env_steps", 64},
          {"observation_size", kObservations}, {"action_size", kActions},
          {"state_layout", {{{"name", "h"}, {"offset", 0}, {"size", kState}}}}};
}

bool SameParameters(const torch::nn::Module& a, const torch::nn::Module& b) {
  auto pb = b.named_parameters();
  for (const auto& p : a.named_parameters()) {
    if (!torch::equal(p.value(), pb[p.key()])) return false;
  }
  return true;
}

TEST(Checkpoint, RestoresNetworksAndAdamStates) {
  torch::manual_seed(3);
  Learner original;
  for (uint64_t k = 0; k < 3; ++k) original.Step(k);
  const std::string path = (std::filesystem::temp_directory_path() / "csi_checkpoint_test.pt").string();
  Checkpoint saved;
  saved.model = original.model;
  saved.discriminator = original.discriminator;
  saved.observations = RunningNormalizer(kObservations);
  saved.states = RunningNormalizer(kState);
  saved.observations.Update(torch::randn({300, kObservations}) * 2 + 1);
  saved.states.Update(torch::randn({70, kState}));
  saved.policy_optimizer = &original.policy_optimizer;
  saved.discriminator_optimizer = &original.discriminator_optimizer;
  saved.header = Header();
  SaveCheckpoint(path, saved);
  const std::string plain = path + ".plain.pt";  // the same weights without the Adam states
  saved.policy_optimizer = saved.discriminator_optimizer = nullptr;
  SaveCheckpoint(plain, saved);

  torch::manual_seed(4);  // other initial weights
  Learner restored, fresh;
  Checkpoint loaded = LoadCheckpoint(path);
  ASSERT_TRUE(RestoreTrainingState(path, loaded, restored.model, restored.discriminator, restored.policy_optimizer,
                                   restored.discriminator_optimizer));
  EXPECT_TRUE(SameParameters(*original.model, *restored.model));
  EXPECT_TRUE(SameParameters(*original.discriminator, *restored.discriminator));
  // The normalisers come back with their sample counts, so a resumed run's next batch is one
  // batch among 300 samples, not all of them.
  EXPECT_TRUE(torch::equal(loaded.observations.mean, saved.observations.mean));
  EXPECT_TRUE(torch::equal(loaded.observations.var, saved.observations.var));
  EXPECT_NEAR(loaded.observations.count, saved.observations.count, 1e-9);
  EXPECT_NEAR(loaded.states.count, saved.states.count, 1e-9);
  EXPECT_GT(loaded.observations.count, 299.0);

  // Weights only, fresh optimisers: the control that shows the states matter.
  Checkpoint weights_only = LoadCheckpoint(plain);
  EXPECT_FALSE(RestoreTrainingState(plain, weights_only, fresh.model, fresh.discriminator, fresh.policy_optimizer,
                                    fresh.discriminator_optimizer));
  EXPECT_TRUE(SameParameters(*original.model, *fresh.model));

  original.Step(99);
  restored.Step(99);
  fresh.Step(99);
  EXPECT_TRUE(SameParameters(*original.model, *restored.model));
  EXPECT_TRUE(SameParameters(*original.discriminator, *restored.discriminator));
  EXPECT_FALSE(SameParameters(*original.model, *fresh.model));
  for (const std::string& p : {path, path + ".json", plain, plain + ".json"}) std::remove(p.c_str());
}

// Checkpoints are verified, not trusted (the issue "Hostile input, round 2"): a policy weight
// that is NaN, a normaliser that is Inf, or a truncated archive is refused by name (exit 4), so
// neither a rollout nor an export runs on it.
TEST(Checkpoint, NonFiniteTensorsAndTruncatedArchivesAreRefusedByName) {
  torch::manual_seed(5);
  Learner learner;
  const std::string path = (std::filesystem::temp_directory_path() / "csi_checkpoint_nan_test.pt").string();
  Checkpoint saved;
  saved.model = learner.model;
  saved.discriminator = learner.discriminator;
  saved.observations = RunningNormalizer(kObservations);
  saved.states = RunningNormalizer(kState);
  saved.header = Header();
  SaveCheckpoint(path, saved);
  EXPECT_NO_THROW(LoadCheckpoint(path));
  auto refused = [&](const std::string& want) {
    try {
      LoadCheckpoint(path);
      ADD_FAILURE() << "accepted a checkpoint that should say: " << want;
    } catch (const core::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  };
  {
    torch::NoGradGuard no_grad;
    learner.model->policy->log_std[1] = std::numeric_limits<float>::quiet_NaN();
  }
  SaveCheckpoint(path, saved);
  refused("'policy.log_std' holds 1 non-finite of 3 values");
  {
    torch::NoGradGuard no_grad;
    learner.model->policy->log_std.fill_(0.0);
  }
  saved.states.var[2] = std::numeric_limits<float>::infinity();
  SaveCheckpoint(path, saved);
  refused("'state_var' holds 1 non-finite");
  saved.states = RunningNormalizer(kState);
  SaveCheckpoint(path, saved);
  const std::string bytes = core::ReadFile(path);
  core::WriteFileAtomically(path, bytes.substr(0, bytes.size() / 2));
  refused("cannot read the checkpoint archive");
  for (const std::string& p : {path, path + ".json"}) std::remove(p.c_str());
}

// A checkpoint whose policy observes another number of values (one written before the
// observation gained the root angular velocity, or one of another robot) is refused by name.
// Fine-tuning (csi-train --init) onto more skills, in another order: each old skill's policy
// action, value and discriminator logit are the model's, for CSI (the encoder sees the label) and
// CAMP (policy, value and discriminator see it); a network that differs by more is refused.
TEST(Checkpoint, InitialiseFromCarriesEachSkillToItsNewIndex) {
  for (const bool one_hot : {false, true}) {
    torch::manual_seed(5);
    Checkpoint model;
    model.model = ActorCritic(kObservations, kLabels, kActions, one_hot);
    model.discriminator = Mlp(2 * kState + kLabels, std::vector<int64_t>{512, 256}, 1);
    constexpr int64_t kGrown = 3;
    const std::vector<int64_t> new_index = {2, 0};  // old "a" is new label 2, old "b" new label 0
    ActorCritic grown(kObservations, kGrown, kActions, one_hot);
    Mlp discriminator(2 * kState + kGrown, std::vector<int64_t>{512, 256}, 1);
    InitialiseFrom(model, new_index, kGrown, grown, discriminator);
    torch::NoGradGuard no_grad;
    const torch::Tensor x = torch::randn({5, kObservations}), window = torch::randn({5, 2 * kState});
    for (int64_t j = 0; j < kLabels; ++j) {
      const torch::Tensor old_c = torch::one_hot(torch::full({5}, j, torch::kLong), kLabels).to(torch::kFloat);
      const torch::Tensor new_c = torch::one_hot(torch::full({5}, new_index[j], torch::kLong), kGrown).to(torch::kFloat);
      EXPECT_TRUE(torch::allclose(model.model->Mean(x, old_c), grown->Mean(x, new_c))) << "one_hot " << one_hot << " skill " << j;
      EXPECT_TRUE(torch::allclose(model.model->Value(x, old_c), grown->Value(x, new_c))) << "one_hot " << one_hot;
      EXPECT_TRUE(torch::allclose(model.discriminator->forward(torch::cat({window, old_c}, -1)),
                                  discriminator->forward(torch::cat({window, new_c}, -1))));
    }
    EXPECT_TRUE(torch::equal(model.model->policy->log_std, grown->policy->log_std));
    // The new label 1 started as the model's label 0: it acts, values and is judged as that one.
    ActorCritic started(kObservations, kGrown, kActions, one_hot);
    Mlp started_discriminator(2 * kState + kGrown, std::vector<int64_t>{512, 256}, 1);
    InitialiseFrom(model, new_index, kGrown, started, started_discriminator, {-1, 0, -1});
    const torch::Tensor first = torch::one_hot(torch::full({5}, 0, torch::kLong), kLabels).to(torch::kFloat);
    const torch::Tensor added = torch::one_hot(torch::full({5}, 1, torch::kLong), kGrown).to(torch::kFloat);
    EXPECT_TRUE(torch::allclose(model.model->Mean(x, first), started->Mean(x, added))) << "one_hot " << one_hot;
    EXPECT_TRUE(torch::allclose(model.discriminator->forward(torch::cat({window, first}, -1)),
                                started_discriminator->forward(torch::cat({window, added}, -1))));
    ActorCritic other(kObservations + 1, kGrown, kActions, one_hot);
    EXPECT_THROW(InitialiseFrom(model, new_index, kGrown, other, discriminator), core::FormatError);
  }
}

TEST(CheckpointHeader, ObservationSizeOfAnotherBuildIsRefusedWithTheSizes) {
  const nlohmann::json header = {{"robot", "bruce"}, {"observation_size", 54}};
  EXPECT_NO_THROW(CheckObservationSize(header, 54, "c.pt"));
  try {
    CheckObservationSize(header, 57, "c.pt");
    FAIL() << "an older observation passed";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("observes 54 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("has 57 (the root angular velocity was added"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckObservationSize(header, 80, "c.pt"), core::FormatError);
  EXPECT_THROW(CheckObservationSize(nlohmann::json::object(), 54, "c.pt"), core::FormatError);
}

}  // namespace
}  // namespace csi::policy
