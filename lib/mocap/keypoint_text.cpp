#include "mocap/keypoint_text.h"

#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::mocap {

Clip ImportKeypointText(const std::string& path, double fps) {
  if (!(fps > 0)) throw core::UsageError("keypoint file frame rate must be positive");
  std::istringstream in(core::ReadFile(path));
  std::string line;
  std::vector<std::vector<double>> frames;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<double> values;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      if (values.size() == 3 * kMaxKeypoints) {
        throw core::FormatError(path + ":" + std::to_string(line_no) + ": more than " + std::to_string(3 * kMaxKeypoints) +
                                    " values, " + std::to_string(kMaxKeypoints) + " keypoints at most",
                                "one frame per line: x, y, z of each keypoint");
      }
      size_t begin = field.find_first_not_of(" \t\r");
      if (begin == std::string::npos) continue;
      char* end = nullptr;
      double v = std::strtod(field.c_str() + begin, &end);
      if (end == field.c_str() + begin || field.find_first_not_of(" \t\r", end - field.c_str()) != std::string::npos ||
          !std::isfinite(v)) {
        throw core::FormatError(path + ":" + std::to_string(line_no) + ": '" + field + "' is not a number");
      }
      if (std::abs(v) > kMaxMocapValue) {
        throw core::FormatError(path + ":" + std::to_string(line_no) + ": " + field.substr(begin, 40) + " is beyond +-1e6",
                                "keypoint positions are in the file's units (metres)");
      }
      values.push_back(v);
    }
    if (values.empty() || values.size() % 3 != 0) {
      throw core::FormatError(path + ":" + std::to_string(line_no) + ": " + std::to_string(values.size()) +
                                  " values, expected x y z per keypoint",
                              "motion_imitation keypoint files hold 3 values per keypoint per line");
    }
    if (!frames.empty() && values.size() != frames.front().size()) {
      throw core::FormatError(path + ":" + std::to_string(line_no) + ": " + std::to_string(values.size()) +
                              " values, the first frame has " + std::to_string(frames.front().size()));
    }
    frames.push_back(std::move(values));
  }
  if (frames.empty()) throw core::FormatError(path + ": no frames");
  Clip clip;
  clip.source = path;
  clip.fps = fps;
  clip.num_frames = static_cast<int>(frames.size());
  const int points = static_cast<int>(frames.front().size() / 3);
  clip.skeleton.joints.push_back({"origin", -1, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()});
  for (int k = 0; k < points; ++k) {
    Eigen::Vector3d p(frames[0][3 * k], frames[0][3 * k + 1], frames[0][3 * k + 2]);
    clip.skeleton.joints.push_back({"kp" + std::to_string(k), 0, p, Eigen::Quaterniond::Identity()});
  }
  for (const auto& frame : frames) {
    clip.translations.push_back(Eigen::Vector3d::Zero());
    clip.rotations.push_back(Eigen::Quaterniond::Identity());
    for (int k = 0; k < points; ++k) {
      clip.translations.emplace_back(frame[3 * k], frame[3 * k + 1], frame[3 * k + 2]);
      clip.rotations.push_back(Eigen::Quaterniond::Identity());
    }
  }
  return clip;
}

}  // namespace csi::mocap
