// Content hashes recorded as the inputs of every artifact.
#pragma once

#include <string>
#include <string_view>

namespace csi::core {

// Lower-case hex SHA-256 of bytes / of a file's contents (InputError when unreadable).
std::string Sha256Hex(std::string_view bytes);
std::string Sha256File(const std::string& path);

}  // namespace csi::core
