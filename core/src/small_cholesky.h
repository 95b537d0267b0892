#pragma once
// Cholesky factorization and solve for the small symmetric positive definite systems of IK steps
// (3x3 to ~60x60). Plain loops beat Eigen's blocked LLT at these sizes, and the result is the same
// factorization, so accuracy is unchanged.

#include <cmath>

namespace articulate::detail {

/// Factors the column-major k x k matrix `a` (leading dimension k) in place into L L^T, using and
/// writing only the lower triangle. Returns false when a pivot is not positive (not SPD).
inline bool choleskyInPlace(double* a, int k) {
  for (int j = 0; j < k; ++j) {
    double diagonal = a[j + j * k];
    for (int p = 0; p < j; ++p) diagonal -= a[j + p * k] * a[j + p * k];
    if (!(diagonal > 0.0)) return false;
    const double pivot = std::sqrt(diagonal);
    a[j + j * k] = pivot;
    const double inverse = 1.0 / pivot;
    for (int i = j + 1; i < k; ++i) {
      double value = a[i + j * k];
      for (int p = 0; p < j; ++p) value -= a[i + p * k] * a[j + p * k];
      a[i + j * k] = value * inverse;
    }
  }
  return true;
}

/// Solves L L^T x = b in place (b becomes x) with the factor from choleskyInPlace().
inline void choleskySolveInPlace(const double* l, int k, double* b) {
  for (int i = 0; i < k; ++i) {
    double value = b[i];
    for (int p = 0; p < i; ++p) value -= l[i + p * k] * b[p];
    b[i] = value / l[i + i * k];
  }
  for (int i = k - 1; i >= 0; --i) {
    double value = b[i];
    for (int p = i + 1; p < k; ++p) value -= l[p + i * k] * b[p];
    b[i] = value / l[i + i * k];
  }
}

}  // namespace articulate::detail
