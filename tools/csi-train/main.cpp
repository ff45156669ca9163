// csi-train: train one controller for every skill of a dataset (CSI and its baselines).
#include "core/run_tool.h"
#include "rl/train.h"

int main(int argc, char** argv) {
  csi::rl::TrainOptions options;
  return csi::core::RunTool(
      argc, argv, {"csi-train", "Train a skill-conditioned controller (CSI, Baseline-I/II, CAMP) on a dataset"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::rl::RunTraining(options); });
}
