// Fuzz target: a checkpoint's JSON sidecar (NAME.pt.json), as csi-rollout, csi-command,
// csi-export, csi-train --resume and csi-inspect --validate read it before any weights.
#include <fstream>

#include "formats/checkpoint_header.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string sidecar = csi::fuzz::AsFile(data, size, ".pt.json");
  const std::string checkpoint = sidecar.substr(0, sidecar.size() - 5);
  std::ofstream(checkpoint, std::ios::trunc);  // the archive only has to exist
  csi::fuzz::Expect([&] { csi::formats::ReadCheckpointHeader(checkpoint); });
  return 0;
}
