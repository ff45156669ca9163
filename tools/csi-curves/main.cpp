// csi-curves: a training run's learning curves (log.csv, eval.csv) as one PNG.
#include "core/run_tool.h"
#include "report/curves.h"

int main(int argc, char** argv) {
  csi::report::CurvesOptions options;
  return csi::core::RunTool(
      argc, argv, {"csi-curves", "Plot a csi-train run's learning curves (rewards, D outputs, evaluation) to PNG"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::report::RunCurves(options); });
}
