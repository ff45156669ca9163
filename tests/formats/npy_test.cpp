#include <gtest/gtest.h>

#include "formats/array.h"

namespace csi::formats {
namespace {

template <typename T>
void RoundTrip(const std::vector<int64_t>& shape, const std::vector<T>& values) {
  Array a = Array::From<T>(shape, values);
  Array b = DecodeNpy(EncodeNpy(a), "x");
  EXPECT_EQ(b.dtype, a.dtype);
  EXPECT_EQ(b.shape, a.shape);
  EXPECT_EQ(b.Values<T>(), values);
}

TEST(Npy, RoundTripsEveryDtypeAndRank) {
  RoundTrip<double>({2, 3}, {1, 2, 3, 4, 5, -6.5});
  RoundTrip<float>({3}, {1.5f, -2.f, 3.f});
  RoundTrip<int32_t>({1, 2, 2}, {1, -2, 3, 4});
  RoundTrip<int64_t>({}, {42});
  RoundTrip<uint64_t>({2}, {0, ~uint64_t{0}});
  RoundTrip<uint8_t>({0, 4}, {});
  RoundTrip<int8_t>({2}, {-1, 1});
  RoundTrip<int16_t>({2}, {-300, 300});
  RoundTrip<uint16_t>({1}, {65535});
  RoundTrip<uint32_t>({1}, {4000000000u});
  RoundTrip<bool>({2}, {true, false});
}

TEST(Npy, HeaderIsAlignedAsNumpyWritesIt) {
  std::string bytes = EncodeNpy(Array::From<double>({2}, {1, 2}));
  EXPECT_EQ((bytes.size() - 16) % 64, 0u);
  EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  EXPECT_NE(bytes.find("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }"), std::string::npos);
}

TEST(Npy, ReadsFortranOrderAndBigEndian) {
  // numpy.asfortranarray([[1, 2, 3], [4, 5, 6]], dtype='>i4') written by hand.
  std::string header = "{'descr': '>i4', 'fortran_order': True, 'shape': (2, 3), }";
  header.append(64 - (10 + header.size() + 1) % 64, ' ');
  header += '\n';
  std::string bytes = "\x93NUMPY\x01";
  bytes += '\0';
  bytes += static_cast<char>(header.size());
  bytes += '\0';
  bytes += header;
  for (int v : {1, 4, 2, 5, 3, 6}) {
    bytes += '\0';
    bytes += '\0';
    bytes += '\0';
    bytes += static_cast<char>(v);
  }
  Array a = DecodeNpy(bytes, "x");
  EXPECT_EQ(a.Values<int32_t>(), (std::vector<int32_t>{1, 2, 3, 4, 5, 6}));
}

TEST(Npy, RejectsMalformedInputWithFormatError) {
  std::string good = EncodeNpy(Array::From<double>({4}, {1, 2, 3, 4}));
  EXPECT_THROW(DecodeNpy("", "x"), core::FormatError);
  EXPECT_THROW(DecodeNpy("\x93NUMPX" + good.substr(6), "x"), core::FormatError);
  EXPECT_THROW(DecodeNpy(good.substr(0, good.size() - 1), "x"), core::FormatError);
  for (size_t cut = 0; cut < good.size(); ++cut) EXPECT_THROW(DecodeNpy(good.substr(0, cut), "x"), core::FormatError);
  std::string strings = good;
  strings.replace(strings.find("<f8"), 3, "<U8");
  EXPECT_THROW(DecodeNpy(strings, "x"), core::FormatError);
  EXPECT_THROW(Array().Values<float>(), core::FormatError);  // wrong dtype requested
}

}  // namespace
}  // namespace csi::formats
