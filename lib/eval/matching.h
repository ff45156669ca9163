// Motion matching (the paper's evaluation): each policy transition (s_t, s_t+1) is matched to the
// reference clip holding the nearest reference transition (squared distance over both states);
// a trajectory takes the clip - hence the skill - with the most matches. Distances come from
// blocked matrix products, not loops.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace csi::eval {

// Row-major transition matrices: rows are [s_t, s_t+1] (2 ds floats).
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// For every query row, the index of the nearest reference row (ties: the first).
std::vector<int> NearestRows(const Matrix& queries, const Matrix& references, int block = 2048);

// Per-feature standard deviation of the reference rows, floored at a tenth of the median
// feature's (and 1e-3), so that a feature the references keep constant cannot dominate.
Eigen::RowVectorXf FeatureScales(const Matrix& references);
// One scale per feature group (group[c] of column c): the root mean square of the group's
// per-feature standard deviations over the reference rows (floored at 1e-3). Within a group
// the widely varying features still lead (a waving arm over still legs); across groups none
// outweighs the others by its units (joint velocities in rad/s against positions in m).
Eigen::RowVectorXf GroupScales(const Matrix& references, const std::vector<int>& group);
// The in-place standardisation (x - mean) / scale of both sides.
void Standardize(const Matrix& references, Matrix* a, Matrix* b);
void Standardize(const Matrix& references, const Eigen::RowVectorXf& scales, Matrix* a, Matrix* b);

}  // namespace csi::eval
