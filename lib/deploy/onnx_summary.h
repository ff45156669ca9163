// What an ONNX file declares (interface, opset, producer, metadata), read with onnx.proto alone,
// without libtorch: csi-inspect prints it for any .onnx, csi-export's or another tool's.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace csi::deploy {

struct OnnxValueInfo {
  std::string name;
  std::string type;                 // "float32", ...
  std::vector<std::string> shape;   // a size or a symbolic dimension ("batch")
};
struct OnnxSummary {
  int64_t ir_version = 0, opset = 0;
  std::string producer, producer_version, graph_name;
  std::vector<OnnxValueInfo> inputs, outputs;
  int64_t nodes = 0, parameters = 0;  // nodes of the graph; float values in its initializers
  std::vector<std::pair<std::string, std::string>> metadata;
};
// Parses an ONNX file; FormatError when it is not one, InputError when missing.
OnnxSummary ReadOnnxSummary(const std::string& path);

}  // namespace csi::deploy
