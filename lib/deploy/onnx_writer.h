// The exported controller as an ONNX graph (onnx.proto through Debian's libonnx_proto).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "deploy/exported_policy.h"

namespace csi::deploy {

// The operator set written: every op used (Sub, Div, Clip, Mul, Gemm, Relu, Concat, Add) as of
// opset 10, whose Clip takes its bounds as attributes. OpenCV 4.6's DNN importer (Debian 12)
// reads Clip only in that form; onnxruntime and TensorRT read opset 10 as well.
inline constexpr int64_t kOnnxOpset = 10;

// Writes `policy` as ONNX: inputs `observation` [batch, no] and `skill` [batch, skill_size]
// (float32), outputs `action` and `joint_targets` [batch, na]. `metadata` goes into the model's
// metadata_props (the deploy config travels inside the file). Atomic: no partial file.
void WriteOnnx(const ExportedPolicy& policy, const std::vector<std::pair<std::string, std::string>>& metadata,
               const std::string& producer_version, const std::string& path);

}  // namespace csi::deploy
