#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/atomic_file.h"
#include "core/error.h"
#include "motion/robot_motion.h"
#include "env/vec_env.h"
#include "skills/label.h"
#include "shipped_robot.h"
#include "test_util.h"

namespace csi::env {
namespace {

robot::Robot Load(const std::string& name) { return csi::testing::LoadShippedRobot(name); }

formats::Artifact DemoDataset(const std::string& robot) {
  skills::Options options;
  options.manifest = csi::testing::SourcePath("data/skills/demo_" + robot + ".yaml");
  options.output = "unused.npz";
  return skills::BuildDataset(options);
}

// AlienGo has no demo mocap: a trot-like stepping motion made directly in joint space.
formats::Artifact AlienGoMotion(const robot::Robot& robot) {
  motion::RobotMotion m;
  m.fps = 50;
  for (int t = 0; t < 100; ++t) {
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.translation() = Eigen::Vector3d(0.01 * t, 0, robot.config.base_height);
    root.linear() = Eigen::AngleAxisd(0.003 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Eigen::VectorXd q = robot.DefaultPose();
    for (int leg = 0; leg < 4; ++leg) {
      double phase = (leg == 0 || leg == 3 ? 0 : M_PI) + 2 * M_PI * t / 25.0;
      q[3 * leg + 1] += 0.2 * std::sin(phase);
      q[3 * leg + 2] -= 0.3 * std::max(0.0, std::sin(phase));
    }
    m.world_from_root.push_back(root);
    m.q.push_back(q);
  }
  formats::Artifact a = motion::MotionArtifact(robot, m, motion::Quality());
  a.meta()["source"] = "synthetic";
  a.meta()["map"] = "none";
  return a;
}

// Reference motions played kinematically in the simulator give the same discriminator states as
// the dataset's own arrays: one feature function for both.
void CheckFeatureEquality(const robot::Robot& robot, const formats::Artifact& artifact) {
  features::ReferenceMotions refs(robot, artifact);
  sim::Simulation sim(robot, sim::SimOptions());
  const int ds = features::DiscriminatorStateSize(robot);
  int sum = 0;
  for (const auto& segment : features::StateLayout(robot)) sum += segment["size"].get<int>();
  EXPECT_EQ(sum, ds);
  std::vector<float> from_sim(ds), from_ref(ds);
  for (size_t t = 0; t < refs.frames().size(); t += 7) {
    const features::KinematicState& ref = refs.frames()[t];
    sim::RobotState s;
    s.world_from_root = ref.world_from_root;
    s.root_lin_vel = ref.root_lin_vel;
    s.root_ang_vel = ref.root_ang_vel;
    s.q = ref.q;
    s.qd = ref.qd;
    sim.SetState(s);
    features::DiscriminatorState(robot, ReadKinematicState(robot, sim), from_sim.data());
    features::DiscriminatorState(robot, ref, from_ref.data());
    for (int k = 0; k < ds; ++k) {
      ASSERT_NEAR(from_sim[k], from_ref[k], 1e-4 * (1 + std::abs(from_ref[k]))) << robot.config.name << " frame " << t << " feature " << k;
    }
  }
}

TEST(Features, SimulatorAndReferenceAgreeH1) {
  robot::Robot robot = Load("h1");
  CheckFeatureEquality(robot, DemoDataset("h1"));
}
TEST(Features, SimulatorAndReferenceAgreeBruce) {
  robot::Robot robot = Load("bruce");
  CheckFeatureEquality(robot, DemoDataset("bruce"));
}
TEST(Features, SimulatorAndReferenceAgreeAlienGo) {
  robot::Robot robot = Load("aliengo");
  CheckFeatureEquality(robot, AlienGoMotion(robot));
}

TEST(Features, HeadingIsRemovedAndGravityIsInTheRootFrame) {
  robot::Robot robot = Load("h1");
  features::KinematicState a;
  a.world_from_root.translation() = Eigen::Vector3d(3, 4, 1.0);
  a.q = robot.DefaultPose();
  a.qd = Eigen::VectorXd::Zero(robot.model.nq());
  a.root_lin_vel = Eigen::Vector3d(1, 0, 0);
  a.root_ang_vel = Eigen::Vector3d(0, 0, 0.7);
  a.ee_pos = features::EndEffectorPositions(robot, a.world_from_root, a.q);
  features::KinematicState b = a;  // the same motion turned 90 degrees about Z and moved elsewhere
  b.world_from_root.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.world_from_root.translation() = Eigen::Vector3d(-2, 0, 1.0);
  b.root_lin_vel = Eigen::Vector3d(0, 1, 0);
  b.ee_pos = features::EndEffectorPositions(robot, b.world_from_root, b.q);
  std::vector<float> sa(features::DiscriminatorStateSize(robot)), sb(sa.size());
  features::DiscriminatorState(robot, a, sa.data());
  features::DiscriminatorState(robot, b, sb.data());
  for (size_t k = 0; k < sa.size(); ++k) EXPECT_NEAR(sa[k], sb[k], 1e-5) << "feature " << k;
  std::vector<float> o(features::ObservationSize(robot));
  features::PolicyObservation(robot, a, Eigen::VectorXd::Zero(robot.model.nq()), o.data());
  const int nq = robot.model.nq();
  EXPECT_NEAR(o[nq], 1.0f, 1e-6);       // v_r forward
  EXPECT_NEAR(o[nq + 5], 0.7f, 1e-6);   // w_r: the yaw rate, which the policy must see to turn
  EXPECT_NEAR(o[nq + 8], -1.0f, 1e-6);  // gravity straight down in the root frame
  std::vector<float> ob(o.size());
  features::PolicyObservation(robot, b, Eigen::VectorXd::Zero(nq), ob.data());
  for (size_t k = 0; k < o.size(); ++k) EXPECT_NEAR(o[k], ob[k], 1e-5) << "observation " << k;
}

TEST(Env, StartsFromReferencesSeventyPercentWithIndependentLabels) {
  robot::Robot robot = Load("bruce");
  formats::Artifact dataset = DemoDataset("bruce");
  features::ReferenceMotions refs(robot, dataset);
  const int labels = static_cast<int>(refs.label_names().size());
  EnvOptions options;
  Env env(robot, &refs, labels, options, 42);
  int reference_starts = 0, n = 2000;
  std::vector<int> counts_ref(labels, 0), counts_default(labels, 0);
  for (int i = 0; i < n; ++i) {
    env.Reset();
    bool from_default = env.state().q.isApprox(robot.DefaultPose(), 1e-5) &&
                        std::abs(env.state().world_from_root.translation().z() - robot.config.base_height - 0.005) < 1e-5;
    reference_starts += !from_default;
    (from_default ? counts_default : counts_ref)[env.label()]++;
  }
  EXPECT_NEAR(reference_starts / double(n), 0.7, 0.04);
  for (int l = 0; l < labels; ++l) {
    EXPECT_NEAR(counts_ref[l] / double(reference_starts), 1.0 / labels, 0.05) << "label " << l;
    EXPECT_NEAR(counts_default[l] / double(n - reference_starts), 1.0 / labels, 0.07) << "label " << l;
  }
}

// The clip of the reference frame nearest to a start's joints (-1: none within 1e-4 rad).
int StartClip(const features::ReferenceMotions& refs, const Eigen::VectorXd& q) {
  int nearest = -1;
  double best = 1e-4;
  for (size_t c = 0; c < refs.clips().size(); ++c) {
    const features::ReferenceClip& clip = refs.clips()[c];
    for (int f = clip.start; f < clip.start + clip.length; ++f) {
      const double d = (refs.frames()[f].q - q).cwiseAbs().maxCoeff();
      if (d < best) best = d, nearest = static_cast<int>(c);
    }
  }
  return nearest;
}

// Share of reference starts whose clip has the episode's label, and each label's share of
// the episodes.
std::pair<double, std::vector<double>> StartsInTheirSkill(const robot::Robot& robot, const features::ReferenceMotions& refs,
                                                          int labels, double matched, int n) {
  EnvOptions options;
  options.reference_start_probability = 1.0;
  options.matched_start_probability = matched;
  Env env(robot, &refs, labels, options, 11);
  int in_skill = 0;
  std::vector<double> share(labels, 0.0);
  for (int i = 0; i < n; ++i) {
    env.Reset();
    const int clip = StartClip(refs, env.state().q);
    EXPECT_GE(clip, 0) << "every start is a reference frame";
    if (clip >= 0) in_skill += refs.clips()[clip].label == env.label();
    share[env.label()] += 1.0 / n;
  }
  return {in_skill / double(n), share};
}

TEST(Env, MatchedStartsBeginInTheCommandedSkillsOwnClip) {
  robot::Robot robot = Load("bruce");
  formats::Artifact dataset = DemoDataset("bruce");
  features::ReferenceMotions refs(robot, dataset);
  const int labels = static_cast<int>(refs.label_names().size());
  ASSERT_GE(labels, 3);
  // Independent draws: a start is in its own skill 1/labels of the time, however the clips are
  // spread over the skills.
  const double chance = 1.0 / labels;
  const int n = 600;
  auto [independent, independent_share] = StartsInTheirSkill(robot, refs, labels, 0.0, n);
  auto [half, half_share] = StartsInTheirSkill(robot, refs, labels, 0.5, n);
  auto [all, all_share] = StartsInTheirSkill(robot, refs, labels, 1.0, n);
  EXPECT_NEAR(independent, chance, 0.06);
  EXPECT_NEAR(half, 0.5 + 0.5 * chance, 0.06);
  EXPECT_EQ(all, 1.0);
  for (int l = 0; l < labels; ++l) {  // the skills themselves are drawn as before
    EXPECT_NEAR(all_share[l], 1.0 / labels, 0.06) << "label " << l;
    EXPECT_NEAR(half_share[l], 1.0 / labels, 0.06) << "label " << l;
  }
}

TEST(Tracking, RewardIsOneOnTheReferenceAndDeepMimicsKernelsOffIt) {
  robot::Robot robot = Load("bruce");
  features::ReferenceMotions refs(robot, DemoDataset("bruce"));
  const features::KinematicState& reference = refs.frames()[10];
  EXPECT_DOUBLE_EQ(TrackingReward(reference, reference), 1.0);
  EXPECT_DOUBLE_EQ(TrackingDistance(reference, reference), 0.0);
  features::KinematicState off = reference;
  off.q[3] += 0.1;   // a knee 0.1 rad off: the pose term exp(-2 x 0.01)
  off.qd[0] -= 2.0;  // a hip 2 rad/s off: the velocity term exp(-0.1 x 4)
  EXPECT_NEAR(TrackingReward(off, reference), (0.65 * std::exp(-0.02) + 0.1 * std::exp(-0.4)) / 0.75, 1e-12);
  EXPECT_NEAR(TrackingDistance(off, reference), 0.02 + 0.4, 1e-12);
  off.q[3] += 1.0;  // further off, less reward
  EXPECT_LT(TrackingReward(off, reference), 0.2);
}

// The frame of `label`'s clips with the least TrackingDistance to `state`.
int NearestFrame(const features::ReferenceMotions& refs, int label, const features::KinematicState& state) {
  int nearest = -1;
  double best = 1e300;
  for (const features::ReferenceClip& clip : refs.clips()) {
    if (clip.label != label) continue;
    for (int f = clip.start; f < clip.start + clip.length; ++f) {
      const double d = TrackingDistance(state, refs.frames()[f]);
      if (d < best) best = d, nearest = f;
    }
  }
  return nearest;
}

// Every episode starts in a clip of its own skill.
EnvOptions OwnClipStarts() {
  EnvOptions options;
  options.reference_start_probability = 1.0;
  options.matched_start_probability = 1.0;
  return options;
}

TEST(Tracking, AnEpisodeTracksItsOwnClipOnAClockAndLoops) {
  robot::Robot robot = Load("bruce");
  features::ReferenceMotions refs(robot, DemoDataset("bruce"));
  const EnvOptions options = OwnClipStarts();
  ASSERT_DOUBLE_EQ(ControlRate(options), refs.fps());  // one frame per step
  Env env(robot, &refs, static_cast<int>(refs.label_names().size()), options, 5);
  int wrapped = 0;
  for (int episode = 0; episode < 20; ++episode) {
    env.Reset();
    const int start = env.tracked_frame();
    ASSERT_GE(start, 0);
    EXPECT_LT((refs.frames()[start].q - env.state().q).cwiseAbs().maxCoeff(), 1e-4) << "the start frame itself is tracked";
    int clip = -1;
    for (size_t c = 0; c < refs.clips().size(); ++c) {
      if (start >= refs.clips()[c].start && start < refs.clips()[c].start + refs.clips()[c].length) clip = int(c);
    }
    ASSERT_GE(clip, 0);
    const features::ReferenceClip& own = refs.clips()[clip];
    EXPECT_EQ(own.label, env.label());
    if (!own.loop) continue;  // the turn: the next test hands it over
    for (int k = 1; k <= 60; ++k) {
      const StepResult r = env.Step(Eigen::VectorXd::Zero(robot.model.nq()));
      if (r.terminated || r.timed_out) break;
      const int expected = own.start + (start - own.start + k) % own.length;
      ASSERT_EQ(env.tracked_frame(), expected) << "episode " << episode << " step " << k;
      wrapped += expected < start;
      EXPECT_DOUBLE_EQ(r.tracking, TrackingReward(env.state(), refs.frames()[expected]));
    }
  }
  EXPECT_GT(wrapped, 0) << "no episode reached its clip's end";
}

TEST(Tracking, ADefaultStartOrANewLabelTracksTheSkillsNearestFrame) {
  robot::Robot robot = Load("bruce");
  features::ReferenceMotions refs(robot, DemoDataset("bruce"));
  const int labels = static_cast<int>(refs.label_names().size());
  EnvOptions options;
  options.reference_start_probability = 0.0;
  Env env(robot, &refs, labels, options, 9);
  for (int episode = 0; episode < 6; ++episode) {
    env.Reset();
    EXPECT_EQ(env.tracked_frame(), NearestFrame(refs, env.label(), env.state()));
    for (int k = 0; k < 5; ++k) env.Step(Eigen::VectorXd::Zero(robot.model.nq()));
    const int other = (env.label() + 1) % labels;
    env.set_label(other);
    EXPECT_EQ(env.tracked_frame(), NearestFrame(refs, other, env.state())) << "after the switch";
  }
  // A clip that does not loop hands over to the nearest frame when it ends.
  formats::Artifact once = DemoDataset("bruce");
  const int64_t clips = static_cast<int64_t>(refs.clips().size());
  once.Set("clip_loop", formats::Array::From<bool>({clips}, std::vector<bool>(clips, false)));
  features::ReferenceMotions no_loops(robot, once);
  Env ends(robot, &no_loops, labels, OwnClipStarts(), 3);
  int handovers = 0;
  for (int episode = 0; episode < 20 && handovers == 0; ++episode) {
    ends.Reset();
    int previous = ends.tracked_frame();
    for (int k = 0; k < 200; ++k) {
      const StepResult r = ends.Step(Eigen::VectorXd::Zero(robot.model.nq()));
      if (r.terminated || r.timed_out) break;
      if (ends.tracked_frame() != previous + 1) {
        EXPECT_EQ(ends.tracked_frame(), NearestFrame(no_loops, ends.label(), ends.state()));
        ++handovers;
        break;
      }
      previous = ends.tracked_frame();
    }
  }
  EXPECT_GT(handovers, 0);
}

TEST(Tracking, ASnapshotKeepsTheTrackedFrame) {
  robot::Robot robot = Load("bruce");
  features::ReferenceMotions refs(robot, DemoDataset("bruce"));
  const EnvOptions options = OwnClipStarts();
  Env env(robot, &refs, static_cast<int>(refs.label_names().size()), options, 21);
  for (int k = 0; k < 7; ++k) env.Step(Eigen::VectorXd::Zero(robot.model.nq()));
  const EnvSnapshot snapshot = env.Snapshot();
  Env copy(robot, &refs, static_cast<int>(refs.label_names().size()), options, 99);
  ASSERT_GE(snapshot.start_frame, 0) << "a start in a clip";
  copy.Restore(snapshot);
  env.Restore(snapshot);  // both in fresh Bullet worlds (env.h: Restore)
  EXPECT_EQ(copy.tracked_frame(), env.tracked_frame());
  EXPECT_EQ(copy.start_frame(), snapshot.start_frame) << "the episode's start comes back with it";
  EXPECT_EQ(copy.start_label(), snapshot.start_label);
  const StepResult a = env.Step(Eigen::VectorXd::Zero(robot.model.nq()));
  const StepResult b = copy.Step(Eigen::VectorXd::Zero(robot.model.nq()));
  EXPECT_EQ(copy.tracked_frame(), env.tracked_frame());
  EXPECT_DOUBLE_EQ(a.tracking, b.tracking);
}

TEST(Env, AFixedBaseStaysMountedWhateverTheStart) {
  robot::Robot robot = robot::LoadRobot(csi::testing::SourcePath("data/robots/h1/h1_fixed.yaml"), {}, false);
  ASSERT_FALSE(robot.config.floating_base);
  formats::Artifact dataset = DemoDataset("h1");
  features::ReferenceMotions refs(robot, dataset);
  EnvOptions options;
  options.reference_start_probability = 1.0;
  Env env(robot, &refs, 6, options, 3);
  for (int k = 0; k < 5; ++k) {
    env.Reset();
    EXPECT_FALSE(env.state().q.isApprox(robot.DefaultPose(), 1e-6)) << "joints start from a reference frame";
    for (int s = 0; s < 20; ++s) env.Step(Eigen::VectorXd::Zero(robot.model.nq()));
    EXPECT_NEAR(env.state().world_from_root.translation().z(), features::MountHeight(robot), 1e-5);
    EXPECT_TRUE(env.state().world_from_root.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-5));
  }
}

// A fixed base cannot follow a clip's root: its references carry the joints on the mounted
// root, so policy and reference differ only where the joints do (else the discriminator tells a
// march apart by its root bob alone).
TEST(Features, AFixedBaseSeesItsReferencesOnTheMountedRoot) {
  robot::Robot fixed = robot::LoadRobot(csi::testing::SourcePath("data/robots/h1/h1_fixed.yaml"), {}, false);
  formats::Artifact dataset = DemoDataset("h1");
  features::ReferenceMotions refs(fixed, dataset), floating(Load("h1"), dataset);
  bool root_moves = false;
  for (size_t t = 0; t < refs.frames().size(); ++t) {
    const features::KinematicState& s = refs.frames()[t];
    ASSERT_NEAR(s.world_from_root.translation().z(), features::MountHeight(fixed), 1e-12);
    ASSERT_TRUE(s.world_from_root.linear().isIdentity(1e-12));
    ASSERT_EQ(s.root_lin_vel.norm() + s.root_ang_vel.norm(), 0.0);
    ASSERT_TRUE(s.q.isApprox(floating.frames()[t].q));
    root_moves = root_moves || floating.frames()[t].root_lin_vel.norm() > 0.1;
  }
  EXPECT_TRUE(root_moves) << "the demo clips' roots move: the test would not show the pinning";
  CheckFeatureEquality(fixed, dataset);  // set into the fixed simulation, the same features
}

TEST(Env, ControlRateIsThePhysicsRateOverItsStepsPerControl) {
  EnvOptions options;  // 200 Hz physics, 4 steps per control
  EXPECT_DOUBLE_EQ(ControlRate(options), 50.0);
  options.sim.physics_dt = 0.002;
  options.sim.physics_steps_per_control = 10;
  EXPECT_DOUBLE_EQ(ControlRate(options), 50.0);
  options.sim.physics_steps_per_control = 5;
  EXPECT_DOUBLE_EQ(ControlRate(EnvOptionsFromJson(EnvOptionsToJson(options))), 100.0);
}

// Values no simulation of a robot can mean are refused naming the key, the value and the bound,
// the smallest physics step among them (1e-308 s passed as positive and gave a control rate of
// 1e307 Hz that no artifact records), and the bounds are the table docs/errors.md holds.
TEST(Env, OptionsOutsideTheirBoundsAreRefusedAndTheBoundsAreTheDocsTable) {
  EnvOptions fine;
  EXPECT_NO_THROW(CheckEnvOptions(fine, "test", "hint"));
  const auto refused = [](EnvOptions o, const std::string& message) {
    try {
      CheckEnvOptions(o, "deploy config 'x.yaml'", "hint");
      ADD_FAILURE() << "accepted: " << message;
    } catch (const core::FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  EnvOptions o;
  o.sim.physics_dt = 1e-308;
  refused(o, "physics_dt 1e-308 is outside [1e-05, 0.1]");
  o = fine;
  o.sim.physics_dt = std::nan("");
  refused(o, "physics_dt nan");
  o = fine;
  o.sim.physics_steps_per_control = 100000000;
  refused(o, "physics_steps_per_control 1e+08 is outside [1, 1000]");
  o = fine;
  o.action_scale = 0;
  refused(o, "action_scale 0 is outside (0, 100]");
  const std::string docs = core::ReadFile(csi::testing::SourcePath("docs/errors.md"));
  EXPECT_NE(docs.find(EnvOptionBoundsTable()), std::string::npos) << "docs/errors.md lacks, verbatim:\n" << EnvOptionBoundsTable();
}

TEST(Env, FallingTerminatesAndStandingTimesOut) {
  robot::Robot robot = Load("bruce");
  EnvOptions options;
  options.max_episode_steps = 100;
  Env standing(robot, nullptr, 1, options, 1);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.model.nq());
  StepResult r;
  for (int k = 0; k < 100; ++k) {
    r = standing.Step(zero);
    ASSERT_FALSE(r.terminated) << "step " << k;
  }
  EXPECT_TRUE(r.timed_out);
  options.sim.gain_scale = 0.0;
  Env limp(robot, nullptr, 1, options, 1);
  bool terminated = false;
  for (int k = 0; k < 100 && !terminated; ++k) {
    r = limp.Step(zero);
    terminated = r.terminated;
    EXPECT_FALSE(r.timed_out && r.terminated);
  }
  EXPECT_TRUE(terminated);
}

TEST(VecEnv, ABlownUpEnvIsResetAndCountedNotACrash) {
  robot::Robot robot = Load("bruce");
  VecEnv vec(robot, nullptr, 1, 3, 1, EnvOptions(), 5);
  sim::RobotState wild = vec.env(1).simulation().GetState();
  wild.qd.setConstant(5000.0);  // far beyond any joint speed
  vec.env(1).simulation().SetState(wild);
  std::vector<float> actions(3 * vec.action_size(), 0.0f);
  vec.Step(actions.data());
  EXPECT_EQ(vec.blow_ups(), 1);
  EXPECT_TRUE(vec.terminated()[1]);
  EXPECT_FALSE(vec.terminated()[0]);
  EXPECT_EQ(vec.env(1).steps(), 0) << "the blown-up env was reset";
  for (float x : vec.observations()) ASSERT_TRUE(std::isfinite(x));
}

TEST(VecEnv, EndedEpisodesReportTheirLengthAndStaggeredEnvsTimeOutApart) {
  robot::Robot robot = Load("bruce");
  EnvOptions options;
  options.max_episode_steps = 20;
  const int n = 16;
  std::vector<float> actions(n * robot.model.nq(), 0.0f);
  VecEnv together(robot, nullptr, 1, n, 1, options, 3);  // default-pose starts: nobody falls
  for (int k = 0; k < 19; ++k) {
    together.Step(actions.data());
    for (int i = 0; i < n; ++i) ASSERT_EQ(together.ended_episode_steps()[i], 0) << "step " << k;
  }
  together.Step(actions.data());
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(together.timed_out()[i]);
    EXPECT_EQ(together.ended_episode_steps()[i], 20);
  }
  VecEnv staggered(robot, nullptr, 1, n, 1, options, 3);
  staggered.StaggerTimeLimits();
  std::vector<int> ages;
  for (int i = 0; i < n; ++i) {
    ages.push_back(staggered.env(i).steps());
    EXPECT_GE(ages.back(), 0);
    EXPECT_LT(ages.back(), 20);
  }
  std::sort(ages.begin(), ages.end());
  EXPECT_GE(std::unique(ages.begin(), ages.end()) - ages.begin(), 6) << "16 draws from 20 values";
  std::vector<int> ended_at(n, -1);
  for (int k = 0; k < 20; ++k) {
    staggered.Step(actions.data());
    for (int i = 0; i < n; ++i) {
      if (staggered.timed_out()[i] && ended_at[i] < 0) ended_at[i] = k;
    }
  }
  std::sort(ended_at.begin(), ended_at.end());
  EXPECT_GE(ended_at.front(), 0) << "every env timed out within one time limit";
  EXPECT_GE(std::unique(ended_at.begin(), ended_at.end()) - ended_at.begin(), 6) << "not all at once";
}

// Whoever learns of an ended episode after the auto-reset (the trainer's fall starts) still
// learns where it started, whether it timed out, fell, or was ended by the caller.
TEST(VecEnv, EndedEpisodesReportWhereTheyStarted) {
  robot::Robot robot = Load("bruce");
  features::ReferenceMotions refs(robot, DemoDataset("bruce"));
  EnvOptions options = OwnClipStarts();
  options.max_episode_steps = 4;
  const int n = 6, labels = static_cast<int>(refs.label_names().size());
  VecEnv vec(robot, &refs, labels, n, 1, options, 11);
  std::vector<float> actions(n * robot.model.nq(), 0.0f);
  std::vector<std::pair<int, int>> starts;
  for (int i = 0; i < n; ++i) starts.push_back({vec.env(i).start_frame(), vec.env(i).start_label()});
  vec.Terminate(2);  // a caller's early termination
  EXPECT_EQ(vec.ended_episode_starts()[2], starts[2]);
  starts[2] = {vec.env(2).start_frame(), vec.env(2).start_label()};
  int ended = 0, moved = 0;
  for (int k = 0; k < 4; ++k) {
    vec.Step(actions.data());
    for (int i = 0; i < n; ++i) {
      if (!vec.ended_episode_steps()[i]) continue;
      ++ended;
      EXPECT_EQ(vec.ended_episode_starts()[i], starts[i]) << "env " << i << " step " << k;
      ASSERT_GE(starts[i].first, 0);
      starts[i] = {vec.env(i).start_frame(), vec.env(i).start_label()};
      moved += starts[i] != vec.ended_episode_starts()[i];
    }
  }
  EXPECT_GE(ended, n) << "every episode ends within its time limit";
  EXPECT_GT(moved, 0) << "new episodes start elsewhere";
}

TEST(VecEnv, SameSeedSameTrajectoriesWhateverTheThreads) {
  robot::Robot robot = Load("bruce");
  formats::Artifact dataset = DemoDataset("bruce");
  features::ReferenceMotions refs(robot, dataset);
  auto run = [&](int threads) {
    EnvOptions options;
    options.max_episode_steps = 15;  // some resets inside the window
    VecEnv vec(robot, &refs, 4, 6, threads, options, 7);
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0.0f, 0.2f);
    std::vector<float> actions(vec.num_envs() * vec.action_size());
    std::vector<float> trace;
    for (int k = 0; k < 40; ++k) {
      for (float& a : actions) a = noise(rng);
      vec.Step(actions.data());
      trace.insert(trace.end(), vec.next_states().begin(), vec.next_states().end());
      trace.insert(trace.end(), vec.observations().begin(), vec.observations().end());
      for (int l : vec.labels()) trace.push_back(static_cast<float>(l));
      for (uint8_t d : vec.timed_out()) trace.push_back(d);
    }
    return trace;
  };
  std::vector<float> one = run(1), two = run(2), again = run(2);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(one, two);
  EXPECT_EQ(two, again);
}

}  // namespace
}  // namespace csi::env
