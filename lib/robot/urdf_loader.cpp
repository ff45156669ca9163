#include "robot/urdf_loader.h"

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/nesting.h"
#include "math/rotation.h"
#include "robot/mesh_loader.h"
#include "robot/urdf_values.h"

namespace csi::robot {
namespace fs = std::filesystem;
namespace {

// urdfdom reports parse errors through console_bridge; keep the last one for our message.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) last_error = text;
  }
  std::string last_error;
};

// A link's mass and inertia as the physics will take them: a negative or NaN mass, or an
// inertia that is not positive semi-definite, makes Bullet's dynamics diverge without a word.
void CheckInertial(const Link& link, double mass, const Eigen::Matrix3d& inertia, const std::string& path) {
  std::ostringstream text;
  if (!(std::isfinite(mass) && mass >= 0)) {
    text << "link '" << link.name << "' in '" << path << "' has mass " << mass;
    throw core::FormatError(text.str(), "masses are finite and >= 0 kg");
  }
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly)
                                      .eigenvalues();
  const double scale = std::max(1.0, inertia.cwiseAbs().maxCoeff());
  // A rigid body's principal moments obey the triangle inequality (each at most the sum of the
  // other two); Bullet integrates one that does not into energy from nowhere.
  const bool triangle = moments[2] <= moments[0] + moments[1] + 1e-6 * scale;
  if (!inertia.allFinite() || moments.minCoeff() < -1e-9 * scale || !triangle) {
    text << "link '" << link.name << "' in '" << path << "' has an inertia with principal moments "
         << moments.transpose();
    throw core::FormatError(text.str(), "an inertia tensor is symmetric positive semi-definite, each principal moment at most the sum of the other two (kg m^2)");
  }
  if (!link.inertial.com_in_link.allFinite()) {
    throw core::FormatError("link '" + link.name + "' in '" + path + "' has a non-finite centre of mass");
  }
}

void CheckLimits(const std::string& joint, const urdf::JointLimits& limits, bool bounded, const std::string& path) {
  std::ostringstream text;
  if (!(std::isfinite(limits.effort) && limits.effort >= 0 && std::isfinite(limits.velocity) && limits.velocity >= 0)) {
    text << "joint '" << joint << "' in '" << path << "' has effort " << limits.effort << " and velocity "
         << limits.velocity;
    throw core::FormatError(text.str(), "limits are finite and >= 0 (0: none)");
  }
  if (bounded && !(std::isfinite(limits.lower) && std::isfinite(limits.upper) && limits.lower <= limits.upper)) {
    text << "joint '" << joint << "' in '" << path << "' has limits [" << limits.lower << ", " << limits.upper << "]";
    throw core::FormatError(text.str(), "lower <= upper, both finite");
  }
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

// urdfdom 1.0 has no <capsule>: rewrite each to a <cylinder> and remember where it was, so
// URDFs written for Drake/Gazebo-style capsules load. Key: "link/visual|collision/index".
std::string RewriteCapsules(const std::string& xml, std::set<std::string>* capsules) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return xml;  // urdfdom will report the syntax error
  TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return xml;
  bool changed = false;
  for (TiXmlElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    for (const char* kind : {"visual", "collision"}) {
      int index = 0;
      for (TiXmlElement* e = link->FirstChildElement(kind); e; e = e->NextSiblingElement(kind), ++index) {
        TiXmlElement* geometry = e->FirstChildElement("geometry");
        TiXmlElement* capsule = geometry ? geometry->FirstChildElement("capsule") : nullptr;
        if (!capsule) continue;
        capsule->SetValue("cylinder");
        capsules->insert(std::string(name ? name : "") + "/" + kind + "/" + std::to_string(index));
        changed = true;
      }
    }
  }
  if (!changed) return xml;
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

Geometry ConvertGeometry(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin, bool capsule,
                         const std::string& base_dir, const UrdfOptions& options) {
  Geometry g;
  g.link_from_geometry = ToIsometry(origin);
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      auto box = std::static_pointer_cast<urdf::Box>(geometry);
      g.shape = Geometry::Shape::kBox;
      g.size = Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      auto cylinder = std::static_pointer_cast<urdf::Cylinder>(geometry);
      g.shape = capsule ? Geometry::Shape::kCapsule : Geometry::Shape::kCylinder;
      g.size = Eigen::Vector3d(cylinder->radius, cylinder->length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      auto sphere = std::static_pointer_cast<urdf::Sphere>(geometry);
      g.shape = Geometry::Shape::kSphere;
      g.size = Eigen::Vector3d(sphere->radius, 0.0, 0.0);
      break;
    }
    case urdf::Geometry::MESH: {
      auto mesh = std::static_pointer_cast<urdf::Mesh>(geometry);
      g.shape = Geometry::Shape::kMesh;
      g.size = Eigen::Vector3d(mesh->scale.x, mesh->scale.y, mesh->scale.z);
      g.mesh_path = ResolveUri(mesh->filename, base_dir, options.package_paths);
      if (options.load_meshes) g.mesh = LoadMesh(g.mesh_path, g.size);
      break;
    }
  }
  return g;
}

}  // namespace

std::string ResolveUri(const std::string& uri, const std::string& base_dir, const std::vector<std::string>& package_paths) {
  const std::string kPackage = "package://", kFile = "file://";
  if (uri.rfind(kFile, 0) == 0) return uri.substr(kFile.size());
  if (uri.rfind(kPackage, 0) != 0) return fs::path(uri).is_absolute() ? uri : (fs::path(base_dir) / uri).string();
  std::string rest = uri.substr(kPackage.size());
  size_t slash = rest.find('/');
  std::string package = rest.substr(0, slash);
  std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  std::vector<std::string> dirs = package_paths;
  if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
    std::stringstream in(ros);
    std::string dir;
    while (std::getline(in, dir, ':'))
      if (!dir.empty()) dirs.push_back(dir);
  }
  for (const std::string& dir : dirs) {
    fs::path candidate = fs::path(dir) / package;
    if (fs::is_directory(candidate)) return (candidate / inside).string();
    if (fs::path(dir).filename() == package && fs::is_directory(dir)) return (fs::path(dir) / inside).string();
  }
  std::string searched;
  for (const std::string& dir : dirs) searched += (searched.empty() ? "" : ", ") + dir;
  throw core::InputError("cannot resolve '" + uri + "': package '" + package + "' not found in [" + searched + "]",
                         "pass the directory that holds '" + package + "/' with --package_path");
}

RobotModel LoadUrdf(const std::string& path, const UrdfOptions& options) {
  std::string xml = core::ReadFile(path);
  if (const int depth = core::XmlElementDepth(xml); depth > core::kMaxTextNesting) {
    throw core::FormatError("'" + path + "' nests XML elements " + std::to_string(depth) + " deep (more than " +
                                std::to_string(core::kMaxTextNesting) + ")",
                            "a URDF nests about 3 levels: robot, link or joint, and their parts");
  }
  CheckUrdfValues(xml, path);  // before urdfdom drops what it cannot parse
  std::set<std::string> capsules;
  xml = RewriteCapsules(xml, &capsules);

  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!urdf) {
    std::string detail = handler.last_error.empty() ? "" : ": " + handler.last_error;
    while (!detail.empty() && (detail.back() == '\n' || detail.back() == ' ')) detail.pop_back();
    throw core::FormatError("cannot parse URDF '" + path + "'" + detail, "check the file against the URDF spec");
  }
  std::string base_dir = fs::path(path).parent_path().string();

  std::map<std::string, int> q_index;
  for (size_t i = 0; i < options.actuated_joints.size(); ++i) {
    const std::string& name = options.actuated_joints[i];
    auto joint = urdf->getJoint(name);
    if (!joint) {
      throw core::FormatError("joint '" + name + "' of the robot yaml is not in '" + path + "'",
                              "the robot yaml lists actuated joints by their URDF names");
    }
    if (joint->type == urdf::Joint::FIXED || joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR) {
      throw core::FormatError("joint '" + name + "' in '" + path + "' is not revolute, continuous or prismatic");
    }
    if (!q_index.emplace(name, static_cast<int>(i)).second) {
      throw core::FormatError("joint '" + name + "' is listed twice in the robot yaml");
    }
  }

  // Depth-first pre-order from the root (parents before children, legs kept together).
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<std::string> locked;
  std::vector<urdf::LinkConstSharedPtr> queue = {urdf->getRoot()};
  std::map<std::string, int> link_index;
  int tree_order = 0;
  while (!queue.empty()) {
    urdf::LinkConstSharedPtr ulink = queue.back();
    queue.pop_back();
    Link link;
    link.name = ulink->name;
    link_index[link.name] = static_cast<int>(links.size());
    if (ulink->inertial) {
      link.inertial.mass = ulink->inertial->mass;
      Eigen::Isometry3d frame = ToIsometry(ulink->inertial->origin);
      link.inertial.com_in_link = frame.translation();
      const auto& in = *ulink->inertial;
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      link.inertial.inertia = frame.linear() * inertia * frame.linear().transpose();
      CheckInertial(link, in.mass, inertia, path);
    }
    for (size_t i = 0; i < ulink->visual_array.size(); ++i) {
      const auto& v = ulink->visual_array[i];
      if (!v || !v->geometry) continue;
      bool capsule = capsules.count(link.name + "/visual/" + std::to_string(i)) > 0;
      link.visuals.push_back(ConvertGeometry(v->geometry, v->origin, capsule, base_dir, options));
    }
    for (size_t i = 0; i < ulink->collision_array.size(); ++i) {
      const auto& c = ulink->collision_array[i];
      if (!c || !c->geometry) continue;
      bool capsule = capsules.count(link.name + "/collision/" + std::to_string(i)) > 0;
      link.collisions.push_back(ConvertGeometry(c->geometry, c->origin, capsule, base_dir, options));
    }
    if (ulink->parent_joint) {
      const urdf::Joint& ujoint = *ulink->parent_joint;
      Joint joint;
      joint.name = ujoint.name;
      joint.parent_link = link_index.at(ujoint.parent_link_name);
      joint.child_link = static_cast<int>(links.size());
      joint.parent_from_joint = ToIsometry(ujoint.parent_to_joint_origin_transform);
      Eigen::Vector3d axis(ujoint.axis.x, ujoint.axis.y, ujoint.axis.z);
      if (!joint.parent_from_joint.matrix().allFinite()) {
        throw core::FormatError("joint '" + joint.name + "' in '" + path + "' has a non-finite origin");
      }
      if (ujoint.type != urdf::Joint::FIXED && !(axis.allFinite() && axis.norm() > 1e-9)) {
        std::ostringstream text;
        text << "joint '" << joint.name << "' in '" << path << "' has axis " << axis.transpose();
        throw core::FormatError(text.str(), "a moving joint needs a non-zero axis, e.g. <axis xyz=\"0 1 0\"/>");
      }
      joint.axis = axis.norm() > 0 ? axis.normalized() : Eigen::Vector3d::UnitX();
      switch (ujoint.type) {
        case urdf::Joint::REVOLUTE: joint.type = JointType::kRevolute; break;
        case urdf::Joint::CONTINUOUS: joint.type = JointType::kContinuous; break;
        case urdf::Joint::PRISMATIC: joint.type = JointType::kPrismatic; break;
        case urdf::Joint::FIXED: joint.type = JointType::kFixed; break;
        default:
          throw core::FormatError("joint '" + joint.name + "' in '" + path + "' is floating or planar",
                                  "csi supports revolute, continuous, prismatic and fixed joints");
      }
      if (ujoint.limits) {
        CheckLimits(joint.name, *ujoint.limits, ujoint.type != urdf::Joint::CONTINUOUS, path);
        joint.limits.effort = ujoint.limits->effort;
        joint.limits.velocity = ujoint.limits->velocity;
        if (joint.type != JointType::kContinuous) {
          joint.limits.has_position_limits = true;
          joint.limits.lower = ujoint.limits->lower;
          joint.limits.upper = ujoint.limits->upper;
        }
      }
      if (joint.type != JointType::kFixed) {
        if (options.actuated_joints.empty()) {
          joint.q_idx = tree_order++;
        } else if (auto it = q_index.find(joint.name); it != q_index.end()) {
          joint.q_idx = it->second;
        } else {
          joint.type = JointType::kFixed;  // locked at q = 0
          locked.push_back(joint.name);
        }
      }
      link.parent_joint = static_cast<int>(joints.size());
      joints.push_back(joint);
    }
    links.push_back(std::move(link));
    for (auto child = ulink->child_links.rbegin(); child != ulink->child_links.rend(); ++child) queue.push_back(*child);
  }
  if (!locked.empty()) {
    std::string names;
    for (const auto& n : locked) names += (names.empty() ? "" : ", ") + n;
    core::LogInfo("locking ", locked.size(), " joint(s) of '", path, "' not in the robot yaml at 0: ", names);
  }
  return RobotModel(urdf->getName(), std::move(links), std::move(joints), options.floating_base);
}

}  // namespace csi::robot
