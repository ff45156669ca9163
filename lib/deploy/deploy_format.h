// The deploy config's format tag, version and default name, shared by its writer
// (deploy_config.h, export.h) and its reader (deployed_world.h) without the writer's libtorch
// headers.
#pragma once

#include <filesystem>
#include <string>

namespace csi::deploy {

inline constexpr const char* kDeployConfigFormat = "csi-deploy";
inline constexpr int kDeployConfigVersion = 1;

// policy.onnx -> policy.yaml: csi-export writes the config beside its graph unless told
// otherwise, and the readers look for it there.
inline std::string DefaultDeployConfigPath(const std::string& policy) {
  return std::filesystem::path(policy).replace_extension(".yaml").string();
}

}  // namespace csi::deploy
