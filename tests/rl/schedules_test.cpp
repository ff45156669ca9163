// csi-train's additions to the paper's objective: the penalty ramp, the skill-velocity reward
// and its fade, and the environment options a checkpoint records for rollouts.
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/options.h"
#include "env/env.h"
#include "rl/skill_velocity.h"
#include "rl/train.h"
#include "skills/label.h"
#include "test_util.h"

namespace csi::rl {
namespace {
using env::EnvOptions;
using env::EnvOptionsFromJson;
using env::EnvOptionsToJson;

TEST(PenaltyRamp, OffBeforeTheStartThenLinearToFull) {
  TrainOptions o;
  EXPECT_EQ(PenaltyScale(o, 0), 1.0);  // no ramp: the paper's weights throughout
  o.penalty_ramp_start = 10;
  EXPECT_EQ(PenaltyScale(o, 9), 0.0);
  EXPECT_EQ(PenaltyScale(o, 10), 1.0);  // a step when the ramp has no length
  o.penalty_ramp_iterations = 4;
  EXPECT_EQ(PenaltyScale(o, 9), 0.0);
  EXPECT_DOUBLE_EQ(PenaltyScale(o, 10), 0.25);
  EXPECT_DOUBLE_EQ(PenaltyScale(o, 11), 0.5);
  EXPECT_DOUBLE_EQ(PenaltyScale(o, 13), 1.0);
  EXPECT_DOUBLE_EQ(PenaltyScale(o, 1000), 1.0);
}

TEST(MethodDefaults, CalmsTableBeatsAConfigFileButNotTheCommandLine) {
  csi::testing::TempDir dir;
  core::WriteFileAtomically(dir / "paper.yaml", "learning_rate: 5.0e-5\ngamma: 0.95\nminibatch_size: 32768\n");
  nlohmann::json replaced;  // what the last parse's WithMethodDefaults put in
  auto parse = [&](std::vector<std::string> args) {
    CLI::App app;
    std::string log_level;
    core::AddCommonOptions(app, &log_level);
    TrainOptions o;
    o.Register(app);
    args.insert(args.begin(), "csi-train");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    app.parse(static_cast<int>(argv.size()), argv.data());
    return o.WithMethodDefaults(&replaced);
  };
  const std::string config = dir / "paper.yaml";
  // The config file's values are CSI's table: CALM's own table replaces them.
  TrainOptions calm = parse({"--dataset", "d.npz", "-o", "run", "--method", "calm", "--config", config});
  EXPECT_EQ(calm.learning_rate, 2e-5);
  EXPECT_EQ(calm.gamma, 0.99);
  EXPECT_EQ(calm.minibatch_size, 16384);
  EXPECT_EQ(replaced, nlohmann::json({{"learning_rate", 2e-5}, {"gamma", 0.99}, {"minibatch_size", 16384}}));
  // A value on the command line wins, and is not reported as replaced.
  calm = parse({"--dataset", "d.npz", "-o", "run", "--method", "calm", "--config", config, "--learning_rate", "1e-4"});
  EXPECT_EQ(calm.learning_rate, 1e-4);
  EXPECT_EQ(calm.gamma, 0.99);
  EXPECT_FALSE(replaced.contains("learning_rate"));
  // CSI keeps the file's values.
  TrainOptions csi = parse({"--dataset", "d.npz", "-o", "run", "--config", config});
  EXPECT_EQ(csi.learning_rate, 5e-5);
  EXPECT_EQ(csi.gamma, 0.95);
  EXPECT_TRUE(replaced.empty());
}

TEST(LearningRateSchedule, FixedBeforeItsStartThenAdaptive) {
  TrainOptions o;
  EXPECT_EQ(DesiredKl(o, 0), 0.0);  // off by default: the paper's fixed rate
  o.desired_kl = 0.01;
  EXPECT_EQ(DesiredKl(o, 0), 0.01);  // from the first iteration unless told otherwise
  o.desired_kl_start = 1200;
  EXPECT_EQ(DesiredKl(o, 1199), 0.0);
  EXPECT_EQ(DesiredKl(o, 1200), 0.01);
  EXPECT_EQ(DesiredKl(o, 5000), 0.01);
}

TEST(SkillVelocity, WeightHoldsThenFadesToZero) {
  TrainOptions o;
  EXPECT_EQ(SkillVelocityWeight(o, 5), 0.0);  // off by default
  o.w_skill_velocity = 0.5;
  EXPECT_EQ(SkillVelocityWeight(o, 100000), 0.5);  // no fade: forever
  o.skill_velocity_fade_start = 100;
  o.skill_velocity_fade_iterations = 10;
  EXPECT_EQ(SkillVelocityWeight(o, 99), 0.5);
  EXPECT_DOUBLE_EQ(SkillVelocityWeight(o, 100), 0.45);
  EXPECT_NEAR(SkillVelocityWeight(o, 104), 0.25, 1e-12);
  EXPECT_EQ(SkillVelocityWeight(o, 109), 0.0);
  EXPECT_EQ(SkillVelocityWeight(o, 500), 0.0);
}

TEST(SkillVelocity, FloorHoldsUnderTheFadeFromItsStart) {
  TrainOptions o;
  o.w_skill_velocity = 0.5;
  o.skill_velocity_fade_start = 100;
  o.skill_velocity_fade_iterations = 100;
  o.skill_velocity_floor = 0.25;
  o.skill_velocity_floor_start = 200;  // the fade reaches 0 first, then the floor comes back
  EXPECT_EQ(SkillVelocityWeight(o, 99), 0.5);
  EXPECT_NEAR(SkillVelocityWeight(o, 174), 0.125, 1e-12);  // below the floor before its start
  EXPECT_EQ(SkillVelocityWeight(o, 199), 0.0);
  EXPECT_EQ(SkillVelocityWeight(o, 200), 0.25);
  EXPECT_EQ(SkillVelocityWeight(o, 100000), 0.25);
  o.skill_velocity_floor_start = 0;  // from the start: the fade stops at the floor
  EXPECT_EQ(SkillVelocityWeight(o, 50), 0.5);
  EXPECT_NEAR(SkillVelocityWeight(o, 139), 0.3, 1e-12);
  EXPECT_EQ(SkillVelocityWeight(o, 160), 0.25);
  o.skill_velocity_floor = 0.0;  // no floor: the plain fade
  EXPECT_NEAR(SkillVelocityWeight(o, 160), 0.195, 1e-12);
  EXPECT_EQ(SkillVelocityWeight(o, 199), 0.0);
}

TEST(SkillVelocity, FloorAboveTheWeightIsAUsageError) {
  TrainOptions o;
  o.w_skill_velocity = 0.5;
  o.skill_velocity_floor = 0.25;
  EXPECT_NO_THROW(o.Check());
  o.skill_velocity_floor = 0.75;
  EXPECT_THROW(o.Check(), core::UsageError);
  o.skill_velocity_floor = -0.1;
  EXPECT_THROW(o.Check(), core::UsageError);
  o.skill_velocity_floor = 0.0;
  o.skill_velocity_floor_start = -1;
  EXPECT_THROW(o.Check(), core::UsageError);
}

TEST(Tracking, WeightHoldsThenFadesToZeroOnItsOwnSchedule) {
  TrainOptions o;
  EXPECT_EQ(TrackingWeight(o, 5), 0.0);  // off by default
  o.w_tracking = 1.0;
  o.w_skill_velocity = 0.5;
  o.skill_velocity_fade_start = 0;
  o.skill_velocity_fade_iterations = 5;  // the other warm start's fade is not this one's
  EXPECT_EQ(TrackingWeight(o, 100000), 1.0);
  o.tracking_fade_start = 200;
  o.tracking_fade_iterations = 100;
  EXPECT_EQ(TrackingWeight(o, 199), 1.0);
  EXPECT_DOUBLE_EQ(TrackingWeight(o, 200), 0.99);
  EXPECT_NEAR(TrackingWeight(o, 249), 0.5, 1e-12);
  EXPECT_EQ(TrackingWeight(o, 299), 0.0);
  EXPECT_EQ(SkillVelocityWeight(o, 10), 0.0);
}

TEST(SkillVelocity, TargetsAreTheReferenceMeansAndTheRewardPeaksOnThem) {
  skills::Options label;
  label.manifest = csi::testing::SourcePath("data/skills/demo_bruce.yaml");
  label.output = "unused.npz";
  formats::Artifact dataset = skills::BuildDataset(label);
  robot::Robot robot = robot::LoadRobot(csi::testing::SourcePath("data/robots/bruce/bruce.yaml"), {}, false);
  features::ReferenceMotions refs(robot, dataset);
  const int64_t labels = static_cast<int64_t>(refs.label_names().size());
  torch::Tensor rates = SkillRootRates(robot, refs, labels);
  ASSERT_EQ(rates.size(0), labels);
  ASSERT_EQ(refs.label_names()[0], "Walk Forward");
  ASSERT_EQ(refs.label_names()[2], "Stand Still");
  ASSERT_EQ(refs.label_names()[3], "Turn Left in Place");
  EXPECT_GT(rates[0][0].item<double>(), 0.2);            // the walk goes forward
  EXPECT_LT(std::abs(rates[2][0].item<double>()), 0.1);  // standing does not
  EXPECT_GT(rates[3][2].item<double>(), 0.2);            // the left turn turns left
  // A transition moving exactly at the walk's rates earns 1; 0.5 m/s slower,
  // (exp(-0.25 / (0.25 (1 + |v_c|^2))) + 1) / 2.
  const int64_t ds = features::DiscriminatorStateSize(robot);
  torch::Tensor t = torch::zeros({2, 2 * ds});
  for (int64_t row = 0; row < 2; ++row) {
    t[row][ds + 7] = rates[0][0] - (row == 1 ? 0.5 : 0.0);
    t[row][ds + 8] = rates[0][1];
    t[row][ds + 12] = rates[0][2];
  }
  torch::Tensor r = SkillVelocityReward(robot, t, torch::tensor({0, 0}), rates);
  EXPECT_NEAR(r[0].item<double>(), 1.0, 1e-6);
  const double speed2 = std::pow(rates[0][0].item<double>(), 2) + std::pow(rates[0][1].item<double>(), 2);
  EXPECT_NEAR(r[1].item<double>(), 0.5 * (std::exp(-1.0 / (1.0 + speed2)) + 1.0), 1e-5);
  // The same motion commanded as Stand Still earns less.
  EXPECT_LT(SkillVelocityReward(robot, t, torch::tensor({2, 2}), rates)[0].item<double>(), 0.9);

  // The laplace kernel: 1 on the target too, exp(-0.5 / sqrt(s_v)) for the half 0.5 m/s off, and
  // a slope up to the target where the gaussian is flat: 0.1 m/s slow costs it several times more.
  const VelocityKernel laplace = ParseVelocityKernel("laplace");
  torch::Tensor l = SkillVelocityReward(robot, t, torch::tensor({0, 0}), rates, laplace);
  EXPECT_NEAR(l[0].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(l[1].item<double>(), 0.5 * (std::exp(-0.5 / std::sqrt(0.25 * (1.0 + speed2))) + 1.0), 1e-5);
  t[1][ds + 7] = rates[0][0] - 0.1;
  const double gaussian_cost = 1.0 - SkillVelocityReward(robot, t, torch::tensor({0, 0}), rates)[1].item<double>();
  const double laplace_cost = 1.0 - SkillVelocityReward(robot, t, torch::tensor({0, 0}), rates, laplace)[1].item<double>();
  EXPECT_GT(laplace_cost, 3 * gaussian_cost);
  // Half the width: the same 0.1 m/s costs e^-x for e^-2x, and on the target it still earns 1.
  torch::Tensor narrow = SkillVelocityReward(robot, t, torch::tensor({0, 0}), rates, laplace, 0.5);
  EXPECT_NEAR(narrow[0].item<double>(), 1.0, 1e-6);
  const double half = std::exp(-0.1 / std::sqrt(0.25 * (1.0 + speed2)));
  EXPECT_NEAR(narrow[1].item<double>(), 0.5 * (half * half + 1.0), 1e-5);
  // Half the yaw width only: the same slow walk costs what it did, a yaw error 0.1 rad/s off costs
  // e^-2x in the yaw half where the full width costs e^-x.
  torch::Tensor yaw_narrow = SkillVelocityReward(robot, t, torch::tensor({0, 0}), rates, laplace, 1.0, 0.5);
  EXPECT_NEAR(yaw_narrow[0].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(yaw_narrow[1].item<double>(), 0.5 * (half + 1.0), 1e-5);
  t[1][ds + 7] = rates[0][0];
  t[1][ds + 12] = rates[0][2] + 0.1;
  const double yaw_half = std::exp(-0.1 / std::sqrt(0.25 * (1.0 + std::pow(rates[0][2].item<double>(), 2))));
  EXPECT_NEAR(SkillVelocityReward(robot, t, torch::tensor({0, 0}), rates, laplace)[1].item<double>(),
              0.5 * (1.0 + yaw_half), 1e-5);
  EXPECT_NEAR(SkillVelocityReward(robot, t, torch::tensor({0, 0}), rates, laplace, 1.0, 0.5)[1].item<double>(),
              0.5 * (1.0 + yaw_half * yaw_half), 1e-5);
  EXPECT_THROW(ParseVelocityKernel("cosine"), core::UsageError);
}

TEST(EnvOptionsJson, RoundTripsAndOldHeadersKeepTheDefaults) {
  EnvOptions o;
  o.action_scale = 0.5;
  o.reference_start_probability = 0.9;
  o.matched_start_probability = 0.5;
  o.sim.gain_scale = 0.75;
  o.max_episode_steps = 500;
  EnvOptions back = EnvOptionsFromJson(EnvOptionsToJson(o));
  EXPECT_EQ(back.action_scale, 0.5);
  EXPECT_EQ(back.reference_start_probability, 0.9);
  EXPECT_EQ(back.matched_start_probability, 0.5);
  EXPECT_EQ(back.sim.gain_scale, 0.75);
  EXPECT_EQ(back.max_episode_steps, 500);
  EXPECT_EQ(EnvOptionsFromJson(nlohmann::json()).action_scale, EnvOptions().action_scale);  // no "env" key
  EXPECT_THROW(EnvOptionsFromJson({{"action_scale", "big"}}), core::FormatError);
  EXPECT_THROW(EnvOptionsFromJson({{"action_scale", -1}}), core::FormatError);
  EXPECT_THROW(EnvOptionsFromJson({{"matched_start_probability", 2}}), core::FormatError);
  // Every value within its bound, the refusal naming it (issue "Hostile input, round 2").
  for (const auto& [key, value] : std::vector<std::pair<std::string, double>>{
           {"physics_steps_per_control", 1e8}, {"physics_dt", 0}, {"friction", -1}, {"action_scale", 1e308},
           {"max_episode_steps", -1}, {"max_joint_speed", 0}, {"gain_scale", 1e9}}) {
    try {
      EnvOptionsFromJson({{key, value}});
      ADD_FAILURE() << "accepted " << key << " " << value;
    } catch (const core::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("option " + key + " "), std::string::npos) << e.what();
    }
  }
  // A sidecar's domain randomisation too, as a damaged file (exit 4), not an option (exit 2).
  for (const nlohmann::json& randomization :
       {nlohmann::json{{"friction", {-1, 2}}}, nlohmann::json{{"gain_scale", {2, 1}}}, nlohmann::json{{"max_delay_steps", 1e6}},
        nlohmann::json{{"push_velocity", -1}}, nlohmann::json{{"observation_noise", {{"joint_velocities", -0.5}}}}}) {
    EXPECT_THROW(EnvOptionsFromJson({{"randomization", randomization}}), core::FormatError) << randomization.dump();
  }
  EXPECT_EQ(EnvOptionsFromJson({{"randomization", {{"friction", {0.5, 1.25}}}}}).randomization.friction[1], 1.25);
}

}  // namespace
}  // namespace csi::rl
