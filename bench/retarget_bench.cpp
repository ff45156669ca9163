// Retargeting throughput per core: frames/s of the spacetime IK (H1, BRUCE) on the shipped
// demo clips, one thread, the median of 5 runs per clip (the machine's timing noise is ~10 %).
// Goal: >= 1000 frames/s for H1.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "mocap/mocap_io.h"
#include "motion/retarget_clip.h"
#include "motion/quadruped_ik.h"
#include "motion/spacetime_ik.h"
#include "motion/targets.h"
#include "timing.h"

using namespace csi;
using bench::Seconds;

int main(int argc, char** argv) {
  std::string root = argc > 1 ? argv[1] : ".";
  std::printf("%-8s %-6s %8s %10s %12s %10s\n", "robot", "clip", "frames", "seconds", "frames/s", "goal");
  for (const char* robot_name : {"h1", "bruce"}) {
    robot::Robot robot = robot::LoadRobot(root + "/data/robots/" + robot_name + "/" + robot_name + ".yaml", {}, false);
    motion::SkeletonMap map =
        motion::LoadSkeletonMap(root + "/data/maps/cmu_cgspeed_bvh_" + robot_name + ".yaml");
    int total_frames = 0;
    double total_seconds = 0;
    for (const char* clip_name : {"walk", "march", "wave", "stand", "turn"}) {
      mocap::Clip clip = mocap::Resample(
          motion::LoadSourceClip(root + "/data/mocap/demo/" + clip_name + ".bvh", map.path, robot_name).clip, 50);
      motion::Targets targets = motion::ComputeTargets(clip, robot, map);
      motion::Quality quality;
      std::vector<double> runs;
      for (int r = 0; r < 5; ++r) {
        runs.push_back(Seconds([&] { motion::SolveSpacetimeIk(robot, map, targets, 50, motion::SpacetimeOptions(), &quality); }));
      }
      std::sort(runs.begin(), runs.end());
      double s = runs[2];
      std::printf("%-8s %-6s %8d %10.3f %12.0f\n", robot_name, clip_name, targets.num_frames(), s, targets.num_frames() / s);
      total_frames += targets.num_frames();
      total_seconds += s;
    }
    double rate = total_frames / total_seconds;
    std::printf("%-8s %-6s %8d %10.3f %12.0f %10s\n", robot_name, "all", total_frames, total_seconds, rate,
                std::string(robot_name) == "h1" ? (rate >= 1000 ? ">=1000 met" : ">=1000 NOT met") : "-");
  }
  return 0;
}
