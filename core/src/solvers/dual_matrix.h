#pragma once
// The m x m "dual" Gram matrix J W J^T that Levenberg-Marquardt steps and constrained-step metrics
// factor instead of the n x n J^T J + D when the Jacobian is wide (m < n, as for a humanoid's few
// targets over its 53 DOFs): by Woodbury, (J^T J + D)^-1 = D^-1 - D^-1 J^T (I + J D^-1 J^T)^-1 J D^-1.

#include <Eigen/Core>

namespace articulate::detail {

/// Largest row count whose dual matrix is summed by rank-one updates (an arm's 3 or 6 target rows):
/// the loops are short enough, and the sums keep the order every arm work count was measured with.
constexpr Eigen::Index kRankOneDualLimit = 8;

/// accumulateDualMatrix() as a sum of rank-one updates over the free columns (contiguous inner loops).
inline void accumulateDualMatrixByRankOne(const Eigen::MatrixXd& jacobian, const char* frozen,
                                          const double* weights, Eigen::MatrixXd& dual) {
  const Eigen::Index m = jacobian.rows(), n = jacobian.cols();
  const double* J = jacobian.data();
  double* A = dual.data();
  dual.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    if (frozen[j]) continue;
    const double* column = J + j * m;
    const double w = weights != nullptr ? weights[j] : 1.0;
    for (Eigen::Index b = 0; b < m; ++b) {
      const double cb = column[b] * w;
      double* target = A + b * m;
      for (Eigen::Index a = b; a < m; ++a) target[a] += column[a] * cb;
    }
  }
}

/// J W J^T (W = diag(weights), or the identity when `weights` is null) over the columns not marked
/// in `frozen`, into the lower triangle of the m x m `dual` (already sized). Above
/// kRankOneDualLimit rows each entry is one dot
/// product of two contiguous columns of J^T (length n): Eigen vectorizes those, where the rank-one
/// updates this replaced ran short read-modify-write loops (m <= ~20) at ~10 instructions a product.
/// `transposed` and `weighted` are workspaces (J^T with the frozen rows zeroed, and W J^T), sized on
/// first use and reused by later calls of the same size.
inline void accumulateDualMatrix(const Eigen::MatrixXd& jacobian, const char* frozen, const double* weights,
                                 Eigen::MatrixXd& dual, Eigen::MatrixXd& transposed,
                                 Eigen::MatrixXd& weighted) {
  const Eigen::Index m = jacobian.rows(), n = jacobian.cols();
  if (m <= kRankOneDualLimit) return accumulateDualMatrixByRankOne(jacobian, frozen, weights, dual);
  if (transposed.rows() != n || transposed.cols() != m) {
    transposed.resize(n, m);
    weighted.resize(n, m);
  }
  transposed = jacobian.transpose();
  for (Eigen::Index j = 0; j < n; ++j)
    if (frozen[j]) transposed.row(j).setZero();
  if (weights != nullptr)
    weighted.noalias() = Eigen::Map<const Eigen::VectorXd>(weights, n).asDiagonal() * transposed;
  const Eigen::MatrixXd& left = weights != nullptr ? weighted : transposed;
  for (Eigen::Index b = 0; b < m; ++b)
    for (Eigen::Index a = b; a < m; ++a) dual(a, b) = left.col(a).dot(transposed.col(b));
}

}  // namespace articulate::detail
