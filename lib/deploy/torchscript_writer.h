// The exported controller as a TorchScript module (torch::jit), for users on libtorch or
// PyTorch: forward(observation, skill) -> (action, joint_targets), the same graph as the ONNX.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "deploy/exported_policy.h"

namespace csi::deploy {

// Writes the module; `extra_files` (name -> contents) are stored in the archive's extra/ folder
// (torch.jit.load(path, _extra_files=...) reads them back). Atomic: no partial file.
void WriteTorchScript(const ExportedPolicy& policy, const std::vector<std::pair<std::string, std::string>>& extra_files,
                      const std::string& path);

}  // namespace csi::deploy
