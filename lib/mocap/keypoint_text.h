// Keypoint position files of motion_imitation (Peng et al. 2020): one frame per line, x y z of
// every keypoint, comma separated. Read as a clip of point joints `kp0`, `kp1`, ... under a
// fixed `origin`, so the same targets and maps apply as for skeletal mocap.
#pragma once

#include <string>

#include "mocap/clip.h"

namespace csi::mocap {

// A keypoint file's points per frame (motion_imitation's dog files hold 19). More is a damaged
// file, refused before a skeleton of that many joints is built (a row of a million values took
// 51 s in csi-inspect).
constexpr size_t kMaxKeypoints = 1000;

// Throws InputError (missing) or FormatError (ragged or non-numeric lines, more than kMaxKeypoints
// points, with the line).
Clip ImportKeypointText(const std::string& path, double fps);

}  // namespace csi::mocap
