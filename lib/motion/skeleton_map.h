// A skeleton map (.yaml): how a mocap skeleton's joints drive a robot's links.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mocap/mocap_io.h"

namespace csi::motion {

// A robot point (link + offset) that follows a source joint. Without a parent the point rides
// on the root target where it sits in the robot's default pose (hips, shoulders); with one
// (the `source` of an earlier keypoint) its target is the parent's target plus the robot's own
// segment length along the source segment's direction, so limb proportions are the robot's.
struct Keypoint {
  std::string link;
  Eigen::Vector3d offset_in_link = Eigen::Vector3d::Zero();
  std::string source;
  std::string parent;  // source joint of the parent keypoint; empty for an anchor
  double weight = 1.0;
};

// A quadruped leg (Peng et al. 2020): the robot toe follows the source toe relative to the hip.
struct Leg {
  std::string toe_link;   // robot foot link
  std::string hip_link;   // robot link at the hip (its origin anchors the toe target)
  std::string source_toe;
  std::string source_hip;
};

struct SkeletonMap {
  std::string path;
  std::string name;
  std::string family;              // the skeleton family it reads (source.skeleton), e.g. cmu_cgspeed_bvh
  std::string robot;               // robot name it is written for
  std::string method = "humanoid"; // humanoid | quadruped
  // The source's units and axes; units_m 0 and empty axes: found from the data (source_frame.h).
  mocap::ImportOptions import;
  // Root: position at the mean of `root_position` joints, lateral axis from `root_left`
  // (left minus right, averaged over pairs), up axis from `root_up` (from -> to).
  std::vector<std::string> root_position;
  std::vector<std::pair<std::string, std::string>> root_left;
  std::pair<std::string, std::string> root_up;    // humanoids
  std::pair<std::string, std::string> root_forward;  // quadrupeds: from rear to front
  Eigen::Vector3d root_offset = Eigen::Vector3d::Zero();  // added to the root target (root frame), m
  // Scale: robot chain length over source chain length, or a fixed factor.
  std::vector<std::string> scale_source;
  std::vector<std::string> scale_robot;
  double scale = 0.0;  // 0: measure from the chains
  std::vector<Keypoint> keypoints;  // humanoids
  std::vector<Leg> legs;            // quadrupeds
  // Source joints whose lowest marks the floor (each foot's lowest joint, e.g. toe tips).
  std::vector<std::string> floor_joints;
  // Humanoids: [heel or ankle, toe] source joints per foot. Toes point forward, which the
  // mirror gate (quality_gates.h) checks against the root frame; optional.
  std::vector<std::pair<std::string, std::string>> feet;
};

// Every source joint the map names, each once, in the order the map names them.
std::vector<std::string> SourceJoints(const SkeletonMap& map);

// The clip's index of a joint the map names; FormatError (exit 4) naming it when the clip lacks it.
int MappedSourceJoint(const mocap::Clip& clip, const SkeletonMap& map, const std::string& name);

// Parses a map; FormatError (exit 4) naming the key on anything malformed.
SkeletonMap LoadSkeletonMap(const std::string& path);

}  // namespace csi::motion
