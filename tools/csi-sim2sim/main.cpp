// csi-sim2sim: an exported policy rolled out in MuJoCo by csi-rollout's protocol.
#include "core/run_tool.h"
#include "deploy/sim2sim.h"

int main(int argc, char** argv) {
  csi::deploy::Sim2SimOptions options;
  return csi::core::RunTool(
      argc, argv,
      {"csi-sim2sim", "Roll out an exported policy (csi-export's ONNX + policy.yaml) in MuJoCo or Bullet: writes a trajectories .npz"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::deploy::RunSim2Sim(options); });
}
