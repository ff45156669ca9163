// Retargets every real mocap file under a directory (default ../shared/data/mocap) with
// --map auto onto each shipped robot a map fits, and prints the README's table: family, units,
// keypoint error, contact, sliding and the quality gates.
//   build/bench/retarget_table [MOCAP_DIR]
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "core/log.h"
#include "motion/retarget_clip.h"

using namespace csi;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::string(CSI_SOURCE_DIR) + "/../shared/data/mocap";
  if (!fs::is_directory(dir)) {
    std::fprintf(stderr, "retarget_table: no directory '%s' (the shared data)\n", dir.c_str());
    return 3;
  }
  core::SetLogLevel(core::LogLevel::kError);
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string(), ext = entry.path().extension().string();
    if (ext == ".bvh" || ext == ".fbx" || ext == ".amc" || name.find("_joint_pos.txt") != std::string::npos) {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  std::printf("| file | robot | family | units (m) | frames | keypoint error mean / max (cm) | contact | sliding (m/s) | gates |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& path : files) {
    for (const char* robot_name : {"h1", "bruce", "aliengo"}) {
      const std::string relative = fs::relative(path, dir).string();
      try {
        robot::Robot robot = robot::LoadRobot(std::string(CSI_SOURCE_DIR) + "/data/robots/" + robot_name + "/" +
                                                  robot_name + ".yaml", {}, false);
        motion::SourceClip source = motion::LoadSourceClip(path, "auto", robot_name);
        motion::RetargetedClip solved = motion::RetargetClip(robot, source.map, source.clip, 50, motion::SpacetimeOptions::WithIterations(12));
        std::string failed = motion::FailedGates(solved.gates);
        const motion::Quality& q = solved.quality;
        std::printf("| %s | %s | %s | %g | %d | %.2f / %.2f | %.0f %% | %.3f | %s |\n", relative.c_str(), robot_name,
                    source.map.family.c_str(), source.import.units_m, solved.motion.num_frames(),
                    100 * q.keypoint_error_mean_m, 100 * q.keypoint_error_max_m, 100 * q.contact_fraction,
                    q.foot_sliding_mean_m_s, failed.empty() ? "pass" : ("**" + failed + "**").c_str());
      } catch (const core::Error& e) {
        // No shipped map of this robot fits (a dog onto a humanoid): not a row.
        if (std::string(e.what()).find("no shipped skeleton map") == std::string::npos) {
          std::printf("| %s | %s | error: %s | | | | | | |\n", relative.c_str(), robot_name, e.what());
        }
      }
    }
  }
  return 0;
}
