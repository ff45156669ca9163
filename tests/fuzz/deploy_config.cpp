// Fuzz target: a deploy config (csi-export's policy.yaml) as csi-sim2sim and onnx-drive read it:
// the robot it names, its joints' order and values, the simulation and every bound.
#include "deploy/deployed_world.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".yaml");
  csi::fuzz::Expect([&] { csi::deploy::ReadDeployedWorld(path, "", "bullet"); });
  return 0;
}
