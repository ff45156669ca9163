// FBX files whose declared sizes do not fit their bytes are refused before assimp allocates what
// they claim; every real FBX of the shared data passes.
#include "mocap/fbx_bounds.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mocap/mocap_io.h"
#include "test_util.h"

namespace csi::mocap {
namespace {

template <typename T>
void Append(std::string* out, T value) {
  out->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// A binary FBX 7.4 (32-bit record fields) of nested nodes; `content(out)` writes the property
// bytes of a node and returns their count.
struct BinaryFbx {
  std::string bytes = std::string("Kaydara FBX Binary  \0\x1a\0", 23);
  BinaryFbx() { Append<uint32_t>(&bytes, 7400); }

  // A node named `name` with the given properties (raw bytes, count) and children written by `children`.
  void Node(const std::string& name, const std::string& properties, uint32_t count,
            const std::function<void()>& children = nullptr) {
    const size_t at = bytes.size();
    Append<uint32_t>(&bytes, 0);  // end offset, patched below
    Append<uint32_t>(&bytes, count);
    Append<uint32_t>(&bytes, static_cast<uint32_t>(properties.size()));
    bytes.push_back(static_cast<char>(name.size()));
    bytes += name + properties;
    if (children) {
      children();
      bytes.append(13, '\0');  // the null record closing the child list
    }
    const uint32_t end = static_cast<uint32_t>(bytes.size());
    std::memcpy(&bytes[at], &end, 4);
  }
  std::string Close() const { return bytes + std::string(13, '\0') + "footer"; }
};

// A double array property: count, encoding, stored byte count, then `stored` bytes.
std::string DoubleArray(uint32_t count, uint32_t encoding, uint32_t stored) {
  std::string p = "d";
  Append<uint32_t>(&p, count);
  Append<uint32_t>(&p, encoding);
  Append<uint32_t>(&p, stored);
  p.append(stored, '\0');
  return p;
}

std::string Valid() {
  BinaryFbx fbx;
  std::string name = "S";
  Append<uint32_t>(&name, 5);
  name += "Model";
  fbx.Node("Objects", "", 0, [&] {
    fbx.Node("Model", name + DoubleArray(4, 0, 32), 2);
    fbx.Node("Curve", DoubleArray(1000, 1, 40), 1);  // 8000 bytes from 40 compressed: deflate can
  });
  return fbx.Close();
}

void ExpectRefused(const std::string& bytes, const std::string& says) {
  try {
    CheckFbxBounds(bytes, "x.fbx");
    ADD_FAILURE() << "accepted; expected '" << says << "'";
  } catch (const core::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x.fbx"), std::string::npos) << e.what();
  }
}

TEST(FbxBounds, AWellFormedBinaryFilePasses) { EXPECT_NO_THROW(CheckFbxBounds(Valid(), "x.fbx")); }

TEST(FbxBounds, BinaryArraysClaimingMoreThanTheirBytesAreRefused) {
  BinaryFbx raw;
  raw.Node("Model", DoubleArray(0x20000000, 0, 32), 1);  // 4 GiB claimed, 32 bytes stored
  ExpectRefused(raw.Close(), "an array of 536870912 'd' elements (4294967296 bytes) stores 32 bytes");
  BinaryFbx zipped;
  zipped.Node("Model", DoubleArray(0x20000000, 1, 32), 1);
  ExpectRefused(zipped.Close(), "more than deflate expands");
  BinaryFbx encoded;
  encoded.Node("Model", DoubleArray(4, 7, 32), 1);
  ExpectRefused(encoded.Close(), "encoding 7");
  BinaryFbx overrun;
  overrun.Node("Model", DoubleArray(4, 0, 32), 1);
  overrun.bytes.resize(overrun.bytes.size() - 8);  // the array's last element cut off, the record end kept
  ExpectRefused(overrun.bytes, "outside its parent");
}

TEST(FbxBounds, BinaryRecordsOutsideTheirParentOrTooDeepAreRefused) {
  std::string bytes = Valid();
  const uint32_t beyond = static_cast<uint32_t>(bytes.size() + 1000);
  std::memcpy(&bytes[27], &beyond, 4);  // the first record's end offset
  ExpectRefused(bytes, "claims to end at");
  ExpectRefused(Valid().substr(0, 33), "cut short");
  BinaryFbx deep;
  std::function<void(int)> nest = [&](int level) {
    deep.Node("N", "", 0, level < 300 ? std::function<void()>([&, level] { nest(level + 1); }) : nullptr);
  };
  nest(0);
  ExpectRefused(deep.Close(), "nest 257 deep");
  BinaryFbx unknown;
  unknown.Node("Model", "Q", 1);
  ExpectRefused(unknown.Close(), "unknown property type 81");
  BinaryFbx more;
  more.Node("Model", "C\x01", 3);  // three properties declared, one present
  ExpectRefused(more.Close(), "more properties than its list holds");
}

TEST(FbxBounds, AsciiArrayCountsBeyondTheFileAreRefused) {
  const std::string good = "; FBX 7.4.0 project file\n; *99999999 in a comment\nObjects:  {\n\tM: \"*88888888\" {\n"
                           "\t\tKeyTime: *2 {\n\t\t\ta: 0,1\n\t\t}\n\t}\n}\n";
  EXPECT_NO_THROW(CheckFbxBounds(good, "x.fbx"));
  std::string bad = good;
  bad.replace(bad.find("*2 "), 2, "*99999999999999999999999");
  ExpectRefused(bad, "claims 99999999999999999999999 elements in a file of");
  std::string deep = "; FBX 7.4.0 project file\n";
  for (int i = 0; i < 300; ++i) deep += "A: {\n";
  ExpectRefused(deep, "nests FBX blocks 257 deep");
}

// What the importer does with one: the same error through LoadMocap, before assimp runs.
TEST(FbxBounds, LoadMocapRefusesADamagedFbxWithExitFour) {
  csi::testing::TempDir dir;
  BinaryFbx raw;
  raw.Node("Model", DoubleArray(0x20000000, 0, 32), 1);
  core::WriteFileAtomically(dir / "damaged.fbx", raw.Close());
  EXPECT_THROW(LoadMocap(dir / "damaged.fbx", ImportOptions()), core::FormatError);
}

TEST(FbxBounds, EveryRealFbxOfTheSharedDataPasses) {
  CSI_SKIP_WITHOUT_SHARED_DATA();
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(csi::testing::SharedData("mocap"))) {
    if (entry.path().extension() != ".fbx") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(CheckFbxBounds(core::ReadFile(entry.path().string()), entry.path().string()));
    ++files;
  }
  EXPECT_GT(files, 0) << "no .fbx under the shared data's mocap";
}

}  // namespace
}  // namespace csi::mocap
