#include "deploy/onnx_summary.h"

#include <onnx/onnx_pb.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::deploy {

namespace {

std::string TypeName(int32_t type) {
  switch (type) {
    case onnx::TensorProto::FLOAT: return "float32";
    case onnx::TensorProto::DOUBLE: return "float64";
    case onnx::TensorProto::INT64: return "int64";
    case onnx::TensorProto::INT32: return "int32";
    case onnx::TensorProto::FLOAT16: return "float16";
    default: return "type " + std::to_string(type);
  }
}

std::vector<OnnxValueInfo> Values(const google::protobuf::RepeatedPtrField<onnx::ValueInfoProto>& list) {
  std::vector<OnnxValueInfo> out;
  for (const auto& value : list) {
    OnnxValueInfo info{value.name(), "", {}};
    if (value.type().has_tensor_type()) {
      const auto& tensor = value.type().tensor_type();
      info.type = TypeName(tensor.elem_type());
      for (const auto& dim : tensor.shape().dim()) {
        info.shape.push_back(dim.has_dim_param() ? dim.dim_param()
                             : dim.has_dim_value() ? std::to_string(dim.dim_value()) : "?");
      }
    } else {
      info.type = "not a tensor";
    }
    out.push_back(std::move(info));
  }
  return out;
}

}  // namespace

OnnxSummary ReadOnnxSummary(const std::string& path) {
  const std::string bytes = core::ReadFile(path);
  onnx::ModelProto model;
  if (!model.ParseFromString(bytes) || !model.has_graph()) {
    throw core::FormatError("'" + path + "' is not an ONNX model (no ModelProto with a graph)",
                            "csi-export writes .onnx files; check the file is complete");
  }
  OnnxSummary s;
  s.ir_version = model.ir_version();
  for (const auto& op : model.opset_import()) {
    if (op.domain().empty() || op.domain() == "ai.onnx") s.opset = op.version();
  }
  s.producer = model.producer_name();
  s.producer_version = model.producer_version();
  s.graph_name = model.graph().name();
  s.inputs = Values(model.graph().input());
  s.outputs = Values(model.graph().output());
  s.nodes = model.graph().node_size();
  for (const auto& init : model.graph().initializer()) {
    int64_t n = 1;
    for (int64_t d : init.dims()) n *= d;
    s.parameters += n;
  }
  for (const auto& entry : model.metadata_props()) s.metadata.emplace_back(entry.key(), entry.value());
  return s;
}

}  // namespace csi::deploy
