// lib/charts: the PNG writer round-trips the pixels and leaves nothing behind when it fails; the
// charts draw one bar or cell per name at sizes that grow with the names.
#include "charts/charts.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>

#include "core/error.h"

namespace csi::charts {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(WritePng, TheDecodedImageHasTheWrittenPixels) {
  const fs::path dir = TempDir("csi_charts_png");
  cv::Mat image(7, 5, CV_8UC3);
  cv::randu(image, 0, 255);
  const std::string path = (dir / "a.png").string();
  WritePng(path, image);
  const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_EQ(back.size(), image.size());
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temporary left
  fs::remove_all(dir);
}

TEST(WritePng, AFailedWriteLeavesNoFileAndNamesThePath) {
  const fs::path dir = TempDir("csi_charts_png_fail");
  const std::string missing_dir = (dir / "none" / "a.png").string();
  try {
    WritePng(missing_dir, cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const core::FailureError& e) {
    EXPECT_NE(std::string(e.what()).find("none"), std::string::npos) << e.what();
  }
  const std::string empty = (dir / "empty.png").string();
  try {
    WritePng(empty, cv::Mat());
    ADD_FAILURE() << "encoded an empty image";
  } catch (const core::FailureError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.png"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(Charts, BarChartAndHeatmapGrowWithTheirNames) {
  const std::vector<std::string> two = {"Walk", "Run"}, six = {"a", "b", "c", "d", "e", "f"};
  const cv::Mat bars2 = BarChart(two, {0.5, 0.25}, "coverage"), bars6 = BarChart(six, {1, 0, 0, 0, 0, 0}, "coverage");
  EXPECT_GT(bars6.cols, bars2.cols);
  EXPECT_EQ(bars6.rows, bars2.rows);
  EXPECT_EQ(bars2.type(), CV_8UC3);
  std::vector<std::vector<double>> m(6, std::vector<double>(6, 0.0));
  for (int i = 0; i < 6; ++i) m[i][i] = 1.0;
  const cv::Mat heat = Heatmap(six, m, "confusion", "commanded", "matched");
  EXPECT_EQ(heat.rows, heat.cols);
  // A full cell is drawn darker than an empty one: the diagonal's first cell against its neighbour.
  const int margin = 150, cell = 40;
  const cv::Vec3b full = heat.at<cv::Vec3b>(margin + 5, margin + 5), blank = heat.at<cv::Vec3b>(margin + 5, margin + cell + 5);
  EXPECT_LT(full[0] + full[1], blank[0] + blank[1]);
}

}  // namespace
}  // namespace csi::charts
