// What an artifact's values must satisfy beyond its layout (schema.h): indices inside the arrays
// they index, labels inside the label table, finite numbers where physics or statistics follow,
// meta keys of the type readers take them as. One place per artifact kind, so that
// `csi-inspect --validate` and every tool that reads the file (ReadArtifact) refuse the same
// damaged files, with the offending value named, before any of them indexes with it.
#pragma once

#include <string>
#include <vector>

namespace csi::formats {

class Artifact;

// The problems of `artifact`'s contents, one line each (empty: fine). Assumes the layout
// already checked: every field present with its schema's dtype and dimensions.
std::vector<std::string> ValidateContents(const Artifact& artifact);

}  // namespace csi::formats
