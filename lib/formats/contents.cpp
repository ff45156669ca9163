#include "formats/contents.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include "formats/artifact.h"

namespace csi::formats {
namespace {

// Readers take fps as a rate to divide by and to step clocks with; a day per frame or a
// million frames per second is a damaged header, not a recording.
constexpr double kMaxFps = 1e5;

std::string Number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

void CheckFps(const nlohmann::json& meta, std::vector<std::string>& problems) {
  if (!meta.contains("fps")) return;  // the layout check names a missing key
  const nlohmann::json& fps = meta["fps"];
  if (!fps.is_number()) {
    problems.push_back("meta fps is " + fps.dump() + ", expected a number of frames per second");
  } else if (!(fps.get<double>() > 0 && fps.get<double>() <= kMaxFps)) {
    problems.push_back("meta fps is " + fps.dump() + ", expected in (0, " + Number(kMaxFps) + "]");
  }
}

void CheckString(const nlohmann::json& meta, const char* key, std::vector<std::string>& problems) {
  if (meta.contains(key) && !meta[key].is_string()) {
    problems.push_back(std::string("meta ") + key + " is " + meta[key].dump() + ", expected a string");
  }
}

void CheckNames(const nlohmann::json& meta, const char* key, bool non_empty, std::vector<std::string>& problems) {
  if (!meta.contains(key)) return;
  const nlohmann::json& names = meta[key];
  if (!names.is_array()) {
    problems.push_back(std::string("meta ") + key + " is " + names.dump().substr(0, 60) + ", expected a list of names");
    return;
  }
  if (non_empty && names.empty()) problems.push_back(std::string("meta ") + key + " is empty");
  for (size_t i = 0; i < names.size(); ++i) {
    if (!names[i].is_string()) {
      problems.push_back(std::string("meta ") + key + "[" + std::to_string(i) + "] is " + names[i].dump().substr(0, 60) +
                   ", expected a name");
      return;
    }
  }
}

// The flat index of the first non-finite value of a float array, or -1; read in place, as a
// trajectories file can be hundreds of megabytes.
template <typename T>
int64_t FirstNonFinite(const Array& array, double* value) {
  const int64_t count = array.size();
  for (int64_t i = 0; i < count; ++i) {
    T v;
    std::memcpy(&v, array.bytes.data() + i * sizeof(T), sizeof(T));
    if (!std::isfinite(v)) {
      *value = static_cast<double>(v);
      return i;
    }
  }
  return -1;
}

// The first non-finite value of a float field, by its index ("[3, 0]").
void CheckFinite(const Artifact& artifact, const std::string& name, std::vector<std::string>& problems) {
  if (!artifact.Has(name)) return;
  const Array& array = artifact.Get(name);
  double value = 0;
  int64_t flat = -1;
  if (array.dtype == DType::kFloat32) flat = FirstNonFinite<float>(array, &value);
  if (array.dtype == DType::kFloat64) flat = FirstNonFinite<double>(array, &value);
  if (flat < 0) return;
  std::vector<int64_t> index(array.shape.size());
  for (int d = array.rank() - 1; d >= 0; --d) {
    index[d] = flat % array.shape[d];
    flat /= array.shape[d];
  }
  std::string where;
  for (int64_t k : index) where += (where.empty() ? "" : ", ") + std::to_string(k);
  problems.push_back("field '" + name + "' holds " + Number(value) + " at [" + where + "]: finite values expected");
}

void CheckFrames(const Artifact& artifact, std::vector<std::string>& problems) {
  const nlohmann::json& meta = artifact.meta();
  CheckFps(meta, problems);
  CheckString(meta, "robot", problems);
  for (const char* key : {"joint_names", "ee_names", "foot_names"}) CheckNames(meta, key, false, problems);
  for (const char* field : {"root_pos", "root_quat", "joint_pos", "joint_vel", "root_lin_vel", "root_ang_vel", "ee_pos"})
    CheckFinite(artifact, field, problems);
  const std::vector<double> quat = artifact.Get("root_quat").AsDoubles();
  for (size_t frame = 0; frame * 4 < quat.size(); ++frame) {
    const double* q = &quat[frame * 4];
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::isfinite(norm) && std::abs(norm - 1) > 1e-2) {
      problems.push_back("field 'root_quat' row " + std::to_string(frame) + " has norm " + Number(norm) +
                   ": unit quaternions expected");
      return;
    }
  }
}

void CheckDataset(const Artifact& artifact, std::vector<std::string>& problems) {
  const nlohmann::json& meta = artifact.meta();
  const int64_t frames = artifact.Get("root_pos").shape[0];
  const std::vector<int64_t> start = artifact.Get("clip_start").Values<int64_t>();
  const std::vector<int64_t> length = artifact.Get("clip_length").Values<int64_t>();
  const std::vector<int32_t> label = artifact.Get("clip_label").Values<int32_t>();
  const int64_t clips = static_cast<int64_t>(start.size());
  if (clips == 0) problems.push_back("the dataset holds no clip (clip_start is empty)");

  int64_t labels = -1;  // unknown: the label table itself is broken
  const nlohmann::json& table = meta["labels"];
  if (!table.is_array() || table.empty()) {
    problems.push_back("meta labels is " + table.dump().substr(0, 60) + ", expected a non-empty list of {name, captions}");
  } else {
    labels = static_cast<int64_t>(table.size());
    for (int64_t l = 0; l < labels; ++l) {
      const nlohmann::json& entry = table[l];
      const bool named = entry.is_object() && entry.contains("name") && entry["name"].is_string();
      const bool captioned = entry.is_object() && (!entry.contains("captions") || entry["captions"].is_array());
      if (!named || !captioned) {
        problems.push_back("meta labels[" + std::to_string(l) + "] is " + entry.dump().substr(0, 60) +
                     ", expected {name: string, captions: [strings]}");
        labels = -1;
        break;
      }
    }
  }
  const nlohmann::json& clip_table = meta["clips"];
  if (!clip_table.is_array() || static_cast<int64_t>(clip_table.size()) != clips) {
    problems.push_back("meta clips is " + clip_table.dump().substr(0, 60) + ", expected a list of " +
                 std::to_string(clips) + " {name, source}, one per clip");
  }
  std::vector<int64_t> clips_of_label(labels > 0 ? labels : 0, 0);
  for (int64_t c = 0; c < clips; ++c) {
    const std::string clip = "clip " + std::to_string(c);
    if (start[c] < 0 || start[c] >= frames) {
      problems.push_back(clip + " clip_start " + std::to_string(start[c]) + " is outside the " + std::to_string(frames) +
                   " frames");
    } else if (length[c] < 2 || length[c] > frames - start[c]) {
      problems.push_back(clip + " clip_length " + std::to_string(length[c]) + " from frame " + std::to_string(start[c]) +
                   " does not fit the " + std::to_string(frames) + " frames (at least 2: one transition)");
    }
    if (labels > 0) {
      if (label[c] < 0 || label[c] >= labels) {
        problems.push_back(clip + " clip_label " + std::to_string(label[c]) + " is outside the " + std::to_string(labels) +
                     " labels");
      } else {
        ++clips_of_label[label[c]];
      }
    }
  }
  for (int64_t l = 0; l < static_cast<int64_t>(clips_of_label.size()); ++l) {
    if (clips_of_label[l] == 0 && clips > 0) {
      problems.push_back("label " + std::to_string(l) + " '" + table[l]["name"].get<std::string>() +
                   "' has no clip: every skill needs a reference");
    }
  }
}

void CheckTrajectories(const Artifact& artifact, std::vector<std::string>& problems) {
  const nlohmann::json& meta = artifact.meta();
  CheckFps(meta, problems);
  CheckString(meta, "robot", problems);
  CheckNames(meta, "label_names", true, problems);
  const Array& states = artifact.Get("states");
  if (states.shape[0] == 0 || states.shape[1] == 0) {
    problems.push_back("field 'states' has shape " + states.ShapeString() + ": at least one trajectory of one step expected");
  }
  CheckFinite(artifact, "states", problems);
  CheckFinite(artifact, "root_pos", problems);
  const nlohmann::json& layout = meta["state_layout"];
  if (!layout.is_array()) {
    problems.push_back("meta state_layout is " + layout.dump().substr(0, 60) + ", expected a list of {name, offset, size}");
  } else {
    for (size_t i = 0; i < layout.size(); ++i) {
      const nlohmann::json& s = layout[i];
      const bool typed = s.is_object() && s.contains("name") && s["name"].is_string() && s.contains("offset") &&
                         s["offset"].is_number_integer() && s.contains("size") && s["size"].is_number_integer();
      if (!typed || s["offset"].get<int64_t>() < 0 || s["size"].get<int64_t>() < 0 ||
          s["offset"].get<int64_t>() + s["size"].get<int64_t>() > states.shape[2]) {
        problems.push_back("meta state_layout[" + std::to_string(i) + "] is " + s.dump().substr(0, 60) +
                     ", expected {name, offset, size} inside the " + std::to_string(states.shape[2]) +
                     " state columns");
        break;
      }
    }
  }
  const nlohmann::json& names = meta["label_names"];
  if (names.is_array() && !names.empty()) {
    const int64_t labels = static_cast<int64_t>(names.size());
    const std::vector<int32_t> commanded = artifact.Get("labels").Values<int32_t>();
    const int64_t steps = states.shape[1];
    for (size_t i = 0; i < commanded.size(); ++i) {
      if (commanded[i] < 0 || commanded[i] >= labels) {
        problems.push_back("field 'labels' holds " + std::to_string(commanded[i]) + " at trajectory " +
                     std::to_string(i / steps) + ", step " + std::to_string(i % steps) + ", outside the " +
                     std::to_string(labels) + " label_names");
        break;
      }
    }
  }
}

}  // namespace

std::vector<std::string> ValidateContents(const Artifact& artifact) {
  std::vector<std::string> problems;
  const std::string& format = artifact.format();
  if (format == "motion" || format == "dataset") CheckFrames(artifact, problems);
  if (format == "dataset") CheckDataset(artifact, problems);
  if (format == "trajectories") CheckTrajectories(artifact, problems);
  return problems;
}

}  // namespace csi::formats
