// csi-export: a trained controller as a deployable file (ONNX or TorchScript) and its deploy
// config (policy.yaml beside it).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace csi::deploy {

struct Options {
  std::string checkpoint;  // checkpoint_N.pt (its .json sidecar beside it)
  std::string output;      // policy.onnx (onnx) or policy.pt (torchscript)
  std::string format = "onnx";
  std::string config;      // deploy config; default: the output with .yaml
  std::string robot;       // default: data/robots/NAME/NAME.yaml of the checkpoint's robot
  std::string dataset;     // the skills' captions; default: the checkpoint's dataset
  // Also the checkpoint without its optimiser states (what csi-rollout, csi-command, csi-export
  // and csi-train --init read; a third of the size): a shipped model's model.pt.
  std::string slim_checkpoint;
  std::string retrain;  // recorded in the slim checkpoint's header (formats::CheckCheckpointVersion)

  void Register(CLI::App& app);
  void Check() const;
  std::string ConfigPath() const;
};

void Run(const Options& options);

}  // namespace csi::deploy
