// Fuzz target: an AMP_for_hardware / motion_imitation JSON motion.
#include "fuzz_util.h"
#include "motion/interop.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".txt");
  csi::fuzz::Expect([&] { csi::motion::ReadFramesJson(path); });
  return 0;
}
