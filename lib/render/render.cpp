#include "render/render.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "charts/charts.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"
#include "core/options.h"
#include "core/progress.h"

namespace csi::render {
namespace fs = std::filesystem;
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Writes through `NAME.tmp.EXT` (the extension picks the container) and renames on success.
class VideoFile {
 public:
  VideoFile(const std::string& path, double fps, cv::Size size) : path_(path) {
    tmp_ = path + ".tmp.mp4";
    for (const char* codec : {"avc1", "mp4v"}) {
      writer_.open(tmp_, cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]), fps, size);
      if (writer_.isOpened()) {
        codec_ = codec;
        break;
      }
    }
    if (!writer_.isOpened()) {
      throw core::FailureError("OpenCV cannot write '" + path + "' with H.264 or MPEG-4",
                               "check that OpenCV was built with FFmpeg (libopencv-videoio)");
    }
  }
  ~VideoFile() {
    if (!committed_) {
      writer_.release();
      fs::remove(tmp_);
    }
  }
  void Write(const cv::Mat& frame) { writer_.write(frame); }
  void Commit() {
    writer_.release();
    fs::rename(tmp_, path_);
    committed_ = true;
  }
  const std::string& codec() const { return codec_; }

 private:
  std::string path_, tmp_, codec_;
  cv::VideoWriter writer_;
  bool committed_ = false;
};

}  // namespace

void Options::Register(CLI::App& app) {
  app.add_option("input", input, "motion, dataset or trajectories .npz, or a mocap clip")->required();
  app.add_option("--compare", compare, "a second input drawn on the right");
  app.add_option("-o,--output", output, "video to write (.mp4)");
  app.add_option("--sheet", sheet, "contact sheet to write (.png)");
  app.add_option("--robot", inputs.robot, "robot yaml (default: data/robots/NAME/NAME.yaml from the artifact)");
  core::AddPackagePathOption(app, &inputs.package_paths);
  app.add_option("--clip", inputs.clip, "dataset: render one clip (default: all in sequence)");
  app.add_option("--trajectory", inputs.trajectories,
                 "trajectories: which (default 0); several play one after another, each from the origin");
  app.add_option("--play", inputs.play,
                 "trajectories, by their labels instead of --trajectory: each_skill (the first of each skill) or switch_chain "
                 "(for each skill the first switching to the next)")
      ->excludes("--trajectory");
  app.add_option("--map", inputs.map, "mocap: skeleton map giving the file's units and axes");
  app.add_option("--units_m", inputs.units_m, "mocap without a map: metres per file unit");
  app.add_option("--up_axis", inputs.up_axis, "mocap without a map: the file's up axis");
  app.add_option("--forward_axis", inputs.forward_axis, "mocap without a map: the file's forward axis");
  app.add_option("--size", size, "panel size WIDTHxHEIGHT");
  app.add_option("--fps", fps, "video rate (default: the input's)");
  app.add_option("--start", start_s, "first time drawn, s");
  app.add_option("--end", end_s, "last time drawn, s (negative: the end)");
  app.add_option("--azimuth_deg", azimuth_deg, "camera azimuth around the robot (0: in front)");
  app.add_option("--elevation_deg", elevation_deg, "camera elevation above the horizon");
  app.add_option("--distance", distance, "camera distance, m (0: from the robot's size)");
  app.add_option("--sheet_frames", sheet_frames, "frames on the contact sheet (0: a row of --sheet_columns per trajectory played)");
  app.add_option("--sheet_columns", sheet_columns, "columns of the contact sheet");
}

int Options::width() const { return std::atoi(size.c_str()); }
int Options::height() const {
  size_t x = size.find('x');
  return x == std::string::npos ? 0 : std::atoi(size.c_str() + x + 1);
}

void Options::Check() const {
  if (output.empty() && sheet.empty()) throw core::UsageError("nothing to write", "pass -o VIDEO.mp4 and/or --sheet SHEET.png");
  if (!output.empty() && !EndsWith(output, ".mp4")) throw core::UsageError("video '" + output + "' must end in .mp4");
  if (!sheet.empty() && !EndsWith(sheet, ".png")) throw core::UsageError("sheet '" + sheet + "' must end in .png");
  if (width() < 64 || height() < 64 || width() > 4096 || height() > 4096 || size.find('x') == std::string::npos) {
    throw core::UsageError("--size '" + size + "' is not WIDTHxHEIGHT within 64..4096", "e.g. --size 640x480");
  }
  if (fps < 0 || fps > 240) throw core::UsageError("--fps " + std::to_string(fps) + " is out of range");
  if (end_s >= 0 && end_s <= start_s) throw core::UsageError("--end must be after --start");
  if (sheet_frames < 0 || sheet_columns < 1) {
    throw core::UsageError("--sheet_frames " + std::to_string(sheet_frames) + " / --sheet_columns " + std::to_string(sheet_columns) +
                           ": frames must be 0 or more, columns positive");
  }
}

cv::Mat RenderFrame(const std::vector<Track>& tracks, const Options& options, double t) {
  std::vector<cv::Mat> panels;
  for (const Track& track : tracks) {
    int f = static_cast<int>(std::lround(t * track.fps()));
    double distance = options.distance > 0 ? options.distance : 1.8 * track.Size() + 0.5;
    // The camera follows the root around a robot facing +X, at the chosen azimuth.
    Camera camera = Camera::Orbit(track.Focus(f), options.azimuth_deg, options.elevation_deg, distance, options.width(),
                                  options.height());
    Canvas canvas(options.width(), options.height());
    track.Draw(canvas, camera, f);
    panels.push_back(canvas.image());
  }
  cv::Mat frame;
  cv::hconcat(panels, frame);
  return frame;
}

void Run(const Options& options) {
  options.Check();
  core::LogHeading("loading");
  std::vector<Track> tracks;
  tracks.push_back(LoadTrack(options.input, options.inputs));
  if (!options.compare.empty()) tracks.push_back(LoadTrack(options.compare, options.inputs));
  double duration = 0;
  for (const Track& t : tracks) duration = std::max(duration, (t.num_frames() - 1) / t.fps());
  double fps = options.fps > 0 ? options.fps : tracks.front().fps();
  double end = options.end_s < 0 ? duration : std::min(options.end_s, duration);
  if (options.start_s > end) {
    throw core::UsageError("--start " + std::to_string(options.start_s) + " s is after the end (" + std::to_string(duration) + " s)");
  }
  const int frames = static_cast<int>(std::floor((end - options.start_s) * fps + 1e-9)) + 1;
  core::LogInfo(tracks.size(), " panel(s), ", frames, " frames at ", fps, " fps, ", options.size, " each");

  core::LogHeading("rendering");
  std::unique_ptr<VideoFile> video;
  cv::Size size(options.width() * static_cast<int>(tracks.size()), options.height());
  if (!options.output.empty()) video = std::make_unique<VideoFile>(options.output, fps, size);
  // 0 frames: a row per trajectory played (one row for anything else).
  const int sheet_frames = options.sheet_frames > 0 ? options.sheet_frames
                                                    : options.sheet_columns * std::max(1, tracks.front().pieces());
  std::vector<int> sheet_at;
  for (int k = 0; k < sheet_frames; ++k) {
    sheet_at.push_back(sheet_frames == 1 ? 0 : static_cast<int>(std::lround(double(k) * (frames - 1) / (sheet_frames - 1))));
  }
  std::vector<cv::Mat> sheet_images;
  core::Progress progress("render", frames, "frames");
  for (int k = 0; k < frames; ++k) {
    core::ThrowIfInterrupted();
    bool for_sheet = !options.sheet.empty() && std::find(sheet_at.begin(), sheet_at.end(), k) != sheet_at.end();
    if (!video && !for_sheet) continue;
    cv::Mat frame = RenderFrame(tracks, options, options.start_s + k / fps);
    if (video) video->Write(frame);
    if (for_sheet) {
      cv::Mat small;
      cv::resize(frame, small, cv::Size(frame.cols / 2, frame.rows / 2), 0, 0, cv::INTER_AREA);
      sheet_images.push_back(small);
    }
    progress.Update(k + 1);
  }
  progress.Finish();
  if (video) {
    video->Commit();
    core::LogInfo("video ", options.output, " (", video->codec(), ")");
    std::printf("%s\n", options.output.c_str());
  }
  if (!options.sheet.empty()) {
    const int columns = std::min(options.sheet_columns, static_cast<int>(sheet_images.size()));
    const int rows = (static_cast<int>(sheet_images.size()) + columns - 1) / columns;
    cv::Mat sheet(rows * sheet_images[0].rows, columns * sheet_images[0].cols, CV_8UC3, cv::Scalar(255, 255, 255));
    for (size_t i = 0; i < sheet_images.size(); ++i) {
      int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
      sheet_images[i].copyTo(sheet(cv::Rect(c * sheet_images[0].cols, r * sheet_images[0].rows, sheet_images[0].cols,
                                            sheet_images[0].rows)));
    }
    charts::WritePng(options.sheet, sheet);
    std::printf("%s\n", options.sheet.c_str());
  }
}

}  // namespace csi::render
