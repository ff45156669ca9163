// A mocap skeleton and clip: joint tree with rest transforms, per-frame local transforms.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace csi::mocap {

struct MocapJoint {
  std::string name;
  int parent = -1;  // parents come before children; joint 0 is the root
  Eigen::Vector3d rest_translation = Eigen::Vector3d::Zero();  // in the parent frame
  Eigen::Quaterniond rest_rotation = Eigen::Quaterniond::Identity();
};

struct Skeleton {
  std::vector<MocapJoint> joints;
  int Find(const std::string& name) const;  // -1 when absent
  int size() const { return static_cast<int>(joints.size()); }
};

// The largest magnitude a mocap file's coordinate or angle may have, in the file's own units
// (1e6: 10 km in centimetres, a million degrees). Beyond it a value is damage: finite, but its
// velocities overflow downstream. Checked by every mocap reader (BVH, AMC, keypoint text).
constexpr double kMaxMocapValue = 1e6;

// Local (parent-frame) translation and rotation of every joint at every frame. After LoadMocap
// the units are metres and the world is Z-up with the subject's rest pose facing +X.
struct Clip {
  Skeleton skeleton;
  double fps = 0.0;
  int num_frames = 0;
  std::vector<Eigen::Vector3d> translations;   // [frame * joints + joint]
  std::vector<Eigen::Quaterniond> rotations;   // [frame * joints + joint]
  std::string source;                          // file it came from

  const Eigen::Vector3d& translation(int frame, int joint) const { return translations[frame * skeleton.size() + joint]; }
  const Eigen::Quaterniond& rotation(int frame, int joint) const { return rotations[frame * skeleton.size() + joint]; }
  double duration_s() const { return num_frames > 0 ? (num_frames - 1) / fps : 0.0; }
};

// World transforms of every joint at `frame` (world_from_joint, size = joints).
void GlobalPose(const Clip& clip, int frame, std::vector<Eigen::Isometry3d>* world_from_joint);
// World transforms of the rest pose (rest transforms, no animation).
void RestPose(const Skeleton& skeleton, std::vector<Eigen::Isometry3d>* world_from_joint);

// Resamples to `fps`: translations interpolated linearly, rotations by slerp; the last frame
// is kept at or before the original end.
Clip Resample(const Clip& clip, double fps);

// Frames [first, last] (inclusive) as a new clip; throws UsageError when out of range.
Clip Crop(const Clip& clip, int first, int last);

// The frame nearest `seconds` at `fps`, saturated to the int range (NaN: the largest), so that
// a crop at 1e308 s is a frame outside the clip, not the undefined double-to-int conversion.
int FrameAtSeconds(double seconds, double fps);

}  // namespace csi::mocap
