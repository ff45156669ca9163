// The field tables of every artifact format (mirrored in lib/formats/README.md).
#pragma once

#include <string>
#include <vector>

#include "formats/array.h"

namespace csi::formats {

struct FieldSpec {
  std::string name;
  DType dtype;
  // Symbolic or literal dimensions: {"T", "nq"}, {"T", "3"}; a symbol must take one size
  // across all fields of an artifact.
  std::vector<std::string> dims;
  std::string description;
};

// A dimension whose size is the length of a list in meta.json (nq = len(joint_names)).
struct MetaDim {
  std::string symbol;
  std::string meta_key;
};

struct FormatSchema {
  std::string name;
  int version;  // the newest version this build reads and writes
  std::string description;
  std::vector<FieldSpec> fields;
  std::vector<std::string> required_meta;
  std::vector<MetaDim> meta_dims;
};

const std::vector<FormatSchema>& KnownFormats();
// nullptr when `name` is not a format this build knows.
const FormatSchema* FindFormat(const std::string& name);

}  // namespace csi::formats
