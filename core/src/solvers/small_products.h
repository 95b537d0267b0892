#pragma once
// Small dense kernels of the Levenberg-Marquardt iteration, for the few-row Jacobians of arms (3 x 7,
// 6 x 7), where Eigen's dynamic-size product and reductions cost more in calls and dispatch than in
// arithmetic. Each gives the bits of the Eigen expression it replaces.

#include <Eigen/Core>

namespace articulate::detail {

/// True when every entry is finite: 0 x inf and 0 x NaN are NaN, 0 x a finite value is 0, so the
/// sum of the entries times 0 is 0 exactly then, and NaN otherwise. One vectorized pass, where
/// allFinite() compares every entry twice.
inline bool allEntriesFinite(const Eigen::MatrixXd& matrix) { return (matrix.array() * 0.0).sum() == 0.0; }

/// y = J x summed column after column, as Eigen's column-major product sums each entry: the same
/// bits without its call and dispatch for the arms' 3 x 7 and 6 x 7 Jacobians.
inline void multiplyByColumns(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const Eigen::Index m = jacobian.rows(), n = jacobian.cols();
  const double* J = jacobian.data();
  double* out = y.data();
  for (Eigen::Index i = 0; i < m; ++i) out[i] = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double xj = x[j];
    const double* column = J + j * m;
    for (Eigen::Index i = 0; i < m; ++i) out[i] += column[i] * xj;
  }
}

}  // namespace articulate::detail
