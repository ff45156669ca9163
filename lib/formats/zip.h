// ZIP archives as NumPy's .npz uses them: stored or deflated members, zip64 on read.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace csi::formats {

struct ZipMember {
  std::string name;
  std::string data;
};

// Parses a whole archive held in memory; checks every member's CRC-32. Throws FormatError
// (exit 4) on anything malformed or truncated, naming `name_for_errors`.
std::vector<ZipMember> ReadZip(const std::string& archive, const std::string& name_for_errors);

// Builds an archive; `deflate` chooses raw-deflate members (numpy.savez_compressed) over stored.
// Timestamps are fixed (1980-01-01) so equal inputs give byte-equal files.
std::string WriteZip(const std::vector<ZipMember>& members, bool deflate);

}  // namespace csi::formats
