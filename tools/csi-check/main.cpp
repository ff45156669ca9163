// csi-check: the locomotion checks' verdict from csi-match's metrics, or over seeds.
#include "core/run_tool.h"
#include "eval/locomotion_check.h"

int main(int argc, char** argv) {
  csi::eval::CheckOptions options;
  return csi::core::RunTool(
      argc, argv,
      {"csi-check", "Judge a locomotion check from csi-match's metrics (summary.json), or a recipe over seeds (seeds.json)"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::eval::RunCheck(options); });
}
