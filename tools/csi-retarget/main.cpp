// csi-retarget: retarget a mocap clip onto a robot through a skeleton map.
#include "core/run_tool.h"
#include "retarget/retarget.h"

int main(int argc, char** argv) {
  csi::retarget::Options options;
  return csi::core::RunTool(
      argc, argv, {"csi-retarget", "Retarget a mocap clip (.bvh/.fbx/.amc) onto a robot: writes a motion .npz"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::retarget::Run(options); });
}
