// libcsi_command_torch.so: csi-command's libtorch side (lib/command/torch_module.h).
#include "command/torch_module.h"

#include "language/nli_entailment.h"
#include "env/env.h"

namespace csi::command {
namespace {

class TorchModuleImpl final : public TorchModule {
 public:
  std::shared_ptr<language::EntailmentScorer> NliScorer(const std::string& model_dir) const override {
    return std::make_shared<language::NliEntailment>(model_dir);
  }
  double ControlRate(const nlohmann::json& checkpoint_header) const override {
    return env::ControlRate(env::EnvOptionsFromJson(checkpoint_header.value("env", nlohmann::json::object())));
  }
  formats::Artifact Rollout(const policy::RolloutOptions& options, const policy::LabelSchedule& schedule) const override {
    return policy::Rollout(options, schedule);
  }
};

}  // namespace
}  // namespace csi::command

extern "C" const csi::command::TorchModule* csi_command_torch_module() {
  static const csi::command::TorchModuleImpl module;
  return &module;
}
