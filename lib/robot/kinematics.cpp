#include "robot/kinematics.h"

#include <cmath>

#include "core/error.h"

namespace csi::robot {
namespace {

Eigen::Isometry3d JointMotion(const Joint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous: motion.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix(); break;
    case JointType::kPrismatic: motion.translation() = q * joint.axis; break;
    case JointType::kFixed: break;
  }
  return motion;
}

// Points whose hull, grown by `radius`, contains the geometry (geometry frame). Spheres and
// capsules are their centre points grown by the radius, so their bounds are exact.
std::vector<Eigen::Vector3d> HullPoints(const Geometry& g, double* radius) {
  std::vector<Eigen::Vector3d> points;
  *radius = 0.0;
  auto circle = [&](double r, double z) {
    for (int k = 0; k < 32; ++k) {
      double a = 2 * M_PI * k / 32;
      double outer = r / std::cos(M_PI / 32);  // circumscribed polygon contains the circle
      points.emplace_back(outer * std::cos(a), outer * std::sin(a), z);
    }
  };
  switch (g.shape) {
    case Geometry::Shape::kBox:
      for (int i = 0; i < 8; ++i)
        points.emplace_back((i & 1 ? 0.5 : -0.5) * g.size.x(), (i & 2 ? 0.5 : -0.5) * g.size.y(),
                            (i & 4 ? 0.5 : -0.5) * g.size.z());
      break;
    case Geometry::Shape::kCylinder:
      circle(g.size.x(), -0.5 * g.size.y());
      circle(g.size.x(), 0.5 * g.size.y());
      break;
    case Geometry::Shape::kCapsule:
      *radius = g.size.x();
      points.emplace_back(0, 0, -0.5 * g.size.y());
      points.emplace_back(0, 0, 0.5 * g.size.y());
      break;
    case Geometry::Shape::kSphere:
      *radius = g.size.x();
      points.emplace_back(0, 0, 0);
      break;
    case Geometry::Shape::kMesh:
      if (g.mesh)
        for (const auto& v : g.mesh->vertices) points.push_back(v.cast<double>());
      break;
  }
  return points;
}

}  // namespace

RobotData::RobotData(const RobotModel& model)
    : world_from_link(model.links().size(), Eigen::Isometry3d::Identity()),
      world_from_joint(model.joints().size(), Eigen::Isometry3d::Identity()) {}

void ForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::Isometry3d& world_from_root,
                       const Eigen::VectorXd& q) {
  if (q.size() != model.nq()) {
    throw core::FailureError("q has " + std::to_string(q.size()) + " entries, robot '" + model.name() + "' has nq " +
                             std::to_string(model.nq()));
  }
  data.world_from_root = world_from_root;
  data.world_from_link[0] = world_from_root;
  const auto& joints = model.joints();
  for (size_t j = 0; j < joints.size(); ++j) {
    const Joint& joint = joints[j];
    data.world_from_joint[j] = data.world_from_link[joint.parent_link] * joint.parent_from_joint;
    double value = joint.q_idx >= 0 ? q[joint.q_idx] : 0.0;
    data.world_from_link[joint.child_link] = data.world_from_joint[j] * JointMotion(joint, value);
  }
}

Eigen::MatrixXd FrameJacobian(const RobotModel& model, const RobotData& data, int link_idx,
                              const Eigen::Vector3d& point_in_link) {
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(6, model.nv());
  const Eigen::Vector3d point = data.world_from_link[link_idx] * point_in_link;
  int offset = 0;
  if (model.floating_base()) {
    jacobian.block<3, 3>(0, 0).setIdentity();
    Eigen::Vector3d r = point - data.world_from_root.translation();
    // v_point = v_root + w_root x r  =>  d v_point / d w_root = -[r]x
    jacobian.block<3, 3>(0, 3) << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
    jacobian.block<3, 3>(3, 3).setIdentity();
    offset = 6;
  }
  for (int link = link_idx; model.links()[link].parent_joint >= 0;) {
    int j = model.links()[link].parent_joint;
    const Joint& joint = model.joints()[j];
    if (joint.q_idx >= 0) {
      const Eigen::Isometry3d& frame = data.world_from_joint[j];
      Eigen::Vector3d axis = frame.linear() * joint.axis;
      int col = offset + joint.q_idx;
      if (joint.type == JointType::kPrismatic) {
        jacobian.block<3, 1>(0, col) = axis;
      } else {
        jacobian.block<3, 1>(0, col) = axis.cross(point - frame.translation());
        jacobian.block<3, 1>(3, col) = axis;
      }
    }
    link = joint.parent_link;
  }
  return jacobian;
}

bool GeometryBounds(const RobotModel& model, const RobotData& data, Eigen::Vector3d* lower, Eigen::Vector3d* upper) {
  bool any = false;
  lower->setConstant(INFINITY);
  upper->setConstant(-INFINITY);
  for (size_t l = 0; l < model.links().size(); ++l) {
    const Link& link = model.links()[l];
    const auto& geometries = link.visuals.empty() ? link.collisions : link.visuals;
    for (const Geometry& g : geometries) {
      Eigen::Isometry3d world_from_geometry = data.world_from_link[l] * g.link_from_geometry;
      double radius;
      for (const Eigen::Vector3d& p : HullPoints(g, &radius)) {
        Eigen::Vector3d w = world_from_geometry * p;
        *lower = lower->cwiseMin(w - Eigen::Vector3d::Constant(radius));
        *upper = upper->cwiseMax(w + Eigen::Vector3d::Constant(radius));
        any = true;
      }
    }
  }
  return any;
}

}  // namespace csi::robot
