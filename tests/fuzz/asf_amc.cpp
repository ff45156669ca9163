// Fuzz target: an ASF skeleton and an AMC motion, split at the first NUL byte of the input
// (ASF before, AMC after), through csi-retarget's importer.
#include <cstring>

#include "fuzz_util.h"
#include "mocap/mocap_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const uint8_t* split = static_cast<const uint8_t*>(std::memchr(data, 0, size));
  const size_t asf_size = split ? static_cast<size_t>(split - data) : size;
  csi::mocap::ImportOptions options;
  options.asf_path = csi::fuzz::AsFile(data, asf_size, ".asf");
  const size_t amc_begin = split ? asf_size + 1 : size;
  const std::string amc = csi::fuzz::AsFile(data + amc_begin, size - amc_begin, ".amc");
  csi::fuzz::Expect([&] { csi::mocap::LoadMocap(amc, options); });
  return 0;
}
