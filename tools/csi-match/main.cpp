// csi-match: skill coverage, commanded-vs-matched confusion and transition matrices by motion matching.
#include "core/run_tool.h"
#include "eval/evaluate.h"

int main(int argc, char** argv) {
  csi::eval::MatchOptions options;
  return csi::core::RunTool(
      argc, argv, {"csi-match", "Match rollouts to reference clips: coverage, confusion, transitions (.json, .png)"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::eval::RunMatch(options); });
}
