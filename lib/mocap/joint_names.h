// Joint names as exporters spell them. The same skeleton reaches users with a namespace
// (`mixamorig:Hips`), a character prefix (`Character1_Hips`), end sites named three ways
// (`EndSite_LeftToe`, `LeftToe_end`, `LeftToe_End`) and another case; a map names each joint
// once and matches through the key below, so none of that is spelled out per map.
#pragma once

#include <string>

#include "mocap/clip.h"

namespace csi::mocap {

// The comparison key of a joint name: the part after the last ':' (a namespace), without a
// `Character<N>_` prefix, an end site as "<parent name>end", lower case, letters and digits
// only. "mixamorig:LeftUpLeg", "Character1_LeftUpLeg" and "left_up_leg" share "leftupleg";
// "EndSite_LeftToe" and "LeftToe_end" share "lefttoeend".
std::string JointKey(const std::string& name);

// The joint spelled `name`, or else the one joint with its key; -1 when none (or when two
// joints share the key and none is spelled exactly, which would be a guess).
int FindJoint(const Skeleton& skeleton, const std::string& name);

}  // namespace csi::mocap
