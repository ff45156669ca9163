#include "mocap/clip.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace csi::mocap {

int Skeleton::Find(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

void GlobalPose(const Clip& clip, int frame, std::vector<Eigen::Isometry3d>* world_from_joint) {
  const int n = clip.skeleton.size();
  world_from_joint->resize(n);
  for (int j = 0; j < n; ++j) {
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = clip.translation(frame, j);
    local.linear() = clip.rotation(frame, j).toRotationMatrix();
    int parent = clip.skeleton.joints[j].parent;
    (*world_from_joint)[j] = parent < 0 ? local : (*world_from_joint)[parent] * local;
  }
}

void RestPose(const Skeleton& skeleton, std::vector<Eigen::Isometry3d>* world_from_joint) {
  world_from_joint->resize(skeleton.size());
  for (int j = 0; j < skeleton.size(); ++j) {
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = skeleton.joints[j].rest_translation;
    local.linear() = skeleton.joints[j].rest_rotation.toRotationMatrix();
    int parent = skeleton.joints[j].parent;
    (*world_from_joint)[j] = parent < 0 ? local : (*world_from_joint)[parent] * local;
  }
}

Clip Resample(const Clip& clip, double fps) {
  if (!(fps > 0)) throw core::UsageError("resampling fps must be positive, got " + std::to_string(fps));
  Clip out;
  out.skeleton = clip.skeleton;
  out.fps = fps;
  out.source = clip.source;
  if (clip.num_frames == 0) return out;
  const int n = clip.skeleton.size();
  out.num_frames = static_cast<int>(std::floor(clip.duration_s() * fps + 1e-9)) + 1;
  out.translations.resize(static_cast<size_t>(out.num_frames) * n);
  out.rotations.resize(static_cast<size_t>(out.num_frames) * n);
  for (int f = 0; f < out.num_frames; ++f) {
    double source_frame = f * clip.fps / fps;
    int a = std::min(static_cast<int>(std::floor(source_frame)), clip.num_frames - 1);
    int b = std::min(a + 1, clip.num_frames - 1);
    double w = source_frame - a;
    for (int j = 0; j < n; ++j) {
      out.translations[f * n + j] = (1 - w) * clip.translation(a, j) + w * clip.translation(b, j);
      out.rotations[f * n + j] = clip.rotation(a, j).slerp(w, clip.rotation(b, j));
    }
  }
  return out;
}

int FrameAtSeconds(double seconds, double fps) {
  const double frame = std::round(seconds * fps);
  if (!(frame < static_cast<double>(std::numeric_limits<int>::max()))) return std::numeric_limits<int>::max();
  if (frame < static_cast<double>(std::numeric_limits<int>::min())) return std::numeric_limits<int>::min();
  return static_cast<int>(frame);
}

Clip Crop(const Clip& clip, int first, int last) {
  if (first < 0 || last >= clip.num_frames || first > last) {
    throw core::UsageError("crop [" + std::to_string(first) + ", " + std::to_string(last) + "] is outside the " +
                               std::to_string(clip.num_frames) + " frames of '" + clip.source + "'",
                           "frames count from 0; the last frame is " + std::to_string(clip.num_frames - 1));
  }
  Clip out = clip;
  const size_t n = clip.skeleton.size();
  out.num_frames = last - first + 1;
  out.translations.assign(clip.translations.begin() + first * n, clip.translations.begin() + (last + 1) * n);
  out.rotations.assign(clip.rotations.begin() + first * n, clip.rotations.begin() + (last + 1) * n);
  return out;
}

}  // namespace csi::mocap
