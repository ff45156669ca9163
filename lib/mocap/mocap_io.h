// Loads any supported mocap file and normalises it: metres, Z up, the rest pose facing +X.
#pragma once

#include <string>

#include "mocap/clip.h"

namespace csi::mocap {

struct ImportOptions {
  // Metres per file unit; 0 takes the format's default (1 for ASF/AMC, which converts itself).
  double units_m = 0.0;
  // The file's up and forward (the subject's facing direction in its rest pose) axes:
  // "+x", "-x", "+y", "-y", "+z", "-z".
  std::string up_axis = "+y";
  std::string forward_axis = "+z";
  std::string asf_path;  // ASF of an AMC file; empty: SUBJECT.asf beside SUBJECT_TRIAL.amc
  double amc_fps = 120.0;  // rate of files that carry none (AMC, keypoint .txt)
};

// The file as it is: lengths in its units, its own axes (units_m, up_axis and forward_axis are
// not applied). InputError (missing), FormatError (malformed).
Clip ReadMocapFile(const std::string& path, const ImportOptions& options);

// Lengths times `units_m` (0: 1), the file's up axis to +Z and forward to +X. UsageError (bad
// axes), FormatError naming the frame and joint of any non-finite value.
void ConvertToWorld(double units_m, const std::string& up_axis, const std::string& forward_axis, Clip* clip);

// ReadMocapFile then ConvertToWorld: .bvh and .fbx through assimp, .amc with its .asf, motion_imitation keypoint .txt. Throws InputError (missing), FormatError
// (malformed), UsageError (bad axes). Every joint position is finite or FormatError.
Clip LoadMocap(const std::string& path, const ImportOptions& options);

// The rotation taking file axes to csi's world (up -> +Z, forward -> +X).
Eigen::Matrix3d FileToWorld(const std::string& up_axis, const std::string& forward_axis);

}  // namespace csi::mocap
