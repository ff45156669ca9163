// csi-rollout: trajectories of a trained policy under a label schedule.
#include "core/run_tool.h"
#include "policy/rollout.h"

int main(int argc, char** argv) {
  csi::policy::RolloutOptions options;
  return csi::core::RunTool(
      argc, argv, {"csi-rollout", "Roll out a trained policy under a label schedule: writes a trajectories .npz"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::policy::RunRollout(options); });
}
