// Result images: the bar chart and heat map that csi-match draws (coverage, confusion,
// transitions), and the one PNG writer every tool uses (csi-match, csi-render's contact sheets,
// csi-curves), which writes nothing under the final name until the whole image is on disk.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace csi::charts {

// One bar per name, the value printed over it, the names rotated under the bars; scaled to the
// largest value.
cv::Mat BarChart(const std::vector<std::string>& names, const std::vector<double>& values, const std::string& title);

// An n x n matrix of values in [0, 1] (clamped for the colour, printed as they are), names on
// both axes; `rows` and `columns` say what each axis is ("commanded", "matched").
cv::Mat Heatmap(const std::vector<std::string>& names, const std::vector<std::vector<double>>& m, const std::string& title,
                const std::string& rows, const std::string& columns);

// Encodes `image` as PNG and writes it with core::WriteFileAtomically: FailureError naming the
// path when the image cannot be encoded (empty, an unsupported depth) or written.
void WritePng(const std::string& path, const cv::Mat& image);

}  // namespace csi::charts
