// Rotation helpers shared across modules (URDF rpy, quaternion layout of artifacts).
#pragma once

#include <Eigen/Geometry>

namespace csi::math {

// URDF convention: fixed-axis roll about X, then pitch about Y, then yaw about Z,
// i.e. R = Rz(yaw) * Ry(pitch) * Rx(roll).
inline Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Skew-symmetric matrix [v]x with [v]x w = v x w.
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace csi::math
