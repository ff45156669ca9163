// csi-inspect: print any robot or artifact; --validate exits non-zero on a broken file.
#include "core/run_tool.h"
#include "inspect/inspect.h"
#include "policy/checkpoint.h"

int main(int argc, char** argv) {
  csi::inspect::Options options;
  options.verify_checkpoint = [](const std::string& archive) { csi::policy::LoadCheckpoint(archive); };
  return csi::core::RunTool(
      argc, argv, {"csi-inspect", "Print a robot (URDF/yaml) or an .npz artifact; --validate checks it"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::inspect::Run(options); });
}
