#include <gtest/gtest.h>

#include "features/features.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>

#include "core/error.h"
#include "formats/artifact.h"
#include "robot/kinematics.h"
#include "render/render.h"
#include "test_util.h"

namespace csi::render {
namespace {

std::shared_ptr<const robot::Robot> H1() {
  return std::make_shared<robot::Robot>(robot::LoadRobot(csi::testing::SourcePath("data/robots/h1/h1.yaml"), {}, false));
}

// A one-frame track of H1 standing at the origin in its default pose (plus `changes`).
Track Pose(const std::shared_ptr<const robot::Robot>& robot, const std::map<std::string, double>& changes = {}) {
  Track track("h1", 50, robot);
  TrackFrame frame;
  frame.root.translation() = Eigen::Vector3d(0, 0, robot->config.base_height);
  frame.q = robot->DefaultPose();
  for (const auto& [joint, value] : changes) frame.q[robot->model.joints()[robot->model.FindJoint(joint)].q_idx] = value;
  track.frames().push_back(frame);
  return track;
}

// The front camera: on +X looking back at the robot, which faces +X.
Camera Front() { return Camera::LookAt(Eigen::Vector3d(4, 0, 0.9), Eigen::Vector3d(0, 0, 0.9), 320, 240); }

cv::Mat Draw(const Track* track, const Camera& camera) {
  Canvas canvas(camera.width, camera.height);
  if (track) {
    canvas.DrawBackground(camera);
    auto triangles = track->Triangles(0);
    canvas.DrawTriangles(camera, triangles);
  } else {
    canvas.DrawBackground(camera);
  }
  return canvas.image().clone();
}

bool Differs(const cv::Mat& a, const cv::Mat& b, const Eigen::Vector3d& pixel) {
  cv::Vec3b pa = a.at<cv::Vec3b>(static_cast<int>(pixel.y()), static_cast<int>(pixel.x()));
  cv::Vec3b pb = b.at<cv::Vec3b>(static_cast<int>(pixel.y()), static_cast<int>(pixel.x()));
  return std::abs(pa[0] - pb[0]) + std::abs(pa[1] - pb[1]) + std::abs(pa[2] - pb[2]) > 30;
}

Eigen::Vector3d HandOf(const std::shared_ptr<const robot::Robot>& robot, const Track& track, const std::string& hand) {
  robot::RobotData data(robot->model);
  robot::ForwardKinematics(robot->model, data, track.frame(0).root, track.frame(0).q);
  const auto& ee = robot->config.end_effectors[robot->EndEffectorIndex(hand)];
  return data.world_from_link[robot->model.FindLink(ee.link)] * ee.offset_in_link;
}

TEST(Render, SilhouetteIsWhereTheProjectionSays) {
  auto robot = H1();
  Track track = Pose(robot);
  Camera camera = Front();
  cv::Mat empty = Draw(nullptr, camera), standing = Draw(&track, camera);
  robot::RobotData data(robot->model);
  robot::ForwardKinematics(robot->model, data, track.frame(0).root, track.frame(0).q);
  Eigen::Vector3d chest = data.world_from_link[robot->model.FindLink("torso_link")] * Eigen::Vector3d(0, 0, 0.27);
  Eigen::Vector3d pelvis = data.world_from_link[0].translation();
  for (const Eigen::Vector3d& p : {chest, pelvis}) {
    Eigen::Vector3d px = camera.Project(p);
    EXPECT_TRUE(Differs(empty, standing, px)) << "no robot at " << px.transpose();
  }
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0.8, 0.9), Eigen::Vector3d(0, -0.8, 1.6)}) {
    EXPECT_FALSE(Differs(empty, standing, camera.Project(p))) << "robot pixels in empty air at " << p.transpose();
  }
  // Its image is centred on the robot's axis: the chest projects to the middle column.
  EXPECT_NEAR(camera.Project(chest).x(), 160, 3);
}

TEST(Render, RaisedLeftArmAppearsOnTheImageRightFromTheFront) {
  auto robot = H1();
  Track down = Pose(robot), up = Pose(robot, {{"left_shoulder_roll_joint", 1.5}});
  Camera camera = Front();
  cv::Mat empty = Draw(nullptr, camera), a = Draw(&down, camera), b = Draw(&up, camera);
  Eigen::Vector3d hand = HandOf(robot, up, "left_hand");
  EXPECT_GT(hand.y(), 0.4) << "the raised left hand is out to the robot's left";
  Eigen::Vector3d px = camera.Project(hand);
  EXPECT_GT(px.x(), 160 + 20) << "the robot's left is the image's right seen from the front";
  EXPECT_TRUE(Differs(empty, b, px)) << "no hand where it projects";
  EXPECT_FALSE(Differs(empty, a, px)) << "the lowered arm already covered the raised hand's pixel";
  // And mirrored: the right arm raised shows on the image's left.
  Track right_up = Pose(robot, {{"right_shoulder_roll_joint", -1.5}});
  Eigen::Vector3d right_px = camera.Project(HandOf(robot, right_up, "right_hand"));
  EXPECT_LT(right_px.x(), 160 - 20);
  EXPECT_TRUE(Differs(empty, Draw(&right_up, camera), right_px));
}

TEST(Render, VideoReadsBackWithTheRequestedFramesRateAndSize) {
  csi::testing::TempDir dir;
  auto robot = H1();
  Options options;
  options.size = "320x240";
  options.fps = 25;
  options.output = dir / "v.mp4";
  options.sheet = dir / "s.png";
  options.sheet_frames = 6;
  options.sheet_columns = 3;
  std::vector<Track> tracks = {Pose(robot)};
  for (int k = 1; k < 25; ++k) tracks[0].frames().push_back(tracks[0].frame(0));
  cv::Mat frame = RenderFrame(tracks, options, 0.0);
  EXPECT_EQ(frame.cols, 320);
  EXPECT_EQ(frame.rows, 240);
  cv::VideoWriter writer(dir / "v.mp4", cv::VideoWriter::fourcc('a', 'v', 'c', '1'), 25, frame.size());
  if (!writer.isOpened()) writer.open(dir / "v.mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 25, frame.size());
  ASSERT_TRUE(writer.isOpened());
  for (int k = 0; k < 25; ++k) writer.write(RenderFrame(tracks, options, k / 50.0));
  writer.release();
  cv::VideoCapture capture(dir / "v.mp4");
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT)), 25);
  EXPECT_NEAR(capture.get(cv::CAP_PROP_FPS), 25.0, 1e-3);
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)), 320);
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)), 240);
}

TEST(Render, ToolWritesVideoAndSheetOfAMocapClip) {
  csi::testing::TempDir dir;
  // The whole tool path on a mocap clip (stick figure): the video's frames and the sheet's size.
  Options options;
  options.input = csi::testing::SourcePath("data/mocap/demo/wave.bvh");
  options.inputs.map = csi::testing::SourcePath("data/maps/cmu_cgspeed_bvh_h1.yaml");
  options.output = dir / "w.mp4";
  options.sheet = dir / "w.png";
  options.size = "320x240";
  options.fps = 10;
  options.end_s = 1.9;
  options.sheet_frames = 4;
  options.sheet_columns = 2;
  render::Run(options);
  cv::VideoCapture capture(dir / "w.mp4");
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT)), 20);
  EXPECT_NEAR(capture.get(cv::CAP_PROP_FPS), 10.0, 1e-3);
  cv::Mat sheet = cv::imread(dir / "w.png");
  EXPECT_EQ(sheet.cols, 320);  // 2 columns of half-size (160 px) frames
  EXPECT_EQ(sheet.rows, 240);  // 2 rows of 120 px
  EXPECT_FALSE(std::filesystem::exists(dir / "w.mp4.tmp.mp4"));
}

// A trajectories artifact in csi-rollout's own features (features::DiscriminatorState) renders as the
// robot moved: tilt from R_r, heading and path integrated from w_r and v_r, labels overlay.
TEST(Render, TrajectoriesRenderWithIntegratedRootAndLabels) {
  csi::testing::TempDir dir;
  auto robot = H1();
  const int steps = 50, ds = features::DiscriminatorStateSize(*robot);
  const double pitch = 0.2, yaw_rate = 0.5, speed = 1.0, fps = 50;
  std::vector<float> states(2 * steps * ds, 0.0f);
  std::vector<Eigen::Matrix3d> truth;
  for (int n = 0; n < 2; ++n) {
    for (int t = 0; t < steps; ++t) {
      // Walking forward at 1 m/s while turning left at 0.5 rad/s, leaning forward 0.2 rad.
      const double yaw = yaw_rate * t / fps;
      features::KinematicState k;
      k.world_from_root.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY())).toRotationMatrix();
      k.world_from_root.translation() = Eigen::Vector3d(0, 0, robot->config.base_height);
      k.root_lin_vel = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(speed, 0, 0);
      k.root_ang_vel = Eigen::Vector3d(0, 0, yaw_rate);
      k.q = robot->DefaultPose();
      k.qd = Eigen::VectorXd::Zero(robot->model.nq());
      k.ee_pos = features::EndEffectorPositions(*robot, k.world_from_root, k.q);
      features::DiscriminatorState(*robot, k, &states[(n * steps + t) * ds]);
      if (n == 0) truth.push_back(k.world_from_root.linear());
    }
  }
  formats::Artifact a("trajectories");
  a.meta()["robot"] = "h1";
  a.meta()["fps"] = fps;
  a.meta()["label_names"] = {"Walk Forward", "Stand Still"};
  a.meta()["state_layout"] = features::StateLayout(*robot);
  a.Set("states", formats::Array::From<float>({2, steps, ds}, states));
  std::vector<int32_t> labels(2 * steps, 0);
  std::fill(labels.begin() + steps, labels.end(), 1);  // trajectory 1 is told to stand still
  a.Set("labels", formats::Array::From<int32_t>({2, steps}, labels));
  a.Set("terminated", formats::Array::From<bool>({2, steps}, std::vector<bool>(2 * steps, false)));
  a.Set("seeds", formats::Array::From<uint64_t>({2}, {1, 2}));
  formats::WriteArtifact(dir / "t.npz", a);
  InputOptions inputs;
  inputs.robot = csi::testing::SourcePath("data/robots/h1/h1.yaml");
  inputs.trajectories = {0};
  Track track = LoadTrack(dir / "t.npz", inputs);
  ASSERT_EQ(track.num_frames(), steps);
  for (int t : {0, 10, steps - 1}) {
    // Upright with the right lean and heading (not lying on its back, as decoding R_r as the
    // first two columns would draw it).
    EXPECT_TRUE(track.frame(t).root.linear().isApprox(truth[t], 1e-5)) << "frame " << t << "\n" << track.frame(t).root.linear();
  }
  // The path: an arc of radius speed / yaw_rate = 2 m, 0.98 s long (to the integration's step).
  const double arc = yaw_rate * (steps - 1) / fps;
  EXPECT_NEAR(track.frame(steps - 1).root.translation().x(), 2.0 * std::sin(arc), 0.03);
  EXPECT_NEAR(track.frame(steps - 1).root.translation().y(), 2.0 * (1 - std::cos(arc)), 0.03);
  EXPECT_NEAR(track.frame(10).root.translation().z(), robot->config.base_height, 1e-6);
  EXPECT_EQ(track.frame(0).label, "Walk Forward");
  inputs.trajectories = {2};
  EXPECT_THROW(LoadTrack(dir / "t.npz", inputs), core::UsageError);

  // Several trajectories play one after another, each with its own label and from the origin
  // (csi-rollout --schedule each rendered as every skill in turn).
  inputs.trajectories = {1, 0};
  Track both = LoadTrack(dir / "t.npz", inputs);
  ASSERT_EQ(both.num_frames(), 2 * steps);
  EXPECT_EQ(both.frame(0).label, "Stand Still");
  EXPECT_EQ(both.frame(steps - 1).label, "Stand Still");
  EXPECT_EQ(both.frame(steps).label, "Walk Forward");
  EXPECT_EQ(both.frame(steps).clip, "trajectory 0");
  EXPECT_TRUE(both.frame(steps).root.translation().head<2>().isZero(1e-9)) << both.frame(steps).root.translation();
  EXPECT_TRUE(both.frame(steps).root.linear().isApprox(truth[0], 1e-5));
  EXPECT_NEAR(both.frame(2 * steps - 1).root.translation().x(), track.frame(steps - 1).root.translation().x(), 1e-9);
}

// --play picks trajectories by their own labels: csi-rollout's schedules may draw them in any
// order, and a video of every skill, or of every switch to the next skill, still finds them.
TEST(Render, PlayFindsEachSkillAndEverySwitchToTheNextByTheLabels) {
  csi::testing::TempDir dir;
  auto robot = H1();
  const int steps = 10, ds = features::DiscriminatorStateSize(*robot), count = 5;
  std::vector<float> states(count * steps * ds, 0.0f);
  for (int n = 0; n < count; ++n) {
    for (int t = 0; t < steps; ++t) {
      features::KinematicState k;
      k.world_from_root.translation() = Eigen::Vector3d(0, 0, robot->config.base_height);
      k.root_lin_vel = k.root_ang_vel = Eigen::Vector3d::Zero();
      k.q = robot->DefaultPose();
      k.qd = Eigen::VectorXd::Zero(robot->model.nq());
      k.ee_pos = features::EndEffectorPositions(*robot, k.world_from_root, k.q);
      features::DiscriminatorState(*robot, k, &states[(n * steps + t) * ds]);
    }
  }
  // Three skills; (first, second) label of each trajectory, in a shuffled order.
  const std::vector<std::pair<int, int>> schedule = {{2, 1}, {1, 2}, {2, 0}, {0, 1}, {0, 2}};
  std::vector<int32_t> labels;
  for (auto [first, second] : schedule) {
    for (int t = 0; t < steps; ++t) labels.push_back(t < steps / 2 ? first : second);
  }
  formats::Artifact a("trajectories");
  a.meta()["robot"] = "h1";
  a.meta()["fps"] = 50.0;
  a.meta()["label_names"] = {"A", "B", "C"};
  a.meta()["state_layout"] = features::StateLayout(*robot);
  a.Set("states", formats::Array::From<float>({count, steps, ds}, states));
  a.Set("labels", formats::Array::From<int32_t>({count, steps}, labels));
  a.Set("terminated", formats::Array::From<bool>({count, steps}, std::vector<bool>(count * steps, false)));
  a.Set("seeds", formats::Array::From<uint64_t>({count}, {1, 2, 3, 4, 5}));
  formats::WriteArtifact(dir / "t.npz", a);
  InputOptions inputs;
  inputs.robot = csi::testing::SourcePath("data/robots/h1/h1.yaml");
  inputs.play = "switch_chain";  // A->B is trajectory 3, B->C 1, C->A 2
  Track chain = LoadTrack(dir / "t.npz", inputs);
  ASSERT_EQ(chain.pieces(), 3);
  EXPECT_EQ(chain.frame(0).clip, "trajectory 3");
  EXPECT_EQ(chain.frame(steps).clip, "trajectory 1");
  EXPECT_EQ(chain.frame(2 * steps).clip, "trajectory 2");
  EXPECT_EQ(chain.frame(2 * steps + steps - 1).label, "A");
  inputs.play = "each_skill";  // the first trajectory commanded A, B, C: 3, 1, 0
  Track each = LoadTrack(dir / "t.npz", inputs);
  ASSERT_EQ(each.pieces(), 3);
  EXPECT_EQ(each.frame(0).clip, "trajectory 3");
  EXPECT_EQ(each.frame(steps).clip, "trajectory 1");
  EXPECT_EQ(each.frame(2 * steps).clip, "trajectory 0");
  inputs.play = "every_other";
  EXPECT_THROW(LoadTrack(dir / "t.npz", inputs), core::UsageError);
}

}  // namespace
}  // namespace csi::render
