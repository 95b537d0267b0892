#pragma once
// The m x m "dual" Gram matrix J W J^T that Levenberg-Marquardt steps and constrained-step metrics
// factor instead of the n x n J^T J + D when the Jacobian is wide (m < n, as for a humanoid's few
// targets over its 53 DOFs): by Woodbury, (J^T J + D)^-1 = D^-1 - D^-1 J^T (I + J D^-1 J^T)^-1 J D^-1.

#include <Eigen/Core>

namespace articulate::detail {

/// J W J^T (W = diag(weights), or the identity when `weights` is null) over the columns not marked
/// in `frozen`, into the lower triangle of the m x m `dual` (already sized), as a sum of rank-one
/// updates: contiguous inner loops, and frozen columns are skipped instead of copied out.
inline void accumulateDualMatrix(const Eigen::MatrixXd& jacobian, const char* frozen, const double* weights,
                                 Eigen::MatrixXd& dual) {
  const Eigen::Index m = jacobian.rows(), n = jacobian.cols();
  const double* J = jacobian.data();
  double* A = dual.data();
  const int k = static_cast<int>(m);
  dual.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    if (frozen[j]) continue;
    const double* column = J + j * m;
    const double w = weights != nullptr ? weights[j] : 1.0;
    for (int b = 0; b < k; ++b) {
      const double cb = column[b] * w;
      double* target = A + b * k;
      for (int a = b; a < k; ++a) target[a] += column[a] * cb;
    }
  }
}

}  // namespace articulate::detail
