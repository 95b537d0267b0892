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

/// The lanes of Eigen's row-major matrix-vector kernel (GeneralMatrixVector.h) for doubles: 2 with
/// SSE2, 1 where Eigen does not vectorize (WebAssembly without SIMD). transposeTimesLikeEigen()
/// follows that kernel only for these two; for wider packets (AVX) Eigen itself is called.
constexpr int kGemvLanes =
    Eigen::internal::packet_traits<double>::Vectorizable ? Eigen::internal::packet_traits<double>::size : 1;

namespace small_kernels {

// The kernels below for `Rows` rows (0: the runtime `rows`), so that the arms' 3 and 6 rows get
// loops the compiler unrolls; every instance performs the same operations in the same order.
// A fixed row count sums in a local array, which the loads of J cannot alias.
template <int Rows>
inline void multiplyByColumns(const double* J, Eigen::Index rows, Eigen::Index n, const double* x,
                              double* out) {
  const Eigen::Index m = Rows > 0 ? Rows : rows;
  double local[Rows > 0 ? Rows : 1] = {};
  double* sum = Rows > 0 ? local : out;
  for (Eigen::Index i = 0; i < m; ++i) sum[i] = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double xj = x[j];
    const double* column = J + j * m;
    for (Eigen::Index i = 0; i < m; ++i) sum[i] += column[i] * xj;
  }
  if (Rows > 0)
    for (Eigen::Index i = 0; i < m; ++i) out[i] = sum[i];
}

}  // namespace small_kernels

/// y = J x summed column after column, as Eigen's column-major product sums each entry: the same
/// bits without its call and dispatch for the arms' 3 x 7 and 6 x 7 Jacobians.
inline void multiplyByColumns(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const Eigen::Index m = jacobian.rows(), n = jacobian.cols();
  if (m == 3) return small_kernels::multiplyByColumns<3>(jacobian.data(), m, n, x.data(), y.data());
  if (m == 6) return small_kernels::multiplyByColumns<6>(jacobian.data(), m, n, x.data(), y.data());
  small_kernels::multiplyByColumns<0>(jacobian.data(), m, n, x.data(), y.data());
}

namespace small_kernels {

template <int Rows>
inline void transposeTimesLikeEigen(const double* J, Eigen::Index rows, Eigen::Index n, const double* values,
                                    double* out) {
  const Eigen::Index m = Rows > 0 ? Rows : rows;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* column = J + j * m;
    double lanes[kGemvLanes] = {};
    Eigen::Index a = 0;
    for (; a + kGemvLanes <= m; a += kGemvLanes)
      for (int l = 0; l < kGemvLanes; ++l) lanes[l] = column[a + l] * values[a + l] + lanes[l];
    double sum = lanes[0];
    for (int l = 1; l < kGemvLanes; ++l) sum += lanes[l];
    for (; a < m; ++a) sum += column[a] * values[a];
    out[j] = 0.0 + 1.0 * sum;
  }
}

}  // namespace small_kernels

/// y = J^T r with the bits of Eigen's `y.noalias() = J.transpose() * r`: each entry sums its column
/// of J times r in kGemvLanes interleaved partial sums, adds the lanes, then the remainder in order,
/// and lands on a zeroed result. Without Eigen's call, dispatch and blocking, which outweigh the
/// arithmetic for the arms' 3 x 7 and 6 x 7 Jacobians.
inline void transposeTimesLikeEigen(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& r,
                                    Eigen::VectorXd& y) {
  if constexpr (kGemvLanes > 2) {
    y.noalias() = jacobian.transpose() * r;
  } else {
    const Eigen::Index m = jacobian.rows(), n = jacobian.cols();
    if (m == 3) return small_kernels::transposeTimesLikeEigen<3>(jacobian.data(), m, n, r.data(), y.data());
    if (m == 6) return small_kernels::transposeTimesLikeEigen<6>(jacobian.data(), m, n, r.data(), y.data());
    small_kernels::transposeTimesLikeEigen<0>(jacobian.data(), m, n, r.data(), y.data());
  }
}

}  // namespace articulate::detail
