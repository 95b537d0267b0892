#pragma once
/// \file
/// Inverse kinematics as nonlinear least squares:
///   argmin_theta  sum_i w_i |f_i(theta) - c_i|^2 + lambda |theta - theta_0|^2 + g(theta)
/// subject to hard joint limits, solved by the methods of least_squares.h.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/model/skeleton.h"
#include "articulate/problems/constraints.h"
#include "articulate/problems/pose_prior.h"
#include "articulate/solvers/finite_difference.h"
#include "articulate/solvers/least_squares.h"

namespace articulate {

/// Where one effector should be.
struct IkTarget {
  /// Effector index (Skeleton::effectorIndex()).
  int effector = 0;
  /// Whether the position is constrained.
  bool constrainPosition = true;
  /// Desired effector position in world coordinates (z ignored for 2D skeletons). Length units.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Whether the orientation is constrained.
  bool constrainOrientation = false;
  /// Desired effector orientation in world coordinates; a unit quaternion (for 2D skeletons only
  /// its rotation about z counts).
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  /// Weight of the squared position error, >= 0. A weight of 0 keeps the target for reporting only.
  double weight = 1.0;
  /// Default of orientationWeight: one radian of orientation error costs as much as 0.32 length
  /// units (sqrt(0.1)) of position error, so position comes first. Only the path to a reachable
  /// pose, the compromise for an unreachable one and the balance against soft terms depend on it
  /// (reached is judged per component against the tolerance). Against 1 (one radian as one length unit, the
  /// earlier default) default full-pose solves from a fixed start take 16 % fewer iterations on the Panda
  /// (16.2 -> 13.6, BM_PoseIk7_Articulate_Defaults), 7-14 % on the UR5 and iiwa, with the same success; most
  /// of the saved iterations were rejected steps, which the weights provoke through the damping and the
  /// acceptance test. (KDL's LMA weighs the squared orientation error 1e-4: one radian as 0.01 length units.)
  static constexpr double kDefaultOrientationWeight = 0.1;
  /// Weight of the squared orientation error (radians), >= 0. With weight w, one radian counts as
  /// much as sqrt(w) length units.
  double orientationWeight = kDefaultOrientationWeight;
  /// When true the subject is the skeleton's centre of mass (centerOfMass()), not an effector:
  /// `effector` is ignored, `position` is the desired point and only the components of the error
  /// perpendicular to `up` count (the ground projection of the centre of mass; for a 2D skeleton the
  /// one in-plane direction perpendicular to `up`). Needs a skeleton with mass and a position without
  /// an orientation.
  bool centerOfMass = false;
  /// Upward direction of a centre-of-mass target (world frame; normalized, so any finite non-zero
  /// vector; for a 2D skeleton it must not be along z). Ignored for effector targets.
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  /// Whether the effector axis `lookAtAxis` should point at `lookAtPoint` (a look-at target).
  bool constrainLookAt = false;
  /// World point the axis should point at (z ignored for 2D skeletons). Length units.
  Eigen::Vector3d lookAtPoint = Eigen::Vector3d::Zero();
  /// Axis in the effector frame, any non-zero length (it is normalized); +z by default. For 2D
  /// skeletons only its x-y part counts, which must not be zero.
  Eigen::Vector3d lookAtAxis = Eigen::Vector3d::UnitZ();
  /// Weight of the squared look-at angle error (radians), >= 0.
  double lookAtWeight = 1.0;

  /// A position-only target.
  static IkTarget atPosition(int effector, const Eigen::Vector3d& position, double weight = 1.0);
  /// A position and orientation target.
  static IkTarget atPose(int effector, const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                         double weight = 1.0, double orientationWeight = kDefaultOrientationWeight);
  /// A centre-of-mass target: the ground projection (perpendicular to `up`) of the skeleton's centre
  /// of mass at that of `position`.
  static IkTarget atCenterOfMass(const Eigen::Vector3d& position, double weight = 1.0,
                                 const Eigen::Vector3d& up = Eigen::Vector3d::UnitY());
  /// A look-at target only: the effector's `axis` (effector frame) points at world `point`.
  static IkTarget lookAt(int effector, const Eigen::Vector3d& point,
                         const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ(), double weight = 1.0);
};

/// The lecture's naturalness term g(theta).
struct Naturalness {
  /// Weight of the soft joint-limit penalty, >= 0: each DOF closer than `limitMargin` to a limit
  /// pays weight * (intrusion)^2, so poses stay away from the extremes without a hard wall.
  double limitWeight = 0.0;
  /// Width of the soft band inside each finite limit, > 0. Radians or length units.
  double limitMargin = 0.1;
  /// Weight of the Gaussian pose prior, >= 0; ignored when `prior` is null.
  double priorWeight = 0.0;
  /// Prior fitted from example poses; must cover every DOF. Not owned; must outlive the solve.
  const PosePrior* prior = nullptr;
};

/// IK settings: the iteration settings shared with least squares (IterationOptions: method, stop
/// rule, Jacobian, iteration limit, step size, line search, step tolerance, time budget, history)
/// plus the IK ones. Defaults suit interactive posing: Levenberg-Marquardt, hard limits, 1e-5
/// tolerance, restarts when stuck.
struct IkOptions : IterationOptions {
  /// A target counts as reached when its position error (length units) and orientation error
  /// (radians) are both at most this. Without regularization or naturalness terms the solve stops
  /// as soon as every target is reached. > 0.
  double tolerance = 1e-5;
  /// ConvergedOnCost threshold (see SolverOptions::costTolerance), in [0, 1): an attempt ends once
  /// a step lowers the objective by at most this fraction. This ends solves with minimal-change or
  /// prior terms at their minimum instead of at the iteration limit, and lets an attempt caught in
  /// a local minimum give way to a restart early. With restarts, Levenberg-Marquardt and no soft
  /// terms, an attempt held at a joint limit ends sooner, once a step gains at most 3 % (see
  /// SolverOptions::heldCostTolerance): stalled attempts crawl along limits.
  double costTolerance = 1e-4;
  /// Levenberg-Marquardt trust radius, > 0: each step is damped until the Euclidean norm of its
  /// angular DOFs' components is at most this many radians (translations are not bounded), before
  /// it is tried (see SolverOptions::maxStepNorm). From a start far from the target, or a singular
  /// one, the nearly undamped first steps swing joints by several radians and are rejected one
  /// evaluation each: bounding them took the 7-DOF pose benchmark from 23.8 to 19.5 iterations per
  /// solve (BM_PoseIk7_Articulate_Defaults). 1.5 to 3 measured alike; 0.5 slows far solves.
  /// Infinity turns it off.
  double maxStepNorm = 2.0;
  /// Keep every DOF within its limits during the solve. Locked DOFs (equal limits) stay locked
  /// either way.
  bool hardLimits = true;
  /// The lecture's minimal-change weight lambda, >= 0, pulling toward `reference`.
  double regularization = 0.0;
  /// Reference pose theta_0 for the minimal-change term: empty means the skeleton's rest pose.
  Eigen::VectorXd reference;
  /// Naturalness term g(theta).
  Naturalness naturalness;
  /// Extra attempts when the first one is stuck, in [0, limits::kMaxRestarts]: a target is left
  /// unreached although it is not certainly out of reach and, with minimal-change, prior or
  /// soft-limit terms, the targets alone cannot be reached from the result either (so a
  /// compromise those terms ask for is kept).
  /// "Certainly out of reach" is proven by link lengths: a position target farther from its
  /// effector's first moving joints than the rigid lengths between (no restart follows), or two
  /// position targets farther apart than the rigid lengths from their effectors to their common
  /// ancestor joint, as the lamp's head and its pinned post (then at most 3 restarts, and only
  /// until the two targets' errors sum to that gap within 0.1 %: the chain stretched between them,
  /// the closest reach, or until a restart lowers the best cost by at most 0.1 %: it came no
  /// closer; without soft terms only). When the stuck result holds a revolute DOF at a bound of a
  /// range of a full turn or more (a UR arm's +-2 pi), the first restart goes on from it with that
  /// DOF turned a full turn back inside: the same pose, room to go on. When the stuck result came
  /// within 1000 tolerances (a drag that lost its way), restarts then go on from it and start near
  /// the start pose; then from a fixed
  /// workspace sample whose effector poses lie nearest the targets (positions measured against the sample's
  /// spread, so the ranking does not depend on the length unit) and whose DOFs lie nearest the start
  /// (each DOF relative to its range), skipping samples near the result of an attempt that failed;
  /// then from seeded uniform samples. Seeds keep the DOFs that move no target at the start. They
  /// stop at the first that reaches
  /// every target, which, when the problem is redundant, is slid back along its solution set
  /// toward the start (slideToStart). Otherwise the attempt that came closest is returned: a later
  /// attempt replaces an earlier one only when it comes more than 0.1 % closer, or as close and
  /// nearer the start. Warm-started drags thus keep their pose while it tracks and recover by
  /// themselves when not.
  int restarts = 20;
  /// Whether a restart that reaches every target on a redundant skeleton is slid back along its
  /// solution set toward the start (a minimal-change solve, then the targets alone; kept when it
  /// still reaches and lies nearer). It keeps a drag that lost its way from jumping to a far
  /// branch, and gives minimal change where a far restart was needed; it costs about 14
  /// iterations per restarted solve: 15 % of the work of default full-pose solves of a 7-DOF arm
  /// from a fixed start, and most of their slowest 1 %. false returns the restart's own solution,
  /// as TRAC-IK's Speed mode returns its first, farther from the start (the restarted solves of
  /// IkSuccess.SlideToStartEndsRestartsNearerTheStart end 3.91 rad from it on average instead of
  /// 3.65).
  bool slideToStart = true;
  /// Seed of the restart sampler; the same seed gives the same result on every platform.
  std::uint64_t seed = 1;
};

/// How close one target came.
struct TargetReport {
  /// Distance from the effector to the target position (0 when position is unconstrained); for a
  /// centre-of-mass target, the distance between the ground projections. Length units.
  double positionError = 0.0;
  /// Angle between effector and target orientations (0 when unconstrained). Radians.
  double orientationError = 0.0;
  /// Angle between the effector's look-at axis and the direction to the look-at point (0 when
  /// not a look-at target, or when the point is at the effector). Radians.
  double lookAtError = 0.0;
  /// Every error is within IkOptions::tolerance.
  bool reached = false;
};

/// Result of an IK solve; always filled.
struct IkResult {
  /// The solved DOF vector (the best attempt).
  Eigen::VectorXd dofs;
  /// Report of the solver run that produced `dofs`.
  SolverSummary summary;
  /// One report per target, in the order given.
  std::vector<TargetReport> targets;
  /// Every target reached.
  bool reached = false;
  /// Free DOFs (not locked by equal limits) outnumber the scalar constraints: the problem has
  /// infinitely many solutions, and regularization or naturalness choose among them.
  bool redundant = false;
  /// Scalar constraints: 2 or 3 per position target, 1 or 3 per orientation target, 1 or 2 per
  /// centre-of-mass or look-at target.
  int constraintCount = 0;
  /// DOFs whose limits do not lock them.
  int freeDofCount = 0;
  /// Attempts made (1 + restarts used).
  int attempts = 0;
  /// Total iterations over all attempts, including the short targets-only solves that decide
  /// whether a soft solve is stuck and that slide a far restart back toward the start.
  int totalIterations = 0;
  /// One report per hard constraint, in the order given (empty without constraints).
  std::vector<ConstraintReport> constraints;
  /// Every hard constraint holds at `dofs` within IkConstraint::kFeasibilityTolerance (true without
  /// constraints). `reached` implies it: a pose that violates a constraint never counts as reached.
  bool feasible = true;
};

/// Reusable IK solver for one skeleton. After the first solve with a given number of targets and
/// terms (and the first of those that restarts), further solves allocate no heap memory (unless
/// history is recorded).
class IkSolver {
 public:
  /// Keeps a copy of `skeleton`.
  explicit IkSolver(Skeleton skeleton);
  ~IkSolver();
  IkSolver(IkSolver&&) noexcept;
  IkSolver& operator=(IkSolver&&) noexcept;

  /// The skeleton being solved.
  const Skeleton& skeleton() const;

  /// Solves from `initial` (the warm start; empty means the rest pose). Throws Error naming the
  /// field for invalid targets (`targets[1].weight`), options or initial pose, or more than
  /// limits::kMaxTargets targets; nothing changes then.
  IkResult solve(const std::vector<IkTarget>& targets, const Eigen::VectorXd& initial,
                 const IkOptions& options = {});
  /// As above, writing into `result` and reusing its storage.
  void solve(const std::vector<IkTarget>& targets, const Eigen::VectorXd& initial, const IkOptions& options,
             IkResult& result);
  /// Solves subject to hard constraints (constraints.h): every method keeps the returned pose on
  /// their allowed side (within IkConstraint::kFeasibilityTolerance) whenever a feasible pose was
  /// found, and among the attempts a feasible one always wins over an infeasible one. Throws Error
  /// naming the field (`constraints[2].normal`) for an invalid constraint or more than
  /// limits::kMaxConstraints; nothing changes then. Without constraints this is the solve above,
  /// bit for bit.
  IkResult solve(const std::vector<IkTarget>& targets, const std::vector<IkConstraint>& constraints,
                 const Eigen::VectorXd& initial, const IkOptions& options = {});
  /// As above, writing into `result` and reusing its storage.
  void solve(const std::vector<IkTarget>& targets, const std::vector<IkConstraint>& constraints,
             const Eigen::VectorXd& initial, const IkOptions& options, IkResult& result);
  /// Compares the analytic Jacobian of the constraint rows (one per constrained point, slack
  /// n . p - offset - margin) at `dofs` with central differences. Throws Error for invalid input.
  JacobianCheck checkConstraintJacobian(const std::vector<IkConstraint>& constraints,
                                        const Eigen::VectorXd& dofs, double tolerance = 1e-6);

  /// Compares the analytic Jacobian of the full IK residual (targets, minimal-change, soft limits,
  /// prior) at `dofs` with central differences, like levmar's dlevmar_chkjac. Throws Error for
  /// invalid input, as solve() does, and for a skeleton without DOFs (no Jacobian).
  JacobianCheck checkJacobian(const std::vector<IkTarget>& targets, const Eigen::VectorXd& dofs,
                              const IkOptions& options = {}, double tolerance = 1e-6);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace articulate
