#include "motion/interop.h"

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"
#include "robot/kinematics.h"

namespace csi::motion {

FramesJson ReadFramesJson(const std::string& path) {
  const nlohmann::json json = core::ParseJson(core::ReadFile(path), path);
  if (!json.is_object() || !json.contains("Frames") || !json["Frames"].is_array() || json["Frames"].empty()) {
    throw core::FormatError(path + ": no \"Frames\" array", "AMP_for_hardware and motion_imitation files hold one");
  }
  FramesJson out;
  // 1 frame a second to 10 000: outside it the number is damage, and believing it would
  // resample to nothing (1e9 s a frame) or to millions of frames (1e5).
  const nlohmann::json& duration = json.contains("FrameDuration") ? json["FrameDuration"] : nlohmann::json();
  out.frame_duration_s = duration.is_number() ? duration.get<double>() : 0.0;
  if (!(out.frame_duration_s >= 1e-4 && out.frame_duration_s <= 1.0)) {
    throw core::FormatError(path + ": FrameDuration " + duration.dump() + " is not a frame time in [0.0001, 1] s",
                            "AMP_for_hardware and motion_imitation files hold 1/30 to 1/120");
  }
  out.loop_mode = json.value("LoopMode", std::string("Wrap"));
  const auto& frames = json["Frames"];
  const size_t width = frames[0].size();
  out.frames.resize(static_cast<Eigen::Index>(frames.size()), static_cast<Eigen::Index>(width));
  for (size_t t = 0; t < frames.size(); ++t) {
    if (!frames[t].is_array() || frames[t].size() != width) {
      throw core::FormatError(path + ": frame " + std::to_string(t) + " has " + std::to_string(frames[t].size()) +
                              " values, frame 0 has " + std::to_string(width));
    }
    for (size_t k = 0; k < width; ++k) {
      if (!frames[t][k].is_number()) throw core::FormatError(path + ": frame " + std::to_string(t) + " holds a non-number");
      out.frames(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(k)) = frames[t][k].get<double>();
    }
  }
  return out;
}

RobotMotion MotionFromFramesJson(const robot::Robot& robot, const FramesJson& frames, const std::string& path) {
  const int nq = robot.model.nq();
  if (frames.frames.cols() < 7 + nq) {
    throw core::FormatError(path + ": " + std::to_string(frames.frames.cols()) + " values a frame, robot '" +
                                robot.config.name + "' needs at least " + std::to_string(7 + nq),
                            "root position 3, root quaternion x y z w 4, then one angle per actuated joint");
  }
  RobotMotion motion;
  motion.fps = 1.0 / frames.frame_duration_s;
  for (Eigen::Index t = 0; t < frames.frames.rows(); ++t) {
    const auto row = frames.frames.row(t);
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.translation() = row.segment<3>(0).transpose();
    Eigen::Quaterniond quat(row[6], row[3], row[4], row[5]);
    if (quat.norm() < 1e-6) throw core::FormatError(path + ": frame " + std::to_string(t) + " has a zero quaternion");
    root.linear() = quat.normalized().toRotationMatrix();
    motion.world_from_root.push_back(root);
    motion.q.push_back(row.segment(7, nq).transpose());
  }
  return motion;
}

void WriteFramesJson(const std::string& path, const robot::Robot& robot, const formats::Artifact& motion,
                     FramesLayout layout) {
  const auto root_pos = motion.Get("root_pos").Values<double>();
  const auto root_quat = motion.Get("root_quat").Values<double>();
  const auto joint_pos = motion.Get("joint_pos").Values<double>();
  const auto joint_vel = motion.Get("joint_vel").Values<double>();
  const auto lin_vel = motion.Get("root_lin_vel").Values<double>();
  const auto ang_vel = motion.Get("root_ang_vel").Values<double>();
  const int frames = static_cast<int>(motion.Get("root_pos").shape[0]);
  const int nq = robot.model.nq();
  if (static_cast<int>(joint_pos.size()) != frames * nq) {
    throw core::FormatError("motion has " + std::to_string(joint_pos.size() / std::max(frames, 1)) +
                            " joints, robot '" + robot.config.name + "' has " + std::to_string(nq));
  }
  const double fps = motion.meta()["fps"].get<double>();
  robot::RobotData data(robot.model);
  std::vector<std::vector<Eigen::Vector3d>> feet(frames);  // root frame
  for (int t = 0; t < frames; ++t) {
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.translation() = Eigen::Vector3d(root_pos[3 * t], root_pos[3 * t + 1], root_pos[3 * t + 2]);
    root.linear() = Eigen::Quaterniond(root_quat[4 * t + 3], root_quat[4 * t], root_quat[4 * t + 1], root_quat[4 * t + 2])
                        .normalized()
                        .toRotationMatrix();
    Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(&joint_pos[static_cast<size_t>(t) * nq], nq);
    robot::ForwardKinematics(robot.model, data, Eigen::Isometry3d::Identity(), q);
    for (const auto& foot : robot.config.feet) {
      const auto& ee = robot.config.end_effectors[robot.EndEffectorIndex(foot)];
      feet[t].push_back(data.world_from_link[robot.model.FindLink(ee.link)] * ee.offset_in_link);
    }
  }
  nlohmann::json rows = nlohmann::json::array();
  for (int t = 0; t < frames; ++t) {
    std::vector<double> row(root_pos.begin() + 3 * t, root_pos.begin() + 3 * t + 3);
    row.insert(row.end(), root_quat.begin() + 4 * t, root_quat.begin() + 4 * t + 4);
    row.insert(row.end(), joint_pos.begin() + static_cast<size_t>(t) * nq, joint_pos.begin() + static_cast<size_t>(t + 1) * nq);
    if (layout == FramesLayout::kAmpForHardware) {
      Eigen::Matrix3d world_from_root =
          Eigen::Quaterniond(root_quat[4 * t + 3], root_quat[4 * t], root_quat[4 * t + 1], root_quat[4 * t + 2])
              .normalized()
              .toRotationMatrix();
      for (const auto& p : feet[t]) row.insert(row.end(), {p.x(), p.y(), p.z()});
      Eigen::Vector3d v = world_from_root.transpose() * Eigen::Vector3d(lin_vel[3 * t], lin_vel[3 * t + 1], lin_vel[3 * t + 2]);
      Eigen::Vector3d w = world_from_root.transpose() * Eigen::Vector3d(ang_vel[3 * t], ang_vel[3 * t + 1], ang_vel[3 * t + 2]);
      row.insert(row.end(), {v.x(), v.y(), v.z(), w.x(), w.y(), w.z()});
      row.insert(row.end(), joint_vel.begin() + static_cast<size_t>(t) * nq, joint_vel.begin() + static_cast<size_t>(t + 1) * nq);
      int a = std::max(0, t - 1), b = std::min(frames - 1, t + 1);
      for (size_t f = 0; f < feet[t].size(); ++f) {
        Eigen::Vector3d d = a == b ? Eigen::Vector3d::Zero() : Eigen::Vector3d((feet[b][f] - feet[a][f]) * fps / (b - a));
        row.insert(row.end(), {d.x(), d.y(), d.z()});
      }
    }
    rows.push_back(row);
  }
  nlohmann::json out = {{"LoopMode", "Wrap"},
                        {"FrameDuration", 1.0 / fps},
                        {"EnableCycleOffsetPosition", true},
                        {"EnableCycleOffsetRotation", true},
                        {"MotionWeight", 1.0},
                        {"Frames", rows}};
  core::WriteFileAtomically(path, out.dump(1));
}

}  // namespace csi::motion
