#include "render/scene.h"

#include <algorithm>
#include <cstdio>

#include "robot/kinematics.h"

namespace csi::render {

Track::Track(std::string title, double fps, std::shared_ptr<const robot::Robot> robot, std::vector<int> parents)
    : title_(std::move(title)), fps_(fps), robot_(std::move(robot)), parents_(std::move(parents)) {
  if (robot_) {
    meshes_ = BuildRobotMeshes(robot_->model);
    // Left links a warm tint, right links a cool one, so sides read at a glance.
    for (LinkMesh& m : meshes_) {
      const std::string& name = robot_->model.links()[m.link].name;
      bool left = name.find("left") != std::string::npos || name.find("_l") == name.size() - 2 ||
                  name.rfind("FL", 0) == 0 || name.rfind("RL", 0) == 0;
      bool right = name.find("right") != std::string::npos || name.find("_r") == name.size() - 2 ||
                   name.rfind("FR", 0) == 0 || name.rfind("RR", 0) == 0;
      if (left) m.color = Eigen::Vector3f(0.86f, 0.62f, 0.45f);
      if (right) m.color = Eigen::Vector3f(0.45f, 0.62f, 0.86f);
    }
  }
}

Eigen::Vector3d Track::Focus(int f) const {
  const TrackFrame& fr = frame(f);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  if (robot_) {
    p = fr.root.translation();
  } else if (!fr.joints.empty()) {
    p = fr.joints.front();
  }
  p.z() = 0.55 * Size();
  return p;
}

double Track::Size() const {
  if (robot_) return std::max(0.3, robot_->config.base_height > 0 ? 1.6 * robot_->config.base_height : 1.0);
  double top = 0;
  for (const auto& j : frame(0).joints) top = std::max(top, j.z());
  return std::max(0.3, top);
}

std::vector<Triangle> Track::Triangles(int f) const {
  std::vector<Triangle> triangles;
  if (!robot_) return triangles;
  const TrackFrame& fr = frame(f);
  robot::RobotData data(robot_->model);
  robot::ForwardKinematics(robot_->model, data, fr.root, fr.q);
  for (const LinkMesh& m : meshes_) {
    const Eigen::Isometry3f pose = data.world_from_link[m.link].cast<float>();
    std::vector<Eigen::Vector3f> world(m.vertices.size());
    for (size_t i = 0; i < m.vertices.size(); ++i) world[i] = pose * m.vertices[i];
    for (const auto& t : m.triangles) triangles.push_back({world[t[0]], world[t[1]], world[t[2]], m.color});
  }
  return triangles;
}

void Track::Draw(Canvas& canvas, const Camera& camera, int f) const {
  canvas.DrawBackground(camera);
  const TrackFrame& fr = frame(f);
  if (robot_) {
    std::vector<Triangle> triangles = Triangles(f);
    canvas.DrawShadow(camera, triangles);
    canvas.DrawTriangles(camera, triangles);
  } else {
    for (size_t j = 0; j < fr.joints.size() && j < parents_.size(); ++j) {
      if (parents_[j] < 0) continue;
      canvas.DrawSegment(camera, fr.joints[parents_[j]], fr.joints[j], cv::Scalar(60, 60, 60), 3);
    }
  }
  int y = 22;
  canvas.DrawText(title_, 10, y);
  char line[128];
  std::snprintf(line, sizeof line, "t %.2f s  frame %d", std::clamp(f, 0, num_frames() - 1) / fps_,
                std::clamp(f, 0, num_frames() - 1));
  canvas.DrawText(line, 10, y += 22, 0.5);
  if (!fr.clip.empty()) canvas.DrawText(fr.clip, 10, y += 22, 0.5);
  if (!fr.label.empty()) canvas.DrawText(fr.label, 10, canvas.image().rows - 34, 0.65);
  if (!fr.caption.empty()) canvas.DrawText("\"" + fr.caption + "\"", 10, canvas.image().rows - 12, 0.5);
}

}  // namespace csi::render
