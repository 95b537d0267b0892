// Numerical IK: success on every preset and method, the lecture's extra objectives, hard limits,
// unreachable targets, the residual Jacobian and bad input.

#include "articulate/problems/ik.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "articulate/error.h"
#include "articulate/presets/presets.h"
#include "articulate/solvers/analytic_ik.h"
#include "problems/ik_problem.h"
#include "test_support.h"

namespace articulate {
namespace {

using testing::midLimits;
using testing::randomPose;
using testing::thrownField;
using testing::uniform;

// Position targets produced by FK of random poses, so every one is reachable within limits.
std::vector<std::vector<IkTarget>> reachableTargets(const Skeleton& skeleton,
                                                    const std::vector<std::string>& effectors, int count,
                                                    std::uint64_t seed, bool withOrientation = false) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<IkTarget>> all;
  for (int k = 0; k < count; ++k) {
    const KinematicState state = forwardKinematics(skeleton, randomPose(skeleton, rng));
    std::vector<IkTarget> targets;
    for (const std::string& name : effectors) {
      const int e = skeleton.effectorIndex(name);
      const Frame& frame = state.effectors[static_cast<size_t>(e)];
      targets.push_back(withOrientation
                            ? IkTarget::atPose(e, frame.translation, Eigen::Quaterniond(frame.rotation))
                            : IkTarget::atPosition(e, frame.translation));
    }
    all.push_back(targets);
  }
  return all;
}

double successRate(IkSolver& solver, const std::vector<std::vector<IkTarget>>& cases,
                   const Eigen::VectorXd& start, const IkOptions& options) {
  int reached = 0;
  IkResult result;
  for (const std::vector<IkTarget>& targets : cases) {
    solver.solve(targets, start, options, result);
    EXPECT_TRUE(solver.skeleton().withinLimits(result.dofs));
    // The report must agree with an independent FK of the returned pose.
    const KinematicState state = forwardKinematics(solver.skeleton(), result.dofs);
    for (size_t i = 0; i < targets.size(); ++i) {
      const double error =
          (state.effectors[static_cast<size_t>(targets[i].effector)].translation - targets[i].position)
              .head(solver.skeleton().dimension())
              .norm();
      EXPECT_NEAR(result.targets[i].positionError, error, 1e-15);
    }
    reached += result.reached;
  }
  return static_cast<double>(reached) / static_cast<double>(cases.size());
}

TEST(IkTwoLink, EveryMethodReachesTheAnalyticTarget) {
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  IkSolver solver(arm);
  const auto cases = reachableTargets(arm, {"tip"}, 100, 7);
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton, Method::SteepestDescent}) {
    IkOptions options;
    options.method = method;
    options.maxIterations = method == Method::SteepestDescent ? 2000 : 100;
    const Eigen::VectorXd start = Eigen::Vector2d(0.3, 0.6);
    int agreeing = 0, reached = 0;
    IkResult result;
    for (const auto& targets : cases) {
      solver.solve(targets, start, options, result);
      if (!result.reached) continue;
      ++reached;
      // The numerical answer must be one of the two closed-form branches.
      const TwoLinkResult exact = solveTwoLink(1.0, 0.8, targets[0].position.x(), targets[0].position.y());
      for (size_t s = 0; s < exact.solutionCount; ++s) {
        const double d1 = std::remainder(result.dofs[0] - exact.solutions[s].theta1, 2 * M_PI);
        const double d2 = std::remainder(result.dofs[1] - exact.solutions[s].theta2, 2 * M_PI);
        // Angles are only as exact as the 1e-5 position tolerance allows near the workspace boundary.
        if (std::abs(d1) < 1e-2 && std::abs(d2) < 1e-2) ++agreeing;
      }
    }
    EXPECT_EQ(agreeing, reached) << ToString(method);
    // Steepest descent converges only linearly (it zigzags in narrow valleys), the lecture's reason to
    // prefer Gauss-Newton and Levenberg-Marquardt.
    EXPECT_GE(reached, method == Method::SteepestDescent ? 75 : 100) << ToString(method);
  }
}

TEST(IkTwoLink, UnreachableTargetStretchesTowardIt) {
  IkSolver solver(twoLinkArm({1.0, 0.8}));
  const IkResult result =
      solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(3.0, 4.0, 0.0))}, Eigen::Vector2d(0.1, 0.2));
  EXPECT_FALSE(result.reached);
  EXPECT_FALSE(result.targets[0].reached);
  EXPECT_TRUE(result.summary.converged()) << ToString(result.summary.reason);
  EXPECT_NEAR(result.targets[0].positionError, 5.0 - 1.8, 1e-8);
  // Out of reach the cost is flat to second order in the angles (the arm is stretched, a
  // singular pose), so a cost within 1e-8 pins them only to about 1e-4 rad.
  EXPECT_NEAR(std::remainder(result.dofs[0] - std::atan2(4.0, 3.0), 2 * M_PI), 0.0, 1e-4);
  EXPECT_NEAR(std::remainder(result.dofs[1], 2 * M_PI), 0.0, 1e-4);
  // One attempt: the target is beyond the summed link lengths, so no restart could reach it.
  EXPECT_EQ(result.attempts, 1);
  EXPECT_TRUE(result.dofs.allFinite());
}

TEST(IkTwoLink, TargetAtTheBaseWithEqualLinksNeverGivesNan) {
  IkSolver solver(twoLinkArm({1.0, 1.0}));
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton, Method::SteepestDescent}) {
    IkOptions options;
    options.method = method;
    options.maxIterations = 500;
    // Start straight (singular) and aim at the base: infinitely many solutions with theta2 = pi.
    const IkResult result =
        solver.solve({IkTarget::atPosition(0, Eigen::Vector3d::Zero())}, Eigen::Vector2d(0.0, 0.0), options);
    EXPECT_TRUE(result.dofs.allFinite()) << ToString(method);
  }
  const IkResult result =
      solver.solve({IkTarget::atPosition(0, Eigen::Vector3d::Zero())}, Eigen::Vector2d(0.2, 1.0));
  EXPECT_TRUE(result.reached);
  EXPECT_NEAR(std::abs(std::remainder(result.dofs[1], 2 * M_PI)), M_PI, 1e-4);
}

TEST(IkSuccess, LampHeadEveryMethod) {
  const Skeleton skeleton = lamp();
  IkSolver solver(skeleton);
  const auto cases = reachableTargets(skeleton, {"head"}, 200, 11);
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton, Method::SteepestDescent}) {
    IkOptions options;
    options.method = method;
    options.maxIterations = method == Method::SteepestDescent ? 3000 : 200;
    const double rate = successRate(solver, cases, skeleton.restPose(), options);
    EXPECT_GE(rate, method == Method::SteepestDescent ? 0.9 : 0.99) << ToString(method);
  }
}

TEST(IkSuccess, Arm7PositionTargetsFromMidLimits) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  const auto cases = reachableTargets(arm, {"flange"}, 300, 21);
  IkOptions options;
  options.restarts = 10;
  EXPECT_EQ(successRate(solver, cases, midLimits(arm), options), 1.0);  // LM solves every one
  options.method = Method::GaussNewton;
  EXPECT_GE(successRate(solver, cases, midLimits(arm), options), 0.97);
  options.method = Method::SteepestDescent;
  options.maxIterations = 2000;
  EXPECT_GE(successRate(solver, cases, midLimits(arm), options), 0.8);
}

TEST(IkSuccess, Arm7FullPoseWithRestarts) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  const auto cases = reachableTargets(arm, {"flange"}, 300, 33, true);
  IkOptions options;
  options.maxIterations = 20;
  options.restarts = 30;
  EXPECT_GE(successRate(solver, cases, midLimits(arm), options), 0.99);
}

// IkOptions::slideToStart: the slide comes after the restart that reached and is kept only when
// it still reaches and lies nearer the start, so every solve ends at least as near with it, the
// solves that restart end nearer on the whole, and without it they take fewer iterations. Solves
// that do not restart are the same bits either way.
TEST(IkSuccess, SlideToStartEndsRestartsNearerTheStart) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  const auto cases = reachableTargets(arm, {"flange"}, 200, 47, true);
  const Eigen::VectorXd start = midLimits(arm);
  IkOptions fast;
  fast.slideToStart = false;
  int restarted = 0;
  double slidDistance = 0.0, fastDistance = 0.0;
  long slidIterations = 0, fastIterations = 0;
  for (const auto& targets : cases) {
    const IkResult slid = solver.solve(targets, start);
    const IkResult unslid = solver.solve(targets, start, fast);
    ASSERT_TRUE(slid.reached);
    ASSERT_TRUE(unslid.reached);
    EXPECT_EQ(slid.attempts, unslid.attempts);
    const double a = (slid.dofs - start).norm(), b = (unslid.dofs - start).norm();
    EXPECT_LE(a, b + 1e-12);
    if (slid.attempts == 1) {
      EXPECT_EQ(slid.dofs, unslid.dofs);
      continue;
    }
    ++restarted;
    slidDistance += a;
    fastDistance += b;
    slidIterations += slid.totalIterations;
    fastIterations += unslid.totalIterations;
  }
  std::printf(
      "slideToStart: %d of %zu solves restarted; mean distance from the start %.3f slid, %.3f not; "
      "%ld iterations slid, %ld not\n",
      restarted, cases.size(), slidDistance / restarted, fastDistance / restarted, slidIterations,
      fastIterations);
  ASSERT_GE(restarted, 10);  // premise: a fair share of these poses needs a restart from mid-limits
  EXPECT_LT(slidDistance, 0.97 * fastDistance);
  EXPECT_LT(fastIterations, slidIterations);
}

TEST(IkSuccess, HumanoidFiveTargetsWarmStartEveryMethod) {
  const Skeleton body = humanoid();
  IkSolver solver(body);
  const std::vector<Eigen::VectorXd> examples = humanoidExamplePoses(body);
  const std::vector<std::string> names = {"head", "left_hand", "right_hand", "left_foot", "right_foot"};
  // Targets an interactive drag would produce: effectors of a nearby pose, warm start from the example.
  std::mt19937_64 rng(5);
  std::vector<std::pair<Eigen::VectorXd, std::vector<IkTarget>>> cases;
  for (const Eigen::VectorXd& example : examples) {
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd goal = example;
      for (int i = 0; i < goal.size(); ++i) goal[i] += uniform(rng, -0.15, 0.15);
      const KinematicState state = forwardKinematics(body, body.clampToLimits(goal));
      std::vector<IkTarget> targets;
      for (const std::string& name : names) {
        const int e = body.effectorIndex(name);
        targets.push_back(IkTarget::atPosition(e, state.effectors[static_cast<size_t>(e)].translation));
      }
      cases.emplace_back(example, targets);
    }
  }
  // Levenberg-Marquardt solves essentially all; Gauss-Newton (minimum-norm steps) nearly all; steepest
  // descent, linear at best, gets most within its larger iteration budget.
  const std::pair<Method, double> expectations[] = {
      {Method::LevenbergMarquardt, 0.98}, {Method::GaussNewton, 0.9}, {Method::SteepestDescent, 0.5}};
  for (const auto& [method, minimumRate] : expectations) {
    IkOptions options;
    options.method = method;
    options.maxIterations = method == Method::SteepestDescent ? 5000 : 100;
    // Steepest descent gets every third case: its 5000-iteration budget dominates the test's time,
    // which matters under the sanitizers.
    const size_t stride = method == Method::SteepestDescent ? 3 : 1;
    int reached = 0, tried = 0;
    for (size_t c = 0; c < cases.size(); c += stride, ++tried) {
      const auto& [start, targets] = cases[c];
      const IkResult result = solver.solve(targets, start, options);
      EXPECT_TRUE(body.withinLimits(result.dofs));
      EXPECT_TRUE(result.redundant);
      EXPECT_EQ(result.constraintCount, 15);
      reached += result.reached;
    }
    const double rate = static_cast<double>(reached) / static_cast<double>(tried);
    EXPECT_GE(rate, minimumRate) << ToString(method);
    std::cout << ToString(method) << " humanoid success " << rate << "\n";
  }
}

TEST(IkObjectives, MinimalChangeMovesTowardReference) {
  const Skeleton skeleton = lamp();
  IkSolver solver(skeleton);
  const Eigen::VectorXd reference = skeleton.restPose();
  const std::vector<IkTarget> targets = {
      IkTarget::atPosition(skeleton.effectorIndex("head"), Eigen::Vector3d(0.9, 1.1, 0.0))};
  double previousDistance = std::numeric_limits<double>::infinity();
  double previousError = -1.0;
  for (double lambda : {0.0, 1e-4, 1e-2, 1e-1, 1.0, 10.0}) {
    IkOptions options;
    options.regularization = lambda;
    options.reference = reference;
    options.maxIterations = 500;
    const IkResult result = solver.solve(targets, reference, options);
    const double distance = (result.dofs - reference).norm();
    EXPECT_LE(distance, previousDistance + 1e-9) << "lambda " << lambda;
    EXPECT_GE(result.targets[0].positionError, previousError - 1e-9) << "lambda " << lambda;
    previousDistance = distance;
    previousError = result.targets[0].positionError;
  }
  EXPECT_GT(previousError, 1e-3);  // a heavy pull leaves the target visibly unreached
}

TEST(IkObjectives, RegularizedOptimumIsStationary) {
  // At the minimum of |f - c|^2 + lambda |theta - theta0|^2 the gradient vanishes: check it by
  // central differences of the total cost, independent of the solver's own test.
  const Skeleton skeleton = lamp();
  IkSolver solver(skeleton);
  const int head = skeleton.effectorIndex("head");
  const Eigen::Vector3d goal(0.7, 1.3, 0.0);
  auto cost = [&](const Eigen::VectorXd& q) {
    const KinematicState state = forwardKinematics(skeleton, q);
    return (state.effectors[static_cast<size_t>(head)].translation - goal).squaredNorm() +
           0.05 * (q - skeleton.restPose()).squaredNorm();
  };
  // Run to a tight cost test, the gradient is zero to 1e-6; with the default cost test (a step
  // gaining less than 1e-4 of the cost ends the solve) it is within 1e-4.
  for (double costTolerance : {1e-12, IkOptions().costTolerance}) {
    IkOptions options;
    options.regularization = 0.05;
    options.maxIterations = 1000;
    options.costTolerance = costTolerance;
    const IkResult result = solver.solve({IkTarget::atPosition(head, goal)}, skeleton.restPose(), options);
    EXPECT_TRUE(result.summary.converged()) << ToString(result.summary.reason);
    for (int i = 0; i < skeleton.dofCount(); ++i) {
      Eigen::VectorXd plus = result.dofs, minus = result.dofs;
      plus[i] += 1e-6;
      minus[i] -= 1e-6;
      EXPECT_NEAR((cost(plus) - cost(minus)) / 2e-6, 0.0, costTolerance < 1e-6 ? 1e-6 : 1e-4)
          << "dof " << i << ", cost tolerance " << costTolerance;
    }
  }
}

TEST(IkObjectives, PosePriorPullsTowardExamples) {
  const Skeleton body = humanoid();
  IkSolver solver(body);
  const PosePrior prior = PosePrior::fit(humanoidExamplePoses(body));
  EXPECT_NEAR(prior.energy(prior.mean), 0.0, 1e-20);
  const int hand = body.effectorIndex("right_hand");
  const KinematicState rest = forwardKinematics(body, body.restPose());
  const Eigen::Vector3d goal =
      rest.effectors[static_cast<size_t>(hand)].translation + Eigen::Vector3d(0.1, 0.35, 0.3);
  IkOptions plain;
  plain.maxIterations = 300;
  IkOptions natural = plain;
  natural.naturalness.prior = &prior;
  natural.naturalness.priorWeight = 1e-3;
  const IkResult a = solver.solve({IkTarget::atPosition(hand, goal)}, body.restPose(), plain);
  const IkResult b = solver.solve({IkTarget::atPosition(hand, goal)}, body.restPose(), natural);
  EXPECT_TRUE(a.reached);
  EXPECT_LT(prior.energy(b.dofs), prior.energy(a.dofs));
  EXPECT_LT(b.targets[0].positionError, 0.01);
}

// The humanoid's fitted prior (nine examples over 53 DOFs) is a multiple of I (the variance floor)
// plus eight example directions: the IK problem hands the solver that low-rank form (its wide
// steps then factor 15 + 8 rows, not 53), and the form rebuilds the dense w W^T W. A prior whose
// variances all differ has no such form: the solver gets the dense matrix alone.
TEST(IkObjectives, FittedPriorReachesTheSolverInLowRankForm) {
  const Skeleton body = humanoid();
  const PosePrior prior = humanoidExamplePrior(body);
  detail::IkProblem problem(body);
  IkOptions options;
  options.naturalness.prior = &prior;
  options.naturalness.priorWeight = 1e-3;
  const std::vector<IkTarget> targets = {IkTarget::atPosition(0, Eigen::Vector3d::Zero())};
  problem.configure(targets, options);
  const LeastSquaresProblem::QuadraticHessian h = problem.quadraticHessian();
  const Eigen::MatrixXd dense = 1e-3 * prior.whitening.transpose() * prior.whitening;
  ASSERT_NE(h.dense, nullptr);
  EXPECT_LE((*h.dense - dense).cwiseAbs().maxCoeff(), 1e-14 * dense.cwiseAbs().maxCoeff());
  ASSERT_NE(h.lowRankBasis, nullptr);
  ASSERT_NE(h.lowRankScale, nullptr);
  EXPECT_EQ(h.lowRankBasis->cols(), 8);
  EXPECT_LT(h.lowRankScale->maxCoeff(), 0.0);
  EXPECT_NEAR(h.lowRankShift, 1e-3 / 0.05, 1e-12);  // weight / variance floor
  Eigen::MatrixXd rebuilt = *h.lowRankBasis * h.lowRankScale->asDiagonal() * h.lowRankBasis->transpose();
  rebuilt.diagonal().array() += h.lowRankShift;
  EXPECT_LE((rebuilt - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff());

  PosePrior spread;
  spread.mean = Eigen::VectorXd::Zero(body.dofCount());
  spread.whitening = Eigen::VectorXd::LinSpaced(body.dofCount(), 1.0, 3.0).asDiagonal();
  options.naturalness.prior = &spread;
  problem.configure(targets, options);
  EXPECT_NE(problem.quadraticHessian().dense, nullptr);
  EXPECT_EQ(problem.quadraticHessian().lowRankBasis, nullptr);
  EXPECT_EQ(problem.quadraticHessian().lowRankScale, nullptr);
}

// With soft terms, an attempt that leaves a target unreached is refined toward the closest reach
// (to a cost tolerance of 1e-12) only when the targets alone could not be reached from it: when
// they can (the stuck test's reach solve), the attempt is the soft terms' compromise and ends at
// the user's costTolerance. Without restarts there is no stuck test, so the refinement runs.
TEST(IkObjectives, SoftCompromiseEndsAtTheCostTolerance) {
  const Skeleton body = humanoid();
  const PosePrior prior = humanoidExamplePrior(body);
  IkSolver solver(body);
  IkOptions options = testing::humanSceneOptions(body, prior);
  const KinematicState rest = forwardKinematics(body, body.restPose());
  std::vector<IkTarget> targets;
  for (const char* name : {"head", "left_hand", "right_hand", "left_foot", "right_foot"}) {
    const int e = body.effectorIndex(name);
    const Eigen::Vector3d offset = name[0] == 'h'
                                       ? Eigen::Vector3d(0.05, -0.1, 0.05)
                                       : Eigen::Vector3d(0.15, 0.3, 0.2) * (name[0] == 'l' ? 1.0 : 0.5);
    targets.push_back(IkTarget::atPosition(e, rest.effectors[static_cast<size_t>(e)].translation + offset));
  }
  const IkResult compromise = solver.solve(targets, body.restPose(), options);
  options.restarts = 0;
  const IkResult refined = solver.solve(targets, body.restPose(), options);
  ASSERT_FALSE(compromise.reached);
  EXPECT_EQ(compromise.summary.reason, TerminationReason::ConvergedOnCost);
  EXPECT_LT(compromise.summary.iterations, refined.summary.iterations);
  // The refinement only polishes the last digits of the compromise.
  EXPECT_LE(compromise.summary.finalCost, refined.summary.finalCost * (1.0 + 1e-3));
}

TEST(IkObjectives, SoftLimitsKeepAwayFromTheEdge) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  const auto cases = reachableTargets(arm, {"flange"}, 30, 77);
  IkOptions soft;
  soft.naturalness.limitWeight = 1.0;
  soft.naturalness.limitMargin = 0.2;
  soft.maxIterations = 300;
  double plainIntrusion = 0.0, softIntrusion = 0.0;
  for (const auto& targets : cases) {
    const IkResult a = solver.solve(targets, midLimits(arm));
    const IkResult b = solver.solve(targets, midLimits(arm), soft);
    for (int i = 0; i < arm.dofCount(); ++i) {
      auto intrusion = [&](double q) {
        return std::max(0.0, arm.lowerLimits()[i] + 0.2 - q) +
               std::max(0.0, q - (arm.upperLimits()[i] - 0.2));
      };
      plainIntrusion += intrusion(a.dofs[i]);
      softIntrusion += intrusion(b.dofs[i]);
    }
  }
  ASSERT_GT(plainIntrusion, 0.0);  // else the comparison below would say nothing
  EXPECT_LT(softIntrusion, plainIntrusion);
}

// IkOptions::maxStepNorm bounds every step of an all-revolute arm (the norm over its angular DOFs
// is the whole step), and the arm still reaches; without the bound some first steps are longer.
TEST(IkTrustRadius, DefaultStepsOfAnArmSwingAtMostTheRadius) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  const auto cases = reachableTargets(arm, {"flange"}, 60, 404, true);
  IkOptions bounded, unbounded;
  bounded.recordHistory = unbounded.recordHistory = true;
  bounded.restarts = unbounded.restarts = 0;
  unbounded.maxStepNorm = std::numeric_limits<double>::infinity();
  auto longestStep = [&](const std::vector<IkTarget>& targets, const IkOptions& options, bool& reached) {
    const Eigen::VectorXd start = midLimits(arm);
    const IkResult result = solver.solve(targets, start, options);
    reached = result.reached;
    double most = 0.0;
    Eigen::VectorXd previous = start;
    for (const IterationRecord& record : result.summary.history) {
      most = std::max(most, (record.x - previous).norm());
      previous = record.x;
    }
    return most;
  };
  double longestUnbounded = 0.0;
  int reachedBounded = 0;
  for (const auto& targets : cases) {
    bool reached = false;
    longestUnbounded = std::max(longestUnbounded, longestStep(targets, unbounded, reached));
    EXPECT_LE(longestStep(targets, bounded, reached), bounded.maxStepNorm * (1 + 1e-12));
    reachedBounded += reached;
  }
  EXPECT_GT(longestUnbounded, bounded.maxStepNorm);
  EXPECT_GE(reachedBounded, 45);  // one attempt each, from mid-limits: ~80 % (restarts do the rest)
}

// Translations are outside the radius: the lamp's sliding base reaches a target 1000 units away
// in a few steps instead of crawling two units per step.
TEST(IkTrustRadius, TranslationsAreNotBounded) {
  const Skeleton skeleton = lamp();
  IkSolver solver(skeleton);
  const IkResult result =
      solver.solve({IkTarget::atPosition(skeleton.effectorIndex("head"), Eigen::Vector3d(1000, 1, 0))}, {});
  EXPECT_TRUE(result.reached);
  EXPECT_LE(result.totalIterations, 12);
}

TEST(IkLimits, HardLimitsHoldAtEveryIterate) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  IkOptions options;
  options.recordHistory = true;
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton, Method::SteepestDescent}) {
    options.method = method;
    // Far outside the workspace: the solver presses against the limits.
    const IkResult result =
        solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(2.0, -1.0, 0.2))}, midLimits(arm), options);
    ASSERT_FALSE(result.summary.history.empty());
    for (const IterationRecord& record : result.summary.history) EXPECT_TRUE(arm.withinLimits(record.x));
    EXPECT_TRUE(arm.withinLimits(result.dofs));
    EXPECT_FALSE(result.reached);
  }
}

TEST(IkLimits, LockedDofsStayPut) {
  IkSolver solver(testing::lockedTwoLink(0.4, 0.4));
  const IkResult result = solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(0.0, 2.0, 0.0))}, {});
  EXPECT_EQ(result.freeDofCount, 0);
  EXPECT_EQ(result.dofs, Eigen::Vector2d(0.4, 0.4));
  EXPECT_TRUE(result.summary.converged());
  EXPECT_FALSE(result.reached);
}

TEST(IkJacobian, FullResidualMatchesCentralDifferences) {
  std::mt19937_64 rng(3);
  {  // 3D: position and orientation targets with every extra term on the humanoid.
    const Skeleton body = humanoid();
    IkSolver solver(body);
    const PosePrior prior = PosePrior::fit(humanoidExamplePoses(body));
    IkOptions options;
    options.regularization = 0.3;
    options.naturalness.limitWeight = 2.0;
    options.naturalness.limitMargin = 0.5;
    options.naturalness.prior = &prior;
    options.naturalness.priorWeight = 0.1;
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd q = randomPose(body, rng);
      const Eigen::Quaterniond orientation(
          Eigen::AngleAxisd(uniform(rng, -2.0, 2.0), Eigen::Vector3d(1, 2, 3).normalized()));
      const std::vector<IkTarget> targets = {
          IkTarget::atPose(body.effectorIndex("left_hand"), Eigen::Vector3d(0.3, 1.2, 0.4), orientation, 2.0,
                           0.5),
          IkTarget::atPosition(body.effectorIndex("right_foot"), Eigen::Vector3d(-0.1, 0.0, 0.2)),
          IkTarget::atPose(body.effectorIndex("head"), Eigen::Vector3d(0.0, 1.7, 0.0),
                           orientation.inverse())};
      const JacobianCheck check = solver.checkJacobian(targets, q, options, 1e-6);
      EXPECT_TRUE(check.passed) << check.maxRelativeError << " at " << check.worstRow << ","
                                << check.worstColumn;
    }
  }
  {  // 2D: the lamp with a head orientation target.
    const Skeleton skeleton = lamp();
    IkSolver solver(skeleton);
    IkTarget target = IkTarget::atPose(skeleton.effectorIndex("head"), Eigen::Vector3d(0.5, 1.0, 0.0),
                                       Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ())));
    for (int k = 0; k < 10; ++k) {
      const JacobianCheck check = solver.checkJacobian({target}, randomPose(skeleton, rng), {}, 1e-6);
      EXPECT_TRUE(check.passed) << check.maxRelativeError;
      EXPECT_EQ(check.analytic.rows(), 3);  // x, y and the angle
    }
  }
}

TEST(IkJacobian, FiniteDifferenceModesSolveToo) {
  const Skeleton skeleton = lamp();
  IkSolver solver(skeleton);
  const auto cases = reachableTargets(skeleton, {"head"}, 50, 13);
  for (JacobianMode mode : {JacobianMode::ForwardDifference, JacobianMode::CentralDifference}) {
    IkOptions options;
    options.jacobian = mode;
    EXPECT_GE(successRate(solver, cases, skeleton.restPose(), options), 0.98) << ToString(mode);
  }
}

TEST(IkBehaviour, DeterministicAndWarmStartHelps) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  const auto cases = reachableTargets(arm, {"flange"}, 20, 99, true);
  IkOptions options;
  options.restarts = 5;
  for (const auto& targets : cases) {
    const IkResult a = solver.solve(targets, midLimits(arm), options);
    const IkResult b = solver.solve(targets, midLimits(arm), options);
    EXPECT_EQ(a.dofs, b.dofs);  // bit-identical
    EXPECT_EQ(a.summary.iterations, b.summary.iterations);
    if (!a.reached) continue;
    const IkResult warm = solver.solve(targets, a.dofs, options);  // already solved: no work left
    EXPECT_TRUE(warm.reached);
    EXPECT_LE(warm.totalIterations, 1);
  }
}

TEST(IkBehaviour, ZeroWeightTargetsAreReportedOnly) {
  const Skeleton arm = twoLinkArm();
  IkSolver solver(arm);
  const IkResult result =
      solver.solve({IkTarget::atPosition(0, Eigen::Vector3d(1.0, 1.0, 0.0), 0.0)}, Eigen::Vector2d(0.1, 0.2));
  EXPECT_EQ(result.summary.reason, TerminationReason::ConvergedOnResidual);
  EXPECT_EQ(result.dofs, Eigen::Vector2d(0.1, 0.2));
  EXPECT_GT(result.targets[0].positionError, 0.1);
  EXPECT_FALSE(result.targets[0].reached);
}

TEST(IkBehaviour, IterationsStopRuleRunsExactly) {
  const Skeleton skeleton = lamp();
  IkSolver solver(skeleton);
  IkOptions options;
  options.stopRule = StopRule::Iterations;
  options.maxIterations = 7;
  options.method = Method::GaussNewton;
  const IkResult result = solver.solve(
      {IkTarget::atPosition(skeleton.effectorIndex("head"), Eigen::Vector3d(0.5, 1.2, 0.0))}, {}, options);
  EXPECT_EQ(result.summary.iterations, 7);
  EXPECT_EQ(result.summary.reason, TerminationReason::IterationLimit);
}

TEST(IkErrors, BadInputNamesTheFieldAndChangesNothing) {
  const Skeleton arm = twoLinkArm();
  IkSolver solver(arm);
  const IkTarget good = IkTarget::atPosition(0, Eigen::Vector3d(1.0, 0.5, 0.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto fieldOf = [&](std::vector<IkTarget> targets, Eigen::VectorXd initial, IkOptions options) {
    return thrownField([&] { solver.solve(targets, initial, options); });
  };
  IkTarget t = good;
  t.effector = 3;
  EXPECT_EQ(fieldOf({good, t}, {}, {}), "targets[1].effector");
  t = good;
  t.position.x() = nan;
  EXPECT_EQ(fieldOf({t}, {}, {}), "targets[0].position[0]");
  t = good;
  t.weight = -1.0;
  EXPECT_EQ(fieldOf({t}, {}, {}), "targets[0].weight");
  t = good;
  t.weight = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fieldOf({t}, {}, {}), "targets[0].weight");
  t = IkTarget::atPose(0, Eigen::Vector3d(1, 0, 0), Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(fieldOf({t}, {}, {}), "targets[0].orientation");
  EXPECT_EQ(fieldOf({good}, Eigen::Vector3d(0, 0, 0), {}), "initial");
  EXPECT_EQ(fieldOf({good}, Eigen::Vector2d(0, nan), {}), "initial[1]");
  IkOptions o;
  o.maxIterations = 0;
  EXPECT_EQ(fieldOf({good}, {}, o), "options.maxIterations");
  o = {};
  o.tolerance = 0.0;
  EXPECT_EQ(fieldOf({good}, {}, o), "options.tolerance");
  o = {};
  o.stepSize = nan;
  EXPECT_EQ(fieldOf({good}, {}, o), "options.stepSize");
  o = {};
  o.regularization = -0.5;
  EXPECT_EQ(fieldOf({good}, {}, o), "options.regularization");
  o = {};
  o.reference = Eigen::VectorXd::Zero(5);
  EXPECT_EQ(fieldOf({good}, {}, o), "options.reference");
  o = {};
  o.restarts = -1;
  EXPECT_EQ(fieldOf({good}, {}, o), "options.restarts");
  o = {};
  o.naturalness.limitMargin = 0.0;
  EXPECT_EQ(fieldOf({good}, {}, o), "options.naturalness.limitMargin");
  const PosePrior wrongSize = PosePrior::fit({Eigen::Vector3d(0, 0, 0)});
  o = {};
  o.naturalness.prior = &wrongSize;
  EXPECT_EQ(fieldOf({good}, {}, o), "options.naturalness.prior");
  // The solver still works after every error.
  EXPECT_TRUE(solver.solve({good}, {}).reached);
}

TEST(IkErrors, PosePriorFitRejectsBadExamples) {
  EXPECT_THROW(PosePrior::fit({}), Error);
  try {
    PosePrior::fit({Eigen::Vector2d(0, 0), Eigen::Vector3d(0, 0, 0)});
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.field(), "poses[1]");
  }
  try {
    PosePrior::fit({Eigen::Vector2d(0, std::numeric_limits<double>::infinity())});
    FAIL();
  } catch (const Error& error) {
    EXPECT_EQ(error.field(), "poses[0][1]");
  }
}

TEST(IkErrors, PosePriorMatchesTheSampleCovariance) {
  // Two DOFs with known spread: g(theta) must equal (theta - mu)^T (S + floor I)^-1 (theta - mu).
  const std::vector<Eigen::VectorXd> poses = {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0),
                                              Eigen::Vector2d(0, 2), Eigen::Vector2d(0, -2)};
  const PosePrior prior = PosePrior::fit(poses, 0.5);
  EXPECT_NEAR(prior.mean.norm(), 0.0, 1e-15);
  const Eigen::Vector2d theta(0.3, -0.7);
  const double expected = 0.3 * 0.3 / (0.5 + 0.5) + 0.7 * 0.7 / (2.0 + 0.5);
  EXPECT_NEAR(prior.energy(theta), expected, 1e-14);
}

}  // namespace
}  // namespace articulate

namespace articulate {
namespace {

// On a chain of z revolutes (the Panda arm) the IK residual Jacobian reads its columns straight
// from the joint frames, without the motion table. The rows must equal, bit for bit, those the
// motion table gives (every position, orientation and look-at row, weights included), and central
// differences.
TEST(IkObjectives, DirectRevoluteColumnsEqualTheMotionTable) {
  const Skeleton arm = pandaArm();
  const int flange = arm.effectorIndex("flange");
  std::mt19937_64 rng(41);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const std::vector<IkTarget> targets = {
      IkTarget::atPose(flange, {0.3, -0.2, 0.5}, turn, 4.0, 0.25),
      IkTarget::lookAt(flange, {1.0, 1.0, 0.0}, Eigen::Vector3d(0, 1, 1), 0.5),
      IkTarget::atPosition(flange, {0.1, 0.4, 0.6}, 2.0)};  // each kind of arm row
  IkOptions options;
  options.naturalness.limitWeight = 0.1;  // soft-limit rows after the target rows
  detail::IkProblem direct(arm), general(arm);
  general.setForceMotionTable(true);
  direct.configure(targets, options);
  general.configure(targets, options);
  ASSERT_EQ(direct.residualCount(), general.residualCount());
  const int m = direct.residualCount(), n = arm.dofCount();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd dofs = randomPose(arm, rng);
    Eigen::VectorXd r1(m), r2(m);
    Eigen::MatrixXd j1(m, n), j2(m, n);
    ASSERT_TRUE(direct.evaluate(dofs, r1, &j1));
    ASSERT_TRUE(general.evaluate(dofs, r2, &j2));
    EXPECT_EQ(r1, r2);
    EXPECT_EQ(j1, j2) << "trial " << trial;
    EXPECT_TRUE(checkJacobian(direct, dofs).passed) << "trial " << trial;
  }
}

// report() reuses the frames of the last evaluation when it was at the same pose; its reports
// must equal, bit for bit, those of a problem that places the frames afresh: after an evaluation
// at the pose, after one elsewhere, and after a reconfiguration for targets on another branch
// (whose frames the partial pass before it did not place).
TEST(IkObjectives, ReportsFromTheLastEvaluationEqualFreshOnes) {
  const Skeleton body = humanoid();
  const int hand = body.effectorIndex("left_hand"), foot = body.effectorIndex("right_foot");
  std::mt19937_64 rng(43);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()));
  const std::vector<IkTarget> handTargets = {IkTarget::atPose(hand, {0.3, 1.2, 0.2}, turn)};
  const std::vector<IkTarget> footTargets = {IkTarget::atPosition(foot, {0.1, 0.0, 0.3})};
  const IkOptions options;
  detail::IkProblem reused(body);
  const int m = 6, n = body.dofCount();
  Eigen::VectorXd r(m);
  Eigen::MatrixXd jacobian(m, n);
  auto fresh = [&](const std::vector<IkTarget>& targets, const Eigen::VectorXd& dofs) {
    detail::IkProblem problem(body);
    problem.configure(targets, options);
    std::vector<TargetReport> reports;
    problem.report(dofs, reports);
    return reports;
  };
  auto expectEqual = [](const std::vector<TargetReport>& a, const std::vector<TargetReport>& b, int trial) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].positionError, b[i].positionError) << trial;
      EXPECT_EQ(a[i].orientationError, b[i].orientationError) << trial;
      EXPECT_EQ(a[i].reached, b[i].reached) << trial;
    }
  };
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd dofs = randomPose(body, rng), other = randomPose(body, rng);
    std::vector<TargetReport> reports;
    reused.configure(handTargets, options);
    ASSERT_TRUE(reused.evaluate(dofs, r, &jacobian));
    reused.report(dofs, reports);  // the frames of the evaluation
    expectEqual(reports, fresh(handTargets, dofs), trial);
    ASSERT_TRUE(reused.evaluate(other, r, &jacobian));
    reused.report(dofs, reports);  // an evaluation elsewhere: placed again
    expectEqual(reports, fresh(handTargets, dofs), trial);
    const Eigen::VectorXd third = randomPose(body, rng);
    ASSERT_TRUE(reused.evaluate(third, r, &jacobian));
    reused.configure(footTargets, options);  // the foot's branch was not placed at `third`
    reused.report(third, reports);
    expectEqual(reports, fresh(footTargets, third), trial);
    EXPECT_GT(reports[0].positionError, 0.0);
  }
}

}  // namespace
}  // namespace articulate
