#include "articulate/least_squares.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "articulate/error.h"
#include "articulate/finite_difference.h"
#include "small_cholesky.h"
#include "validation.h"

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
    case TerminationReason::IterationLimit:
      return "iteration-limit";
    case TerminationReason::TimeLimit:
      return "time-limit";
    case TerminationReason::Stalled:
      return "stalled";
    case TerminationReason::NumericalFailure:
      return "numerical-failure";
    case TerminationReason::InvalidInput:
      return "invalid-input";
  }
  return "unknown";
}

bool isConverged(TerminationReason reason) {
  return reason == TerminationReason::ConvergedOnResidual ||
         reason == TerminationReason::ConvergedOnGradient || reason == TerminationReason::ConvergedOnStep;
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

void validateOptions(const SolverOptions& o, int n, bool hasAnalyticJacobian) {
  auto nonNegative = [](double value, const char* field) { detail::requireNonNegative(value, field); };
  detail::checkIterationLimit(o.maxIterations, o.recordHistory, n);
  detail::checkTimeBudget(o.maxSeconds);
  detail::requirePositive(o.stepSize, "options.stepSize");
  if (o.stepSize > 10.0)
    throw Error("options.stepSize", "must be at most 10 (got " + detail::formatNumber(o.stepSize) + ")");
  if (o.maxLineSearchHalvings < 0 || o.maxLineSearchHalvings > 1000)
    throw Error("options.maxLineSearchHalvings", "must be within [0, 1000]");
  nonNegative(o.stepTolerance, "options.stepTolerance");
  nonNegative(o.residualTolerance, "options.residualTolerance");
  nonNegative(o.gradientTolerance, "options.gradientTolerance");
  detail::requirePositive(o.initialDampingScale, "options.initialDampingScale");
  detail::requireFinite(o.maxDamping, "options.maxDamping");
  if (o.maxDamping < 1.0) throw Error("options.maxDamping", "must be at least 1");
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
    step_.resize(n);
    trialX_.resize(n);
    scratchX_.resize(n);
    jacobian_.resize(m, n);
    trialJacobian_.resize(m, n);
    freeJacobian_.resize(m, n);
    const int k = std::min(m, n);
    normal_.resize(k, k);
    frozen_.assign(static_cast<size_t>(n), 0);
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
  return jacobian->allFinite() ? Evaluation::Ok : Evaluation::NotFinite;
}

double LeastSquaresSolver::projectedGradient(const Eigen::VectorXd& x, const SolverOptions& options) {
  // gradient_ = J^T r is half the gradient of F; a component pinned at a bound and pushing outward
  // cannot move, so it is frozen for this iteration.
  gradient_.noalias() = jacobian_.transpose() * r_;
  const bool hasLower = options.lowerBounds.size() != 0, hasUpper = options.upperBounds.size() != 0;
  double norm = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const bool atLower = hasLower && x[i] <= options.lowerBounds[i] && gradient_[i] > 0.0;
    const bool atUpper = hasUpper && x[i] >= options.upperBounds[i] && gradient_[i] < 0.0;
    const bool locked = hasLower && hasUpper && options.lowerBounds[i] == options.upperBounds[i];
    frozen_[static_cast<size_t>(i)] = atLower || atUpper || locked;
    if (frozen_[static_cast<size_t>(i)]) gradient_[i] = 0.0;
    norm = std::max(norm, std::abs(gradient_[i]));
  }
  return norm;
}

bool LeastSquaresSolver::computeStep(const SolverOptions& options, double mu) {
  const Eigen::Index m = jacobian_.rows(), n = jacobian_.cols();
  if (options.method == Method::SteepestDescent) {
    freeJacobian_ = jacobian_;
    for (Eigen::Index i = 0; i < n; ++i)
      if (frozen_[static_cast<size_t>(i)]) freeJacobian_.col(i).setZero();
  }
  switch (options.method) {
    case Method::SteepestDescent: {
      // Cauchy step -(|g|^2 / |J g|^2) g, computed along u = g / |g|_inf: the ratio is the same,
      // and |J u|^2 neither underflows for a tiny gradient nor overflows for a huge one.
      const double gradientScale = gradient_.cwiseAbs().maxCoeff();
      if (!(gradientScale > 0.0)) return false;
      step_ = gradient_ / gradientScale;
      jStep_.noalias() = freeJacobian_ * step_;
      const double curvature = jStep_.squaredNorm();
      if (!(curvature > 0.0)) return false;
      step_ *= -(step_.squaredNorm() / curvature) * gradientScale;
      return step_.allFinite();
    }
    case Method::GaussNewton:
    case Method::LevenbergMarquardt: {
      // (J^T J + mu I) dx = -J^T r, or its dual J^T (J J^T + mu I)^-1 (-r) when m < n: the smaller
      // system gives the same step. Frozen columns are skipped instead of copied out.
      const double* J = jacobian_.data();
      double* A = normal_.data();
      const char* frozen = frozen_.data();
      if (m < n) {
        const int k = static_cast<int>(m);
        // J J^T as a sum of rank-one updates over the free columns: contiguous inner loops.
        normal_.setZero();
        for (Eigen::Index j = 0; j < n; ++j) {
          if (frozen[j]) continue;
          const double* column = J + j * m;
          for (int b = 0; b < k; ++b) {
            const double cb = column[b];
            double* target = A + b * k;
            for (int a = b; a < k; ++a) target[a] += column[a] * cb;
          }
        }
        for (int a = 0; a < k; ++a) A[a + a * k] += mu;
        for (int a = 0; a < k; ++a) dual_[a] = -r_[a];
        if (!detail::solveSymmetricPositiveDefinite(A, k, dual_.data())) return false;
        for (Eigen::Index j = 0; j < n; ++j) {
          double sum = 0.0;
          if (!frozen[j])
            for (int a = 0; a < k; ++a) sum += J[a + j * m] * dual_[a];
          step_[j] = sum;
        }
      } else {
        const int k = static_cast<int>(n);
        // J^T J through Eigen's blocked, vectorized symmetric rank update: tall Jacobians (targets
        // plus minimal-change and prior rows) make this the dominant cost of large-skeleton steps.
        bool anyFrozen = false;
        for (Eigen::Index j = 0; j < n; ++j) anyFrozen = anyFrozen || frozen[j];
        if (anyFrozen) {
          freeJacobian_ = jacobian_;
          for (Eigen::Index j = 0; j < n; ++j)
            if (frozen[j]) freeJacobian_.col(j).setZero();
        }
        normal_.setZero();
        normal_.selfadjointView<Eigen::Lower>().rankUpdate(
            (anyFrozen ? freeJacobian_ : jacobian_).transpose());
        for (int i = 0; i < k; ++i) {
          A[i + i * k] += frozen[i] ? 1.0 : mu;
          step_[i] = frozen[i] ? 0.0 : -gradient_[i];
        }
        if (!detail::solveSymmetricPositiveDefinite(A, k, step_.data())) return false;
      }
      return step_.allFinite();
    }
  }
  return false;
}

void LeastSquaresSolver::solve(LeastSquaresProblem& problem, Eigen::VectorXd& x, const SolverOptions& options,
                               SolverSummary& summary) {
  const int m = problem.residualCount(), n = problem.parameterCount();
  detail::checkProblemSize(m, n, "problem.residualCount", "problem.parameterCount");
  if (x.size() != n)
    throw Error("x", "expected " + std::to_string(n) + " values, got " + std::to_string(x.size()));
  detail::requireFinite(x, "x");
  validateOptions(options, n, problem.hasAnalyticJacobian());

  // The clock is read only for a finite budget (in WASM it is a call out to JavaScript).
  const bool timed = options.maxSeconds <= SolverOptions::kMaxSecondsHonored;
  const auto start = timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point();
  summary.reason = TerminationReason::InvalidInput;
  summary.iterations = summary.residualEvaluations = summary.jacobianEvaluations = 0;
  summary.initialCost = summary.finalCost = summary.gradientNorm = 0.0;
  summary.history.clear();
  resize(m, n);

  const bool hasLower = options.lowerBounds.size() != 0, hasUpper = options.upperBounds.size() != 0;
  auto clamp = [&](Eigen::VectorXd& v) {
    if (hasLower) v = v.cwiseMax(options.lowerBounds);
    if (hasUpper) v = v.cwiseMin(options.upperBounds);
  };
  trialX_ = x;
  clamp(trialX_);
  const Evaluation initial = evaluate(problem, trialX_, r_, &jacobian_, options, summary);
  if (initial == Evaluation::Rejected) return;  // InvalidInput, x untouched
  if (initial == Evaluation::NotFinite) {
    summary.reason = TerminationReason::NumericalFailure;
    return;
  }
  x = trialX_;
  double cost = r_.squaredNorm();
  summary.initialCost = summary.finalCost = cost;

  const bool testConvergence = options.stopRule != StopRule::Iterations;
  const int iterationLimit =
      options.stopRule == StopRule::Change ? SolverOptions::kChangeRuleIterationCap : options.maxIterations;
  double gradientNorm = projectedGradient(x, options);
  const double diagonalScale = std::max(1.0, jacobian_.colwise().squaredNorm().maxCoeff());
  double mu = options.initialDampingScale * diagonalScale;
  double nu = 2.0;

  auto finish = [&](TerminationReason reason) {
    summary.reason = reason;
    summary.finalCost = cost;
    summary.gradientNorm = gradientNorm;
  };
  auto record = [&](double stepNorm, double damping, bool accepted, double gradientBefore) {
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
  };

  if (testConvergence && (std::sqrt(cost) <= options.residualTolerance || problem.residualsAcceptable(r_)))
    return finish(TerminationReason::ConvergedOnResidual);
  if (testConvergence && gradientNorm <= options.gradientTolerance)
    return finish(TerminationReason::ConvergedOnGradient);

  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(timed ? options.maxSeconds : 0.0));
  while (summary.iterations < iterationLimit) {
    if (timed && summary.iterations > 0 && std::chrono::steady_clock::now() >= deadline)
      return finish(TerminationReason::TimeLimit);
    ++summary.iterations;
    const double gradientBefore = gradientNorm;
    // Gauss-Newton takes the exact step when the normal matrix is positive definite, and the
    // guarded minimum-norm step only when it is singular.
    const bool stepFound =
        options.method == Method::GaussNewton
            ? computeStep(options, 0.0) || computeStep(options, kGaussNewtonGuard * diagonalScale)
            : computeStep(options, mu);
    if (!stepFound) {
      if (options.method == Method::LevenbergMarquardt) {
        mu *= nu;
        nu *= 2.0;
        record(0.0, mu, false, gradientBefore);
        if (mu > options.maxDamping * diagonalScale) return finish(TerminationReason::Stalled);
        continue;
      }
      // A zero gradient leaves nothing to do: the point is stationary. Otherwise the model has no
      // usable step (zero curvature along the gradient, or a normal matrix that stays singular):
      // no decrease can be found, unless the numbers themselves overflowed.
      if (gradientNorm == 0.0) return finish(TerminationReason::ConvergedOnGradient);
      return finish(gradient_.allFinite() ? TerminationReason::Stalled : TerminationReason::NumericalFailure);
    }

    if (options.method == Method::LevenbergMarquardt) {
      if (testConvergence &&
          step_.norm() <= options.stepTolerance * (overflowSafeNorm(x) + options.stepTolerance)) {
        record(0.0, mu, false, gradientBefore);
        return finish(TerminationReason::ConvergedOnStep);
      }
      trialX_ = x + step_;
      clamp(trialX_);
      step_ = trialX_ - x;
      const bool ok =
          evaluate(problem, trialX_, trialR_, &trialJacobian_, options, summary) == Evaluation::Ok;
      const double trialCost = ok ? trialR_.squaredNorm() : std::numeric_limits<double>::infinity();
      // Predicted decrease of the linear model |r + J dx|^2.
      jStep_.noalias() = jacobian_ * step_;
      const double predicted = -(2.0 * r_.dot(jStep_) + jStep_.squaredNorm());
      const double rho = predicted > 0.0 ? (cost - trialCost) / predicted : -1.0;
      if (ok && trialCost < cost && rho > 0.0) {
        x.swap(trialX_);
        r_.swap(trialR_);
        jacobian_.swap(trialJacobian_);
        cost = trialCost;
        const double t = 2.0 * rho - 1.0;
        mu *= std::max(1.0 / 3.0, 1.0 - t * t * t);
        nu = 2.0;
        gradientNorm = projectedGradient(x, options);
        const double stepNorm = step_.norm();
        record(stepNorm, mu, true, gradientBefore);
        if (testConvergence &&
            (std::sqrt(cost) <= options.residualTolerance || problem.residualsAcceptable(r_)))
          return finish(TerminationReason::ConvergedOnResidual);
        if (testConvergence && gradientNorm <= options.gradientTolerance)
          return finish(TerminationReason::ConvergedOnGradient);
        if (testConvergence &&
            stepNorm <= options.stepTolerance * (overflowSafeNorm(x) + options.stepTolerance))
          return finish(TerminationReason::ConvergedOnStep);
      } else {
        mu *= nu;
        nu *= 2.0;
        record(0.0, mu, false, gradientBefore);
        if (mu > options.maxDamping * diagonalScale) return finish(TerminationReason::Stalled);
      }
      continue;
    }

    // Steepest descent and Gauss-Newton: x <- x + lambda dx, halving lambda while F would grow.
    double scale = options.stepSize;
    bool ok = false;
    double trialCost = 0.0;
    for (int halving = 0;; ++halving) {
      trialX_ = x + scale * step_;
      clamp(trialX_);
      ok = evaluate(problem, trialX_, trialR_, &trialJacobian_, options, summary) == Evaluation::Ok;
      trialCost = ok ? trialR_.squaredNorm() : std::numeric_limits<double>::infinity();
      if (!options.lineSearch || (ok && trialCost <= cost)) break;
      if (halving >= options.maxLineSearchHalvings) {
        record(0.0, scale, false, gradientBefore);
        return finish(TerminationReason::Stalled);
      }
      scale *= 0.5;
    }
    if (!ok) return finish(TerminationReason::NumericalFailure);
    const double stepNorm = (trialX_ - x).norm();
    x.swap(trialX_);
    r_.swap(trialR_);
    jacobian_.swap(trialJacobian_);
    cost = trialCost;
    gradientNorm = projectedGradient(x, options);
    record(stepNorm, scale, true, gradientBefore);
    if (testConvergence && (std::sqrt(cost) <= options.residualTolerance || problem.residualsAcceptable(r_)))
      return finish(TerminationReason::ConvergedOnResidual);
    if (testConvergence && gradientNorm <= options.gradientTolerance)
      return finish(TerminationReason::ConvergedOnGradient);
    if (testConvergence && stepNorm <= options.stepTolerance * (overflowSafeNorm(x) + options.stepTolerance))
      return finish(TerminationReason::ConvergedOnStep);
  }
  finish(TerminationReason::IterationLimit);
}

}  // namespace articulate
