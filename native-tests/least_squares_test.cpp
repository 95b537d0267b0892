// The generic least-squares solver: the lecture's linear system by every method and Jacobian mode,
// classic nonlinear test problems, the three stop rules, every termination reason, box constraints,
// the lecture's fixed-step update, history and counters, and option validation.

#include "articulate/solvers/least_squares.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "articulate/error.h"
#include "test_support.h"

namespace articulate {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using testing::thrownField;

// A FunctionProblem that counts the residual and Jacobian calls it receives.
struct Counted {
  int residualCalls = 0;
  int jacobianCalls = 0;
};

// The lecture's system 3x + 2y = 5, 4x - 5y = 6; solution (37/23, 2/23).
FunctionProblem lectureSystem(bool analytic, Counted* counter = nullptr) {
  FunctionProblem::Residuals residuals = [counter](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    if (counter != nullptr) ++counter->residualCalls;
    r[0] = 3 * x[0] + 2 * x[1] - 5;
    r[1] = 4 * x[0] - 5 * x[1] - 6;
    return true;
  };
  FunctionProblem::Jacobian jacobian;
  if (analytic) {
    jacobian = [counter](const Eigen::VectorXd&, Eigen::MatrixXd& j) {
      if (counter != nullptr) ++counter->jacobianCalls;
      j << 3, 2, 4, -5;
      return true;
    };
  }
  return FunctionProblem(2, 2, residuals, jacobian);
}
const Eigen::Vector2d kLectureSolution(37.0 / 23.0, 2.0 / 23.0);

// Rosenbrock as least squares: r = [10 (x2 - x1^2), 1 - x1].
FunctionProblem rosenbrock(bool analytic = true) {
  FunctionProblem::Jacobian jacobian;
  if (analytic) {
    jacobian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& j) {
      j << -20 * x[0], 10, -1, 0;
      return true;
    };
  }
  return FunctionProblem(
      2, 2,
      [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r[0] = 10 * (x[1] - x[0] * x[0]);
        r[1] = 1 - x[0];
        return true;
      },
      jacobian);
}

// Powell's singular function: the Jacobian is singular at the solution 0.
FunctionProblem powellSingular() {
  const double s5 = std::sqrt(5.0), s10 = std::sqrt(10.0);
  return FunctionProblem(
      4, 4,
      [=](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r[0] = x[0] + 10 * x[1];
        r[1] = s5 * (x[2] - x[3]);
        r[2] = (x[1] - 2 * x[2]) * (x[1] - 2 * x[2]);
        r[3] = s10 * (x[0] - x[3]) * (x[0] - x[3]);
        return true;
      },
      [=](const Eigen::VectorXd& x, Eigen::MatrixXd& j) {
        const double a = x[1] - 2 * x[2], b = x[0] - x[3];
        j << 1, 10, 0, 0,         //
            0, 0, s5, -s5,        //
            0, 2 * a, -4 * a, 0,  //
            2 * s10 * b, 0, 0, -2 * s10 * b;
        return true;
      });
}

// Beale: r_i = y_i - x1 (1 - x2^i), minimum 0 at (3, 0.5).
FunctionProblem beale() {
  return FunctionProblem(
      3, 2,
      [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        const double y[3] = {1.5, 2.25, 2.625};
        for (int i = 0; i < 3; ++i) r[i] = y[i] - x[0] * (1 - std::pow(x[1], i + 1));
        return true;
      },
      [](const Eigen::VectorXd& x, Eigen::MatrixXd& j) {
        for (int i = 0; i < 3; ++i) {
          j(i, 0) = -(1 - std::pow(x[1], i + 1));
          j(i, 1) = x[0] * (i + 1) * std::pow(x[1], i);
        }
        return true;
      });
}

// r = [x^2]: Gauss-Newton halves x each iteration, so step sizes are known exactly.
FunctionProblem halving() {
  return FunctionProblem(
      1, 1,
      [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r[0] = x[0] * x[0];
        return true;
      },
      [](const Eigen::VectorXd& x, Eigen::MatrixXd& j) {
        j(0, 0) = 2 * x[0];
        return true;
      });
}

// Inconsistent overdetermined linear system x + y = 1, x - y = 0, x + 2y = 3 (nonzero minimum).
FunctionProblem inconsistent() {
  return FunctionProblem(
      3, 2,
      [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r[0] = x[0] + x[1] - 1;
        r[1] = x[0] - x[1];
        r[2] = x[0] + 2 * x[1] - 3;
        return true;
      },
      [](const Eigen::VectorXd&, Eigen::MatrixXd& j) {
        j << 1, 1, 1, -1, 1, 2;
        return true;
      });
}
Eigen::Vector2d inconsistentSolution() {
  Eigen::Matrix<double, 3, 2> a;
  a << 1, 1, 1, -1, 1, 2;
  const Eigen::Vector3d b(1, 0, 3);
  return (a.transpose() * a).ldlt().solve(a.transpose() * b);
}

double costAt(LeastSquaresProblem& problem, const Eigen::VectorXd& x) {
  Eigen::VectorXd r(problem.residualCount());
  problem.evaluate(x, r, nullptr);
  return r.squaredNorm();
}

SolverOptions with(Method method) {
  SolverOptions options;
  options.method = method;
  return options;
}

// ---------------------------------------------------------------------------------------------

TEST(LeastSquaresLecture, EveryMethodSolvesTheLinearSystem) {
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton, Method::SteepestDescent}) {
    for (bool analytic : {true, false}) {
      FunctionProblem problem = lectureSystem(analytic);
      SolverOptions options = with(method);
      options.residualTolerance = 1e-12;
      options.maxIterations = 200;
      Eigen::VectorXd x = Eigen::Vector2d(0, 0);
      LeastSquaresSolver solver;
      const SolverSummary summary = solver.solve(problem, x, options);
      EXPECT_TRUE(summary.converged()) << ToString(method) << " " << ToString(summary.reason);
      EXPECT_NEAR(x[0], 37.0 / 23.0, 1e-10) << ToString(method) << " analytic " << analytic;
      EXPECT_NEAR(x[1], 2.0 / 23.0, 1e-10) << ToString(method) << " analytic " << analytic;
      EXPECT_DOUBLE_EQ(summary.initialCost, 25.0 + 36.0);
      EXPECT_LT(summary.finalCost, 1e-20);
      if (!analytic) {  // Automatic without a Jacobian means central differences: 1 + 2n calls each
        EXPECT_EQ(summary.residualEvaluations, 5 * summary.jacobianEvaluations);
      }
      if (method == Method::GaussNewton) {
        EXPECT_EQ(summary.iterations, analytic ? 1 : 2);
        if (analytic) {
          EXPECT_EQ(summary.reason, TerminationReason::ConvergedOnResidual);
        }
      }
    }
  }
}

TEST(LeastSquaresLecture, GaussNewtonConvergesInOneIterationWithExactJacobian) {
  FunctionProblem problem = lectureSystem(true);
  Eigen::VectorXd x = Eigen::Vector2d(-3, 7);
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x, with(Method::GaussNewton));
  EXPECT_EQ(summary.iterations, 1);
  EXPECT_EQ(summary.reason, TerminationReason::ConvergedOnResidual);
  EXPECT_LT((x - kLectureSolution).norm(), 1e-14);
}

TEST(LeastSquaresLecture, ForwardAndCentralDifferenceModes) {
  for (JacobianMode mode : {JacobianMode::ForwardDifference, JacobianMode::CentralDifference,
                            JacobianMode::Automatic, JacobianMode::Analytic}) {
    for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton}) {
      // Differences are used even when an analytic Jacobian exists.
      Counted counter;
      FunctionProblem problem = lectureSystem(true, &counter);
      SolverOptions options = with(method);
      options.jacobian = mode;
      options.residualTolerance = 1e-12;
      Eigen::VectorXd x = Eigen::Vector2d(1, 1);
      const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
      EXPECT_TRUE(summary.converged());
      EXPECT_LT((x - kLectureSolution).norm(), 1e-10) << ToString(mode);
      const bool analytic = mode == JacobianMode::Analytic || mode == JacobianMode::Automatic;
      EXPECT_EQ(counter.jacobianCalls, analytic ? summary.jacobianEvaluations : 0) << ToString(mode);
      EXPECT_EQ(counter.residualCalls, summary.residualEvaluations) << ToString(mode);
      const int perJacobian = mode == JacobianMode::ForwardDifference   ? 1 + 2
                              : mode == JacobianMode::CentralDifference ? 1 + 2 * 2
                                                                        : 1;
      // Every solver evaluation in these runs forms a Jacobian.
      EXPECT_EQ(summary.residualEvaluations, perJacobian * summary.jacobianEvaluations) << ToString(mode);
    }
  }
}

TEST(LeastSquaresLecture, FixedStepGaussNewtonIsTheLecturesUpdate) {
  // x_{k+1} = x_k + lambda dx with J dx = -r. For the linear system the error shrinks by exactly
  // (1 - lambda) per iteration.
  FunctionProblem problem = lectureSystem(true);
  SolverOptions options = with(Method::GaussNewton);
  options.stepSize = 0.5;
  options.lineSearch = false;
  options.stopRule = StopRule::Iterations;
  options.maxIterations = 10;
  options.recordHistory = true;
  const Eigen::Vector2d start(4, -2);
  Eigen::VectorXd x = start;
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
  ASSERT_EQ(summary.history.size(), 10u);
  for (size_t k = 0; k < 10; ++k) {
    const Eigen::Vector2d expected =
        kLectureSolution + std::pow(0.5, static_cast<double>(k + 1)) * (start - kLectureSolution);
    EXPECT_LT((summary.history[k].x - expected).norm(), 1e-13) << k;
    EXPECT_EQ(summary.history[k].damping, 0.5);
  }
}

TEST(LeastSquaresLecture, FixedStepFirstIterateMatchesHandComputation) {
  // Rosenbrock at (-1.2, 1): r = (-4.4, 2.2), J = [[24, 10], [-1, 0]], so J dx = -r gives
  // dx = (2.2, -4.84) and x1 = x0 + 0.5 dx = (-0.1, -1.42).
  FunctionProblem problem = rosenbrock();
  SolverOptions options = with(Method::GaussNewton);
  options.stepSize = 0.5;
  options.lineSearch = false;
  options.stopRule = StopRule::Iterations;
  options.maxIterations = 1;
  Eigen::VectorXd x = Eigen::Vector2d(-1.2, 1);
  SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
  EXPECT_EQ(summary.iterations, 1);
  // The normal equations square cond(J) (about 26 here), so a few ulps of |x| are lost.
  EXPECT_NEAR(x[0], -0.1, 1e-12);
  EXPECT_NEAR(x[1], -1.42, 1e-12);
  EXPECT_NEAR(summary.initialCost, 4.4 * 4.4 + 2.2 * 2.2, 1e-12);
  EXPECT_NEAR(summary.finalCost, costAt(problem, Eigen::Vector2d(-0.1, -1.42)), 1e-9);

  // Steepest descent: g = J^T r, alpha = |g|^2 / |J g|^2, x1 = x0 - lambda alpha g.
  const Eigen::Vector2d g(24 * -4.4 + -1 * 2.2, 10 * -4.4);
  const Eigen::Vector2d jg(24 * g[0] + 10 * g[1], -g[0]);
  const double alpha = g.squaredNorm() / jg.squaredNorm();
  options.method = Method::SteepestDescent;
  x = Eigen::Vector2d(-1.2, 1);
  summary = LeastSquaresSolver().solve(problem, x, options);
  EXPECT_NEAR(x[0], -1.2 - 0.5 * alpha * g[0], 1e-14);
  EXPECT_NEAR(x[1], 1.0 - 0.5 * alpha * g[1], 1e-14);
}

// ---------------------------------------------------------------------------------------------
// Nonlinear test problems.

TEST(LeastSquaresNonlinear, RosenbrockByLevenbergMarquardtAndGaussNewton) {
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton}) {
    for (bool analytic : {true, false}) {
      FunctionProblem problem = rosenbrock(analytic);
      Eigen::VectorXd x = Eigen::Vector2d(-1.2, 1);
      SolverOptions options = with(method);
      options.recordHistory = true;
      const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
      EXPECT_TRUE(summary.converged()) << ToString(method) << " " << ToString(summary.reason);
      EXPECT_LT((x - Eigen::Vector2d(1, 1)).norm(), 1e-9) << ToString(method);
      EXPECT_NEAR(summary.initialCost, 24.2, 1e-12);
      // The line search never accepts an increase.
      double previous = summary.initialCost;
      for (const IterationRecord& record : summary.history) {
        EXPECT_LE(record.cost, previous);
        previous = record.cost;
      }
    }
  }
}

// maxStepNorm is a trust radius: no step tried is longer, in the scaled norm it names; the solve
// still reaches the minimum. Without it the first steps from (-1.2, 1) are longer, so the bound is
// what holds them.
TEST(LeastSquaresTrustRadius, StepsStayWithinTheRadiusAndStillConverge) {
  FunctionProblem problem = rosenbrock();
  SolverOptions options = with(Method::LevenbergMarquardt);
  options.recordHistory = true;
  options.maxIterations = 500;
  auto longest = [](const SolverSummary& summary, const Eigen::VectorXd& start,
                    const Eigen::Vector2d& scale) {
    double most = 0.0;
    Eigen::VectorXd previous = start;
    for (const IterationRecord& record : summary.history) {
      most = std::max(most, (record.x - previous).cwiseProduct(scale).norm());
      previous = record.x;
    }
    return most;
  };
  const Eigen::VectorXd start = Eigen::Vector2d(-1.2, 1);
  Eigen::VectorXd free = start;
  const SolverSummary unbounded = LeastSquaresSolver().solve(problem, free, options);
  const double radius = 0.25;
  ASSERT_GT(longest(unbounded, start, Eigen::Vector2d(1, 1)), radius);
  for (const Eigen::Vector2d& scale : {Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 2)}) {
    options.maxStepNorm = radius;
    options.stepNormScale = scale;
    Eigen::VectorXd x = start;
    const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
    EXPECT_TRUE(summary.converged()) << scale.transpose() << " " << ToString(summary.reason);
    EXPECT_LT((x - Eigen::Vector2d(1, 1)).norm(), 1e-9) << scale.transpose();
    EXPECT_LE(longest(summary, start, scale), radius * (1 + 1e-12)) << scale.transpose();
  }
  // An empty scale is all ones.
  options.stepNormScale.resize(0);
  Eigen::VectorXd x = start;
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
  EXPECT_LE(longest(summary, start, Eigen::Vector2d(1, 1)), radius * (1 + 1e-12));
}

// r = x1 + x2 - 2 (one residual, two parameters: the wide case, whose constrained step goes through
// the Woodbury form of its metric) under x1 <= 0.5. The first LM step is the exact minimizer of
// 1/2 dx^T M dx + g^T dx, M = J^T J + (mu + guard) I, with dx1 = 0.5 active: dx2 = 1.5 / (1 + mu +
// guard). With a dense quadratic term x^T H x (the n x n path) M gains H.
// The trust radius' extra damping belongs to one LM iteration: a solver whose last LM iteration
// was held by the radius gives a later Gauss-Newton solve exactly what a fresh solver gives.
TEST(LeastSquaresTrustRadius, NothingOfItLeaksIntoTheNextSolve) {
  FunctionProblem problem = rosenbrock();
  LeastSquaresSolver reused;
  SolverOptions lm = with(Method::LevenbergMarquardt);
  lm.maxStepNorm = 1e-3;
  lm.maxIterations = 1;  // ends inside an iteration whose step the radius held
  Eigen::VectorXd x = Eigen::Vector2d(-1.2, 1);
  reused.solve(problem, x, lm);
  const SolverOptions gn = with(Method::GaussNewton);
  Eigen::VectorXd a = Eigen::Vector2d(-1.2, 1), b = a;
  const SolverSummary afterLm = reused.solve(problem, a, gn);
  const SolverSummary fresh = LeastSquaresSolver().solve(problem, b, gn);
  EXPECT_EQ(a, b);
  EXPECT_EQ(afterLm.iterations, fresh.iterations);
  EXPECT_EQ(afterLm.finalCost, fresh.finalCost);
}

TEST(LeastSquaresInequalities, ConstrainedStepOfAWideProblemIsTheExactMinimizer) {
  struct Wide : LeastSquaresProblem {
    Eigen::Matrix2d dense = Eigen::Matrix2d::Zero();
    int residualCount() const override { return 1; }
    int parameterCount() const override { return 2; }
    bool hasAnalyticJacobian() const override { return true; }
    bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) override {
      r[0] = x[0] + x[1] - 2.0;
      if (jacobian != nullptr) *jacobian = Eigen::RowVector2d(1.0, 1.0);
      return true;
    }
    int inequalityCount() const override { return 1; }
    void evaluateInequalities(const Eigen::VectorXd& x, Eigen::VectorXd& values,
                              Eigen::MatrixXd* jacobian) override {
      values[0] = 0.5 - x[0];
      if (jacobian != nullptr) *jacobian = Eigen::RowVector2d(-1.0, 0.0);
    }
    bool hasQuadraticTerm() const override { return dense(0, 0) > 0.0; }
    QuadraticHessian quadraticHessian() const override {
      QuadraticHessian h;
      h.dense = &denseX;
      return h;
    }
    double quadraticCost(const Eigen::VectorXd& x, Eigen::VectorXd* halfGradient) const override {
      if (halfGradient != nullptr) *halfGradient = dense * x;
      return x.dot(dense * x);
    }
    Eigen::MatrixXd denseX;
  };
  for (double h : {0.0, 0.25}) {
    Wide problem;
    problem.dense = h * Eigen::Matrix2d::Identity();
    problem.denseX = problem.dense;
    SolverOptions options = with(Method::LevenbergMarquardt);
    options.recordHistory = true;
    Eigen::VectorXd x = Eigen::Vector2d::Zero();
    const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
    ASSERT_FALSE(summary.history.empty());
    // mu = initialDampingScale * max(1, max diag(J^T J)) = initialDampingScale; the metric's 1e-9
    // guard moves the step by ~1e-9 relative (the free step it starts from is computed without it).
    const double damping = options.initialDampingScale;
    // The model's gradient in dx2 with dx1 = 0.5 at x = 0: (dx1 + dx2 - 2) + (h + damping) dx2 = 0.
    const double expected = 1.5 / (1.0 + damping + h);
    EXPECT_NEAR(summary.history[0].x[0], 0.5, 1e-15) << h;
    EXPECT_NEAR(summary.history[0].x[1], expected, 1e-8) << h;
    // Converged onto the constraint: x1 = 0.5, x1 + x2 = 2.
    EXPECT_NEAR(x[0], 0.5, 1e-12) << h;
    if (h == 0.0) {
      EXPECT_NEAR(x[1], 1.5, 1e-9);
    }
  }
}

TEST(LeastSquaresNonlinear, PowellSingularByLevenbergMarquardt) {
  FunctionProblem problem = powellSingular();
  Eigen::VectorXd x = Eigen::Vector4d(3, -1, 0, 1);
  SolverOptions options;
  options.maxIterations = 500;
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
  EXPECT_TRUE(summary.converged()) << ToString(summary.reason) << " " << summary.iterations << " cost "
                                   << summary.finalCost;
  EXPECT_NEAR(summary.initialCost, 215.0, 1e-12);
  // It stops on the gradient test (|J^T r| <= 1e-14) with F ~ 4e-20: the singular Jacobian makes F
  // and J^T r vanish together.
  EXPECT_LT(summary.finalCost, 1e-19);
  EXPECT_LT(x.norm(), 1e-4);  // the singular Jacobian makes x converge only like sqrt of the cost
  EXPECT_DOUBLE_EQ(summary.finalCost, costAt(problem, x));
}

TEST(LeastSquaresNonlinear, BealeByLevenbergMarquardt) {
  FunctionProblem problem = beale();
  Eigen::VectorXd x = Eigen::Vector2d(1, 1);
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x);
  EXPECT_TRUE(summary.converged()) << ToString(summary.reason);
  EXPECT_LT((x - Eigen::Vector2d(3, 0.5)).norm(), 1e-8);
}

TEST(LeastSquaresNonlinear, UnderdeterminedUsesMinimumNormLikeStep) {
  // One residual, three parameters (m < n): LM's dual system, GN's minimum-norm solve.
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton}) {
    FunctionProblem problem(
        1, 3,
        [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
          r[0] = x[0] + 2 * x[1] - x[2] - 4;
          return true;
        },
        [](const Eigen::VectorXd&, Eigen::MatrixXd& j) {
          j << 1, 2, -1;
          return true;
        });
    Eigen::VectorXd x = Eigen::Vector3d::Zero();
    const SolverSummary summary = LeastSquaresSolver().solve(problem, x, with(method));
    EXPECT_EQ(summary.reason, TerminationReason::ConvergedOnResidual) << ToString(method);
    // From 0 the step stays in the row space of J: x = 4 (1, 2, -1) / 6.
    EXPECT_LT((x - Eigen::Vector3d(4, 8, -4) / 6.0).norm(), 1e-9) << ToString(method);
  }
}

// ---------------------------------------------------------------------------------------------
// Stop rules and termination reasons.

TEST(LeastSquaresStop, IterationsRunsExactlyMaxIterations) {
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton, Method::SteepestDescent}) {
    FunctionProblem problem = rosenbrock();
    SolverOptions options = with(method);
    options.stopRule = StopRule::Iterations;
    options.maxIterations = 5;
    options.recordHistory = true;
    Eigen::VectorXd x = Eigen::Vector2d(-1.2, 1);
    const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
    EXPECT_EQ(summary.iterations, 5) << ToString(method);
    EXPECT_EQ(summary.history.size(), 5u) << ToString(method);
    EXPECT_EQ(summary.reason, TerminationReason::IterationLimit) << ToString(method);
    for (size_t k = 0; k < summary.history.size(); ++k)
      EXPECT_EQ(summary.history[k].iteration, static_cast<int>(k + 1));
    EXPECT_EQ(summary.history.back().x, x);
  }
  // Convergence is not tested: Gauss-Newton on the linear system keeps iterating after hitting it.
  FunctionProblem linear = lectureSystem(true);
  SolverOptions options = with(Method::GaussNewton);
  options.stopRule = StopRule::Iterations;
  options.maxIterations = 3;
  Eigen::VectorXd x = Eigen::Vector2d(0, 0);
  const SolverSummary summary = LeastSquaresSolver().solve(linear, x, options);
  EXPECT_EQ(summary.iterations, 3);
  EXPECT_EQ(summary.reason, TerminationReason::IterationLimit);
  EXPECT_LT((x - kLectureSolution).norm(), 1e-14);
}

TEST(LeastSquaresStop, ChangeStopsOnStepAndEitherAtTheEarlier) {
  // r = x^2 from 1: Gauss-Newton gives x_k = 2^-k and |dx_k| = 2^-k. With stepTolerance 0.1 the test
  // |dx| <= 0.1 (|x| + 0.1) first holds at k = 7 (0.9 * 2^-k <= 0.01).
  SolverOptions options = with(Method::GaussNewton);
  options.residualTolerance = 0.0;
  options.gradientTolerance = 0.0;
  options.stepTolerance = 0.1;
  options.recordHistory = true;
  const auto run = [&](StopRule rule, int maxIterations) {
    FunctionProblem problem = halving();
    SolverOptions o = options;
    o.stopRule = rule;
    o.maxIterations = maxIterations;
    Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
    SolverSummary summary = LeastSquaresSolver().solve(problem, x, o);
    EXPECT_NEAR(x[0], std::pow(0.5, summary.iterations), 1e-15);
    return summary;
  };
  const SolverSummary change = run(StopRule::Change, 3);  // maxIterations is ignored by Change
  EXPECT_EQ(change.reason, TerminationReason::ConvergedOnStep);
  EXPECT_EQ(change.iterations, 7);
  for (size_t k = 0; k < change.history.size(); ++k)
    EXPECT_NEAR(change.history[k].stepNorm, std::pow(0.5, static_cast<double>(k + 1)), 1e-15);
  const SolverSummary early = run(StopRule::Either, 4);
  EXPECT_EQ(early.reason, TerminationReason::IterationLimit);
  EXPECT_EQ(early.iterations, 4);
  const SolverSummary late = run(StopRule::Either, 20);
  EXPECT_EQ(late.reason, TerminationReason::ConvergedOnStep);
  EXPECT_EQ(late.iterations, 7);
  const SolverSummary fixed = run(StopRule::Iterations, 12);
  EXPECT_EQ(fixed.reason, TerminationReason::IterationLimit);
  EXPECT_EQ(fixed.iterations, 12);
  EXPECT_EQ(fixed.history.size(), 12u);
}

TEST(LeastSquaresStop, ConvergedOnGradientForNonzeroMinimum) {
  for (Method method : {Method::GaussNewton, Method::LevenbergMarquardt}) {
    FunctionProblem problem = inconsistent();
    SolverOptions options = with(method);
    options.gradientTolerance = 1e-10;
    Eigen::VectorXd x = Eigen::Vector2d(5, 5);
    const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
    EXPECT_EQ(summary.reason, TerminationReason::ConvergedOnGradient) << ToString(method);
    EXPECT_LE(summary.gradientNorm, 1e-10);
    EXPECT_LT((x - inconsistentSolution()).norm(), 1e-9);
    EXPECT_GT(summary.finalCost, 0.1);  // the minimum is not zero
    if (method == Method::GaussNewton) {
      EXPECT_EQ(summary.iterations, 1);
    }
  }
}

TEST(LeastSquaresStop, ConvergedOnStepByLevenbergMarquardt) {
  FunctionProblem problem = halving();
  SolverOptions options;
  options.residualTolerance = 0.0;
  options.gradientTolerance = 0.0;
  options.stepTolerance = 1e-3;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
  EXPECT_EQ(summary.reason, TerminationReason::ConvergedOnStep);
  EXPECT_LT(std::abs(x[0]), 0.1);
  EXPECT_GT(std::abs(x[0]), 0.0);
}

TEST(LeastSquaresStop, StalledWhenTheJacobianIsWrong) {
  // r = x - 2 with the sign of the Jacobian flipped: every step goes uphill.
  const auto wrong = [] {
    return FunctionProblem(
        1, 1,
        [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
          r[0] = x[0] - 2;
          return true;
        },
        [](const Eigen::VectorXd&, Eigen::MatrixXd& j) {
          j(0, 0) = -1;
          return true;
        });
  };
  {
    FunctionProblem problem = wrong();
    SolverOptions options;
    options.stepTolerance = 0.0;  // otherwise the ever-smaller damped steps count as converged
    options.recordHistory = true;
    Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.0);
    const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
    EXPECT_EQ(summary.reason, TerminationReason::Stalled);
    EXPECT_EQ(x[0], 0.0);
    EXPECT_EQ(summary.finalCost, 4.0);
    EXPECT_LT(summary.iterations, options.maxIterations);
    ASSERT_FALSE(summary.history.empty());
    double damping = 0.0;
    for (const IterationRecord& record : summary.history) {
      EXPECT_FALSE(record.accepted);
      EXPECT_EQ(record.stepNorm, 0.0);
      EXPECT_EQ(record.cost, 4.0);
      EXPECT_GT(record.damping, damping);  // damping grows on every rejection
      damping = record.damping;
    }
    EXPECT_GT(damping, options.maxDamping);
  }
  {
    FunctionProblem problem = wrong();
    SolverOptions options = with(Method::GaussNewton);
    Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.0);
    const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
    EXPECT_EQ(summary.reason, TerminationReason::Stalled);
    EXPECT_EQ(summary.iterations, 1);
    EXPECT_EQ(x[0], 0.0);
    // One evaluation at the start plus 1 + maxLineSearchHalvings trial steps.
    EXPECT_EQ(summary.residualEvaluations, 1 + 1 + options.maxLineSearchHalvings);
  }
}

TEST(LeastSquaresStop, NumericalFailure) {
  // Residual NaN at the start: x unchanged.
  FunctionProblem nanStart(1, 2, [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    r[0] = std::sqrt(x[0]) + x[1];
    return true;
  });
  Eigen::VectorXd x = Eigen::Vector2d(-1, 3);
  SolverSummary summary = LeastSquaresSolver().solve(nanStart, x);
  EXPECT_EQ(summary.reason, TerminationReason::NumericalFailure);
  EXPECT_EQ(x, Eigen::Vector2d(-1, 3));
  EXPECT_FALSE(summary.converged());

  // Fixed-step Gauss-Newton on r = log(x) from 3 jumps to x < 0 where the residual is NaN; x keeps
  // the last finite iterate.
  FunctionProblem log(
      1, 1,
      [](const Eigen::VectorXd& v, Eigen::VectorXd& r) {
        r[0] = std::log(v[0]);
        return true;
      },
      [](const Eigen::VectorXd& v, Eigen::MatrixXd& j) {
        j(0, 0) = 1.0 / v[0];
        return true;
      });
  SolverOptions options = with(Method::GaussNewton);
  options.lineSearch = false;
  x = Eigen::VectorXd::Constant(1, 3.0);
  summary = LeastSquaresSolver().solve(log, x, options);
  EXPECT_EQ(summary.reason, TerminationReason::NumericalFailure);
  EXPECT_EQ(x[0], 3.0);
  EXPECT_NEAR(summary.finalCost, std::log(3.0) * std::log(3.0), 1e-15);
  // With the line search on, the same problem converges to 1.
  options.lineSearch = true;
  summary = LeastSquaresSolver().solve(log, x, options);
  EXPECT_TRUE(summary.converged()) << ToString(summary.reason);
  EXPECT_NEAR(x[0], 1.0, 1e-9);
}

TEST(LeastSquaresStop, StartOutsideDomainWhenTheStartIsOutsideTheDomain) {
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton, Method::SteepestDescent}) {
    FunctionProblem problem(1, 1, [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
      r[0] = x[0];
      return x[0] > 0.0;
    });
    Eigen::VectorXd x = Eigen::VectorXd::Constant(1, -2.0);
    const SolverSummary summary = LeastSquaresSolver().solve(problem, x, with(method));
    EXPECT_EQ(summary.reason, TerminationReason::StartOutsideDomain);
    EXPECT_EQ(x[0], -2.0);
    EXPECT_EQ(summary.iterations, 0);
  }
}

TEST(LeastSquaresStop, RejectedTrialPointsAreAvoided) {
  // The domain x > 0.5 cuts off the minimum at 0 of r = x; LM must never accept a rejected point.
  FunctionProblem problem(
      1, 1,
      [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r[0] = x[0];
        return x[0] > 0.5;
      },
      [](const Eigen::VectorXd&, Eigen::MatrixXd& j) {
        j(0, 0) = 1;
        return true;
      });
  SolverOptions options;
  options.recordHistory = true;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 4.0);
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
  EXPECT_GT(x[0], 0.5);
  for (const IterationRecord& record : summary.history) EXPECT_GT(record.x[0], 0.5);
  EXPECT_FALSE(summary.converged() && summary.reason == TerminationReason::ConvergedOnResidual);
}

// ---------------------------------------------------------------------------------------------
// Box constraints.

TEST(LeastSquaresBounds, UnconstrainedMinimumOutsideTheBoxEndsOnTheBound) {
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton, Method::SteepestDescent}) {
    FunctionProblem problem(
        2, 2,
        [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
          r[0] = x[0] - 3;
          r[1] = 2 * (x[1] + 1) + 0.5 * x[0];
          return true;
        },
        [](const Eigen::VectorXd&, Eigen::MatrixXd& j) {
          j << 1, 0, 0.5, 2;
          return true;
        });
    SolverOptions options = with(method);
    options.lowerBounds = Eigen::Vector2d(-1, -0.5);
    options.upperBounds = Eigen::Vector2d(1, 1);
    options.recordHistory = true;
    options.maxIterations = 500;
    Eigen::VectorXd x = Eigen::Vector2d(5, 5);  // outside: clamped to (1, 1) first
    const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
    EXPECT_TRUE(summary.converged()) << ToString(method) << " " << ToString(summary.reason);
    // Both coordinates end on a bound: x0 = 1 (upper) and x1 = -0.5 (lower, since 2 (x1 + 1) + 0.5 = 0
    // would need x1 = -1.25).
    EXPECT_NEAR(x[0], 1.0, 1e-9) << ToString(method);
    EXPECT_NEAR(x[1], -0.5, 1e-9) << ToString(method);
    ASSERT_FALSE(summary.history.empty());
    for (const IterationRecord& record : summary.history) {
      EXPECT_GE(record.x[0], -1.0);
      EXPECT_LE(record.x[0], 1.0);
      EXPECT_GE(record.x[1], -0.5);
      EXPECT_LE(record.x[1], 1.0);
    }
    EXPECT_NEAR(summary.initialCost, costAt(problem, Eigen::Vector2d(1, 1)), 1e-12);
  }
}

// A wide nonlinear problem (3 residuals of 7 bounded parameters, as an arm's position target), with
// a projection hook that moves nothing: the solver then takes its general trial path (add, clamp,
// project, subtract), and without the hook the one-pass box path. Both must give the same bits.
class SinesProblem : public LeastSquaresProblem {
 public:
  explicit SinesProblem(bool projects) : projects_(projects) {}
  int residualCount() const override { return 3; }
  int parameterCount() const override { return 7; }
  bool hasAnalyticJacobian() const override { return true; }
  bool hasProjection() const override { return projects_; }
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) override {
    for (int i = 0; i < 3; ++i) {
      r[i] = -0.4 * (i + 1);
      for (int j = 0; j < 7; ++j) {
        const double a = std::cos(1.0 + i + 2.0 * j);
        r[i] += a * std::sin(x[j] + 0.3 * i);
        if (jacobian != nullptr) (*jacobian)(i, j) = a * std::cos(x[j] + 0.3 * i);
      }
    }
    return true;
  }

 private:
  bool projects_;
};

TEST(LeastSquaresBounds, OnePassBoxTrialsEqualTheGeneralPath) {
  std::mt19937_64 rng(71);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int clampedSolves = 0;
  for (int trial = 0; trial < 40; ++trial) {
    SolverOptions options;
    options.lowerBounds = Eigen::VectorXd::Constant(7, -0.6);
    options.upperBounds = Eigen::VectorXd::Constant(7, 0.5);
    options.maxStepNorm = 1.0;
    options.recordHistory = true;
    Eigen::VectorXd start(7);
    for (int j = 0; j < 7; ++j) start[j] = 0.5 * unit(rng);
    Eigen::VectorXd boxOnly = start, general = start;
    SinesProblem plain(false), projected(true);
    const SolverSummary a = LeastSquaresSolver().solve(plain, boxOnly, options);
    const SolverSummary b = LeastSquaresSolver().solve(projected, general, options);
    EXPECT_EQ(boxOnly, general) << trial;
    EXPECT_EQ(a.iterations, b.iterations) << trial;
    EXPECT_EQ(a.residualEvaluations, b.residualEvaluations) << trial;
    ASSERT_EQ(a.history.size(), b.history.size()) << trial;
    for (size_t k = 0; k < a.history.size(); ++k) EXPECT_EQ(a.history[k].x, b.history[k].x) << trial;
    const bool atBound = (boxOnly.array() == -0.6).any() || (boxOnly.array() == 0.5).any();
    clampedSolves += atBound ? 1 : 0;
  }
  EXPECT_GE(clampedSolves, 10);  // the clamp was exercised
}

// With one trust-radius weight for every parameter, the kappa search shifts the diagonal of J J^T
// summed once (computeUniformDualStep()); with a scale that differs in the last digits it takes
// the weighted path. The two are the same step in exact arithmetic: the iterates must agree.
TEST(LeastSquaresTrustRadius, UniformScaleStepsEqualTheWeightedPath) {
  std::mt19937_64 rng(72);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int boundedFirstSteps = 0;
  for (int trial = 0; trial < 20; ++trial) {
    SolverOptions options;
    options.maxStepNorm = 0.2;
    options.recordHistory = true;
    options.stepNormScale = Eigen::VectorXd::Ones(7);
    SolverOptions weighted = options;
    weighted.stepNormScale[6] = 1.0 + 1e-14;
    SolverOptions unbounded = options;
    unbounded.maxStepNorm = kInf;
    Eigen::VectorXd start(7);
    for (int j = 0; j < 7; ++j) start[j] = 2.0 * unit(rng);
    Eigen::VectorXd uniformX = start, weightedX = start, freeX = start;
    SinesProblem problem(false);
    const SolverSummary a = LeastSquaresSolver().solve(problem, uniformX, options);
    const SolverSummary b = LeastSquaresSolver().solve(problem, weightedX, weighted);
    const SolverSummary free = LeastSquaresSolver().solve(problem, freeX, unbounded);
    EXPECT_EQ(a.iterations, b.iterations) << trial;
    EXPECT_EQ(a.reason, b.reason) << trial;
    ASSERT_EQ(a.history.size(), b.history.size()) << trial;
    for (size_t k = 0; k < a.history.size(); ++k)
      EXPECT_LE((a.history[k].x - b.history[k].x).norm(), 1e-9) << trial << " " << k;
    // (Later steps may pass the radius: kappa's search is bounded by 4^39 mu, and mu shrinks.)
    if (!free.history.empty() && free.history[0].stepNorm > 0.2) {
      ++boundedFirstSteps;
      EXPECT_LE(a.history[0].stepNorm, 0.2 * (1.0 + 1e-12)) << trial;
    }
  }
  EXPECT_GE(boundedFirstSteps, 5);  // the radius was in force
}

// Rosenbrock's x0 <= 0.5, with history: the constrained minimum is (0.5, 0.25) with F = 0.25.
SolverOptions rosenbrockUpperBound() {
  SolverOptions options;
  options.upperBounds = Eigen::Vector2d(0.5, kInf);
  options.recordHistory = true;
  return options;
}

TEST(LeastSquaresBounds, RosenbrockWithUpperBound) {
  FunctionProblem problem = rosenbrock();
  SolverOptions options = rosenbrockUpperBound();
  options.gradientTolerance = 1e-10;
  Eigen::VectorXd x = Eigen::Vector2d(-1.2, 1);
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
  EXPECT_TRUE(summary.converged()) << ToString(summary.reason);
  EXPECT_NEAR(x[0], 0.5, 1e-9);
  EXPECT_NEAR(x[1], 0.25, 1e-9);
  EXPECT_NEAR(summary.finalCost, 0.25, 1e-12);
  for (const IterationRecord& record : summary.history) EXPECT_LE(record.x[0], 0.5);
}

// SolverOptions::heldCostTolerance: the Rosenbrock valley with x0 <= 0.5 ends at the bound with
// F = 0.25 > 0, so every step near it gains a small fraction of F. The solve must end at the first
// accepted step that leaves x0 held at its bound and gains at most heldCostTolerance * F, and
// follow the same path as without the option until then.
TEST(LeastSquaresBounds, HeldCostToleranceEndsAtTheFirstSmallGainAtABound) {
  FunctionProblem problem = rosenbrock();
  SolverOptions plain = rosenbrockUpperBound();
  plain.costTolerance = 1e-12;
  plain.gradientTolerance = 0.0;
  SolverOptions held = plain;
  held.heldCostTolerance = 0.3;
  Eigen::VectorXd xPlain = Eigen::Vector2d(-1.2, 1), xHeld = xPlain;
  const SolverSummary full = LeastSquaresSolver().solve(problem, xPlain, plain);
  const SolverSummary early = LeastSquaresSolver().solve(problem, xHeld, held);
  // The rule, applied to the plain solve's history: its first qualifying step is where the held
  // solve ends (held at the bound: x0 there, and dF/dx0 = -2 (1 - x0) < 0 pushing it outward).
  double previous = full.initialCost;
  size_t end = full.history.size();
  for (size_t i = 0; i < full.history.size() && end == full.history.size(); ++i) {
    const IterationRecord& record = full.history[i];
    if (!record.accepted) continue;
    if (record.x[0] == 0.5 && previous - record.cost <= held.heldCostTolerance * previous) end = i + 1;
    previous = record.cost;
  }
  ASSERT_LT(end, full.history.size()) << "the plain solve must go on past the rule's step";
  EXPECT_EQ(early.reason, TerminationReason::ConvergedOnCost);
  ASSERT_EQ(early.history.size(), end);
  for (size_t i = 0; i < end; ++i) EXPECT_EQ(early.history[i].x, full.history[i].x) << "iteration " << i;
  EXPECT_NEAR(early.finalCost, 0.25, 0.25 * 0.3);
}

// Without bounds nothing is ever held: the option changes no bit.
TEST(LeastSquaresBounds, HeldCostToleranceWithoutBoundsChangesNothing) {
  FunctionProblem problem = rosenbrock();
  SolverOptions plain;
  plain.costTolerance = 1e-6;
  SolverOptions held = plain;
  held.heldCostTolerance = 0.5;
  Eigen::VectorXd a = Eigen::Vector2d(-1.2, 1), b = a;
  const SolverSummary first = LeastSquaresSolver().solve(problem, a, plain);
  const SolverSummary second = LeastSquaresSolver().solve(problem, b, held);
  EXPECT_EQ(a, b);
  EXPECT_EQ(first.iterations, second.iterations);
  EXPECT_EQ(first.reason, second.reason);
}

TEST(LeastSquaresBounds, LockedParameterNeverMoves) {
  FunctionProblem problem = lectureSystem(true);
  SolverOptions options;
  options.lowerBounds = Eigen::Vector2d(-kInf, 0.25);
  options.upperBounds = Eigen::Vector2d(kInf, 0.25);
  options.recordHistory = true;
  Eigen::VectorXd x = Eigen::Vector2d(0, 0);
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
  EXPECT_TRUE(summary.converged()) << ToString(summary.reason);
  EXPECT_EQ(x[1], 0.25);
  for (const IterationRecord& record : summary.history) EXPECT_EQ(record.x[1], 0.25);
  // Best x for fixed y = 0.25: minimize (3x - 4.5)^2 + (4x - 7.25)^2.
  EXPECT_NEAR(x[0], (3 * 4.5 + 4 * 7.25) / 25.0, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// History and counters.

TEST(LeastSquaresHistory, FieldsAreConsistent) {
  FunctionProblem problem = rosenbrock();
  SolverOptions options;
  options.recordHistory = true;
  Eigen::VectorXd x = Eigen::Vector2d(-1.2, 1);
  LeastSquaresSolver solver;
  SolverSummary summary = solver.solve(problem, x, options);
  ASSERT_EQ(summary.history.size(), static_cast<size_t>(summary.iterations));
  double previousCost = summary.initialCost;
  Eigen::VectorXd previousX = Eigen::Vector2d(-1.2, 1);
  int accepted = 0;
  for (size_t k = 0; k < summary.history.size(); ++k) {
    const IterationRecord& record = summary.history[k];
    EXPECT_EQ(record.iteration, static_cast<int>(k + 1));
    EXPECT_GT(record.damping, 0.0);
    EXPECT_GE(record.gradientNorm, 0.0);
    if (record.accepted) {
      ++accepted;
      EXPECT_LT(record.cost, previousCost);
      EXPECT_NEAR(record.stepNorm, (record.x - previousX).norm(), 1e-15);
      EXPECT_NEAR(record.cost, costAt(problem, record.x), 1e-12 * std::max(1.0, record.cost));
    } else {
      EXPECT_EQ(record.cost, previousCost);
      EXPECT_EQ(record.stepNorm, 0.0);
      EXPECT_EQ(record.x, previousX);
    }
    previousCost = record.cost;
    previousX = record.x;
  }
  EXPECT_GT(accepted, 0);
  EXPECT_EQ(summary.history.back().x, x);
  EXPECT_EQ(summary.finalCost, summary.history.back().cost);
  EXPECT_DOUBLE_EQ(summary.finalCost, costAt(problem, x));

  // Without recordHistory nothing is stored; the reused summary is cleared.
  options.recordHistory = false;
  x = Eigen::Vector2d(-1.2, 1);
  solver.solve(problem, x, options, summary);
  EXPECT_TRUE(summary.history.empty());
  EXPECT_TRUE(summary.converged());
}

// Forwards to another problem and counts the calls it receives.
class CountingProblem : public LeastSquaresProblem {
 public:
  explicit CountingProblem(LeastSquaresProblem& inner) : inner_(inner) {}
  int residualCount() const override { return inner_.residualCount(); }
  int parameterCount() const override { return inner_.parameterCount(); }
  bool hasAnalyticJacobian() const override { return inner_.hasAnalyticJacobian(); }
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& residuals, Eigen::MatrixXd* jacobian) override {
    ++residualCalls;
    if (jacobian != nullptr) ++jacobianCalls;
    return inner_.evaluate(x, residuals, jacobian);
  }
  int residualCalls = 0;
  int jacobianCalls = 0;

 private:
  LeastSquaresProblem& inner_;
};

TEST(LeastSquaresHistory, EvaluationCountsMatchActualCalls) {
  for (JacobianMode mode :
       {JacobianMode::Analytic, JacobianMode::ForwardDifference, JacobianMode::CentralDifference}) {
    for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton}) {
      FunctionProblem powell = powellSingular();
      CountingProblem problem(powell);
      SolverOptions options = with(method);
      options.jacobian = mode;
      options.maxIterations = 30;
      Eigen::VectorXd x = Eigen::Vector4d(3, -1, 0, 1);
      const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
      EXPECT_EQ(summary.residualEvaluations, problem.residualCalls) << ToString(mode);
      if (mode == JacobianMode::Analytic) {
        EXPECT_EQ(summary.jacobianEvaluations, problem.jacobianCalls);
        EXPECT_EQ(summary.residualEvaluations, summary.jacobianEvaluations);
      } else {
        EXPECT_EQ(problem.jacobianCalls, 0) << ToString(mode);  // differences never ask for the analytic one
        const int perJacobian = mode == JacobianMode::CentralDifference ? 2 * 4 + 1 : 4 + 1;
        EXPECT_EQ(summary.residualEvaluations, summary.jacobianEvaluations * perJacobian) << ToString(mode);
      }
      EXPECT_GE(summary.jacobianEvaluations, summary.iterations);
      EXPECT_LE(summary.jacobianEvaluations,
                summary.iterations + 1 + (method == Method::GaussNewton ? 40 * summary.iterations : 0));
    }
  }
}

TEST(LeastSquaresHistory, SolverReuseAcrossProblemSizes) {
  LeastSquaresSolver solver;
  FunctionProblem small = lectureSystem(true);
  FunctionProblem large = powellSingular();
  FunctionProblem tall = inconsistent();
  SolverOptions options;
  options.maxIterations = 500;
  SolverOptions gradient = options;
  gradient.gradientTolerance = 1e-10;
  for (int round = 0; round < 2; ++round) {
    Eigen::VectorXd a = Eigen::Vector2d(0, 0), b = Eigen::Vector4d(3, -1, 0, 1), c = Eigen::Vector2d(0, 0);
    EXPECT_TRUE(solver.solve(small, a, options).converged());
    EXPECT_TRUE(solver.solve(large, b, options).converged());
    EXPECT_TRUE(solver.solve(tall, c, gradient).converged());
    EXPECT_LT((a - kLectureSolution).norm(), 1e-10);
    EXPECT_LT(b.norm(), 1e-4);
    EXPECT_LT((c - inconsistentSolution()).norm(), 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------
// Validation.

TEST(LeastSquaresOptions, EveryInvalidOptionThrowsWithItsFieldAndLeavesXUnchanged) {
  const auto field = [](const std::function<void(SolverOptions&)>& change, bool analytic = true) {
    FunctionProblem problem = lectureSystem(analytic);
    SolverOptions options;
    change(options);
    Eigen::VectorXd x = Eigen::Vector2d(0.5, -0.5);
    const std::string thrown = thrownField([&] { LeastSquaresSolver().solve(problem, x, options); });
    if (thrown != "<nothing thrown>") {
      EXPECT_EQ(x, Eigen::Vector2d(0.5, -0.5)) << thrown;
    }
    // validateOptions() reports the same field.
    EXPECT_EQ(thrownField([&] { validateOptions(options, 2, analytic); }), thrown);
    return thrown;
  };
  EXPECT_EQ(field([](SolverOptions& o) { o.maxIterations = 0; }), "options.maxIterations");
  EXPECT_EQ(field([](SolverOptions& o) { o.maxIterations = -5; }), "options.maxIterations");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepSize = 0.0; }), "options.stepSize");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepSize = -0.5; }), "options.stepSize");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepSize = kNaN; }), "options.stepSize");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepSize = 10.5; }), "options.stepSize");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepSize = kInf; }), "options.stepSize");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepSize = 10.0; }), "<nothing thrown>");
  EXPECT_EQ(field([](SolverOptions& o) { o.maxLineSearchHalvings = -1; }), "options.maxLineSearchHalvings");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepTolerance = -1e-3; }), "options.stepTolerance");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepTolerance = kNaN; }), "options.stepTolerance");
  EXPECT_EQ(field([](SolverOptions& o) { o.residualTolerance = -1.0; }), "options.residualTolerance");
  EXPECT_EQ(field([](SolverOptions& o) { o.residualTolerance = kNaN; }), "options.residualTolerance");
  EXPECT_EQ(field([](SolverOptions& o) { o.heldCostTolerance = -1e-3; }), "options.heldCostTolerance");
  EXPECT_EQ(field([](SolverOptions& o) { o.heldCostTolerance = 1.0; }), "options.heldCostTolerance");
  EXPECT_EQ(field([](SolverOptions& o) { o.heldCostTolerance = kNaN; }), "options.heldCostTolerance");
  EXPECT_EQ(field([](SolverOptions& o) { o.gradientTolerance = -1.0; }), "options.gradientTolerance");
  EXPECT_EQ(field([](SolverOptions& o) { o.gradientTolerance = kNaN; }), "options.gradientTolerance");
  EXPECT_EQ(
      field([](SolverOptions& o) { o.stepTolerance = o.residualTolerance = o.gradientTolerance = 0.0; }),
      "<nothing thrown>");
  EXPECT_EQ(field([](SolverOptions& o) { o.initialDampingScale = 0.0; }), "options.initialDampingScale");
  EXPECT_EQ(field([](SolverOptions& o) { o.maxDamping = 0.5; }), "options.maxDamping");
  EXPECT_EQ(field([](SolverOptions& o) { o.maxDamping = kInf; }), "options.maxDamping");
  EXPECT_EQ(field([](SolverOptions& o) { o.maxStepNorm = 0.0; }), "options.maxStepNorm");
  EXPECT_EQ(field([](SolverOptions& o) { o.maxStepNorm = kNaN; }), "options.maxStepNorm");
  EXPECT_EQ(field([](SolverOptions& o) { o.maxStepNorm = kInf; }), "<nothing thrown>");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepNormScale = Eigen::Vector3d(1, 1, 1); }),
            "options.stepNormScale");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepNormScale = Eigen::Vector2d(1, -1); }),
            "options.stepNormScale[1]");
  EXPECT_EQ(field([](SolverOptions& o) { o.stepNormScale = Eigen::Vector2d(kNaN, 1); }),
            "options.stepNormScale[0]");
  EXPECT_EQ(field([](SolverOptions& o) { o.finiteDifferenceStep = -1e-6; }), "options.finiteDifferenceStep");
  EXPECT_EQ(field([](SolverOptions& o) { o.jacobian = JacobianMode::Analytic; }, false), "options.jacobian");
  EXPECT_EQ(field([](SolverOptions& o) { o.jacobian = JacobianMode::Analytic; }, true), "<nothing thrown>");
  EXPECT_EQ(field([](SolverOptions& o) { o.lowerBounds = Eigen::Vector3d(0, 0, 0); }), "options.lowerBounds");
  EXPECT_EQ(field([](SolverOptions& o) { o.upperBounds = Eigen::VectorXd::Zero(1); }), "options.upperBounds");
  EXPECT_EQ(field([](SolverOptions& o) { o.lowerBounds = Eigen::Vector2d(0, kNaN); }),
            "options.lowerBounds[1]");
  EXPECT_EQ(field([](SolverOptions& o) { o.upperBounds = Eigen::Vector2d(kNaN, 0); }),
            "options.upperBounds[0]");
  EXPECT_EQ(field([](SolverOptions& o) { o.lowerBounds = Eigen::Vector2d(kInf, 0); }),
            "options.lowerBounds[0]");
  EXPECT_EQ(field([](SolverOptions& o) { o.upperBounds = Eigen::Vector2d(0, -kInf); }),
            "options.upperBounds[1]");
  EXPECT_EQ(field([](SolverOptions& o) {
              o.lowerBounds = Eigen::Vector2d(0, 2);
              o.upperBounds = Eigen::Vector2d(1, 1);
            }),
            "options.lowerBounds[1]");
  EXPECT_EQ(field([](SolverOptions& o) {
              o.lowerBounds = Eigen::Vector2d(-kInf, 1);
              o.upperBounds = Eigen::Vector2d(kInf, 1);
            }),
            "<nothing thrown>");
}

TEST(LeastSquaresOptions, BadXThrowsAndLeavesXUnchanged) {
  FunctionProblem problem = lectureSystem(true);
  Eigen::VectorXd wrongSize = Eigen::Vector3d(1, 2, 3);
  EXPECT_EQ(thrownField([&] { LeastSquaresSolver().solve(problem, wrongSize); }), "x");
  EXPECT_EQ(wrongSize, Eigen::Vector3d(1, 2, 3));
  Eigen::VectorXd nan = Eigen::Vector2d(1, kNaN);
  EXPECT_EQ(thrownField([&] { LeastSquaresSolver().solve(problem, nan); }), "x[1]");
  EXPECT_EQ(nan[0], 1.0);
  EXPECT_TRUE(std::isnan(nan[1]));
  Eigen::VectorXd inf = Eigen::Vector2d(-kInf, 0);
  EXPECT_EQ(thrownField([&] { LeastSquaresSolver().solve(problem, inf); }), "x[0]");
}

TEST(LeastSquaresOptions, FunctionProblemValidation) {
  const FunctionProblem::Residuals ok = [](const Eigen::VectorXd&, Eigen::VectorXd&) { return true; };
  EXPECT_EQ(thrownField([&] { FunctionProblem p(0, 1, ok); }), "residualCount");
  EXPECT_EQ(thrownField([&] { FunctionProblem p(1, 0, ok); }), "parameterCount");
  EXPECT_EQ(thrownField([&] { FunctionProblem p(1, 1, FunctionProblem::Residuals{}); }), "residuals");
  FunctionProblem p(3, 2, ok);
  EXPECT_EQ(p.residualCount(), 3);
  EXPECT_EQ(p.parameterCount(), 2);
  EXPECT_FALSE(p.hasAnalyticJacobian());
  EXPECT_TRUE(lectureSystem(true).hasAnalyticJacobian());
}

TEST(LeastSquaresOptions, ToStringIsUniqueAndNonEmpty) {
  std::set<std::string> reasons;
  for (TerminationReason reason :
       {TerminationReason::ConvergedOnResidual, TerminationReason::ConvergedOnGradient,
        TerminationReason::ConvergedOnStep, TerminationReason::IterationLimit, TerminationReason::Stalled,
        TerminationReason::NumericalFailure, TerminationReason::StartOutsideDomain,
        TerminationReason::TimeLimit}) {
    const std::string name = ToString(reason);
    EXPECT_FALSE(name.empty());
    EXPECT_NE(name, "unknown");
    reasons.insert(name);
    const bool converged = reason == TerminationReason::ConvergedOnResidual ||
                           reason == TerminationReason::ConvergedOnGradient ||
                           reason == TerminationReason::ConvergedOnStep;
    EXPECT_EQ(isConverged(reason), converged) << name;
  }
  EXPECT_EQ(reasons.size(), 8u);
  EXPECT_STREQ(ToString(TerminationReason::ConvergedOnStep), "converged-on-step");

  std::set<std::string> methods = {ToString(Method::SteepestDescent), ToString(Method::GaussNewton),
                                   ToString(Method::LevenbergMarquardt)};
  EXPECT_EQ(methods, (std::set<std::string>{"steepest-descent", "gauss-newton", "levenberg-marquardt"}));
  std::set<std::string> rules = {ToString(StopRule::Change), ToString(StopRule::Iterations),
                                 ToString(StopRule::Either)};
  EXPECT_EQ(rules, (std::set<std::string>{"change", "iterations", "either"}));
  std::set<std::string> modes = {ToString(JacobianMode::Automatic), ToString(JacobianMode::Analytic),
                                 ToString(JacobianMode::ForwardDifference),
                                 ToString(JacobianMode::CentralDifference)};
  EXPECT_EQ(modes, (std::set<std::string>{"automatic", "analytic", "forward", "central"}));
}

// A wide problem (m = 4 residuals, n = 12 parameters) with a quadratic term H = lambda I + s I +
// V diag(t) V^T, given either dense only or with its low-rank form as well: the low-rank step
// (an (m + r) quasi-definite system by Woodbury) must take the iterates the dense n x n step
// takes, with DOFs frozen at bounds and with the trust radius' diagonal in force.
class LowRankQuadratic : public LeastSquaresProblem {
 public:
  LowRankQuadratic(bool factored, double lambda) : factored_(factored), lambda_(lambda) {
    std::mt19937_64 rng(20261216);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    a_.resize(4, 12);
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 4; ++i) a_(i, j) = u(rng);
    Eigen::MatrixXd random(12, 3);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 12; ++i) random(i, j) = u(rng);
    basis_ = Eigen::HouseholderQR<Eigen::MatrixXd>(random).householderQ() * Eigen::MatrixXd::Identity(12, 3);
    scale_ = Eigen::Vector3d(-0.3, -0.7, -0.05);
    dense_ = basis_ * scale_.asDiagonal() * basis_.transpose();
    dense_.diagonal().array() += kShift;
  }
  int residualCount() const override { return 4; }
  int parameterCount() const override { return 12; }
  bool hasAnalyticJacobian() const override { return true; }
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) override {
    r = a_ * x.array().sin().matrix() - Eigen::Vector4d(1.0, -0.5, 2.0, 0.7);
    if (jacobian != nullptr) *jacobian = a_ * x.array().cos().matrix().asDiagonal();
    return true;
  }
  bool hasQuadraticTerm() const override { return true; }
  QuadraticHessian quadraticHessian() const override {
    QuadraticHessian h;
    h.identityWeight = lambda_;
    h.dense = &dense_;
    if (factored_) {
      h.lowRankBasis = &basis_;
      h.lowRankScale = &scale_;
      h.lowRankShift = kShift;
    }
    return h;
  }
  double quadraticCost(const Eigen::VectorXd& x, Eigen::VectorXd* halfGradient) const override {
    if (halfGradient != nullptr) *halfGradient = dense_ * x + lambda_ * x;
    return x.dot(dense_ * x) + lambda_ * x.squaredNorm();
  }

 private:
  static constexpr double kShift = 0.8;
  bool factored_;
  double lambda_;
  Eigen::MatrixXd a_, basis_, dense_;
  Eigen::VectorXd scale_;
};

TEST(LeastSquaresQuadratic, LowRankStepTakesTheDenseStepsIterates) {
  for (int variant = 0; variant < 4; ++variant) {
    SolverOptions options = with(Method::LevenbergMarquardt);
    options.recordHistory = true;
    options.maxIterations = 12;
    options.costTolerance = 0.0;
    if (variant == 1 || variant == 3) {  // bounds that hold some parameters during the solve
      options.lowerBounds = Eigen::VectorXd::Constant(12, -0.05);
      options.upperBounds = Eigen::VectorXd::Constant(12, 0.05);
      options.lowerBounds[4] = options.upperBounds[4] = 0.0;  // and one locked
    }
    if (variant >= 2) {  // a trust radius that binds, on every parameter but two
      options.maxStepNorm = 0.02;
      options.stepNormScale = Eigen::VectorXd::Ones(12);
      options.stepNormScale[0] = options.stepNormScale[7] = 0.0;
    }
    const double lambda = variant == 3 ? 0.0 : 1e-2;
    LowRankQuadratic dense(false, lambda), factored(true, lambda);
    Eigen::VectorXd a = Eigen::VectorXd::Constant(12, 0.01), b = a;
    const SolverSummary expected = LeastSquaresSolver().solve(dense, a, options);
    const SolverSummary actual = LeastSquaresSolver().solve(factored, b, options);
    ASSERT_EQ(actual.history.size(), expected.history.size()) << variant;
    EXPECT_EQ(actual.iterations, expected.iterations) << variant;
    for (size_t i = 0; i < expected.history.size(); ++i) {
      EXPECT_EQ(actual.history[i].accepted, expected.history[i].accepted) << variant << " " << i;
      EXPECT_LE((actual.history[i].x - expected.history[i].x).norm(), 1e-12) << variant << " " << i;
    }
    EXPECT_LE((a - b).norm(), 1e-12) << variant;
    EXPECT_NEAR(actual.finalCost, expected.finalCost, 1e-14 * expected.finalCost) << variant;
    EXPECT_LT(actual.finalCost, actual.initialCost) << variant;
  }
}

// A wide problem (10 residuals over 16 parameters: above kRankOneDualLimit, so the dual step's
// J J^T is shared) under linear rows x_j >= 0.2 (j < 12) that its
// first LM step would cross: the constrained step (that J J^T scaled into the Woodbury
// metric, the active set over the rows) must satisfy the KKT conditions of its model,
// M dx + g = sum of lambda_j e_j with lambda >= 0 on the rows it holds at their bound and 0
// elsewhere, M = J^T J + (mu + guard) I, and keep every row.
TEST(LeastSquaresInequalities, WideConstrainedStepMeetsTheKktConditions) {
  struct Wide : LeastSquaresProblem {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(10, 16);
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(10, -2.0, 1.0);
    int residualCount() const override { return 10; }
    int parameterCount() const override { return 16; }
    bool hasAnalyticJacobian() const override { return true; }
    bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) override {
      r = a * x - b;
      if (jacobian != nullptr) *jacobian = a;
      return true;
    }
    int inequalityCount() const override { return 12; }
    void evaluateInequalities(const Eigen::VectorXd& x, Eigen::VectorXd& values,
                              Eigen::MatrixXd* jacobian) override {
      values = x.head(12).array() - 0.2;
      if (jacobian != nullptr) *jacobian = Eigen::MatrixXd::Identity(12, 16);
    }
  };
  Wide problem;
  std::mt19937_64 rng(20261220);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 10; ++i) problem.a(i, j) = u(rng);
  SolverOptions options = with(Method::LevenbergMarquardt);
  options.recordHistory = true;
  options.maxIterations = 1;
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(16, 0.5);
  Eigen::VectorXd x = start;
  const SolverSummary summary = LeastSquaresSolver().solve(problem, x, options);
  ASSERT_EQ(summary.history.size(), 1u);
  ASSERT_TRUE(summary.history[0].accepted);
  const Eigen::VectorXd dx = summary.history[0].x - start;
  const double scale = std::max(1.0, problem.a.colwise().squaredNorm().maxCoeff());
  const double mu = options.initialDampingScale * scale;
  Eigen::MatrixXd m = problem.a.transpose() * problem.a;
  m.diagonal().array() += mu + 1e-9 * scale;
  const Eigen::VectorXd g = problem.a.transpose() * (problem.a * start - problem.b);
  const Eigen::VectorXd kkt = m * dx + g;
  int held = 0;
  for (int j = 0; j < 16; ++j) {
    const bool atBound = j < 12 && std::abs(start[j] + dx[j] - 0.2) < 1e-9;
    held += atBound ? 1 : 0;
    if (j < 12) {
      EXPECT_GE(start[j] + dx[j], 0.2 - 1e-12) << j;
    }
    if (atBound) {
      EXPECT_GE(kkt[j], -1e-9 * g.norm()) << j;
    } else {
      EXPECT_LE(std::abs(kkt[j]), 1e-7 * g.norm()) << j;
    }
  }
  EXPECT_GT(held, 0);  // else the step was free and the test says nothing about the active set
}

}  // namespace
}  // namespace articulate
