// The parts of csi-command that need libtorch: the TorchScript NLI backend and the policy's
// rollout. They are built into a module of their own (libcsi_command_torch.so, beside the tools
// in ../lib/csi) that csi-command loads only when a command needs one of them, so `csi-command
// --text` with the built-in WordNet backend starts without libtorch's ~300 shared libraries
// (1.1 s -> 0.1 s here) and runs where libtorch is not installed.
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "formats/artifact.h"
#include "language/entailment.h"
#include "policy/rollout.h"

namespace csi::command {

class TorchModule {
 public:
  virtual ~TorchModule() = default;
  // language::NliEntailment over the model directory (model.pt, tokenizer files, config.json).
  virtual std::shared_ptr<language::EntailmentScorer> NliScorer(const std::string& model_dir) const = 0;
  // The policy's control steps per second in the environment it was trained in (the header's
  // `env`; the simulation's defaults for checkpoints without one).
  virtual double ControlRate(const nlohmann::json& checkpoint_header) const = 0;
  // policy::Rollout under `schedule`.
  virtual formats::Artifact Rollout(const policy::RolloutOptions& options, const policy::LabelSchedule& schedule) const = 0;
};

// The module, loaded on the first call and kept for the process's life. FailureError naming the
// file and the loader's message when it is missing or cannot be loaded (libtorch absent), with a
// hint that --text with the wordnet backend needs neither.
const TorchModule& LoadTorchModule();

}  // namespace csi::command

// The module's one exported symbol: its TorchModule, a static object of the module.
extern "C" const csi::command::TorchModule* csi_command_torch_module();
