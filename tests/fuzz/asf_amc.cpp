// Fuzz target: an ASF skeleton and an AMC motion, split at the first NUL byte of the input
// (ASF before, AMC after), through csi-retarget's importer.
#include "fuzz_util.h"
#include "mocap/mocap_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> parts = csi::fuzz::SplitAtNul(data, size, 2);
  csi::mocap::ImportOptions options;
  options.asf_path = csi::fuzz::AsFile(parts[0], ".asf");
  const std::string amc = csi::fuzz::AsFile(parts[1], ".amc");
  csi::fuzz::Expect([&] { csi::mocap::LoadMocap(amc, options); });
  return 0;
}
