#include "formats/array.h"

#include <algorithm>
#include <sstream>

namespace csi::formats {
namespace {

struct DTypeInfo {
  DType dtype;
  const char* name;
  char kind;  // numpy kind letter
  size_t size;
};

constexpr DTypeInfo kDTypes[] = {
    {DType::kBool, "bool", 'b', 1},       {DType::kInt8, "int8", 'i', 1},     {DType::kUInt8, "uint8", 'u', 1},
    {DType::kInt16, "int16", 'i', 2},     {DType::kUInt16, "uint16", 'u', 2}, {DType::kInt32, "int32", 'i', 4},
    {DType::kUInt32, "uint32", 'u', 4},   {DType::kInt64, "int64", 'i', 8},   {DType::kUInt64, "uint64", 'u', 8},
    {DType::kFloat32, "float32", 'f', 4}, {DType::kFloat64, "float64", 'f', 8},
};

const DTypeInfo& Info(DType dtype) {
  for (const auto& info : kDTypes)
    if (info.dtype == dtype) return info;
  throw core::FailureError("unknown dtype");
}

std::string Descr(DType dtype) {
  const DTypeInfo& info = Info(dtype);
  if (info.size == 1) return std::string("|") + info.kind + "1";
  return std::string("<") + info.kind + std::to_string(info.size);
}

// Reads the value of `'key': value` in numpy's header dict (a Python literal we parse narrowly).
std::string HeaderValue(const std::string& header, const std::string& key, const std::string& name) {
  size_t at = header.find("'" + key + "'");
  if (at == std::string::npos) throw core::FormatError(name + ": npy header lacks '" + key + "'");
  at = header.find(':', at);
  if (at == std::string::npos) throw core::FormatError(name + ": malformed npy header");
  ++at;
  while (at < header.size() && header[at] == ' ') ++at;
  if (at >= header.size()) throw core::FormatError(name + ": malformed npy header");
  size_t end;
  if (header[at] == '\'') {
    end = header.find('\'', at + 1);
    if (end == std::string::npos) throw core::FormatError(name + ": malformed npy header");
    return header.substr(at + 1, end - at - 1);
  }
  if (header[at] == '(') {
    end = header.find(')', at);
    if (end == std::string::npos) throw core::FormatError(name + ": malformed npy header");
    return header.substr(at, end - at + 1);
  }
  end = header.find_first_of(",}", at);
  return header.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

std::vector<int64_t> ParseShape(const std::string& tuple, const std::string& name) {
  std::vector<int64_t> shape;
  if (tuple.size() < 2 || tuple.front() != '(' || tuple.back() != ')') {
    throw core::FormatError(name + ": bad shape '" + tuple.substr(0, 40) + "', expected a tuple");
  }
  std::string inner = tuple.substr(1, tuple.size() - 2);
  std::stringstream in(inner);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(std::remove(item.begin(), item.end(), ' '), item.end());
    if (item.empty()) continue;
    char* end = nullptr;
    long long dim = std::strtoll(item.c_str(), &end, 10);
    if (*end != '\0' && *end != 'L') throw core::FormatError(name + ": bad shape " + tuple);
    if (dim < 0) throw core::FormatError(name + ": negative dimension in shape " + tuple);
    shape.push_back(dim);
  }
  // The element count must not overflow: a header claiming 10^20 elements would otherwise
  // wrap around to a size that matches the data.
  int64_t elements = 1;
  for (int64_t dim : shape) {
    if (__builtin_mul_overflow(elements, dim, &elements) || elements > (int64_t{1} << 56)) {
      throw core::FormatError(name + ": shape " + tuple + " claims more elements than any file holds");
    }
  }
  return shape;
}

// Fortran order -> C order by walking the C index and computing the Fortran offset.
void FortranToC(Array& array) {
  size_t item = DTypeSize(array.dtype);
  std::vector<uint8_t> c_bytes(array.bytes.size());
  int rank = array.rank();
  std::vector<int64_t> index(rank, 0);
  for (int64_t linear = 0; linear < array.size(); ++linear) {
    int64_t f_offset = 0, stride = 1;
    for (int d = 0; d < rank; ++d) {
      f_offset += index[d] * stride;
      stride *= array.shape[d];
    }
    std::memcpy(&c_bytes[linear * item], &array.bytes[f_offset * item], item);
    for (int d = rank - 1; d >= 0; --d) {
      if (++index[d] < array.shape[d]) break;
      index[d] = 0;
    }
  }
  array.bytes.swap(c_bytes);
}

}  // namespace

const char* DTypeName(DType dtype) { return Info(dtype).name; }
size_t DTypeSize(DType dtype) { return Info(dtype).size; }

int64_t Array::size() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::string Array::ShapeString() const {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

std::vector<double> Array::AsDoubles() const {
  std::vector<double> out(static_cast<size_t>(size()));
  const uint8_t* p = bytes.data();
  for (size_t i = 0; i < out.size(); ++i) {
    switch (dtype) {
#define CSI_CASE(D, T)                         \
  case D: {                                    \
    T v;                                       \
    std::memcpy(&v, p + i * sizeof(T), sizeof(T)); \
    out[i] = static_cast<double>(v);           \
    break;                                     \
  }
      CSI_CASE(DType::kBool, uint8_t)
      CSI_CASE(DType::kInt8, int8_t)
      CSI_CASE(DType::kUInt8, uint8_t)
      CSI_CASE(DType::kInt16, int16_t)
      CSI_CASE(DType::kUInt16, uint16_t)
      CSI_CASE(DType::kInt32, int32_t)
      CSI_CASE(DType::kUInt32, uint32_t)
      CSI_CASE(DType::kInt64, int64_t)
      CSI_CASE(DType::kUInt64, uint64_t)
      CSI_CASE(DType::kFloat32, float)
      CSI_CASE(DType::kFloat64, double)
#undef CSI_CASE
    }
  }
  return out;
}

std::string EncodeNpy(const Array& array) {
  std::string header = "{'descr': '" + Descr(array.dtype) + "', 'fortran_order': False, 'shape': " +
                       array.ShapeString() + ", }";
  // numpy pads the header with spaces so the data starts on a 64-byte boundary, ending in '\n'.
  size_t prefix_v1 = 10;
  bool v2 = header.size() + 1 + prefix_v1 > 65535;
  size_t prefix = v2 ? 12 : prefix_v1;
  size_t total = prefix + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(v2 ? 2 : 1);
  out += '\0';
  uint32_t length = static_cast<uint32_t>(header.size());
  out += static_cast<char>(length & 0xff);
  out += static_cast<char>((length >> 8) & 0xff);
  if (v2) {
    out += static_cast<char>((length >> 16) & 0xff);
    out += static_cast<char>((length >> 24) & 0xff);
  }
  out += header;
  out.append(reinterpret_cast<const char*>(array.bytes.data()), array.bytes.size());
  return out;
}

Array DecodeNpy(const std::string& bytes, const std::string& name) {
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) {
    throw core::FormatError(name + ": not a .npy array (bad magic)");
  }
  int major = static_cast<unsigned char>(bytes[6]);
  size_t header_length, offset;
  if (major == 1) {
    header_length = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw core::FormatError(name + ": truncated npy header");
    header_length = 0;
    for (int i = 0; i < 4; ++i) header_length |= static_cast<size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    offset = 12;
  } else {
    throw core::FormatError(name + ": unsupported npy version " + std::to_string(major));
  }
  if (offset + header_length > bytes.size()) throw core::FormatError(name + ": truncated npy header");
  std::string header = bytes.substr(offset, header_length);
  std::string descr = HeaderValue(header, "descr", name);
  std::string fortran = HeaderValue(header, "fortran_order", name);
  std::string shape_text = HeaderValue(header, "shape", name);
  if (descr.size() < 3) throw core::FormatError(name + ": unsupported dtype '" + descr + "'");
  char order = descr[0], kind = descr[1];
  size_t item = std::strtoul(descr.c_str() + 2, nullptr, 10);
  Array array;
  bool found = false;
  for (const auto& info : kDTypes) {
    if (info.kind == kind && info.size == item) {
      array.dtype = info.dtype;
      found = true;
    }
  }
  if (!found || (order != '<' && order != '>' && order != '|' && order != '=')) {
    throw core::FormatError(name + ": unsupported dtype '" + descr + "'",
                            "csi arrays are bool, integer or float; strings belong in meta.json");
  }
  array.shape = ParseShape(shape_text, name);
  size_t expected = static_cast<size_t>(array.size()) * item;
  size_t data_at = offset + header_length;
  if (bytes.size() - data_at != expected) {
    throw core::FormatError(name + ": holds " + std::to_string(bytes.size() - data_at) + " data bytes, shape " +
                            array.ShapeString() + " " + DTypeName(array.dtype) + " needs " + std::to_string(expected));
  }
  array.bytes.assign(bytes.begin() + data_at, bytes.end());
  if (order == '>' && item > 1) {
    for (size_t i = 0; i < array.bytes.size(); i += item) std::reverse(&array.bytes[i], &array.bytes[i] + item);
  }
  if (fortran.find("True") != std::string::npos && array.rank() > 1) FortranToC(array);
  return array;
}

}  // namespace csi::formats
