#pragma once
// Cholesky factorization and solve for the small symmetric positive definite systems of IK steps
// (3x3 to ~60x60). Plain loops beat Eigen's blocked LLT at these sizes, and the result is the same
// factorization, so accuracy is unchanged.
//
// Storage: the k x k matrix's lower triangle in column-major order, which for a symmetric matrix is
// its upper triangle in row-major order. The factor A = U^T U is computed right-looking on that
// layout, so every inner loop runs over contiguous memory.

#include <cmath>
#include <limits>

#include "solvers/unroll.h"

namespace articulate::detail {

/// Factors `a` in place into U (upper triangle, row-major: U(i, c) at a[i * k + c], c > i), with
/// the reciprocal 1 / U(i, i) stored on the diagonal: the solves then multiply where they would
/// divide, and a division's latency is what bounds these short dependent chains.
/// Returns false when a pivot is not positive beyond rounding (kPivotFloor times its diagonal
/// entry before elimination): the matrix is not SPD, or so near singular that its solve would be
/// noise.
inline bool choleskyInPlace(double* a, int k) {
  // Elimination leaves the pivot of a singular matrix at about k eps times its diagonal entry, of
  // either sign; below this floor its sign is chance, so the step it gives is not trusted.
  constexpr double kPivotFloor = 1e-13;
  for (int j = 0; j < k; ++j) {
    double* row = a + j * k;
    const double diagonal = row[j];
    double eliminated = 0.0;  // a_jj - diagonal: what the rows above took away from it
    for (int p = 0; p < j; ++p) eliminated += a[p * k + j] * a[p * k + j];
    if (!(diagonal > kPivotFloor * (diagonal + eliminated))) return false;
    const double inverse = 1.0 / std::sqrt(diagonal);
    row[j] = inverse;
    for (int c = j + 1; c < k; ++c) row[c] *= inverse;
    for (int r = j + 1; r < k; ++r) {
      const double u = row[r];
      double* target = a + r * k;
      for (int c = r; c < k; ++c) target[c] -= u * row[c];
    }
  }
  return true;
}

/// Solves U^T U x = b in place (b becomes x) with the factor from choleskyInPlace().
inline void choleskySolveInPlace(const double* u, int k, double* b) {
  for (int p = 0; p < k; ++p) {  // U^T y = b
    const double* row = u + p * k;
    b[p] *= row[p];
    const double y = b[p];
    for (int c = p + 1; c < k; ++c) b[c] -= row[c] * y;
  }
  for (int i = k - 1; i >= 0; --i) {  // U x = y
    const double* row = u + i * k;
    double value = b[i];
    for (int c = i + 1; c < k; ++c) value -= row[c] * b[c];
    b[i] = value * row[i];
  }
}

/// Factors the symmetric quasi-definite `a` = U^T S U in place, S = diag(+1 for the first
/// `positive` pivots, -1 for the rest): a leading block that is positive definite with a Schur
/// complement that is negative definite, as the Woodbury matrix of a positive definite matrix minus
/// a low-rank term is. Without pivoting this is block elimination (the leading block's Cholesky,
/// then the negated Schur complement's), so it is as stable as those two. Same storage and
/// reciprocal diagonal as choleskyInPlace(); false when a pivot has the wrong sign or falls below
/// the same relative floor.
inline bool signedCholeskyInPlace(double* a, int k, int positive) {
  constexpr double kPivotFloor = 1e-13;
  for (int j = 0; j < k; ++j) {
    double* row = a + j * k;
    const double sign = j < positive ? 1.0 : -1.0;
    const double pivot = sign * row[j];
    double eliminated = 0.0;  // what the rows above took away from the pivot, in its sign
    for (int p = 0; p < j; ++p) eliminated += (p < positive ? sign : -sign) * a[p * k + j] * a[p * k + j];
    if (!(pivot > kPivotFloor * std::abs(pivot + eliminated))) return false;
    const double inverse = 1.0 / std::sqrt(pivot);
    row[j] = inverse;
    // The reduced row is s_j U_jj U_jc, and it takes s_j U_jr U_jc from the rows below.
    for (int c = j + 1; c < k; ++c) row[c] *= sign * inverse;
    for (int r = j + 1; r < k; ++r) {
      const double u = sign * row[r];
      double* target = a + r * k;
      for (int c = r; c < k; ++c) target[c] -= u * row[c];
    }
  }
  return true;
}

/// Solves U^T S U x = b in place with the factor from signedCholeskyInPlace().
inline void signedCholeskySolveInPlace(const double* u, int k, int positive, double* b) {
  for (int p = 0; p < k; ++p) {  // U^T y = b
    const double* row = u + p * k;
    b[p] *= row[p];
    const double y = b[p];
    for (int c = p + 1; c < k; ++c) b[c] -= row[c] * y;
  }
  for (int p = positive; p < k; ++p) b[p] = -b[p];  // S y
  for (int i = k - 1; i >= 0; --i) {                // U x = S y
    const double* row = u + i * k;
    double value = b[i];
    for (int c = i + 1; c < k; ++c) value -= row[c] * b[c];
    b[i] = value * row[i];
  }
}

/// choleskyInPlace() and choleskySolveInPlace() on a local copy: solveFixed()'s fallback for a
/// pivot so small (subnormal) that its reciprocal overflows, where the square root's does not.
template <int K>
bool solveByCholesky(const double* a, double* b) {
  double u[K * K];
  for (int i = 0; i < K * K; ++i) u[i] = a[i];
  if (!choleskyInPlace(u, K)) return false;
  choleskySolveInPlace(u, K, b);
  return true;
}

/// The fixed-size solve: A = L D L^T (same storage, L^T's rows in the upper triangle) with the size
/// known at compile time, on a local copy. Without square roots, and with one division per pivot,
/// it is ~1.5x faster than choleskyInPlace() at 6x6 (and ~3x faster than Eigen's fixed-size LLT,
/// which calls out to its unblocked kernel). The same pivot test: a pivot at or below kPivotFloor
/// times its diagonal entry before elimination counts as singular.
template <int K>
bool solveFixed(const double* a, double* b) {
  constexpr double kPivotFloor = 1e-13;
  double l[K * K], inverseD[K];
  ARTICULATE_UNROLL_FIXED
  for (int i = 0; i < K * K; ++i) l[i] = a[i];
  ARTICULATE_UNROLL_FIXED
  for (int j = 0; j < K; ++j) {
    double* row = l + j * K;
    const double d = row[j];
    if (!(d > kPivotFloor * a[j * K + j])) return false;
    const double inverse = 1.0 / d;
    if (!(inverse < std::numeric_limits<double>::infinity())) return solveByCholesky<K>(a, b);
    inverseD[j] = inverse;
    ARTICULATE_UNROLL_FIXED
    for (int r = j + 1; r < K; ++r) {
      const double u = row[r] * inverse;
      double* target = l + r * K;
      ARTICULATE_UNROLL_FIXED
      for (int c = r; c < K; ++c) target[c] -= u * row[c];
    }
    ARTICULATE_UNROLL_FIXED
    for (int c = j + 1; c < K; ++c) row[c] *= inverse;  // L^T(j, c)
  }
  ARTICULATE_UNROLL_FIXED
  for (int p = 0; p < K; ++p) {  // L y = b
    const double y = b[p];
    ARTICULATE_UNROLL_FIXED
    for (int c = p + 1; c < K; ++c) b[c] -= l[p * K + c] * y;
  }
  ARTICULATE_UNROLL_FIXED
  for (int p = 0; p < K; ++p) b[p] *= inverseD[p];
  ARTICULATE_UNROLL_FIXED
  for (int i = K - 1; i >= 0; --i) {  // L^T x = D^-1 y
    double value = b[i];
    ARTICULATE_UNROLL_FIXED
    for (int c = i + 1; c < K; ++c) value -= l[i * K + c] * b[c];
    b[i] = value;
  }
  return true;
}

/// Solves A x = b for the SPD matrix A stored as described above (only the lower triangle, in
/// column-major order, is read); `a` may be overwritten. b becomes x. Returns false when A is not
/// positive definite.
inline bool solveSymmetricPositiveDefinite(double* a, int k, double* b) {
  switch (k) {
    case 1:
      return solveFixed<1>(a, b);
    case 2:
      return solveFixed<2>(a, b);
    case 3:
      return solveFixed<3>(a, b);
    case 4:
      return solveFixed<4>(a, b);
    case 5:
      return solveFixed<5>(a, b);
    case 6:
      return solveFixed<6>(a, b);
    case 7:
      return solveFixed<7>(a, b);
    case 8:
      return solveFixed<8>(a, b);
    default:
      if (!choleskyInPlace(a, k)) return false;
      choleskySolveInPlace(a, k, b);
      return true;
  }
}

}  // namespace articulate::detail
