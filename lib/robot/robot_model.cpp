#include "robot/robot_model.h"

#include <algorithm>

#include "core/error.h"

namespace csi::robot {

const char* JointTypeName(JointType type) {
  switch (type) {
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kFixed: return "fixed";
  }
  return "?";
}

const char* ShapeName(Geometry::Shape shape) {
  switch (shape) {
    case Geometry::Shape::kBox: return "box";
    case Geometry::Shape::kCylinder: return "cylinder";
    case Geometry::Shape::kSphere: return "sphere";
    case Geometry::Shape::kCapsule: return "capsule";
    case Geometry::Shape::kMesh: return "mesh";
  }
  return "?";
}

RobotModel::RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints, bool floating_base)
    : name_(std::move(name)), links_(std::move(links)), joints_(std::move(joints)), floating_base_(floating_base) {
  if (links_.empty()) throw core::FormatError("robot '" + name_ + "' has no links");
  for (size_t j = 0; j < joints_.size(); ++j) {
    const Joint& joint = joints_[j];
    if (joint.parent_link < 0 || joint.child_link <= joint.parent_link ||
        joint.child_link >= static_cast<int>(links_.size()) || links_[joint.child_link].parent_joint != static_cast<int>(j)) {
      throw core::FormatError("robot '" + name_ + "': joint '" + joint.name + "' breaks the parents-first link order");
    }
    if (joint.q_idx >= 0) actuated_.push_back(static_cast<int>(j));
  }
  std::sort(actuated_.begin(), actuated_.end(), [&](int a, int b) { return joints_[a].q_idx < joints_[b].q_idx; });
  for (size_t k = 0; k < actuated_.size(); ++k) {
    if (joints_[actuated_[k]].q_idx != static_cast<int>(k)) {
      throw core::FormatError("robot '" + name_ + "': actuated joint indices are not 0..nq-1");
    }
  }
}

std::vector<std::string> RobotModel::ActuatedJointNames() const {
  std::vector<std::string> names;
  for (int j : actuated_) names.push_back(joints_[j].name);
  return names;
}

int RobotModel::FindLink(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::FindJoint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

double RobotModel::TotalMass() const {
  double mass = 0.0;
  for (const Link& link : links_) mass += link.inertial.mass;
  return mass;
}

}  // namespace csi::robot
