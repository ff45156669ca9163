#include "motion/map_choice.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "mocap/joint_names.h"

namespace csi::motion {
namespace fs = std::filesystem;
namespace {

std::string MapsDirectory() {
  if (fs::is_directory("data/maps")) return "data/maps";
  return std::string(CSI_SOURCE_DIR) + "/data/maps";
}

std::vector<SkeletonMap> ShippedMaps() {
  std::vector<SkeletonMap> maps;
  for (const auto& path : ShippedMapPaths()) maps.push_back(LoadSkeletonMap(path));
  return maps;
}

// Fitting maps first, the most joints named first, then by name.
void SortBySpecificity(std::vector<SkeletonMap>* maps) {
  std::stable_sort(maps->begin(), maps->end(), [](const SkeletonMap& a, const SkeletonMap& b) {
    size_t na = SourceJoints(a).size(), nb = SourceJoints(b).size();
    return na != nb ? na > nb : a.name < b.name;
  });
}

}  // namespace

std::vector<std::string> ShippedMapPaths() {
  std::vector<std::string> paths;
  const std::string dir = MapsDirectory();
  if (!fs::is_directory(dir)) return paths;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::vector<std::string> MissingJoints(const SkeletonMap& map, const mocap::Skeleton& skeleton) {
  std::vector<std::string> missing;
  for (const auto& name : SourceJoints(map)) {
    if (mocap::FindJoint(skeleton, name) < 0) missing.push_back(name);
  }
  return missing;
}

SkeletonMap ChooseMap(const mocap::Skeleton& skeleton, const std::string& robot, const std::string& source) {
  std::vector<SkeletonMap> maps = ShippedMaps(), fitting;
  SortBySpecificity(&maps);
  std::string tried;
  for (const auto& map : maps) {
    if (map.robot != robot) continue;
    std::vector<std::string> missing = MissingJoints(map, skeleton);
    if (missing.empty()) {
      fitting.push_back(map);
      continue;
    }
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 4; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 4) list += ", ... (" + std::to_string(missing.size()) + " in all)";
    tried += (tried.empty() ? "" : "; ") + map.family + " (lacks " + list + ")";
  }
  if (fitting.empty()) {
    if (tried.empty()) {
      throw core::FormatError("no shipped skeleton map is written for robot '" + robot + "' (in " + MapsDirectory() + ")",
                              "write one after data/maps/cmu_cgspeed_bvh_h1.yaml and pass it with --map");
    }
    throw core::FormatError("no shipped skeleton map for robot '" + robot + "' fits '" + source + "': " + tried,
                            "list its joints with csi-inspect " + source + ", then pass a map with --map");
  }
  for (size_t i = 1; i < fitting.size(); ++i) {
    core::LogInfo("map '", fitting[i].name, "' fits '", source, "' too; '", fitting[0].name, "' names more joints");
  }
  return fitting.front();
}

std::vector<std::string> FittingFamilies(const mocap::Skeleton& skeleton) {
  std::vector<SkeletonMap> maps = ShippedMaps();
  SortBySpecificity(&maps);
  std::vector<std::string> families;
  for (const auto& map : maps) {
    if (MissingJoints(map, skeleton).empty() &&
        std::find(families.begin(), families.end(), map.family) == families.end()) {
      families.push_back(map.family);
    }
  }
  return families;
}

bool AnyFittingMap(const mocap::Skeleton& skeleton, SkeletonMap* map) {
  std::vector<SkeletonMap> maps = ShippedMaps();
  SortBySpecificity(&maps);
  for (const auto& m : maps) {
    if (MissingJoints(m, skeleton).empty()) {
      *map = m;
      return true;
    }
  }
  return false;
}

}  // namespace csi::motion
