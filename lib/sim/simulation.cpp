#include "sim/simulation.h"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/error.h"
#include "core/log.h"
#include "sim/pd_law.h"

namespace csi::sim {
namespace {

btVector3 Bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d Eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion Bt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
Eigen::Quaterniond Eig(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }
btTransform Bt(const Eigen::Isometry3d& t) { return btTransform(Bt(Eigen::Quaterniond(t.linear())), Bt(t.translation())); }

// A rigid body of the simulation: one or more model links joined by fixed joints.
struct Body {
  int link = 0;               // the model link that carries the body's frame
  int parent_body = -1;
  int joint = -1;             // the model joint to the parent body (movable), -1 for the root
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();        // body frame (= its link's frame)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    // about the COM, body axes
  Eigen::Isometry3d link_from_com = Eigen::Isometry3d::Identity();  // principal COM frame
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();
  std::vector<std::pair<Eigen::Isometry3d, const robot::Geometry*>> shapes;  // in the body frame
};

btCollisionShape* MakeShape(const robot::Geometry& g, std::vector<std::unique_ptr<btCollisionShape>>* owned) {
  btCollisionShape* shape = nullptr;
  switch (g.shape) {
    case robot::Geometry::Shape::kBox: shape = new btBoxShape(Bt(Eigen::Vector3d(0.5 * g.size))); break;
    case robot::Geometry::Shape::kCylinder:
      shape = new btCylinderShapeZ(btVector3(g.size.x(), g.size.x(), 0.5 * g.size.y()));
      break;
    case robot::Geometry::Shape::kSphere: shape = new btSphereShape(g.size.x()); break;
    case robot::Geometry::Shape::kCapsule: shape = new btCapsuleShapeZ(g.size.x(), g.size.y()); break;
    case robot::Geometry::Shape::kMesh: {
      if (!g.mesh) return nullptr;
      auto* hull = new btConvexHullShape();
      for (const auto& v : g.mesh->vertices) hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
      hull->recalcLocalAabb();
      hull->optimizeConvexHull();
      shape = hull;
      break;
    }
  }
  shape->setMargin(0.001);
  owned->emplace_back(shape);
  return shape;
}

// Bullet's default pools hold 4096 contact manifolds and 4096 collision algorithms per world,
// about 5 MB written at construction: 20 GB for the paper's 4096 environments (measured: maxrss
// 5.5 GB at 1024 H1 environments, and most of csi-train's page faults). One robot on a plane
// has a few dozen overlapping pairs; past the pool Bullet falls back to the heap.
btDefaultCollisionConstructionInfo SmallPools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 128;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 128;
  return info;
}

}  // namespace

struct Simulation::Impl {
  btDefaultCollisionConfiguration collision_config{SmallPools()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::unique_ptr<btCollisionShape> ground_shape;
  std::unique_ptr<btRigidBody> ground;
  std::vector<Body> bodies;
  std::vector<int> body_of_link;  // model link -> body
  std::vector<int> bt_link_of_q;  // q index -> Bullet link index
  PdLaw pd;
  // The URDF's masses and inertias, root first (SetMassProperties scales these), and the root's
  // centre-of-mass offset in the root frame.
  std::vector<double> nominal_mass;
  std::vector<btVector3> nominal_inertia;
  btVector3 root_com_offset{0, 0, 0};
};

Simulation::Simulation(const robot::Robot& robot, const SimOptions& options)
    : robot_(robot), options_(options), impl_(std::make_unique<Impl>()) {
  const robot::RobotModel& model = robot.model;
  Impl& s = *impl_;
  s.world = std::make_unique<btMultiBodyDynamicsWorld>(&s.dispatcher, &s.broadphase, &s.solver, &s.collision_config);
  s.world->setGravity(btVector3(0, 0, -9.81));

  // Bodies: every link joined to its parent by a fixed joint merges into the parent's body.
  s.body_of_link.assign(model.links().size(), -1);
  std::vector<Eigen::Isometry3d> body_from_link(model.links().size(), Eigen::Isometry3d::Identity());
  for (size_t l = 0; l < model.links().size(); ++l) {
    const robot::Link& link = model.links()[l];
    if (link.parent_joint < 0 || model.joints()[link.parent_joint].type != robot::JointType::kFixed) {
      Body b;
      b.link = static_cast<int>(l);
      b.joint = link.parent_joint;
      if (link.parent_joint >= 0) b.parent_body = s.body_of_link[model.joints()[link.parent_joint].parent_link];
      s.body_of_link[l] = static_cast<int>(s.bodies.size());
      s.bodies.push_back(b);
    } else {
      const robot::Joint& j = model.joints()[link.parent_joint];
      s.body_of_link[l] = s.body_of_link[j.parent_link];
      body_from_link[l] = body_from_link[j.parent_link] * j.parent_from_joint;
    }
  }
  for (size_t l = 0; l < model.links().size(); ++l) {
    Body& b = s.bodies[s.body_of_link[l]];
    const robot::Link& link = model.links()[l];
    for (const auto& g : link.collisions) b.shapes.emplace_back(body_from_link[l] * g.link_from_geometry, &g);
  }
  for (Body& b : s.bodies) {  // mass, COM, inertia of the merged links (parallel-axis theorem)
    for (size_t l = 0; l < model.links().size(); ++l) {
      if (&s.bodies[s.body_of_link[l]] != &b) continue;
      const robot::Inertial& in = model.links()[l].inertial;
      b.mass += in.mass;
      b.com += in.mass * (body_from_link[l] * in.com_in_link);
    }
    if (b.mass <= 0) {
      core::LogWarning("link '", model.links()[b.link].name, "' has no mass; simulating it with 1 g");
      b.mass = 1e-3;
      b.com.setZero();
      b.inertia = Eigen::Matrix3d::Identity() * 1e-7;
    } else {
      b.com /= b.mass;
      for (size_t l = 0; l < model.links().size(); ++l) {
        if (&s.bodies[s.body_of_link[l]] != &b) continue;
        const robot::Inertial& in = model.links()[l].inertial;
        Eigen::Matrix3d r = body_from_link[l].linear();
        Eigen::Vector3d d = body_from_link[l] * in.com_in_link - b.com;
        b.inertia += r * in.inertia * r.transpose() + in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
    }
    if (b.joint >= 0 && model.joints()[b.joint].q_idx >= 0) {
      // Rotor inertia about the joint axis, as real geared motors add it.
      const Eigen::Vector3d& axis = model.joints()[b.joint].axis;
      b.inertia += options.armature * axis * axis.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(b.inertia);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) *= -1;
    b.principal = eig.eigenvalues().cwiseMax(1e-8);
    b.link_from_com = Eigen::Isometry3d::Identity();
    b.link_from_com.linear() = axes;
    b.link_from_com.translation() = b.com;
  }

  const Body& root = s.bodies[0];
  s.body = std::make_unique<btMultiBody>(static_cast<int>(s.bodies.size()) - 1, root.mass, Bt(root.principal),
                                         !robot.config.floating_base, false);
  s.bt_link_of_q.assign(model.nq(), -1);
  for (size_t i = 1; i < s.bodies.size(); ++i) {
    const Body& b = s.bodies[i];
    const Body& parent = s.bodies[b.parent_body];
    const robot::Joint& joint = model.joints()[b.joint];
    // The joint frame in the parent body's frame at q = 0 (fixed links in between included).
    Eigen::Isometry3d parent_link_from_joint = body_from_link[joint.parent_link] * joint.parent_from_joint;
    Eigen::Isometry3d parent_com_from_joint = parent.link_from_com.inverse() * parent_link_from_joint;
    Eigen::Isometry3d com_from_joint = b.link_from_com.inverse();  // the body's link frame is the joint frame
    Eigen::Quaterniond rot_parent_to_this(com_from_joint.linear() * parent_com_from_joint.linear().transpose());
    btVector3 pivot_in_parent = Bt(Eigen::Vector3d(parent_com_from_joint.translation()));
    btVector3 pivot_to_com = Bt(Eigen::Vector3d(-com_from_joint.translation()));
    btVector3 axis = Bt(Eigen::Vector3d(com_from_joint.linear() * joint.axis));
    int link = static_cast<int>(i) - 1, parent_link = b.parent_body - 1;
    switch (joint.type) {
      case robot::JointType::kRevolute:
      case robot::JointType::kContinuous:
        s.body->setupRevolute(link, b.mass, Bt(b.principal), parent_link, Bt(rot_parent_to_this), axis, pivot_in_parent,
                              pivot_to_com, !options.self_collision);
        break;
      case robot::JointType::kPrismatic:
        s.body->setupPrismatic(link, b.mass, Bt(b.principal), parent_link, Bt(rot_parent_to_this), axis, pivot_in_parent,
                               pivot_to_com, !options.self_collision);
        break;
      case robot::JointType::kFixed: break;  // merged above
    }
    if (joint.q_idx >= 0) s.bt_link_of_q[joint.q_idx] = link;
  }
  s.body->finalizeMultiDof();
  s.body->setHasSelfCollision(options.self_collision);
  s.body->setLinearDamping(0.0);
  s.body->setAngularDamping(0.0);
  s.body->setMaxCoordinateVelocity(10 * options.max_joint_speed);  // our own check catches blow-ups
  s.body->setMaxAppliedImpulse(1e6);
  s.world->addMultiBody(s.body.get());

  for (size_t i = 0; i < s.bodies.size(); ++i) {
    const Body& b = s.bodies[i];
    if (b.shapes.empty()) continue;
    auto* compound = new btCompoundShape();
    s.shapes.emplace_back(compound);
    for (const auto& [body_from_geometry, geometry] : b.shapes) {
      btCollisionShape* child = MakeShape(*geometry, &s.shapes);
      if (child) compound->addChildShape(Bt(Eigen::Isometry3d(b.link_from_com.inverse() * body_from_geometry)), child);
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(s.body.get(), static_cast<int>(i) - 1);
    collider->setCollisionShape(compound);
    collider->setFriction(options.friction);
    int group = 2, mask = options.self_collision ? -1 : 1;  // robot vs ground only unless self-collision
    s.world->addCollisionObject(collider.get(), group, mask);
    if (i == 0) s.body->setBaseCollider(collider.get()); else s.body->getLink(static_cast<int>(i) - 1).m_collider = collider.get();
    s.colliders.push_back(std::move(collider));
  }
  s.ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  s.ground = std::make_unique<btRigidBody>(0.0, nullptr, s.ground_shape.get());
  s.ground->setFriction(options.friction);
  s.world->addRigidBody(s.ground.get(), 1, -1);

  for (int q = 0; q < model.nq(); ++q) {
    const robot::Joint& joint = model.actuated_joint(q);
    if (joint.limits.has_position_limits) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(s.body.get(), s.bt_link_of_q[q], joint.limits.lower,
                                                                     joint.limits.upper);
      s.world->addMultiBodyConstraint(limit.get());
      s.limits.push_back(std::move(limit));
    }
  }
  s.pd = PdLaw(robot, options.gain_scale);
  torques_ = Eigen::VectorXd::Zero(model.nq());
  RobotState state;
  state.world_from_root.translation().z() = robot.config.base_height;
  state.q = robot.DefaultPose();
  state.qd = Eigen::VectorXd::Zero(model.nq());
  SetState(state);
}

Simulation::~Simulation() {
  Impl& s = *impl_;
  for (auto& limit : s.limits) s.world->removeMultiBodyConstraint(limit.get());
  for (auto& collider : s.colliders) s.world->removeCollisionObject(collider.get());
  s.world->removeRigidBody(s.ground.get());
  s.world->removeMultiBody(s.body.get());
}

void Simulation::SetState(const RobotState& state) {
  Impl& s = *impl_;
  const Body& root = s.bodies[0];
  Eigen::Isometry3d world_from_com = state.world_from_root * root.link_from_com;
  s.body->setBasePos(Bt(Eigen::Vector3d(world_from_com.translation())));
  s.body->setWorldToBaseRot(Bt(Eigen::Quaterniond(world_from_com.linear()).inverse()));
  // Bullet's base velocity is that of the base COM.
  Eigen::Vector3d com_offset = world_from_com.translation() - state.world_from_root.translation();
  s.body->setBaseVel(Bt(Eigen::Vector3d(state.root_lin_vel + state.root_ang_vel.cross(com_offset))));
  s.body->setBaseOmega(Bt(state.root_ang_vel));
  for (int q = 0; q < robot_.model.nq(); ++q) {
    s.body->setJointPos(s.bt_link_of_q[q], state.q[q]);
    s.body->setJointVel(s.bt_link_of_q[q], state.qd.size() ? state.qd[q] : 0.0);
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  s.body->forwardKinematics(scratch_q, scratch_m);
  s.body->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
}

RobotState Simulation::GetState() const {
  const Impl& s = *impl_;
  const Body& root = s.bodies[0];
  RobotState state;
  Eigen::Isometry3d world_from_com = Eigen::Isometry3d::Identity();
  world_from_com.linear() = Eig(s.body->getWorldToBaseRot()).inverse().toRotationMatrix();
  world_from_com.translation() = Eig(s.body->getBasePos());
  state.world_from_root = world_from_com * root.link_from_com.inverse();
  state.root_ang_vel = Eig(s.body->getBaseOmega());
  Eigen::Vector3d com_offset = world_from_com.translation() - state.world_from_root.translation();
  state.root_lin_vel = Eig(s.body->getBaseVel()) - state.root_ang_vel.cross(com_offset);
  state.q.resize(robot_.model.nq());
  state.qd.resize(robot_.model.nq());
  for (int q = 0; q < robot_.model.nq(); ++q) {
    state.q[q] = s.body->getJointPos(s.bt_link_of_q[q]);
    state.qd[q] = s.body->getJointVel(s.bt_link_of_q[q]);
  }
  return state;
}

bool Simulation::Step(const Eigen::VectorXd& targets) {
  Impl& s = *impl_;
  const int nq = robot_.model.nq();
  for (int k = 0; k < options_.physics_steps_per_control; ++k) {
    for (int q = 0; q < nq; ++q) {
      int link = s.bt_link_of_q[q];
      const double tau = s.pd.Torque(q, targets[q], s.body->getJointPos(link), s.body->getJointVel(link));
      torques_[q] = tau;
      s.body->addJointTorque(link, tau);  // cleared by Bullet after every step
    }
    if (!s.root_com_offset.isZero()) {
      const btVector3 r = quatRotate(s.body->getWorldToBaseRot().inverse(), s.root_com_offset);
      s.body->addBaseTorque(r.cross(btVector3(0, 0, -9.81 * s.body->getBaseMass())));  // cleared after the step
    }
    s.world->stepSimulation(options_.physics_dt, 0);
  }
  // Blow-up: anything non-finite, or speeds no robot reaches.
  if (!std::isfinite(s.body->getBasePos().length()) || s.body->getBaseVel().length() > 50 ||
      s.body->getBaseOmega().length() > options_.max_joint_speed) {
    return false;
  }
  for (int q = 0; q < nq; ++q) {
    double v = s.body->getJointVel(s.bt_link_of_q[q]);
    if (!std::isfinite(v) || std::abs(v) > options_.max_joint_speed) return false;
  }
  return true;
}

void Simulation::SetDynamics(double friction, double gain_scale, double torque_scale) {
  Impl& s = *impl_;
  for (auto& collider : s.colliders) collider->setFriction(friction);
  s.ground->setFriction(friction);
  s.pd.Scale(gain_scale, torque_scale);
}

void Simulation::SetMassProperties(double mass_scale, const Eigen::Vector3d& root_com_offset) {
  Impl& s = *impl_;
  btMultiBody& body = *s.body;
  if (s.nominal_mass.empty()) {
    s.nominal_mass.push_back(body.getBaseMass());
    s.nominal_inertia.push_back(body.getBaseInertia());
    for (int i = 0; i < body.getNumLinks(); ++i) {
      s.nominal_mass.push_back(body.getLinkMass(i));
      s.nominal_inertia.push_back(body.getLinkInertia(i));
    }
  }
  const btScalar k = static_cast<btScalar>(mass_scale);
  body.setBaseMass(s.nominal_mass[0] * k);
  body.setBaseInertia(s.nominal_inertia[0] * k);
  for (int i = 0; i < body.getNumLinks(); ++i) {
    body.getLink(i).m_mass = s.nominal_mass[i + 1] * k;
    body.getLink(i).m_inertiaLocal = s.nominal_inertia[i + 1] * k;
  }
  s.root_com_offset = Bt(root_com_offset);
}

void Simulation::StepPhysicsOnly(int physics_steps) {
  for (int k = 0; k < physics_steps; ++k) impl_->world->stepSimulation(options_.physics_dt, 0);
}

std::vector<Eigen::Isometry3d> Simulation::LinkPoses() const {
  const Impl& s = *impl_;
  const robot::RobotModel& model = robot_.model;
  std::vector<Eigen::Isometry3d> world_from_com(s.bodies.size());
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    btTransform t = b == 0 ? s.body->getBaseWorldTransform() : s.body->getLink(static_cast<int>(b) - 1).m_cachedWorldTransform;
    world_from_com[b].setIdentity();
    world_from_com[b].linear() = Eig(t.getRotation()).toRotationMatrix();
    world_from_com[b].translation() = Eig(t.getOrigin());
  }
  // A link's pose: its body's, times the fixed chain from the body's link to it.
  std::vector<Eigen::Isometry3d> poses(model.links().size());
  for (size_t l = 0; l < model.links().size(); ++l) {
    const Body& b = s.bodies[s.body_of_link[l]];
    if (static_cast<int>(l) == b.link) {
      poses[l] = world_from_com[s.body_of_link[l]] * b.link_from_com.inverse();
    } else {
      const robot::Joint& j = model.joints()[model.links()[l].parent_joint];
      poses[l] = poses[j.parent_link] * j.parent_from_joint;
    }
  }
  return poses;
}

bool Simulation::TouchesGround(int link_idx) const {
  const Impl& s = *impl_;
  const btCollisionObject* collider = nullptr;
  int body = s.body_of_link[link_idx];
  for (const auto& c : s.colliders) {
    if (c->m_link == body - 1) collider = c.get();
  }
  if (!collider) return false;
  const int manifolds = s.world->getDispatcher()->getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = s.world->getDispatcher()->getManifoldByIndexInternal(m);
    bool ours = manifold->getBody0() == collider || manifold->getBody1() == collider;
    bool ground = manifold->getBody0() == s.ground.get() || manifold->getBody1() == s.ground.get();
    if (!ours || !ground) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      if (manifold->getContactPoint(p).getDistance() < 0.005) return true;
    }
  }
  return false;
}

}  // namespace csi::sim
