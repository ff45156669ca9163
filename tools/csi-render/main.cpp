// csi-render: headless videos and contact sheets of motions, datasets, trajectories and mocap.
#include "core/run_tool.h"
#include "render/render.h"

int main(int argc, char** argv) {
  csi::render::Options options;
  return csi::core::RunTool(
      argc, argv, {"csi-render", "Render a motion, dataset, trajectories or mocap file to .mp4 and/or a .png contact sheet"},
      [&](CLI::App& app) { options.Register(app); }, [&] { csi::render::Run(options); });
}
