// An n-dimensional little-endian C-order array: what one .npy member of an .npz holds.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"

namespace csi::formats {

enum class DType { kBool, kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kInt64, kUInt64, kFloat32, kFloat64 };

// NumPy's name for the type ("float32"), used in metadata, schemas and messages.
const char* DTypeName(DType dtype);
size_t DTypeSize(DType dtype);

template <typename T> constexpr DType DTypeOf();
template <> constexpr DType DTypeOf<bool>() { return DType::kBool; }
template <> constexpr DType DTypeOf<int8_t>() { return DType::kInt8; }
template <> constexpr DType DTypeOf<uint8_t>() { return DType::kUInt8; }
template <> constexpr DType DTypeOf<int16_t>() { return DType::kInt16; }
template <> constexpr DType DTypeOf<uint16_t>() { return DType::kUInt16; }
template <> constexpr DType DTypeOf<int32_t>() { return DType::kInt32; }
template <> constexpr DType DTypeOf<uint32_t>() { return DType::kUInt32; }
template <> constexpr DType DTypeOf<int64_t>() { return DType::kInt64; }
template <> constexpr DType DTypeOf<uint64_t>() { return DType::kUInt64; }
template <> constexpr DType DTypeOf<float>() { return DType::kFloat32; }
template <> constexpr DType DTypeOf<double>() { return DType::kFloat64; }

struct Array {
  DType dtype = DType::kFloat64;
  std::vector<int64_t> shape;  // empty for a scalar
  std::vector<uint8_t> bytes;  // size() * DTypeSize(dtype), little-endian, C order

  int64_t size() const;
  int rank() const { return static_cast<int>(shape.size()); }
  std::string ShapeString() const;  // "(120, 19)"

  template <typename T>
  static Array From(std::vector<int64_t> shape, const std::vector<T>& values) {
    Array a;
    a.dtype = DTypeOf<T>();
    a.shape = std::move(shape);
    if (static_cast<int64_t>(values.size()) != a.size()) {
      throw core::FailureError("array of shape " + a.ShapeString() + " given " + std::to_string(values.size()) +
                               " values");
    }
    if constexpr (std::is_same_v<T, bool>) {  // std::vector<bool> is packed; numpy bools are bytes
      a.bytes.assign(values.begin(), values.end());
    } else {
      a.bytes.resize(values.size() * sizeof(T));
      if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
    }
    return a;
  }

  // Copies the values out; throws FormatError when the stored dtype is not T.
  template <typename T>
  std::vector<T> Values(const std::string& name_for_errors = "array") const {
    if (dtype != DTypeOf<T>()) {
      throw core::FormatError(name_for_errors + " has dtype " + DTypeName(dtype) + ", expected " +
                              DTypeName(DTypeOf<T>()));
    }
    if constexpr (std::is_same_v<T, bool>) {
      return std::vector<bool>(bytes.begin(), bytes.end());
    } else {
      std::vector<T> out(static_cast<size_t>(size()));
      if (!out.empty()) std::memcpy(out.data(), bytes.data(), bytes.size());
      return out;
    }
  }

  // Any numeric dtype converted to double (for inspection and generic checks).
  std::vector<double> AsDoubles() const;
};

// .npy encoding (format 1.0, or 2.0 when the header needs it) and decoding. Decoding accepts
// big-endian and Fortran-order arrays (converted) and rejects object, string and structured
// dtypes with FormatError.
std::string EncodeNpy(const Array& array);
Array DecodeNpy(const std::string& bytes, const std::string& name_for_errors);

}  // namespace csi::formats
