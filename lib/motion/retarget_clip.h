// Mocap to robot motion in two steps that csi-retarget and csi-label share: load a clip through
// a map (chosen with `auto`, units and axes found from the data where the map leaves them out),
// then solve it with the map's method and run the quality gates.
#pragma once

#include <string>
#include <vector>

#include "mocap/clip.h"
#include "motion/quality_gates.h"
#include "motion/robot_motion.h"
#include "motion/skeleton_map.h"
#include "motion/source_frame.h"
#include "motion/spacetime_ik.h"
#include "motion/targets.h"

namespace csi::motion {

struct SourceClip {
  mocap::Clip clip;  // metres, Z up, facing +X
  SkeletonMap map;
  SourceFrame detected;                 // what the data say about units and axes
  mocap::ImportOptions import;          // what was applied
  std::vector<std::string> warnings;    // map values the data disagree with
  // An inferred map's evidence: (source joint, why it was chosen); empty for a map file.
  std::vector<std::pair<std::string, std::string>> evidence;
};

// `map_path` a map file, "auto" / "" for the shipped map of `robot_name` that fits (ChooseMap)
// or else one inferred from the skeleton, "infer" for the inferred map alone (map_inference.h). `asf` and `amc_fps` (> 0) override the map's for AMC clips.
SourceClip LoadSourceClip(const std::string& path, const std::string& map_path, const std::string& robot_name,
                          const std::string& asf = "", double amc_fps = 0.0);

struct RetargetedClip {
  RobotMotion motion;
  Quality quality;
  Targets targets;
  std::vector<GateResult> gates;
};

// The map's method (humanoid spacetime IK or quadruped IK) at `fps` (the clip is resampled to
// it first), then the quality gates.
RetargetedClip RetargetClip(const robot::Robot& robot, const SkeletonMap& map, const mocap::Clip& clip, double fps,
                            const SpacetimeOptions& spacetime);

}  // namespace csi::motion
