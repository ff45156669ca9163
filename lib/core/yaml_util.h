// Typed reads of YAML maps (robot yamls, skeleton maps, manifests) whose errors name the file,
// the line, the key and a hint: one FormatError (exit 4) shape for every configuration file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <utility>
#include <string>

#include "core/error.h"

namespace csi::core {

// Reads and parses a YAML file: InputError when unreadable, FormatError when not YAML or when a
// map repeats a key (yaml-cpp keeps both and a lookup sees only the first, so the second value,
// often the one a user just edited, would be ignored without a word).
YAML::Node LoadYamlFile(const std::string& path, const std::string& hint);

// The first map key of `node`'s tree that repeats an earlier key of its map, as (the repeat,
// the first); none when every map's keys are unique.
std::optional<std::pair<YAML::Node, YAML::Node>> FindRepeatedKey(const YAML::Node& node);

// `path:line: what` as a FormatError with `hint`; line 0 leaves it out.
[[noreturn]] void YamlError(const std::string& path, int line, const std::string& what, const std::string& hint);

// The 1-based line of a node (0 when unknown).
inline int YamlLine(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }

// node[key] as T, `fallback` when absent; a value of the wrong type is a FormatError.
template <typename T>
T YamlGet(const YAML::Node& node, const std::string& key, const T& fallback, const std::string& path,
          const std::string& hint) {
  if (!node[key]) return fallback;
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception&) {
    YamlError(path, YamlLine(node[key]), "key '" + key + "' has a value of the wrong type: " + YAML::Dump(node[key]), hint);
  }
}

// Runs `read`, a loader walking the parsed file `path`: a YAML::Exception it lets through (a
// value of a kind no check expected, e.g. a list where a name belongs) becomes a FormatError
// naming the file and line instead of escaping as yaml-cpp's bare "bad conversion".
template <typename Read>
auto YamlGuard(const std::string& path, const std::string& hint, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    YamlError(path, e.mark.is_null() ? 0 : e.mark.line + 1, "unexpected value: " + e.msg, hint);
  }
}

// Every key of the map `node` is in `allowed`; `where` names the map in the message.
void YamlCheckKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& where,
                   const std::string& path, const std::string& hint);

}  // namespace csi::core
