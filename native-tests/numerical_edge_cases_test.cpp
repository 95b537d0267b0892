// Numerical edge cases of the IK and least-squares solvers: singular starts, boundary and
// unreachable targets, zero weights, extreme step sizes, locked DOFs, conflicting targets, huge and
// tiny distances, and degenerate least-squares problems. The rule for each: no NaN or infinity in
// the result, no hang (iterations within the budget), and a documented termination reason, which
// is asserted exactly. docs/numerical-edge-cases.md explains why each reason is the right one.
// Five tests are regressions of defects these cases found (fixed); their comments say what went wrong.

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "articulate/error.h"
#include "articulate/kinematics/kinematics.h"
#include "articulate/presets/presets.h"
#include "articulate/problems/ik.h"
#include "articulate/solvers/least_squares.h"
#include "test_support.h"

namespace articulate {
namespace {

using testing::thrownMessage;
using TR = TerminationReason;

constexpr double kPi = 3.14159265358979323846;
constexpr Method kMethods[] = {Method::LevenbergMarquardt, Method::GaussNewton, Method::SteepestDescent};

// Steepest descent converges linearly, so it gets a larger budget.
// One attempt run to its own stopping tests: these cases pin down what a single solve does at the
// edges (stationary starts, singular poses, far and tiny targets). What the defaults add on top,
// restarts when stuck and the early cost test, is tested by DefaultsEscape* below and by
// drag_tracking_test.cpp and work_counts_test.cpp.
IkOptions optionsFor(Method method, bool hardLimits = true) {
  IkOptions options;
  options.restarts = 0;
  options.costTolerance = 0.0;
  options.method = method;
  options.hardLimits = hardLimits;
  options.maxIterations = method == Method::SteepestDescent ? 2000 : 100;
  return options;
}

std::string label(Method method, bool hardLimits = true) {
  return std::string(ToString(method)) + (hardLimits ? " hard" : " soft");
}

// The three per-method reasons of a case, in kMethods order.
struct Expected {
  TR lm, gn, sd;
  TR of(Method method) const {
    return method == Method::LevenbergMarquardt ? lm : method == Method::GaussNewton ? gn : sd;
  }
};

// Every number in the result is finite, the work is within the budget and, with hard limits, the
// pose is within the limits.
void expectSane(const Skeleton& skeleton, const IkResult& result, const IkOptions& options,
                const std::string& what) {
  EXPECT_EQ(result.dofs.size(), skeleton.dofCount()) << what;
  EXPECT_TRUE(result.dofs.allFinite()) << what;
  EXPECT_TRUE(std::isfinite(result.summary.initialCost)) << what;
  EXPECT_TRUE(std::isfinite(result.summary.finalCost)) << what;
  EXPECT_TRUE(std::isfinite(result.summary.gradientNorm)) << what;
  for (const TargetReport& report : result.targets) {
    EXPECT_TRUE(std::isfinite(report.positionError)) << what;
    EXPECT_TRUE(std::isfinite(report.orientationError)) << what;
  }
  EXPECT_GE(result.summary.iterations, 0) << what;
  EXPECT_LE(result.summary.iterations, options.maxIterations) << what;
  EXPECT_LE(result.attempts, options.restarts + 1) << what;
  EXPECT_LE(result.totalIterations, (options.restarts + 1) * options.maxIterations) << what;
  if (options.hardLimits) {
    EXPECT_TRUE(skeleton.withinLimits(result.dofs)) << what;
  }
}

void expectSane(const SolverSummary& summary, const Eigen::VectorXd& x, int budget, const std::string& what) {
  EXPECT_TRUE(x.allFinite()) << what;
  EXPECT_TRUE(std::isfinite(summary.initialCost)) << what;
  EXPECT_TRUE(std::isfinite(summary.finalCost)) << what;
  EXPECT_TRUE(std::isfinite(summary.gradientNorm)) << what;
  EXPECT_LE(summary.iterations, budget) << what;
}

Eigen::Vector3d tipOf(const Skeleton& skeleton, const Eigen::VectorXd& dofs, int effector = 0) {
  return forwardKinematics(skeleton, dofs).effectors[static_cast<size_t>(effector)].translation;
}

double wrap(double angle) { return std::remainder(angle, 2.0 * kPi); }

// ---------------------------------------------------------------------------------------------
// Singular starts
// ---------------------------------------------------------------------------------------------

TEST(NumericalEdgeCases, DefaultsEscapeStationaryStarts) {
  // The exact stationary start of the next test, with default options: a reachable target on the
  // straight arm's line is reached (a restart leaves the saddle), and one beyond the links keeps
  // its closest reach, 3 - 1.8, in one attempt.
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  const Eigen::VectorXd straight = Eigen::Vector2d::Zero();
  for (double x : {1.5, 0.5, -1.5}) {
    const IkResult result = solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(x, 0, 0))}, straight);
    EXPECT_TRUE(result.reached) << x;
    EXPECT_GT(result.attempts, 1) << x;
  }
  const IkResult far = solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(3.0, 0, 0))}, straight);
  EXPECT_FALSE(far.reached);
  EXPECT_EQ(far.attempts, 1);
  EXPECT_NEAR(far.targets[0].positionError, 1.2, 1e-12);
}

TEST(NumericalEdgeCases, StraightTwoLinkWithTargetOnItsLineIsAnExactStationaryPoint) {
  // At theta = (0, 0) both Jacobian columns are (0, l) and the residual lies along x, so
  // J^T r = 0 exactly: every method stops before its first iteration with converged-on-gradient.
  // Out of reach (3, 0) that is the true closest reach, 3 - 1.8; for the reachable (1.5, 0), the
  // inner-reach point (0.2, 0) and the base it is a saddle or maximum, and `reached` says so.
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  const Eigen::VectorXd straight = Eigen::Vector2d::Zero();
  for (double x : {3.0, 1e6, 1.5, 0.2, 1e-300, 0.0, -1.5, -3.0}) {
    for (Method method : kMethods) {
      const IkOptions options = optionsFor(method);
      const std::string what = label(method) + " x=" + std::to_string(x);
      const IkResult result =
          solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(x, 0, 0))}, straight, options);
      expectSane(arm, result, options, what);
      EXPECT_EQ(result.summary.reason, TR::ConvergedOnGradient) << what;
      EXPECT_EQ(result.summary.iterations, 0) << what;
      EXPECT_EQ(result.summary.gradientNorm, 0.0) << what;
      EXPECT_EQ(result.dofs, straight) << what;
      EXPECT_FALSE(result.reached) << what;
      EXPECT_DOUBLE_EQ(result.targets[0].positionError, std::abs(1.8 - x)) << what;
    }
  }
  // One restart leaves the stationary point: the reachable target is then reached by every method.
  for (Method method : kMethods) {
    IkOptions options = optionsFor(method);
    options.restarts = 1;
    const IkResult result =
        solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(1.5, 0, 0))}, straight, options);
    expectSane(arm, result, options, label(method));
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << label(method);
    EXPECT_TRUE(result.reached) << label(method);
    EXPECT_EQ(result.attempts, 2) << label(method);
  }
}

TEST(NumericalEdgeCases, Arm7FromTheSingularZeroPose) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  {  // All zeros is singular: q1, q3, q5 and q7 leave only five independent twists.
    Eigen::MatrixXd jacobian;
    effectorJacobian(arm, zero, forwardKinematics(arm, zero), 0, jacobian);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian);
    ASSERT_LT(svd.singularValues()[5], 1e-12);
    ASSERT_GT(svd.singularValues()[4], 1e-2);
  }
  const KinematicState ready = forwardKinematics(arm, pandaReadyPose());
  const IkTarget pose =
      IkTarget::atPose(0, ready.effectors[0].translation, Eigen::Quaterniond(ready.effectors[0].rotation));
  // Without limits the zero pose is a legal start and every method reaches the full pose.
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method, false);
    const IkResult result = solver.solve({pose}, zero, options);
    expectSane(arm, result, options, label(method, false));
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << label(method, false);
    EXPECT_TRUE(result.reached) << label(method, false);
  }
  // With limits the start is clamped (q4 to -0.0698, just off the singularity) and the solvers end
  // in limit-bound local minima: documented non-success reasons, never outside the limits.
  const Expected limited{TR::ConvergedOnStep, TR::Stalled, TR::ConvergedOnStep};
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method, true);
    const IkResult result = solver.solve({pose}, zero, options);
    expectSane(arm, result, options, label(method));
    EXPECT_EQ(result.summary.reason, limited.of(method)) << label(method);
    EXPECT_FALSE(result.reached) << label(method);
    EXPECT_LT(result.summary.finalCost, result.summary.initialCost) << label(method);
  }
  // An orientation-only target from the singular start is reached by every method.
  IkTarget orientation;
  orientation.constrainPosition = false;
  orientation.constrainOrientation = true;
  orientation.orientation = pose.orientation;
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method, false);
    const IkResult result = solver.solve({orientation}, zero, options);
    expectSane(arm, result, options, label(method, false));
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << label(method, false);
    EXPECT_EQ(result.constraintCount, 3);
    EXPECT_TRUE(result.redundant);
  }
}

// ---------------------------------------------------------------------------------------------
// Workspace boundaries of the two-link arm
// ---------------------------------------------------------------------------------------------

TEST(NumericalEdgeCases, TwoLinkTargetAtTheBaseWithUnequalLinksIsTheInnerHole) {
  // Closest reach |l1 - l2| = 0.2 with the arm folded (theta2 = pi); every theta1 is equally good,
  // so the optimum is a valley: LM and SD stop on the step, GN's line search stalls in it.
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  const Expected expected{TR::ConvergedOnStep, TR::Stalled, TR::ConvergedOnStep};
  for (double d : {0.0, 1e-300}) {
    for (Method method : kMethods) {
      const IkOptions options = optionsFor(method);
      const std::string what = label(method) + " d=" + std::to_string(d);
      const IkResult result = solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(d, d, 0))},
                                           Eigen::Vector2d(0.3, 0.6), options);
      expectSane(arm, result, options, what);
      EXPECT_EQ(result.summary.reason, expected.of(method)) << what;
      EXPECT_FALSE(result.reached) << what;
      EXPECT_NEAR(result.targets[0].positionError, 0.2, 1e-9) << what;
      EXPECT_NEAR(std::abs(wrap(result.dofs[1])), kPi, 1e-6) << what;
    }
  }
}

TEST(NumericalEdgeCases, TwoLinkTargetAtTheBaseWithEqualLinksHasInfinitelyManySolutions) {
  const Skeleton arm = twoLinkArm({1.0, 1.0});
  IkSolver solver(arm);
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method);
    const IkTarget base = IkTarget::atPosition(0, Eigen::Vector3d::Zero());
    const IkResult bent = solver.solve({base}, Eigen::Vector2d(0.3, 1.0), options);
    expectSane(arm, bent, options, label(method));
    EXPECT_EQ(bent.summary.reason, TR::ConvergedOnResidual) << label(method);
    EXPECT_TRUE(bent.reached) << label(method);
    EXPECT_NEAR(std::abs(wrap(bent.dofs[1])), kPi, 1e-5) << label(method);
    // Straight is the exact stationary point of the maximum distance 2: no step is possible.
    const IkResult straight = solver.solve({base}, Eigen::Vector2d::Zero(), options);
    expectSane(arm, straight, options, label(method));
    EXPECT_EQ(straight.summary.reason, TR::ConvergedOnGradient) << label(method);
    EXPECT_EQ(straight.summary.iterations, 0) << label(method);
    EXPECT_DOUBLE_EQ(straight.targets[0].positionError, 2.0) << label(method);
  }
}

TEST(NumericalEdgeCases, TwoLinkTargetsAtFullAndInnerReach) {
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method);
    const std::string what = label(method);
    // Exactly at full reach from the straight pose: already solved, zero iterations.
    IkResult result =
        solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(1.8, 0, 0))}, Eigen::Vector2d::Zero(), options);
    expectSane(arm, result, options, what);
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << what;
    EXPECT_EQ(result.summary.iterations, 0) << what;
    EXPECT_EQ(result.targets[0].positionError, 0.0) << what;
    // 1e-12 relative beyond full reach: the miss, 1.8e-12, is far inside the 1e-5 tolerance.
    result = solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(1.8 * (1 + 1e-12), 0, 0))},
                          Eigen::Vector2d::Zero(), options);
    expectSane(arm, result, options, what);
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << what;
    EXPECT_EQ(result.summary.iterations, 0) << what;
    EXPECT_NEAR(result.targets[0].positionError, 1.8e-12, 1e-15) << what;
    EXPECT_TRUE(result.reached) << what;
    // Exactly at inner reach |l1 - l2| = 0.2 from a generic start: reached folded, theta2 = pi.
    result = solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(0.12, 0.16, 0))},
                          Eigen::Vector2d(0.3, 0.6), options);
    expectSane(arm, result, options, what);
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << what;
    EXPECT_NEAR(std::abs(wrap(result.dofs[1])), kPi, 1e-2) << what;
  }
  // At full reach (0.6, 0.8) * 1.8 from a generic start the Jacobian becomes singular at the
  // solution: LM and GN still reach it, steepest descent slows to a crawl and uses its budget.
  const Expected full{TR::ConvergedOnResidual, TR::ConvergedOnResidual, TR::IterationLimit};
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method);
    for (double scale : {1.0, 1 + 1e-12}) {
      const IkResult result =
          solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(1.08 * scale, 1.44 * scale, 0))},
                       Eigen::Vector2d(0.3, 0.6), options);
      expectSane(arm, result, options, label(method));
      EXPECT_EQ(result.summary.reason, full.of(method)) << label(method);
      EXPECT_EQ(result.reached, method != Method::SteepestDescent) << label(method);
      EXPECT_LT(result.targets[0].positionError, 2e-3) << label(method);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Huge and tiny distances
// ---------------------------------------------------------------------------------------------

TEST(NumericalEdgeCases, TwoLinkFarTargetsEndAtTheClosestReach) {
  // Closed form: the closest reach misses by |p| - (l1 + l2). At 1e6 the cost (1e12) resolves
  // angle changes of only ~1e-5, so GN stalls slightly off; at 1e150 no step changes the cost
  // at all: LM's damping runs out (stalled), GN and SD accept equal-cost steps until the budget.
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  struct Case {
    double distance;
    Expected expected;
    double tolerance;  // on the miss distance, relative to |p|
  };
  const Case cases[] = {
      {5.0, {TR::ConvergedOnStep, TR::Stalled, TR::ConvergedOnStep}, 1e-2},
      {1e6, {TR::ConvergedOnStep, TR::Stalled, TR::ConvergedOnStep}, 1e-8},
      {1e150, {TR::Stalled, TR::IterationLimit, TR::IterationLimit}, 1e-15},
  };
  for (const Case& c : cases) {
    for (Method method : kMethods) {
      const IkOptions options = optionsFor(method);
      const std::string what = label(method) + " |p|=" + std::to_string(c.distance);
      const Eigen::Vector3d target(0.6 * c.distance, 0.8 * c.distance, 0);
      const IkResult result =
          solver.solve({IkTarget::atPosition(0, target)}, Eigen::Vector2d(0.3, 0.6), options);
      expectSane(arm, result, options, what);
      EXPECT_EQ(result.summary.reason, c.expected.of(method)) << what;
      EXPECT_FALSE(result.reached) << what;
      const double closest = c.distance - 1.8;
      EXPECT_GE(result.targets[0].positionError, closest * (1 - 1e-15)) << what;  // cannot beat the optimum
      EXPECT_LE(result.targets[0].positionError, closest + c.tolerance * c.distance) << what;
      // LM and SD land on the closed form: stretched (theta2 = 0) toward the target.
      if (method != Method::GaussNewton && c.distance < 1e100) {
        EXPECT_NEAR(result.targets[0].positionError, closest, 1e-8 * c.distance) << what;
        EXPECT_NEAR(wrap(result.dofs[0] + result.dofs[1]), std::atan2(0.8, 0.6), 1e-4) << what;
      }
    }
  }
}

TEST(NumericalEdgeCases, LampFarAndTinyTargets) {
  // The lamp's base translates freely, so every target is reachable; at 1e150 a length unit is
  // below the rounding of the coordinates, and LM stops on the step ~1e-14 relative away.
  const Skeleton lampSkeleton = lamp();
  IkSolver solver(lampSkeleton);
  const int head = lampSkeleton.effectorIndex("head");
  for (bool hardLimits : {true, false}) {
    for (Method method : kMethods) {
      const IkOptions options = optionsFor(method, hardLimits);
      for (double d : {1e6, 1e150, 1e-300}) {
        const std::string what = label(method, hardLimits) + " d=" + std::to_string(d);
        const IkResult result =
            solver.solve({IkTarget::atPosition(head, Eigen::Vector3d(d, d, 0))}, {}, options);
        expectSane(lampSkeleton, result, options, what);
        const bool lmAtHuge = method == Method::LevenbergMarquardt && d == 1e150;
        EXPECT_EQ(result.summary.reason, lmAtHuge ? TR::ConvergedOnStep : TR::ConvergedOnResidual) << what;
        EXPECT_EQ(result.reached, !lmAtHuge) << what;
        EXPECT_LE(result.targets[0].positionError, lmAtHuge ? 1e-13 * d : options.tolerance) << what;
      }
    }
  }
}

TEST(NumericalEdgeCases, HumanoidFarAndTinyTargets) {
  const Skeleton body = humanoid();
  IkSolver solver(body);
  const int hand = body.effectorIndex("left_hand");
  for (bool hardLimits : {true, false}) {
    for (Method method : kMethods) {
      IkOptions options = optionsFor(method, hardLimits);
      options.maxIterations = method == Method::SteepestDescent ? 500 : 100;
      for (double d : {1e6, 1e150, 1e-300}) {
        const std::string what = label(method, hardLimits) + " d=" + std::to_string(d);
        const IkResult result =
            solver.solve({IkTarget::atPosition(hand, Eigen::Vector3d(d, d, d))}, {}, options);
        expectSane(body, result, options, what);
        const bool lmAtHuge = method == Method::LevenbergMarquardt && d == 1e150;
        EXPECT_EQ(result.summary.reason, lmAtHuge ? TR::ConvergedOnStep : TR::ConvergedOnResidual) << what;
        EXPECT_LE(result.targets[0].positionError, lmAtHuge ? 1e-11 * d : options.tolerance) << what;
      }
    }
  }
}

TEST(NumericalEdgeCases, Arm7FarAndTinyTargets) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  const Expected far{TR::IterationLimit, TR::Stalled, TR::Stalled};
  const Expected huge{TR::Stalled, TR::IterationLimit, TR::IterationLimit};
  for (bool hardLimits : {true, false}) {
    for (Method method : kMethods) {
      const IkOptions options = optionsFor(method, hardLimits);
      const std::string what = label(method, hardLimits);
      for (double d : {1e6, 1e150}) {
        const IkResult result =
            solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(d, d, d))}, arm.restPose(), options);
        expectSane(arm, result, options, what);
        EXPECT_EQ(result.summary.reason, (d == 1e6 ? far : huge).of(method)) << what << " d=" << d;
        // The flange stays within 1.5 m of the origin, so the miss is |p| up to that.
        const double distance = std::sqrt(3.0) * d;
        EXPECT_NEAR(result.targets[0].positionError, distance, 1.5 + 1e-15 * distance) << what;
      }
      const IkResult tiny = solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(1e-300, 1e-300, 1e-300))},
                                         arm.restPose(), options);
      expectSane(arm, tiny, options, what);
      EXPECT_EQ(tiny.summary.reason, TR::ConvergedOnResidual) << what;
    }
  }
}

TEST(NumericalEdgeCases, TargetsBeyondOneE154OverflowTheCost) {
  // Regression. Before the fix (two-link, start (0.3, 0.6), target (1e200, 0)): LM stalled, GN
  // converged-on-step after one iteration with dofs ~1e200, SD numerical-failure; every one with
  // initialCost = finalCost = inf and targets[0].positionError = inf. Now |r|^2 overflowing at the
  // start is a numerical failure before any step, and the reported distance is finite.
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method);
    const IkResult result = solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(1e200, 0, 0))},
                                         Eigen::Vector2d(0.3, 0.6), options);
    expectSane(arm, result, options, label(method));
    EXPECT_EQ(result.summary.reason, TR::NumericalFailure) << label(method);
    EXPECT_EQ(result.summary.iterations, 0) << label(method);
    EXPECT_EQ(result.dofs, Eigen::Vector2d(0.3, 0.6)) << label(method);
    EXPECT_NEAR(result.targets[0].positionError / 1e200, 1.0, 1e-12) << label(method);
  }
}

// ---------------------------------------------------------------------------------------------
// Zero weights
// ---------------------------------------------------------------------------------------------

TEST(NumericalEdgeCases, ZeroWeightTargetsAreReportedNotSolved) {
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  const Eigen::VectorXd start = Eigen::Vector2d(0.3, 0.5);
  const Eigen::Vector3d c0(1.2, 0.4, 0), c1(0.8, 1.0, 0);
  const IkTarget ignored = IkTarget::atPosition(0, c0, 0.0);
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method);
    const std::string what = label(method);
    // Only zero-weight targets (and no other term): nothing to minimize, the start comes back.
    IkResult result = solver.solve({ignored, ignored}, start, options);
    expectSane(arm, result, options, what);
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << what;
    EXPECT_EQ(result.summary.iterations, 0) << what;
    EXPECT_EQ(result.summary.finalCost, 0.0) << what;
    EXPECT_EQ(result.dofs, start) << what;
    EXPECT_FALSE(result.reached) << what;  // the reports still measure the real distance
    EXPECT_DOUBLE_EQ(result.targets[1].positionError, (tipOf(arm, start) - c0).norm()) << what;
    EXPECT_EQ(result.constraintCount, 4) << what;
    // No targets at all: the same path, and trivially reached.
    result = solver.solve({}, start, options);
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << what;
    EXPECT_TRUE(result.reached) << what;
    EXPECT_EQ(result.dofs, start) << what;
    // A zero-weight target next to a real one: the real one is reached, the other only measured.
    result = solver.solve({ignored, IkTarget::atPosition(0, c1)}, start, options);
    expectSane(arm, result, options, what);
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << what;
    EXPECT_TRUE(result.targets[1].reached) << what;
    EXPECT_FALSE(result.reached) << what;
    EXPECT_NEAR(result.targets[0].positionError, (c1 - c0).norm(), 1e-5) << what;
    // A pose target whose orientation weight is 0 is a position target.
    IkTarget pose = IkTarget::atPose(
        0, c1, Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ())), 1.0, 0.0);
    result = solver.solve({pose}, start, options);
    expectSane(arm, result, options, what);
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << what;
    EXPECT_LE(result.targets[0].positionError, 1e-5) << what;
    EXPECT_GT(result.targets[0].orientationError, 0.1) << what;
  }
  // The humanoid: all-zero-weight returns the rest pose untouched.
  const Skeleton body = humanoid();
  IkSolver bodySolver(body);
  const IkResult result = bodySolver.solve(
      {IkTarget::atPosition(body.effectorIndex("left_hand"), Eigen::Vector3d(0.5, 1, 0.3), 0.0)}, {});
  EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual);
  EXPECT_EQ(result.dofs, body.restPose());
}

// ---------------------------------------------------------------------------------------------
// Step sizes
// ---------------------------------------------------------------------------------------------

TEST(NumericalEdgeCases, StepSizeOutsideZeroToTenIsAnError) {
  IkSolver solver(twoLinkArm({1.0, 0.8}));
  const std::vector<IkTarget> targets = {IkTarget::atPosition(0, Eigen::Vector3d(1.2, 0.4, 0))};
  FunctionProblem problem(1, 1, [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    r[0] = x[0] - 1;
    return true;
  });
  LeastSquaresSolver leastSquares;
  const std::pair<double, std::string> cases[] = {
      {0.0, "options.stepSize: must be positive (got 0)"},
      {-0.0, "options.stepSize: must be positive (got -0)"},
      {-1.0, "options.stepSize: must be positive (got -1)"},
      {std::numeric_limits<double>::quiet_NaN(), "options.stepSize: must be finite (got nan)"},
      {std::numeric_limits<double>::infinity(), "options.stepSize: must be finite (got inf)"},
      {std::nextafter(10.0, 11.0), "options.stepSize: must be at most 10 (got 10.000000000000002)"},
  };
  for (const auto& [step, message] : cases) {
    IkOptions options;
    options.stepSize = step;
    IkResult result;
    result.dofs = Eigen::Vector2d(7, 7);
    EXPECT_EQ(thrownMessage([&] { solver.solve(targets, {}, options, result); }), message) << step;
    EXPECT_EQ(result.dofs, Eigen::Vector2d(7, 7));  // nothing changed
    SolverOptions solverOptions;
    solverOptions.stepSize = step;
    Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 3.0);
    // IK and least squares validate the shared iteration settings with one function.
    EXPECT_EQ(thrownMessage([&] { leastSquares.solve(problem, x, solverOptions); }), message) << step;
    EXPECT_EQ(x[0], 3.0);
  }
  for (double step : {1e-300, 1e-12, 10.0}) {  // the extremes of the range are accepted
    IkOptions options;
    options.stepSize = step;
    EXPECT_EQ(thrownMessage([&] { solver.solve(targets, {}, options); }), "") << step;
  }
}

TEST(NumericalEdgeCases, TinyStepSizeBarelyMoves) {
  // stepSize 1e-12 scales GN and SD steps (LM ignores it). With stepTolerance 0 the step test
  // cannot fire, so GN and SD run out their budget, having moved ~budget * 1e-12.
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  const Skeleton lampSkeleton = lamp();
  for (const Skeleton* skeleton : {&arm, &lampSkeleton}) {
    IkSolver solver(*skeleton);
    const Eigen::VectorXd start =
        skeleton->dofCount() == 2 ? Eigen::VectorXd(Eigen::Vector2d(0.3, 0.5)) : skeleton->restPose();
    const Eigen::Vector3d goal =
        skeleton->dofCount() == 2 ? Eigen::Vector3d(1.2, 0.4, 0) : Eigen::Vector3d(0.5, 1.2, 0);
    for (bool lineSearch : {true, false}) {
      for (Method method : kMethods) {
        IkOptions options = optionsFor(method);
        options.maxIterations = 200;
        options.stepSize = 1e-12;
        options.stepTolerance = 0.0;
        options.lineSearch = lineSearch;
        const std::string what = skeleton->name() + " " + label(method) + (lineSearch ? " search" : " fixed");
        const IkResult result = solver.solve({IkTarget::atPosition(0, goal)}, start, options);
        expectSane(*skeleton, result, options, what);
        if (method == Method::LevenbergMarquardt) {
          EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << what;
          continue;
        }
        EXPECT_EQ(result.summary.reason, TR::IterationLimit) << what;
        EXPECT_EQ(result.summary.iterations, 200) << what;
        EXPECT_LE((result.dofs - start).norm(), 200 * 1e-12 * 10) << what;
        EXPECT_GT((result.dofs - start).norm(), 0.0) << what;
      }
    }
  }
}

TEST(NumericalEdgeCases, StepSizeTenWithAndWithoutLineSearch) {
  // Two-link angles are bounded in effect (FK is periodic), so a fixed step of 10 oscillates
  // without overflowing: iteration-limit with finite numbers. The line search tames it.
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  for (bool lineSearch : {true, false}) {
    for (Method method : kMethods) {
      IkOptions options = optionsFor(method);
      options.maxIterations = 200;
      options.stepSize = 10.0;
      options.lineSearch = lineSearch;
      const std::string what = label(method) + (lineSearch ? " search" : " fixed");
      const IkResult result = solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(1.2, 0.4, 0))},
                                           Eigen::Vector2d(0.3, 0.5), options);
      expectSane(arm, result, options, what);
      const bool diverges = !lineSearch && method != Method::LevenbergMarquardt;
      EXPECT_EQ(result.summary.reason, diverges ? TR::IterationLimit : TR::ConvergedOnResidual) << what;
      EXPECT_EQ(result.reached, !diverges) << what;
    }
  }
}

TEST(NumericalEdgeCases, DivergingFixedStepLeavesFiniteNumbers) {
  // Regression. Before the fix: the lamp (free base translation) with GN or SD, stepSize 10, lineSearch off,
  // 1000 iterations: after 167 iterations the dofs are ~1e154, |r|^2 has overflowed (finalCost = inf,
  // targets[0].positionError = inf) and x.norm() in the step test has too, so the reason is
  // converged-on-step. With stepTolerance 0 the solve goes on to numerical-failure (GN: 328
  // iterations, dofs ~1e307), still with inf cost and error. Expected: a non-converged reason
  // (numerical-failure) and the last iterate whose cost is finite.
  const Skeleton lampSkeleton = lamp();
  IkSolver solver(lampSkeleton);
  for (Method method : {Method::GaussNewton, Method::SteepestDescent}) {
    IkOptions options = optionsFor(method);
    options.maxIterations = 1000;
    options.stepSize = 10.0;
    options.lineSearch = false;
    const IkResult result =
        solver.solve({IkTarget::atPosition(lampSkeleton.effectorIndex("head"), Eigen::Vector3d(0.5, 1.2, 0))},
                     {}, options);
    expectSane(lampSkeleton, result, options, label(method));
    EXPECT_EQ(result.summary.reason, TR::NumericalFailure) << label(method);
  }
}

// ---------------------------------------------------------------------------------------------
// Locked DOFs
// ---------------------------------------------------------------------------------------------

Skeleton lockedTwoLink() { return testing::lockedTwoLink(0.4, -0.7); }

TEST(NumericalEdgeCases, AllDofsLockedReturnsImmediately) {
  const Skeleton skeleton = lockedTwoLink();
  IkSolver solver(skeleton);
  const Eigen::Vector3d goal(0.0, 2.0, 0.0);
  const double miss = (tipOf(skeleton, skeleton.restPose()) - goal).norm();
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method);
    // The start (1, 1) is clamped onto the locks; the projected gradient is then exactly zero.
    for (const Eigen::VectorXd& initial : {Eigen::VectorXd(), Eigen::VectorXd(Eigen::Vector2d(1.0, 1.0))}) {
      const IkResult result = solver.solve({IkTarget::atPosition(0, goal)}, initial, options);
      expectSane(skeleton, result, options, label(method));
      EXPECT_EQ(result.summary.reason, TR::ConvergedOnGradient) << label(method);
      EXPECT_EQ(result.summary.iterations, 0) << label(method);
      EXPECT_EQ(result.dofs, skeleton.restPose()) << label(method);
      EXPECT_EQ(result.freeDofCount, 0);
      EXPECT_FALSE(result.redundant);
      EXPECT_DOUBLE_EQ(result.targets[0].positionError, miss) << label(method);
    }
  }
}

TEST(NumericalEdgeCases, LockedDofsStayLockedWithoutHardLimits) {
  // Regression. Before the fix (lockedTwoLink(), target (0, 2)): LM converged-on-residual after 18 iterations
  // at dofs (1.574, -0.006); GN the same after 12; SD iteration-limit. Expected: the locks hold.
  const Skeleton skeleton = lockedTwoLink();
  IkSolver solver(skeleton);
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method, false);
    const IkResult result =
        solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(0.0, 2.0, 0.0))}, {}, options);
    EXPECT_EQ(result.dofs, skeleton.restPose()) << label(method, false);
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnGradient) << label(method, false);
  }
}

// ---------------------------------------------------------------------------------------------
// Conflicting, duplicated and orientation targets
// ---------------------------------------------------------------------------------------------

TEST(NumericalEdgeCases, ConflictingTargetsOnOneEffectorMeetAtTheWeightedMean) {
  // argmin_f w1 |f - c1|^2 + w2 |f - c2|^2 = (w1 c1 + w2 c2) / (w1 + w2) when that is reachable.
  struct Setup {
    Skeleton skeleton;
    int effector;
    Eigen::Vector3d c1, c2;
    Expected expected;
  };
  const Skeleton body = humanoid();
  const Setup setups[] = {
      {twoLinkArm({1.0, 0.8}),
       0,
       Eigen::Vector3d(1.2, 0.4, 0),
       Eigen::Vector3d(0.8, 1.0, 0),
       {TR::ConvergedOnStep, TR::ConvergedOnGradient, TR::ConvergedOnStep}},
      {body,
       body.effectorIndex("left_hand"),
       Eigen::Vector3d(0.5, 1, 0.3),
       Eigen::Vector3d(0.3, 1.2, 0.5),
       {TR::ConvergedOnStep, TR::ConvergedOnStep, TR::ConvergedOnStep}},
  };
  const double w1 = 1.0, w2 = 3.0;
  for (const Setup& setup : setups) {
    IkSolver solver(setup.skeleton);
    const Eigen::Vector3d mean = (w1 * setup.c1 + w2 * setup.c2) / (w1 + w2);
    const double minimum = w1 * (mean - setup.c1).squaredNorm() + w2 * (mean - setup.c2).squaredNorm();
    const Eigen::VectorXd start = setup.skeleton.dofCount() == 2 ? Eigen::VectorXd(Eigen::Vector2d(0.3, 0.5))
                                                                 : setup.skeleton.restPose();
    for (Method method : kMethods) {
      const IkOptions options = optionsFor(method);
      const std::string what = setup.skeleton.name() + " " + label(method);
      const IkResult result = solver.solve({IkTarget::atPosition(setup.effector, setup.c1, w1),
                                            IkTarget::atPosition(setup.effector, setup.c2, w2)},
                                           start, options);
      expectSane(setup.skeleton, result, options, what);
      EXPECT_EQ(result.summary.reason, setup.expected.of(method)) << what;
      EXPECT_FALSE(result.reached) << what;
      EXPECT_NEAR(result.summary.finalCost, minimum, 1e-8) << what;
      EXPECT_NEAR((tipOf(setup.skeleton, result.dofs, setup.effector) - mean).norm(), 0.0, 1e-4) << what;
      EXPECT_NEAR(result.targets[0].positionError, (mean - setup.c1).norm(), 1e-4) << what;
      EXPECT_NEAR(result.targets[1].positionError, (mean - setup.c2).norm(), 1e-4) << what;
    }
  }
}

TEST(NumericalEdgeCases, ConflictingTargetsOnTwoEffectors) {
  // Lamp foot pinned at the origin, head at (10, 0): the head is at most R = l0 + l1 + l2 + |p0|
  // from the foot, so the best compromise moves the stretched lamp halfway: each target is missed
  // by (10 - R) / 2 and the cost is (10 - R)^2 / 2. Without limits LM and SD find it; GN's near-
  // singular step (the stretched arm) makes its line search stall on the way.
  const Skeleton lampSkeleton = lamp();
  IkSolver solver(lampSkeleton);
  const double reach = 0.2 + 1.0 + 1.0 + std::sqrt(0.3 * 0.3 + 0.15 * 0.15);
  const double minimum = (10.0 - reach) * (10.0 - reach) / 2.0;
  const std::vector<IkTarget> targets = {
      IkTarget::atPosition(lampSkeleton.effectorIndex("foot"), Eigen::Vector3d::Zero()),
      IkTarget::atPosition(lampSkeleton.effectorIndex("head"), Eigen::Vector3d(10, 0, 0))};
  const Expected expected{TR::ConvergedOnStep, TR::Stalled, TR::ConvergedOnStep};
  for (bool hardLimits : {false, true}) {
    for (Method method : kMethods) {
      IkOptions options = optionsFor(method, hardLimits);
      options.maxIterations = method == Method::SteepestDescent ? 2000 : 200;
      const std::string what = label(method, hardLimits);
      const IkResult result = solver.solve(targets, {}, options);
      expectSane(lampSkeleton, result, options, what);
      EXPECT_EQ(result.summary.reason, expected.of(method)) << what;
      EXPECT_FALSE(result.reached) << what;
      EXPECT_GE(result.summary.finalCost, minimum * (1 - 1e-12)) << what;
      if (!hardLimits && method != Method::GaussNewton) {
        EXPECT_NEAR(result.summary.finalCost, minimum, 1e-8) << what;
        EXPECT_NEAR(result.targets[0].positionError, (10.0 - reach) / 2, 1e-6) << what;
        EXPECT_NEAR(result.targets[1].positionError, (10.0 - reach) / 2, 1e-6) << what;
      }
    }
  }
  // The humanoid's hands pulled 20 m apart: a slow compromise, but finite and within the limits.
  const Skeleton body = humanoid();
  IkSolver bodySolver(body);
  const std::vector<IkTarget> apart = {
      IkTarget::atPosition(body.effectorIndex("left_hand"), Eigen::Vector3d(10, 1, 0)),
      IkTarget::atPosition(body.effectorIndex("right_hand"), Eigen::Vector3d(-10, 1, 0))};
  const Expected bodyExpected{TR::IterationLimit, TR::Stalled, TR::IterationLimit};
  for (Method method : kMethods) {
    IkOptions options = optionsFor(method);
    options.maxIterations = method == Method::SteepestDescent ? 500 : 100;
    const IkResult result = bodySolver.solve(apart, {}, options);
    expectSane(body, result, options, label(method));
    EXPECT_EQ(result.summary.reason, bodyExpected.of(method)) << label(method);
    EXPECT_LT(result.summary.finalCost, result.summary.initialCost) << label(method);
    EXPECT_GT(result.targets[0].positionError, 9.0) << label(method);
  }
}

TEST(NumericalEdgeCases, DuplicatedTargetsActLikeOneTarget) {
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  const IkTarget target = IkTarget::atPosition(0, Eigen::Vector3d(1.2, 0.4, 0));
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method);
    const IkResult twice = solver.solve({target, target}, Eigen::Vector2d(0.3, 0.5), options);
    expectSane(arm, twice, options, label(method));
    EXPECT_EQ(twice.summary.reason, TR::ConvergedOnResidual) << label(method);
    EXPECT_TRUE(twice.reached) << label(method);
    EXPECT_EQ(twice.targets[0].positionError, twice.targets[1].positionError) << label(method);
    EXPECT_EQ(twice.constraintCount, 4);
    EXPECT_FALSE(twice.redundant);  // 2 free DOFs, 4 scalar constraints (dependent ones count too)
  }
}

TEST(NumericalEdgeCases, OrientationTargets) {
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  IkTarget angleOnly;
  angleOnly.constrainPosition = false;
  angleOnly.constrainOrientation = true;
  angleOnly.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method);
    const IkResult result = solver.solve({angleOnly}, Eigen::Vector2d(0.3, 0.5), options);
    expectSane(arm, result, options, label(method));
    EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << label(method);
    EXPECT_NEAR(result.dofs[0] + result.dofs[1], 1.0, 1e-5) << label(method);
    EXPECT_EQ(result.targets[0].positionError, 0.0);
    EXPECT_EQ(result.constraintCount, 1);
    EXPECT_TRUE(result.redundant);
  }
  // Arm7: -q is the same rotation as q, and a quaternion 9e-7 off unit length is accepted (the
  // limit is 1e-6) and normalized: all three solve alike.
  const Skeleton panda = pandaArm();
  IkSolver pandaSolver(panda);
  const KinematicState ready = forwardKinematics(panda, pandaReadyPose());
  const Eigen::Vector3d position = ready.effectors[0].translation;
  const Eigen::Quaterniond q(ready.effectors[0].rotation);
  Eigen::Quaterniond negated = q, scaled = q;
  negated.coeffs() *= -1.0;
  scaled.coeffs() *= 1.0 + 9e-7;
  for (Method method : kMethods) {
    const IkOptions options = optionsFor(method);
    const IkResult unit = pandaSolver.solve({IkTarget::atPose(0, position, q)}, panda.restPose(), options);
    expectSane(panda, unit, options, label(method));
    EXPECT_EQ(unit.summary.reason, TR::ConvergedOnResidual) << label(method);
    for (const Eigen::Quaterniond& variant : {negated, scaled}) {
      const IkResult other =
          pandaSolver.solve({IkTarget::atPose(0, position, variant)}, panda.restPose(), options);
      EXPECT_EQ(other.summary.reason, TR::ConvergedOnResidual) << label(method);
      EXPECT_EQ(other.summary.iterations, unit.summary.iterations) << label(method);
      EXPECT_LT((other.dofs - unit.dofs).norm(), 1e-12) << label(method);
    }
  }
  Eigen::Quaterniond doubled = q;
  doubled.coeffs() *= 2.0;
  const std::string prefix = "targets[0].orientation: must be a unit quaternion (norm 2";
  EXPECT_EQ(thrownMessage([&] {
              pandaSolver.solve({IkTarget::atPose(0, position, doubled)}, {});
            }).substr(0, prefix.size()),
            prefix);
}

TEST(NumericalEdgeCases, AlreadySolvedStartTakesNoIteration) {
  const Skeleton skeletons[] = {twoLinkArm({1.0, 0.8}), lamp(), pandaArm(), humanoid()};
  for (const Skeleton& skeleton : skeletons) {
    IkSolver solver(skeleton);
    const Eigen::VectorXd start = testing::midLimits(skeleton);
    const KinematicState state = forwardKinematics(skeleton, start);
    const IkTarget target = IkTarget::atPose(0, state.effectors[0].translation,
                                             Eigen::Quaterniond(state.effectors[0].rotation).normalized());
    for (Method method : kMethods) {
      const IkOptions options = optionsFor(method);
      const IkResult result = solver.solve({target}, start, options);
      expectSane(skeleton, result, options, skeleton.name() + " " + label(method));
      EXPECT_EQ(result.summary.reason, TR::ConvergedOnResidual) << skeleton.name();
      EXPECT_EQ(result.summary.iterations, 0) << skeleton.name();
      EXPECT_EQ(result.dofs, start) << skeleton.name();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Least squares
// ---------------------------------------------------------------------------------------------

FunctionProblem withJacobian(std::function<double(double)> residual,
                             std::function<double(double)> derivative) {
  return FunctionProblem(
      1, 1,
      [residual](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r[0] = residual(x[0]);
        return true;
      },
      [derivative](const Eigen::VectorXd& x, Eigen::MatrixXd& j) {
        j(0, 0) = derivative(x[0]);
        return true;
      });
}

SolverOptions solverOptionsFor(Method method, bool lineSearch) {
  SolverOptions options;
  options.method = method;
  options.lineSearch = lineSearch;
  return options;
}

std::string label(Method method, const char* lineSearch) {
  return std::string(ToString(method)) + lineSearch;
}

TEST(NumericalEdgeCases, LeastSquaresConstantResidualIsStationary) {
  // A zero Jacobian (analytic, or central differences of a constant) gives g = 0 at the start.
  FunctionProblem analytic(
      2, 2,
      [](const Eigen::VectorXd&, Eigen::VectorXd& r) {
        r << 3.0, -4.0;
        return true;
      },
      [](const Eigen::VectorXd&, Eigen::MatrixXd& j) {
        j.setZero();
        return true;
      });
  FunctionProblem numeric(2, 2, [](const Eigen::VectorXd&, Eigen::VectorXd& r) {
    r << 3.0, -4.0;
    return true;
  });
  LeastSquaresSolver solver;
  for (FunctionProblem* problem : {&analytic, &numeric}) {
    for (Method method : kMethods) {
      for (bool lineSearch : {true, false}) {
        const SolverOptions options = solverOptionsFor(method, lineSearch);
        Eigen::VectorXd x = Eigen::Vector2d(1, 2);
        const SolverSummary summary = solver.solve(*problem, x, options);
        expectSane(summary, x, options.maxIterations, ToString(method));
        EXPECT_EQ(summary.reason, TR::ConvergedOnGradient) << ToString(method);
        EXPECT_EQ(summary.iterations, 0);
        EXPECT_EQ(summary.finalCost, 25.0);
        EXPECT_EQ(summary.gradientNorm, 0.0);
        EXPECT_EQ(x, Eigen::Vector2d(1, 2));
      }
    }
  }
}

TEST(NumericalEdgeCases, LeastSquaresNanAtTheStart) {
  FunctionProblem problem(1, 1, [](const Eigen::VectorXd&, Eigen::VectorXd& r) {
    r[0] = std::numeric_limits<double>::quiet_NaN();
    return true;
  });
  LeastSquaresSolver solver;
  for (Method method : kMethods) {
    for (bool lineSearch : {true, false}) {
      Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
      const SolverSummary summary = solver.solve(problem, x, solverOptionsFor(method, lineSearch));
      expectSane(summary, x, 100, ToString(method));
      EXPECT_EQ(summary.reason, TR::NumericalFailure) << ToString(method);
      EXPECT_EQ(summary.iterations, 0);
      EXPECT_EQ(summary.residualEvaluations, 1);
      EXPECT_EQ(x[0], 1.0);
      EXPECT_EQ(summary.finalCost, 0.0);  // no finite cost exists: the summary keeps its zero
    }
  }
}

TEST(NumericalEdgeCases, LeastSquaresNanAfterAFewSteps) {
  // r = sqrt(4 - x) + 1 is NaN for x > 4; its infimum, 1, is at the edge x = 4 (where dr/dx is
  // infinite). From 0 the first full GN/SD step lands at 12: without line search that iterate
  // must be accepted, so the solve fails there and keeps x = 0; the line search and LM's step
  // rejection instead creep up to the edge.
  FunctionProblem problem = withJacobian([](double x) { return std::sqrt(4.0 - x) + 1.0; },
                                         [](double x) { return -0.5 / std::sqrt(4.0 - x); });
  LeastSquaresSolver solver;
  for (Method method : kMethods) {
    for (bool lineSearch : {true, false}) {
      const std::string what = label(method, lineSearch ? " search" : " fixed");
      Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
      const SolverOptions options = solverOptionsFor(method, lineSearch);
      const SolverSummary summary = solver.solve(problem, x, options);
      expectSane(summary, x, options.maxIterations, what);
      if (method == Method::LevenbergMarquardt) {
        EXPECT_EQ(summary.reason, TR::Stalled) << what;
      } else if (lineSearch) {
        EXPECT_EQ(summary.reason, TR::ConvergedOnStep) << what;
      } else {
        EXPECT_EQ(summary.reason, TR::NumericalFailure) << what;
        EXPECT_EQ(summary.iterations, 1) << what;
        EXPECT_EQ(x[0], 0.0) << what;
        EXPECT_EQ(summary.finalCost, 9.0) << what;
        continue;
      }
      EXPECT_LE(x[0], 4.0) << what;
      EXPECT_GT(x[0], 4.0 - 1e-9) << what;
      EXPECT_GE(summary.finalCost, 1.0) << what;
      EXPECT_LT(summary.finalCost, 1.0 + 1e-4) << what;
    }
  }
}

TEST(NumericalEdgeCases, LeastSquaresMinimumAtInfinity) {
  // r = exp(-x): the GN and SD step is -r / r' = +1 exactly, so x_k = k. The gradient r r' =
  // -exp(-2x) first drops below 1e-14 at x = 17 (exp(-34) = 1.7e-15 < 1e-14 < exp(-32)).
  FunctionProblem problem =
      withJacobian([](double x) { return std::exp(-x); }, [](double x) { return -std::exp(-x); });
  LeastSquaresSolver solver;
  for (Method method : kMethods) {
    for (bool lineSearch : {true, false}) {
      const std::string what = label(method, lineSearch ? " search" : " fixed");
      Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
      const SolverSummary summary = solver.solve(problem, x, solverOptionsFor(method, lineSearch));
      expectSane(summary, x, 100, what);
      EXPECT_EQ(summary.reason, TR::ConvergedOnGradient) << what;
      EXPECT_LE(summary.gradientNorm, 1e-14) << what;
      if (method != Method::LevenbergMarquardt) {
        EXPECT_EQ(x[0], 17.0) << what;
        EXPECT_EQ(summary.iterations, 17) << what;
      }
    }
  }
  // With every tolerance 0: GN keeps stepping by 1 until r^2 underflows to 0 at x = 373
  // (exp(-746) < 4.9e-324), which passes |r| <= 0; LM's damping keeps its steps short and it uses
  // the budget.
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton}) {
    SolverOptions options = solverOptionsFor(method, true);
    options.gradientTolerance = 0.0;
    options.residualTolerance = 0.0;
    options.maxIterations = 1000;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
    const SolverSummary summary = solver.solve(problem, x, options);
    expectSane(summary, x, 1000, ToString(method));
    if (method == Method::GaussNewton) {
      EXPECT_EQ(summary.reason, TR::ConvergedOnResidual);
      EXPECT_EQ(x[0], 373.0);
      EXPECT_EQ(summary.finalCost, 0.0);
    } else {
      EXPECT_EQ(summary.reason, TR::IterationLimit);
      EXPECT_EQ(summary.iterations, 1000);
      EXPECT_GT(x[0], 17.0);
    }
  }
}

TEST(NumericalEdgeCases, LeastSquaresSteepestDescentCurvatureUnderflow) {
  // Regression. Before the fix: r = exp(-x), SD, all tolerances 0, 1000 iterations: numerical-failure after
  // 126 iterations at x = 124.77 (r = 6.5e-55, every number finite): computeStep() returns false when the
  // curvature underflows and the solver then names it a numerical failure. Expected: a reason that does not
  // claim NaN or infinity (iteration-limit, or converged-on-residual as GN gets).
  FunctionProblem problem =
      withJacobian([](double x) { return std::exp(-x); }, [](double x) { return -std::exp(-x); });
  LeastSquaresSolver solver;
  SolverOptions options = solverOptionsFor(Method::SteepestDescent, true);
  options.gradientTolerance = 0.0;
  options.residualTolerance = 0.0;
  options.maxIterations = 1000;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  const SolverSummary summary = solver.solve(problem, x, options);
  // Now: the Cauchy step is computed along g / |g|_inf, so nothing underflows until |J g| is
  // genuinely below the smallest double, near x = 355, and that is reported as stalled.
  EXPECT_EQ(summary.reason, TR::Stalled);
  EXPECT_NEAR(x[0], 355.0, 1.0);
}

TEST(NumericalEdgeCases, LeastSquaresDivergingFixedStepIsNotConverged) {
  // Regression. Before the fix: r = x - 1 from 0, GN or SD, stepSize 10, lineSearch off, 1000 iterations:
  // each step multiplies the error by -9; after 162 iterations x = -3.9e154, finalCost = inf and the reason
  // is converged-on-step. Expected: numerical-failure (or iteration-limit) with finite numbers.
  FunctionProblem problem = withJacobian([](double x) { return x - 1.0; }, [](double) { return 1.0; });
  LeastSquaresSolver solver;
  for (Method method : {Method::GaussNewton, Method::SteepestDescent}) {
    SolverOptions options = solverOptionsFor(method, false);
    options.stepSize = 10.0;
    options.maxIterations = 1000;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
    const SolverSummary summary = solver.solve(problem, x, options);
    expectSane(summary, x, 1000, ToString(method));
    EXPECT_EQ(summary.reason, TR::NumericalFailure) << ToString(method);
    EXPECT_EQ(summary.iterations, 162) << ToString(method);
  }
}

TEST(NumericalEdgeCases, LeastSquaresFixedStepTwoOscillatesForever) {
  // stepSize 2 on a linear residual reflects the error exactly: x alternates 0, 2, 0, ... and the
  // cost stays 1, so the line search (which accepts equal cost) changes nothing: iteration-limit.
  FunctionProblem problem = withJacobian([](double x) { return x - 1.0; }, [](double) { return 1.0; });
  LeastSquaresSolver solver;
  for (Method method : {Method::GaussNewton, Method::SteepestDescent}) {
    for (bool lineSearch : {true, false}) {
      SolverOptions options = solverOptionsFor(method, lineSearch);
      options.stepSize = 2.0;
      Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
      const SolverSummary summary = solver.solve(problem, x, options);
      expectSane(summary, x, 100, ToString(method));
      EXPECT_EQ(summary.reason, TR::IterationLimit) << ToString(method);
      EXPECT_EQ(summary.iterations, 100);
      EXPECT_EQ(x[0], 0.0);  // an even number of reflections
      EXPECT_EQ(summary.finalCost, 1.0);
    }
  }
}

TEST(NumericalEdgeCases, LeastSquaresAlreadySolvedStart) {
  FunctionProblem problem = withJacobian([](double x) { return x - 1.0; }, [](double) { return 1.0; });
  LeastSquaresSolver solver;
  for (Method method : kMethods) {
    Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
    const SolverSummary summary = solver.solve(problem, x, solverOptionsFor(method, true));
    EXPECT_EQ(summary.reason, TR::ConvergedOnResidual) << ToString(method);
    EXPECT_EQ(summary.iterations, 0);
    EXPECT_EQ(summary.residualEvaluations, 1);
    EXPECT_EQ(summary.finalCost, 0.0);
    EXPECT_EQ(x[0], 1.0);
  }
}

}  // namespace
}  // namespace articulate
