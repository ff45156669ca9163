// csi-label: build a labelled reference dataset from a skill manifest.
#include "core/run_tool.h"
#include "skills/label.h"

int main(int argc, char** argv) {
  csi::skills::Options options;
  return csi::core::RunTool(
      argc, argv, {"csi-label", "Build a labelled dataset .npz from a skill manifest .yaml"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::skills::Run(options); });
}
