// BVH and FBX clips through assimp, in the file's own units and axes.
#pragma once

#include <string>

#include "mocap/clip.h"

namespace csi::mocap {

// The skeleton is the subtree of the first node (depth-first) whose position is animated;
// frames are the animation's ticks at its ticks-per-second. Uniform scales of the nodes above
// the root (an FBX armature's 100) are baked into the translations. Throws InputError /
// FormatError (no animation, non-uniform scale, unreadable file).
Clip ImportWithAssimp(const std::string& path);

}  // namespace csi::mocap
