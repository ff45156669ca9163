#include "render/inputs.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "formats/artifact.h"
#include "math/rotation.h"
#include "mocap/mocap_io.h"
#include "motion/retarget_clip.h"
#include "motion/robot_motion.h"
#include "motion/skeleton_map.h"
#include "robot/robot_paths.h"

namespace csi::render {
namespace fs = std::filesystem;
namespace {

std::shared_ptr<const robot::Robot> RobotFor(const formats::Artifact& artifact, const InputOptions& options) {
  std::string path = options.robot;
  std::string name = artifact.meta().value("robot", std::string());
  if (path.empty()) {
    path = robot::RecordedRobotPath(name, artifact.meta().value("robot_config", std::string()));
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

// A trajectories artifact's arrays, read once for every trajectory drawn from it.
struct Trajectories {
  std::vector<float> states;
  std::vector<int32_t> labels;
  int64_t count = 0, steps = 0, state_size = 0;
  std::map<std::string, int> offset;  // state_layout segment -> its first index
  nlohmann::json names, commands;
};

// Appends trajectory k's frames to the track, its root path integrated from the origin.
void AppendTrajectory(const Trajectories& file, int64_t k, int nq, Track* track) {
  const float* states = file.states.data() + static_cast<size_t>(k * file.steps * file.state_size);
  const int32_t* labels = file.labels.data() + static_cast<size_t>(k * file.steps);
  const int h = file.offset.at("h"), R_r = file.offset.at("R_r"), v_r = file.offset.at("v_r"), w_r = file.offset.at("w_r"),
            q = file.offset.at("q");
  size_t command = 0;
  std::string caption;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double yaw = 0;
  for (int64_t t = 0; t < file.steps; ++t) {
    const float* s = states + t * file.state_size;
    TrackFrame frame;
    // States carry neither the horizontal position nor the heading: integrate the yaw rate and
    // the velocity, both in the heading frame.
    if (t > 0) yaw += s[w_r + 2] / track->fps();
    frame.root.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * math::DecodeTangentNormal(s + R_r);
    if (t > 0) xy += Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(s[v_r], s[v_r + 1]) / track->fps();
    frame.root.translation() = Eigen::Vector3d(xy.x(), xy.y(), s[h]);
    frame.q = Eigen::Map<const Eigen::VectorXf>(s + q, nq).cast<double>();
    if (labels[t] >= 0 && labels[t] < static_cast<int>(file.names.size())) frame.label = file.names[labels[t]].get<std::string>();
    frame.clip = "trajectory " + std::to_string(k);
    // csi-command's trajectories carry the commanded texts: each shows from its step on.
    while (command < file.commands.size() && file.commands[command].value("step", int64_t{0}) <= t) {
      caption = file.commands[command].value("text", std::string());  // the scene quotes every caption
      ++command;
    }
    frame.caption = caption;
    track->frames().push_back(frame);
  }
  track->AddPiece();
}

// The trajectories --play names, read from the file's labels (first step: the skill commanded;
// last step: the skill switched to), so a video of csi-rollout's schedules never depends on
// the order in which it drew them.
std::vector<int> PlayList(const Trajectories& file, const std::string& play, const std::string& source) {
  const int skills = static_cast<int>(file.names.size());
  std::vector<int> out;
  std::vector<std::string> missing;
  for (int skill = 0; skill < skills; ++skill) {
    const int next = (skill + 1) % skills;
    int found = -1;
    for (int64_t k = 0; k < file.count && found < 0; ++k) {
      const int32_t first = file.labels[k * file.steps], last = file.labels[(k + 1) * file.steps - 1];
      if (first == skill && (play == "each_skill" || last == next)) found = static_cast<int>(k);
    }
    if (found >= 0) {
      out.push_back(found);
    } else {
      missing.push_back(file.names[skill].get<std::string>());
    }
  }
  if (out.empty()) {
    throw core::UsageError("--play " + play + ": " + source + " holds no such trajectory",
                           play == "switch_chain" ? "roll out with csi-rollout --schedule switch" : "roll out with csi-rollout --schedule each");
  }
  if (!missing.empty()) core::LogWarning("--play ", play, ": none for ", nlohmann::json(missing).dump());
  core::LogInfo("--play ", play, ": trajectories ", nlohmann::json(out).dump());
  return out;
}

Track FromTrajectories(const formats::Artifact& a, const InputOptions& options) {
  auto robot = RobotFor(a, options);
  Trajectories file;
  const auto& shape = a.Get("states").shape;
  file.count = shape[0], file.steps = shape[1], file.state_size = shape[2];
  if (options.trajectories.empty()) throw core::UsageError("--trajectory needs at least one index");
  if (options.play != "" && options.play != "each_skill" && options.play != "switch_chain") {
    throw core::UsageError("--play '" + options.play + "' is not each_skill or switch_chain");
  }
  for (int k : options.trajectories) {
    if (k < 0 || k >= file.count) {
      throw core::UsageError("--trajectory " + std::to_string(k) + " is outside the file's " + std::to_string(file.count) +
                             " trajectories", "indices run from 0 to " + std::to_string(file.count - 1));
    }
  }
  std::map<std::string, int> sizes;
  for (const auto& segment : a.meta()["state_layout"]) {
    const std::string name = segment.value("name", std::string());
    file.offset[name] = segment.value("offset", 0);
    sizes[name] = segment.value("size", 0);
  }
  for (const char* needed : {"h", "R_r", "v_r", "w_r", "q"}) {
    if (!file.offset.count(needed)) throw core::FormatError(a.source() + ": state_layout lacks '" + needed + "'");
  }
  if (sizes["q"] != robot->model.nq()) {
    throw core::FormatError(a.source() + ": states hold " + std::to_string(sizes["q"]) + " joints, robot '" +
                            robot->config.name + "' has " + std::to_string(robot->model.nq()));
  }
  file.states = a.Get("states").Values<float>();
  file.labels = a.Get("labels").Values<int32_t>();
  if (static_cast<int64_t>(file.labels.size()) != file.count * file.steps) {
    throw core::FormatError(a.source() + ": labels hold " + std::to_string(file.labels.size()) + " values, states " +
                            std::to_string(file.count) + " x " + std::to_string(file.steps) + " steps");
  }
  file.names = a.meta()["label_names"];
  file.commands = a.meta().value("commands", nlohmann::json::array());
  Track track(fs::path(a.source()).filename().string(), a.meta()["fps"].get<double>(), robot);
  // Several trajectories play one after another (csi-rollout --schedule each: every skill in turn).
  const std::vector<int> chosen = options.play.empty() ? options.trajectories : PlayList(file, options.play, a.source());
  for (int k : chosen) AppendTrajectory(file, k, robot->model.nq(), &track);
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
