#include "articulate/solvers/least_squares.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "articulate/error.h"
#include "articulate/solvers/finite_difference.h"
#include "model/validation.h"
#include "solvers/dual_matrix.h"
#include "solvers/small_cholesky.h"
#include "solvers/small_products.h"

namespace articulate {

namespace {

// |x|_2 without overflow: the plain norm, and the scaled (slower) one only when the plain one
// overflowed, as it does for |x| > ~1.3e154.
double overflowSafeNorm(const Eigen::VectorXd& x) {
  const double norm = x.norm();
  return std::isfinite(norm) ? norm : x.stableNorm();
}
// When J^T J (or J J^T) is singular, Gauss-Newton retries with (J^T J + g I) dx = -J^T r, g this small
// relative to max diag(J^T J): the minimum-norm step with singular values below sqrt(g) filtered
// out, instead of a failure.
constexpr double kGaussNewtonGuard = 1e-12;

}  // namespace

const char* ToString(TerminationReason reason) {
  switch (reason) {
    case TerminationReason::ConvergedOnResidual:
      return "converged-on-residual";
    case TerminationReason::ConvergedOnGradient:
      return "converged-on-gradient";
    case TerminationReason::ConvergedOnStep:
      return "converged-on-step";
    case TerminationReason::ConvergedOnCost:
      return "converged-on-cost";
    case TerminationReason::IterationLimit:
      return "iteration-limit";
    case TerminationReason::TimeLimit:
      return "time-limit";
    case TerminationReason::Stalled:
      return "stalled";
    case TerminationReason::NumericalFailure:
      return "numerical-failure";
    case TerminationReason::StartOutsideDomain:
      return "start-outside-domain";
  }
  return "unknown";
}

bool isConverged(TerminationReason reason) {
  return reason == TerminationReason::ConvergedOnResidual ||
         reason == TerminationReason::ConvergedOnGradient || reason == TerminationReason::ConvergedOnStep ||
         reason == TerminationReason::ConvergedOnCost;
}

const char* ToString(Method method) {
  switch (method) {
    case Method::SteepestDescent:
      return "steepest-descent";
    case Method::GaussNewton:
      return "gauss-newton";
    case Method::LevenbergMarquardt:
      return "levenberg-marquardt";
  }
  return "unknown";
}

const char* ToString(StopRule rule) {
  switch (rule) {
    case StopRule::Change:
      return "change";
    case StopRule::Iterations:
      return "iterations";
    case StopRule::Either:
      return "either";
  }
  return "unknown";
}

const char* ToString(JacobianMode mode) {
  switch (mode) {
    case JacobianMode::Automatic:
      return "automatic";
    case JacobianMode::Analytic:
      return "analytic";
    case JacobianMode::ForwardDifference:
      return "forward";
    case JacobianMode::CentralDifference:
      return "central";
  }
  return "unknown";
}

FunctionProblem::FunctionProblem(int residualCount, int parameterCount, Residuals residuals,
                                 Jacobian jacobian)
    : m_(residualCount),
      n_(parameterCount),
      residuals_(std::move(residuals)),
      jacobian_(std::move(jacobian)) {
  detail::checkProblemSize(m_, n_, "residualCount", "parameterCount");
  if (!residuals_) throw Error("residuals", "must be a callable function");
}

bool FunctionProblem::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& residuals,
                               Eigen::MatrixXd* jacobian) {
  if (!residuals_(x, residuals)) return false;
  if (jacobian != nullptr && jacobian_) return jacobian_(x, *jacobian);
  return true;
}

void validateIterationOptions(const IterationOptions& o, int n) {
  detail::checkIterationLimit(o.maxIterations, o.recordHistory, n);
  detail::checkTimeBudget(o.maxSeconds);
  detail::requirePositive(o.stepSize, "options.stepSize");
  if (o.stepSize > 10.0)
    throw Error("options.stepSize", "must be at most 10 (got " + detail::formatNumber(o.stepSize) + ")");
  detail::requireNonNegative(o.stepTolerance, "options.stepTolerance");
}

void validateOptions(const SolverOptions& o, int n, bool hasAnalyticJacobian) {
  auto nonNegative = [](double value, const char* field) { detail::requireNonNegative(value, field); };
  validateIterationOptions(o, n);
  if (o.maxLineSearchHalvings < 0 || o.maxLineSearchHalvings > 1000)
    throw Error("options.maxLineSearchHalvings", "must be within [0, 1000]");
  nonNegative(o.residualTolerance, "options.residualTolerance");
  nonNegative(o.costTolerance, "options.costTolerance");
  if (o.costTolerance >= 1.0)
    throw Error("options.costTolerance",
                "must be below 1 (got " + detail::formatNumber(o.costTolerance) + ")");
  nonNegative(o.heldCostTolerance, "options.heldCostTolerance");
  if (o.heldCostTolerance >= 1.0)
    throw Error("options.heldCostTolerance",
                "must be below 1 (got " + detail::formatNumber(o.heldCostTolerance) + ")");
  nonNegative(o.gradientTolerance, "options.gradientTolerance");
  detail::requirePositive(o.initialDampingScale, "options.initialDampingScale");
  detail::requireFinite(o.maxDamping, "options.maxDamping");
  if (o.maxDamping < 1.0) throw Error("options.maxDamping", "must be at least 1");
  if (!(o.maxStepNorm > 0.0))
    throw Error("options.maxStepNorm", "must be positive (got " + detail::formatNumber(o.maxStepNorm) + ")");
  if (o.stepNormScale.size() != 0 && o.stepNormScale.size() != n)
    throw Error("options.stepNormScale", "expected " + std::to_string(n) + " values or none, got " +
                                             std::to_string(o.stepNormScale.size()));
  for (Eigen::Index i = 0; i < o.stepNormScale.size(); ++i)
    detail::requireNonNegative(o.stepNormScale[i],
                               detail::indexed("options.stepNormScale", static_cast<size_t>(i)));
  nonNegative(o.finiteDifferenceStep, "options.finiteDifferenceStep");
  if (o.jacobian == JacobianMode::Analytic && !hasAnalyticJacobian)
    throw Error("options.jacobian", "'analytic' was requested but the problem provides no Jacobian");
  const bool hasLower = o.lowerBounds.size() != 0, hasUpper = o.upperBounds.size() != 0;
  if (hasLower && o.lowerBounds.size() != n)
    throw Error("options.lowerBounds", "expected " + std::to_string(n) + " values or none, got " +
                                           std::to_string(o.lowerBounds.size()));
  if (hasUpper && o.upperBounds.size() != n)
    throw Error("options.upperBounds", "expected " + std::to_string(n) + " values or none, got " +
                                           std::to_string(o.upperBounds.size()));
  for (Eigen::Index i = 0; i < (hasLower ? n : 0); ++i)
    if (std::isnan(o.lowerBounds[i]) || o.lowerBounds[i] == std::numeric_limits<double>::infinity())
      throw Error(detail::indexed("options.lowerBounds", static_cast<size_t>(i)),
                  "must be finite or -infinity");
  for (Eigen::Index i = 0; i < (hasUpper ? n : 0); ++i)
    if (std::isnan(o.upperBounds[i]) || o.upperBounds[i] == -std::numeric_limits<double>::infinity())
      throw Error(detail::indexed("options.upperBounds", static_cast<size_t>(i)),
                  "must be finite or +infinity");
  if (hasLower && hasUpper)
    for (Eigen::Index i = 0; i < n; ++i)
      if (o.lowerBounds[i] > o.upperBounds[i])
        throw Error(detail::indexed("options.lowerBounds", static_cast<size_t>(i)),
                    "is above the upper bound");
}

SolverSummary LeastSquaresSolver::solve(LeastSquaresProblem& problem, Eigen::VectorXd& x,
                                        const SolverOptions& options) {
  SolverSummary summary;
  solve(problem, x, options, summary);
  return summary;
}

void LeastSquaresSolver::resize(int m, int n) {
  if (r_.size() != m || gradient_.size() != n) {
    r_.resize(m);
    trialR_.resize(m);
    jStep_.resize(m);
    scratchR_.resize(m);
    dual_.resize(m);
    gradient_.resize(n);
    quadraticGradient_.setZero(n);
    trialQuadraticGradient_.setZero(n);
    hStep_.resize(n);
    step_.resize(n);
    trialX_.resize(n);
    scratchX_.resize(n);
    jacobian_.resize(m, n);
    trialJacobian_.resize(m, n);
    freeJacobian_.resize(m, n);
    frozen_.assign(static_cast<size_t>(n), 0);
    // Sized with the rest: a later solve whose trust radius first binds (and takes the normal
    // path) allocates nothing either.
    radiusDamping_.resize(n);
    dualWeights_.resize(n);
    normal_.resize(n, n);
  }
}

LeastSquaresSolver::Evaluation LeastSquaresSolver::evaluate(LeastSquaresProblem& problem,
                                                            const Eigen::VectorXd& x, Eigen::VectorXd& r,
                                                            Eigen::MatrixXd* jacobian,
                                                            const SolverOptions& options,
                                                            SolverSummary& summary) {
  const bool analytic = options.jacobian == JacobianMode::Analytic ||
                        (options.jacobian == JacobianMode::Automatic && problem.hasAnalyticJacobian());
  ++summary.residualEvaluations;
  if (jacobian != nullptr && analytic) ++summary.jacobianEvaluations;
  if (!problem.evaluate(x, r, analytic ? jacobian : nullptr)) return Evaluation::Rejected;
  // One test for both: a NaN or infinite residual makes F = |r|^2 non-finite, and so do finite
  // residuals above ~1.3e154, whose infinite cost would compare as neither better nor worse.
  if (!std::isfinite(r.squaredNorm())) return Evaluation::NotFinite;
  if (jacobian == nullptr) return Evaluation::Ok;
  if (!analytic) {
    ++summary.jacobianEvaluations;
    const JacobianMode mode = options.jacobian == JacobianMode::ForwardDifference
                                  ? JacobianMode::ForwardDifference
                                  : JacobianMode::CentralDifference;
    const int calls = finiteDifferenceJacobian(problem, x, r, mode, options.finiteDifferenceStep, *jacobian,
                                               scratchX_, scratchR_);
    if (calls < 0) return Evaluation::NotFinite;
    summary.residualEvaluations += calls;
  }
  return detail::allEntriesFinite(*jacobian) ? Evaluation::Ok : Evaluation::NotFinite;
}

double LeastSquaresSolver::projectedGradient(const Eigen::VectorXd& x, const SolverOptions& options) {
  // gradient_ = J^T r is half the gradient of F; a component pinned at a bound and pushing outward
  // cannot move, so it is frozen for this iteration.
  if (jacobian_.rows() <= detail::kRankOneDualLimit)
    detail::transposeTimesLikeEigen(jacobian_, r_, gradient_);
  else
    gradient_.noalias() = jacobian_.transpose() * r_;
  if (hasQuadratic_) gradient_ += quadraticGradient_;
  const bool hasLower = options.lowerBounds.size() != 0, hasUpper = options.upperBounds.size() != 0;
  const double* lower = options.lowerBounds.data();
  const double* upper = options.upperBounds.data();
  const double* values = x.data();
  double* gradient = gradient_.data();
  char* frozen = frozen_.data();
  double norm = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double g = gradient[i];
    bool pinned = false;
    if (hasLower) pinned = pinned || (values[i] <= lower[i] && g > 0.0);
    if (hasUpper) pinned = pinned || (values[i] >= upper[i] && g < 0.0);
    if (hasLower && hasUpper) pinned = pinned || lower[i] == upper[i];
    frozen[i] = pinned;
    const double kept = pinned ? 0.0 : g;
    gradient[i] = kept;
    norm = std::max(norm, std::abs(kept));
  }
  return norm;
}

double LeastSquaresSolver::quadraticForm(const Eigen::VectorXd& v) {
  double value = hessian_.identityWeight * v.squaredNorm();
  if (hessian_.dense != nullptr) {
    hStep_.noalias() = *hessian_.dense * v;
    value += v.dot(hStep_);
  }
  return value;
}

bool LeastSquaresSolver::computeStep(const SolverOptions& options, double mu) {
  const Eigen::Index m = jacobian_.rows(), n = jacobian_.cols();
  if (options.method == Method::SteepestDescent) {
    freeJacobian_ = jacobian_;
    for (Eigen::Index i = 0; i < n; ++i)
      if (frozen_[static_cast<size_t>(i)]) freeJacobian_.col(i).setZero();
    // Cauchy step -(|g|^2 / (|J g|^2 + g^T H g)) g, computed along u = g / |g|_inf: the ratio is
    // the same, and |J u|^2 neither underflows for a tiny gradient nor overflows for a huge one.
    const double gradientScale = gradient_.cwiseAbs().maxCoeff();
    if (!(gradientScale > 0.0)) return false;
    step_ = gradient_ / gradientScale;
    jStep_.noalias() = freeJacobian_ * step_;
    const double curvature = jStep_.squaredNorm() + (hasQuadratic_ ? quadraticForm(step_) : 0.0);
    if (!(curvature > 0.0)) return false;
    step_ *= -(step_.squaredNorm() / curvature) * gradientScale;
    return step_.allFinite();
  }
  // (J^T J + H + mu I) dx = -g, or its dual through the m x m system when m < n and H is a multiple
  // of the identity: the smaller system gives the same step.
  // With the trust radius' diagonal (limitStepNorm()) the dual form needs H = 0.
  if (hasQuadratic_ && hessian_.dense != nullptr && hessian_.lowRankBasis != nullptr &&
      m + hessian_.lowRankBasis->cols() < n)
    return computeLowRankStep(mu);
  const bool softIdentity = hasQuadratic_ && hessian_.identityWeight > 0.0;
  const bool dual =
      m < n && (!hasQuadratic_ || hessian_.dense == nullptr) && !(radiusActive_ && softIdentity);
  return dual ? computeDualStep(mu) : computeNormalStep(mu);
}

// The dual step with a diagonal damping L = mu + radiusDamping_ (no quadratic term): since
// (J^T J + L)^-1 J^T = L^-1 J^T (J L^-1 J^T + I)^-1, dx = -L^-1 J^T y with (J L^-1 J^T + I) y = r.
bool LeastSquaresSolver::computeScaledDualStep(double mu) {
  if (radiusIsUniform_) return computeUniformDualStep(mu);
  const Eigen::Index m = jacobian_.rows(), n = jacobian_.cols();
  double* A = dualNormal_.data();
  const char* frozen = frozen_.data();
  const int k = static_cast<int>(m);
  for (Eigen::Index j = 0; j < n; ++j) dualWeights_[j] = 1.0 / (mu + radiusDamping_[j]);
  detail::accumulateDualMatrix(jacobian_, frozen, dualWeights_.data(), dualNormal_, dualTransposed_,
                               dualWeighted_);
  for (int a = 0; a < k; ++a) {
    A[a + a * k] += 1.0;
    dual_[a] = r_[a];
  }
  if (!detail::solveSymmetricPositiveDefinite(A, k, dual_.data())) return false;
  detail::dualTransposeTimes(jacobian_, frozen, dual_.data(), step_.data());
  for (Eigen::Index j = 0; j < n; ++j) step_[j] = -step_[j] * dualWeights_[j];
  return step_.allFinite();
}

// The dual step with L = (mu + radiusUniform_) I: dx = J^T (J J^T + L)^-1 (-r), with J J^T summed
// once per Jacobian into dualGram_ and only its diagonal shifted for each try of the kappa search
// (limitStepNorm()). factorMetric() never reads that Gram while the radius is active.
bool LeastSquaresSolver::computeUniformDualStep(double mu) {
  const Eigen::Index m = jacobian_.rows();
  if (!dualGramValid_) {
    if (dualGram_.rows() != m) dualGram_.resize(m, m);  // once per size
    detail::accumulateDualMatrix(jacobian_, frozen_.data(), nullptr, dualGram_, dualTransposed_,
                                 dualWeighted_);
    dualGramValid_ = true;
  }
  dualNormal_ = dualGram_;
  return solveShiftedDual(mu + radiusUniform_);
}

// dx = J^T (dualNormal_ + d I)^-1 (-r), dualNormal_ holding J J^T over the free columns.
bool LeastSquaresSolver::solveShiftedDual(double d) {
  const int k = static_cast<int>(jacobian_.rows());
  double* A = dualNormal_.data();
  for (int a = 0; a < k; ++a) {
    A[a + a * k] += d;
    dual_[a] = -r_[a];
  }
  if (!detail::solveSymmetricPositiveDefinite(A, k, dual_.data())) return false;
  detail::dualTransposeTimes(jacobian_, frozen_.data(), dual_.data(), step_.data());
  return step_.allFinite();
}

bool LeastSquaresSolver::computeDualStep(double mu) {
  const Eigen::Index m = jacobian_.rows(), n = jacobian_.cols();
  if (dualNormal_.rows() != m) dualNormal_.resize(m, m);  // once per size: solves then reuse it
  if (radiusActive_) return computeScaledDualStep(mu);
  double* A = dualNormal_.data();
  const char* frozen = frozen_.data();
  const int k = static_cast<int>(m);
  detail::accumulateDualMatrix(jacobian_, frozen, nullptr, dualNormal_, dualTransposed_, dualWeighted_);
  // The constrained step's metric may reuse it (factorMetric()). Not at kRankOneDualLimit rows or
  // fewer: there summing costs little, and the metric's own weighted sum keeps the rounding (and
  // so the work counts) of the lamp's and the arms' constrained solves.
  if (inequalities_ > 0 && m > detail::kRankOneDualLimit) {
    dualGram_ = dualNormal_;
    dualGramValid_ = true;
  }
  const double d = mu + (hasQuadratic_ ? hessian_.identityWeight : 0.0);
  // Without H: dx = J^T (J J^T + mu I)^-1 (-r).
  if (!(hasQuadratic_ && hessian_.identityWeight > 0.0)) return solveShiftedDual(d);
  for (int a = 0; a < k; ++a) A[a + a * k] += d;
  // With H = lambda I, (J^T J + d I)^-1 by Woodbury: dx = -(g - J^T y) / d, (J J^T + d I) y = J g,
  // where g (frozen entries zero) already holds J^T r + lambda (x - c).
  dual_.noalias() = jacobian_ * gradient_;
  if (!detail::solveSymmetricPositiveDefinite(A, k, dual_.data())) return false;
  detail::dualTransposeTimes(jacobian_, frozen, dual_.data(), step_.data());
  for (Eigen::Index j = 0; j < n; ++j) step_[j] = frozen[j] ? 0.0 : -(gradient_[j] - step_[j]) / d;
  return step_.allFinite();
}

// computeLowRankStep()'s system for the damping L (frozen parameters weighted 0): B = [J^T V]
// (lowRankB_), L^-1 g (lowRankWeighted_), the lower triangle of C = E^-1 + B^T L^-1 B
// (lowRankCapacity_) by dot products of contiguous columns, and u = B^T L^-1 g (lowRankRhs_).
void LeastSquaresSolver::formLowRankSystem(double mu) {
  const Eigen::MatrixXd& basis = *hessian_.lowRankBasis;
  const Eigen::Index m = jacobian_.rows(), n = jacobian_.cols(), r = basis.cols(), k = m + r;
  const double diagonal = hessian_.identityWeight + hessian_.lowRankShift + mu;
  if (lowRankB_.rows() != n || lowRankB_.cols() != k) {  // once per size: later solves reuse them
    lowRankB_.resize(n, k);
    lowRankWeightedB_.resize(n, k);
    lowRankCapacity_.resize(k, k);
    lowRankRhs_.resize(k);
    lowRankWeighted_.resize(n);
    lowRankBack_.resize(n);
  }
  for (Eigen::Index j = 0; j < n; ++j)
    dualWeights_[j] =
        frozen_[static_cast<size_t>(j)] ? 0.0 : 1.0 / (diagonal + (radiusActive_ ? radiusDamping_[j] : 0.0));
  lowRankB_.leftCols(m) = jacobian_.transpose();
  lowRankB_.rightCols(r) = basis;
  lowRankWeightedB_.noalias() = dualWeights_.asDiagonal() * lowRankB_;
  lowRankWeighted_ = dualWeights_.cwiseProduct(gradient_);
  for (Eigen::Index b = 0; b < k; ++b) {
    for (Eigen::Index a = b; a < k; ++a)
      lowRankCapacity_(a, b) = lowRankWeightedB_.col(a).dot(lowRankB_.col(b));
    lowRankCapacity_(b, b) += b < m ? 1.0 : 1.0 / (*hessian_.lowRankScale)[b - m];
    lowRankRhs_[b] = lowRankB_.col(b).dot(lowRankWeighted_);
  }
}

// The step with a factored quadratic term H = lambda I + s I + V diag(t) V^T (t < 0,
// QuadraticHessian::lowRankBasis) when m + r < n: with L = (lambda + s + mu) I plus the trust
// radius' diagonal, N = J^T J + H + mu I = L + B E B^T for B = [J^T V], E = diag(I, diag(t)), and
// by Woodbury N^-1 g = L^-1 g - L^-1 B z with C z = B^T L^-1 g, C = E^-1 + B^T L^-1 B, an
// (m + r) system. C is quasi-definite: its J block I + J L^-1 J^T is positive definite and the
// Schur complement of the V block is negative definite (because N is positive definite), so it
// is factored as U^T S U without pivoting.
bool LeastSquaresSolver::computeLowRankStep(double mu) {
  formLowRankSystem(mu);
  const int m = static_cast<int>(jacobian_.rows()), k = static_cast<int>(lowRankCapacity_.rows());
  if (!detail::signedCholeskyInPlace(lowRankCapacity_.data(), k, m)) return false;
  detail::signedCholeskySolveInPlace(lowRankCapacity_.data(), k, m, lowRankRhs_.data());
  lowRankBack_.noalias() = lowRankB_ * lowRankRhs_;
  // dx = -(L^-1 g - L^-1 B z); L^-1 is 0 on the frozen parameters.
  step_ = dualWeights_.cwiseProduct(lowRankBack_) - lowRankWeighted_;
  return step_.allFinite();
}

namespace {
// Largest parameter count whose J^T J is summed by plain dot products; above it Eigen's blocked,
// vectorized rank update wins (its packing costs more than the products of a 7-DOF arm).
constexpr Eigen::Index kDotProductNormalLimit = 16;

// The lower triangle of J^T J into `normal` (n x n, already sized; the upper triangle is not read).
void accumulateNormalMatrix(const Eigen::MatrixXd& jacobian, Eigen::MatrixXd& normal) {
  const Eigen::Index m = jacobian.rows(), n = jacobian.cols();
  if (n > kDotProductNormalLimit) {
    normal.setZero();
    normal.selfadjointView<Eigen::Lower>().rankUpdate(jacobian.transpose());
    return;
  }
  const double* J = jacobian.data();
  double* A = normal.data();
  for (Eigen::Index b = 0; b < n; ++b) {
    const double* columnB = J + b * m;
    for (Eigen::Index a = b; a < n; ++a) {
      const double* columnA = J + a * m;
      double sum = 0.0;
      for (Eigen::Index i = 0; i < m; ++i) sum += columnA[i] * columnB[i];
      A[a + b * n] = sum;
    }
  }
}
}  // namespace

bool LeastSquaresSolver::computeNormalStep(double mu) {
  const Eigen::Index n = jacobian_.cols();
  if (normal_.rows() != n) normal_.resize(n, n);  // once per size: solves then reuse it
  double* A = normal_.data();
  const char* frozen = frozen_.data();
  const int k = static_cast<int>(n);
  // J^T J through Eigen's blocked, vectorized symmetric rank update (lower triangle).
  bool anyFrozen = false;
  for (Eigen::Index j = 0; j < n; ++j) anyFrozen = anyFrozen || frozen[j];
  if (anyFrozen) {
    freeJacobian_ = jacobian_;
    for (Eigen::Index j = 0; j < n; ++j)
      if (frozen[j]) freeJacobian_.col(j).setZero();
  }
  accumulateNormalMatrix(anyFrozen ? freeJacobian_ : jacobian_, normal_);
  if (hasQuadratic_) {
    if (hessian_.dense != nullptr) normal_.triangularView<Eigen::Lower>() += *hessian_.dense;
    normal_.diagonal().array() += hessian_.identityWeight;
    if (anyFrozen)
      for (int i = 0; i < k; ++i)
        if (frozen[i]) {
          normal_.row(i).setZero();
          normal_.col(i).setZero();
        }
  }
  for (int i = 0; i < k; ++i) {
    A[i + i * k] += frozen[i] ? 1.0 : mu + (radiusActive_ ? radiusDamping_[i] : 0.0);
    step_[i] = frozen[i] ? 0.0 : -gradient_[i];
  }
  if (!detail::solveSymmetricPositiveDefinite(A, k, step_.data())) return false;
  return step_.allFinite();
}

/// The loop state of one solve, with the bookkeeping every iteration shares.
struct LeastSquaresSolver::Run {
  LeastSquaresProblem& problem;
  Eigen::VectorXd& x;
  const SolverOptions& options;
  SolverSummary& summary;
  bool testConvergence = true;
  double cost = 0.0, trialCost = 0.0, gradientNorm = 0.0, gradientBefore = 0.0;
  double diagonalScale = 1.0, mu = 0.0, nu = 2.0;

  void clamp(Eigen::VectorXd& v) const {
    if (options.lowerBounds.size() != 0) v = v.cwiseMax(options.lowerBounds);
    if (options.upperBounds.size() != 0) v = v.cwiseMin(options.upperBounds);
    if (problem.hasProjection()) problem.project(v);  // LeastSquaresProblem::project()
  }
  void finish(TerminationReason reason) const {
    summary.reason = reason;
    summary.finalCost = cost;
    summary.gradientNorm = gradientNorm;
  }
  void record(double stepNorm, double damping, bool accepted) const {
    if (!options.recordHistory) return;
    IterationRecord entry;
    entry.iteration = summary.iterations;
    entry.cost = cost;
    entry.stepNorm = stepNorm;
    entry.gradientNorm = gradientBefore;
    entry.damping = damping;
    entry.accepted = accepted;
    entry.x = x;
    summary.history.push_back(std::move(entry));
  }
  // A Levenberg-Marquardt step that was not taken: more damping (Nielsen). True once the damping
  // passed its bound, which ends the solve as Stalled.
  bool reject() {
    mu *= nu;
    nu *= 2.0;
    record(0.0, mu, false);
    if (mu <= options.maxDamping * diagonalScale) return false;
    finish(TerminationReason::Stalled);
    return true;
  }
};

bool LeastSquaresSolver::evaluateTrial(Run& run) {
  const bool ok =
      evaluate(run.problem, trialX_, trialR_, &trialJacobian_, run.options, run.summary) == Evaluation::Ok;
  run.trialCost = std::numeric_limits<double>::infinity();
  if (ok) {
    run.trialCost = trialR_.squaredNorm();
    if (hasQuadratic_) run.trialCost += run.problem.quadraticCost(trialX_, &trialQuadraticGradient_);
  }
  return ok && std::isfinite(run.trialCost);
}

void LeastSquaresSolver::acceptTrial(Run& run) {
  dualGramValid_ = false;  // a new Jacobian
  run.x.swap(trialX_);
  r_.swap(trialR_);
  jacobian_.swap(trialJacobian_);
  if (hasQuadratic_) quadraticGradient_.swap(trialQuadraticGradient_);
  run.cost = run.trialCost;
  run.gradientNorm = projectedGradient(run.x, run.options);
}

// frozen_ is projectedGradient()'s at the accepted point: the parameters held at a bound there,
// and the locked ones (equal bounds), which are not held by the solve and do not count.
double LeastSquaresSolver::costThreshold(const Run& run) const {
  const SolverOptions& o = run.options;
  if (!(o.heldCostTolerance > o.costTolerance)) return o.costTolerance;
  const bool hasLower = o.lowerBounds.size() != 0, hasUpper = o.upperBounds.size() != 0;
  for (Eigen::Index i = 0; i < run.x.size(); ++i) {
    const bool locked = hasLower && hasUpper && o.lowerBounds[i] == o.upperBounds[i];
    if (frozen_[static_cast<size_t>(i)] && !locked) return o.heldCostTolerance;
  }
  return o.costTolerance;
}

// The convergence tests after an accepted step, in TerminationReason order. True when one fired.
bool LeastSquaresSolver::converged(Run& run, double stepNorm, double previousCost) {
  if (!run.testConvergence) return false;
  const SolverOptions& o = run.options;
  TerminationReason reason;
  if (std::sqrt(run.cost) <= o.residualTolerance || (!hasQuadratic_ && run.problem.residualsAcceptable(r_)))
    reason = TerminationReason::ConvergedOnResidual;
  else if (run.gradientNorm <= o.gradientTolerance)
    reason = TerminationReason::ConvergedOnGradient;
  else if (stepNorm <= o.stepTolerance * (overflowSafeNorm(run.x) + o.stepTolerance))
    reason = TerminationReason::ConvergedOnStep;
  else if (o.costTolerance > 0.0 && previousCost - run.cost <= costThreshold(run) * previousCost)
    reason = TerminationReason::ConvergedOnCost;
  else
    return false;
  run.finish(reason);
  return true;
}

// Freezes the free DOFs that sit at a bound with the step pointing out of the box. True when any did.
bool LeastSquaresSolver::freezeBlocked(const Run& run) {
  const Eigen::VectorXd& lower = run.options.lowerBounds;
  const Eigen::VectorXd& upper = run.options.upperBounds;
  const bool hasLower = lower.size() != 0, hasUpper = upper.size() != 0;
  if (!hasLower && !hasUpper) return false;
  const double* x = run.x.data();
  const double* step = step_.data();
  char* frozen = frozen_.data();
  bool any = false;
  for (Eigen::Index i = 0; i < run.x.size(); ++i) {
    const bool blocked = !frozen[i] && ((hasLower && x[i] <= lower.data()[i] && step[i] < 0.0) ||
                                        (hasUpper && x[i] >= upper.data()[i] && step[i] > 0.0));
    if (!blocked) continue;
    frozen[i] = 1;
    gradient_[i] = 0.0;
    any = true;
  }
  if (any) dualGramValid_ = false;
  return any;
}

// Active-set step for a problem with a projection (LeastSquaresProblem::activeNormals()): when the
// step leaves through active constraints, replaces J and g by J P and P g, P the projector onto
// their tangent plane, so the next computeStep() gives the step within it. The caller restores
// them (swap with savedJacobian_ / savedGradient_). True when it did.
bool LeastSquaresSolver::constrainToTangent(const Run& run) {
  const int capacity = run.problem.maxActiveNormals();
  if (capacity <= 0 || (hasQuadratic_ && hessian_.dense != nullptr)) return false;
  const Eigen::Index n = run.x.size();
  if (activeNormals_.rows() != n || activeNormals_.cols() != capacity) activeNormals_.resize(n, capacity);
  const int count = run.problem.activeNormals(run.x, activeNormals_);
  int kept = 0;  // Gram-Schmidt over the outward normals, in place
  for (int k = 0; k < count; ++k) {
    for (Eigen::Index i = 0; i < n; ++i)
      if (frozen_[static_cast<size_t>(i)]) activeNormals_(i, k) = 0.0;
    if (!(activeNormals_.col(k).dot(step_) > 0.0)) continue;
    if (k != kept) activeNormals_.col(kept) = activeNormals_.col(k);
    for (int j = 0; j < kept; ++j)
      activeNormals_.col(kept) -= activeNormals_.col(j).dot(activeNormals_.col(kept)) * activeNormals_.col(j);
    const double norm = activeNormals_.col(kept).norm();
    if (!(norm > 1e-12)) continue;
    activeNormals_.col(kept) /= norm;
    ++kept;
  }
  if (kept == 0) return false;
  dualGramValid_ = false;  // J becomes J P until the caller restores it
  const auto Q = activeNormals_.leftCols(kept);
  savedJacobian_ = jacobian_;
  savedGradient_ = gradient_;
  if (jacobianNormals_.rows() != jacobian_.rows() || jacobianNormals_.cols() != capacity)
    jacobianNormals_.resize(jacobian_.rows(), capacity);
  if (gradientNormals_.size() != capacity) gradientNormals_.resize(capacity);
  jacobianNormals_.leftCols(kept).noalias() = jacobian_ * Q;
  jacobian_.noalias() -= jacobianNormals_.leftCols(kept) * Q.transpose();
  gradientNormals_.head(kept).noalias() = Q.transpose() * gradient_;
  gradient_.noalias() -= Q * gradientNormals_.head(kept);
  return true;
}

// The norm that SolverOptions::maxStepNorm bounds.
double LeastSquaresSolver::scaledStepNorm(const SolverOptions& options) const {
  if (options.stepNormScale.size() == 0) return step_.norm();
  return step_.cwiseProduct(options.stepNormScale).norm();
}

// Keeps the step within the trust radius SolverOptions::maxStepNorm: the trust-region step with
// scale D = diag(stepNormScale) solves (J^T J + mu I + kappa D^2) dx = -g for the kappa that brings
// |D dx| within the radius (Moré's scaled Levenberg-Marquardt). Raising mu instead would shrink
// the unscaled parameters too, and a free root translation would crawl toward a far target.
// kappa starts near the estimate mu |D dx| / radius and quadruples; each try is a refactorization, not an
// evaluation. False when no step could be computed.
bool LeastSquaresSolver::limitStepNorm(Run& run) {
  const SolverOptions& o = run.options;
  const double radius = o.maxStepNorm;
  const double length = scaledStepNorm(o);
  if (!(radius < std::numeric_limits<double>::infinity()) || length <= radius) return true;
  // Heavily damped, |D dx| falls as 1 / kappa: start where that would bring it to the radius, so
  // a step 1e150 too long needs a few tries, not hundreds.
  double kappa = run.mu * std::max(1.0, length / radius);
  const Eigen::Index n = o.stepNormScale.size();
  const double scale = n == 0 ? 1.0 : o.stepNormScale[0];
  radiusIsUniform_ = n == 0 || (o.stepNormScale.array() == scale).all();
  for (int attempt = 0; attempt < SolverOptions::kMaxStepDampings; ++attempt, kappa *= 4.0) {
    if (n == 0)
      radiusDamping_.setConstant(kappa);
    else
      radiusDamping_ = kappa * o.stepNormScale.cwiseAbs2();
    radiusUniform_ = kappa * scale * scale;
    radiusActive_ = true;
    if (!computeStep(o, run.mu)) return false;
    if (scaledStepNorm(o) <= radius) break;
  }
  return true;
}

// trialX_ = x + dx within the bounds (and the problem's projection and inequalities), and dx the
// step that leaves. One pass over the parameters when only the box applies (the arms' case), with
// the operations of the general path, so the same bits.
void LeastSquaresSolver::placeTrial(Run& run) {
  const Eigen::VectorXd& lower = run.options.lowerBounds;
  const Eigen::VectorXd& upper = run.options.upperBounds;
  const Eigen::Index n = run.x.size();
  if (run.problem.hasProjection() || inequalities_ > 0 || lower.size() == 0 || upper.size() == 0) {
    trialX_ = run.x + step_;
    run.clamp(trialX_);
    // The step met the linearized constraints; a second-order correction puts the trial point back
    // on them, so every iterate is feasible and costs compare like for like.
    if (inequalities_ > 0) restoreFeasibility(run.problem, trialX_, run.options);
    step_ = trialX_ - run.x;
    return;
  }
  if (trialX_.size() != n) trialX_.resize(n);
  const double* x = run.x.data();
  const double* lo = lower.data();
  const double* hi = upper.data();
  double* trial = trialX_.data();
  double* step = step_.data();
  for (Eigen::Index i = 0; i < n; ++i) {
    // cwiseMax then cwiseMin, as clamp() applies them (Eigen's max(a, b) is a < b ? b : a).
    double value = x[i] + step[i];
    value = value < lo[i] ? lo[i] : value;
    value = hi[i] < value ? hi[i] : value;
    trial[i] = value;
    step[i] = value - x[i];
  }
}

// One Levenberg-Marquardt trial step. True when the solve ended.
bool LeastSquaresSolver::iterateDamped(Run& run) {
  if (!computeStep(run.options, run.mu)) return run.reject();
  // A free DOF at a bound whose step pushes outward would be clamped to no motion and bend the
  // step: hold it like the others pinned there and solve again (an active-set step).
  if (freezeBlocked(run) && !computeStep(run.options, run.mu)) return run.reject();
  if (!limitStepNorm(run)) return run.reject();
  if (run.problem.hasProjection() && constrainToTangent(run)) {
    const bool found = computeStep(run.options, run.mu);
    jacobian_.swap(savedJacobian_);
    gradient_.swap(savedGradient_);
    dualGramValid_ = false;  // formed from J P
    if (!found) return run.reject();
  }
  if (inequalities_ > 0 && !constrainStep(run.problem, run.x, run.options, run.mu, run.diagonalScale))
    return run.reject();
  if (run.testConvergence &&
      step_.norm() <= run.options.stepTolerance * (overflowSafeNorm(run.x) + run.options.stepTolerance)) {
    run.record(0.0, run.mu, false);
    run.finish(TerminationReason::ConvergedOnStep);
    return true;
  }
  placeTrial(run);
  const bool ok = evaluateTrial(run);
  // Predicted decrease of the model |r + J dx|^2 + q(x + dx).
  detail::multiplyByColumns(jacobian_, step_, jStep_);
  double predicted = -(2.0 * r_.dot(jStep_) + jStep_.squaredNorm());
  if (hasQuadratic_) predicted -= 2.0 * step_.dot(quadraticGradient_) + quadraticForm(step_);
  const double rho = predicted > 0.0 ? (run.cost - run.trialCost) / predicted : -1.0;
  if (!(ok && run.trialCost < run.cost && rho > 0.0)) return run.reject();
  const double previousCost = run.cost;
  acceptTrial(run);
  const double t = 2.0 * rho - 1.0;
  run.mu *= std::max(1.0 / 3.0, 1.0 - t * t * t);
  run.nu = 2.0;
  const double stepNorm = step_.norm();
  run.record(stepNorm, run.mu, true);
  return converged(run, stepNorm, previousCost);
}

// One steepest-descent or Gauss-Newton step x <- x + lambda dx, halving lambda while F would grow.
// True when the solve ended.
bool LeastSquaresSolver::iterateLineSearch(Run& run) {
  const SolverOptions& o = run.options;
  // Gauss-Newton takes the exact step when the normal matrix is positive definite, and the
  // guarded minimum-norm step only when it is singular.
  const bool stepFound = o.method == Method::GaussNewton
                             ? computeStep(o, 0.0) || computeStep(o, kGaussNewtonGuard * run.diagonalScale)
                             : computeStep(o, 0.0);
  if (!stepFound) {
    // A zero gradient leaves nothing to do: the point is stationary. Otherwise the model has no
    // usable step (zero curvature along the gradient, or a normal matrix that stays singular):
    // no decrease can be found, unless the numbers themselves overflowed.
    run.finish(run.gradientNorm == 0.0 ? TerminationReason::ConvergedOnGradient
               : gradient_.allFinite() ? TerminationReason::Stalled
                                       : TerminationReason::NumericalFailure);
    return true;
  }
  if (inequalities_ > 0 && !constrainStep(run.problem, run.x, o, 0.0, run.diagonalScale)) {
    run.finish(TerminationReason::Stalled);
    return true;
  }
  double scale = o.stepSize;
  bool ok = false;
  for (int halving = 0;; ++halving) {
    trialX_ = run.x + scale * step_;
    run.clamp(trialX_);
    if (inequalities_ > 0) restoreFeasibility(run.problem, trialX_, run.options);
    ok = evaluateTrial(run);
    if (!o.lineSearch || (ok && run.trialCost <= run.cost)) break;
    if (halving >= o.maxLineSearchHalvings) {
      run.record(0.0, scale, false);
      run.finish(TerminationReason::Stalled);
      return true;
    }
    scale *= 0.5;
  }
  if (!ok) {
    run.finish(TerminationReason::NumericalFailure);
    return true;
  }
  const double stepNorm = (trialX_ - run.x).norm();
  const double previousCost = run.cost;
  acceptTrial(run);
  run.record(stepNorm, scale, true);
  return converged(run, stepNorm, previousCost);
}

void LeastSquaresSolver::solve(LeastSquaresProblem& problem, Eigen::VectorXd& x, const SolverOptions& options,
                               SolverSummary& summary) {
  detail::checkProblemSize(problem.residualCount(), problem.parameterCount(), "problem.residualCount",
                           "problem.parameterCount");
  if (x.size() != problem.parameterCount())
    throw Error("x", "expected " + std::to_string(problem.parameterCount()) + " values, got " +
                         std::to_string(x.size()));
  detail::requireFinite(x, "x");
  validateOptions(options, problem.parameterCount(), problem.hasAnalyticJacobian());
  solveValidated(problem, x, options, summary);
}

void LeastSquaresSolver::solveValidated(LeastSquaresProblem& problem, Eigen::VectorXd& x,
                                        const SolverOptions& options, SolverSummary& summary) {
  const int m = problem.residualCount(), n = problem.parameterCount();
  detail::checkProblemSize(m, n, "problem.residualCount", "problem.parameterCount");
  if (x.size() != n)
    throw Error("x", "expected " + std::to_string(n) + " values, got " + std::to_string(x.size()));
  detail::requireFinite(x, "x");
  resize(m, n);
  inequalities_ = problem.inequalityCount();
  if (inequalities_ == 0) return runIterations(problem, x, options, summary);
  // Hard inequalities: start from the projection of x onto them, iterate with constrained steps,
  // and project the result again (the iterates may leave them by the steps' curvature).
  ineqValid_ = false;
  restoreFeasibility(problem, x, options);
  runIterations(problem, x, options, summary);
  if (summary.reason == TerminationReason::StartOutsideDomain || !restoreFeasibility(problem, x, options))
    return;
  // The projection moved x: its cost is the one reported.
  if (evaluate(problem, x, r_, nullptr, options, summary) != Evaluation::Ok) return;
  summary.finalCost = r_.squaredNorm() + (hasQuadratic_ ? problem.quadraticCost(x, nullptr) : 0.0);
}

void LeastSquaresSolver::runIterations(LeastSquaresProblem& problem, Eigen::VectorXd& x,
                                       const SolverOptions& options, SolverSummary& summary) {
  const int m = problem.residualCount(), n = problem.parameterCount();
  // The clock is read only for a finite budget (in WASM it is a call out to JavaScript).
  const bool timed = options.maxSeconds <= SolverOptions::kMaxSecondsHonored;
  const auto start = timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point();
  summary.reason = TerminationReason::StartOutsideDomain;
  summary.iterations = summary.residualEvaluations = summary.jacobianEvaluations = 0;
  summary.initialCost = summary.finalCost = summary.gradientNorm = 0.0;
  summary.history.clear();
  resize(m, n);
  hasQuadratic_ = problem.hasQuadraticTerm();
  hessian_ = hasQuadratic_ ? problem.quadraticHessian() : LeastSquaresProblem::QuadraticHessian{};

  Run run{problem, x, options, summary};
  trialX_ = x;
  run.clamp(trialX_);
  const Evaluation initial = evaluate(problem, trialX_, r_, &jacobian_, options, summary);
  if (initial == Evaluation::Rejected) return;  // StartOutsideDomain, x untouched
  double cost = initial == Evaluation::Ok ? r_.squaredNorm() : 0.0;
  if (initial == Evaluation::Ok && hasQuadratic_) cost += problem.quadraticCost(trialX_, &quadraticGradient_);
  if (initial == Evaluation::NotFinite || !std::isfinite(cost)) {
    summary.reason = TerminationReason::NumericalFailure;
    return;
  }
  x = trialX_;
  run.cost = summary.initialCost = summary.finalCost = cost;
  run.testConvergence = options.stopRule != StopRule::Iterations;
  const int iterationLimit =
      options.stopRule == StopRule::Change ? SolverOptions::kChangeRuleIterationCap : options.maxIterations;
  run.gradientNorm = projectedGradient(x, options);
  run.diagonalScale = std::max(1.0, jacobian_.colwise().squaredNorm().maxCoeff());
  run.mu = options.initialDampingScale * run.diagonalScale;

  if (run.testConvergence &&
      (std::sqrt(cost) <= options.residualTolerance || (!hasQuadratic_ && problem.residualsAcceptable(r_))))
    return run.finish(TerminationReason::ConvergedOnResidual);
  if (run.testConvergence && run.gradientNorm <= options.gradientTolerance)
    return run.finish(TerminationReason::ConvergedOnGradient);

  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(timed ? options.maxSeconds : 0.0));
  while (summary.iterations < iterationLimit) {
    if (timed && summary.iterations > 0 && std::chrono::steady_clock::now() >= deadline)
      return run.finish(TerminationReason::TimeLimit);
    ++summary.iterations;
    run.gradientBefore = run.gradientNorm;
    // A trust-radius diagonal (limitStepNorm()) lives for one iteration: never into the next one,
    // another method's, or another solve's; so does the shared J J^T.
    radiusActive_ = false;
    dualGramValid_ = false;
    const bool done =
        options.method == Method::LevenbergMarquardt ? iterateDamped(run) : iterateLineSearch(run);
    if (done) return;
  }
  run.finish(TerminationReason::IterationLimit);
}

}  // namespace articulate
