// csi-export: a trained controller as an ONNX or TorchScript file plus its deploy config.
#include "core/run_tool.h"
#include "deploy/export.h"

int main(int argc, char** argv) {
  csi::deploy::Options options;
  return csi::core::RunTool(
      argc, argv,
      {"csi-export", "Export a trained policy as ONNX or TorchScript (observation + skill -> PD joint targets) with its deploy config"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::deploy::Run(options); });
}
