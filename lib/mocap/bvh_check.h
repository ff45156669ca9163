// A BVH file's text checked before assimp reads it. Assimp's BVH reader believes the file: its
// `Frames:` count becomes one allocation (1e9 ran out of memory), a `Frame Time:` of 0 became an
// infinite frame rate that crashed csi-render, and rows with more or fewer values than the
// hierarchy's channels were read shifted without a word. This walks the hierarchy and the motion
// rows without building anything and refuses what no real file holds.
#pragma once

#include <string>

namespace csi::mocap {

// The bounds of a BVH frame time, seconds: 10 kHz to 0.1 Hz (mocap runs at 24-1000 Hz).
constexpr double kMinBvhFrameTime = 1e-4, kMaxBvhFrameTime = 10.0;

// ROOT/JOINT names unique and printable, CHANNELS 1..6 per joint, `Frames:` at least 1 and no
// more than the bytes can hold, `Frame Time:` finite within the bounds above, and exactly
// `Frames` rows of exactly the channels' count of finite numbers. Throws core::FormatError
// naming the file, the line and the value.
void CheckBvhText(const std::string& text, const std::string& path);

}  // namespace csi::mocap
