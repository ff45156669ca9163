#include "formats/artifact.h"

#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/json.h"
#include "core/options.h"
#include "formats/contents.h"
#include "formats/schema.h"
#include "formats/zip.h"

namespace csi::formats {
namespace {

constexpr const char* kMetaMember = "meta.json";

nlohmann::json FieldsLayout(const Artifact& artifact) {
  nlohmann::json fields = nlohmann::json::object();
  for (const auto& [name, array] : artifact.arrays()) {
    fields[name] = {{"dtype", DTypeName(array.dtype)}, {"shape", array.shape}};
  }
  return fields;
}

}  // namespace

Artifact::Artifact(const std::string& format) {
  const FormatSchema* schema = FindFormat(format);
  if (!schema) throw core::FailureError("unknown artifact format '" + format + "'");
  format_ = format;
  format_version_ = schema->version;
  const nlohmann::json& invocation = core::Invocation();
  meta_["format"] = format_;
  meta_["format_version"] = format_version_;
  meta_["producer"] = {{"tool", invocation["tool"]},
                       {"version", invocation["version"]},
                       {"git_commit", invocation["git_commit"]}};
  meta_["options"] = invocation["options"];
  meta_["inputs"] = nlohmann::json::array();
}

bool Artifact::Has(const std::string& name) const {
  for (const auto& entry : arrays_)
    if (entry.first == name) return true;
  return false;
}

const Array& Artifact::Get(const std::string& name) const {
  for (const auto& entry : arrays_)
    if (entry.first == name) return entry.second;
  throw core::FormatError((source_.empty() ? std::string("artifact") : source_) + ": no field '" + name + "'",
                          "the file was written by another tool or an incompatible version");
}

void Artifact::Set(const std::string& name, Array array) {
  for (auto& entry : arrays_) {
    if (entry.first == name) {
      entry.second = std::move(array);
      return;
    }
  }
  arrays_.emplace_back(name, std::move(array));
}

void Artifact::AddInput(const std::string& path) {
  meta_["inputs"].push_back({{"path", path}, {"sha256", core::Sha256File(path)}});
}

Artifact ReadNpz(const std::string& path) {
  std::string bytes = core::ReadFile(path);
  Artifact artifact;
  artifact.source_ = path;
  for (ZipMember& member : ReadZip(bytes, path)) {
    if (member.name == kMetaMember) {
      artifact.meta_ = core::ParseJson(member.data, path + ": meta.json");
      if (!artifact.meta_.is_object()) throw core::FormatError(path + ": meta.json is not a JSON object");
      continue;
    }
    std::string name = member.name;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".npy") == 0) name.resize(name.size() - 4);
    artifact.arrays_.emplace_back(name, DecodeNpy(member.data, path + ":" + member.name));
  }
  if (artifact.meta_.contains("format") && artifact.meta_["format"].is_string()) {
    artifact.format_ = artifact.meta_["format"];
  }
  if (artifact.meta_.contains("format_version")) {
    if (!artifact.meta_["format_version"].is_number_integer()) {
      throw core::FormatError(path + ": format_version must be an integer, got " +
                              artifact.meta_["format_version"].dump());
    }
    artifact.format_version_ = artifact.meta_["format_version"];
  }
  return artifact;
}

Artifact ReadArtifact(const std::string& path, const std::string& expected_format) {
  Artifact artifact = ReadNpz(path);
  if (artifact.meta().empty()) {
    throw core::FormatError(path + ": no meta.json member, not a csi artifact",
                            "csi-inspect prints plain .npz files; stages need files written by csi tools");
  }
  if (!expected_format.empty() && artifact.format() != expected_format) {
    throw core::FormatError(path + ": is a '" + artifact.format() + "' artifact, expected '" + expected_format + "'");
  }
  const FormatSchema* schema = FindFormat(artifact.format());
  if (!schema) throw core::FormatError(path + ": unknown format '" + artifact.format() + "'");
  if (artifact.format_version() > schema->version) {
    throw core::FormatError(path + ": " + artifact.format() + " format_version " +
                                std::to_string(artifact.format_version()) + " is newer than this build reads (" +
                                std::to_string(schema->version) + ")",
                            "update csi, or write the file again with this version");
  }
  if (artifact.format_version() < 1) {
    throw core::FormatError(path + ": format_version " + std::to_string(artifact.format_version()) + " is invalid");
  }
  std::vector<std::string> problems = ValidateArtifact(artifact);
  if (!problems.empty()) {
    throw core::FormatError(path + ": " + problems.front() +
                                (problems.size() > 1 ? " (and " + std::to_string(problems.size() - 1) + " more)" : ""),
                            "run 'csi-inspect --validate " + path + "' for the full list");
  }
  return artifact;
}

std::vector<std::string> ValidateArtifact(const Artifact& artifact) {
  std::vector<std::string> problems;
  const nlohmann::json& meta = artifact.meta();
  for (const char* key : {"format", "format_version", "producer"}) {
    if (!meta.contains(key)) problems.push_back(std::string("meta.json lacks '") + key + "'");
  }
  const FormatSchema* schema = FindFormat(artifact.format());
  if (!schema) {
    problems.push_back("unknown format '" + artifact.format() + "'");
    return problems;
  }
  if (artifact.format_version() > schema->version) {
    problems.push_back("format_version " + std::to_string(artifact.format_version()) + " is newer than " +
                       std::to_string(schema->version));
  }
  std::map<std::string, int64_t> sizes;
  auto bind = [&](const std::string& symbol, int64_t size, const std::string& where) {
    auto [it, inserted] = sizes.emplace(symbol, size);
    if (!inserted && it->second != size) {
      problems.push_back("dimension " + symbol + " is " + std::to_string(size) + " in " + where + " but " +
                         std::to_string(it->second) + " elsewhere");
    }
  };
  for (const std::string& key : schema->required_meta) {
    if (!meta.contains(key)) problems.push_back("meta.json lacks '" + key + "'");
  }
  for (const MetaDim& dim : schema->meta_dims) {
    if (meta.contains(dim.meta_key) && meta[dim.meta_key].is_array()) {
      bind(dim.symbol, static_cast<int64_t>(meta[dim.meta_key].size()), "meta " + dim.meta_key);
    }
  }
  for (const FieldSpec& field : schema->fields) {
    if (!artifact.Has(field.name)) {
      problems.push_back("missing field '" + field.name + "'");
      continue;
    }
    const Array& array = artifact.Get(field.name);
    if (array.dtype != field.dtype) {
      problems.push_back("field '" + field.name + "' has dtype " + DTypeName(array.dtype) + ", expected " +
                         DTypeName(field.dtype));
    }
    if (array.rank() != static_cast<int>(field.dims.size())) {
      problems.push_back("field '" + field.name + "' has shape " + array.ShapeString() + ", expected rank " +
                         std::to_string(field.dims.size()));
      continue;
    }
    for (size_t d = 0; d < field.dims.size(); ++d) {
      const std::string& dim = field.dims[d];
      if (std::isdigit(static_cast<unsigned char>(dim[0]))) {
        if (array.shape[d] != std::stoll(dim)) {
          problems.push_back("field '" + field.name + "' has shape " + array.ShapeString() + ", axis " +
                             std::to_string(d) + " must be " + dim);
        }
      } else {
        bind(dim, array.shape[d], "field '" + field.name + "'");
      }
    }
  }
  if (meta.contains("fields") && meta["fields"] != FieldsLayout(artifact)) {
    problems.push_back("meta.json 'fields' layout disagrees with the stored arrays");
  }
  // The values only once the layout holds: their checks index by it.
  if (problems.empty()) problems = ValidateContents(artifact);
  return problems;
}

void WriteArtifact(const std::string& path, Artifact& artifact, bool compress) {
  artifact.meta()["fields"] = FieldsLayout(artifact);
  std::vector<std::string> problems = ValidateArtifact(artifact);
  if (!problems.empty()) {
    throw core::FailureError("refusing to write an invalid " + artifact.format() + " artifact '" + path +
                             "': " + problems.front());
  }
  std::vector<ZipMember> members;
  for (const auto& [name, array] : artifact.arrays()) members.push_back({name + ".npy", EncodeNpy(array)});
  members.push_back({kMetaMember, artifact.meta().dump(2)});
  core::WriteFileAtomically(path, WriteZip(members, compress));
}

}  // namespace csi::formats
