#include "articulate/ik.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include "articulate/error.h"
#include "articulate/limits.h"
#include "ik_problem.h"
#include "validation.h"

namespace articulate {

IkTarget IkTarget::atPosition(int effector, const Eigen::Vector3d& position, double weight) {
  IkTarget target;
  target.effector = effector;
  target.position = position;
  target.weight = weight;
  return target;
}

IkTarget IkTarget::atPose(int effector, const Eigen::Vector3d& position,
                          const Eigen::Quaterniond& orientation, double weight, double orientationWeight) {
  IkTarget target = atPosition(effector, position, weight);
  target.constrainOrientation = true;
  target.orientation = orientation;
  target.orientationWeight = orientationWeight;
  return target;
}

namespace {

using detail::requireNonNegative;

void validate(const Skeleton& skeleton, const std::vector<IkTarget>& targets, const Eigen::VectorXd& initial,
              const IkOptions& options) {
  detail::checkCount(targets.size(), limits::kMaxTargets, "targets", "targets", "kMaxTargets");
  for (size_t i = 0; i < targets.size(); ++i) {
    const IkTarget& target = targets[i];
    auto field = [i](const char* member) { return detail::indexed("targets", i) + member; };
    if (target.effector < 0 || target.effector >= skeleton.effectorCount())
      throw Error(field(".effector"), "index " + std::to_string(target.effector) + " is out of range (" +
                                          std::to_string(skeleton.effectorCount()) + " effectors)");
    if (target.constrainPosition && !target.position.allFinite())
      detail::requireFinite(target.position, field(".position"));
    if (!std::isfinite(target.weight) || target.weight < 0.0)
      requireNonNegative(target.weight, field(".weight"));
    if (!std::isfinite(target.orientationWeight) || target.orientationWeight < 0.0)
      requireNonNegative(target.orientationWeight, field(".orientationWeight"));
    if (target.constrainOrientation) {
      if (!target.orientation.coeffs().allFinite())
        detail::requireFinite(target.orientation.coeffs(), field(".orientation"));
      if (std::abs(target.orientation.norm() - 1.0) > 1e-6)
        throw Error(field(".orientation"), "must be a unit quaternion (norm " +
                                               detail::formatNumber(target.orientation.norm()) + ")");
    }
  }
  if (initial.size() != 0) skeleton.checkDofs(initial, "initial");
  const int n = skeleton.dofCount();
  detail::checkIterationLimit(options.maxIterations, options.recordHistory, n);
  detail::requirePositive(options.stepSize, "options.stepSize");
  if (options.stepSize > 10.0) throw Error("options.stepSize", "must be at most 10");
  detail::requirePositive(options.tolerance, "options.tolerance");
  requireNonNegative(options.stepTolerance, "options.stepTolerance");
  requireNonNegative(options.regularization, "options.regularization");
  if (options.reference.size() != 0) skeleton.checkDofs(options.reference, "options.reference");
  requireNonNegative(options.naturalness.limitWeight, "options.naturalness.limitWeight");
  detail::requirePositive(options.naturalness.limitMargin, "options.naturalness.limitMargin");
  requireNonNegative(options.naturalness.priorWeight, "options.naturalness.priorWeight");
  if (options.naturalness.prior != nullptr) {
    const PosePrior& prior = *options.naturalness.prior;
    if (prior.mean.size() != n || prior.whitening.rows() != n || prior.whitening.cols() != n)
      throw Error("options.naturalness.prior", "covers " + std::to_string(prior.mean.size()) +
                                                   " DOFs but the skeleton has " + std::to_string(n));
    detail::requireFinite(prior.mean, "options.naturalness.prior.mean");
    detail::requireFinite(prior.whitening, "options.naturalness.prior.whitening");
  }
  detail::checkTimeBudget(options.maxSeconds);
  if (options.restarts < 0 || options.restarts > limits::kMaxRestarts)
    throw Error("options.restarts", "must be within [0, " + std::to_string(limits::kMaxRestarts) + "] (got " +
                                        std::to_string(options.restarts) +
                                        "; articulate::limits::kMaxRestarts)");
}

// Uniform [0, 1) from 53 random bits: identical on every standard library, unlike
// std::uniform_real_distribution.
double unitUniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

struct IkSolver::Impl {
  explicit Impl(Skeleton s) : skeleton(std::move(s)), problem(skeleton) {}
  Skeleton skeleton;
  detail::IkProblem problem;
  LeastSquaresSolver solver;
  SolverOptions solverOptions;
  SolverSummary attemptSummary;
  Eigen::VectorXd attempt, start;
  std::mt19937_64 rng;
};

IkSolver::IkSolver(Skeleton skeleton) : impl_(std::make_unique<Impl>(std::move(skeleton))) {}
IkSolver::~IkSolver() = default;
IkSolver::IkSolver(IkSolver&&) noexcept = default;
IkSolver& IkSolver::operator=(IkSolver&&) noexcept = default;

const Skeleton& IkSolver::skeleton() const { return impl_->skeleton; }

IkResult IkSolver::solve(const std::vector<IkTarget>& targets, const Eigen::VectorXd& initial,
                         const IkOptions& options) {
  IkResult result;
  solve(targets, initial, options, result);
  return result;
}

void IkSolver::solve(const std::vector<IkTarget>& targets, const Eigen::VectorXd& initial,
                     const IkOptions& options, IkResult& result) {
  Impl& s = *impl_;
  const Skeleton& skeleton = s.skeleton;
  validate(skeleton, targets, initial, options);
  const int n = skeleton.dofCount();

  s.problem.configure(targets, options);
  SolverOptions& so = s.solverOptions;
  so.method = options.method;
  so.stopRule = options.stopRule;
  so.jacobian = options.jacobian;
  so.maxIterations = options.maxIterations;
  so.stepSize = options.stepSize;
  so.lineSearch = options.lineSearch;
  so.stepTolerance = options.stepTolerance;
  so.residualTolerance = 0.0;  // the per-target test in IkProblem::residualsAcceptable decides
  so.gradientTolerance = 1e-14;
  so.recordHistory = options.recordHistory;
  if (options.hardLimits) {
    so.lowerBounds = skeleton.lowerLimits();
    so.upperBounds = skeleton.upperLimits();
  } else {
    // Equal limits lock a DOF (joint.h): without hard limits the others are free, locks still hold.
    const auto locked = skeleton.lowerLimits().array() == skeleton.upperLimits().array();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (locked.any()) {
      so.lowerBounds = locked.select(skeleton.lowerLimits().array(), -kInf).matrix();
      so.upperBounds = locked.select(skeleton.upperLimits().array(), kInf).matrix();
    } else {
      so.lowerBounds.resize(0);
      so.upperBounds.resize(0);
    }
  }

  s.start = initial.size() == n ? initial : skeleton.restPose();
  if (options.hardLimits) s.start = s.start.cwiseMax(skeleton.lowerLimits()).cwiseMin(skeleton.upperLimits());
  result.constraintCount = s.problem.constraintCount();
  result.freeDofCount =
      static_cast<int>((skeleton.lowerLimits().array() < skeleton.upperLimits().array()).count());
  result.redundant = result.freeDofCount > result.constraintCount;
  result.attempts = 0;
  result.totalIterations = 0;

  if (s.problem.residualCount() == 0) {
    // Only zero-weight targets and no extra terms: there is nothing to minimize.
    result.dofs = s.start;
    result.summary = SolverSummary{};
    result.summary.reason = TerminationReason::ConvergedOnResidual;
    s.problem.report(result.dofs, result.targets);
    result.reached = true;
    for (const TargetReport& report : result.targets) result.reached = result.reached && report.reached;
    return;
  }

  // One budget for the whole call: each attempt gets what is left, and restarts stop once it is
  // spent. The clock is read only for a finite budget.
  const bool timed = options.maxSeconds <= SolverOptions::kMaxSecondsHonored;
  const auto start = timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point();
  so.maxSeconds = options.maxSeconds;
  double bestCost = std::numeric_limits<double>::infinity();
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    if (timed) {
      const double left = options.maxSeconds -
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (attempt > 0 && left <= 0.0) break;
      so.maxSeconds = std::max(left, 1e-12);
    }
    if (attempt == 0) {
      s.attempt = s.start;
    } else {
      if (attempt == 1) s.rng.seed(options.seed);  // seeding costs ~3000 instructions: only when restarting
      for (int i = 0; i < n; ++i) {
        const double lo = skeleton.lowerLimits()[i], hi = skeleton.upperLimits()[i];
        const double u = unitUniform(s.rng);
        // hi - lo overflows for huge finite limits (+-1e308): sample those like unbounded DOFs.
        if (std::isfinite(hi - lo))
          s.attempt[i] = lo + u * (hi - lo);
        else
          s.attempt[i] = s.start[i] + (2.0 * u - 1.0) * 3.14159265358979323846;
      }
      if (options.hardLimits)
        s.attempt = s.attempt.cwiseMax(skeleton.lowerLimits()).cwiseMin(skeleton.upperLimits());
    }
    s.solver.solve(s.problem, s.attempt, so, s.attemptSummary);
    ++result.attempts;
    result.totalIterations += s.attemptSummary.iterations;
    const bool valid = s.attemptSummary.reason != TerminationReason::InvalidInput &&
                       s.attemptSummary.reason != TerminationReason::NumericalFailure;
    if (attempt == 0 || (valid && s.attemptSummary.finalCost < bestCost)) {
      bestCost = valid ? s.attemptSummary.finalCost : bestCost;
      result.dofs = s.attempt;
      std::swap(result.summary, s.attemptSummary);
    }
    s.problem.report(result.dofs, result.targets);
    result.reached = true;
    for (const TargetReport& report : result.targets) result.reached = result.reached && report.reached;
    if (result.reached) break;
  }
}

JacobianCheck IkSolver::checkJacobian(const std::vector<IkTarget>& targets, const Eigen::VectorXd& dofs,
                                      const IkOptions& options, double tolerance) {
  Impl& s = *impl_;
  validate(s.skeleton, targets, dofs, options);
  s.skeleton.checkDofs(dofs);
  s.problem.configure(targets, options);
  if (s.problem.residualCount() == 0) throw Error("targets", "there is no residual to check");
  return articulate::checkJacobian(s.problem, dofs, tolerance);
}

}  // namespace articulate
