#include "mocap/bvh_check.h"

#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/error.h"
#include "mocap/clip.h"

namespace csi::mocap {
namespace {

[[noreturn]] void Bad(const std::string& path, int line, const std::string& what, const std::string& hint) {
  throw core::FormatError("'" + path + "' line " + std::to_string(line) + ": " + what, hint);
}

// A token as a finite double; false when it is not one.
bool FiniteNumber(const std::string& token, double* value) {
  char* end = nullptr;
  *value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0' && std::isfinite(*value);
}

bool Printable(const std::string& name) {
  for (unsigned char c : name) {
    if (c < 0x20 || c == 0x7f) return false;
  }
  return !name.empty();
}

}  // namespace

void CheckBvhText(const std::string& text, const std::string& path) {
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  long channels = 0;
  std::set<std::string> names;
  std::string joint;  // the ROOT or JOINT whose block is open
  // The hierarchy, up to MOTION.
  bool motion = false;
  while (!motion && std::getline(lines, line)) {
    ++number;
    std::istringstream in(line);
    std::string word;
    if (!(in >> word)) continue;
    if (word == "MOTION") {
      motion = true;
    } else if (word == "ROOT" || word == "JOINT") {
      std::string rest;
      std::getline(in, rest);
      const size_t first = rest.find_first_not_of(" \t"), last = rest.find_last_not_of(" \t\r");
      joint = first == std::string::npos ? "" : rest.substr(first, last - first + 1);
      if (!Printable(joint)) Bad(path, number, word + " has no printable name", "name every joint in plain text");
      if (!names.insert(joint).second) {
        Bad(path, number, "joint name '" + joint + "' is used twice", "every ROOT and JOINT needs its own name");
      }
    } else if (word == "OFFSET") {
      int count = 0;
      for (std::string token; in >> token; ++count) {
        double v = 0;
        if (!FiniteNumber(token, &v) || std::abs(v) > kMaxMocapValue) {
          Bad(path, number, "OFFSET value '" + token.substr(0, 40) + "' of joint '" + joint + "' is not a finite number within +-1e6",
              "an OFFSET is the joint's position in its parent's frame, in the file's units");
        }
      }
      if (count != 3) Bad(path, number, "OFFSET of joint '" + joint + "' has " + std::to_string(count) + " values, not 3", "");
    } else if (word == "CHANNELS") {
      std::string count;
      in >> count;
      double n = 0;
      if (!FiniteNumber(count, &n) || n != std::floor(n) || n < 1 || n > 6) {
        Bad(path, number, "joint '" + joint + "' declares CHANNELS " + count + ", not 1-6",
            "a BVH joint has up to 3 position and 3 rotation channels");
      }
      int listed = 0;
      for (std::string c; in >> c;) ++listed;
      if (listed != static_cast<int>(n)) {
        Bad(path, number, "joint '" + joint + "' declares CHANNELS " + count + " but names " + std::to_string(listed),
            "list one channel name per declared channel");
      }
      channels += static_cast<long>(n);
    }
  }
  if (!motion) throw core::FormatError("'" + path + "' has no MOTION section", "a BVH file ends with its frames");
  if (channels == 0) throw core::FormatError("'" + path + "' declares no channels", "a BVH joint needs CHANNELS");
  // Frames: N and Frame Time: T.
  auto header = [&](const std::string& key) {
    while (std::getline(lines, line)) {
      ++number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      const size_t at = line.find(key);
      if (at == std::string::npos) Bad(path, number, "expected '" + key + "', found '" + line.substr(0, 40) + "'", "");
      std::istringstream in(line.substr(at + key.size()));
      std::string value;
      in >> value;
      return value;
    }
    throw core::FormatError("'" + path + "' ends before its '" + key + "' line", "the file is truncated");
  };
  const std::string frames_text = header("Frames:");
  double frames = 0;
  // Each value takes at least two bytes ("0 "), so no file of B bytes holds more than B / 2 values.
  const double most = static_cast<double>(text.size()) / 2.0 / static_cast<double>(channels);
  if (!FiniteNumber(frames_text, &frames) || frames != std::floor(frames) || frames < 1 || frames > most) {
    Bad(path, number, "Frames: " + frames_text + " is not a count from 1 to " + std::to_string(static_cast<long>(most)) +
                          " (what " + std::to_string(text.size()) + " bytes of " + std::to_string(channels) +
                          "-value rows can hold)",
        "the file is damaged or truncated");
  }
  const std::string time_text = header("Frame Time:");
  double frame_time = 0;
  if (!FiniteNumber(time_text, &frame_time) || frame_time < kMinBvhFrameTime || frame_time > kMaxBvhFrameTime) {
    std::ostringstream bounds;
    bounds << "[" << kMinBvhFrameTime << ", " << kMaxBvhFrameTime << "]";
    Bad(path, number, "Frame Time: " + time_text + " s is outside " + bounds.str(),
        "a 120 Hz recording has Frame Time: 0.00833333");
  }
  // The rows.
  long rows = 0;
  while (std::getline(lines, line)) {
    ++number;
    std::istringstream in(line);
    long values = 0;
    double v = 0;
    for (std::string token; in >> token; ++values) {
      if (!FiniteNumber(token, &v)) Bad(path, number, "'" + token.substr(0, 40) + "' is not a finite number", "");
      if (std::abs(v) > kMaxMocapValue) {
        Bad(path, number, "value " + token.substr(0, 40) + " is beyond +-1e6 (the file's units or degrees)", "the frame row is damaged");
      }
    }
    if (values == 0) continue;
    if (values != channels) {
      Bad(path, number, "a frame of " + std::to_string(values) + " values; the hierarchy declares " +
                            std::to_string(channels) + " channels",
          "every frame row holds one value per declared channel");
    }
    if (++rows > static_cast<long>(frames)) break;
  }
  if (rows != static_cast<long>(frames)) {
    Bad(path, number, std::string(rows > frames ? "more" : "only " + std::to_string(rows)) + " frame rows where Frames: " +
                          frames_text,
        rows > frames ? "set Frames: to the rows' count" : "the file is truncated");
  }
}

}  // namespace csi::mocap
