// The sizes an FBX file declares, checked against the file before assimp reads it. Assimp's FBX
// reader believes them: a binary array property's element count becomes one allocation (a
// 4-byte change made it take 4.2 GB and 33 s, then exit 0) and an ASCII `*N {` array reserves N
// elements. This walks the file's structure without building anything and refuses what no real
// file holds; assimp then parses only files whose declared sizes fit the bytes present.
#pragma once

#include <string>

namespace csi::mocap {

// The largest expansion zlib's deflate reaches (1032:1): a compressed array claiming more
// elements than its compressed bytes can hold is damaged.
constexpr double kMaxDeflateRatio = 1032.0;

// Binary FBX (the "Kaydara FBX Binary" header): every node record's end offset inside its parent
// and the file, property lists inside their records, nodes nested at most
// core::kMaxTextNesting deep, arrays of a known type and encoding (0 raw, whose byte count must
// be count x element size, or 1 zlib, at most kMaxDeflateRatio x its compressed bytes).
// ASCII FBX: every `*N` array count at most the file's byte count, braces nested at most
// core::kMaxTextNesting deep. Throws core::FormatError naming the file, the offset and the value.
void CheckFbxBounds(const std::string& bytes, const std::string& path);

}  // namespace csi::mocap
