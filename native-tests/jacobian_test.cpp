// Analytic effector Jacobians for every joint kind against central differences of forward kinematics,
// and the generic finite-difference tools: finiteDifferenceJacobian() accuracy and checkJacobian().

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "articulate/error.h"
#include "articulate/kinematics/kinematics.h"
#include "articulate/math/rotation.h"
#include "articulate/solvers/finite_difference.h"
#include "articulate/solvers/least_squares.h"
#include "kinematics/jacobian_columns.h"
#include "test_support.h"

namespace articulate {
namespace {

constexpr double kPi = 3.14159265358979323846;

using testing::effector;
using testing::joint;
using testing::randomRotation;
using testing::randomUnit;
using testing::rigid;
using testing::thrownField;
using testing::uniform;

// Central-difference 6 x n Jacobian of effector `e`: position rows differentiate the FK position;
// angular rows use logMap(R(q + h e_j) R(q - h e_j)^T) / (2h), the world angular velocity.
Eigen::MatrixXd numericEffectorJacobian(const Skeleton& skeleton, const Eigen::VectorXd& dofs, int e,
                                        double h) {
  Eigen::MatrixXd jacobian(6, skeleton.dofCount());
  KinematicState plus, minus;
  for (int j = 0; j < skeleton.dofCount(); ++j) {
    Eigen::VectorXd q = dofs;
    q[j] = dofs[j] + h;
    forwardKinematics(skeleton, q, plus);
    q[j] = dofs[j] - h;
    forwardKinematics(skeleton, q, minus);
    const Frame& a = plus.effectors[static_cast<size_t>(e)];
    const Frame& b = minus.effectors[static_cast<size_t>(e)];
    jacobian.block<3, 1>(0, j) = (a.translation - b.translation) / (2 * h);
    jacobian.block<3, 1>(3, j) = logMap(a.rotation * b.rotation.transpose()) / (2 * h);
  }
  return jacobian;
}

// Largest |analytic - numeric| / max(1, |numeric|) over all entries.
double relativeError(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric) {
  return ((analytic - numeric).array().abs() / numeric.array().abs().max(1.0)).maxCoeff();
}

// free root -> ball -> revolute (arbitrary axis) -> prismatic -> fixed (rotated offset) -> revolute,
// with rotated offsets throughout and effectors on the tip and on the middle of the chain.
Skeleton mixedChain(std::mt19937_64& rng) {
  return Skeleton(
      {joint("root", "", JointType::Free, rigid({0.3, -0.2, 1.0}, randomRotation(rng))),
       joint("ball", "root", JointType::Ball, rigid({0, 0.4, 0.1}, randomRotation(rng))),
       joint("hinge", "ball", JointType::Revolute, rigid({0.5, 0, 0}, randomRotation(rng)), randomUnit(rng)),
       joint("slide", "hinge", JointType::Prismatic, Offset::translate(0, 0.3, 0), randomUnit(rng)),
       joint("flange", "slide", JointType::Fixed, rigid({0.1, 0.1, 0.2}, randomRotation(rng))),
       joint("wrist", "flange", JointType::Revolute, Offset::translate(0.2, 0, 0))},
      {effector("tool", "wrist", {0.15, -0.05, 0.1}, randomRotation(rng)),
       effector("elbow", "hinge", {0.2, 0, 0})});
}

TEST(JacobianMixed, EveryJointKindMatchesCentralDifferences) {
  std::mt19937_64 rng(21);
  const Skeleton skeleton = mixedChain(rng);
  ASSERT_EQ(skeleton.dofCount(), 12);
  KinematicState state;
  Eigen::MatrixXd analytic;
  double worst = 0.0;
  for (int pose = 0; pose < 50; ++pose) {
    Eigen::VectorXd dofs(12);
    for (int i = 0; i < 3; ++i) dofs[i] = uniform(rng, -2, 2);
    dofs.segment<3>(3) = randomUnit(rng) * uniform(rng, 0, 3.0);  // free rotation vector
    dofs.segment<3>(6) = randomUnit(rng) * uniform(rng, 0, 3.0);  // ball rotation vector
    for (int i = 9; i < 12; ++i) dofs[i] = uniform(rng, -3, 3);
    forwardKinematics(skeleton, dofs, state);
    for (int e = 0; e < skeleton.effectorCount(); ++e) {
      effectorJacobian(skeleton, dofs, state, e, analytic);
      ASSERT_EQ(analytic.rows(), 6);
      ASSERT_EQ(analytic.cols(), 12);
      const Eigen::MatrixXd numeric = numericEffectorJacobian(skeleton, dofs, e, 1e-5);
      const double error = relativeError(analytic, numeric);
      worst = std::max(worst, error);
      EXPECT_LT(error, 1e-7) << "pose " << pose << " effector " << e << "\nanalytic\n"
                             << analytic << "\nnumeric\n"
                             << numeric;
    }
    // Translational DOFs produce no angular velocity, exactly.
    effectorJacobian(skeleton, dofs, state, 0, analytic);
    for (int j : {0, 1, 2, 10}) EXPECT_TRUE(analytic.col(j).tail<3>().isZero(0.0)) << j;
    // The mid-chain effector does not depend on the prismatic or wrist DOFs.
    effectorJacobian(skeleton, dofs, state, 1, analytic);
    EXPECT_TRUE(analytic.rightCols<2>().isZero(0.0));
  }
  EXPECT_GT(worst, 0.0);  // the comparison really compared something
}

// A chain of z revolutes (the arm7 preset's modified DH, plus a fixed flange and a branch off its
// third joint) takes effectorJacobian()'s direct path, which reads the columns from the joint
// frames. It must equal, bit for bit, the general path through the motion table that every other
// Jacobian in the library uses, and central differences.
TEST(JacobianRevoluteChain, DirectColumnsEqualTheMotionTableAndDifferences) {
  std::mt19937_64 rng(31);
  std::vector<JointSpec> joints;
  for (int k = 0; k < 7; ++k)
    joints.push_back(joint("j" + std::to_string(k), k == 0 ? "" : "j" + std::to_string(k - 1),
                           JointType::Revolute, rigid(randomUnit(rng) * 0.2, randomRotation(rng))));
  joints.push_back(joint("tool", "j6", JointType::Fixed, rigid({0, 0, 0.1}, randomRotation(rng))));
  joints.push_back(joint("side", "j2", JointType::Revolute, rigid({0.1, 0, 0}, randomRotation(rng))));
  const Skeleton skeleton(std::move(joints), {effector("tcp", "tool", {0.0, 0.05, 0.1}, randomRotation(rng)),
                                              effector("branch", "side", {0.1, 0.0, 0.0})});
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd dofs(skeleton.dofCount());
    for (Eigen::Index i = 0; i < dofs.size(); ++i) dofs[i] = uniform(rng, -kPi, kPi);
    const KinematicState state = forwardKinematics(skeleton, dofs);
    for (int e = 0; e < skeleton.effectorCount(); ++e) {
      Eigen::MatrixXd direct;
      effectorJacobian(skeleton, dofs, state, e, direct);
      Eigen::MatrixXd general = Eigen::MatrixXd::Zero(6, skeleton.dofCount());
      DofMotion motion;
      detail::computeDofMotion(skeleton, dofs, state, motion);
      detail::forEachEffectorColumn(
          skeleton, motion, state, e,
          [&](int column, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
            general.block<3, 1>(0, column) = linear;
            general.block<3, 1>(3, column) = angular;
          });
      EXPECT_EQ(direct, general) << "effector " << e;
      EXPECT_LT(relativeError(direct, numericEffectorJacobian(skeleton, dofs, e, 1e-6)), 1e-8);
    }
  }
}

TEST(JacobianMixed, SmallRotationVectorsMatchToo) {
  // Rotation vectors near zero exercise the series branches of leftJacobian.
  std::mt19937_64 rng(22);
  const Skeleton skeleton = mixedChain(rng);
  KinematicState state;
  Eigen::MatrixXd analytic;
  for (double angle : {0.0, 1e-9, 1e-5, 2e-4, kPi - 0.05}) {
    Eigen::VectorXd dofs = Eigen::VectorXd::Zero(12);
    dofs.segment<3>(3) = randomUnit(rng) * angle;
    dofs.segment<3>(6) = randomUnit(rng) * angle;
    dofs[9] = 0.4;
    forwardKinematics(skeleton, dofs, state);
    effectorJacobian(skeleton, dofs, state, 0, analytic);
    // Near pi the step must stay away from the log's branch cut; h = 1e-6 keeps |r| < pi.
    const Eigen::MatrixXd numeric = numericEffectorJacobian(skeleton, dofs, 0, 1e-6);
    EXPECT_LT(relativeError(analytic, numeric), 1e-7) << angle;
  }
}

TEST(JacobianPlanar, TranslationAndPlanarRevolutesMatchCentralDifferences) {
  const Skeleton lamp({joint("base", "", JointType::PlanarTranslation, Offset::planar(0.5, 0.5, 0.3)),
                       joint("j1", "base", JointType::PlanarRevolute, Offset::planar(0, 0.2)),
                       joint("j2", "j1", JointType::PlanarRevolute, Offset::planar(2.0, 0, -0.4)),
                       joint("j3", "j2", JointType::PlanarRevolute, Offset::planar(1.5, 0))},
                      {effector("head", "j3", {0.5, 0.1, 0}), effector("knee", "j2", {0, 0, 0})});
  ASSERT_EQ(lamp.dimension(), 2);
  std::mt19937_64 rng(23);
  KinematicState state;
  Eigen::MatrixXd analytic;
  for (int pose = 0; pose < 50; ++pose) {
    Eigen::VectorXd dofs(5);
    for (int i = 0; i < 5; ++i) dofs[i] = uniform(rng, -3, 3);
    forwardKinematics(lamp, dofs, state);
    for (int e = 0; e < 2; ++e) {
      effectorJacobian(lamp, dofs, state, e, analytic);
      EXPECT_LT(relativeError(analytic, numericEffectorJacobian(lamp, dofs, e, 1e-5)), 1e-7) << pose;
      // Only x, y and rotation about z are meaningful in 2D; the others vanish.
      EXPECT_LT(analytic.row(2).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LT(analytic.row(3).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LT(analytic.row(4).cwiseAbs().maxCoeff(), 1e-15);
    }
    effectorJacobian(lamp, dofs, state, 0, analytic);
    // Closed form for the head: the translation columns are the rotated base axes, each revolute
    // column is z x (head - joint), and the angular row is 1 for the revolutes.
    const Eigen::Vector3d head = state.effectors[0].translation;
    EXPECT_NEAR(analytic(0, 0), std::cos(0.3), 1e-15);
    EXPECT_NEAR(analytic(1, 0), std::sin(0.3), 1e-15);
    EXPECT_NEAR(analytic(0, 1), -std::sin(0.3), 1e-15);
    for (int k = 1; k <= 3; ++k) {
      const Eigen::Vector3d lever = head - state.joints[static_cast<size_t>(k)].translation;
      EXPECT_NEAR(analytic(0, k + 1), -lever.y(), 1e-14);
      EXPECT_NEAR(analytic(1, k + 1), lever.x(), 1e-14);
      EXPECT_EQ(analytic(5, k + 1), 1.0);
    }
    // The knee effector on j2 does not depend on j3.
    effectorJacobian(lamp, dofs, state, 1, analytic);
    EXPECT_TRUE(analytic.col(4).isZero(0.0));
  }
}

TEST(JacobianErrors, BadArguments) {
  const Skeleton skeleton({joint("a", "", JointType::PlanarRevolute)}, {effector("tip", "a", {1, 0, 0})});
  const Skeleton other({joint("a", "", JointType::PlanarRevolute), joint("b", "a", JointType::Fixed)},
                       {effector("tip", "b", {1, 0, 0}), effector("mid", "a", {1, 0, 0})});
  const Eigen::VectorXd dofs = Eigen::VectorXd::Constant(1, 0.3);
  KinematicState state = forwardKinematics(skeleton, dofs);
  Eigen::MatrixXd jacobian;
  EXPECT_EQ(thrownField([&] { effectorJacobian(skeleton, dofs, state, 1, jacobian); }), "effector");
  EXPECT_EQ(thrownField([&] { effectorJacobian(skeleton, dofs, state, -1, jacobian); }), "effector");
  EXPECT_EQ(thrownField([&] { effectorJacobian(skeleton, Eigen::Vector2d(0, 0), state, 0, jacobian); }),
            "dofs");
  EXPECT_EQ(thrownField([&] { effectorJacobian(other, dofs, state, 0, jacobian); }), "state");
  EXPECT_EQ(thrownField([&] { effectorJacobian(skeleton, dofs, KinematicState{}, 0, jacobian); }), "state");
  EXPECT_EQ(thrownField([&] { effectorJacobian(skeleton, dofs, state, 0, jacobian); }), "<nothing thrown>");
  EXPECT_NEAR(jacobian(0, 0), -std::sin(0.3), 1e-15);
  EXPECT_NEAR(jacobian(1, 0), std::cos(0.3), 1e-15);
}

// ---------------------------------------------------------------------------------------------
// finiteDifferenceJacobian() and checkJacobian() on a problem with a known Jacobian.

bool smoothResiduals(const Eigen::VectorXd& x, Eigen::VectorXd& r) {
  r[0] = x[0] * x[0] * x[1];
  r[1] = std::sin(x[0]) + x[2] * x[2] * x[2];
  r[2] = std::exp(x[1]) * x[2];
  r[3] = 5.0 * x[0] - 2.0 * x[2];
  return true;
}

bool smoothJacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& j) {
  j << 2 * x[0] * x[1], x[0] * x[0], 0,          //
      std::cos(x[0]), 0, 3 * x[2] * x[2],        //
      0, std::exp(x[1]) * x[2], std::exp(x[1]),  //
      5, 0, -2;
  return true;
}

TEST(JacobianCheck, CorrectAnalyticJacobianPasses) {
  FunctionProblem problem(4, 3, smoothResiduals, smoothJacobian);
  std::mt19937_64 rng(24);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d x(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
    const JacobianCheck check = checkJacobian(problem, x);
    EXPECT_TRUE(check.passed) << check.maxRelativeError;
    EXPECT_LT(check.maxRelativeError, 1e-8);
    EXPECT_LE(check.maxAbsoluteError, 1e-8 * std::max(1.0, check.numeric.cwiseAbs().maxCoeff()));
    EXPECT_EQ(check.analytic.rows(), 4);
    EXPECT_EQ(check.numeric.cols(), 3);
    Eigen::MatrixXd expected(4, 3);
    smoothJacobian(x, expected);
    EXPECT_EQ(check.analytic, expected);
    EXPECT_GE(check.worstRow, 0);
    EXPECT_GE(check.worstColumn, 0);
  }
}

TEST(JacobianCheck, WrongEntryIsFoundAndFails) {
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 3; ++column) {
      FunctionProblem problem(4, 3, smoothResiduals,
                              [row, column](const Eigen::VectorXd& x, Eigen::MatrixXd& j) {
                                smoothJacobian(x, j);
                                j(row, column) += 1e-3 * std::max(1.0, std::abs(j(row, column)));
                                return true;
                              });
      const JacobianCheck check = checkJacobian(problem, Eigen::Vector3d(0.7, -0.3, 1.1));
      EXPECT_FALSE(check.passed);
      EXPECT_EQ(check.worstRow, row);
      EXPECT_EQ(check.worstColumn, column);
      EXPECT_NEAR(check.maxRelativeError, 1e-3, 1e-6);
      // A loose enough tolerance accepts it.
      EXPECT_TRUE(checkJacobian(problem, Eigen::Vector3d(0.7, -0.3, 1.1), 2e-3).passed);
    }
  }
}

TEST(JacobianCheck, BadInputsThrow) {
  FunctionProblem noJacobian(4, 3, smoothResiduals);
  FunctionProblem problem(4, 3, smoothResiduals, smoothJacobian);
  FunctionProblem failing(
      1, 1,
      [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r[0] = x[0];
        return x[0] < 1.0;
      },
      [](const Eigen::VectorXd&, Eigen::MatrixXd& j) {
        j(0, 0) = 1.0;
        return true;
      });
  EXPECT_EQ(thrownField([&] { checkJacobian(noJacobian, Eigen::Vector3d(0, 0, 0)); }), "problem");
  EXPECT_EQ(thrownField([&] { checkJacobian(problem, Eigen::Vector2d(0, 0)); }), "x");
  EXPECT_EQ(thrownField([&] { checkJacobian(problem, Eigen::Vector3d(0, std::nan(""), 0)); }), "x[1]");
  EXPECT_EQ(thrownField([&] { checkJacobian(problem, Eigen::Vector3d(0, 0, 0), std::nan("")); }),
            "tolerance");
  EXPECT_EQ(thrownField([&] { checkJacobian(failing, Eigen::VectorXd::Constant(1, 2.0)); }), "x");
  // Near the domain edge the central difference steps outside it.
  EXPECT_EQ(thrownField([&] { checkJacobian(failing, Eigen::VectorXd::Constant(1, 1.0 - 1e-9)); }), "x");
}

TEST(JacobianFiniteDifference, CentralIsMuchMoreAccurateThanForward) {
  FunctionProblem problem(4, 3, smoothResiduals, smoothJacobian);
  std::mt19937_64 rng(25);
  Eigen::MatrixXd forward, central, exact(4, 3);
  Eigen::VectorXd scratchX, scratchR, r(4);
  double forwardWorst = 0.0, centralWorst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d x(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
    smoothResiduals(x, r);
    smoothJacobian(x, exact);
    EXPECT_EQ(finiteDifferenceJacobian(problem, x, r, JacobianMode::ForwardDifference, 0.0, forward, scratchX,
                                       scratchR),
              3);
    EXPECT_EQ(finiteDifferenceJacobian(problem, x, r, JacobianMode::CentralDifference, 0.0, central, scratchX,
                                       scratchR),
              6);
    const double forwardError = relativeError(forward, exact), centralError = relativeError(central, exact);
    EXPECT_LT(forwardError, 1e-6);
    EXPECT_LT(centralError, 1e-9);
    forwardWorst = std::max(forwardWorst, forwardError);
    centralWorst = std::max(centralWorst, centralError);
    EXPECT_EQ(scratchX, Eigen::VectorXd(x));  // the perturbation is undone
  }
  EXPECT_LT(centralWorst * 100.0, forwardWorst);
  // A larger explicit step makes forward differences worse (error O(h)).
  const Eigen::Vector3d x(0.5, 0.5, 0.5);
  smoothResiduals(x, r);
  smoothJacobian(x, exact);
  finiteDifferenceJacobian(problem, x, r, JacobianMode::ForwardDifference, 1e-3, forward, scratchX, scratchR);
  EXPECT_GT(relativeError(forward, exact), 1e-5);
  EXPECT_LT(relativeError(forward, exact), 1e-2);
}

TEST(JacobianFiniteDifference, FailedEvaluationReturnsMinusOne) {
  FunctionProblem problem(1, 2, [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    r[0] = std::sqrt(x[1]);  // NaN for x[1] < 0
    return x[0] < 1.0;
  });
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd scratchX, scratchR, r = Eigen::VectorXd::Constant(1, 0.0);
  EXPECT_EQ(finiteDifferenceJacobian(problem, Eigen::Vector2d(1.0, 1.0), r, JacobianMode::ForwardDifference,
                                     0.0, jacobian, scratchX, scratchR),
            -1);
  EXPECT_EQ(finiteDifferenceJacobian(problem, Eigen::Vector2d(0.0, 0.0), r, JacobianMode::CentralDifference,
                                     0.0, jacobian, scratchX, scratchR),
            -1);
  EXPECT_EQ(finiteDifferenceJacobian(problem, Eigen::Vector2d(0.0, 4.0), r, JacobianMode::CentralDifference,
                                     0.0, jacobian, scratchX, scratchR),
            4);
  EXPECT_NEAR(jacobian(0, 1), 0.25, 1e-10);
  EXPECT_NEAR(jacobian(0, 0), 0.0, 1e-15);
}

}  // namespace
}  // namespace articulate
