// Fuzz target: an artifact (.npz: zip, npy members, meta.json, its schema and values), as every tool reads one.
#include "formats/artifact.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".npz");
  csi::fuzz::Expect([&] { csi::formats::ReadArtifact(path); });
  return 0;
}
