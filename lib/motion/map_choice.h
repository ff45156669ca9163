// `--map auto`: which shipped skeleton map fits a mocap skeleton. A map fits when every source
// joint it names is in the skeleton (compared by mocap::JointKey, so prefixes, separators and
// end-site spellings do not matter); among the maps for the robot the one naming the most joints
// wins, so a specific family beats a general one.
#pragma once

#include <string>
#include <vector>

#include "mocap/clip.h"
#include "motion/skeleton_map.h"

namespace csi::motion {

// The shipped maps: data/maps/*.yaml under the working directory, else under this build's
// source tree; sorted by path.
std::vector<std::string> ShippedMapPaths();

// The map's source joints the skeleton lacks (empty: it fits).
std::vector<std::string> MissingJoints(const SkeletonMap& map, const mocap::Skeleton& skeleton);

// The shipped map for `robot` that fits; FormatError (exit 4) naming every family known for the
// robot and the joints each looked for and missed. `source` names the clip in messages.
SkeletonMap ChooseMap(const mocap::Skeleton& skeleton, const std::string& robot, const std::string& source);

// The families of every shipped map (any robot) that fit, most specific first.
std::vector<std::string> FittingFamilies(const mocap::Skeleton& skeleton);

// The first shipped map of the most specific fitting family (any robot), for reading a clip's
// units and axes without a robot; false when none fits.
bool AnyFittingMap(const mocap::Skeleton& skeleton, SkeletonMap* map);

}  // namespace csi::motion
