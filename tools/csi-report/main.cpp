// csi-report: one task's metrics of every method as a Markdown report with the paper's tables.
#include "core/run_tool.h"
#include "report/report.h"

int main(int argc, char** argv) {
  csi::report::ReportOptions options;
  return csi::core::RunTool(
      argc, argv, {"csi-report", "Gather a task's coverage, transition and APD metrics of every method into Markdown + JSON"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::report::RunReport(options); });
}
