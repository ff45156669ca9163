// csi-apd: average pairwise distance between trajectories (diversity).
#include "core/run_tool.h"
#include "eval/evaluate.h"

int main(int argc, char** argv) {
  csi::eval::ApdOptions options;
  return csi::core::RunTool(
      argc, argv, {"csi-apd", "Average pairwise distance of rollouts, averaged over random samplings (.json)"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::eval::RunApd(options); });
}
