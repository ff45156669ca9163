#include "deploy/onnx_writer.h"

#include <onnx/onnx_pb.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::deploy {

namespace {

// Builds the graph node by node; every tensor name is unique within it.
class GraphBuilder {
 public:
  explicit GraphBuilder(onnx::GraphProto* graph) : graph_(graph) {}

  std::string Initializer(const std::string& name, const torch::Tensor& value) {
    torch::Tensor t = value.detach().to(torch::kFloat).contiguous();
    onnx::TensorProto* proto = graph_->add_initializer();
    proto->set_name(name);
    proto->set_data_type(onnx::TensorProto::FLOAT);
    for (int64_t d : t.sizes()) proto->add_dims(d);
    proto->set_raw_data(std::string(reinterpret_cast<const char*>(t.data_ptr<float>()), t.numel() * sizeof(float)));
    return name;
  }
  std::string Scalar(const std::string& name, float value) {
    return Initializer(name, torch::tensor(value, torch::kFloat).reshape({}));
  }
  onnx::NodeProto* Node(const std::string& op, const std::vector<std::string>& inputs, const std::string& output) {
    onnx::NodeProto* node = graph_->add_node();
    node->set_op_type(op);
    node->set_name(output);
    for (const auto& in : inputs) node->add_input(in);
    node->add_output(output);
    return node;
  }
  // Gemm (+ Relu) per layer; returns the last output, named `last` when given.
  std::string Dense(const std::vector<DenseLayer>& layers, std::string x, const std::string& prefix,
                    const std::string& last = "") {
    for (size_t i = 0; i < layers.size(); ++i) {
      const std::string name = prefix + "." + std::to_string(i);
      const bool final = i + 1 == layers.size();
      const std::string out = final && !last.empty() && !layers[i].relu ? last : name + ".gemm";
      onnx::NodeProto* gemm = Node("Gemm", {x, Initializer(name + ".weight", layers[i].weight),
                                            Initializer(name + ".bias", layers[i].bias)}, out);
      onnx::AttributeProto* trans_b = gemm->add_attribute();
      trans_b->set_name("transB");
      trans_b->set_type(onnx::AttributeProto::INT);
      trans_b->set_i(1);
      x = out;
      if (layers[i].relu) x = Node("Relu", {x}, name + ".relu")->output(0);
    }
    return x;
  }
  void Value(google::protobuf::RepeatedPtrField<onnx::ValueInfoProto>* list, const std::string& name, int64_t width,
             const std::string& doc) {
    onnx::ValueInfoProto* value = list->Add();
    value->set_name(name);
    value->set_doc_string(doc);
    onnx::TypeProto_Tensor* tensor = value->mutable_type()->mutable_tensor_type();
    tensor->set_elem_type(onnx::TensorProto::FLOAT);
    tensor->mutable_shape()->add_dim()->set_dim_param("batch");
    tensor->mutable_shape()->add_dim()->set_dim_value(width);
  }

 private:
  onnx::GraphProto* graph_;
};

}  // namespace

void WriteOnnx(const ExportedPolicy& policy, const std::vector<std::pair<std::string, std::string>>& metadata,
               const std::string& producer_version, const std::string& path) {
  onnx::ModelProto model;
  model.set_ir_version(5);  // the IR of opset 10 (ONNX 1.5)
  model.set_producer_name("csi-export");
  model.set_producer_version(producer_version);
  model.set_doc_string("Skill-conditioned legged-robot controller (CSI): raw observation and skill in, "
                       "mean action and PD joint targets out.");
  onnx::OperatorSetIdProto* opset = model.add_opset_import();
  opset->set_domain("");
  opset->set_version(kOnnxOpset);
  for (const auto& [key, value] : metadata) {
    onnx::StringStringEntryProto* entry = model.add_metadata_props();
    entry->set_key(key);
    entry->set_value(value);
  }
  onnx::GraphProto* graph = model.mutable_graph();
  graph->set_name("csi_policy");
  GraphBuilder g(graph);
  g.Value(graph->mutable_input(), kObservationInput, policy.observation_size,
          "raw policy observation (deploy config: observation.fields)");
  g.Value(graph->mutable_input(), kSkillInput, policy.skill_size,
          policy.skill_input == "latent" ? "CALM latent (unit vector)" : "one-hot skill label (deploy config: skills)");
  g.Value(graph->mutable_output(), kActionOutput, policy.action_size,
          "mean action; feed it back as the next observation's previous_action");
  g.Value(graph->mutable_output(), kTargetsOutput, policy.action_size,
          "PD position targets, rad, in the deploy config's joint order");

  // The normaliser, exactly as csi computes it: clamp((o - mean) / std, -clip, clip).
  std::string o = g.Node("Sub", {kObservationInput, g.Initializer("observation.mean", policy.observation_mean)},
                         "observation.centred")->output(0);
  o = g.Node("Div", {o, g.Initializer("observation.std", policy.observation_std)}, "observation.scaled")->output(0);
  onnx::NodeProto* clip = g.Node("Clip", {o}, "observation.normalised");
  for (const auto& [name, value] : {std::pair<const char*, double>{"min", -policy.observation_clip},
                                    std::pair<const char*, double>{"max", policy.observation_clip}}) {
    onnx::AttributeProto* bound = clip->add_attribute();
    bound->set_name(name);
    bound->set_type(onnx::AttributeProto::FLOAT);
    bound->set_f(static_cast<float>(value));
  }
  o = clip->output(0);
  std::string z = kSkillInput;
  if (policy.blind) z = g.Node("Mul", {z, g.Scalar("skill.blind", 0.0f)}, "skill.blinded")->output(0);
  if (!policy.encoder.empty()) z = g.Dense(policy.encoder, z, "encoder");
  onnx::NodeProto* concat = g.Node("Concat", {o, z}, "policy.input");
  onnx::AttributeProto* axis = concat->add_attribute();
  axis->set_name("axis");
  axis->set_type(onnx::AttributeProto::INT);
  axis->set_i(1);
  g.Dense(policy.policy, concat->output(0), "policy", kActionOutput);
  const std::string scaled = g.Node("Mul", {kActionOutput, g.Scalar("action.scale", static_cast<float>(policy.action_scale))},
                                    "action.scaled")->output(0);
  g.Node("Add", {g.Initializer("default_pose", policy.default_pose), scaled}, kTargetsOutput);

  std::string bytes;
  if (!model.SerializeToString(&bytes)) throw core::FailureError("cannot serialise the ONNX model for '" + path + "'");
  core::WriteFileAtomically(path, bytes);
}

}  // namespace csi::deploy
