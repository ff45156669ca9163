#include "sim/mujoco_simulation.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <charconv>
#include <functional>
#include <mutex>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "sim/pd_law.h"

namespace csi::sim {
namespace {

// Shortest round-trip text of a number (MJCF is parsed back to the same doubles).
std::string Num(double v) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(v);
}
std::string Vec(const Eigen::Vector3d& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }
std::string Quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}
std::string Pose(const Eigen::Isometry3d& t) { return "pos=\"" + Vec(t.translation()) + "\" quat=\"" + Quat(t.linear()) + "\""; }

// Body names are the link names; MuJoCo wants them unique, which the URDF guarantees.
std::string GeomXml(const robot::Geometry& g, const std::string& mesh_name) {
  std::ostringstream out;
  out << "<geom " << Pose(g.link_from_geometry) << " ";
  switch (g.shape) {
    case robot::Geometry::Shape::kBox: out << "type=\"box\" size=\"" << Vec(0.5 * g.size) << "\""; break;
    case robot::Geometry::Shape::kCylinder: out << "type=\"cylinder\" size=\"" << Num(g.size.x()) << " " << Num(0.5 * g.size.y()) << "\""; break;
    case robot::Geometry::Shape::kCapsule: out << "type=\"capsule\" size=\"" << Num(g.size.x()) << " " << Num(0.5 * g.size.y()) << "\""; break;
    case robot::Geometry::Shape::kSphere: out << "type=\"sphere\" size=\"" << Num(g.size.x()) << "\""; break;
    case robot::Geometry::Shape::kMesh: out << "type=\"mesh\" mesh=\"" << mesh_name << "\""; break;
  }
  out << "/>";
  return out.str();
}

// The rigid group a link moves with: itself, or its nearest ancestor joined by a movable joint
// (Bullet merges such links into one body; contact queries ask about the group).
int RigidGroup(const robot::RobotModel& model, int link) {
  while (model.links()[link].parent_joint >= 0 && model.joints()[model.links()[link].parent_joint].type == robot::JointType::kFixed) {
    link = model.joints()[model.links()[link].parent_joint].parent_link;
  }
  return link;
}

// MuJoCo's own warning handler prints to stdout and appends to MUJOCO_LOG.TXT in the working
// directory: a user's directory would gain a file. An unstable step is reported by Step (a blow-up,
// as in Bullet), so the warning itself goes to the debug log.
void LogMujocoWarning(const char* text) { core::LogDebug("MuJoCo: ", text); }

}  // namespace

std::string MujocoXml(const robot::Robot& robot, const SimOptions& options) {
  const robot::RobotModel& model = robot.model;
  const std::string friction = Num(options.friction) + " 0.005 0.0001";
  // Robot geoms collide with the floor (contype 1, conaffinity 1) only, unless self-collision
  // is on: contact needs one side's contype to meet the other's conaffinity.
  const std::string robot_contact = options.self_collision ? "contype=\"1\" conaffinity=\"1\"" : "contype=\"0\" conaffinity=\"1\"";
  std::ostringstream assets, body_xml;
  std::vector<std::vector<int>> child_joints(model.links().size());
  for (size_t j = 0; j < model.joints().size(); ++j) child_joints[model.joints()[j].parent_link].push_back(static_cast<int>(j));
  int meshes = 0;
  std::function<void(int, int)> write_body = [&](int link_idx, int depth) {
    const robot::Link& link = model.links()[link_idx];
    const std::string pad(2 * depth + 4, ' ');
    Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
    if (link.parent_joint >= 0) {
      placement = model.joints()[link.parent_joint].parent_from_joint;
    } else {
      placement.translation().z() = robot.config.base_height;
    }
    body_xml << pad << "<body name=\"" << link.name << "\" " << Pose(placement) << ">\n";
    if (link.parent_joint < 0 && robot.config.floating_base) body_xml << pad << "  <freejoint name=\"root\"/>\n";
    if (link.parent_joint >= 0) {
      const robot::Joint& joint = model.joints()[link.parent_joint];
      if (joint.type != robot::JointType::kFixed) {
        body_xml << pad << "  <joint name=\"" << joint.name << "\" type=\""
                 << (joint.type == robot::JointType::kPrismatic ? "slide" : "hinge") << "\" axis=\"" << Vec(joint.axis) << "\"";
        if (joint.limits.has_position_limits) {
          body_xml << " limited=\"true\" range=\"" << Num(joint.limits.lower) << " " << Num(joint.limits.upper) << "\"";
        }
        if (joint.q_idx >= 0) body_xml << " armature=\"" << Num(options.armature) << "\"";
        body_xml << "/>\n";
      }
    }
    const robot::Inertial& in = link.inertial;
    if (in.mass > 0) {
      const Eigen::Matrix3d& i = in.inertia;
      body_xml << pad << "  <inertial pos=\"" << Vec(in.com_in_link) << "\" mass=\"" << Num(in.mass) << "\" fullinertia=\"" << Num(i(0, 0))
               << " " << Num(i(1, 1)) << " " << Num(i(2, 2)) << " " << Num(i(0, 1)) << " " << Num(i(0, 2)) << " " << Num(i(1, 2))
               << "\"/>\n";
    }
    for (const robot::Geometry& g : link.collisions) {
      std::string mesh_name;
      if (g.shape == robot::Geometry::Shape::kMesh) {
        if (!g.mesh) continue;  // meshes not loaded: no collision shape, as in Bullet
        mesh_name = "mesh" + std::to_string(meshes++);
        assets << "    <mesh name=\"" << mesh_name << "\" vertex=\"";
        for (const auto& v : g.mesh->vertices) assets << Num(v.x()) << " " << Num(v.y()) << " " << Num(v.z()) << " ";
        assets << "\"/>\n";
      }
      body_xml << pad << "  " << GeomXml(g, mesh_name) << "\n";
    }
    for (int j : child_joints[link_idx]) write_body(model.joints()[j].child_link, depth + 1);
    body_xml << pad << "</body>\n";
  };
  write_body(0, 0);
  std::ostringstream out;
  // boundmass / boundinertia: a massless moving link weighs 1 g, as in the Bullet world.
  out << "<mujoco model=\"" << model.name() << "\">\n"
      << "  <compiler angle=\"radian\" boundmass=\"0.001\" boundinertia=\"1e-7\"/>\n"
      << "  <option timestep=\"" << Num(options.physics_dt) << "\" gravity=\"0 0 -9.81\"/>\n"
      << "  <default><geom " << robot_contact << " condim=\"3\" friction=\"" << friction << "\"/></default>\n";
  if (meshes > 0) out << "  <asset>\n" << assets.str() << "  </asset>\n";
  out << "  <worldbody>\n"
      << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"1\" conaffinity=\"1\" friction=\"" << friction << "\"/>\n"
      << body_xml.str() << "  </worldbody>\n</mujoco>\n";
  return out.str();
}

struct MujocoSimulation::Impl {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  int ground_geom = -1;
  std::vector<int> body_of_link;    // model link -> MuJoCo body
  std::vector<int> group_of_body;   // MuJoCo body -> the model link of its rigid group
  std::vector<int> qpos_of_q, dof_of_q;
  PdLaw pd;
  bool floating = false;
  // The compiled masses, inertias and inertial-frame positions (SetMassProperties starts from these).
  std::vector<double> nominal_mass, nominal_inertia, nominal_ipos;
  ~Impl() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

MujocoSimulation::MujocoSimulation(const robot::Robot& robot, const SimOptions& options)
    : robot_(robot), options_(options), impl_(std::make_unique<Impl>()) {
  static std::once_flag handler;
  std::call_once(handler, [] { mju_user_warning = LogMujocoWarning; });
  Impl& s = *impl_;
  const std::string xml = MujocoXml(robot, options);
  // MuJoCo 2.2.2 parses from files only (its virtual file system wants a model name that ends in
  // .xml): the MJCF goes through a VFS file, nothing is written to disk.
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string name = robot.model.name() + ".xml";
  if (mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw core::FailureError("MuJoCo: cannot make a virtual file for the model");
  }
  const int file = mj_findFileVFS(&vfs, name.c_str());
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[file]));
  char error[1000] = "";
  s.model = mj_loadXML(name.c_str(), &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!s.model) {
    throw core::FormatError("MuJoCo refuses robot '" + robot.model.name() + "': " + error,
                            "check the URDF's inertias and geometry (csi-inspect --validate)");
  }
  s.data = mj_makeData(s.model);
  s.floating = robot.config.floating_base;
  s.ground_geom = mj_name2id(s.model, mjOBJ_GEOM, "ground");
  const robot::RobotModel& model = robot.model;
  s.body_of_link.resize(model.links().size());
  s.group_of_body.assign(s.model->nbody, -1);
  for (size_t l = 0; l < model.links().size(); ++l) {
    s.body_of_link[l] = mj_name2id(s.model, mjOBJ_BODY, model.links()[l].name.c_str());
    s.group_of_body[s.body_of_link[l]] = RigidGroup(model, static_cast<int>(l));
  }
  for (int q = 0; q < model.nq(); ++q) {
    const int joint = mj_name2id(s.model, mjOBJ_JOINT, model.actuated_joint(q).name.c_str());
    s.qpos_of_q.push_back(s.model->jnt_qposadr[joint]);
    s.dof_of_q.push_back(s.model->jnt_dofadr[joint]);
  }
  s.pd = PdLaw(robot, options.gain_scale);
  torques_ = Eigen::VectorXd::Zero(model.nq());
  RobotState state;
  state.world_from_root.translation().z() = robot.config.base_height;
  state.q = robot.DefaultPose();
  state.qd = Eigen::VectorXd::Zero(model.nq());
  SetState(state);
}

MujocoSimulation::~MujocoSimulation() = default;

void MujocoSimulation::SetState(const RobotState& state) {
  Impl& s = *impl_;
  mj_resetData(s.model, s.data);
  if (s.floating) {
    // The free joint: position and orientation (w x y z) of the root body; linear velocity in
    // the world frame, angular velocity in the body frame.
    const Eigen::Vector3d p = state.world_from_root.translation();
    const Eigen::Quaterniond r(state.world_from_root.linear());
    const Eigen::Vector3d w_body = state.world_from_root.linear().transpose() * state.root_ang_vel;
    for (int k = 0; k < 3; ++k) {
      s.data->qpos[k] = p[k];
      s.data->qvel[k] = state.root_lin_vel[k];
      s.data->qvel[3 + k] = w_body[k];
    }
    s.data->qpos[3] = r.w(), s.data->qpos[4] = r.x(), s.data->qpos[5] = r.y(), s.data->qpos[6] = r.z();
  }
  for (int q = 0; q < robot_.model.nq(); ++q) {
    s.data->qpos[s.qpos_of_q[q]] = state.q[q];
    s.data->qvel[s.dof_of_q[q]] = state.qd.size() ? state.qd[q] : 0.0;
  }
  mj_forward(s.model, s.data);
}

RobotState MujocoSimulation::GetState() const {
  const Impl& s = *impl_;
  RobotState state;
  if (s.floating) {
    const Eigen::Quaterniond r(s.data->qpos[3], s.data->qpos[4], s.data->qpos[5], s.data->qpos[6]);
    state.world_from_root.linear() = r.normalized().toRotationMatrix();
    state.world_from_root.translation() = Eigen::Vector3d(s.data->qpos[0], s.data->qpos[1], s.data->qpos[2]);
    state.root_lin_vel = Eigen::Vector3d(s.data->qvel[0], s.data->qvel[1], s.data->qvel[2]);
    state.root_ang_vel = state.world_from_root.linear() * Eigen::Vector3d(s.data->qvel[3], s.data->qvel[4], s.data->qvel[5]);
  } else {
    const int root = s.body_of_link[0];
    state.world_from_root.translation() = Eigen::Vector3d(s.data->xpos[3 * root], s.data->xpos[3 * root + 1], s.data->xpos[3 * root + 2]);
  }
  const int nq = robot_.model.nq();
  state.q.resize(nq);
  state.qd.resize(nq);
  for (int q = 0; q < nq; ++q) {
    state.q[q] = s.data->qpos[s.qpos_of_q[q]];
    state.qd[q] = s.data->qvel[s.dof_of_q[q]];
  }
  return state;
}

namespace {

// MuJoCo's count of the steps it found diverging: on a bad qpos, qvel or qacc mj_step warns and
// resets the data to the model's pose, which would otherwise read as a robot teleported home.
int DivergedSteps(const mjData* data) {
  return data->warning[mjWARN_BADQPOS].number + data->warning[mjWARN_BADQVEL].number + data->warning[mjWARN_BADQACC].number;
}

}  // namespace

bool MujocoSimulation::Step(const Eigen::VectorXd& targets) {
  Impl& s = *impl_;
  const int nq = robot_.model.nq();
  const int diverged = DivergedSteps(s.data);
  for (int k = 0; k < options_.physics_steps_per_control; ++k) {
    // The PD law at the physics rate, as in the Bullet world: tau = kp (a - q) - kd qd, clamped.
    for (int q = 0; q < nq; ++q) {
      const double tau = s.pd.Torque(q, targets[q], s.data->qpos[s.qpos_of_q[q]], s.data->qvel[s.dof_of_q[q]]);
      torques_[q] = tau;
      s.data->qfrc_applied[s.dof_of_q[q]] = tau;
    }
    mj_step(s.model, s.data);
  }
  if (DivergedSteps(s.data) != diverged) return false;
  for (int i = 0; i < s.model->nv; ++i) {
    if (!std::isfinite(s.data->qvel[i])) return false;
  }
  if (s.floating) {
    const Eigen::Vector3d v(s.data->qvel[0], s.data->qvel[1], s.data->qvel[2]), w(s.data->qvel[3], s.data->qvel[4], s.data->qvel[5]);
    if (v.norm() > 50 || w.norm() > options_.max_joint_speed) return false;
  }
  for (int q = 0; q < nq; ++q) {
    if (std::abs(s.data->qvel[s.dof_of_q[q]]) > options_.max_joint_speed) return false;
  }
  return true;
}

void MujocoSimulation::SetDynamics(double friction, double gain_scale, double torque_scale) {
  Impl& s = *impl_;
  for (int g = 0; g < s.model->ngeom; ++g) s.model->geom_friction[3 * g] = friction;  // sliding; torsional, rolling kept
  s.pd.Scale(gain_scale, torque_scale);
}

void MujocoSimulation::SetMassProperties(double mass_scale, const Eigen::Vector3d& root_com_offset) {
  Impl& s = *impl_;
  mjModel* m = s.model;
  if (s.nominal_mass.empty()) {
    s.nominal_mass.assign(m->body_mass, m->body_mass + m->nbody);
    s.nominal_inertia.assign(m->body_inertia, m->body_inertia + 3 * m->nbody);
    s.nominal_ipos.assign(m->body_ipos, m->body_ipos + 3 * m->nbody);
  }
  for (int b = 0; b < m->nbody; ++b) {
    m->body_mass[b] = s.nominal_mass[b] * mass_scale;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] = s.nominal_inertia[3 * b + k] * mass_scale;
  }
  const int root = s.body_of_link[0];  // link 0 is the root
  for (int k = 0; k < 3; ++k) m->body_ipos[3 * root + k] = s.nominal_ipos[3 * root + k] + root_com_offset[k];
}

void MujocoSimulation::StepPhysicsOnly(int physics_steps) {
  for (int k = 0; k < physics_steps; ++k) mj_step(impl_->model, impl_->data);
}

bool MujocoSimulation::TouchesGround(int link_idx) const {
  const Impl& s = *impl_;
  const int group = RigidGroup(robot_.model, link_idx);
  for (int c = 0; c < s.data->ncon; ++c) {
    const mjContact& contact = s.data->contact[c];
    const int other = contact.geom1 == s.ground_geom ? contact.geom2 : contact.geom2 == s.ground_geom ? contact.geom1 : -1;
    if (other < 0 || contact.dist >= 0.005) continue;
    if (s.group_of_body[s.model->geom_bodyid[other]] == group) return true;
  }
  return false;
}

std::vector<Eigen::Isometry3d> MujocoSimulation::LinkPoses() const {
  const Impl& s = *impl_;
  std::vector<Eigen::Isometry3d> poses(robot_.model.links().size());
  for (size_t l = 0; l < poses.size(); ++l) {
    const int b = s.body_of_link[l];
    poses[l].setIdentity();
    poses[l].translation() = Eigen::Vector3d(s.data->xpos[3 * b], s.data->xpos[3 * b + 1], s.data->xpos[3 * b + 2]);
    poses[l].linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s.data->xmat + 9 * b);
  }
  return poses;
}

}  // namespace csi::sim
