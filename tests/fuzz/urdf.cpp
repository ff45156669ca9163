// Fuzz target: a URDF (capsule rewrite, urdfdom, csi's tree and physical checks).
#include "fuzz_util.h"
#include "robot/urdf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".urdf");
  csi::robot::UrdfOptions options;
  options.load_meshes = false;  // meshes are their own reader (assimp), fuzzed as mocap is
  csi::fuzz::Expect([&] { csi::robot::LoadUrdf(path, options); });
  return 0;
}
