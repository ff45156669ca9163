#include "deploy/exported_policy.h"

#include "core/error.h"

namespace csi::deploy {

namespace {

// The Linear layers of an Mlp in order; ReLU after every one but the last (MlpImpl's shape).
std::vector<DenseLayer> DenseLayers(const policy::Mlp& mlp) {
  std::vector<DenseLayer> layers;
  for (const auto& module : mlp->layers->children()) {
    if (auto* linear = module->as<torch::nn::LinearImpl>()) {
      layers.push_back({linear->weight.detach().clone(), linear->bias.detach().clone(), true});
    }
  }
  if (layers.empty()) throw core::FormatError("the checkpoint's policy has no linear layers", "is it a csi-train checkpoint?");
  layers.back().relu = false;
  return layers;
}

torch::Tensor Apply(const std::vector<DenseLayer>& layers, torch::Tensor x) {
  for (const auto& layer : layers) {
    x = torch::addmm(layer.bias, x, layer.weight.t());
    if (layer.relu) x = torch::relu(x);
  }
  return x;
}

}  // namespace

ExportedPolicy ExportPolicy(const policy::Checkpoint& checkpoint, const Eigen::VectorXd& default_pose) {
  torch::NoGradGuard no_grad;
  const nlohmann::json& header = checkpoint.header;
  ExportedPolicy out;
  out.observation_size = header.at("observation_size").get<int64_t>();
  out.action_size = header.at("action_size").get<int64_t>();
  const bool calm = header.value("method", std::string()) == "calm";
  out.skill_input = calm ? "latent" : "one_hot";
  out.skill_size = calm ? header.value("latent_size", policy::CalmOptions().latent)
                        : static_cast<int64_t>(header.at("label_names").size());
  out.blind = header.value("blind_policy", false);
  out.observation_mean = checkpoint.observations.mean.detach().to(torch::kFloat).clone();
  out.observation_std = (checkpoint.observations.var.detach().to(torch::kFloat) + 1e-8).sqrt();
  if (!checkpoint.model->one_hot) out.encoder = DenseLayers(checkpoint.model->encoder);
  out.policy = DenseLayers(checkpoint.model->policy->mlp);
  if (default_pose.size() != out.action_size) {
    throw core::FormatError("the robot has " + std::to_string(default_pose.size()) + " joints, the checkpoint's policy " +
                                std::to_string(out.action_size) + " actions",
                            "pass the robot the checkpoint was trained on (--robot)");
  }
  out.default_pose = torch::from_blob(const_cast<double*>(default_pose.data()), {out.action_size}, torch::kDouble)
                         .to(torch::kFloat);
  out.action_scale = header.contains("env") ? header["env"].value("action_scale", 1.0) : 1.0;
  if (out.observation_mean.size(0) != out.observation_size) {
    throw core::FormatError("the checkpoint's observation normaliser has " + std::to_string(out.observation_mean.size(0)) +
                                " entries, its header says " + std::to_string(out.observation_size),
                            "the checkpoint is damaged; export another iteration");
  }
  return out;
}

PolicyOutputs Evaluate(const ExportedPolicy& policy, const torch::Tensor& observation, const torch::Tensor& skill) {
  torch::NoGradGuard no_grad;
  torch::Tensor o = ((observation - policy.observation_mean) / policy.observation_std)
                        .clamp(-policy.observation_clip, policy.observation_clip);
  torch::Tensor z = policy.blind ? skill * 0.0 : skill;
  z = Apply(policy.encoder, z);
  torch::Tensor action = Apply(policy.policy, torch::cat({o, z}, -1));
  return {action, policy.default_pose + policy.action_scale * action};
}

}  // namespace csi::deploy
