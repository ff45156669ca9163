// Fuzz target: one .npy member's bytes (header, dtype, shape, data), as the artifact reader
// decodes each member: straight from memory, so it runs at libFuzzer's full speed.
#include "formats/array.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  csi::fuzz::Expect([&] { csi::formats::DecodeNpy(bytes, "fuzz.npy"); });
  return 0;
}
