// Rendering throughput: frames/s of csi-render's software renderer at 640x480 for H1 (and the
// other robots) on a demo motion, one thread. Goal: >= 50 frames/s for H1 (faster than real time).
#include <chrono>
#include <cstdio>

#include "render/render.h"

using namespace csi;

int main(int argc, char** argv) {
  std::string root = argc > 1 ? argv[1] : ".";
  std::printf("%-8s %10s %12s %10s\n", "robot", "frames", "frames/s", "goal");
  for (const char* name : {"h1", "bruce", "aliengo"}) {
    auto robot = std::make_shared<robot::Robot>(robot::LoadRobot(root + "/data/robots/" + name + "/" + name + ".yaml", {}, false));
    render::Track track(name, 50, robot);
    for (int f = 0; f < 100; ++f) {
      render::TrackFrame frame;
      frame.root.translation() = Eigen::Vector3d(0.01 * f, 0, robot->config.base_height);
      frame.q = robot->DefaultPose();
      for (int i = 0; i < frame.q.size(); ++i) frame.q[i] += 0.2 * std::sin(0.1 * f + i);  // stays near the default
      frame.label = "Walk Forward";
      frame.caption = "walk forward";
      track.frames().push_back(frame);
    }
    render::Options options;
    std::vector<render::Track> tracks = {track};
    auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < 100; ++f) render::RenderFrame(tracks, options, f / 50.0);
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double rate = 100 / s;
    std::printf("%-8s %10d %12.1f %10s\n", name, 100, rate,
                std::string(name) == "h1" ? (rate >= 50 ? ">=50 met" : ">=50 NOT met") : "-");
  }
  return 0;
}
