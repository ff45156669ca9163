// The deploy config's format tag and version, shared by its writer (deploy_config.h) and its
// reader (deployed_world.h) without the writer's libtorch headers.
#pragma once

namespace csi::deploy {

inline constexpr const char* kDeployConfigFormat = "csi-deploy";
inline constexpr int kDeployConfigVersion = 1;

}  // namespace csi::deploy
