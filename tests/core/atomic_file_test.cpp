#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "test_util.h"

namespace csi::core {
namespace {

TEST(AtomicFile, AppearsOnlyOnCommit) {
  csi::testing::TempDir dir;
  std::string path = dir / "out.bin";
  {
    AtomicFile file(path);
    file.Write("hello ");
    file.Write("world");
    EXPECT_FALSE(FileExists(path));
    EXPECT_TRUE(FileExists(path + ".tmp"));
    file.Commit();
  }
  EXPECT_EQ(ReadFile(path), "hello world");
  EXPECT_FALSE(FileExists(path + ".tmp"));
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  csi::testing::TempDir dir;
  std::string path = dir / "out.bin";
  WriteFileAtomically(path, "precious");
  try {
    AtomicFile file(path);
    file.Write("half a resu");
    throw FailureError("stage failed");
  } catch (const FailureError&) {
  }
  EXPECT_EQ(ReadFile(path), "precious");
  EXPECT_FALSE(FileExists(path + ".tmp"));
}

TEST(AtomicFile, UnwritableDirectoryIsAFailure) {
  EXPECT_THROW(WriteFileAtomically("/nonexistent_dir_for_csi/x.npz", "x"), FailureError);
}

TEST(ReadFile, MissingIsInputError) {
  try {
    ReadFile("/nonexistent_dir_for_csi/x.npz");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::kInputMissing);
  }
}

// A device that never ends is refused by name (/dev/zero as a robot's URDF read 3 GB before
// anything failed), a directory too; a pipe's few bytes are read (a shell's <(...)).
TEST(ReadFile, DevicesThatNeverEndAndDirectoriesAreRefusedByName) {
  EXPECT_EQ(ReadFile("/dev/null"), "");
  for (const std::string path : {"/dev/zero", "/tmp"}) {
    try {
      ReadFile(path);
      ADD_FAILURE() << "read " << path;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::kInputMissing) << path;
      EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(Hash, Sha256KnownVector) {
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

}  // namespace
}  // namespace csi::core
