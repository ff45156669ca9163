#include "render/camera.h"

#include <cmath>

namespace csi::render {

Camera Camera::LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int width, int height,
                      double fov_y_deg) {
  Camera c;
  c.width = width;
  c.height = height;
  c.fov_y_deg = fov_y_deg;
  Eigen::Vector3d forward = (target - eye).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(forward.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d right = forward.cross(up).normalized();
  Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d world_from_camera;
  world_from_camera.col(0) = right;
  world_from_camera.col(1) = down;
  world_from_camera.col(2) = forward;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = world_from_camera;
  pose.translation() = eye;
  c.camera_from_world = pose.inverse();
  return c;
}

Camera Camera::Orbit(const Eigen::Vector3d& target, double azimuth_deg, double elevation_deg, double distance,
                     int width, int height) {
  double az = azimuth_deg * M_PI / 180, el = elevation_deg * M_PI / 180;
  Eigen::Vector3d eye = target + distance * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                                           std::sin(el));
  return LookAt(eye, target, width, height);
}

double Camera::focal_px() const { return 0.5 * height / std::tan(0.5 * fov_y_deg * M_PI / 180); }

Eigen::Vector3d Camera::Project(const Eigen::Vector3d& point_in_world) const {
  Eigen::Vector3d p = camera_from_world * point_in_world;
  double f = focal_px();
  if (p.z() <= 1e-9) return Eigen::Vector3d(0, 0, p.z());
  return Eigen::Vector3d(0.5 * width + f * p.x() / p.z(), 0.5 * height + f * p.y() / p.z(), p.z());
}

void Camera::Ray(double x, double y, Eigen::Vector3d* origin, Eigen::Vector3d* direction) const {
  double f = focal_px();
  Eigen::Isometry3d world_from_camera = camera_from_world.inverse();
  *origin = world_from_camera.translation();
  *direction = (world_from_camera.linear() * Eigen::Vector3d((x - 0.5 * width) / f, (y - 0.5 * height) / f, 1.0)).normalized();
}

}  // namespace csi::render
