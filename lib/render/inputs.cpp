#include "render/inputs.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "formats/artifact.h"
#include "math/rotation.h"
#include "mocap/mocap_io.h"
#include "motion/retarget_clip.h"
#include "motion/robot_motion.h"
#include "motion/skeleton_map.h"

namespace csi::render {
namespace fs = std::filesystem;
namespace {

std::shared_ptr<const robot::Robot> RobotFor(const formats::Artifact& artifact, const InputOptions& options) {
  std::string path = options.robot;
  std::string name = artifact.meta().value("robot", std::string());
  if (path.empty()) {
    path = robot::ShippedRobotPath(name);
    if (!core::FileExists(path)) {
      throw core::UsageError("'" + artifact.source() + "' is for robot '" + name + "'; pass its yaml with --robot",
                             "looked for " + path);
    }
  }
  auto robot = std::make_shared<robot::Robot>(robot::LoadRobot(path, options.package_paths, true));
  if (robot->config.name != name) {
    throw core::FormatError("'" + artifact.source() + "' is for robot '" + name + "', --robot is '" + robot->config.name + "'");
  }
  return robot;
}

Track FromTrajectories(const formats::Artifact& a, const InputOptions& options) {
  auto robot = RobotFor(a, options);
  const auto& shape = a.Get("states").shape;
  const int64_t n = shape[0], steps = shape[1], ds = shape[2];
  if (options.trajectory < 0 || options.trajectory >= n) {
    throw core::UsageError("--trajectory " + std::to_string(options.trajectory) + " is outside the file's " +
                           std::to_string(n) + " trajectories");
  }
  std::map<std::string, std::pair<int, int>> layout;
  for (const auto& segment : a.meta()["state_layout"]) {
    layout[segment.value("name", std::string())] = {segment.value("offset", 0), segment.value("size", 0)};
  }
  for (const char* needed : {"h", "R_r", "v_r", "q"}) {
    if (!layout.count(needed)) throw core::FormatError(a.source() + ": state_layout lacks '" + needed + "'");
  }
  if (layout["q"].second != robot->model.nq()) {
    throw core::FormatError(a.source() + ": states hold " + std::to_string(layout["q"].second) + " joints, robot '" +
                            robot->config.name + "' has " + std::to_string(robot->model.nq()));
  }
  const auto states = a.Get("states").Values<float>();
  const auto labels = a.Get("labels").Values<int32_t>();
  const auto names = a.meta()["label_names"];
  const double fps = a.meta()["fps"].get<double>();
  Track track(fs::path(a.source()).filename().string(), fps, robot);
  // csi-command's trajectories carry the commanded texts: each shows from its step on.
  const nlohmann::json commands = a.meta().value("commands", nlohmann::json::array());
  size_t command = 0;
  std::string caption;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double yaw = 0;
  for (int64_t t = 0; t < steps; ++t) {
    const float* s = &states[(static_cast<size_t>(options.trajectory) * steps + t) * ds];
    TrackFrame frame;
    // States carry neither the horizontal position nor the heading: integrate the yaw rate and
    // the velocity, both in the heading frame.
    if (t > 0) yaw += s[layout["w_r"].first + 2] / fps;
    frame.root.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                          math::DecodeTangentNormal(s + layout["R_r"].first);
    Eigen::Vector2d v(s[layout["v_r"].first], s[layout["v_r"].first + 1]);
    if (t > 0) xy += Eigen::Rotation2Dd(yaw) * v / fps;
    frame.root.translation() = Eigen::Vector3d(xy.x(), xy.y(), s[layout["h"].first]);
    frame.q = Eigen::Map<const Eigen::VectorXf>(s + layout["q"].first, robot->model.nq()).cast<double>();
    int label = labels[static_cast<size_t>(options.trajectory) * steps + t];
    if (label >= 0 && label < static_cast<int>(names.size())) frame.label = names[label].get<std::string>();
    frame.clip = "trajectory " + std::to_string(options.trajectory);
    while (command < commands.size() && commands[command].value("step", int64_t{0}) <= t) {
      caption = commands[command].value("text", std::string());  // the scene quotes every caption
      ++command;
    }
    frame.caption = caption;
    track.frames().push_back(frame);
  }
  return track;
}

Track FromMotion(const formats::Artifact& a, const InputOptions& options) {
  auto robot = RobotFor(a, options);
  motion::RobotMotion m = motion::MotionFromArtifact(*robot, a);
  Track track(fs::path(a.source()).filename().string(), m.fps, robot);
  for (int t = 0; t < m.num_frames(); ++t) {
    TrackFrame frame;
    frame.root = m.world_from_root[t];
    frame.q = m.q[t];
    if (a.format() == "dataset") {
      const auto starts = a.Get("clip_start").Values<int64_t>();
      const auto clip_labels = a.Get("clip_label").Values<int32_t>();
      size_t c = 0;
      while (c + 1 < starts.size() && starts[c + 1] <= t) ++c;
      const auto& label = a.meta()["labels"][clip_labels[c]];
      frame.label = label.value("name", std::string());
      if (label.contains("captions") && !label["captions"].empty()) frame.caption = label["captions"][0];
      frame.clip = a.meta()["clips"][c].value("name", std::string("clip ") + std::to_string(c));
    }
    track.frames().push_back(frame);
  }
  if (a.format() == "dataset" && options.clip >= 0) {
    const auto starts = a.Get("clip_start").Values<int64_t>();
    const auto lengths = a.Get("clip_length").Values<int64_t>();
    if (options.clip >= static_cast<int>(starts.size())) {
      throw core::UsageError("--clip " + std::to_string(options.clip) + " is outside the dataset's " +
                             std::to_string(starts.size()) + " clips");
    }
    std::vector<TrackFrame> selected(track.frames().begin() + starts[options.clip],
                                     track.frames().begin() + starts[options.clip] + lengths[options.clip]);
    track.frames() = selected;
  }
  return track;
}

Track FromMocap(const std::string& path, const InputOptions& options) {
  mocap::Clip clip;
  if (!options.map.empty()) {
    clip = motion::LoadSourceClip(path, options.map, "").clip;  // the map's units and axes, or the data's
  } else {
    mocap::ImportOptions import;
    import.units_m = options.units_m;
    import.up_axis = options.up_axis;
    import.forward_axis = options.forward_axis;
    clip = mocap::LoadMocap(path, import);
  }
  std::vector<int> parents;
  for (const auto& j : clip.skeleton.joints) parents.push_back(j.parent);
  Track track(fs::path(path).filename().string(), clip.fps, nullptr, parents);
  std::vector<Eigen::Isometry3d> pose;
  for (int f = 0; f < clip.num_frames; ++f) {
    mocap::GlobalPose(clip, f, &pose);
    TrackFrame frame;
    for (const auto& p : pose) frame.joints.push_back(p.translation());
    track.frames().push_back(frame);
  }
  return track;
}

}  // namespace

Track LoadTrack(const std::string& path, const InputOptions& options) {
  std::string ext = fs::path(path).extension().string();
  if (ext != ".npz") return FromMocap(path, options);
  formats::Artifact a = formats::ReadArtifact(path);
  if (a.format() == "trajectories") return FromTrajectories(a, options);
  if (a.format() == "motion" || a.format() == "dataset") return FromMotion(a, options);
  throw core::FormatError("'" + path + "' is a " + a.format() + " artifact; csi-render draws motion, dataset and trajectories");
}

}  // namespace csi::render
