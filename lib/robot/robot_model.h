// An immutable kinematic tree with inertias and geometry, loaded from URDF (see urdf_loader.h).
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace csi::robot {

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };
const char* JointTypeName(JointType type);

// A triangle mesh in its file's units times the URDF scale, in the geometry frame.
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

struct Geometry {
  enum class Shape { kBox, kCylinder, kSphere, kCapsule, kMesh };
  Shape shape = Shape::kBox;
  // box: full extents x, y, z; cylinder and capsule: (radius, length of the straight part, 0)
  // along the geometry's Z axis; sphere: (radius, 0, 0); mesh: scale.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::string mesh_path;               // resolved file path (meshes only)
  std::shared_ptr<const Mesh> mesh;    // null when meshes were not loaded
  Eigen::Isometry3d link_from_geometry = Eigen::Isometry3d::Identity();
};
const char* ShapeName(Geometry::Shape shape);

struct Inertial {
  double mass = 0.0;                                       // kg
  Eigen::Vector3d com_in_link = Eigen::Vector3d::Zero();   // m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       // kg m^2 about the COM, link axes
};

struct Link {
  std::string name;
  int parent_joint = -1;  // index into joints(); -1 for the root link
  Inertial inertial;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
};

struct JointLimits {
  bool has_position_limits = false;  // false for continuous joints
  double lower = 0.0, upper = 0.0;   // rad or m
  double effort = 0.0;               // N m or N (0: unspecified)
  double velocity = 0.0;             // rad/s or m/s (0: unspecified)
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d parent_from_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, joint frame
  JointLimits limits;
  int q_idx = -1;  // index into q for actuated joints, -1 for fixed (and locked) joints
};

class RobotModel {
 public:
  // Links must be ordered parents-first with link 0 the root; joints index into links.
  // `actuated` lists joint indices in q order. Checked; throws FormatError on a broken tree.
  RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints, bool floating_base);

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  bool floating_base() const { return floating_base_; }
  // Actuated degrees of freedom (size of q) and velocity dimension (6 more with a floating base).
  int nq() const { return static_cast<int>(actuated_.size()); }
  int nv() const { return nq() + (floating_base_ ? 6 : 0); }
  // The joint driven by q[q_idx].
  const Joint& actuated_joint(int q_idx) const { return joints_[actuated_[q_idx]]; }
  std::vector<std::string> ActuatedJointNames() const;

  // -1 when absent.
  int FindLink(const std::string& name) const;
  int FindJoint(const std::string& name) const;
  double TotalMass() const;

 private:
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> actuated_;
  bool floating_base_;
};

}  // namespace csi::robot
