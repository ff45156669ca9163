#include "deploy/torchscript_writer.h"

#include <torch/script.h>

#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::deploy {

namespace {

// Registers each layer's tensors as buffers and returns the TorchScript lines that apply them.
std::string DenseSource(torch::jit::Module& module, const std::vector<DenseLayer>& layers, const std::string& prefix,
                        const std::string& var) {
  std::ostringstream src;
  for (size_t i = 0; i < layers.size(); ++i) {
    const std::string name = prefix + "_" + std::to_string(i);
    module.register_buffer(name + "_weight", layers[i].weight.contiguous());
    module.register_buffer(name + "_bias", layers[i].bias.contiguous());
    // addmm(b, x, W^T): the call torch::nn::Linear makes, so results match csi's to the bit.
    src << "        " << var << " = torch.addmm(self." << name << "_bias, " << var << ", self." << name << "_weight.t())\n";
    if (layers[i].relu) src << "        " << var << " = torch.relu(" << var << ")\n";
  }
  return src.str();
}

}  // namespace

void WriteTorchScript(const ExportedPolicy& policy, const std::vector<std::pair<std::string, std::string>>& extra_files,
                      const std::string& path) {
  torch::jit::Module module("csi.SkillPolicy");
  module.register_buffer("observation_mean", policy.observation_mean.contiguous());
  module.register_buffer("observation_std", policy.observation_std.contiguous());
  module.register_buffer("default_pose", policy.default_pose.contiguous());
  std::ostringstream src;
  src << "def forward(self, observation: Tensor, skill: Tensor) -> Tuple[Tensor, Tensor]:\n"
      << "        o = torch.clamp((observation - self.observation_mean) / self.observation_std, "
      << -policy.observation_clip << ", " << policy.observation_clip << ")\n"
      << "        z = skill" << (policy.blind ? " * 0.0" : "") << "\n";
  src << DenseSource(module, policy.encoder, "encoder", "z");
  src << "        x = torch.cat([o, z], -1)\n";
  src << DenseSource(module, policy.policy, "policy", "x");
  src << "        return x, self.default_pose + " << policy.action_scale << " * x\n";
  try {
    module.define(src.str());
  } catch (const c10::Error& e) {
    throw core::FailureError("cannot compile the TorchScript policy: " + std::string(e.what_without_backtrace()));
  }
  torch::jit::ExtraFilesMap extra(extra_files.begin(), extra_files.end());
  core::AtomicFile file(path);
  std::ostringstream bytes;
  module.save(bytes, extra);
  file.Write(bytes.str());
  file.Commit();
}

}  // namespace csi::deploy
