// A pinhole camera: world points -> pixels and depth; a follow camera around a target.
#pragma once

#include <Eigen/Geometry>

namespace csi::render {

struct Camera {
  int width = 640, height = 480;
  double fov_y_deg = 45.0;
  Eigen::Isometry3d camera_from_world = Eigen::Isometry3d::Identity();  // camera looks along +z, y down

  // Looking from `eye` at `target` with Z up in the world.
  static Camera LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int width, int height,
                       double fov_y_deg = 45.0);
  // A camera at `distance` from `target`, `azimuth_deg` around Z from +X (0: in front of a robot
  // facing +X), `elevation_deg` above the horizon.
  static Camera Orbit(const Eigen::Vector3d& target, double azimuth_deg, double elevation_deg, double distance,
                      int width, int height);

  double focal_px() const;
  // Pixel (x right, y down) and depth along the view axis; depth <= 0 is behind the camera.
  Eigen::Vector3d Project(const Eigen::Vector3d& point_in_world) const;
  // The world-space ray through pixel (x, y): origin and unit direction.
  void Ray(double x, double y, Eigen::Vector3d* origin, Eigen::Vector3d* direction) const;
};

}  // namespace csi::render
