#include "render/rasterizer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace csi::render {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

cv::Vec3b ToBgr(const Eigen::Vector3f& rgb) {
  auto c = [](float v) { return static_cast<uchar>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return cv::Vec3b(c(rgb.z()), c(rgb.y()), c(rgb.x()));
}

}  // namespace

Canvas::Canvas(int width, int height)
    : image_(height, width, CV_8UC3, cv::Scalar(0, 0, 0)),
      depth_(static_cast<size_t>(width) * height, kInf),
      ground_(static_cast<size_t>(width) * height, 0) {}

Eigen::Vector3d Canvas::LightDirection() { return Eigen::Vector3d(-0.35, -0.25, -1.0).normalized(); }

void Canvas::DrawBackground(const Camera& camera, double checker_m) {
  const int w = image_.cols, h = image_.rows;
  const Eigen::Vector3f sky_top(0.55f, 0.68f, 0.85f), sky_bottom(0.85f, 0.89f, 0.93f);
  const Eigen::Vector3f light_square(0.82f, 0.82f, 0.80f), dark_square(0.62f, 0.63f, 0.62f);
  // Rays from the camera's pose and focal length, without re-inverting it for every pixel.
  const Eigen::Isometry3d world_from_camera = camera.camera_from_world.inverse();
  const Eigen::Vector3d origin = world_from_camera.translation();
  const Eigen::Matrix3d rotation = world_from_camera.linear();
  const double f = camera.focal_px();
  const Eigen::Vector3d forward = rotation.col(2);
  std::fill(depth_.begin(), depth_.end(), kInf);
  std::fill(ground_.begin(), ground_.end(), 0);
  for (int y = 0; y < h; ++y) {
    cv::Vec3b* row = image_.ptr<cv::Vec3b>(y);
    for (int x = 0; x < w; ++x) {
      Eigen::Vector3d direction = rotation * Eigen::Vector3d((x + 0.5 - 0.5 * w) / f, (y + 0.5 - 0.5 * h) / f, 1.0);
      direction.normalize();
      if (direction.z() < -1e-6 && origin.z() > 0) {
        double t = -origin.z() / direction.z();
        Eigen::Vector3d p = origin + t * direction;
        bool light = (static_cast<long>(std::floor(p.x() / checker_m)) + static_cast<long>(std::floor(p.y() / checker_m))) % 2 == 0;
        float fog = static_cast<float>(std::min(1.0, t / 40.0));
        Eigen::Vector3f color = (light ? light_square : dark_square) * (1 - fog) + sky_bottom * fog;
        row[x] = ToBgr(color);
        depth_[static_cast<size_t>(y) * w + x] = static_cast<float>(t * direction.dot(forward));
        ground_[static_cast<size_t>(y) * w + x] = 1;
      } else {
        float s = static_cast<float>(y) / h;
        row[x] = ToBgr(sky_top * (1 - s) + sky_bottom * s);
      }
    }
  }
}

void Canvas::DrawShadow(const Camera& camera, const std::vector<Triangle>& triangles) {
  const Eigen::Vector3d light = LightDirection();
  cv::Mat mask(image_.rows, image_.cols, CV_8U, cv::Scalar(0));
  std::vector<cv::Point> polygon(3);
  for (const Triangle& t : triangles) {
    bool visible = true;
    const Eigen::Vector3f* v[3] = {&t.a, &t.b, &t.c};
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d p = v[k]->cast<double>();
      Eigen::Vector3d on_ground = p - (p.z() / light.z()) * light;  // along the light onto z = 0
      Eigen::Vector3d px = camera.Project(on_ground);
      if (px.z() <= 0) visible = false;
      polygon[k] = cv::Point(static_cast<int>(px.x() * 4), static_cast<int>(px.y() * 4));
    }
    if (visible) cv::fillConvexPoly(mask, polygon, cv::Scalar(255), cv::LINE_8, 2);
  }
  cv::GaussianBlur(mask, mask, cv::Size(0, 0), std::max(1.5, image_.rows / 160.0));
  for (int y = 0; y < image_.rows; ++y) {
    cv::Vec3b* row = image_.ptr<cv::Vec3b>(y);
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < image_.cols; ++x) {
      if (!ground_[static_cast<size_t>(y) * image_.cols + x] || m[x] == 0) continue;
      float k = 1.0f - 0.45f * m[x] / 255.0f;
      row[x] = cv::Vec3b(static_cast<uchar>(row[x][0] * k), static_cast<uchar>(row[x][1] * k), static_cast<uchar>(row[x][2] * k));
    }
  }
}

void Canvas::DrawTriangles(const Camera& camera, const std::vector<Triangle>& triangles) {
  const int w = image_.cols, h = image_.rows;
  const Eigen::Vector3f to_light = (-LightDirection()).cast<float>();
  const Eigen::Vector3f view_dir = camera.camera_from_world.linear().row(2).transpose().cast<float>();
  for (const Triangle& t : triangles) {
    Eigen::Vector3d p[3] = {camera.Project(t.a.cast<double>()), camera.Project(t.b.cast<double>()),
                            camera.Project(t.c.cast<double>())};
    if (p[0].z() <= 0.01 || p[1].z() <= 0.01 || p[2].z() <= 0.01) continue;  // no near clipping: drop
    double area = (p[1].x() - p[0].x()) * (p[2].y() - p[0].y()) - (p[2].x() - p[0].x()) * (p[1].y() - p[0].y());
    if (std::abs(area) < 1e-12) continue;
    Eigen::Vector3f normal = (t.b - t.a).cross(t.c - t.a);
    float length = normal.norm();
    if (length < 1e-12f) continue;
    normal /= length;
    if (normal.dot(view_dir) > 0) normal = -normal;  // two-sided: face the camera
    float diffuse = std::max(0.0f, normal.dot(to_light));
    float rim = 0.15f * std::pow(1.0f - std::abs(normal.dot(view_dir)), 2.0f);
    const cv::Vec3b color = ToBgr(t.color * (0.38f + 0.62f * diffuse) + Eigen::Vector3f::Constant(rim));
    int x0 = std::max(0, static_cast<int>(std::floor(std::min({p[0].x(), p[1].x(), p[2].x()}))));
    int x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({p[0].x(), p[1].x(), p[2].x()}))));
    int y0 = std::max(0, static_cast<int>(std::floor(std::min({p[0].y(), p[1].y(), p[2].y()}))));
    int y1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({p[0].y(), p[1].y(), p[2].y()}))));
    const double inv_area = 1.0 / area;
    const double iz0 = 1.0 / p[0].z(), iz1 = 1.0 / p[1].z(), iz2 = 1.0 / p[2].z();
    for (int y = y0; y <= y1; ++y) {
      cv::Vec3b* row = image_.ptr<cv::Vec3b>(y);
      float* depth = &depth_[static_cast<size_t>(y) * w];
      const double py = y + 0.5;
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5;
        double w0 = ((p[1].x() - px) * (p[2].y() - py) - (p[2].x() - px) * (p[1].y() - py)) * inv_area;
        double w1 = ((p[2].x() - px) * (p[0].y() - py) - (p[0].x() - px) * (p[2].y() - py)) * inv_area;
        double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        float z = static_cast<float>(1.0 / (w0 * iz0 + w1 * iz1 + w2 * iz2));  // perspective-correct depth
        if (z >= depth[x]) continue;
        depth[x] = z;
        row[x] = color;
      }
    }
  }
}

void Canvas::DrawSegment(const Camera& camera, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const cv::Scalar& bgr, int thickness) {
  Eigen::Vector3d pa = camera.Project(a), pb = camera.Project(b);
  if (pa.z() <= 0.01 || pb.z() <= 0.01) return;
  cv::line(image_, cv::Point2d(pa.x(), pa.y()), cv::Point2d(pb.x(), pb.y()), bgr, thickness, cv::LINE_AA);
}

void Canvas::DrawText(const std::string& text, int x, int y, double scale) {
  cv::putText(image_, text, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
  cv::putText(image_, text, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
}

}  // namespace csi::render
