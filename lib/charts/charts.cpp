#include "charts/charts.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"

namespace csi::charts {

cv::Mat BarChart(const std::vector<std::string>& names, const std::vector<double>& values, const std::string& title) {
  const int bar = 46, height = 360, left = 60, bottom = 150;
  cv::Mat img(height + bottom, left + bar * static_cast<int>(names.size()) + 20, CV_8UC3, cv::Scalar(255, 255, 255));
  double top = std::max(1e-9, *std::max_element(values.begin(), values.end()));
  cv::putText(img, title, {10, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  for (size_t i = 0; i < names.size(); ++i) {
    int h = static_cast<int>((height - 40) * values[i] / top);
    cv::Point a(left + static_cast<int>(i) * bar + 6, height - h), b(left + static_cast<int>(i + 1) * bar - 6, height);
    cv::rectangle(img, a, b, cv::Scalar(180, 120, 60), cv::FILLED);
    char v[32];
    std::snprintf(v, sizeof v, "%.2f", values[i]);
    cv::putText(img, v, {a.x, a.y - 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1, cv::LINE_AA);
    cv::Mat label(24, bottom, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, names[i].substr(0, 18), {2, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int label_h = std::min(rotated.rows, bottom - 8);
    rotated(cv::Rect(0, rotated.rows - label_h, rotated.cols, label_h))
        .copyTo(img(cv::Rect(a.x + 8, height + 4, rotated.cols, label_h)));
  }
  return img;
}

cv::Mat Heatmap(const std::vector<std::string>& names, const std::vector<std::vector<double>>& m, const std::string& title,
                const std::string& rows, const std::string& columns) {
  const int cell = 40, margin = 150, n = static_cast<int>(names.size());
  const int side = std::max(margin + cell * n + 10, 480);
  cv::Mat img(side, side, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title + " (rows " + rows + ", columns " + columns + ")", {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              {0, 0, 0}, 1, cv::LINE_AA);
  for (int i = 0; i < n; ++i) {
    cv::putText(img, names[i].substr(0, 18), {4, margin + i * cell + 25}, cv::FONT_HERSHEY_SIMPLEX, 0.38, {0, 0, 0}, 1,
                cv::LINE_AA);
    cv::Mat label(20, margin - 40, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, names[i].substr(0, 18), {2, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.38, {0, 0, 0}, 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    rotated.copyTo(img(cv::Rect(margin + i * cell + 10, 36, rotated.cols, rotated.rows)));
    for (int j = 0; j < n; ++j) {
      double v = std::clamp(m[i][j], 0.0, 1.0);
      cv::Scalar color(255 * (1 - v), 255 * (1 - 0.6 * v), 255);
      cv::rectangle(img, {margin + j * cell, margin + i * cell}, {margin + (j + 1) * cell - 1, margin + (i + 1) * cell - 1},
                    color, cv::FILLED);
      char text[16];
      std::snprintf(text, sizeof text, "%.2f", m[i][j]);
      cv::putText(img, text, {margin + j * cell + 4, margin + i * cell + 24}, cv::FONT_HERSHEY_SIMPLEX, 0.33, {0, 0, 0}, 1,
                  cv::LINE_AA);
    }
  }
  return img;
}

void WritePng(const std::string& path, const cv::Mat& image) {
  std::vector<uchar> png;
  bool encoded = false;
  try {
    encoded = !image.empty() && cv::imencode(".png", image, png);
  } catch (const cv::Exception& e) {
    throw core::FailureError("cannot encode '" + path + "' as PNG: " + e.msg);
  }
  if (!encoded) throw core::FailureError("cannot encode '" + path + "' as PNG (" + std::to_string(image.cols) + "x" +
                                         std::to_string(image.rows) + " image)");
  core::WriteFileAtomically(path, std::string(png.begin(), png.end()));
}

}  // namespace csi::charts
