// The hard inequality rows of LeastSquaresProblem (inequalityCount() > 0): the constrained step and
// the feasibility projection. Problems without rows never reach this file.
//
// A step solves   min_dx  1/2 dx^T M dx + g^T dx   s.t.   a_i . dx + b_i >= 0
// over the problem's rows (a_i = dc_i/dx, b_i = c_i(x)) and the box rows of the free parameters
// (dx_j >= lower_j - x_j, -dx_j >= x_j - upper_j), by a primal active set started from the
// unconstrained step d0 = -M^-1 g: the most violated row joins the working set W, the equality
// problem on W is solved through its Schur complement, dx = d0 + M^-1 A_W^T y with
// (A_W M^-1 A_W^T) y = -(b_W + A_W d0), and a row with a negative multiplier y_i leaves W. M is the
// step's own normal matrix (J^T J + H + mu I, with a tiny guard), so dx is the exact minimizer of
// the damped model under the linearized constraints; steepest descent uses M = I (a projected
// gradient step), and the feasibility projection uses M = I with d0 = 0.

#include <algorithm>
#include <cmath>
#include <limits>

#include "articulate/solvers/least_squares.h"
#include "solvers/dual_matrix.h"
#include "solvers/small_cholesky.h"

namespace articulate {

namespace {
// Relative guard added to the metric so it is positive definite when J^T J is singular (redundant
// IK with Gauss-Newton): the constraint correction then moves mostly along the null space of J.
constexpr double kMetricGuard = 1e-9;
// A candidate row counts as violated below this slack (in the row's units, length for IK).
constexpr double kViolation = 1e-14;
// The projection stops once every row holds to this (well inside IkConstraint's 1e-9).
constexpr double kRestored = 1e-13;
constexpr int kMaxProjections = 20;
// Passes of one active set (one row joins per pass): a step binds a few rows, a projection from a
// far infeasible seed may need many; past this the remaining violation (degenerate or cycling
// rows) is left to the next projection. Measured on the humanoid floor-and-balance benchmark:
// without a cap, cycling steps made solves 4x slower.
constexpr int kMaxStepPasses = 16;
constexpr int kMaxProjectionPasses = 64;
}  // namespace

void LeastSquaresSolver::evaluateInequalitiesAt(LeastSquaresProblem& problem, const Eigen::VectorXd& x) {
  const Eigen::Index k = inequalities_, n = x.size();
  if (ineqValid_ && ineqPoint_.size() == n && ineqPoint_ == x) return;
  if (ineqValues_.size() != k) ineqValues_.resize(k);
  if (ineqJacobian_.rows() != k || ineqJacobian_.cols() != n) ineqJacobian_.resize(k, n);
  problem.evaluateInequalities(x, ineqValues_, &ineqJacobian_);
  ineqPoint_ = x;
  ineqValid_ = true;
}

// Candidate rows: 0..k-1 the problem's, then k + j the lower and k + n + j the upper bound of
// parameter j. Frozen parameters do not move, so their columns and bounds take no part.
void LeastSquaresSolver::candidateRow(int row, Eigen::VectorXd& a, double& b, const Eigen::VectorXd& x,
                                      const SolverOptions& o) const {
  const int k = inequalities_, n = static_cast<int>(x.size());
  if (row < k) {
    a = ineqJacobian_.row(row).transpose();
    for (int j = 0; j < n; ++j)
      if (frozen_[static_cast<size_t>(j)]) a[j] = 0.0;
    b = ineqValues_[row];
    return;
  }
  a.setZero(n);
  const int j = (row - k) % n;
  if (row < k + n) {
    a[j] = 1.0;
    b = x[j] - o.lowerBounds[j];
  } else {
    a[j] = -1.0;
    b = o.upperBounds[j] - x[j];
  }
}

// M = J^T J + H + C over the free parameters (C = (mu + guard) I plus the trust radius' diagonal,
// when limitStepNorm() set one), identity on the frozen ones, factored for metricSolve(): in place
// (small_cholesky.h layout), or, when J is wide and H has no dense part, through the m x m
// Woodbury matrix S = I + J C^-1 J^T (dual_matrix.h). False when it cannot be factored.
bool LeastSquaresSolver::factorMetric(double mu, double diagonalScale) {
  const Eigen::Index m = jacobian_.rows(), n = jacobian_.cols();
  const double damping = mu + kMetricGuard * diagonalScale + (hasQuadratic_ ? hessian_.identityWeight : 0.0);
  metricWoodbury_ = m < n && !(hasQuadratic_ && hessian_.dense != nullptr);
  if (metricWoodbury_) {
    if (metricInverseDiagonal_.size() != n) metricInverseDiagonal_.resize(n);
    for (Eigen::Index j = 0; j < n; ++j)
      metricInverseDiagonal_[j] =
          frozen_[static_cast<size_t>(j)] ? 1.0 : 1.0 / (damping + (radiusActive_ ? radiusDamping_[j] : 0.0));
    if (metricSchur_.rows() != m) metricSchur_.resize(m, m);
    if (dualGramValid_ && !radiusActive_)  // C = damping I: S = I + J J^T / damping
      metricSchur_ = dualGram_ * (1.0 / damping);
    else
      detail::accumulateDualMatrix(jacobian_, frozen_.data(), metricInverseDiagonal_.data(), metricSchur_,
                                   dualTransposed_, dualWeighted_);
    metricSchur_.diagonal().array() += 1.0;
    return detail::choleskyInPlace(metricSchur_.data(), static_cast<int>(m));
  }
  freeJacobian_ = jacobian_;
  for (Eigen::Index j = 0; j < n; ++j)
    if (frozen_[static_cast<size_t>(j)]) freeJacobian_.col(j).setZero();
  metric_.noalias() = freeJacobian_.transpose() * freeJacobian_;
  if (hasQuadratic_ && hessian_.dense != nullptr) metric_ += *hessian_.dense;
  for (Eigen::Index j = 0; j < n; ++j)
    if (frozen_[static_cast<size_t>(j)]) {
      metric_.row(j).setZero();
      metric_.col(j).setZero();
      metric_(j, j) = 1.0;
    } else {
      metric_(j, j) += damping + (radiusActive_ ? radiusDamping_[j] : 0.0);
    }
  return detail::choleskyInPlace(metric_.data(), static_cast<int>(n));
}

// v <- M^-1 v with the factorization of factorMetric(). Woodbury:
// M^-1 v = C^-1 v - C^-1 J^T S^-1 J C^-1 v (the frozen columns of J take no part), with both
// products by J as matrix-vector products over the free part of C^-1 v.
void LeastSquaresSolver::metricSolve(Eigen::VectorXd& v) {
  const Eigen::Index n = v.size();
  if (!metricWoodbury_) {
    detail::choleskySolveInPlace(metric_.data(), static_cast<int>(n), v.data());
    return;
  }
  const Eigen::Index m = jacobian_.rows();
  if (metricProjection_.size() != m) metricProjection_.resize(m);
  if (metricFree_.size() != n) {
    metricFree_.resize(n);
    metricBack_.resize(n);
  }
  v.array() *= metricInverseDiagonal_.array();
  for (Eigen::Index j = 0; j < n; ++j) metricFree_[j] = frozen_[static_cast<size_t>(j)] ? 0.0 : v[j];
  metricProjection_.noalias() = jacobian_ * metricFree_;
  detail::choleskySolveInPlace(metricSchur_.data(), static_cast<int>(m), metricProjection_.data());
  metricBack_.noalias() = jacobian_.transpose() * metricProjection_;
  for (Eigen::Index j = 0; j < n; ++j)
    if (!frozen_[static_cast<size_t>(j)]) v[j] -= metricInverseDiagonal_[j] * metricBack_[j];
}

// The equality problem on the working set: step_ = freeStep_ + M^-1 A_W^T y. Drops the row with
// the most negative multiplier and solves again until every multiplier is >= 0. False when the
// Schur complement cannot be factored even with its guard.
// The slot of candidate `row` in the step's cache: its row a, offset b and M^-1 a, computed the
// first time the row enters the working set.
int LeastSquaresSolver::cachedRow(int row, const Eigen::VectorXd& x, const SolverOptions& o,
                                  bool identityMetric) {
  int& slot = qpSlot_[static_cast<size_t>(row)];
  if (slot >= 0) return slot;
  slot = qpCacheUsed_++;
  double b = 0.0;
  candidateRow(row, qpRow_, b, x, o);
  qpCacheRows_.col(slot) = qpRow_;
  qpCacheB_[slot] = b;
  if (!identityMetric) metricSolve(qpRow_);
  qpCacheColumns_.col(slot) = qpRow_;
  return slot;
}

bool LeastSquaresSolver::solveEqualityQp(const Eigen::VectorXd& x, const SolverOptions& o,
                                         bool identityMetric) {
  const int n = static_cast<int>(x.size());
  while (!active_.empty()) {
    const int w = static_cast<int>(active_.size());
    qpRows_.resize(w, n);
    qpColumns_.resize(n, w);
    qpRhs_.resize(w);
    for (int i = 0; i < w; ++i) {
      const int slot = cachedRow(active_[static_cast<size_t>(i)], x, o, identityMetric);
      qpRows_.row(i) = qpCacheRows_.col(slot).transpose();
      qpRhs_[i] = -(qpCacheB_[slot] + qpCacheRows_.col(slot).dot(freeStep_));
      qpColumns_.col(i) = qpCacheColumns_.col(slot);
    }
    qpSchur_.noalias() = qpRows_ * qpColumns_;
    const double guard = 1e-12 * std::max(qpSchur_.diagonal().maxCoeff(), 1e-300);
    qpSchur_.diagonal().array() += guard;
    if (!detail::solveSymmetricPositiveDefinite(qpSchur_.data(), w, qpRhs_.data())) return false;
    Eigen::Index worst = 0;
    if (qpRhs_.minCoeff(&worst) < 0.0) {
      active_.erase(active_.begin() + worst);
      continue;
    }
    step_ = freeStep_;
    step_.noalias() += qpColumns_ * qpRhs_;
    return step_.allFinite();
  }
  step_ = freeStep_;
  return true;
}

// The candidate row (not in the working set) that step `dx` violates most, beyond kViolation, or -1.
// Rows are scanned in candidate order (the problem's, the lower bounds, the upper bounds) and the
// first of equal slacks wins; frozen parameters' bounds take no part. The working set is marked in
// activeMark_ instead of searched for each row.
int LeastSquaresSolver::mostViolated(const Eigen::VectorXd& x, const SolverOptions& o,
                                     const Eigen::VectorXd& dx) {
  const int n = static_cast<int>(x.size()), k = inequalities_;
  const int candidates = k + 2 * n;
  if (activeMark_.size() != static_cast<size_t>(candidates))
    activeMark_.assign(static_cast<size_t>(candidates), 0);
  for (int row : active_) activeMark_[static_cast<size_t>(row)] = 1;
  // The problem's rows along the step in one product (frozen parameters do not move).
  maskedStep_ = dx;
  for (int j = 0; j < n; ++j)
    if (frozen_[static_cast<size_t>(j)]) maskedStep_[j] = 0.0;
  rowSlack_ = ineqValues_;
  rowSlack_.noalias() += ineqJacobian_ * maskedStep_;
  int worst = -1;
  double worstSlack = -kViolation;
  auto consider = [&](int row, double slack) {
    if (slack < worstSlack && !activeMark_[static_cast<size_t>(row)]) {
      worstSlack = slack;
      worst = row;
    }
  };
  for (int row = 0; row < k; ++row) consider(row, rowSlack_[row]);
  if (o.lowerBounds.size() != 0)
    for (int j = 0; j < n; ++j)
      if (!frozen_[static_cast<size_t>(j)]) consider(k + j, x[j] + dx[j] - o.lowerBounds[j]);
  if (o.upperBounds.size() != 0)
    for (int j = 0; j < n; ++j)
      if (!frozen_[static_cast<size_t>(j)]) consider(k + n + j, o.upperBounds[j] - x[j] - dx[j]);
  for (int row : active_) activeMark_[static_cast<size_t>(row)] = 0;
  return worst;
}

// Turns freeStep_ (the unconstrained step) into the constrained one in step_.
void LeastSquaresSolver::solveActiveSet(const Eigen::VectorXd& x, const SolverOptions& o,
                                        bool identityMetric) {
  // Projections (and steepest descent) use the identity metric and may need many rows.
  const int maxPasses = identityMetric ? kMaxProjectionPasses : kMaxStepPasses;
  const int n = static_cast<int>(x.size());
  const int candidates = inequalities_ + 2 * n;
  active_.clear();
  step_ = freeStep_;
  // Each pass adds one new row at most, so maxPasses slots hold every row the step can use.
  qpSlot_.assign(static_cast<size_t>(candidates), -1);
  qpCacheUsed_ = 0;
  if (qpCacheRows_.rows() != n || qpCacheRows_.cols() < maxPasses) {
    qpCacheRows_.resize(n, maxPasses);
    qpCacheColumns_.resize(n, maxPasses);
    qpCacheB_.resize(maxPasses);
  }
  // Each pass adds one row; a bound on the passes guards against cycling on degenerate rows (the
  // final projection then takes care of what is left).
  for (int pass = 0; pass < std::min(2 * candidates + 8, maxPasses); ++pass) {
    const int worst = mostViolated(x, o, step_);
    if (worst < 0) return;
    active_.push_back(worst);
    if (!solveEqualityQp(x, o, identityMetric)) return;
  }
}

bool LeastSquaresSolver::constrainStep(LeastSquaresProblem& problem, const Eigen::VectorXd& x,
                                       const SolverOptions& o, double mu, double diagonalScale) {
  evaluateInequalitiesAt(problem, x);
  // A step that keeps every row is the constrained step too: no metric, no active set.
  active_.clear();
  if (mostViolated(x, o, step_) < 0) return step_.allFinite();
  const bool identityMetric = o.method == Method::SteepestDescent;
  if (!identityMetric && !factorMetric(mu, diagonalScale)) return false;
  freeStep_ = step_;
  solveActiveSet(x, o, identityMetric);
  return step_.allFinite();
}

// True when x keeps every row to kRestored. Only the values are evaluated (no Jacobian) unless
// they are cached for x: most trial points hold, and a rejected one's Jacobian would be wasted
// work, as would the cached rows of the current iterate be if they were overwritten.
bool LeastSquaresSolver::feasibleAt(LeastSquaresProblem& problem, const Eigen::VectorXd& x) {
  if (ineqValid_ && ineqPoint_.size() == x.size() && ineqPoint_ == x)
    return ineqValues_.minCoeff() >= -kRestored;
  if (ineqCheck_.size() != inequalities_) ineqCheck_.resize(inequalities_);
  problem.evaluateInequalities(x, ineqCheck_, nullptr);
  return ineqCheck_.minCoeff() >= -kRestored;
}

// Gauss-Newton projections of x onto the rows (and the box): x <- x + dx with
// min |dx|^2 s.t. c(x) + C dx >= 0, until every row holds to kRestored. True when x moved.
bool LeastSquaresSolver::restoreFeasibility(LeastSquaresProblem& problem, Eigen::VectorXd& x,
                                            const SolverOptions& o) {
  const Eigen::Index n = x.size();
  const bool hasLower = o.lowerBounds.size() != 0, hasUpper = o.upperBounds.size() != 0;
  if (hasLower) x = x.cwiseMax(o.lowerBounds);
  if (hasUpper) x = x.cwiseMin(o.upperBounds);
  if (feasibleAt(problem, x)) return false;
  // The iteration's step and frozen set are kept: the projection is called between the two uses.
  savedStep_ = step_;
  savedFrozen_ = frozen_;
  for (Eigen::Index j = 0; j < n; ++j)
    frozen_[static_cast<size_t>(j)] = hasLower && hasUpper && o.lowerBounds[j] == o.upperBounds[j];
  bool moved = false;
  for (int pass = 0; pass < kMaxProjections; ++pass) {
    evaluateInequalitiesAt(problem, x);
    if (!ineqValues_.allFinite() || !ineqJacobian_.allFinite() || ineqValues_.minCoeff() >= -kRestored) break;
    freeStep_.setZero(n);
    solveActiveSet(x, o, true);
    if (!step_.allFinite()) break;
    x += step_;
    if (hasLower) x = x.cwiseMax(o.lowerBounds);
    if (hasUpper) x = x.cwiseMin(o.upperBounds);
    moved = true;
  }
  step_.swap(savedStep_);
  frozen_.swap(savedFrozen_);
  return moved;
}

}  // namespace articulate
