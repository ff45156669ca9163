// A csi artifact: an .npz of named arrays plus a `meta.json` member (header and format keys).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "formats/array.h"

namespace csi::formats {

// meta.json holds: format, format_version, producer {tool, version, git_commit}, options,
// inputs [{path, sha256}], fields {name: {dtype, shape}}, and the format's own keys.
class Artifact {
 public:
  Artifact() = default;
  // A new artifact of a known format at its current version, producer and options taken
  // from the running tool (core::Invocation()).
  explicit Artifact(const std::string& format);

  const std::string& format() const { return format_; }
  int format_version() const { return format_version_; }
  nlohmann::json& meta() { return meta_; }
  const nlohmann::json& meta() const { return meta_; }

  const std::vector<std::pair<std::string, Array>>& arrays() const { return arrays_; }
  bool Has(const std::string& name) const;
  // Throws FormatError naming the artifact and the missing field.
  const Array& Get(const std::string& name) const;
  void Set(const std::string& name, Array array);

  // Records an input file and its SHA-256 (InputError when unreadable).
  void AddInput(const std::string& path);

  // Set by ReadArtifact for messages ("walk.npz: ...").
  const std::string& source() const { return source_; }

 private:
  friend Artifact ReadNpz(const std::string& path);
  std::string format_;
  int format_version_ = 0;
  nlohmann::json meta_ = nlohmann::json::object();
  std::vector<std::pair<std::string, Array>> arrays_;
  std::string source_;
};

// Reads any .npz (ours or numpy's): meta.json is optional here; every other member must be
// a .npy array. Throws InputError (missing file, exit 3) or FormatError (corrupt, exit 4).
Artifact ReadNpz(const std::string& path);

// Reads a csi artifact: meta.json required, format_version not newer than this build, and,
// when `expected_format` is given, of that format; the contents must pass ValidateArtifact.
Artifact ReadArtifact(const std::string& path, const std::string& expected_format = "");

// Problems of an artifact against its format's field table (missing or mistyped fields,
// inconsistent dimensions, missing meta keys, a fields layout that disagrees with the data).
std::vector<std::string> ValidateArtifact(const Artifact& artifact);

// Validates, fills the fields layout and writes atomically; `compress` deflates members.
void WriteArtifact(const std::string& path, Artifact& artifact, bool compress = true);

}  // namespace csi::formats
