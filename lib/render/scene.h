// What csi-render draws: tracks of frames (robot poses or mocap skeletons) with overlays.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "render/rasterizer.h"
#include "render/robot_mesh.h"
#include "robot/robot_config.h"

namespace csi::render {

struct TrackFrame {
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();  // robot tracks
  Eigen::VectorXd q;
  std::vector<Eigen::Vector3d> joints;                      // skeleton tracks, world
  std::string label, caption;                               // overlays (datasets, trajectories)
  std::string clip;                                         // clip or trajectory id
};

class Track {
 public:
  // A robot track draws the robot's geometry; a skeleton track (robot == nullptr) draws sticks
  // between `parents`.
  Track(std::string title, double fps, std::shared_ptr<const robot::Robot> robot, std::vector<int> parents = {});

  const std::string& title() const { return title_; }
  double fps() const { return fps_; }
  int num_frames() const { return static_cast<int>(frames_.size()); }
  std::vector<TrackFrame>& frames() { return frames_; }
  const TrackFrame& frame(int f) const { return frames_[std::clamp(f, 0, num_frames() - 1)]; }
  bool is_robot() const { return robot_ != nullptr; }
  // How many trajectories were appended one after another (0 for a motion, a dataset or mocap).
  int pieces() const { return pieces_; }
  void AddPiece() { ++pieces_; }
  // Where the camera looks at frame f, and a size for its distance (m).
  Eigen::Vector3d Focus(int f) const;
  double Size() const;

  // World triangles of the robot at frame f.
  std::vector<Triangle> Triangles(int f) const;
  // Draws frame f: background, shadow, geometry, overlays.
  void Draw(Canvas& canvas, const Camera& camera, int f) const;

 private:
  std::string title_;
  double fps_;
  std::shared_ptr<const robot::Robot> robot_;
  std::vector<LinkMesh> meshes_;
  std::vector<int> parents_;
  std::vector<TrackFrame> frames_;
  int pieces_ = 0;
};

}  // namespace csi::render
