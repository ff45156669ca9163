// What the robot should follow, frame by frame: the source skeleton's joints after floor
// alignment and scaling, and the root pose they imply.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "mocap/clip.h"
#include "motion/skeleton_map.h"
#include "robot/robot_config.h"

namespace csi::motion {

struct Targets {
  double scale = 1.0;           // robot size / source size
  double source_floor_m = 0.0;  // source height of the floor, subtracted before scaling
  std::vector<Eigen::Isometry3d> root;                    // [frame] root pose target
  std::vector<std::vector<Eigen::Vector3d>> keypoints;    // [frame][map keypoint]
  std::vector<std::vector<Eigen::Vector3d>> toes, hips;   // [frame][map leg] (quadrupeds)
  // What the quality gates compare the robot with, per frame, scaled (m): the source's lowest
  // floor joint above the floor, its height extent (highest minus lowest joint), and how well
  // its facing agrees with the root target's (cosine: humanoids' toes against the root's
  // forward, quadrupeds' left-right pairs against up x forward; NaN where not measured). The
  // extent spans the source joints the map names.
  std::vector<double> source_foot_height_m, source_extent_m, facing_agreement;
  // The robot links the map drives (keypoint links, legs' hip and toe links): the height gate
  // compares their extent with the extent of the source joints the map names, so a raised
  // hand the map leaves out does not count on one side only.
  std::vector<int> mapped_links;
  int num_frames() const { return static_cast<int>(root.size()); }
};

// Checks that every joint the map names is in the clip's skeleton and every link in the robot
// (FormatError naming the first that is not), then computes the targets.
Targets ComputeTargets(const mocap::Clip& clip, const robot::Robot& robot, const SkeletonMap& map);

}  // namespace csi::motion
