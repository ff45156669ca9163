#include "mocap/mocap_io.h"

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mocap/asf_amc.h"
#include "mocap/assimp_import.h"
#include "mocap/keypoint_text.h"

namespace csi::mocap {
namespace fs = std::filesystem;
namespace {

Eigen::Vector3d ParseAxis(const std::string& text) {
  if (text.size() == 2 && (text[0] == '+' || text[0] == '-') && text[1] >= 'x' && text[1] <= 'z') {
    Eigen::Vector3d v = Eigen::Vector3d::Unit(text[1] - 'x');
    return text[0] == '-' ? -v : v;
  }
  throw core::UsageError("bad axis '" + text + "'", "use one of +x, -x, +y, -y, +z, -z");
}

}  // namespace

Eigen::Matrix3d FileToWorld(const std::string& up_axis, const std::string& forward_axis) {
  Eigen::Vector3d up = ParseAxis(up_axis), forward = ParseAxis(forward_axis);
  if (std::abs(up.dot(forward)) > 0.5) {
    throw core::UsageError("up axis '" + up_axis + "' and forward axis '" + forward_axis + "' are not perpendicular");
  }
  // Rows: the file directions that become world X (forward), Y (left = up x forward), Z (up).
  Eigen::Matrix3d world_from_file;
  world_from_file.row(0) = forward;
  world_from_file.row(1) = up.cross(forward);
  world_from_file.row(2) = up;
  return world_from_file;
}

Clip ReadMocapFile(const std::string& path, const ImportOptions& options) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!core::FileExists(path)) {
    throw core::InputError("no such file: '" + path + "'", "check the mocap path");
  }
  Clip clip;
  if (ext == ".bvh" || ext == ".fbx") {
    clip = ImportWithAssimp(path);
  } else if (ext == ".amc") {
    std::string asf = options.asf_path;
    if (asf.empty()) {
      std::string stem = fs::path(path).stem().string();
      asf = (fs::path(path).parent_path() / (stem.substr(0, stem.find('_')) + ".asf")).string();
    }
    if (!core::FileExists(asf)) {
      throw core::InputError("no ASF skeleton for '" + path + "' (looked for '" + asf + "')",
                             "pass the skeleton with --asf SUBJECT.asf");
    }
    clip = ImportAsfAmc(asf, path, options.amc_fps);
  } else if (ext == ".txt") {
    clip = ImportKeypointText(path, options.amc_fps);
  } else {
    throw core::UsageError("unsupported mocap file '" + path + "'",
                           "csi reads .bvh, .fbx, .asf/.amc and motion_imitation keypoint .txt files");
  }
  return clip;
}

void ConvertToWorld(double units_m, const std::string& up_axis, const std::string& forward_axis, Clip* clip_to_convert) {
  Clip& clip = *clip_to_convert;
  const std::string& path = clip.source;
  double units = units_m > 0 ? units_m : 1.0;  // ASF/AMC and keypoint files are metres
  Eigen::Matrix3d world_from_file = FileToWorld(up_axis, forward_axis);
  Eigen::Quaterniond rotation(world_from_file);
  const int n = clip.skeleton.size();
  for (int j = 0; j < n; ++j) {
    MocapJoint& joint = clip.skeleton.joints[j];
    joint.rest_translation *= units;
    if (j == 0) {
      joint.rest_translation = world_from_file * joint.rest_translation;
      joint.rest_rotation = rotation * joint.rest_rotation;
    }
  }
  for (int f = 0; f < clip.num_frames; ++f) {
    for (int j = 0; j < n; ++j) {
      Eigen::Vector3d& t = clip.translations[f * n + j];
      t *= units;
      if (j == 0) {
        t = world_from_file * t;
        clip.rotations[f * n] = rotation * clip.rotations[f * n];
      }
      if (!t.allFinite() || !clip.rotations[f * n + j].coeffs().allFinite()) {
        throw core::FormatError("'" + path + "' frame " + std::to_string(f) + " joint '" + clip.skeleton.joints[j].name +
                                "' is not finite");
      }
    }
  }
}

Clip LoadMocap(const std::string& path, const ImportOptions& options) {
  Clip clip = ReadMocapFile(path, options);
  ConvertToWorld(options.units_m, options.up_axis, options.forward_axis, &clip);
  return clip;
}

}  // namespace csi::mocap
