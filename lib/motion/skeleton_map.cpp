#include "motion/skeleton_map.h"


#include <algorithm>
#include <filesystem>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/yaml_util.h"
#include "mocap/joint_names.h"

namespace csi::motion {
namespace {

constexpr const char* kHint = "see data/maps/cmu_cgspeed_bvh_h1.yaml for a complete map";

[[noreturn]] void Bad(const std::string& path, const std::string& what) { core::YamlError(path, 0, what, kHint); }

void CheckKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& where,
               const std::string& path) {
  core::YamlCheckKeys(node, allowed, where, path, kHint);
}

template <typename T>
T Get(const YAML::Node& node, const std::string& key, const T& fallback, const std::string& path) {
  return core::YamlGet<T>(node, key, fallback, path, kHint);
}

std::pair<std::string, std::string> Pair(const YAML::Node& node, const std::string& key, const std::string& path) {
  auto list = Get<std::vector<std::string>>(node, key, {}, path);
  if (list.empty()) return {};
  if (list.size() != 2) Bad(path, "'" + key + "' must list two joints [from, to]");
  return {list[0], list[1]};
}

// A list of two-joint pairs under `key` ("root.left" in messages: `where`); `shape` names the pair.
std::vector<std::pair<std::string, std::string>> PairList(const YAML::Node& node, const std::string& key,
                                                          const std::string& where, const std::string& shape,
                                                          const std::string& path) {
  std::vector<std::pair<std::string, std::string>> pairs;
  if (!node[key]) return pairs;
  if (!node[key].IsSequence()) Bad(path, where + " must be a list of " + shape + " pairs");
  for (const auto& pair : node[key]) {
    auto two = pair.as<std::vector<std::string>>();
    if (two.size() != 2) Bad(path, where + " entries are " + shape + " pairs");
    pairs.emplace_back(two[0], two[1]);
  }
  return pairs;
}

Eigen::Vector3d Vec3(const YAML::Node& node, const std::string& key, const std::string& path) {
  auto v = Get<std::vector<double>>(node, key, {0, 0, 0}, path);
  if (v.size() != 3) Bad(path, "'" + key + "' must have 3 values");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

namespace {

// The walk over the parsed file; the public loader below guards it (core::YamlGuard).
SkeletonMap LoadSkeletonMapUnguarded(const std::string& path) {
  YAML::Node root = core::LoadYamlFile(path, kHint);
  CheckKeys(root, {"name", "robot", "method", "source", "root", "scale", "keypoints", "legs", "floor_joints", "feet"},
            "the map", path);
  SkeletonMap map;
  map.path = path;
  map.name = Get<std::string>(root, "name", std::filesystem::path(path).stem().string(), path);
  map.robot = Get<std::string>(root, "robot", "", path);
  if (map.robot.empty()) Bad(path, "missing key 'robot'");
  map.method = Get<std::string>(root, "method", "humanoid", path);
  if (map.method != "humanoid" && map.method != "quadruped") {
    Bad(path, "method '" + map.method + "' is neither humanoid nor quadruped");
  }
  if (!root["source"]) Bad(path, "missing key 'source' (units_m, up_axis, forward_axis of the mocap)");
  const YAML::Node source = root["source"];
  CheckKeys(source, {"skeleton", "units_m", "up_axis", "forward_axis", "amc_fps"}, "source", path);
  map.family = Get<std::string>(source, "skeleton", map.name, path);
  map.import.units_m = Get<double>(source, "units_m", 0.0, path);
  map.import.up_axis = Get<std::string>(source, "up_axis", "", path);
  map.import.forward_axis = Get<std::string>(source, "forward_axis", "", path);
  for (const std::string* axis : {&map.import.up_axis, &map.import.forward_axis}) {
    static const std::set<std::string> kAxes = {"", "+x", "-x", "+y", "-y", "+z", "-z"};
    if (!kAxes.count(*axis)) Bad(path, "source axis '" + *axis + "' is none of +x -x +y -y +z -z (or leave it out: found from the data)");
  }
  map.import.amc_fps = Get<double>(source, "amc_fps", 120.0, path);
  if (!(map.import.units_m >= 0 && map.import.units_m <= 1000)) {
    Bad(path, "source units_m " + std::to_string(map.import.units_m) + " is not in [0, 1000] m per file unit (0: found from the data)");
  }

  if (!root["root"]) Bad(path, "missing key 'root'");
  const YAML::Node r = root["root"];
  CheckKeys(r, {"position", "left", "up", "forward", "offset"}, "root", path);
  map.root_position = Get<std::vector<std::string>>(r, "position", {}, path);
  if (map.root_position.empty()) Bad(path, "root.position must name at least one source joint");
  map.root_left = PairList(r, "left", "root.left", "[left_joint, right_joint]", path);
  if (map.root_left.empty()) Bad(path, "root.left must give at least one [left, right] pair");
  map.root_up = Pair(r, "up", path);
  map.root_forward = Pair(r, "forward", path);
  map.root_offset = Vec3(r, "offset", path);
  if (map.method == "humanoid" && map.root_up.first.empty()) Bad(path, "a humanoid map needs root.up [from, to]");
  if (map.method == "quadruped" && map.root_forward.first.empty()) {
    Bad(path, "a quadruped map needs root.forward [rear, front]");
  }

  if (root["scale"]) {
    const YAML::Node s = root["scale"];
    if (s.IsScalar()) {
      map.scale = Get<double>(root, "scale", 0.0, path);
      if (!(map.scale > 0)) Bad(path, "scale must be positive");
    } else {
      CheckKeys(s, {"source", "robot"}, "scale", path);
      map.scale_source = Get<std::vector<std::string>>(s, "source", {}, path);
      map.scale_robot = Get<std::vector<std::string>>(s, "robot", {}, path);
      if (map.scale_source.size() < 2 || map.scale_robot.size() < 2) {
        Bad(path, "scale.source and scale.robot must each list a chain of at least two joints / links");
      }
    }
  } else {
    Bad(path, "missing key 'scale' (a factor, or source and robot chains to measure it)");
  }
  if (root["keypoints"]) {
    for (const auto& node : root["keypoints"]) {
      CheckKeys(node, {"link", "offset", "source", "parent", "weight"}, "a keypoint", path);
      Keypoint k;
      k.link = Get<std::string>(node, "link", "", path);
      k.source = Get<std::string>(node, "source", "", path);
      k.offset_in_link = Vec3(node, "offset", path);
      k.weight = Get<double>(node, "weight", 1.0, path);
      k.parent = Get<std::string>(node, "parent", "", path);
      if (!k.parent.empty()) {
        bool earlier = false;
        for (const auto& other : map.keypoints) earlier = earlier || other.source == k.parent;
        if (!earlier) Bad(path, "keypoint " + k.link + " <- " + k.source + ": parent '" + k.parent + "' is not the source of an earlier keypoint");
      }
      if (k.link.empty() || k.source.empty()) Bad(path, "a keypoint needs 'link' and 'source'");
      if (!(k.weight > 0)) Bad(path, "keypoint " + k.link + " <- " + k.source + " has a non-positive weight");
      map.keypoints.push_back(k);
    }
  }
  if (root["legs"]) {
    for (const auto& node : root["legs"]) {
      CheckKeys(node, {"toe_link", "hip_link", "source_toe", "source_hip"}, "a leg", path);
      Leg leg{Get<std::string>(node, "toe_link", "", path), Get<std::string>(node, "hip_link", "", path),
              Get<std::string>(node, "source_toe", "", path), Get<std::string>(node, "source_hip", "", path)};
      if (leg.toe_link.empty() || leg.hip_link.empty() || leg.source_toe.empty() || leg.source_hip.empty()) {
        Bad(path, "a leg needs toe_link, hip_link, source_toe and source_hip");
      }
      map.legs.push_back(leg);
    }
  }
  if (map.method == "humanoid" && map.keypoints.empty()) Bad(path, "a humanoid map needs keypoints");
  if (map.method == "quadruped" && map.legs.size() != 4) {
    Bad(path, "a quadruped map needs 4 legs, got " + std::to_string(map.legs.size()));
  }
  map.floor_joints = Get<std::vector<std::string>>(root, "floor_joints", {}, path);
  if (map.floor_joints.empty()) Bad(path, "floor_joints must name each foot's lowest source joint");
  map.feet = PairList(root, "feet", "feet", "[ankle_joint, toe_joint]", path);
  return map;
}

}  // namespace

std::vector<std::string> SourceJoints(const SkeletonMap& map) {
  std::vector<std::string> joints;
  auto add = [&](const std::string& name) {
    if (!name.empty() && std::find(joints.begin(), joints.end(), name) == joints.end()) joints.push_back(name);
  };
  for (const auto& j : map.root_position) add(j);
  for (const auto& [l, r] : map.root_left) add(l), add(r);
  add(map.root_up.first), add(map.root_up.second), add(map.root_forward.first), add(map.root_forward.second);
  for (const auto& j : map.scale_source) add(j);
  for (const auto& k : map.keypoints) add(k.source);
  for (const auto& leg : map.legs) add(leg.source_hip), add(leg.source_toe);
  for (const auto& j : map.floor_joints) add(j);
  for (const auto& [a, t] : map.feet) add(a), add(t);
  return joints;
}

int MappedSourceJoint(const mocap::Clip& clip, const SkeletonMap& map, const std::string& name) {
  int j = mocap::FindJoint(clip.skeleton, name);
  if (j < 0) {
    throw core::FormatError("map '" + map.path + "' names joint '" + name + "', which the skeleton of '" + clip.source +
                                "' lacks",
                            "list the file's joints with: csi-inspect " + clip.source);
  }
  return j;
}

SkeletonMap LoadSkeletonMap(const std::string& path) {
  return core::YamlGuard(path, kHint, [&] { return LoadSkeletonMapUnguarded(path); });
}

}  // namespace csi::motion
