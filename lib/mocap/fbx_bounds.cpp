#include "mocap/fbx_bounds.h"

#include <cstdint>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/nesting.h"

namespace csi::mocap {

namespace {

constexpr char kBinaryMagic[] = "Kaydara FBX Binary  ";  // then NUL, 0x1A, 0x00, uint32 version
constexpr size_t kBinaryHeader = 27;

class BinaryWalk {
 public:
  BinaryWalk(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {
    if (bytes.size() < kBinaryHeader) Fail(0, "the header is cut short");
    const uint32_t version = Read<uint32_t>(23);
    wide_ = version >= 7500;  // FBX 7.5 widened the record header's three fields to 64 bits
  }

  void Nodes(uint64_t begin, uint64_t end, int depth) {
    if (depth > core::kMaxTextNesting) {
      Fail(begin, "nodes nest " + std::to_string(depth) + " deep (more than " + std::to_string(core::kMaxTextNesting) + ")");
    }
    uint64_t at = begin;
    while (at < end) {
      const uint64_t field = wide_ ? 8 : 4, header = 3 * field + 1;
      if (end - at < header) Fail(at, "a node record is cut short");
      const uint64_t record_end = Field(at), properties = Field(at + field), list_length = Field(at + 2 * field);
      const uint64_t name_length = static_cast<uint8_t>(bytes_[at + 3 * field]);
      if (record_end == 0) return;  // the null record that closes a node list
      const uint64_t list_begin = at + header + name_length;
      if (record_end <= at || record_end > end || list_begin > record_end || list_length > record_end - list_begin) {
        Fail(at, "a node record claims to end at " + std::to_string(record_end) + " (its list of " +
                     std::to_string(list_length) + " property bytes after byte " + std::to_string(list_begin) +
                     ") outside its parent, which ends at " + std::to_string(end));
      }
      const uint64_t list_end = list_begin + list_length;
      uint64_t p = list_begin;
      for (uint64_t k = 0; k < properties; ++k) p = Property(p, list_end);
      if (p != list_end) {
        Fail(list_begin, "a property list of " + std::to_string(list_length) + " bytes holds " + std::to_string(p - list_begin));
      }
      if (list_end < record_end) Nodes(list_end, record_end, depth + 1);
      at = record_end;
    }
  }

  uint64_t Data() const { return kBinaryHeader; }
  uint64_t Size() const { return bytes_.size(); }

 private:
  // One property at p (inside [p, end)); returns where the next one starts.
  uint64_t Property(uint64_t p, uint64_t end) {
    if (p >= end) Fail(p, "a node declares more properties than its list holds");
    const char type = bytes_[p++];
    auto need = [&](uint64_t n) {
      if (end - p < n) Fail(p, std::string("property '") + type + "' needs " + std::to_string(n) + " bytes, " + std::to_string(end - p) + " remain");
      return p + n;
    };
    switch (type) {
      case 'C': return need(1);
      case 'Y': return need(2);
      case 'I': case 'F': return need(4);
      case 'D': case 'L': return need(8);
      case 'S': case 'R': {
        need(4);
        const uint32_t length = Read<uint32_t>(p);
        p += 4;
        return need(length);
      }
      case 'b': case 'i': case 'f': case 'l': case 'd': {
        need(12);
        const uint64_t count = Read<uint32_t>(p), encoding = Read<uint32_t>(p + 4), stored = Read<uint32_t>(p + 8);
        const uint64_t element = type == 'b' ? 1 : (type == 'i' || type == 'f') ? 4 : 8;
        const uint64_t bytes = count * element;  // at most 2^32 x 8: no overflow
        if (encoding == 0 && bytes != stored) {
          Fail(p, "an array of " + std::to_string(count) + " '" + type + "' elements (" + std::to_string(bytes) +
                      " bytes) stores " + std::to_string(stored) + " bytes");
        }
        if (encoding == 1 && static_cast<double>(bytes) > kMaxDeflateRatio * static_cast<double>(stored) + 64) {
          Fail(p, "a compressed array claims " + std::to_string(count) + " '" + type + "' elements (" + std::to_string(bytes) +
                      " bytes) from " + std::to_string(stored) + " compressed bytes, more than deflate expands");
        }
        if (encoding > 1) Fail(p, "an array has encoding " + std::to_string(encoding) + " (0 raw or 1 zlib expected)");
        p += 12;
        return need(stored);
      }
      default:
        Fail(p - 1, "unknown property type " + std::to_string(static_cast<int>(static_cast<unsigned char>(type))));
    }
    return p;  // not reached
  }

  uint64_t Field(uint64_t at) const { return wide_ ? Read<uint64_t>(at) : Read<uint32_t>(at); }

  template <typename T>
  T Read(uint64_t at) const {
    T value;
    std::memcpy(&value, bytes_.data() + at, sizeof(T));  // FBX is little-endian, as every csi host
    return value;
  }

  [[noreturn]] void Fail(uint64_t at, const std::string& what) const {
    throw core::FormatError("'" + path_ + "': damaged binary FBX at byte " + std::to_string(at) + ": " + what,
                            "re-export the file; a truncated or edited FBX cannot be read safely");
  }

  const std::string& bytes_;
  const std::string& path_;
  bool wide_ = false;
};

void CheckAscii(const std::string& bytes, const std::string& path) {
  int depth = 0;
  for (size_t i = 0; i < bytes.size(); ++i) {
    const char c = bytes[i];
    if (c == ';') {  // a comment, to the end of the line
      while (i < bytes.size() && bytes[i] != '\n') ++i;
    } else if (c == '"') {  // a string, which may hold any of the characters below
      while (++i < bytes.size() && bytes[i] != '"') {}
    } else if (c == '{') {
      if (++depth > core::kMaxTextNesting) {
        throw core::FormatError("'" + path + "' nests FBX blocks " + std::to_string(depth) + " deep (more than " +
                                    std::to_string(core::kMaxTextNesting) + ")",
                                "a skeleton FBX nests fewer than 30 blocks deep");
      }
    } else if (c == '}') {
      depth = depth > 0 ? depth - 1 : 0;
    } else if (c == '*' && i + 1 < bytes.size() && bytes[i + 1] >= '0' && bytes[i + 1] <= '9') {
      uint64_t count = 0;
      size_t j = i + 1;
      for (; j < bytes.size() && bytes[j] >= '0' && bytes[j] <= '9'; ++j) {
        count = count > std::numeric_limits<uint64_t>::max() / 10 ? std::numeric_limits<uint64_t>::max() : count * 10 + (bytes[j] - '0');
      }
      if (count > bytes.size()) {
        throw core::FormatError("'" + path + "': an FBX array at byte " + std::to_string(i) + " claims " +
                                    bytes.substr(i + 1, std::min<size_t>(j - i - 1, 24)) + " elements in a file of " +
                                    std::to_string(bytes.size()) + " bytes",
                                "re-export the file; a truncated or edited FBX cannot be read safely");
      }
      i = j - 1;
    }
  }
}

}  // namespace

void CheckFbxBounds(const std::string& bytes, const std::string& path) {
  if (bytes.compare(0, sizeof(kBinaryMagic) - 1, kBinaryMagic) == 0) {
    BinaryWalk walk(bytes, path);
    walk.Nodes(walk.Data(), walk.Size(), 0);
  } else {
    CheckAscii(bytes, path);
  }
}

}  // namespace csi::mocap
