// A software rasterizer on an OpenCV image: sky, checkerboard ground with a soft shadow,
// flat-shaded triangles with a z-buffer, lines and text. Headless: no GPU, no display.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "render/camera.h"

namespace csi::render {

struct Triangle {
  Eigen::Vector3f a, b, c;  // world
  Eigen::Vector3f color;    // RGB 0..1
};

class Canvas {
 public:
  Canvas(int width, int height);
  // Sky, then the ground plane z = 0 (checker squares of `checker_m`) with depth.
  void DrawBackground(const Camera& camera, double checker_m = 0.5);
  // Darkens the ground where `triangles` cast a shadow along the light (blurred: soft).
  void DrawShadow(const Camera& camera, const std::vector<Triangle>& triangles);
  // Flat-shaded, depth-tested, two-sided triangles.
  void DrawTriangles(const Camera& camera, const std::vector<Triangle>& triangles);
  // A depth-tested 3-D segment drawn as a thick line (stick figures).
  void DrawSegment(const Camera& camera, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const cv::Scalar& bgr,
                   int thickness);
  void DrawText(const std::string& text, int x, int y, double scale = 0.55);

  cv::Mat& image() { return image_; }
  const cv::Mat& image() const { return image_; }
  // The light direction (from the light towards the scene), world frame.
  static Eigen::Vector3d LightDirection();

 private:
  cv::Mat image_;            // CV_8UC3, BGR
  std::vector<float> depth_; // camera-space depth per pixel; +inf where empty
  std::vector<uint8_t> ground_;
};

}  // namespace csi::render
