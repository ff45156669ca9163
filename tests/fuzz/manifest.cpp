// Fuzz target: a skill manifest (csi-label).
#include "fuzz_util.h"
#include "skills/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".yaml");
  csi::fuzz::Expect([&] { csi::skills::LoadManifest(path, "/nonexistent"); });
  return 0;
}
