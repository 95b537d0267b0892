#include "articulate/problems/ik.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "articulate/error.h"
#include "articulate/limits.h"
#include "model/validation.h"
#include "problems/com_rows.h"
#include "problems/ik_problem.h"
#include "problems/ik_seeds.h"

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

IkTarget IkTarget::atCenterOfMass(const Eigen::Vector3d& position, double weight, const Eigen::Vector3d& up) {
  IkTarget target = atPosition(0, position, weight);
  target.centerOfMass = true;
  target.up = up;
  return target;
}

IkTarget IkTarget::lookAt(int effector, const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                          double weight) {
  IkTarget target;
  target.effector = effector;
  target.constrainPosition = false;
  target.constrainLookAt = true;
  target.lookAtPoint = point;
  target.lookAtAxis = axis;
  target.lookAtWeight = weight;
  return target;
}

namespace {

using detail::requireNonNegative;

// The look-at fields of targets[index]; field names are built only for an error (a solve checks
// every target, and formatting "targets[i]" cost more than the checks).
void validateLookAt(const IkTarget& target, int dimension, size_t index) {
  auto field = [index](const char* member) { return detail::indexed("targets", index) + member; };
  if (!std::isfinite(target.lookAtWeight) || target.lookAtWeight < 0.0)
    requireNonNegative(target.lookAtWeight, field(".lookAtWeight"));
  if (!target.constrainLookAt) return;
  if (!target.lookAtPoint.allFinite()) detail::requireFinite(target.lookAtPoint, field(".lookAtPoint"));
  if (!target.lookAtAxis.allFinite()) detail::requireFinite(target.lookAtAxis, field(".lookAtAxis"));
  const double length = dimension == 2 ? target.lookAtAxis.head<2>().norm() : target.lookAtAxis.norm();
  if (!(length > 0.0))
    throw Error(field(".lookAtAxis"), dimension == 2 ? "must have a non-zero x-y part in a 2D skeleton"
                                                     : "must not be the zero vector");
}

void validate(const Skeleton& skeleton, const std::vector<IkTarget>& targets, const Eigen::VectorXd& initial,
              const IkOptions& options) {
  detail::checkCount(targets.size(), limits::kMaxTargets, "targets", "targets", "kMaxTargets");
  for (size_t i = 0; i < targets.size(); ++i) {
    const IkTarget& target = targets[i];
    auto field = [i](const char* member) { return detail::indexed("targets", i) + member; };
    if (target.centerOfMass) detail::validateComTarget(skeleton, target, i);
    if (!target.centerOfMass && (target.effector < 0 || target.effector >= skeleton.effectorCount()))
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
    validateLookAt(target, skeleton.dimension(), i);
  }
  if (initial.size() != 0) skeleton.checkDofs(initial, "initial");
  const int n = skeleton.dofCount();
  validateIterationOptions(options, n);
  detail::requirePositive(options.tolerance, "options.tolerance");
  requireNonNegative(options.costTolerance, "options.costTolerance");
  if (options.costTolerance >= 1.0)
    throw Error("options.costTolerance",
                "must be below 1 (got " + detail::formatNumber(options.costTolerance) + ")");
  if (!(options.maxStepNorm > 0.0))
    throw Error("options.maxStepNorm",
                "must be positive (got " + detail::formatNumber(options.maxStepNorm) + ")");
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
  if (options.restarts < 0 || options.restarts > limits::kMaxRestarts)
    throw Error("options.restarts", "must be within [0, " + std::to_string(limits::kMaxRestarts) + "] (got " +
                                        std::to_string(options.restarts) +
                                        "; articulate::limits::kMaxRestarts)");
}

bool translates(JointType type) {
  return type == JointType::Prismatic || type == JointType::PlanarTranslation || type == JointType::Free;
}

// Sum of the rigid lengths from joint `from` (exclusive, an ancestor of `joint`) to the effector
// point, or infinity when a joint on the way translates: |p - origin(from's child on the path)|
// can be no more than that.
double chainLength(const Skeleton& skeleton, int effector, int from) {
  double length = skeleton.effector(effector).point.norm();
  for (int j = skeleton.effectorJoint(effector); j != from; j = skeleton.parentIndex(j)) {
    if (translates(skeleton.joint(j).type)) return std::numeric_limits<double>::infinity();
    length += skeleton.joint(j).offset.translation.norm();
  }
  return length;
}

// The least distance between the effector and `target` in any pose, by a bound that holds when
// the moving joints only rotate: the effector stays within the summed link lengths of the second
// moving joint, whose origin turns on a fixed circle about the first joint's axis (or, with one
// moving joint, within the lengths from the first joint's origin). Zero when nothing is known.
double reachGap(const Skeleton& skeleton, int effector, const Eigen::Vector3d& target,
                const KinematicState& state) {
  const std::vector<int>& moving = skeleton.movingAncestors(skeleton.effectorJoint(effector));
  if (moving.empty() || translates(skeleton.joint(moving.front()).type)) return 0.0;
  const Frame& base = state.jointBases[static_cast<size_t>(moving.front())];
  Eigen::Vector3d toTarget = target - base.translation;
  if (skeleton.dimension() == 2) toTarget.z() = 0.0;
  const JointType firstType = skeleton.joint(moving.front()).type;
  if (moving.size() < 2 || (firstType != JointType::Revolute && firstType != JointType::PlanarRevolute))
    return toTarget.norm() - chainLength(skeleton, effector, moving.front()) * (1.0 + 1e-9);
  const Eigen::Vector3d axis = base.rotation * skeleton.compiled(moving.front()).axis;
  const Eigen::Vector3d toSecond =
      state.jointBases[static_cast<size_t>(moving[1])].translation - base.translation;
  const double secondHeight = axis.dot(toSecond), targetHeight = axis.dot(toTarget);
  const double secondRadius = (toSecond - secondHeight * axis).norm();
  const double targetRadius = (toTarget - targetHeight * axis).norm();
  const double distance = std::hypot(targetRadius - secondRadius, targetHeight - secondHeight);
  return distance - chainLength(skeleton, effector, moving[1]) * (1.0 + 1e-9);
}

// The deepest joint that is an ancestor of (or equal to) both joints, or -1 in different trees.
int commonAncestor(const Skeleton& skeleton, int a, int b) {
  while (a != b && a >= 0 && b >= 0) {
    if (a > b)  // topological order: a parent's index is below its children's
      a = skeleton.parentIndex(a);
    else
      b = skeleton.parentIndex(b);
  }
  return a == b ? a : -1;
}

// The least sum of the two targets' position errors in any pose: both effectors lie within their
// rigid lengths of the origin of their common ancestor's moving frame, wherever that frame goes,
// so they are never farther apart than those lengths summed. This is what proves a lamp held by
// its pins out of reach, though its base may translate. Zero when nothing is known.
double apartGap(const Skeleton& skeleton, const IkTarget& a, const IkTarget& b) {
  const int common =
      commonAncestor(skeleton, skeleton.effectorJoint(a.effector), skeleton.effectorJoint(b.effector));
  if (common < 0) return 0.0;
  Eigen::Vector3d apart = a.position - b.position;
  if (skeleton.dimension() == 2) apart.z() = 0.0;
  const double lengths =
      chainLength(skeleton, a.effector, common) + chainLength(skeleton, b.effector, common);
  return apart.norm() - lengths * (1.0 + 1e-9);
}

bool weightedPosition(const IkTarget& target) {
  return target.constrainPosition && target.weight > 0.0 && !target.centerOfMass;
}

// Why no restart can reach every target, when one is beyond reach alone (`second` = -1) or two
// are too far apart: the least their position errors can sum to.
struct FarProof {
  bool proven = false;
  size_t first = 0;
  long second = -1;
  double gap = 0.0;
};

// A weighted position target beyond reach alone (the first found: as before, no restart follows),
// else the two targets farthest apart beyond their reach (the largest gap is the tightest bound,
// the lamp's head and the top of its post rather than its foot).
// `state` is any pose's: the bounds read only the frames of the first two moving joints, which
// are the same in every pose up to a turn about the first joint's axis.
FarProof proveUnreachable(const Skeleton& skeleton, const std::vector<IkTarget>& targets, double tolerance,
                          const KinematicState& state) {
  FarProof apart;
  for (size_t i = 0; i < targets.size(); ++i) {
    if (!weightedPosition(targets[i])) continue;
    const double alone = reachGap(skeleton, targets[i].effector, targets[i].position, state);
    if (alone > tolerance) return {true, i, -1, alone};
    for (size_t k = 0; k < i; ++k) {
      if (!weightedPosition(targets[k])) continue;
      const double gap = apartGap(skeleton, targets[i], targets[k]);
      if (gap > 2.0 * tolerance && gap > apart.gap) apart = {true, i, static_cast<long>(k), gap};
    }
  }
  return apart;
}

// Relative slack of the stretched test in closestReachFound().
constexpr double kStretchedSlack = 1e-3;
// Restarts after an attempt that left two targets too far apart without stretching between them.
constexpr int kFarRestarts = 3;
// A far restart that lowers the best cost by at most this fraction ends the restarts: it came no
// closer. The pair proof's bound is loose for a body (the human's hand far from its pinned feet
// sums to 1.05-4.1 times the gap), so closestReachFound() alone let such solves run every
// kFarRestarts, and none of those restarts came closer by more than 0.01 %.
constexpr double kCloserReach = 1e-3;

// Whether an unreached attempt of cost `cost` comes closer than the best so far (`best`) by more
// than kCloserReach. One that does not replaces it only when it is at least as close and nearer
// the start (runAttempt()): restarts at a target out of reach find the same closest reach on
// other branches, and minimal change keeps the pose of the attempt that found it first.
bool closerReach(double cost, double best) { return cost < best * (1.0 - kCloserReach); }

// True when the attempt (its target reports) is taken as the closest reach the proof allows. One
// target beyond reach: as before, the attempt, stretched toward it from its moving joints. Two
// targets too far apart: when their errors sum to the proof's least, to kStretchedSlack, the
// chain between them lies stretched along the line joining them; a local minimum folded away
// from it misses by 40 % or more on the lamp.
bool closestReachFound(const FarProof& proof, const std::vector<TargetReport>& reports, double tolerance) {
  if (proof.second < 0) return true;
  const double sum =
      reports[proof.first].positionError + reports[static_cast<size_t>(proof.second)].positionError;
  return sum <= proof.gap * (1.0 + kStretchedSlack) + tolerance;
}

// Minimal-change weight that slides a far restart back toward the start (pullTowardStart()), and
// the cost tolerance that ends the slide. The targets-alone solve that follows removes the weight's
// bias, so a firmer pull stopped earlier lands as near the start: on 1000 random Panda poses from
// mid-limits, 1e-3 and 1e-4 took the slides from 14.8 to 9.3 iterations and the mean distance of
// the results from the start from 3.068 to 3.062 rad (1e-2 pulled too hard: fewer slides kept).
constexpr double kPullWeight = 1e-3;
constexpr double kPullCostTolerance = 1e-4;
// An unreached target within this many tolerances counts as nearly reached.
constexpr double kNearlyReached = 1000.0;

// SolverOptions::heldCostTolerance of attempts that can give way to a restart: an attempt held
// at a joint limit ends once a step gains at most 3 % (141 of 143 stalled first attempts on 1000
// Panda poses ended at limits, where they crawled at 0.01-1 % per step). On 4000 random poses
// each, from the rest pose, 3e-2 took Panda from 18.3 to 17.4 iterations per solve (success 99.95 %)
// and UR5 from 16.0 to 15.8; iiwa unchanged. 1e-2 gained less, 0.1 lost solves.
constexpr double kHeldCostTolerance = 3e-2;

// Cost tolerance of the last phase of an attempt at a target out of reach (refineClosestReach()).
constexpr double kClosestReachCostTolerance = 1e-12;

// Minimal-change, prior or soft-limit terms: an unreached target may be the compromise they ask for.
bool hasSoftTerms(const IkOptions& options) {
  return options.regularization != 0.0 || options.naturalness.limitWeight != 0.0 ||
         (options.naturalness.prior != nullptr && options.naturalness.priorWeight != 0.0);
}

// The held-at-a-limit cost test applies where a stuck attempt gives way to a restart: with
// restarts, and without soft terms (whose compromise is the answer, converged to costTolerance);
// to Levenberg-Marquardt only, whose reaching attempts converge fast (steepest descent crawls
// toward every solution, and the test halved its humanoid successes).
double heldCostTolerance(const IkOptions& options) {
  const bool applies =
      options.restarts > 0 && !hasSoftTerms(options) && options.method == Method::LevenbergMarquardt;
  return applies ? kHeldCostTolerance : 0.0;
}

bool nearlyReached(const std::vector<TargetReport>& reports, double tolerance) {
  for (const TargetReport& report : reports)
    if (std::max({report.positionError, report.orientationError, report.lookAtError}) >
        kNearlyReached * tolerance)
      return false;
  return true;
}

}  // namespace

namespace {

// The constraint rows as a residual model, for checkConstraintJacobian().
class ConstraintRows : public LeastSquaresProblem {
 public:
  ConstraintRows(detail::ConstraintSet& set, int n) : set_(set), n_(n) {}
  int residualCount() const override { return set_.rowCount(); }
  int parameterCount() const override { return n_; }
  bool hasAnalyticJacobian() const override { return true; }
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) override {
    set_.evaluate(x, r, jacobian);
    return true;
  }

 private:
  detail::ConstraintSet& set_;
  int n_;
};

const std::vector<IkConstraint> kNoConstraints;

Eigen::VectorXd rotationalDofMask(const Skeleton& skeleton) {
  Eigen::VectorXd mask = Eigen::VectorXd::Ones(skeleton.dofCount());
  for (int i = 0; i < skeleton.dofCount(); ++i)
    if (detail::isTranslationDof(skeleton, i)) mask[i] = 0.0;
  return mask;
}

}  // namespace

struct IkSolver::Impl {
  explicit Impl(Skeleton s)
      : skeleton(std::move(s)),
        rotationalDofs(rotationalDofMask(skeleton)),
        problem(skeleton),
        reachProblem(skeleton),
        constraintSet(skeleton) {
    problem.setConstraints(&constraintSet);
    reachProblem.setConstraints(&constraintSet);
    forwardKinematicsUnchecked(skeleton, skeleton.restPose(), proofState);
  }
  Skeleton skeleton;
  // 1 for each DOF that is an angle, 0 for each translation: the scale of IkOptions::maxStepNorm.
  Eigen::VectorXd rotationalDofs;
  detail::IkProblem problem;
  // The targets alone (no soft terms), to tell a soft compromise from a stuck solve.
  detail::IkProblem reachProblem;
  IkOptions reachOptions;
  LeastSquaresSolver solver;
  // Its own workspaces: the targets-only problem has fewer rows (no soft-limit rows), and sharing
  // one solver would resize the workspaces back and forth.
  LeastSquaresSolver reachSolver;
  SolverOptions solverOptions, reachSolverOptions;
  SolverSummary attemptSummary, reachSummary;
  Eigen::VectorXd attempt, start, reachDofs, reachResiduals, wrapped;
  // Where pullTowardStart() slides to: the start, turned as the restart's seed was (the same pose).
  Eigen::VectorXd slideFrom;
  std::vector<TargetReport> attemptReports;
  detail::RestartSeeds seeds;
  // The rest pose's frames, which proveUnreachable() reads (any pose would do).
  KinematicState proofState;
  // The hard constraints (shared by both problems) and the reports of the latest attempt.
  detail::ConstraintSet constraintSet;
  std::vector<ConstraintReport> attemptConstraints;
  // Set by stuck() when the targets alone were reached from the result: the attempt is the soft
  // terms' compromise, complete at costTolerance, and not a closest reach to refine.
  bool softCompromise = false;
  // Set before the first attempt (with restarts): why no restart can reach every target, if proven.
  FarProof far;
  // 1 for each DOF that moves none of the targets (a gripper finger, a head off the arm's chain):
  // restarts keep it at the start, since no seed value of it can matter.
  std::vector<char> idleDofs;
  bool anyIdleDof = false;

  void configureSolver(const IkOptions& options);
  void reportWithoutSolving(IkResult& result);
  void markIdleDofs(const std::vector<IkTarget>& targets);
  bool turnAwayFromBounds(const Eigen::VectorXd& dofs);
  void setStart(const Eigen::VectorXd& initial, const IkOptions& options);
  bool runAttempt(IkResult& result, bool first);
  bool stuck(const std::vector<IkTarget>& targets, const IkOptions& options, IkResult& result);
  void pullTowardStart(const std::vector<IkTarget>& targets, const IkOptions& options, IkResult& result);
  void refineClosestReach(const IkOptions& options, IkResult& result);
  void restart(const std::vector<IkTarget>& targets, const IkOptions& options, IkResult& result,
               std::chrono::steady_clock::time_point clockStart);
};

void IkSolver::Impl::configureSolver(const IkOptions& options) {
  SolverOptions& so = solverOptions;
  static_cast<IterationOptions&>(so) = options;
  so.costTolerance = options.costTolerance;
  so.residualTolerance = 0.0;  // the per-target test in IkProblem::residualsAcceptable decides
  so.gradientTolerance = 1e-14;
  so.maxStepNorm = options.maxStepNorm;
  so.stepNormScale = rotationalDofs;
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
}

// Solves from `attempt` and keeps the result when it is the first or better (lower cost; among
// attempts that reach every target, nearer the start). True when every target is reached.
bool IkSolver::Impl::runAttempt(IkResult& result, bool first) {
  solver.solveValidated(problem, attempt, solverOptions, attemptSummary);
  ++result.attempts;
  result.totalIterations += attemptSummary.iterations;
  const bool valid = attemptSummary.reason != TerminationReason::StartOutsideDomain &&
                     attemptSummary.reason != TerminationReason::NumericalFailure;
  problem.report(attempt, attemptReports);
  // A pose that violates a hard constraint never counts as reached, and loses to any that holds.
  const bool feasible = constraintSet.report(attempt, attemptConstraints);
  bool reached = feasible;
  for (const TargetReport& report : attemptReports) reached = reached && report.reached;
  const auto nearer = [&] { return (attempt - start).squaredNorm() < (result.dofs - start).squaredNorm(); };
  bool better = false;
  if (!first && valid && reached) {
    better = !result.reached || nearer();
  } else if (!first && valid && !result.reached) {
    const double cost = attemptSummary.finalCost, best = result.summary.finalCost;
    better = feasible != result.feasible ? feasible : closerReach(cost, best) || (cost <= best && nearer());
  }
  if (first || better) {
    result.dofs = attempt;
    std::swap(result.summary, attemptSummary);
    std::swap(result.targets, attemptReports);
    result.reached = reached;
    result.feasible = feasible;
  }
  return reached;
}

// After an attempt that left a target unreached: true when a restart may do better. With soft
// terms (minimal change, prior, soft limits) an unreached target can be the compromise they ask
// for; it is only stuck when the targets alone, polished from the result, cannot be reached either.
bool IkSolver::Impl::stuck(const std::vector<IkTarget>& targets, const IkOptions& options, IkResult& result) {
  const bool soft = hasSoftTerms(options);
  // Out of reach, a solve with soft terms keeps its compromise; one without them restarts (a
  // few times) only when the attempt is not the closest reach.
  if (far.proven) return !soft && !closestReachFound(far, result.targets, options.tolerance);
  if (!soft) return true;
  if (nearlyReached(result.targets, options.tolerance)) return false;  // a close compromise
  // A hard constraint at its bound holds the soft solve back as the soft terms do (the human's
  // hand pulled out of balance): restarts would trade the pose for another one just as blocked,
  // at twenty attempts' cost. Solves without soft terms (the lamp under its floor) still restart.
  constraintSet.report(result.dofs, attemptConstraints);
  for (const ConstraintReport& report : attemptConstraints)
    if (report.active) return false;
  reachOptions.tolerance = options.tolerance;
  reachProblem.configure(targets, reachOptions);
  reachSolverOptions = solverOptions;
  reachSolverOptions.recordHistory = false;
  reachSolverOptions.costTolerance = options.costTolerance;
  reachSolverOptions.maxIterations = std::min(options.maxIterations, 10);
  reachDofs = result.dofs;
  reachSolver.solveValidated(reachProblem, reachDofs, reachSolverOptions, reachSummary);
  result.totalIterations += reachSummary.iterations;
  reachProblem.report(reachDofs, attemptReports);
  for (const TargetReport& report : attemptReports)
    if (!report.reached) return true;
  softCompromise = true;
  return false;
}

// A restart that reached its targets may have found another branch of solutions far from the start
// (the previous frame of a drag). Slides it back along its solution set: a minimal-change solve
// toward the start, then the targets alone again from there; kept when it still reaches and is
// nearer the start.
void IkSolver::Impl::pullTowardStart(const std::vector<IkTarget>& targets, const IkOptions& options,
                                     IkResult& result) {
  reachOptions.tolerance = options.tolerance;
  reachOptions.regularization = kPullWeight;
  reachOptions.reference = slideFrom;
  reachProblem.configure(targets, reachOptions);
  reachSolverOptions = solverOptions;
  reachSolverOptions.recordHistory = false;
  reachSolverOptions.maxSeconds = std::numeric_limits<double>::infinity();
  reachSolverOptions.costTolerance = kPullCostTolerance;
  reachDofs = result.dofs;
  reachSolver.solveValidated(reachProblem, reachDofs, reachSolverOptions, reachSummary);
  result.totalIterations += reachSummary.iterations;
  reachSolverOptions.costTolerance = solverOptions.costTolerance;
  reachOptions.regularization = 0.0;
  reachProblem.configure(targets, reachOptions);
  reachSolver.solveValidated(reachProblem, reachDofs, reachSolverOptions, reachSummary);
  result.totalIterations += reachSummary.iterations;
  reachProblem.report(reachDofs, attemptReports);
  for (const TargetReport& report : attemptReports)
    if (!report.reached) return;
  if ((reachDofs - slideFrom).squaredNorm() >= (result.dofs - slideFrom).squaredNorm()) return;
  // The pulled pose replaces the restart's: the same targets reached, nearer the start.
  attempt = reachDofs;
  solver.solveValidated(problem, attempt, solverOptions, attemptSummary);
  problem.report(attempt, attemptReports);
  for (const TargetReport& report : attemptReports)
    if (!report.reached) return;
  if (!constraintSet.report(attempt, attemptConstraints)) return;
  result.totalIterations += attemptSummary.iterations;
  result.dofs = attempt;
  std::swap(result.summary, attemptSummary);
  std::swap(result.targets, attemptReports);
}

// A target out of reach ends its attempt at costTolerance, early: the loose test that lets stuck
// attempts give way to restarts. The closest reach is worth the last digits, so the returned attempt
// goes on to kClosestReachCostTolerance, within what is left of its iteration limit.
void IkSolver::Impl::refineClosestReach(const IkOptions& options, IkResult& result) {
  const int left = options.maxIterations - result.summary.iterations;
  if (result.reached || softCompromise || result.summary.reason != TerminationReason::ConvergedOnCost ||
      left <= 0 || nearlyReached(result.targets, options.tolerance))
    return;
  reachSolverOptions = solverOptions;
  reachSolverOptions.costTolerance = std::min(options.costTolerance, kClosestReachCostTolerance);
  reachSolverOptions.maxIterations = left;
  attempt = result.dofs;
  solver.solveValidated(problem, attempt, reachSolverOptions, attemptSummary);
  if (!(attemptSummary.finalCost <= result.summary.finalCost)) return;
  if (result.feasible && !constraintSet.report(attempt, attemptConstraints)) return;
  result.totalIterations += attemptSummary.iterations;
  attemptSummary.iterations += result.summary.iterations;
  attemptSummary.residualEvaluations += result.summary.residualEvaluations;
  attemptSummary.jacobianEvaluations += result.summary.jacobianEvaluations;
  attemptSummary.initialCost = result.summary.initialCost;
  if (options.recordHistory) {
    for (IterationRecord& record : attemptSummary.history) record.iteration += result.summary.iterations;
    result.summary.history.insert(result.summary.history.end(), attemptSummary.history.begin(),
                                  attemptSummary.history.end());
    std::swap(result.summary.history, attemptSummary.history);
  }
  result.dofs = attempt;
  std::swap(result.summary, attemptSummary);
  problem.report(result.dofs, result.targets);
}

// idleDofs for these targets, before the restarts (the solves that need none skip it): a DOF is
// idle when no target's effector lies below its joint (nor below a joint that mimics it). A
// centre-of-mass target or any hard constraint leaves none idle.
void IkSolver::Impl::markIdleDofs(const std::vector<IkTarget>& targets) {
  const bool all =
      constraintSet.rowCount() > 0 ||
      std::any_of(targets.begin(), targets.end(), [](const IkTarget& t) { return t.centerOfMass; });
  idleDofs.assign(static_cast<size_t>(skeleton.dofCount()), all ? 0 : 1);
  anyIdleDof = false;
  if (all) return;
  for (const IkTarget& target : targets) {
    for (int j : skeleton.movingAncestors(skeleton.effectorJoint(target.effector))) {
      for (int d = 0; d < skeleton.ownDofCount(j); ++d)
        idleDofs[static_cast<size_t>(skeleton.firstDof(j) + d)] = 0;
      if (skeleton.mimicLeaderDof(j) >= 0) idleDofs[static_cast<size_t>(skeleton.mimicLeaderDof(j))] = 0;
    }
  }
  anyIdleDof = std::find(idleDofs.begin(), idleDofs.end(), 1) != idleDofs.end();
}

// `wrapped` = `dofs` with every revolute DOF that sits at a bound of a range of a full turn or
// more turned a full turn back inside: the same frames, but room to go on past the bound (a UR
// arm's +-2 pi joints). False when no DOF is turned. A DOF that a mimic joint follows stays, as
// the follower would not turn a whole number of turns.
bool IkSolver::Impl::turnAwayFromBounds(const Eigen::VectorXd& dofs) {
  constexpr double kTurn = 2.0 * static_cast<double>(EIGEN_PI);
  wrapped = dofs;
  bool any = false;
  for (int d = 0; d < skeleton.dofCount(); ++d) {
    const double lower = skeleton.lowerLimits()[d], upper = skeleton.upperLimits()[d];
    if (!skeleton.isWrappingAngle(d) || !(upper - lower >= kTurn) || (dofs[d] > lower && dofs[d] < upper))
      continue;
    bool followed = false;
    for (int j = 0; j < skeleton.jointCount(); ++j) followed = followed || skeleton.mimicLeaderDof(j) == d;
    if (followed) continue;
    wrapped[d] += dofs[d] >= upper ? -kTurn : kTurn;
    any = true;
  }
  return any;
}

// The result when there is nothing to solve: no residual (only zero-weight targets and no extra
// terms), or no DOF to move (a skeleton of fixed joints). The start is returned with its reports;
// with no DOF its cost may be positive, and nothing can lower it.
void IkSolver::Impl::reportWithoutSolving(IkResult& result) {
  result.dofs = start;
  result.summary = SolverSummary{};
  problem.report(result.dofs, result.targets);
  result.feasible = constraintSet.report(result.dofs, result.constraints);
  bool targetsReached = true;
  for (const TargetReport& report : result.targets) targetsReached = targetsReached && report.reached;
  result.reached = result.feasible && targetsReached;
  if (problem.residualCount() > 0) {
    reachResiduals.resize(problem.residualCount());
    problem.evaluate(result.dofs, reachResiduals, nullptr);
    result.summary.initialCost = result.summary.finalCost =
        reachResiduals.squaredNorm() + problem.quadraticCost(result.dofs, nullptr);
    result.summary.residualEvaluations = 1;
  }
  // No residual is |r| = 0; a cost no DOF can lower is a stationary point.
  result.summary.reason = problem.residualCount() == 0 || targetsReached
                              ? TerminationReason::ConvergedOnResidual
                              : TerminationReason::ConvergedOnGradient;
}

// The first attempt's start: `initial` (the rest pose when empty), within the hard limits.
void IkSolver::Impl::setStart(const Eigen::VectorXd& initial, const IkOptions& options) {
  start = initial.size() == skeleton.dofCount() ? initial : skeleton.restPose();
  if (options.hardLimits) {
    start = start.cwiseMax(skeleton.lowerLimits()).cwiseMin(skeleton.upperLimits());
    skeleton.projectToLimitsUnchecked(start);  // swing-twist cones; nothing without them
  }
}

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
  solve(targets, kNoConstraints, initial, options, result);
}

IkResult IkSolver::solve(const std::vector<IkTarget>& targets, const std::vector<IkConstraint>& constraints,
                         const Eigen::VectorXd& initial, const IkOptions& options) {
  IkResult result;
  solve(targets, constraints, initial, options, result);
  return result;
}

void IkSolver::solve(const std::vector<IkTarget>& targets, const std::vector<IkConstraint>& constraints,
                     const Eigen::VectorXd& initial, const IkOptions& options, IkResult& result) {
  Impl& s = *impl_;
  const Skeleton& skeleton = s.skeleton;
  validate(skeleton, targets, initial, options);
  detail::validateConstraints(skeleton, constraints);
  const int n = skeleton.dofCount();

  s.constraintSet.configure(constraints);
  result.feasible = true;
  s.problem.configure(targets, options);
  s.configureSolver(options);
  // No-ops once sized, so later solves (and their restarts) allocate nothing: attempt reports are
  // swapped with the result's, so both need their storage.
  s.reachDofs.resize(n);
  result.targets.resize(targets.size());
  s.attemptReports.resize(targets.size());
  s.reachSolverOptions = s.solverOptions;
  if (options.restarts > 0) s.seeds.prepare(skeleton);
  s.setStart(initial, options);
  result.constraintCount = s.problem.constraintCount();
  result.freeDofCount =
      static_cast<int>((skeleton.lowerLimits().array() < skeleton.upperLimits().array()).count());
  result.redundant = result.freeDofCount > result.constraintCount;
  result.attempts = 0;
  result.totalIterations = 0;
  result.reached = false;
  s.softCompromise = false;
  // Before the first attempt, which then runs to costTolerance (no heldCostTolerance) when a
  // target is out of reach: its crawl is toward the closest reach, not into a local minimum.
  s.far = options.restarts > 0 ? proveUnreachable(skeleton, targets, options.tolerance, s.proofState)
                               : FarProof{};

  if (s.problem.residualCount() == 0 || n == 0) {
    s.reportWithoutSolving(result);
    return;
  }

  // One budget for the whole call: each attempt gets what is left, and restarts stop once it is
  // spent. The clock is read only for a finite budget.
  const bool timed = options.maxSeconds <= SolverOptions::kMaxSecondsHonored;
  const auto clockStart = timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point();
  s.solverOptions.maxSeconds = options.maxSeconds;
  s.solverOptions.heldCostTolerance = s.far.proven ? 0.0 : heldCostTolerance(options);
  s.attempt = s.start;
  const bool firstReached = s.runAttempt(result, true);
  s.solverOptions.heldCostTolerance = 0.0;
  if (!firstReached && options.restarts > 0 && s.stuck(targets, options, result))
    s.restart(targets, options, result, timed ? clockStart : std::chrono::steady_clock::time_point());
  s.refineClosestReach(options, result);
  result.feasible = s.constraintSet.report(result.dofs, result.constraints);
}

void IkSolver::Impl::restart(const std::vector<IkTarget>& targets, const IkOptions& options, IkResult& result,
                             std::chrono::steady_clock::time_point clockStart) {
  const bool timed = options.maxSeconds <= SolverOptions::kMaxSecondsHonored;
  // Nearly there (every target within kNearlyReached tolerances), as a drag that lost its way
  // along a limit or a redundant direction is: go on from the result, then try seeds near the
  // start, before the workspace table, so the pose does not jump.
  const bool nearly = nearlyReached(result.targets, options.tolerance);
  seeds.begin(skeleton, targets, start, options.seed, nearly);
  markIdleDofs(targets);
  seeds.avoid(result.dofs);
  const int budget = far.proven ? std::min(options.restarts, kFarRestarts) : options.restarts;
  // Seed -1 (when a DOF is held at such a bound): the result turned a full turn away from its
  // bounds, before any seed that moves the pose. Seed 0 (nearly only): the result itself.
  const bool turned = options.hardLimits && turnAwayFromBounds(result.dofs);
  int seed = turned ? -1 : nearly ? 0 : 1;
  for (int used = 1; used <= budget; ++used, seed = seed == -1 && !nearly ? 1 : seed + 1) {
    if (timed) {
      const double left =
          options.maxSeconds -
          std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
      if (left <= 0.0) break;
      solverOptions.maxSeconds = std::max(left, 1e-12);
    }
    // Seed 0 goes on from where the first attempt stopped, with fresh damping: an attempt that
    // crawled along a limit or a near-singular valley usually finishes from there.
    slideFrom = start;
    if (seed == -1) {
      // The start turned the same full turns: what the slide should come back to.
      slideFrom += wrapped - result.dofs;
      attempt = wrapped;
    } else if (seed == 0) {
      attempt = result.dofs;
    } else {
      seeds.seed(skeleton, seed, start, attempt);
      if (anyIdleDof)
        for (Eigen::Index d = 0; d < attempt.size(); ++d)
          if (idleDofs[static_cast<size_t>(d)]) attempt[d] = start[d];
    }
    // The attempts that go on from the result or start near the start finish a drag's crawl.
    const bool nearby = nearly && seed <= detail::RestartSeeds::kNearbySeeds;
    solverOptions.heldCostTolerance = nearby ? 0.0 : heldCostTolerance(options);
    if (options.hardLimits) {
      attempt = attempt.cwiseMax(skeleton.lowerLimits()).cwiseMin(skeleton.upperLimits());
      skeleton.projectToLimitsUnchecked(attempt);
    }
    const double bestCost = result.summary.finalCost;
    const bool reachedNow = runAttempt(result, false);
    solverOptions.heldCostTolerance = 0.0;
    if (reachedNow) {
      // Without redundancy the solutions are isolated points: there is no set to slide along.
      if (result.redundant && options.slideToStart) pullTowardStart(targets, options, result);
      break;
    }
    seeds.avoid(attempt);
    if (far.proven && (closestReachFound(far, result.targets, options.tolerance) ||
                       bestCost - result.summary.finalCost <= kCloserReach * bestCost))
      break;
  }
}

JacobianCheck IkSolver::checkJacobian(const std::vector<IkTarget>& targets, const Eigen::VectorXd& dofs,
                                      const IkOptions& options, double tolerance) {
  Impl& s = *impl_;
  validate(s.skeleton, targets, dofs, options);
  s.skeleton.checkDofs(dofs);
  s.problem.configure(targets, options);
  if (s.problem.residualCount() == 0) throw Error("targets", "there is no residual to check");
  if (s.skeleton.dofCount() == 0) throw Error("skeleton", "has no DOFs: there is no Jacobian to check");
  return articulate::checkJacobian(s.problem, dofs, tolerance);
}

JacobianCheck IkSolver::checkConstraintJacobian(const std::vector<IkConstraint>& constraints,
                                                const Eigen::VectorXd& dofs, double tolerance) {
  Impl& s = *impl_;
  detail::validateConstraints(s.skeleton, constraints);
  s.skeleton.checkDofs(dofs);
  s.constraintSet.configure(constraints);
  if (s.constraintSet.rowCount() == 0) throw Error("constraints", "there is no constraint row to check");
  ConstraintRows rows(s.constraintSet, s.skeleton.dofCount());
  return articulate::checkJacobian(rows, dofs, tolerance);
}

}  // namespace articulate
