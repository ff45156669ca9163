#include "core/yaml_util.h"

#include "core/atomic_file.h"

#include <map>

namespace csi::core {

YAML::Node LoadYamlFile(const std::string& path, const std::string& hint) {
  std::string text = ReadFile(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    YamlError(path, e.mark.is_null() ? 0 : e.mark.line + 1, std::string("not valid YAML: ") + e.msg, hint);
  }
  if (auto repeated = FindRepeatedKey(root)) {
    const auto& [repeat, first] = *repeated;
    YamlError(path, YamlLine(repeat),
              "key '" + repeat.Scalar() + "' appears twice in one map (first at line " + std::to_string(YamlLine(first)) + ")",
              "keep one of them");
  }
  return root;
}

std::optional<std::pair<YAML::Node, YAML::Node>> FindRepeatedKey(const YAML::Node& node) {
  if (node.IsSequence()) {
    for (const auto& element : node) {
      if (auto found = FindRepeatedKey(element)) return found;
    }
  } else if (node.IsMap()) {
    std::map<std::string, YAML::Node> seen;
    for (const auto& entry : node) {
      if (entry.first.IsScalar()) {
        auto [at, fresh] = seen.emplace(entry.first.Scalar(), entry.first);
        if (!fresh) return std::make_pair(entry.first, at->second);
      }
      if (auto found = FindRepeatedKey(entry.second)) return found;
    }
  }
  return std::nullopt;
}

void YamlError(const std::string& path, int line, const std::string& what, const std::string& hint) {
  throw FormatError(path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what, hint);
}

void YamlCheckKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& where,
                   const std::string& path, const std::string& hint) {
  if (!node.IsMap()) YamlError(path, YamlLine(node), where + " must be a map", hint);
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) YamlError(path, YamlLine(entry.first), "a key in " + where + " is not a name", hint);
    std::string key = entry.first.as<std::string>();
    if (!allowed.count(key)) YamlError(path, YamlLine(entry.first), "unknown key '" + key + "' in " + where, hint);
  }
}

}  // namespace csi::core
