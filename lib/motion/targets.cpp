#include "motion/targets.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "mocap/joint_names.h"
#include "robot/kinematics.h"

namespace csi::motion {
namespace {

int RobotLink(const robot::Robot& robot, const std::string& name, const SkeletonMap& map) {
  int l = robot.model.FindLink(name);
  if (l < 0) {
    throw core::FormatError("map '" + map.path + "' names link '" + name + "', which robot '" + robot.config.name +
                                "' lacks",
                            "use a map written for this robot, or list its links with csi-inspect");
  }
  return l;
}

// Rotation with columns forward, left, up from a lateral and a second (up or forward) direction.
Eigen::Matrix3d Frame(const Eigen::Vector3d& left_raw, const Eigen::Vector3d& other, bool other_is_up) {
  Eigen::Vector3d left = left_raw.normalized(), forward, up;
  if (other_is_up) {
    forward = left.cross(other).normalized();
    up = forward.cross(left).normalized();
  } else {
    forward = (other - other.dot(left) * left).normalized();
    up = forward.cross(left).normalized();
  }
  left = up.cross(forward);
  Eigen::Matrix3d r;
  r.col(0) = forward;
  r.col(1) = left;
  r.col(2) = up;
  return r;
}

// Cosine between the source's own facing and the root target's (see Targets): horizontal
// ankle-to-toe directions against the root's forward (humanoids), or the left-right pairs
// against world up x the root's forward (quadrupeds, whose root takes its up from them).
double FacingAgreement(const std::vector<Eigen::Isometry3d>& pose, const Eigen::Isometry3d& root,
                       const std::vector<std::pair<int, int>>& feet, const std::vector<std::pair<int, int>>& left,
                       bool quadruped) {
  Eigen::Vector3d forward = root.linear().col(0);
  forward.z() = 0;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero(), reference = forward;
  if (quadruped) {
    for (const auto& [l, r] : left) direction += pose[l].translation() - pose[r].translation();
    reference = Eigen::Vector3d::UnitZ().cross(forward);
  } else {
    for (const auto& [ankle, toe] : feet) {
      Eigen::Vector3d d = pose[toe].translation() - pose[ankle].translation();
      d.z() = 0;
      if (d.norm() > 1e-9) direction += d.normalized();
    }
  }
  direction.z() = 0;
  if (!(direction.norm() > 1e-9) || !(reference.norm() > 1e-9)) return NAN;
  return direction.normalized().dot(reference.normalized());
}

}  // namespace

Targets ComputeTargets(const mocap::Clip& clip, const robot::Robot& robot, const SkeletonMap& map) {
  if (map.robot != robot.config.name) {
    throw core::FormatError("map '" + map.path + "' is written for robot '" + map.robot + "', not '" +
                            robot.config.name + "'");
  }
  if (clip.num_frames < 2) throw core::FormatError("'" + clip.source + "' has fewer than 2 frames");
  auto joints = [&](const std::vector<std::string>& names) {
    std::vector<int> out;
    for (const auto& n : names) out.push_back(MappedSourceJoint(clip, map, n));
    return out;
  };
  std::vector<int> root_position = joints(map.root_position), floor = joints(map.floor_joints);
  std::vector<std::pair<int, int>> left;
  for (const auto& [l, r] : map.root_left) {
    left.emplace_back(MappedSourceJoint(clip, map, l), MappedSourceJoint(clip, map, r));
  }
  std::pair<int, int> up{-1, -1}, forward{-1, -1};
  if (!map.root_up.first.empty()) {
    up = {MappedSourceJoint(clip, map, map.root_up.first), MappedSourceJoint(clip, map, map.root_up.second)};
  }
  if (!map.root_forward.first.empty()) {
    forward = {MappedSourceJoint(clip, map, map.root_forward.first),
               MappedSourceJoint(clip, map, map.root_forward.second)};
  }
  // Keypoints in the robot's default pose, in the root frame: anchors and segment lengths.
  robot::RobotData rest(robot.model);
  robot::ForwardKinematics(robot.model, rest, Eigen::Isometry3d::Identity(), robot.DefaultPose());
  std::vector<int> keypoint_joints, keypoint_parent;
  std::vector<Eigen::Vector3d> keypoint_in_root;
  for (const auto& k : map.keypoints) {
    keypoint_joints.push_back(MappedSourceJoint(clip, map, k.source));
    keypoint_in_root.push_back(rest.world_from_link[RobotLink(robot, k.link, map)] * k.offset_in_link);
    int parent = -1;
    for (size_t i = 0; i < keypoint_joints.size() - 1 && !k.parent.empty(); ++i)
      if (map.keypoints[i].source == k.parent) parent = static_cast<int>(i);
    keypoint_parent.push_back(parent);
  }
  std::vector<std::pair<int, int>> feet;
  for (const auto& [ankle, toe] : map.feet) {
    feet.emplace_back(MappedSourceJoint(clip, map, ankle), MappedSourceJoint(clip, map, toe));
  }
  std::vector<int> toe_joints, hip_joints;
  for (const auto& leg : map.legs) {
    toe_joints.push_back(MappedSourceJoint(clip, map, leg.source_toe));
    hip_joints.push_back(MappedSourceJoint(clip, map, leg.source_hip));
    RobotLink(robot, leg.toe_link, map);
    RobotLink(robot, leg.hip_link, map);
  }

  std::vector<int> targets_links;
  std::vector<int> mapped_joints;
  for (const auto& name : SourceJoints(map)) mapped_joints.push_back(MappedSourceJoint(clip, map, name));
  auto add_link = [&](const std::string& link) {
    int l = RobotLink(robot, link, map);
    if (std::find(targets_links.begin(), targets_links.end(), l) == targets_links.end()) targets_links.push_back(l);
  };
  for (const auto& k : map.keypoints) add_link(k.link);
  for (const auto& leg : map.legs) add_link(leg.toe_link), add_link(leg.hip_link);

  std::vector<std::vector<Eigen::Isometry3d>> poses(clip.num_frames);
  for (int f = 0; f < clip.num_frames; ++f) mocap::GlobalPose(clip, f, &poses[f]);

  Targets targets;
  targets.mapped_links = targets_links;
  // Floor: the 2nd percentile of the per-frame lowest floor joint (robust to a glitch frame).
  std::vector<double> lowest;
  for (const auto& pose : poses) {
    double z = INFINITY;
    for (int j : floor) z = std::min(z, pose[j].translation().z());
    lowest.push_back(z);
  }
  std::sort(lowest.begin(), lowest.end());
  targets.source_floor_m = lowest[lowest.size() / 50];

  if (map.scale > 0) {
    targets.scale = map.scale;
  } else {
    std::vector<int> chain = joints(map.scale_source);
    double source = 0.0;
    for (size_t i = 1; i < chain.size(); ++i) {
      source += (poses[0][chain[i]].translation() - poses[0][chain[i - 1]].translation()).norm();
    }
    robot::RobotData data(robot.model);
    robot::ForwardKinematics(robot.model, data, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(robot.model.nq()));
    double robot_length = 0.0;
    for (size_t i = 1; i < map.scale_robot.size(); ++i) {
      robot_length += (data.world_from_link[RobotLink(robot, map.scale_robot[i], map)].translation() -
                       data.world_from_link[RobotLink(robot, map.scale_robot[i - 1], map)].translation())
                          .norm();
    }
    if (!(source > 1e-6) || !(robot_length > 1e-6)) {
      throw core::FormatError("map '" + map.path + "': the scale chains have zero length (source " +
                              std::to_string(source) + " m, robot " + std::to_string(robot_length) + " m)");
    }
    targets.scale = robot_length / source;
  }

  const double s = targets.scale;
  auto target = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(s * p.x(), s * p.y(), s * (p.z() - targets.source_floor_m));
  };
  for (int f = 0; f < clip.num_frames; ++f) {
    const auto& pose = poses[f];
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    for (int j : root_position) position += pose[j].translation();
    position /= root_position.size();
    Eigen::Vector3d lateral = Eigen::Vector3d::Zero();
    for (const auto& [l, r] : left) lateral += pose[l].translation() - pose[r].translation();
    Eigen::Matrix3d rotation =
        up.first >= 0 ? Frame(lateral, pose[up.second].translation() - pose[up.first].translation(), true)
                      : Frame(lateral, pose[forward.second].translation() - pose[forward.first].translation(), false);
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.linear() = rotation;
    root.translation() = target(position) + rotation * map.root_offset;
    targets.root.push_back(root);
    std::vector<Eigen::Vector3d> keypoints;
    for (size_t k = 0; k < keypoint_joints.size(); ++k) {
      int parent = keypoint_parent[k];
      if (parent < 0) {
        keypoints.push_back(root * keypoint_in_root[k]);
        continue;
      }
      Eigen::Vector3d direction = pose[keypoint_joints[k]].translation() - pose[keypoint_joints[parent]].translation();
      double length = (keypoint_in_root[k] - keypoint_in_root[parent]).norm();
      keypoints.push_back(keypoints[parent] + length * direction.normalized());
    }
    targets.keypoints.push_back(keypoints);
    std::vector<Eigen::Vector3d> toes, hips;
    for (size_t l = 0; l < toe_joints.size(); ++l) {
      toes.push_back(target(pose[toe_joints[l]].translation()));
      hips.push_back(target(pose[hip_joints[l]].translation()));
    }
    targets.toes.push_back(toes);
    targets.hips.push_back(hips);

    double lowest_floor = INFINITY, lowest = INFINITY, highest = -INFINITY;
    for (int j : floor) lowest_floor = std::min(lowest_floor, pose[j].translation().z());
    for (int j : mapped_joints) {
      lowest = std::min(lowest, pose[j].translation().z());
      highest = std::max(highest, pose[j].translation().z());
    }
    targets.source_foot_height_m.push_back(s * (lowest_floor - targets.source_floor_m));
    targets.source_extent_m.push_back(s * (highest - lowest));
    targets.facing_agreement.push_back(FacingAgreement(pose, root, feet, left, up.first < 0));
  }
  return targets;
}

}  // namespace csi::motion
