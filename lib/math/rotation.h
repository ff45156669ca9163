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

// The 6-D tangent-normal encoding of a rotation (AMP's): its first and third columns, x then z,
// each as 3 floats. Continuous, unlike a quaternion's sign or Euler angles' wrap, so networks
// see nearby rotations as nearby inputs.
inline void EncodeTangentNormal(const Eigen::Matrix3d& r, float* out) {
  int k = 0;
  for (int c : {0, 2})
    for (int i = 0; i < 3; ++i) out[k++] = static_cast<float>(r(i, c));
}

// Back from 6 floats that need not be orthonormal (a policy's or a network's output): x
// normalised, z made orthogonal to x and normalised (Gram-Schmidt), y = z x x.
inline Eigen::Matrix3d DecodeTangentNormal(const float* v) {
  const Eigen::Vector3d a(v[0], v[1], v[2]), b(v[3], v[4], v[5]);
  const Eigen::Vector3d x = a.normalized();
  const Eigen::Vector3d z = (b - b.dot(x) * x).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

}  // namespace csi::math
