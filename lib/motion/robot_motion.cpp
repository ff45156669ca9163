#include "motion/robot_motion.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace csi::motion {
namespace {

Eigen::Vector3d EndEffector(const robot::Robot& robot, const robot::RobotData& data, int ee) {
  const auto& config = robot.config.end_effectors[ee];
  return data.world_from_link[robot.model.FindLink(config.link)] * config.offset_in_link;
}

// Central differences (one-sided at the ends) of a per-frame vector quantity.
template <typename Get>
Eigen::VectorXd Derivative(int frames, double fps, int t, Get get) {
  int a = std::max(0, t - 1), b = std::min(frames - 1, t + 1);
  if (a == b) return Eigen::VectorXd::Zero(get(t).size());
  return (get(b) - get(a)) * fps / (b - a);
}

Eigen::Vector3d AngularVelocity(const RobotMotion& m, int t) {
  int a = std::max(0, t - 1), b = std::min(m.num_frames() - 1, t + 1);
  if (a == b) return Eigen::Vector3d::Zero();
  Eigen::AngleAxisd delta(m.world_from_root[b].linear() * m.world_from_root[a].linear().transpose());
  return delta.axis() * delta.angle() * m.fps / (b - a);
}

}  // namespace

RobotMotion MirrorMotion(const robot::Robot& robot, const RobotMotion& motion) {
  const Eigen::Matrix3d m = Eigen::Vector3d(1, -1, 1).asDiagonal();
  std::vector<int> source(robot.model.nq());
  std::vector<double> sign(robot.model.nq());
  for (int i = 0; i < robot.model.nq(); ++i) {
    const auto& joint = robot.config.joints[i];
    source[i] = robot.model.joints()[robot.model.FindJoint(joint.mirror)].q_idx;
    sign[i] = joint.mirror_sign;
  }
  RobotMotion out = motion;
  for (int t = 0; t < motion.num_frames(); ++t) {
    out.world_from_root[t].translation() = m * motion.world_from_root[t].translation();
    out.world_from_root[t].linear() = m * motion.world_from_root[t].linear() * m;  // a proper rotation again
    for (int i = 0; i < robot.model.nq(); ++i) out.q[t][i] = sign[i] * motion.q[t][source[i]];
  }
  return out;
}

RobotMotion MotionFromArtifact(const robot::Robot& robot, const formats::Artifact& artifact) {
  std::vector<std::string> names = artifact.meta().value("joint_names", std::vector<std::string>());
  if (names != robot.model.ActuatedJointNames()) {
    throw core::FormatError(artifact.source() + ": its joints (" + std::to_string(names.size()) +
                                ") are not those of robot '" + robot.config.name + "' (" +
                                std::to_string(robot.model.nq()) + ")",
                            "retarget the clip for this robot");
  }
  const auto pos = artifact.Get("root_pos").Values<double>();
  const auto quat = artifact.Get("root_quat").Values<double>();
  const auto q = artifact.Get("joint_pos").Values<double>();
  const int nq = robot.model.nq();
  RobotMotion motion;
  motion.fps = artifact.meta()["fps"].get<double>();
  for (size_t t = 0; t < pos.size() / 3; ++t) {
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.translation() = Eigen::Vector3d(pos[3 * t], pos[3 * t + 1], pos[3 * t + 2]);
    root.linear() = Eigen::Quaterniond(quat[4 * t + 3], quat[4 * t], quat[4 * t + 1], quat[4 * t + 2]).normalized().toRotationMatrix();
    motion.world_from_root.push_back(root);
    motion.q.push_back(Eigen::Map<const Eigen::VectorXd>(&q[t * nq], nq));
  }
  return motion;
}

RobotMotion ResampleMotion(const RobotMotion& motion, double fps) {
  RobotMotion out;
  out.fps = fps;
  if (motion.num_frames() == 0) return out;
  const double duration = (motion.num_frames() - 1) / motion.fps;
  const int frames = static_cast<int>(std::floor(duration * fps + 1e-9)) + 1;
  for (int f = 0; f < frames; ++f) {
    double source = f * motion.fps / fps;
    int a = std::min(static_cast<int>(std::floor(source)), motion.num_frames() - 1);
    int b = std::min(a + 1, motion.num_frames() - 1);
    double w = source - a;
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.translation() = (1 - w) * motion.world_from_root[a].translation() + w * motion.world_from_root[b].translation();
    root.linear() = Eigen::Quaterniond(motion.world_from_root[a].linear())
                        .slerp(w, Eigen::Quaterniond(motion.world_from_root[b].linear()))
                        .toRotationMatrix();
    out.world_from_root.push_back(root);
    out.q.push_back((1 - w) * motion.q[a] + w * motion.q[b]);
  }
  return out;
}

std::vector<SolePoint> FootSolePoints(const robot::Robot& robot) {
  const robot::RobotModel& model = robot.model;
  robot::RobotData data(model);
  robot::ForwardKinematics(model, data, Eigen::Isometry3d::Identity(), robot.DefaultPose());
  std::vector<SolePoint> soles;
  for (size_t f = 0; f < robot.config.feet.size(); ++f) {
    int ee = robot.EndEffectorIndex(robot.config.feet[f]);
    int link = model.FindLink(robot.config.end_effectors[ee].link);
    std::vector<SolePoint> candidates;
    for (const robot::Geometry& g : model.links()[link].collisions) {
      auto add = [&](const Eigen::Vector3d& p, double radius) {
        candidates.push_back({link, g.link_from_geometry * p, radius, static_cast<int>(f)});
      };
      switch (g.shape) {
        case robot::Geometry::Shape::kBox:
          for (int i = 0; i < 8; ++i)
            add(Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * g.size.x(), (i & 2 ? 0.5 : -0.5) * g.size.y(),
                                (i & 4 ? 0.5 : -0.5) * g.size.z()), 0.0);
          break;
        case robot::Geometry::Shape::kSphere: add(Eigen::Vector3d::Zero(), g.size.x()); break;
        case robot::Geometry::Shape::kCapsule:
          add(Eigen::Vector3d(0, 0, -0.5 * g.size.y()), g.size.x());
          add(Eigen::Vector3d(0, 0, 0.5 * g.size.y()), g.size.x());
          break;
        case robot::Geometry::Shape::kCylinder:
          for (int k = 0; k < 8; ++k) {
            double a = 2 * M_PI * k / 8;
            for (double z : {-0.5, 0.5})
              add(Eigen::Vector3d(g.size.x() * std::cos(a), g.size.x() * std::sin(a), z * g.size.y()), 0.0);
          }
          break;
        case robot::Geometry::Shape::kMesh:
          if (g.mesh)
            for (const auto& v : g.mesh->vertices) add(v.cast<double>(), 0.0);
          break;
      }
    }
    if (candidates.empty()) {
      throw core::FormatError("foot link '" + model.links()[link].name + "' has no collision geometry",
                              "retargeting keeps the feet above the ground through their geometry");
    }
    double lowest = INFINITY;
    for (const auto& c : candidates) lowest = std::min(lowest, (data.world_from_link[link] * c.point_in_link).z() - c.radius);
    for (const auto& c : candidates) {
      if ((data.world_from_link[link] * c.point_in_link).z() - c.radius < lowest + 0.01) soles.push_back(c);
    }
  }
  return soles;
}

std::vector<std::vector<double>> SoleHeights(const robot::Robot& robot, const RobotMotion& motion,
                                             const std::vector<SolePoint>& soles) {
  robot::RobotData data(robot.model);
  std::vector<std::vector<double>> heights(motion.num_frames(), std::vector<double>(robot.config.feet.size(), INFINITY));
  for (int t = 0; t < motion.num_frames(); ++t) {
    robot::ForwardKinematics(robot.model, data, motion.world_from_root[t], motion.q[t]);
    for (const SolePoint& s : soles) {
      double z = (data.world_from_link[s.link] * s.point_in_link).z() - s.radius;
      heights[t][s.foot] = std::min(heights[t][s.foot], z);
    }
  }
  return heights;
}

std::vector<std::vector<bool>> FootContacts(const robot::Robot& robot, const RobotMotion& motion,
                                            const std::vector<SolePoint>& soles, double height_m, double speed_m_s) {
  auto heights = SoleHeights(robot, motion, soles);
  const int frames = motion.num_frames();
  const size_t feet = robot.config.feet.size();
  std::vector<std::vector<Eigen::Vector3d>> positions(frames, std::vector<Eigen::Vector3d>(feet));
  robot::RobotData data(robot.model);
  for (int t = 0; t < frames; ++t) {
    robot::ForwardKinematics(robot.model, data, motion.world_from_root[t], motion.q[t]);
    for (size_t f = 0; f < feet; ++f) positions[t][f] = EndEffector(robot, data, robot.EndEffectorIndex(robot.config.feet[f]));
  }
  std::vector<std::vector<bool>> contacts(frames, std::vector<bool>(feet, false));
  for (int t = 0; t < frames; ++t) {
    for (size_t f = 0; f < feet; ++f) {
      Eigen::VectorXd v = Derivative(frames, motion.fps, t, [&](int k) { return Eigen::VectorXd(positions[k][f]); });
      contacts[t][f] = heights[t][f] < height_m && v.head<2>().norm() < speed_m_s;
    }
  }
  return contacts;
}

void LiftAboveGround(const robot::Robot& robot, const std::vector<SolePoint>& soles, RobotMotion* motion) {
  auto heights = SoleHeights(robot, *motion, soles);
  for (int t = 0; t < motion->num_frames(); ++t) {
    double lowest = *std::min_element(heights[t].begin(), heights[t].end());
    if (lowest < 0) motion->world_from_root[t].translation().z() -= lowest;
  }
}

nlohmann::json Quality::ToJson() const {
  return {{"keypoint_error_mean_m", keypoint_error_mean_m},
          {"keypoint_error_max_m", keypoint_error_max_m},
          {"joint_limit_violations", joint_limit_violations},
          {"foot_penetration_max_m", foot_penetration_max_m},
          {"foot_sliding_mean_m_s", foot_sliding_mean_m_s},
          {"jerk_mean_rad_s3", jerk_mean_rad_s3},
          {"contact_fraction", contact_fraction}};
}

void MeasureQuality(const robot::Robot& robot, const RobotMotion& motion, const std::vector<SolePoint>& soles,
                    Quality* quality) {
  const int frames = motion.num_frames();
  const int nq = robot.model.nq();
  quality->joint_limit_violations = 0;
  for (int t = 0; t < frames; ++t) {
    for (int i = 0; i < nq; ++i) {
      const auto& limits = robot.model.actuated_joint(i).limits;
      if (limits.has_position_limits && (motion.q[t][i] < limits.lower - 1e-9 || motion.q[t][i] > limits.upper + 1e-9)) {
        ++quality->joint_limit_violations;
      }
    }
  }
  auto heights = SoleHeights(robot, motion, soles);
  quality->foot_penetration_max_m = 0.0;
  for (const auto& frame : heights)
    for (double h : frame) quality->foot_penetration_max_m = std::max(quality->foot_penetration_max_m, -h);
  auto contacts = FootContacts(robot, motion, soles);
  robot::RobotData data(robot.model);
  std::vector<std::vector<Eigen::Vector3d>> feet(frames);
  for (int t = 0; t < frames; ++t) {
    robot::ForwardKinematics(robot.model, data, motion.world_from_root[t], motion.q[t]);
    for (const auto& foot : robot.config.feet) feet[t].push_back(EndEffector(robot, data, robot.EndEffectorIndex(foot)));
  }
  double sliding = 0.0;
  int in_contact = 0;
  for (int t = 0; t + 1 < frames; ++t) {
    for (size_t f = 0; f < feet[t].size(); ++f) {
      if (contacts[t][f] && contacts[t + 1][f]) {
        sliding += (feet[t + 1][f] - feet[t][f]).head<2>().norm() * motion.fps;
        ++in_contact;
      }
    }
  }
  quality->foot_sliding_mean_m_s = in_contact ? sliding / in_contact : 0.0;
  int contact_count = 0;
  for (const auto& frame : contacts)
    for (bool c : frame) contact_count += c;
  quality->contact_fraction = frames && !robot.config.feet.empty() ? double(contact_count) / (frames * robot.config.feet.size()) : 0.0;
  double jerk = 0.0;
  int jerk_terms = 0;
  for (int t = 0; t + 3 < frames; ++t) {
    Eigen::VectorXd third = motion.q[t + 3] - 3 * motion.q[t + 2] + 3 * motion.q[t + 1] - motion.q[t];
    jerk += third.cwiseAbs().sum() * std::pow(motion.fps, 3);
    jerk_terms += nq;
  }
  quality->jerk_mean_rad_s3 = jerk_terms ? jerk / jerk_terms : 0.0;
}

void WriteRobotMeta(const robot::Robot& robot, nlohmann::json* meta) {
  (*meta)["robot"] = robot.config.name;
  (*meta)["joint_names"] = robot.model.ActuatedJointNames();
  std::vector<std::string> ee_names;
  for (const auto& ee : robot.config.end_effectors) ee_names.push_back(ee.name);
  (*meta)["ee_names"] = ee_names;
  (*meta)["foot_names"] = robot.config.feet;
}

formats::Artifact MotionArtifact(const robot::Robot& robot, const RobotMotion& motion, const Quality& quality) {
  const int frames = motion.num_frames();
  const int nq = robot.model.nq();
  const int ne = static_cast<int>(robot.config.end_effectors.size());
  const int nf = static_cast<int>(robot.config.feet.size());
  std::vector<double> root_pos, root_quat, joint_pos, joint_vel, lin_vel, ang_vel, ee_pos;
  std::vector<bool> contact;
  robot::RobotData data(robot.model);
  auto contacts = FootContacts(robot, motion, FootSolePoints(robot));
  for (int t = 0; t < frames; ++t) {
    const Eigen::Isometry3d& root = motion.world_from_root[t];
    for (int k = 0; k < 3; ++k) root_pos.push_back(root.translation()[k]);
    Eigen::Quaterniond quat(root.linear());
    for (double c : {quat.x(), quat.y(), quat.z(), quat.w()}) root_quat.push_back(c);
    for (int i = 0; i < nq; ++i) joint_pos.push_back(motion.q[t][i]);
    Eigen::VectorXd qd = Derivative(frames, motion.fps, t, [&](int k) { return motion.q[k]; });
    for (int i = 0; i < nq; ++i) joint_vel.push_back(qd[i]);
    Eigen::VectorXd v = Derivative(frames, motion.fps, t,
                                   [&](int k) { return Eigen::VectorXd(motion.world_from_root[k].translation()); });
    Eigen::Vector3d w = AngularVelocity(motion, t);
    for (int k = 0; k < 3; ++k) {
      lin_vel.push_back(v[k]);
      ang_vel.push_back(w[k]);
    }
    robot::ForwardKinematics(robot.model, data, root, motion.q[t]);
    for (int e = 0; e < ne; ++e) {
      Eigen::Vector3d p = EndEffector(robot, data, e);
      for (int k = 0; k < 3; ++k) ee_pos.push_back(p[k]);
    }
    for (int f = 0; f < nf; ++f) contact.push_back(contacts[t][f]);
  }
  formats::Artifact artifact("motion");
  nlohmann::json& meta = artifact.meta();
  meta["fps"] = motion.fps;
  WriteRobotMeta(robot, &meta);
  meta["quality"] = quality.ToJson();
  artifact.Set("root_pos", formats::Array::From<double>({frames, 3}, root_pos));
  artifact.Set("root_quat", formats::Array::From<double>({frames, 4}, root_quat));
  artifact.Set("joint_pos", formats::Array::From<double>({frames, nq}, joint_pos));
  artifact.Set("joint_vel", formats::Array::From<double>({frames, nq}, joint_vel));
  artifact.Set("root_lin_vel", formats::Array::From<double>({frames, 3}, lin_vel));
  artifact.Set("root_ang_vel", formats::Array::From<double>({frames, 3}, ang_vel));
  artifact.Set("ee_pos", formats::Array::From<double>({frames, ne, 3}, ee_pos));
  artifact.Set("foot_contact", formats::Array::From<bool>({frames, nf}, contact));
  return artifact;
}

}  // namespace csi::motion
