// A mocap clip's units and axes, found from its own data through a map's joints: the length of
// a leg against a human's or a dog's, gravity from the spine (or from the hips above the toes),
// forward from the left-right pairs. Maps may still give them; then the two are compared.
#pragma once

#include <string>
#include <vector>

#include "mocap/clip.h"
#include "mocap/mocap_io.h"
#include "motion/skeleton_map.h"

namespace csi::motion {

// Leg lengths the units are judged by (m): a standing adult's hip-to-ankle chain, and a
// medium dog's bones from hip to toe tip. Measured on the CMU clips in ../shared/data (0.79-0.86;
// the Character Creator rig 0.97) and the Zhang et al. 2018 dog (front 0.40, rear 0.45).
constexpr double kHumanLegM = 0.83;
constexpr double kDogLegM = 0.42;

struct SourceFrame {
  double units_m = 0.0;        // metres per file unit
  std::string units_name;      // "centimetres", ..., or "estimated" when no common unit is near
  double leg_length = 0.0;     // the map's leg in file units
  std::string up_axis;         // +x -x +y -y +z -z
  // The subject's facing in the rest pose, or at frame 0 when the rest pose does not stand
  // like the clip (a dog's T-pose); only a rest-pose facing is compared with a map's.
  std::string forward_axis;
  std::string forward_from;    // "the rest pose" or "frame 0"
};

// From a clip as read (ReadMocapFile: file units and axes). FormatError when the map's joints
// are missing or the clip gives no direction (every joint at one point).
SourceFrame DetectSourceFrame(const mocap::Clip& file_clip, const SkeletonMap& map);

// The import options for this clip: the map's values where it gives them, each checked against
// the data (a warning naming both when they disagree: units off by more than 1.5x, another
// axis), and the data's where it leaves them out.
mocap::ImportOptions ResolveImport(const SkeletonMap& map, const SourceFrame& detected, const std::string& source,
                                   std::vector<std::string>* warnings);

}  // namespace csi::motion
