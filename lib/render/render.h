// csi-render: videos (.mp4) and contact sheets (.png) of motions, datasets, trajectories and
// mocap, optionally side by side with a second input.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

#include "render/inputs.h"

namespace csi::render {

struct Options {
  std::string input;
  std::string compare;       // a second input shown on the right (mocap | robot, reference | policy)
  std::string output;        // .mp4 video (H.264 where available, else MPEG-4)
  std::string sheet;         // .png contact sheet
  InputOptions inputs;
  std::string size = "640x480";  // one panel
  double fps = 0.0;              // 0: the input's rate
  double start_s = 0.0, end_s = -1.0;
  double azimuth_deg = 30.0, elevation_deg = 15.0, distance = 0.0;  // 0: from the robot's size
  int sheet_frames = 12, sheet_columns = 4;

  void Register(CLI::App& app);
  void Check() const;
  int width() const;
  int height() const;
};

// One output frame at time t (s): every track's panel side by side.
cv::Mat RenderFrame(const std::vector<Track>& tracks, const Options& options, double t);

void Run(const Options& options);

}  // namespace csi::render
