#pragma once
// The m x m "dual" Gram matrix J W J^T that Levenberg-Marquardt steps and constrained-step metrics
// factor instead of the n x n J^T J + D when the Jacobian is wide (m < n, as for a humanoid's few
// targets over its 53 DOFs): by Woodbury, (J^T J + D)^-1 = D^-1 - D^-1 J^T (I + J D^-1 J^T)^-1 J D^-1.

#include <Eigen/Core>

#include "solvers/unroll.h"

namespace articulate::detail {

/// Largest row count whose dual matrix is summed by rank-one updates (an arm's 3 or 6 target rows):
/// the loops are short enough, and the sums keep the order every arm work count was measured with.
constexpr Eigen::Index kRankOneDualLimit = 8;

namespace dual_kernels {

// The sums of accumulateDualMatrixByRankOne() and dualTransposeTimes(), for any row count and for
// a fixed one (`Rows`; 0 in transposeTimes(): the runtime `rows`). The arms' 3 and 6 target rows get
// their own instances, whose fixed loop bounds the compiler unrolls; every version performs the
// same operations in the same order, so all give the same bits.
inline void rankOneDual(const double* J, Eigen::Index m, Eigen::Index n, const char* frozen,
                        const double* weights, double* A) {
  for (Eigen::Index i = 0; i < m * m; ++i) A[i] = 0.0;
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

// rankOneDual() for a fixed row count, summed in a local array (which the products of J cannot
// alias, so nothing is reloaded after each store) in the same order.
template <int Rows>
inline void rankOneDualFixed(const double* J, Eigen::Index n, const char* frozen, const double* weights,
                             double* A) {
  double sum[Rows * Rows] = {};
  for (Eigen::Index j = 0; j < n; ++j) {
    if (frozen[j]) continue;
    double column[Rows];
    for (int a = 0; a < Rows; ++a) column[a] = J[j * Rows + a];
    const double w = weights != nullptr ? weights[j] : 1.0;
    ARTICULATE_UNROLL_FIXED
    for (int b = 0; b < Rows; ++b) {
      const double cb = column[b] * w;
      ARTICULATE_UNROLL_FIXED
      for (int a = b; a < Rows; ++a) sum[b * Rows + a] += column[a] * cb;
    }
  }
  for (int i = 0; i < Rows * Rows; ++i) A[i] = sum[i];
}

template <int Rows>
inline void transposeTimes(const double* J, Eigen::Index rows, Eigen::Index n, const char* frozen,
                           const double* y, double* out) {
  const Eigen::Index m = Rows > 0 ? Rows : rows;
  double local[Rows > 0 ? Rows : 1];
  if (Rows > 0)
    for (int a = 0; a < Rows; ++a) local[a] = y[a];
  const double* values = Rows > 0 ? local : y;  // a local copy cannot alias `out`
  for (Eigen::Index j = 0; j < n; ++j) {
    double sum = 0.0;
    if (!frozen[j])
      for (Eigen::Index a = 0; a < m; ++a) sum += J[a + j * m] * values[a];
    out[j] = sum;
  }
}

}  // namespace dual_kernels

/// accumulateDualMatrix() as a sum of rank-one updates over the free columns (contiguous inner loops).
inline void accumulateDualMatrixByRankOne(const Eigen::MatrixXd& jacobian, const char* frozen,
                                          const double* weights, Eigen::MatrixXd& dual) {
  const Eigen::Index m = jacobian.rows(), n = jacobian.cols();
  if (m == 3) return dual_kernels::rankOneDualFixed<3>(jacobian.data(), n, frozen, weights, dual.data());
  if (m == 6) return dual_kernels::rankOneDualFixed<6>(jacobian.data(), n, frozen, weights, dual.data());
  dual_kernels::rankOneDual(jacobian.data(), m, n, frozen, weights, dual.data());
}

/// out = J^T y with the rows of the frozen parameters 0 (`out` sized n; `y` m values): the step's
/// back-substitution through the dual system, summed in row order.
inline void dualTransposeTimes(const Eigen::MatrixXd& jacobian, const char* frozen, const double* y,
                               double* out) {
  const Eigen::Index m = jacobian.rows(), n = jacobian.cols();
  if (m == 3) return dual_kernels::transposeTimes<3>(jacobian.data(), m, n, frozen, y, out);
  if (m == 6) return dual_kernels::transposeTimes<6>(jacobian.data(), m, n, frozen, y, out);
  dual_kernels::transposeTimes<0>(jacobian.data(), m, n, frozen, y, out);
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
