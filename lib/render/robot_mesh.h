// Triangle meshes of a robot's geometry (visuals, else collisions), one per link, in link frames.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "robot/robot_model.h"

namespace csi::render {

struct LinkMesh {
  int link = 0;
  std::vector<Eigen::Vector3f> vertices;    // link frame
  std::vector<Eigen::Vector3i> triangles;   // counter-clockwise seen from outside
  Eigen::Vector3f color = Eigen::Vector3f(0.75f, 0.75f, 0.78f);  // linear RGB 0..1
};

// Boxes, cylinders, spheres and capsules tessellated (`segments` around), meshes as loaded.
std::vector<LinkMesh> BuildRobotMeshes(const robot::RobotModel& model, int segments = 16);

}  // namespace csi::render
