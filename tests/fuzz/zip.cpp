// Fuzz target: a zip archive's directory and members (stored, deflated, zip64), as the
// artifact reader unpacks an .npz: from memory.
#include "formats/zip.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  csi::fuzz::Expect([&] { csi::formats::ReadZip(bytes, "fuzz.zip"); });
  return 0;
}
