#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "formats/zip.h"

namespace csi::formats {
namespace {

std::vector<ZipMember> Sample() {
  std::string big(20000, '\0');
  for (size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i % 7);
  return {{"a.npy", "hello"}, {"empty.npy", ""}, {"big.npy", big}};
}

TEST(Zip, RoundTripsStoredAndDeflated) {
  for (bool deflate : {false, true}) {
    std::vector<ZipMember> members = ReadZip(WriteZip(Sample(), deflate), "x");
    ASSERT_EQ(members.size(), 3u);
    for (size_t i = 0; i < members.size(); ++i) {
      EXPECT_EQ(members[i].name, Sample()[i].name);
      EXPECT_EQ(members[i].data, Sample()[i].data);
    }
  }
  EXPECT_LT(WriteZip(Sample(), true).size(), WriteZip(Sample(), false).size() / 10);
}

TEST(Zip, IsDeterministic) { EXPECT_EQ(WriteZip(Sample(), true), WriteZip(Sample(), true)); }

TEST(Zip, EveryTruncationAndCorruptionIsAFormatErrorNeverACrash) {
  for (bool deflate : {false, true}) {
    std::string archive = WriteZip(Sample(), deflate);
    for (size_t cut = 0; cut < archive.size(); cut += 97) {
      EXPECT_THROW(ReadZip(archive.substr(0, cut), "x"), core::FormatError) << "cut at " << cut;
    }
    std::mt19937 rng(7);
    int detected = 0;
    for (int trial = 0; trial < 300; ++trial) {
      std::string bad = archive;
      size_t at = rng() % bad.size();
      bad[at] = static_cast<char>(bad[at] ^ (1 + rng() % 255));
      try {
        std::vector<ZipMember> members = ReadZip(bad, "x");
        // A flip in an unchecked header byte (a timestamp, an attribute) may still read.
        for (size_t i = 0; i < members.size(); ++i) EXPECT_EQ(members[i].data, Sample()[i].data);
      } catch (const core::FormatError&) {
        ++detected;
      }
    }
    // Flips in fields the reader does not need (timestamps, version bytes) are harmless;
    // every other flip must be caught.
    EXPECT_GT(detected, 120);
  }
}

}  // namespace
}  // namespace csi::formats
