// Fuzz target: a motion_imitation keypoint text file through csi-retarget's importer.
#include "fuzz_util.h"
#include "mocap/mocap_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".txt");
  csi::fuzz::Expect([&] { csi::mocap::LoadMocap(path, {}); });
  return 0;
}
