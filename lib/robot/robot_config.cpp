#include "robot/robot_config.h"
#include "robot/robot_paths.h"


#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/yaml_util.h"
#include "robot/kinematics.h"
#include "robot/urdf_loader.h"

namespace csi::robot {
namespace fs = std::filesystem;
namespace {

constexpr const char* kHint = "see data/robots/h1/h1.yaml for a complete example";

// No motor's gain (N m/rad, N m s/rad) or torque (N m) comes near this; a bigger number is damage.
constexpr double kMaxGainOrTorque = 1e6;

[[noreturn]] void Bad(const std::string& path, const std::string& what) { core::YamlError(path, 0, what, kHint); }

template <typename T>
T Get(const YAML::Node& node, const std::string& key, const T& fallback, const std::string& path) {
  return core::YamlGet<T>(node, key, fallback, path, kHint);
}

void CheckKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& where,
               const std::string& path) {
  core::YamlCheckKeys(node, allowed, where, path, kHint);
}

}  // namespace

std::string JointValuesProblem(const JointConfig& joint) {
  // Finite and of a size a motor has: kp 1e308 or torque_limit .inf make the simulation's
  // numbers, not the robot's (torque_limit 0 already means "the URDF's effort").
  for (auto [key, value] : {std::pair<const char*, double>{"kp", joint.kp}, {"kd", joint.kd}, {"torque_limit", joint.torque_limit}}) {
    if (!(value >= 0 && value <= kMaxGainOrTorque)) {
      std::ostringstream text;
      text << "joint '" << joint.name << "' has " << key << " " << value << ", expected in [0, " << kMaxGainOrTorque << "]";
      return text.str();
    }
  }
  if (!std::isfinite(joint.default_pos)) return "joint '" + joint.name + "' has a non-finite default";
  return "";
}

namespace {

// The walk over the parsed file; the public loader below guards it (core::YamlGuard).
RobotConfig LoadRobotConfigUnguarded(const std::string& path) {
  YAML::Node root = core::LoadYamlFile(path, "check indentation and quoting");
  if (!root.IsMap()) Bad(path, "a robot yaml must be a map");
  CheckKeys(root, {"name", "urdf", "package_paths", "floating_base", "base_height", "joints", "end_effectors", "feet",
                   "termination_contacts"},
            "the robot yaml", path);
  fs::path dir = fs::path(path).parent_path();
  RobotConfig config;
  config.yaml_path = path;
  config.name = Get<std::string>(root, "name", fs::path(path).stem().string(), path);
  std::string urdf = Get<std::string>(root, "urdf", "", path);
  if (urdf.empty()) Bad(path, "missing key 'urdf' (the robot's URDF, relative to the yaml)");
  config.urdf = fs::path(urdf).is_absolute() ? urdf : (dir / urdf).string();
  for (const auto& p : Get<std::vector<std::string>>(root, "package_paths", {}, path)) {
    config.package_paths.push_back(fs::path(p).is_absolute() ? p : (dir / p).string());
  }
  config.floating_base = Get<bool>(root, "floating_base", true, path);
  config.base_height = Get<double>(root, "base_height", 0.0, path);
  // The root's standing height: episodes start and falls are judged from it (0: unknown, a
  // fixed base mounted at the origin). From a mouse to a giraffe.
  if (!(config.base_height >= 0 && config.base_height <= 10)) {
    std::ostringstream text;
    text << "base_height " << config.base_height << " m, expected in [0, 10] (0: none given)";
    Bad(path, text.str());
  }
  if (!root["joints"] || !root["joints"].IsSequence() || root["joints"].size() == 0) {
    Bad(path, "'joints' must be a non-empty list of actuated joints in q order");
  }
  for (const auto& node : root["joints"]) {
    CheckKeys(node, {"name", "kp", "kd", "torque_limit", "default", "mirror", "mirror_sign"}, "a joint entry", path);
    JointConfig joint;
    joint.name = Get<std::string>(node, "name", "", path);
    if (joint.name.empty()) Bad(path, "a joint entry lacks 'name'");
    joint.kp = Get<double>(node, "kp", 0.0, path);
    joint.kd = Get<double>(node, "kd", 0.0, path);
    joint.torque_limit = Get<double>(node, "torque_limit", 0.0, path);
    joint.default_pos = Get<double>(node, "default", 0.0, path);
    joint.mirror = Get<std::string>(node, "mirror", joint.name, path);
    joint.mirror_sign = Get<int>(node, "mirror_sign", 1, path);
    if (std::string problem = JointValuesProblem(joint); !problem.empty()) Bad(path, problem);
    if (joint.mirror_sign != 1 && joint.mirror_sign != -1) {
      Bad(path, "joint '" + joint.name + "' has mirror_sign " + std::to_string(joint.mirror_sign) + ", expected 1 or -1");
    }
    config.joints.push_back(joint);
  }
  if (root["end_effectors"]) {
    for (const auto& node : root["end_effectors"]) {
      CheckKeys(node, {"name", "link", "offset", "mirror"}, "an end_effectors entry", path);
      EndEffectorConfig ee;
      ee.name = Get<std::string>(node, "name", "", path);
      ee.link = Get<std::string>(node, "link", "", path);
      if (ee.name.empty() || ee.link.empty()) Bad(path, "an end_effectors entry needs 'name' and 'link'");
      auto offset = Get<std::vector<double>>(node, "offset", {0, 0, 0}, path);
      if (offset.size() != 3) Bad(path, "end-effector '" + ee.name + "' offset must have 3 values");
      ee.offset_in_link = Eigen::Vector3d(offset[0], offset[1], offset[2]);
      if (!ee.offset_in_link.allFinite()) Bad(path, "end-effector '" + ee.name + "' offset is not finite");
      ee.mirror = Get<std::string>(node, "mirror", ee.name, path);
      config.end_effectors.push_back(ee);
    }
  }
  config.feet = Get<std::vector<std::string>>(root, "feet", {}, path);
  config.termination_contacts = Get<std::vector<std::string>>(root, "termination_contacts", {}, path);
  return config;
}

}  // namespace

RobotConfig LoadRobotConfig(const std::string& path) {
  return core::YamlGuard(path, kHint, [&] { return LoadRobotConfigUnguarded(path); });
}

Eigen::VectorXd Robot::DefaultPose() const {
  Eigen::VectorXd q(config.joints.size());
  for (size_t i = 0; i < config.joints.size(); ++i) q[i] = config.joints[i].default_pos;
  return q;
}

std::string ShippedRobotPath(const std::string& name) {
  const std::string relative = "data/robots/" + name + "/" + name + ".yaml";
  if (core::FileExists(relative)) return relative;
  // Run from outside the repository (a run directory, a Makefile elsewhere): this build's own
  // source tree. Neither there: the relative path, so that the error names what was looked for.
  const std::string in_source = std::string(CSI_SOURCE_DIR) + "/" + relative;
  return core::FileExists(in_source) ? in_source : relative;
}

std::string PortableRobotPath(const std::string& path) {
  std::error_code error;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(path), error);
  const fs::path source = fs::weakly_canonical(fs::path(CSI_SOURCE_DIR), error);
  if (error) return path;
  const fs::path relative = absolute.lexically_relative(source);
  const bool inside = !relative.empty() && *relative.begin() != ".." && relative.is_relative();
  return inside ? relative.string() : absolute.string();
}

std::string RecordedRobotPath(const std::string& name, const std::string& recorded) {
  if (!recorded.empty()) {
    if (core::FileExists(recorded)) return recorded;
    const std::string in_source = std::string(CSI_SOURCE_DIR) + "/" + recorded;
    if (fs::path(recorded).is_relative() && core::FileExists(in_source)) return in_source;
    core::LogWarning("the recorded robot yaml '" + recorded + "' is missing: robot '" + name + "' from data/robots (--robot to choose)");
  }
  return ShippedRobotPath(name);
}

double Robot::TorqueLimit(int q) const {
  const double yaml = config.joints.at(q).torque_limit, urdf = model.actuated_joint(q).limits.effort;
  return yaml > 0 ? yaml : urdf > 0 ? urdf : std::numeric_limits<double>::infinity();
}

int Robot::EndEffectorIndex(const std::string& name) const {
  for (size_t i = 0; i < config.end_effectors.size(); ++i)
    if (config.end_effectors[i].name == name) return static_cast<int>(i);
  return -1;
}

Robot LoadRobot(const std::string& path, const std::vector<std::string>& package_paths, bool load_meshes) {
  std::string ext = fs::path(path).extension().string();
  RobotConfig config;
  bool have_yaml = true;
  if (ext == ".yaml" || ext == ".yml") {
    config = LoadRobotConfig(path);
  } else if (ext == ".urdf") {
    fs::path beside = fs::path(path).replace_extension(".yaml");
    if (fs::exists(beside)) {
      config = LoadRobotConfig(beside.string());
      if (fs::weakly_canonical(config.urdf) != fs::weakly_canonical(path)) config.urdf = path;
    } else {
      have_yaml = false;
      config.name = fs::path(path).stem().string();
      config.urdf = path;
    }
  } else {
    throw core::UsageError("robot file '" + path + "' is neither .urdf nor .yaml",
                           "pass ROBOT.urdf (with ROBOT.yaml beside it) or the robot yaml");
  }
  UrdfOptions options;
  options.package_paths = config.package_paths;
  options.package_paths.insert(options.package_paths.end(), package_paths.begin(), package_paths.end());
  options.floating_base = config.floating_base;
  options.load_meshes = load_meshes;
  for (const auto& joint : config.joints) options.actuated_joints.push_back(joint.name);
  RobotModel model = LoadUrdf(config.urdf, options);

  if (!have_yaml) {
    for (const auto& name : model.ActuatedJointNames()) {
      JointConfig joint;
      joint.name = name;
      joint.mirror = name;
      const Joint& urdf_joint = model.joints()[model.FindJoint(name)];
      if (urdf_joint.limits.has_position_limits) {
        joint.default_pos = std::clamp(0.0, urdf_joint.limits.lower, urdf_joint.limits.upper);
      }
      config.joints.push_back(joint);
    }
  }
  const std::string& where = have_yaml ? config.name + " yaml" : path;
  std::map<std::string, const JointConfig*> by_name;
  for (const auto& joint : config.joints) by_name[joint.name] = &joint;
  for (const auto& joint : config.joints) {
    auto it = by_name.find(joint.mirror);
    if (it == by_name.end()) {
      throw core::FormatError(where + ": joint '" + joint.name + "' mirrors onto '" + joint.mirror +
                              "', which is not an actuated joint");
    }
    if (it->second->mirror != joint.name || it->second->mirror_sign != joint.mirror_sign) {
      throw core::FormatError(where + ": mirror map is not symmetric between '" + joint.name + "' and '" +
                              joint.mirror + "'");
    }
    const Joint& urdf_joint = model.joints()[model.FindJoint(joint.name)];
    if (urdf_joint.limits.has_position_limits &&
        (joint.default_pos < urdf_joint.limits.lower - 1e-9 || joint.default_pos > urdf_joint.limits.upper + 1e-9)) {
      throw core::FormatError(where + ": default " + std::to_string(joint.default_pos) + " of joint '" + joint.name +
                              "' is outside its limits [" + std::to_string(urdf_joint.limits.lower) + ", " +
                              std::to_string(urdf_joint.limits.upper) + "]");
    }
  }
  std::set<std::string> ee_names;
  for (const auto& ee : config.end_effectors) {
    if (model.FindLink(ee.link) < 0) {
      throw core::FormatError(where + ": end-effector '" + ee.name + "' is on link '" + ee.link +
                              "', which is not in the URDF");
    }
    ee_names.insert(ee.name);
  }
  for (const auto& ee : config.end_effectors) {
    if (!ee_names.count(ee.mirror)) {
      throw core::FormatError(where + ": end-effector '" + ee.name + "' mirrors onto unknown '" + ee.mirror + "'");
    }
  }
  for (const auto& foot : config.feet) {
    if (!ee_names.count(foot)) throw core::FormatError(where + ": foot '" + foot + "' is not an end-effector");
  }
  // Contacts, the ground and the standing height are found through the feet.
  if (have_yaml && config.floating_base && !(config.base_height > 0)) {
    throw core::FormatError(where + ": base_height " + std::to_string(config.base_height) +
                                " but a floating-base robot starts its episodes and is judged fallen from it",
                            "give the root's standing height in metres, e.g. base_height: 0.392");
  }
  if (have_yaml && config.floating_base && config.feet.empty()) {
    throw core::FormatError(where + ": feet: [] but a floating-base robot stands on its feet",
                            "list the end-effectors it stands on, e.g. feet: [left_foot, right_foot]");
  }
  for (const auto& link : config.termination_contacts) {
    if (model.FindLink(link) < 0) {
      throw core::FormatError(where + ": termination contact link '" + link + "' is not in the URDF");
    }
  }
  return Robot{std::move(model), std::move(config)};
}

std::vector<std::string> MirrorProblems(const Robot& robot) {
  if (robot.config.yaml_path.empty()) return {};  // no mirror map was given
  const RobotModel& model = robot.model;
  RobotData data(model);
  ForwardKinematics(model, data, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(model.nq()));
  const Eigen::Vector3d m(1, -1, 1);
  std::vector<std::string> problems;
  for (const auto& joint : robot.config.joints) {
    int j = model.FindJoint(joint.name), k = model.FindJoint(joint.mirror);
    Eigen::Vector3d a = data.world_from_joint[j].linear() * model.joints()[j].axis;
    Eigen::Vector3d b = data.world_from_joint[k].linear() * model.joints()[k].axis;
    double dot = b.dot(m.cwiseProduct(a));
    if (std::abs(std::abs(dot) - 1.0) > 1e-3) {
      problems.push_back("joint '" + joint.name + "' and its mirror '" + joint.mirror + "' have axes that are not reflections");
      continue;
    }
    // A reflection reverses rotation sense; prismatic joints keep it.
    int expected = model.joints()[j].type == JointType::kPrismatic ? (dot > 0 ? 1 : -1) : (dot > 0 ? -1 : 1);
    if (expected != joint.mirror_sign) {
      problems.push_back("joint '" + joint.name + "' mirror_sign is " + std::to_string(joint.mirror_sign) +
                         ", the geometry says " + std::to_string(expected));
    }
  }
  return problems;
}

}  // namespace csi::robot
