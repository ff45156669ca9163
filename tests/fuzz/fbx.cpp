// Fuzz target: an FBX file through csi-retarget's importer (csi's bounds on the sizes the file
// declares, then assimp, then csi's skeleton and clip checks).
#include "fuzz_util.h"
#include "mocap/mocap_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".fbx");
  csi::fuzz::Expect([&] { csi::mocap::LoadMocap(path, {}); });
  return 0;
}
