// A skill manifest (.yaml): which clips, cropped how, make up which labelled skills.
#pragma once

#include <string>
#include <vector>

namespace csi::skills {

struct ManifestEntry {
  std::string name;                   // clip name (default: the source's stem)
  std::string source;                 // resolved path: a motion .npz, or a mocap file (+ map)
  std::string map;                    // resolved skeleton map for mocap sources; "auto" or empty: chosen
  bool accept_quality_warnings = false;  // keep the clip although a quality gate fails
  std::string asf;                    // ASF skeleton of an AMC source (optional)
  double amc_fps = 0.0;               // rate of an AMC source; 0 takes the map's (CMU: 120, some 60)
  // Humanoid contact thresholds of the retargeting (m, m/s); 0 takes the solver's defaults.
  double contact_height = 0.0, contact_speed = 0.0;
  // Crop, inclusive; seconds or frames (of the source). Negative end: to the clip's end.
  double start_s = 0.0, end_s = -1.0;
  int start_frame = -1, end_frame = -1;
  bool reverse = false;               // play backwards (a backward gait from a forward one)
  std::string label;
  std::vector<std::string> captions;  // the first is the canonical one; empty: suggest
  bool loop = false;
  // Mirrored copy under another label (left/right through the robot's mirror map).
  std::string mirror_label;
  std::vector<std::string> mirror_captions;
  int line = 0;                       // where the entry starts, for messages
};

struct Manifest {
  std::string path;
  std::string robot;  // resolved robot yaml
  double fps = 50.0;  // dataset rate
  std::vector<ManifestEntry> clips;
};

// Paths are relative to the manifest; "{data_dir}" in a source expands to `data_dir` (where
// `make data` puts the third-party mocap). FormatError (exit 4) naming the entry's line.
Manifest LoadManifest(const std::string& path, const std::string& data_dir);

}  // namespace csi::skills
