// Fuzz target: a skeleton map yaml (csi-retarget --map).
#include "fuzz_util.h"
#include "motion/skeleton_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".yaml");
  csi::fuzz::Expect([&] { csi::motion::LoadSkeletonMap(path); });
  return 0;
}
