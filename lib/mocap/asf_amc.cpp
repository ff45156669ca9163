#include "mocap/asf_amc.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::mocap {
namespace {

struct Bone {
  std::string name;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0.0;
  Eigen::Matrix3d axis = Eigen::Matrix3d::Identity();  // C: bone frame in the world at rest
  std::string axis_order = "XYZ";
  std::vector<std::string> dofs;                          // rx ry rz tx ty tz l, in AMC value order
  std::string parent;
};

[[noreturn]] void Bad(const std::string& path, int line, const std::string& what) {
  throw core::FormatError(path + ":" + std::to_string(line) + ": " + what, "check the file is a complete ASF/AMC");
}

Eigen::Matrix3d AxisRotation(char axis, double angle) {
  Eigen::Vector3d a = axis == 'X' ? Eigen::Vector3d::UnitX() : axis == 'Y' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(angle, a).toRotationMatrix();
}

// Rotations applied in `order`, the first letter first: "XYZ" gives Rz * Ry * Rx.
Eigen::Matrix3d Euler(const Eigen::Vector3d& xyz, const std::string& order) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (char c : order) r = AxisRotation(c, xyz[c - 'X']) * r;
  return r;
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// The channel names the ASF grammar allows, in the order the error message lists them.
const std::vector<std::string> kRootChannels = {"TX", "TY", "TZ", "RX", "RY", "RZ"};
const std::vector<std::string> kBoneDofs = {"rx", "ry", "rz", "tx", "ty", "tz", "l"};

// `token`, checked against `allowed`: anything else is the file's error on `line`.
std::string CheckToken(const std::string& token, const std::vector<std::string>& allowed, const char* what,
                       const std::string& path, int line) {
  if (std::find(allowed.begin(), allowed.end(), token) != allowed.end()) return token;
  std::string expected;
  for (const std::string& a : allowed) expected += (expected.empty() ? "" : " ") + a;
  Bad(path, line, std::string("unknown ") + what + " '" + token + "' (expected " + expected + ")");
}

bool ValidOrder(const std::string& order) {
  return order.size() == 3 && order.find('X') != std::string::npos && order.find('Y') != std::string::npos &&
         order.find('Z') != std::string::npos;
}

}  // namespace

Clip ImportAsfAmc(const std::string& asf_path, const std::string& amc_path, double fps) {
  if (!(fps > 0)) throw core::UsageError("AMC frame rate must be positive, got " + std::to_string(fps));
  std::istringstream asf(core::ReadFile(asf_path));
  double length_unit = 1.0, angle_unit = M_PI / 180.0;
  std::vector<std::string> root_order;
  std::string root_axis = "XYZ";
  Eigen::Vector3d root_position = Eigen::Vector3d::Zero(), root_orientation = Eigen::Vector3d::Zero();
  std::map<std::string, Bone> bones;
  std::vector<std::string> bone_order;
  std::map<std::string, std::vector<std::string>> children;
  std::string section, line;
  Bone* bone = nullptr;
  int line_no = 0;
  bool in_hierarchy_block = false;
  while (std::getline(asf, line)) {
    ++line_no;
    std::istringstream in(line);
    std::string key;
    if (!(in >> key) || key[0] == '#') continue;
    if (key[0] == ':') {
      section = key;
      if (section == ":version" || section == ":name") continue;
      continue;
    }
    if (section == ":units") {
      std::string value;
      in >> value;
      if (key == "length") {
        length_unit = std::atof(value.c_str());
        if (!(length_unit > 0)) Bad(asf_path, line_no, "bad length unit '" + value + "'");
      } else if (key == "angle") {
        if (value == "deg") angle_unit = M_PI / 180.0;
        else if (value == "rad") angle_unit = 1.0;
        else Bad(asf_path, line_no, "unknown angle unit '" + value + "' (expected deg or rad)");
      }
    } else if (section == ":root") {
      if (key == "order") {
        std::string v;
        while (in >> v) root_order.push_back(CheckToken(Upper(v), kRootChannels, "root order channel", asf_path, line_no));
      } else if (key == "axis") {
        in >> root_axis;
        root_axis = Upper(root_axis);
        if (!ValidOrder(root_axis)) Bad(asf_path, line_no, "bad root axis order '" + root_axis + "'");
      } else if (key == "position") {
        in >> root_position.x() >> root_position.y() >> root_position.z();
      } else if (key == "orientation") {
        in >> root_orientation.x() >> root_orientation.y() >> root_orientation.z();
      }
    } else if (section == ":bonedata") {
      if (key == "begin") {
        bone = nullptr;
        bones["__pending__"] = Bone();
        bone = &bones["__pending__"];
      } else if (!bone) {
        Bad(asf_path, line_no, "'" + key + "' outside a begin/end block");
      } else if (key == "name") {
        in >> bone->name;
      } else if (key == "direction") {
        if (!(in >> bone->direction.x() >> bone->direction.y() >> bone->direction.z())) Bad(asf_path, line_no, "bad direction");
      } else if (key == "length") {
        if (!(in >> bone->length)) Bad(asf_path, line_no, "bad length");
      } else if (key == "axis") {
        Eigen::Vector3d a;
        if (!(in >> a.x() >> a.y() >> a.z() >> bone->axis_order)) Bad(asf_path, line_no, "bad axis");
        bone->axis_order = Upper(bone->axis_order);
        if (!ValidOrder(bone->axis_order)) Bad(asf_path, line_no, "bad axis order '" + bone->axis_order + "'");
        bone->axis = Euler(a * angle_unit, bone->axis_order);
      } else if (key == "dof") {
        std::string d;
        while (in >> d) bone->dofs.push_back(CheckToken(d, kBoneDofs, "dof", asf_path, line_no));
      } else if (key == "end") {
        if (bone->name.empty()) Bad(asf_path, line_no, "a bone without a name");
        if (bones.count(bone->name)) Bad(asf_path, line_no, "bone '" + bone->name + "' defined twice");
        Bone done = *bone;
        bones.erase("__pending__");
        bones[done.name] = done;
        bone_order.push_back(done.name);
        bone = nullptr;
      }
    } else if (section == ":hierarchy") {
      if (key == "begin") { in_hierarchy_block = true; continue; }
      if (key == "end") { in_hierarchy_block = false; continue; }
      if (!in_hierarchy_block) continue;
      std::string child;
      while (in >> child) {
        if (key != "root" && !bones.count(key)) Bad(asf_path, line_no, "hierarchy names unknown bone '" + key + "'");
        if (!bones.count(child)) Bad(asf_path, line_no, "hierarchy names unknown bone '" + child + "'");
        if (!bones[child].parent.empty()) Bad(asf_path, line_no, "bone '" + child + "' has two parents");
        bones[child].parent = key;
        children[key].push_back(child);
      }
    }
  }
  if (bone) Bad(asf_path, line_no, "unterminated bone block (truncated file?)");
  if (children["root"].empty()) Bad(asf_path, line_no, "no :hierarchy below root (truncated file?)");
  if (root_order.empty()) root_order = kRootChannels;
  const double to_m = 0.0254 / length_unit;  // Acclaim lengths are inches times the multiplier

  // Skeleton: root, then bones depth-first; leaf bones get an end joint at their tip.
  Clip clip;
  clip.source = amc_path;
  clip.fps = fps;
  struct Entry {
    std::string bone;  // "" for the root, "<bone>_end" handled via is_end
    bool is_end;
  };
  std::vector<Entry> entries = {{"", false}};
  clip.skeleton.joints.push_back({"root", -1, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()});
  std::vector<std::pair<std::string, int>> stack;  // (bone, parent joint)
  for (auto it = children["root"].rbegin(); it != children["root"].rend(); ++it) stack.push_back({*it, 0});
  std::map<std::string, int> joint_of;
  while (!stack.empty()) {
    auto [name, parent] = stack.back();
    stack.pop_back();
    const Bone& b = bones[name];
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    if (parent > 0) {
      const Bone& p = bones[entries[parent].bone];
      offset = p.direction.normalized() * p.length * to_m;
    }
    int index = clip.skeleton.size();
    clip.skeleton.joints.push_back({name, parent, offset, Eigen::Quaterniond::Identity()});
    entries.push_back({name, false});
    joint_of[name] = index;
    const auto& kids = children[name];
    if (kids.empty()) {
      clip.skeleton.joints.push_back({name + "_end", index, b.direction.normalized() * b.length * to_m,
                                      Eigen::Quaterniond::Identity()});
      entries.push_back({name, true});
    }
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back({*it, index});
  }
  for (const auto& name : bone_order) {
    if (!joint_of.count(name)) Bad(asf_path, line_no, "bone '" + name + "' is not connected to the root");
  }

  // AMC: a frame number line, then "bone values..." lines.
  std::istringstream amc(core::ReadFile(amc_path));
  const int n = clip.skeleton.size();
  std::vector<std::map<std::string, std::vector<double>>> frames;
  line_no = 0;
  bool amc_degrees = angle_unit != 1.0;
  while (std::getline(amc, line)) {
    ++line_no;
    std::istringstream in(line);
    std::string key;
    if (!(in >> key) || key[0] == '#') continue;
    if (key[0] == ':') {
      if (key == ":RADIANS") amc_degrees = false;
      if (key == ":DEGREES") amc_degrees = true;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(key[0]))) {
      int number = std::atoi(key.c_str());
      if (number != static_cast<int>(frames.size()) + 1 && !(frames.empty() && number == 0)) {
        Bad(amc_path, line_no, "frame " + std::to_string(number) + " follows frame " + std::to_string(frames.size()));
      }
      frames.emplace_back();
      continue;
    }
    if (frames.empty()) Bad(amc_path, line_no, "motion data before the first frame number");
    if (key != "root" && !bones.count(key)) Bad(amc_path, line_no, "unknown bone '" + key + "' (not in the ASF)");
    std::vector<double> values;
    double v;
    while (in >> v) values.push_back(v);
    if (!in.eof()) Bad(amc_path, line_no, "non-numeric value for '" + key + "'");
    for (double value : values) {
      if (!std::isfinite(value) || std::abs(value) > kMaxMocapValue) {
        Bad(amc_path, line_no, "'" + key + "' value " + std::to_string(value) + " is beyond +-1e6");
      }
    }
    size_t expected = key == "root" ? root_order.size() : bones[key].dofs.size();
    if (values.size() != expected) {
      Bad(amc_path, line_no, "'" + key + "' has " + std::to_string(values.size()) + " values, the ASF declares " +
                                 std::to_string(expected));
    }
    frames.back()[key] = values;
  }
  if (frames.empty()) Bad(amc_path, line_no, "no frames");
  const double angle = amc_degrees ? M_PI / 180.0 : 1.0;
  // The last frame may be cut short by truncation: it must hold every bone the first one does.
  if (frames.back().size() < frames.front().size()) frames.pop_back();
  clip.num_frames = static_cast<int>(frames.size());
  clip.translations.resize(static_cast<size_t>(clip.num_frames) * n);
  clip.rotations.resize(static_cast<size_t>(clip.num_frames) * n);
  Eigen::Matrix3d root_c = Euler(root_orientation * angle_unit, root_axis);
  for (int f = 0; f < clip.num_frames; ++f) {
    const auto& frame = frames[f];
    for (int j = 0; j < n; ++j) {
      const MocapJoint& joint = clip.skeleton.joints[j];
      clip.translations[f * n + j] = joint.rest_translation;
      clip.rotations[f * n + j] = Eigen::Quaterniond::Identity();
      if (j == 0) {
        Eigen::Vector3d t = root_position, r = Eigen::Vector3d::Zero();
        if (auto it = frame.find("root"); it != frame.end()) {
          for (size_t k = 0; k < root_order.size(); ++k) {
            const std::string& c = root_order[k];
            if (c[0] == 'T') t[c[1] - 'X'] = it->second[k];
            else r[c[1] - 'X'] = it->second[k] * angle;
          }
        }
        clip.translations[f * n] = t * to_m;
        clip.rotations[f * n] = Eigen::Quaterniond(root_c * Euler(r, root_axis) * root_c.transpose());
        continue;
      }
      if (entries[j].is_end) continue;
      const Bone& b = bones[entries[j].bone];
      Eigen::Vector3d r = Eigen::Vector3d::Zero();
      if (auto it = frame.find(b.name); it != frame.end()) {
        for (size_t k = 0; k < b.dofs.size(); ++k) {
          if (b.dofs[k][0] == 'r') r[b.dofs[k][1] - 'x'] = it->second[k] * angle;
        }
      }
      clip.rotations[f * n + j] = Eigen::Quaterniond(b.axis * Euler(r, b.axis_order) * b.axis.transpose());
    }
  }
  return clip;
}

}  // namespace csi::mocap
