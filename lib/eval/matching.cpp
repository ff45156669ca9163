#include "eval/matching.h"

#include <limits>

namespace csi::eval {

std::vector<int> NearestRows(const Matrix& queries, const Matrix& references, int block) {
  std::vector<int> nearest(queries.rows(), 0);
  const Eigen::VectorXf ref_norm = references.rowwise().squaredNorm();
  for (Eigen::Index begin = 0; begin < queries.rows(); begin += block) {
    const Eigen::Index rows = std::min<Eigen::Index>(block, queries.rows() - begin);
    // ||q - r||^2 = ||q||^2 + ||r||^2 - 2 q.r; ||q||^2 is constant per row, so argmin over r of
    // ||r||^2 - 2 q.r is enough.
    Eigen::MatrixXf score = -2.0f * (queries.middleRows(begin, rows) * references.transpose());
    score.rowwise() += ref_norm.transpose();
    for (Eigen::Index i = 0; i < rows; ++i) {
      Eigen::Index best;
      score.row(i).minCoeff(&best);
      nearest[begin + i] = static_cast<int>(best);
    }
  }
  return nearest;
}

int MajorityClip(const std::vector<int>& nearest, const std::vector<int>& clip_of_reference, int num_clips) {
  std::vector<int> votes(num_clips, 0);
  for (int r : nearest) ++votes[clip_of_reference[r]];
  return static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
}

void Standardize(const Matrix& references, Matrix* a, Matrix* b) {
  Eigen::RowVectorXf mean = references.colwise().mean();
  Eigen::RowVectorXf std = ((references.rowwise() - mean).array().square().colwise().mean()).sqrt().max(1e-6f);
  for (Matrix* m : {a, b}) {
    if (!m) continue;
    *m = ((m->rowwise() - mean).array().rowwise() / std.array()).matrix();
  }
}

}  // namespace csi::eval
