#include "skills/manifest.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/yaml_util.h"
#include "motion/spacetime_ik.h"

namespace csi::skills {
namespace fs = std::filesystem;
namespace {

constexpr const char* kHint = "see data/skills/demo_h1.yaml for a complete manifest";

[[noreturn]] void Bad(const std::string& path, int line, const std::string& what) {
  core::YamlError(path, line, what, kHint);
}

template <typename T>
T Get(const YAML::Node& node, const std::string& key, const T& fallback, const std::string& path) {
  return core::YamlGet<T>(node, key, fallback, path, kHint);
}

// Captions are words (the language stage matches them against commands): a caption with no
// letter (`captions: 5`, `captions: [.nan]`, an empty string) is a mistake, not a description.
std::vector<std::string> Captions(const YAML::Node& node, const std::string& key, const std::string& path) {
  if (!node[key]) return {};
  const YAML::Node value = node[key];
  std::vector<YAML::Node> items;
  if (value.IsSequence()) {
    for (const auto& item : value) items.push_back(item);
  } else {
    items.push_back(value);
  }
  std::vector<std::string> captions;
  for (const YAML::Node& item : items) {
    if (!item.IsScalar()) Bad(path, core::YamlLine(item), "a caption must be text, got: " + YAML::Dump(item).substr(0, 80));
    const std::string caption = item.Scalar();
    double number = 0;
    const bool plain_number = item.Tag() == "?" && YAML::convert<double>::decode(item, number);
    if (plain_number || std::none_of(caption.begin(), caption.end(), [](unsigned char c) { return std::isalpha(c) || c >= 0x80; })) {
      Bad(path, core::YamlLine(item), "caption '" + caption + "' holds no word: captions describe the skill in words");
    }
    captions.push_back(caption);
  }
  return captions;
}

}  // namespace

namespace {

// The walk over the parsed file; the public loader below guards it (core::YamlGuard).
Manifest LoadManifestUnguarded(const std::string& path, const std::string& data_dir) {
  YAML::Node root = core::LoadYamlFile(path, kHint);
  if (!root.IsMap()) Bad(path, 0, "a manifest is a map with robot, fps and clips");
  for (const auto& entry : root) {
    std::string key = entry.first.as<std::string>();
    if (key != "robot" && key != "fps" && key != "clips") Bad(path, entry.first.Mark().line + 1, "unknown key '" + key + "'");
  }
  fs::path dir = fs::path(path).parent_path();
  auto resolve = [&](std::string p) {
    for (size_t at; (at = p.find("{data_dir}")) != std::string::npos;) p.replace(at, 10, data_dir);
    return fs::path(p).is_absolute() ? p : (dir / p).lexically_normal().string();
  };
  Manifest manifest;
  manifest.path = path;
  std::string robot = Get<std::string>(root, "robot", "", path);
  if (robot.empty()) Bad(path, 0, "missing key 'robot' (the robot yaml the dataset is for)");
  manifest.robot = resolve(robot);
  manifest.fps = Get<double>(root, "fps", 50.0, path);
  if (!(manifest.fps > 0 && manifest.fps <= 1000)) Bad(path, 0, "fps " + std::to_string(manifest.fps) + " is out of range");
  if (!root["clips"] || !root["clips"].IsSequence() || root["clips"].size() == 0) {
    Bad(path, 0, "the manifest lists no clips");
  }
  const std::set<std::string> keys = {"name", "source", "map", "asf", "start", "end", "start_frame", "end_frame", "reverse", "amc_fps",
                                      "label", "captions", "loop", "mirror", "accept_quality_warnings",
                                      "contact_height", "contact_speed"};
  for (const auto& node : root["clips"]) {
    ManifestEntry e;
    e.line = node.Mark().line + 1;
    if (!node.IsMap()) Bad(path, e.line, "a clip entry must be a map");
    for (const auto& kv : node) {
      if (!keys.count(kv.first.as<std::string>())) Bad(path, e.line, "unknown key '" + kv.first.as<std::string>() + "'");
    }
    std::string source = Get<std::string>(node, "source", "", path);
    if (source.empty()) Bad(path, e.line, "a clip needs 'source'");
    e.source = resolve(source);
    e.name = Get<std::string>(node, "name", fs::path(source).stem().string(), path);
    std::string map = Get<std::string>(node, "map", "", path);
    if (!map.empty()) e.map = map == "auto" ? map : resolve(map);
    e.accept_quality_warnings = Get<bool>(node, "accept_quality_warnings", false, path);
    std::string asf = Get<std::string>(node, "asf", "", path);
    if (!asf.empty()) e.asf = resolve(asf);
    e.amc_fps = Get<double>(node, "amc_fps", 0.0, path);
    if (e.amc_fps < 0) Bad(path, e.line, "amc_fps must be positive");
    motion::SpacetimeOptions contact;
    e.contact_height = Get<double>(node, "contact_height", 0.0, path);
    e.contact_speed = Get<double>(node, "contact_speed", 0.0, path);
    if (node["contact_height"]) contact.contact_height = e.contact_height;
    if (node["contact_speed"]) contact.contact_speed = e.contact_speed;
    const std::string problem = motion::ContactThresholdProblem(contact);
    if (!problem.empty()) Bad(path, e.line, problem);
    e.start_s = Get<double>(node, "start", 0.0, path);
    e.end_s = Get<double>(node, "end", -1.0, path);
    e.start_frame = Get<int>(node, "start_frame", -1, path);
    e.end_frame = Get<int>(node, "end_frame", -1, path);
    if ((node["start_frame"] && e.start_frame < 0) || (node["end_frame"] && e.end_frame <= std::max(0, e.start_frame))) {
      Bad(path, e.line, "crop frames [" + std::to_string(e.start_frame) + ", " + std::to_string(e.end_frame) +
                            ") are negative or empty");
    }
    if ((node["start"] || node["end"]) && (node["start_frame"] || node["end_frame"])) {
      Bad(path, e.line, "give the crop in seconds (start/end) or frames (start_frame/end_frame), not both");
    }
    if (e.start_s < 0 || (e.end_s >= 0 && e.end_s <= e.start_s)) {
      Bad(path, e.line, "crop [" + std::to_string(e.start_s) + ", " + std::to_string(e.end_s) + "] s is empty or negative");
    }
    e.reverse = Get<bool>(node, "reverse", false, path);
    if (node["label"] && (!node["label"].IsScalar() || node["label"].IsNull())) {
      Bad(path, e.line, "clip '" + e.name + "' label is not a name");
    }
    e.label = Get<std::string>(node, "label", "", path);
    if (e.label.empty()) Bad(path, e.line, "clip '" + e.name + "' has no label");
    e.captions = Captions(node, "captions", path);
    e.loop = Get<bool>(node, "loop", false, path);
    if (node["mirror"]) {
      const YAML::Node mirror = node["mirror"];
      if (!mirror.IsMap() || !mirror["label"]) Bad(path, e.line, "mirror needs a 'label' (and captions)");
      e.mirror_label = mirror["label"].as<std::string>();
      e.mirror_captions = Captions(mirror, "captions", path);
      if (e.mirror_label == e.label) Bad(path, e.line, "the mirrored copy needs another label than '" + e.label + "'");
    }
    manifest.clips.push_back(e);
  }
  return manifest;
}

}  // namespace

Manifest LoadManifest(const std::string& path, const std::string& data_dir) {
  return core::YamlGuard(path, kHint, [&] { return LoadManifestUnguarded(path, data_dir); });
}

}  // namespace csi::skills
