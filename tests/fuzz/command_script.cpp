// Fuzz target: a csi-command script (TSV: seconds, tab, the command's text).
#include "command/command.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = csi::fuzz::AsFile(data, size, ".tsv");
  csi::fuzz::Expect([&] { csi::command::ParseScript(path); });
  return 0;
}
