// A retargeted motion: root pose and joint positions per frame, its derived quantities
// (velocities, end-effectors, contacts), quality figures and the `motion` artifact.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <vector>

#include "formats/artifact.h"
#include "robot/kinematics.h"
#include "robot/robot_config.h"

namespace csi::motion {

struct RobotMotion {
  double fps = 0.0;
  std::vector<Eigen::Isometry3d> world_from_root;  // per frame
  std::vector<Eigen::VectorXd> q;                  // per frame, size nq
  int num_frames() const { return static_cast<int>(q.size()); }
};

// The left/right mirror image under the robot's mirror map: the world is reflected across its
// x-z plane (y -> -y), each joint takes its mirror joint's value times the mirror sign.
RobotMotion MirrorMotion(const robot::Robot& robot, const RobotMotion& motion);

// The root poses and joint positions of a `motion` artifact (derived fields are recomputed by
// MotionArtifact). FormatError when its joints are not the robot's.
RobotMotion MotionFromArtifact(const robot::Robot& robot, const formats::Artifact& artifact);

// Resamples to `fps`: joints and root position linearly, root rotation by slerp.
RobotMotion ResampleMotion(const RobotMotion& motion, double fps);

// A point on a foot that must stay above the ground: the point's height minus `radius`.
struct SolePoint {
  int link = -1;
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();
  double radius = 0.0;
  int foot = 0;  // index into robot.config.feet
};

// The bottom of every foot's collision geometry (box corners, sphere and capsule centres with
// their radii), found in the default pose. Throws FormatError when a foot has no geometry.
std::vector<SolePoint> FootSolePoints(const robot::Robot& robot);

// Per frame and foot: the lowest sole height above z = 0 (m).
std::vector<std::vector<double>> SoleHeights(const robot::Robot& robot, const RobotMotion& motion,
                                             const std::vector<SolePoint>& soles);

// Raises the root of every frame whose lowest sole point is below z = 0 by that depth, so no
// frame penetrates the ground (the last step of both retargeting methods).
void LiftAboveGround(const robot::Robot& robot, const std::vector<SolePoint>& soles, RobotMotion* motion);

struct Quality {
  double keypoint_error_mean_m = 0.0;
  double keypoint_error_max_m = 0.0;
  int joint_limit_violations = 0;     // (frame, joint) pairs outside the limits in the output
  double foot_penetration_max_m = 0.0;
  double foot_sliding_mean_m_s = 0.0; // horizontal foot speed while in contact
  double jerk_mean_rad_s3 = 0.0;      // mean |third derivative| of the joint positions
  double contact_fraction = 0.0;      // frames x feet in contact / all
  nlohmann::json ToJson() const;
};

// Contact: the foot's lowest sole point within `height_m` of the ground and its end-effector
// moving slower than `speed_m_s` horizontally. [frame][foot].
std::vector<std::vector<bool>> FootContacts(const robot::Robot& robot, const RobotMotion& motion,
                                            const std::vector<SolePoint>& soles, double height_m = 0.02,
                                            double speed_m_s = 0.4);

// Fills every quality figure except the keypoint errors (method-specific).
void MeasureQuality(const robot::Robot& robot, const RobotMotion& motion, const std::vector<SolePoint>& soles,
                    Quality* quality);

// The motion artifact (format `motion`): states, central-difference velocities, end-effector
// positions and contacts; meta gets robot, joint/ee/foot names, fps and the quality report.
// The robot fields every robot-motion artifact's meta.json carries (motion and dataset
// schemas): robot, joint_names, ee_names, foot_names.
void WriteRobotMeta(const robot::Robot& robot, nlohmann::json* meta);

formats::Artifact MotionArtifact(const robot::Robot& robot, const RobotMotion& motion, const Quality& quality);

}  // namespace csi::motion
