#include "formats/zip.h"

#include <zlib.h>

#include <cstdint>

#include "core/error.h"

namespace csi::formats {
namespace {

constexpr uint32_t kLocalHeader = 0x04034b50;
constexpr uint32_t kCentralHeader = 0x02014b50;
constexpr uint32_t kEndOfCentral = 0x06054b50;
constexpr uint32_t kZip64EndOfCentral = 0x06064b50;
constexpr uint32_t kZip64Locator = 0x07064b50;

// Bounds-checked little-endian reads over the archive.
class Reader {
 public:
  Reader(const std::string& data, const std::string& name) : data_(data), name_(name) {}
  uint64_t Read(size_t at, int bytes) const {
    if (at + bytes > data_.size() || at + bytes < at) Fail("truncated archive");
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(data_[at + i])) << (8 * i);
    return v;
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw core::FormatError(name_ + ": " + what, "the file is corrupt or not an .npz; write it again");
  }
  size_t size() const { return data_.size(); }

 private:
  const std::string& data_;
  const std::string& name_;
};

std::string Inflate(const char* data, size_t size, size_t expected, const Reader& r) {
  std::string out(expected, '\0');
  z_stream stream{};
  if (inflateInit2(&stream, -MAX_WBITS) != Z_OK) r.Fail("zlib init failed");
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
  stream.avail_in = static_cast<uInt>(size);
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(expected);
  int rc = inflate(&stream, Z_FINISH);
  size_t produced = stream.total_out;
  inflateEnd(&stream);
  if (rc != Z_STREAM_END || produced != expected) r.Fail("corrupt deflate data");
  return out;
}

std::string Deflate(const std::string& data) {
  z_stream stream{};
  deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&stream, data.size()), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  stream.avail_in = static_cast<uInt>(data.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  int rc = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (rc != Z_STREAM_END) throw core::FailureError("zlib deflate failed");
  return out;
}

void Put(std::string& out, uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((value >> (8 * i)) & 0xff);
}

}  // namespace

std::vector<ZipMember> ReadZip(const std::string& archive, const std::string& name) {
  Reader r(archive, name);
  if (archive.size() < 22) r.Fail("too short for a zip archive (" + std::to_string(archive.size()) + " bytes)");
  // The end-of-central-directory record sits in the last 22 + 65535 (comment) bytes.
  size_t eocd = std::string::npos;
  size_t lowest = archive.size() > 22 + 65535 ? archive.size() - 22 - 65535 : 0;
  for (size_t at = archive.size() - 22 + 1; at-- > lowest;) {
    if (r.Read(at, 4) == kEndOfCentral) {
      eocd = at;
      break;
    }
  }
  if (eocd == std::string::npos) r.Fail("no zip end-of-central-directory record (truncated?)");
  uint64_t count = r.Read(eocd + 10, 2);
  uint64_t cd_offset = r.Read(eocd + 16, 4);
  if ((count == 0xffff || cd_offset == 0xffffffff) && eocd >= 20 && r.Read(eocd - 20, 4) == kZip64Locator) {
    uint64_t z64 = r.Read(eocd - 20 + 8, 8);
    if (r.Read(z64, 4) != kZip64EndOfCentral) r.Fail("bad zip64 end record");
    count = r.Read(z64 + 32, 8);
    cd_offset = r.Read(z64 + 48, 8);
  }
  std::vector<ZipMember> members;
  size_t at = cd_offset;
  for (uint64_t i = 0; i < count; ++i) {
    if (r.Read(at, 4) != kCentralHeader) r.Fail("bad central directory entry " + std::to_string(i));
    uint64_t flags = r.Read(at + 8, 2);
    uint64_t method = r.Read(at + 10, 2);
    uint32_t crc = static_cast<uint32_t>(r.Read(at + 16, 4));
    uint64_t compressed = r.Read(at + 20, 4);
    uint64_t uncompressed = r.Read(at + 24, 4);
    uint64_t name_length = r.Read(at + 28, 2);
    uint64_t extra_length = r.Read(at + 30, 2);
    uint64_t comment_length = r.Read(at + 32, 2);
    uint64_t local = r.Read(at + 42, 4);
    if (at + 46 + name_length > archive.size()) r.Fail("truncated central directory");
    ZipMember member;
    member.name = archive.substr(at + 46, name_length);
    // Zip64 extra field: the 0xffffffff fields follow in order uncompressed, compressed, offset.
    size_t extra = at + 46 + name_length, extra_end = extra + extra_length;
    while (extra + 4 <= extra_end) {
      uint64_t id = r.Read(extra, 2), size = r.Read(extra + 2, 2);
      if (id == 0x0001) {
        size_t p = extra + 4;
        if (uncompressed == 0xffffffff) { uncompressed = r.Read(p, 8); p += 8; }
        if (compressed == 0xffffffff) { compressed = r.Read(p, 8); p += 8; }
        if (local == 0xffffffff) { local = r.Read(p, 8); }
      }
      extra += 4 + size;
    }
    if (flags & 1) r.Fail("member '" + member.name + "' is encrypted");
    if (r.Read(local, 4) != kLocalHeader) r.Fail("bad local header of '" + member.name + "'");
    size_t data_at = local + 30 + r.Read(local + 26, 2) + r.Read(local + 28, 2);
    if (data_at + compressed > archive.size() || data_at + compressed < data_at) {
      r.Fail("member '" + member.name + "' is truncated");
    }
    if (method == 0) {
      if (compressed != uncompressed) r.Fail("stored member '" + member.name + "' has inconsistent sizes");
      member.data = archive.substr(data_at, compressed);
    } else if (method == 8) {
      // Deflate cannot expand data more than 1032-fold: a larger claim is corruption, and
      // trusting it would allocate gigabytes.
      if (uncompressed > 1032 * compressed + 1024) r.Fail("member '" + member.name + "' claims an impossible size");
      member.data = Inflate(archive.data() + data_at, compressed, uncompressed, r);
    } else {
      r.Fail("member '" + member.name + "' uses unsupported compression method " + std::to_string(method));
    }
    uint32_t actual = static_cast<uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(member.data.data()), static_cast<uInt>(member.data.size())));
    if (actual != crc) r.Fail("CRC mismatch in member '" + member.name + "'");
    members.push_back(std::move(member));
    at += 46 + name_length + extra_length + comment_length;
  }
  return members;
}

std::string WriteZip(const std::vector<ZipMember>& members, bool deflate) {
  constexpr uint16_t kDosTime = 0, kDosDate = (0 << 9) | (1 << 5) | 1;  // 1980-01-01 00:00
  std::string out, central;
  for (const ZipMember& m : members) {
    uint32_t crc = static_cast<uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(m.data.data()), static_cast<uInt>(m.data.size())));
    std::string payload = deflate ? Deflate(m.data) : m.data;
    if (payload.size() >= 0xffffffffu || m.data.size() >= 0xffffffffu || out.size() >= 0xffffffffu) {
      throw core::FailureError("member '" + m.name + "' exceeds 4 GiB; zip64 writing is not supported",
                               "split the output into several files");
    }
    uint16_t method = deflate ? 8 : 0;
    size_t local_offset = out.size();
    Put(out, kLocalHeader, 4);
    Put(out, 20, 2);  // version needed
    Put(out, 0, 2);   // flags
    Put(out, method, 2);
    Put(out, kDosTime, 2);
    Put(out, kDosDate, 2);
    Put(out, crc, 4);
    Put(out, payload.size(), 4);
    Put(out, m.data.size(), 4);
    Put(out, m.name.size(), 2);
    Put(out, 0, 2);
    out += m.name;
    out += payload;

    Put(central, kCentralHeader, 4);
    Put(central, 20, 2);  // made by
    Put(central, 20, 2);  // needed
    Put(central, 0, 2);
    Put(central, method, 2);
    Put(central, kDosTime, 2);
    Put(central, kDosDate, 2);
    Put(central, crc, 4);
    Put(central, payload.size(), 4);
    Put(central, m.data.size(), 4);
    Put(central, m.name.size(), 2);
    Put(central, 0, 2);  // extra
    Put(central, 0, 2);  // comment
    Put(central, 0, 2);  // disk
    Put(central, 0, 2);  // internal attributes
    Put(central, 0, 4);  // external attributes
    Put(central, local_offset, 4);
    central += m.name;
  }
  size_t cd_offset = out.size();
  out += central;
  Put(out, kEndOfCentral, 4);
  Put(out, 0, 2);
  Put(out, 0, 2);
  Put(out, members.size(), 2);
  Put(out, members.size(), 2);
  Put(out, central.size(), 4);
  Put(out, cd_offset, 4);
  Put(out, 0, 2);
  return out;
}

}  // namespace csi::formats
