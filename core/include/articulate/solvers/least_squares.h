#pragma once
/// \file
/// Generic nonlinear least squares, the lecture's "optimization as a tool": minimize
/// F(x) = sum_i r_i(x)^2 by steepest descent, Gauss-Newton or Levenberg-Marquardt, with optional box
/// constraints. Modeled on levmar and Ceres' tiny_solver: options with documented defaults, a summary
/// that is always returned, and no heap allocation per solve once the solver has seen the problem size.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "articulate/limits.h"

namespace articulate {

/// Which update rule an iteration uses.
enum class Method {
  /// x <- x - lambda * alpha * g, where g = J^T r and alpha = |g|^2 / (|J g|^2 + g^T H g) is the step that
  /// minimizes the linearized model along -g (the Cauchy step), so lambda = 1 is a sensible default.
  SteepestDescent,
  /// The lecture's x <- x + lambda * dx with J dx = -r solved in the least-squares sense by a Cholesky
  /// factorization of the normal equations (the smaller of J^T J and J J^T); when that matrix is
  /// singular, a 1e-12 relative Tikhonov term is added so the step is the minimum-norm one.
  GaussNewton,
  /// (J^T J + mu I) dx = -J^T r with adaptive damping mu (Nielsen's update, as in levmar); steps that
  /// do not reduce F are rejected and mu grows. The robust default.
  LevenbergMarquardt,
};

/// The lecture's three stopping options.
enum class StopRule {
  /// Option 1: stop when the change (or residual or gradient) falls below its tolerance. A safety
  /// cap of SolverOptions::kChangeRuleIterationCap iterations still guarantees termination.
  Change,
  /// Option 2: run exactly maxIterations iterations (unless the solve fails or stalls).
  Iterations,
  /// Option 3: whichever of 1 and 2 comes first.
  Either,
};

/// How the Jacobian is obtained.
enum class JacobianMode {
  /// Analytic when the problem provides one, central differences otherwise.
  Automatic,
  /// The problem's analytic Jacobian; an error if it has none.
  Analytic,
  /// Forward differences: n extra residual evaluations, error O(h) with h = sqrt(eps) max(1, |x_j|).
  ForwardDifference,
  /// Central differences: 2n extra evaluations, error O(h^2) with h = cbrt(eps) max(1, |x_j|).
  CentralDifference,
};

/// Why a solve stopped. Tests are applied after every iteration in the order listed.
enum class TerminationReason {
  /// |r|_2 <= residualTolerance, or LeastSquaresProblem::residualsAcceptable() (for IK: every target
  /// within tolerance). Not tested under StopRule::Iterations.
  ConvergedOnResidual,
  /// |P g|_inf <= gradientTolerance, where g = J^T r + H (x - c) (half the gradient of F) and P zeroes
  /// components pinned at a bound with
  /// g pointing outward: a (constrained) stationary point, such as the closest reach to an
  /// unreachable target. Not tested under StopRule::Iterations.
  ConvergedOnGradient,
  /// |dx|_2 <= stepTolerance * (|x|_2 + stepTolerance): the change fell below the threshold (the
  /// lecture's option 1). |x|_2 is computed without overflow, so a diverging x never passes it by
  /// overflowing to infinity. Not tested under StopRule::Iterations.
  ConvergedOnStep,
  /// An accepted step lowered F by at most costTolerance * F (relative), or by at most
  /// heldCostTolerance * F when that is larger and a parameter is then held at a bound: the
  /// objective stopped improving, as at the minimum of a problem whose residual cannot reach zero
  /// (soft terms, or a target out of reach) or at a local minimum. Off when costTolerance is 0.
  /// Not tested under StopRule::Iterations.
  ConvergedOnCost,
  /// The iteration count reached maxIterations (StopRule Iterations or Either) or
  /// kChangeRuleIterationCap (StopRule Change).
  IterationLimit,
  /// SolverOptions::maxSeconds of wall-clock time had passed when an iteration ended (tested
  /// before each iteration after the first, under every stop rule). x holds the best point so far.
  TimeLimit,
  /// No further decrease is possible: Levenberg-Marquardt damping exceeded maxDamping, a line
  /// search halved the step maxLineSearchHalvings times without reducing F, or (steepest descent,
  /// Gauss-Newton) the model gives no step although the gradient is not zero: |J g| is zero in
  /// floating point, or the normal matrix stays singular even with the guard term.
  Stalled,
  /// A residual or Jacobian entry was NaN or infinite, or F = |r|^2 overflowed, at the initial point
  /// or at an iterate that had to be accepted (Gauss-Newton or steepest descent without line
  /// search). x holds the last finite iterate.
  NumericalFailure,
  /// The problem rejected the initial point (evaluate() returned false there). x is unchanged.
  StartOutsideDomain,
};

/// Stable name of a termination reason, such as `converged-on-step` (the JavaScript status string).
const char* ToString(TerminationReason reason);
/// True for the four ConvergedOn* reasons.
bool isConverged(TerminationReason reason);
/// Stable names: `steepest-descent`, `gauss-newton`, `levenberg-marquardt`.
const char* ToString(Method method);
/// Stable names: `change`, `iterations`, `either`.
const char* ToString(StopRule rule);
/// Stable names: `automatic`, `analytic`, `forward`, `central`.
const char* ToString(JacobianMode mode);

/// A residual model r(x): R^n -> R^m.
class LeastSquaresProblem {
 public:
  virtual ~LeastSquaresProblem() = default;
  /// m, the number of residuals; constant for the problem's lifetime.
  virtual int residualCount() const = 0;
  /// n, the number of parameters; constant for the problem's lifetime.
  virtual int parameterCount() const = 0;
  /// Writes the m residuals at `x` into `residuals` (already sized m) and, when `jacobian` is not
  /// null, the m x n Jacobian dr/dx into it (already sized). Returns false when `x` lies outside the
  /// function's domain; the solver then treats the point as infinitely bad.
  virtual bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& residuals, Eigen::MatrixXd* jacobian) = 0;
  /// True when evaluate() can fill the Jacobian analytically.
  virtual bool hasAnalyticJacobian() const = 0;
  /// Problem-specific residual test: ConvergedOnResidual also fires when this returns true for the
  /// residuals of an accepted point. IK uses it to stop once every target is within tolerance.
  virtual bool residualsAcceptable(const Eigen::VectorXd& residuals) const {
    (void)residuals;
    return false;
  }

  /// Hessian of the optional quadratic term q(x) (see quadraticCost()): identityWeight * I plus
  /// `dense` (n x n, symmetric positive semidefinite) when not null. The default has none.
  struct QuadraticHessian {
    /// Weight of the identity part, >= 0.
    double identityWeight = 0.0;
    /// Dense part, or null. Owned by the problem; valid until its next configuration.
    const Eigen::MatrixXd* dense = nullptr;
    /// Optional factored form of `dense`, for wide problems: dense = lowRankShift I + V diag(t) V^T
    /// (to rounding) with V = *lowRankBasis (n x r, orthonormal columns) and t = *lowRankScale
    /// (r values, each < 0), as for a prior fitted from a few examples (a variance floor plus r
    /// example directions). With m + r < n the solver then factors an (m + r) system instead of
    /// the n x n normal matrix. Both null when `dense` has no such form.
    const Eigen::MatrixXd* lowRankBasis = nullptr;
    const Eigen::VectorXd* lowRankScale = nullptr;
    double lowRankShift = 0.0;
  };
  /// True when the problem adds a quadratic term q(x) = (x - c)^T H (x - c) (summed over parts) to
  /// |r|^2, so F = |r|^2 + q(x). Such terms (IK's minimal change and pose prior) are folded into the
  /// normal equations instead of being stacked as n residual rows each.
  virtual bool hasQuadraticTerm() const { return false; }
  /// The constant Hessian H of q (only called when hasQuadraticTerm()).
  virtual QuadraticHessian quadraticHessian() const { return {}; }
  /// q(x); when `halfGradient` is not null, writes H (x - c), half of q's gradient, into it (sized n).
  virtual double quadraticCost(const Eigen::VectorXd& x, Eigen::VectorXd* halfGradient) const {
    (void)x;
    if (halfGradient != nullptr) halfGradient->setZero();
    return 0.0;
  }

  /// Number k of hard inequality rows c(x) >= 0, constant for the problem's configuration. 0 (the
  /// default) means none, and the solver then takes exactly its unconstrained code path. With
  /// rows, every step minimizes its linearized model subject to c(x) + C dx >= 0 (and the box)
  /// through a primal active set, and the start and the returned point are projected onto the
  /// constraints (Gauss-Newton projections, min |dx|^2 subject to the linearized rows).
  virtual int inequalityCount() const { return 0; }
  /// Writes c(x) (sized k) and, when `jacobian` is not null, the k x n Jacobian dc/dx into it
  /// (already sized). Only called when inequalityCount() > 0.
  virtual void evaluateInequalities(const Eigen::VectorXd& x, Eigen::VectorXd& values,
                                    Eigen::MatrixXd* jacobian) {
    (void)x;
    (void)values;
    (void)jacobian;
  }
  /// True when the problem restricts x to a feasible set beyond the box bounds (such as IK's
  /// swing-twist cones) and provides project(). The default has none, and the solver then takes
  /// exactly the path it takes without this hook.
  virtual bool hasProjection() const { return false; }
  /// Moves `x` (already clamped into the box bounds) into the feasible set, in place. Called on
  /// the initial point and on every trial point, after the box clamp, only when hasProjection().
  /// Must leave a feasible x unchanged (bit for bit) and should not allocate.
  virtual void project(Eigen::VectorXd& x) const { (void)x; }
  /// With a projection: at most how many constraints of the feasible set can be active at once.
  virtual int maxActiveNormals() const { return 0; }
  /// With a projection: writes the outward normals (parameter space) of the constraints active at
  /// `x` (on the feasible set's boundary) into the first columns of `normals` (n x
  /// maxActiveNormals()) and returns how many. Levenberg-Marquardt keeps a step that would leave
  /// through one of them in its tangent plane, as it holds DOFs pinned at a box bound.
  virtual int activeNormals(const Eigen::VectorXd& x, Eigen::MatrixXd& normals) const {
    (void)x;
    (void)normals;
    return 0;
  }
};

/// Adapts plain functions to LeastSquaresProblem, for scripts and tests.
class FunctionProblem : public LeastSquaresProblem {
 public:
  /// Writes m residuals for x. Return false outside the domain.
  using Residuals = std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& residuals)>;
  /// Writes the m x n Jacobian for x. Return false outside the domain.
  using Jacobian = std::function<bool(const Eigen::VectorXd& x, Eigen::MatrixXd& jacobian)>;

  /// `residuals` must be callable; `jacobian` may be empty (finite differences are used then).
  /// Throws Error for non-positive sizes, sizes beyond limits.h (kMaxResiduals, kMaxParameters,
  /// kMaxJacobianEntries) or an empty residual function.
  FunctionProblem(int residualCount, int parameterCount, Residuals residuals, Jacobian jacobian = {});

  int residualCount() const override { return m_; }
  int parameterCount() const override { return n_; }
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& residuals, Eigen::MatrixXd* jacobian) override;
  bool hasAnalyticJacobian() const override { return static_cast<bool>(jacobian_); }

 private:
  int m_, n_;
  Residuals residuals_;
  Jacobian jacobian_;
};

/// The iteration settings IK and least squares share: IkOptions and SolverOptions both derive from
/// it, so each is declared, documented and validated once (validateIterationOptions()).
struct IterationOptions {
  /// Largest maxSeconds that is enforced (about 11.6 days).
  static constexpr double kMaxSecondsHonored = 1e6;

  /// Update rule.
  Method method = Method::LevenbergMarquardt;
  /// When to stop (see StopRule).
  StopRule stopRule = StopRule::Either;
  /// Where the Jacobian comes from (Automatic: the problem's analytic one when it has one, as IK
  /// always does).
  JacobianMode jacobian = JacobianMode::Automatic;
  /// Iteration limit for StopRule Iterations and Either (per attempt in IK), in
  /// [1, limits::kMaxIterations] (and at most limits::kMaxHistoryLength with recordHistory). For
  /// Levenberg-Marquardt every trial step counts, accepted or rejected, so the work per solve is
  /// bounded by it.
  int maxIterations = 100;
  /// The lecture's user step size lambda for steepest descent and Gauss-Newton, in (0, 10].
  /// Ignored by Levenberg-Marquardt.
  double stepSize = 1.0;
  /// Steepest descent and Gauss-Newton: halve the step while it would increase F (up to
  /// SolverOptions::maxLineSearchHalvings times). Off reproduces the lecture's fixed-step
  /// iteration exactly, divergence included.
  bool lineSearch = true;
  /// Threshold of ConvergedOnStep, relative to |x|. Dimensionless, >= 0.
  double stepTolerance = 1e-12;
  /// Wall-clock budget in seconds, > 0 (for IK: of the whole solve, every attempt); infinity (the
  /// default) means none, and so does anything above kMaxSecondsHonored. At least one iteration
  /// always runs. Results that end on TerminationReason::TimeLimit depend on the machine's speed:
  /// use it for frame budgets and untrusted input, not where results must be reproducible.
  double maxSeconds = std::numeric_limits<double>::infinity();
  /// Record one IterationRecord per iteration in SolverSummary::history (allocates; for IK, of the
  /// returned attempt).
  bool recordHistory = false;
};

/// Solver settings: the shared iteration settings plus the least-squares ones. Every default is
/// chosen to work for IK-sized problems (up to ~100 parameters).
struct SolverOptions : IterationOptions {
  /// Iteration safety cap used with StopRule::Change, so a solve always terminates.
  static constexpr int kChangeRuleIterationCap = 10000;

  /// Upper bound on halvings per iteration when lineSearch is on.
  int maxLineSearchHalvings = 40;
  /// Threshold of ConvergedOnCost: the relative decrease (F_before - F_after) / F_before of an
  /// accepted step at or below which the solve ends, in [0, 1). 0 (the default) turns the test off.
  double costTolerance = 0.0;
  /// Threshold of ConvergedOnCost for an accepted step after which a parameter is held at a bound
  /// (a free parameter at its lower or upper bound with the descent pushing outward), in [0, 1);
  /// it replaces costTolerance there when larger. Crawling along a bound at a few percent per step
  /// is how a bounded solve caught in a local minimum ends, while one that reaches converges fast
  /// with or without bounds: IK uses 3e-2 for attempts that can give way to a restart. 0 (the
  /// default) turns it off; so does costTolerance 0.
  double heldCostTolerance = 0.0;
  /// Threshold of ConvergedOnResidual on |r|_2, in residual units, >= 0.
  double residualTolerance = 1e-10;
  /// Threshold of ConvergedOnGradient on the infinity norm of the projected J^T r, >= 0.
  double gradientTolerance = 1e-14;
  /// Levenberg-Marquardt: initial mu = initialDampingScale * max diag(J^T J) (levmar's tau), > 0.
  double initialDampingScale = 1e-3;
  /// Levenberg-Marquardt: Stalled once mu exceeds this, relative to max diag(J^T J) (at least 1).
  double maxDamping = 1e16;
  /// Levenberg-Marquardt trust radius, > 0, in parameter units: a step whose scaled norm
  /// |stepNormScale * dx|_2 exceeds it is replaced, before it is tried, by the step of the same
  /// model with extra damping kappa * stepNormScale^2 on the diagonal, kappa quadrupled (up to
  /// kMaxStepDampings times, without evaluating the problem) until the step fits. Far from a
  /// solution, and at a singular start, the first nearly undamped steps overshoot by radians and
  /// are rejected one evaluation each; this turns those rejections into cheap refactorizations.
  /// Infinity (the default) turns it off.
  double maxStepNorm = std::numeric_limits<double>::infinity();
  /// Per-parameter weights of maxStepNorm's norm: empty (all ones) or n finite entries >= 0; a 0
  /// leaves that parameter's step unbounded.
  Eigen::VectorXd stepNormScale;
  /// Most refactorizations per iteration that maxStepNorm may ask for (kappa up to 4^39 mu).
  static constexpr int kMaxStepDampings = 40;
  /// Finite-difference step scale; 0 picks sqrt(eps) (forward) or cbrt(eps) (central). The step
  /// for x_j is this times max(1, |x_j|).
  double finiteDifferenceStep = 0.0;
  /// Hard box constraints: empty, or n entries (use -infinity / +infinity for unbounded). The
  /// initial point is clamped into the box, and so is every step.
  Eigen::VectorXd lowerBounds;
  /// Upper box constraints, as lowerBounds.
  Eigen::VectorXd upperBounds;
};

/// One iteration, for plots and teaching.
struct IterationRecord {
  /// 1-based iteration number.
  int iteration = 0;
  /// F = |r|^2 after the iteration (at the current x, so unchanged after a rejected step).
  double cost = 0.0;
  /// |dx|_2 of the step taken (0 for a rejected step).
  double stepNorm = 0.0;
  /// Infinity norm of the projected J^T r before the step.
  double gradientNorm = 0.0;
  /// Levenberg-Marquardt damping mu used, or the step scale actually taken for the others.
  double damping = 0.0;
  /// Whether the step was accepted.
  bool accepted = true;
  /// The iterate after the iteration.
  Eigen::VectorXd x;
};

/// Report of one solve; always filled, whatever happened.
struct SolverSummary {
  /// Why the solve stopped.
  TerminationReason reason = TerminationReason::StartOutsideDomain;
  /// Iterations performed (Levenberg-Marquardt: trial steps, accepted or not).
  int iterations = 0;
  /// Calls of the residual function, including those made for finite differences.
  int residualEvaluations = 0;
  /// Jacobians formed (analytic calls or finite-difference sweeps).
  int jacobianEvaluations = 0;
  /// F = |r|^2 + q(x) at the initial (clamped) point (q: the problem's quadratic term, if any).
  double initialCost = 0.0;
  /// F at the returned point.
  double finalCost = 0.0;
  /// Infinity norm of the projected J^T r at the returned point.
  double gradientNorm = 0.0;
  /// Per-iteration records when SolverOptions::recordHistory is set, else empty.
  std::vector<IterationRecord> history;

  /// True for the ConvergedOn* reasons.
  bool converged() const { return isConverged(reason); }
};

/// Reusable solver: keeps workspaces sized for the last problem so repeated solves of the same size
/// do not allocate.
class LeastSquaresSolver {
 public:
  /// Minimizes |r(x)|^2 starting from `x`, which receives the result. Throws Error for invalid
  /// options or a wrong-sized or non-finite x (nothing is changed then). Returns the summary.
  SolverSummary solve(LeastSquaresProblem& problem, Eigen::VectorXd& x, const SolverOptions& options = {});
  /// As above, writing into `summary` (reusing its history storage).
  void solve(LeastSquaresProblem& problem, Eigen::VectorXd& x, const SolverOptions& options,
             SolverSummary& summary);
  /// As above for options the caller already passed through validateOptions() for this problem
  /// size, such as IK's restart attempts: the options are not checked again.
  void solveValidated(LeastSquaresProblem& problem, Eigen::VectorXd& x, const SolverOptions& options,
                      SolverSummary& summary);

 private:
  enum class Evaluation { Ok, Rejected, NotFinite };
  struct Run;  // the loop state of one solve (least_squares.cpp)
  Evaluation evaluate(LeastSquaresProblem& problem, const Eigen::VectorXd& x, Eigen::VectorXd& r,
                      Eigen::MatrixXd* jacobian, const SolverOptions& options, SolverSummary& summary);
  void resize(int m, int n);
  double projectedGradient(const Eigen::VectorXd& x, const SolverOptions& options);
  bool computeStep(const SolverOptions& options, double mu);
  double quadraticForm(const Eigen::VectorXd& v);
  bool computeNormalStep(double mu);
  bool computeDualStep(double mu);
  void formLowRankSystem(double mu);
  bool computeLowRankStep(double mu);
  bool freezeBlocked(const Run& run);
  bool constrainToTangent(const Run& run);
  bool evaluateTrial(Run& run);
  void acceptTrial(Run& run);
  bool converged(Run& run, double stepNorm, double previousCost);
  // costTolerance, or heldCostTolerance after a step that left a parameter held at a bound.
  double costThreshold(const Run& run) const;
  double scaledStepNorm(const SolverOptions& options) const;
  bool computeScaledDualStep(double mu);
  bool computeUniformDualStep(double mu);
  bool solveShiftedDual(double d);
  bool limitStepNorm(Run& run);
  void placeTrial(Run& run);
  bool iterateDamped(Run& run);
  bool iterateLineSearch(Run& run);
  void runIterations(LeastSquaresProblem& problem, Eigen::VectorXd& x, const SolverOptions& options,
                     SolverSummary& summary);
  // Inequality rows (inequality_step.cpp); used only when the problem has some.
  bool constrainStep(LeastSquaresProblem& problem, const Eigen::VectorXd& x, const SolverOptions& options,
                     double mu, double diagonalScale);
  bool restoreFeasibility(LeastSquaresProblem& problem, Eigen::VectorXd& x, const SolverOptions& options);
  void evaluateInequalitiesAt(LeastSquaresProblem& problem, const Eigen::VectorXd& x);
  bool factorMetric(double mu, double diagonalScale);
  void metricSolve(Eigen::VectorXd& v);
  void solveActiveSet(const Eigen::VectorXd& x, const SolverOptions& options, bool identityMetric);
  bool solveEqualityQp(const Eigen::VectorXd& x, const SolverOptions& options, bool identityMetric);
  int cachedRow(int row, const Eigen::VectorXd& x, const SolverOptions& options, bool identityMetric);
  int mostViolated(const Eigen::VectorXd& x, const SolverOptions& options, const Eigen::VectorXd& dx);
  bool feasibleAt(LeastSquaresProblem& problem, const Eigen::VectorXd& x);
  void candidateRow(int row, Eigen::VectorXd& a, double& b, const Eigen::VectorXd& x,
                    const SolverOptions& options) const;

  Eigen::VectorXd r_, trialR_, gradient_, step_, trialX_, jStep_, scratchR_, scratchX_;
  Eigen::VectorXd quadraticGradient_, trialQuadraticGradient_, hStep_;
  LeastSquaresProblem::QuadraticHessian hessian_;
  Eigen::MatrixXd jacobian_, trialJacobian_, normal_, dualNormal_, freeJacobian_;
  Eigen::VectorXd dual_;
  // computeLowRankStep(): B = [J^T V], L^-1 B, the (m + r) capacitance matrix C and right-hand
  // side, L^-1 g and B z.
  Eigen::MatrixXd lowRankB_, lowRankWeightedB_, lowRankCapacity_;
  Eigen::VectorXd lowRankRhs_, lowRankWeighted_, lowRankBack_;
  std::vector<char> frozen_;
  // The trust radius' extra diagonal kappa D^2 (limitStepNorm()), in force while radiusActive_.
  Eigen::VectorXd radiusDamping_, dualWeights_;
  bool radiusActive_ = false;
  // While limitStepNorm() searches kappa with one weight for every parameter (stepNormScale empty
  // or constant, as for an arm of revolute joints): L = (mu + radiusUniform_) I, so each try only
  // shifts the diagonal of the unweighted J J^T (dualGram_, formed at the first try).
  double radiusUniform_ = 0.0;
  bool radiusIsUniform_ = false;
  Eigen::MatrixXd activeNormals_, savedJacobian_, jacobianNormals_;  // constrainToTangent()
  Eigen::VectorXd savedGradient_, gradientNormals_;
  bool hasQuadratic_ = false;
  // Inequality workspaces: rows, their values and Jacobian at ineqPoint_, the step metric (its
  // Cholesky factor), the step before the constraints, the active rows and their QP system.
  int inequalities_ = 0;
  bool ineqValid_ = false;
  Eigen::VectorXd ineqValues_, ineqPoint_, freeStep_, qpRhs_, qpRow_, savedStep_;
  Eigen::VectorXd ineqCheck_;  // feasibleAt(): the rows' values alone, at a point not cached
  std::vector<char> savedFrozen_;
  Eigen::MatrixXd ineqJacobian_, metric_, qpRows_, qpColumns_, qpSchur_;
  // The constrained step's metric by Woodbury (factorMetric()): C^-1, the factored S, J C^-1 v, the
  // free part of C^-1 v and J^T S^-1 J C^-1 v.
  bool metricWoodbury_ = false;
  Eigen::VectorXd metricInverseDiagonal_, metricProjection_, metricFree_, metricBack_;
  Eigen::MatrixXd metricSchur_;
  // The unweighted J J^T over the free columns from the latest computeDualStep() (before its
  // diagonal) or computeUniformDualStep(), while jacobian_ and frozen_ are still the ones it was
  // formed from: factorMetric() then scales it (outside a trust-radius search) and the uniform
  // search shifts it, instead of summing the same products again. Cleared whenever either changes.
  Eigen::MatrixXd dualGram_;
  bool dualGramValid_ = false;
  // accumulateDualMatrix()'s J^T and weighted J^T (solvers/dual_matrix.h's DualWorkspace).
  Eigen::MatrixXd dualTransposed_, dualWeighted_;
  std::vector<char> activeMark_;  // mostViolated(): 1 for the rows in active_
  std::vector<int> active_;
  // Per constrained step: each candidate row's slot in the qpCache* columns (-1 until it first
  // enters the working set), so a row is solved against the metric once per step, not once per
  // active-set pass; and the rows' slacks along the current step, one product per pass.
  std::vector<int> qpSlot_;
  Eigen::MatrixXd qpCacheRows_, qpCacheColumns_;
  Eigen::VectorXd qpCacheB_, maskedStep_, rowSlack_;
  int qpCacheUsed_ = 0;
};

/// Validates the shared iteration settings for a problem with n parameters; throws Error naming
/// the field (`options.maxIterations` and so on).
void validateIterationOptions(const IterationOptions& options, int parameterCount);
/// Validates options against a problem with n parameters (validateIterationOptions() and the
/// least-squares settings); throws Error naming the field. Called by LeastSquaresSolver::solve().
void validateOptions(const SolverOptions& options, int parameterCount, bool hasAnalyticJacobian);

}  // namespace articulate
