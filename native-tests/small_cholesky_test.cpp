// The small SPD solves behind every Levenberg-Marquardt and Gauss-Newton step
// (core/src/solvers/small_cholesky.h), against Eigen's LDLT on random and singular systems.
#include "solvers/small_cholesky.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <limits>
#include <random>

#include "solvers/dual_matrix.h"
#include "solvers/small_products.h"

namespace {

Eigen::MatrixXd randomMatrix(std::mt19937_64& rng, int rows, int cols) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = u(rng);
  return m;
}

// Every size the fixed-size path covers (1..8) and two the loop path takes.
TEST(SmallCholesky, SolvesRandomSpdSystemsLikeEigen) {
  std::mt19937_64 rng(20261216);
  for (int k : {1, 2, 3, 4, 5, 6, 7, 8, 9, 23}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::MatrixXd j = randomMatrix(rng, k + 3, k);
      Eigen::MatrixXd a = j.transpose() * j + 1e-3 * Eigen::MatrixXd::Identity(k, k);
      const Eigen::VectorXd b = randomMatrix(rng, k, 1);
      const Eigen::VectorXd expected = a.ldlt().solve(b);
      Eigen::VectorXd x = b;
      // Only the lower triangle is read: garbage above it must not matter.
      a.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);
      ASSERT_TRUE(articulate::detail::solveSymmetricPositiveDefinite(a.data(), k, x.data())) << k;
      EXPECT_LE((x - expected).norm(), 1e-9 * expected.norm()) << "size " << k;
    }
  }
}

// J J^T of two identical rows (two targets on one effector) is singular: rounding may leave its
// last pivot a tiny positive number, which must be refused rather than solved into a huge step.
TEST(SmallCholesky, RefusesSingularAndIndefiniteMatrices) {
  std::mt19937_64 rng(7);
  for (int k : {2, 6, 12}) {
    Eigen::MatrixXd j = randomMatrix(rng, k, 3 * k);
    j.row(k - 1) = j.row(0) * 1.7;
    Eigen::MatrixXd a = j * j.transpose();
    Eigen::VectorXd b = Eigen::VectorXd::Ones(k);
    EXPECT_FALSE(articulate::detail::solveSymmetricPositiveDefinite(a.data(), k, b.data())) << k;
    Eigen::MatrixXd indefinite = Eigen::MatrixXd::Identity(k, k);
    indefinite(k - 1, k - 1) = -1.0;
    EXPECT_FALSE(articulate::detail::solveSymmetricPositiveDefinite(indefinite.data(), k, b.data())) << k;
  }
}

// A badly scaled but regular matrix (diagonal from 1e-6 to 1e150, as the trust radius' damping
// makes it) is solved: the pivot floor is relative to each pivot's own diagonal entry.
TEST(SmallCholesky, SolvesBadlyScaledDiagonals) {
  for (int k : {3, 7, 10}) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(k, k);
    for (int i = 0; i < k; ++i) a(i, i) = i % 2 == 0 ? 1e-6 : 1e150;
    a(1, 0) = a(0, 1) = 1e-3;
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k, 1.0, 2.0);
    const Eigen::VectorXd expected = a.ldlt().solve(b);
    Eigen::VectorXd x = b;
    ASSERT_TRUE(articulate::detail::solveSymmetricPositiveDefinite(a.data(), k, x.data())) << k;
    for (int i = 0; i < k; ++i)
      EXPECT_NEAR(x[i], expected[i], 1e-12 * std::abs(expected[i])) << k << " " << i;
  }
}

// The quasi-definite factorization of computeLowRankStep(): C = [[P, G], [G^T, G^T P^-1 G - Q]]
// with P and Q positive definite (a positive definite block, a negative definite Schur
// complement), solved like Eigen's pivoted LU does; a matrix whose signs do not follow that
// split is refused.
TEST(SmallCholesky, SignedFactorizationSolvesQuasiDefiniteSystems) {
  std::mt19937_64 rng(20261217);
  for (int positive : {1, 3, 15}) {
    for (int negative : {1, 2, 8}) {
      const int k = positive + negative;
      const Eigen::MatrixXd jp = randomMatrix(rng, positive + 2, positive);
      const Eigen::MatrixXd jq = randomMatrix(rng, negative + 2, negative);
      const Eigen::MatrixXd p = jp.transpose() * jp + 0.1 * Eigen::MatrixXd::Identity(positive, positive);
      const Eigen::MatrixXd q = jq.transpose() * jq + 0.1 * Eigen::MatrixXd::Identity(negative, negative);
      const Eigen::MatrixXd g = randomMatrix(rng, positive, negative);
      Eigen::MatrixXd c(k, k);
      c << p, g, g.transpose(), g.transpose() * p.ldlt().solve(g) - q;
      const Eigen::VectorXd b = randomMatrix(rng, k, 1);
      const Eigen::VectorXd expected = c.fullPivLu().solve(b);
      Eigen::MatrixXd factor = c;
      factor.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);  // only the lower triangle is read
      Eigen::VectorXd x = b;
      ASSERT_TRUE(articulate::detail::signedCholeskyInPlace(factor.data(), k, positive)) << k;
      articulate::detail::signedCholeskySolveInPlace(factor.data(), k, positive, x.data());
      EXPECT_LE((x - expected).norm(), 1e-10 * expected.norm()) << positive << " " << negative;
      // All pivots positive (c is not positive definite), or the split one row off: refused.
      Eigen::MatrixXd wrong = c;
      EXPECT_FALSE(articulate::detail::signedCholeskyInPlace(wrong.data(), k, k)) << k;
      wrong = c;
      EXPECT_FALSE(articulate::detail::signedCholeskyInPlace(wrong.data(), k, positive - 1)) << k;
    }
  }
}

// The dual matrix J W J^T over the free columns, by rank-one updates (up to 8 rows) and by dot
// products of J^T's columns (above), with and without weights, against Eigen's product.
TEST(DualMatrix, BothSummationsGiveTheMaskedWeightedProduct) {
  std::mt19937_64 rng(20261219);
  for (int m : {3, 6, 8, 9, 18}) {
    const int n = 53;
    const Eigen::MatrixXd j = randomMatrix(rng, m, n);
    const Eigen::VectorXd w = randomMatrix(rng, n, 1).array().abs() + 0.1;
    std::vector<char> frozen(static_cast<size_t>(n), 0);
    for (int c = 0; c < n; c += 7) frozen[static_cast<size_t>(c)] = 1;
    Eigen::VectorXd mask = Eigen::VectorXd::Ones(n);
    for (int c = 0; c < n; ++c)
      if (frozen[static_cast<size_t>(c)]) mask[c] = 0.0;
    Eigen::MatrixXd transposed, weighted;
    for (bool weightedSum : {false, true}) {
      const Eigen::VectorXd d = weightedSum ? Eigen::VectorXd(w.cwiseProduct(mask)) : mask;
      const Eigen::MatrixXd expected = j * d.asDiagonal() * j.transpose();
      Eigen::MatrixXd actual = Eigen::MatrixXd::Constant(m, m, 1e300);
      articulate::detail::accumulateDualMatrix(j, frozen.data(), weightedSum ? w.data() : nullptr, actual,
                                               transposed, weighted);
      const Eigen::MatrixXd lower = actual.triangularView<Eigen::Lower>();
      const Eigen::MatrixXd expectedLower = expected.triangularView<Eigen::Lower>();
      EXPECT_LE((lower - expectedLower).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
          << m << " " << weightedSum;
    }
  }
}

// The fixed-size sums of the arms' 3 and 6 rows (unrolled, in local arrays) give the bits of the
// general loops, J W J^T and J^T y alike, with frozen columns and weights; and J^T y is the product.
TEST(DualMatrix, FixedRowSumsEqualTheGeneralLoopsBitForBit) {
  namespace kernels = articulate::detail::dual_kernels;
  std::mt19937_64 rng(20261216);
  for (int m : {3, 6}) {
    for (int n : {1, 7, 12}) {
      const Eigen::MatrixXd j = randomMatrix(rng, m, n);
      const Eigen::VectorXd w = randomMatrix(rng, n, 1).array().abs() + 0.1;
      const Eigen::VectorXd y = randomMatrix(rng, m, 1);
      std::vector<char> frozen(static_cast<size_t>(n), 0);
      for (int c = 1; c < n; c += 3) frozen[static_cast<size_t>(c)] = 1;
      for (const double* weights : {static_cast<const double*>(nullptr), w.data()}) {
        Eigen::MatrixXd general(m, m), fixed(m, m), unused;
        kernels::rankOneDual(j.data(), m, n, frozen.data(), weights, general.data());
        articulate::detail::accumulateDualMatrix(j, frozen.data(), weights, fixed, unused, unused);
        EXPECT_EQ(fixed, general) << m << " x " << n;
      }
      Eigen::VectorXd general(n), fixed(n);
      kernels::transposeTimes<0>(j.data(), m, n, frozen.data(), y.data(), general.data());
      articulate::detail::dualTransposeTimes(j, frozen.data(), y.data(), fixed.data());
      EXPECT_EQ(fixed, general) << m << " x " << n;
      Eigen::VectorXd expected = j.transpose() * y;
      for (int c = 0; c < n; ++c)
        if (frozen[static_cast<size_t>(c)]) expected[c] = 0.0;
      EXPECT_LE((fixed - expected).cwiseAbs().maxCoeff(), 1e-14 * (1.0 + expected.cwiseAbs().maxCoeff()));
    }
  }
}

// The iteration's small kernels give the bits of the Eigen expressions they replace: J x, and
// allFinite() on matrices with an infinity, a NaN, or only huge (finite) entries.
TEST(SmallProducts, EqualEigenBitForBit) {
  std::mt19937_64 rng(20261217);
  for (int m : {1, 2, 3, 5, 6, 8, 9}) {
    for (int n : {1, 7, 12}) {
      const Eigen::MatrixXd j = randomMatrix(rng, m, n);
      const Eigen::VectorXd x = randomMatrix(rng, n, 1);
      const Eigen::VectorXd expected = j * x;
      Eigen::VectorXd actual = Eigen::VectorXd::Constant(m, 1e300);
      articulate::detail::multiplyByColumns(j, x, actual);
      EXPECT_EQ(actual, expected) << m << " x " << n;
      const Eigen::VectorXd r = randomMatrix(rng, m, 1);
      Eigen::VectorXd gradient = Eigen::VectorXd::Constant(n, 1e300), eigenGradient(n);
      eigenGradient.noalias() = j.transpose() * r;
      articulate::detail::transposeTimesLikeEigen(j, r, gradient);
      EXPECT_EQ(gradient, eigenGradient) << m << " x " << n << " transposed";
      EXPECT_TRUE(articulate::detail::allEntriesFinite(j));
      Eigen::MatrixXd bad = j;
      for (double value : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(), 1.7e308}) {
        bad(m - 1, n / 2) = value;
        EXPECT_EQ(articulate::detail::allEntriesFinite(bad), bad.allFinite()) << value;
      }
      bad.setConstant(1.7e308);  // a sum of the entries themselves would overflow
      EXPECT_TRUE(articulate::detail::allEntriesFinite(bad));
    }
  }
}

}  // namespace
