#include "eval/matching.h"

#include "core/thread_pool.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace csi::eval {

std::vector<int> NearestRows(const Matrix& queries, const Matrix& references, int block) {
  std::vector<int> nearest(queries.rows(), 0);
  const Eigen::VectorXf ref_norm = references.rowwise().squaredNorm();
  const Eigen::Index r = references.rows();
  Eigen::MatrixXf dots;  // r x block, column-major: one contiguous column per query
  core::ThreadPool pool(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  for (Eigen::Index begin = 0; begin < queries.rows(); begin += block) {
    const Eigen::Index rows = std::min<Eigen::Index>(block, queries.rows() - begin);
    // ||q - x||^2 = ||q||^2 + ||x||^2 - 2 q.x; ||q||^2 is the same for every x, so the argmin of
    // ||x||^2 - 2 q.x over the references is enough. One BLAS product per block.
    dots.noalias() = references * queries.middleRows(begin, rows).transpose();
    // The scan over the references is memory-bound: split the queries over the cores.
    pool.ParallelFor(static_cast<int>(rows), [&](int first, int last) {
      for (Eigen::Index j = first; j < last; ++j) {
        const float* column = dots.data() + j * r;
        const float* norm = ref_norm.data();
        float best = std::numeric_limits<float>::infinity();
        Eigen::Index best_i = 0;
        for (Eigen::Index i = 0; i < r; ++i) {
          float score = norm[i] - 2.0f * column[i];
          if (score < best) {
            best = score;
            best_i = i;
          }
        }
        nearest[begin + j] = static_cast<int>(best_i);
      }
    });
  }
  return nearest;
}

Eigen::RowVectorXf FeatureScales(const Matrix& references) {
  const Eigen::RowVectorXf mean = references.colwise().mean();
  Eigen::RowVectorXf std = (references.rowwise() - mean).array().square().colwise().mean().sqrt();
  // A feature the references hardly vary (a mounted root, a joint no clip moves) must not
  // weigh a million times the others: no scale below a tenth of the median one (nor 1e-3).
  std::vector<float> sorted(std.data(), std.data() + std.size());
  float floor = 1e-3f;
  if (!sorted.empty()) {
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    floor = std::max(floor, 0.1f * sorted[sorted.size() / 2]);
  }
  return std.array().max(floor);
}

Eigen::RowVectorXf GroupScales(const Matrix& references, const std::vector<int>& group) {
  const Eigen::RowVectorXf mean = references.colwise().mean();
  const Eigen::RowVectorXf var = (references.rowwise() - mean).array().square().colwise().mean();
  const int groups = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
  std::vector<double> sum(groups, 0.0), count(groups, 0.0);
  for (Eigen::Index c = 0; c < var.size(); ++c) {
    sum[group[c]] += var[c];
    count[group[c]] += 1;
  }
  Eigen::RowVectorXf scales(var.size());
  for (Eigen::Index c = 0; c < var.size(); ++c) {
    scales[c] = std::max(1e-3f, static_cast<float>(std::sqrt(sum[group[c]] / count[group[c]])));
  }
  return scales;
}

void Standardize(const Matrix& references, Matrix* a, Matrix* b) { Standardize(references, FeatureScales(references), a, b); }

void Standardize(const Matrix& references, const Eigen::RowVectorXf& scales, Matrix* a, Matrix* b) {
  Eigen::RowVectorXf mean = references.colwise().mean();
  const Eigen::RowVectorXf& std = scales;
  for (Matrix* m : {a, b}) {
    if (!m) continue;
    *m = ((m->rowwise() - mean).array().rowwise() / std.array()).matrix();
  }
}

}  // namespace csi::eval
