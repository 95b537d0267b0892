// Restarts that cannot do better leave the pose alone (minimal change), and skeletons with
// nothing to move are answered without a solve.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "articulate/error.h"
#include "articulate/formats/urdf.h"
#include "articulate/problems/ik.h"

namespace articulate {
namespace {

// A head on the base that turns freely about z and moves none of the arm's links: like a robot's
// head beside its gripper arm. Closes the <robot> element.
const std::string kHead = R"(
  <link name="head"/>
  <joint name="head_swivel" type="continuous">
    <parent link="base"/><child link="head"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/>
  </joint>
</robot>)";

// A swinging arm (1 m, +-0.5 rad about z) with a tip, and the head.
const std::string kArmAndHead = R"(<robot name="arm_and_head">
  <link name="base"/>
  <link name="arm"/>
  <link name="tip"/>
  <joint name="swing" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="tip_mount" type="fixed">
    <parent link="arm"/><child link="tip"/><origin xyz="1 0 0"/>
  </joint>)" + kHead;

// A two-link arm (1 m and 0.8 m, about z) with the head.
const std::string kTwoLinksAndHead = R"(<robot name="two_links_and_head">
  <link name="base"/>
  <link name="upper"/>
  <link name="fore"/>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="tip_mount" type="fixed">
    <parent link="fore"/><child link="tip"/><origin xyz="0.8 0 0"/>
  </joint>)" + kHead;

// The same arm with its joint fixed: no DOF at all.
const char* const kFixedArm = R"(<robot name="fixed_arm">
  <link name="base"/>
  <link name="tip"/>
  <joint name="tip_mount" type="fixed">
    <parent link="base"/><child link="tip"/><origin xyz="1 0 0"/>
  </joint>
</robot>)";

TEST(IkRestarts, AtATargetOutOfTheirReachKeepTheFirstClosestReach) {
  const Skeleton robot = skeletonFromUrdf(kArmAndHead);
  ASSERT_EQ(robot.dofCount(), 2);
  const int swing = robot.dofIndex("swing"), head = robot.dofIndex("head_swivel");
  IkSolver solver(robot);
  // Behind the base at the arm's own radius: no distance bound proves it unreachable, so all the
  // default restarts run. The closest reaches are the two limits, the first attempt's +0.5 and
  // -0.5, closer by a relative 2e-6 (the target lies 1e-6 m toward it), which restarts seeded
  // there find; seeds give the head any angle, which moves nothing.
  const IkTarget behind = IkTarget::atPosition(robot.effectorIndex("tip"), Eigen::Vector3d(-1.0, -1e-6, 0.0));
  Eigen::VectorXd start(2);
  start[swing] = 0.1;
  start[head] = 0.3;
  IkOptions options;
  const IkResult restarted = solver.solve({behind}, start, options);
  options.restarts = 0;
  const IkResult first = solver.solve({behind}, start, options);
  EXPECT_FALSE(restarted.reached);
  EXPECT_GT(restarted.attempts, 1);
  EXPECT_NEAR(first.dofs[swing], 0.5, 1e-9);
  // Nothing came closer: the first attempt's pose is kept, the head where it was.
  EXPECT_EQ(restarted.dofs[head], 0.3);
  EXPECT_EQ(restarted.dofs[swing], first.dofs[swing]);
  EXPECT_EQ(restarted.summary.finalCost, first.summary.finalCost);
}

TEST(IkRestarts, ThatReachKeepTheDofsThatMoveNoTargetAtTheStart) {
  const Skeleton robot = skeletonFromUrdf(kTwoLinksAndHead);
  ASSERT_EQ(robot.dofCount(), 3);
  const int head = robot.dofIndex("head_swivel");
  IkSolver solver(robot);
  // Stretched along x toward a target on the x axis: J^T r = 0, so the first attempt stops at
  // once and a restart from the workspace table reaches; its seed's head angle must not stay.
  Eigen::VectorXd start = Eigen::VectorXd::Zero(3);
  start[head] = -2.0;
  const IkTarget target = IkTarget::atPosition(robot.effectorIndex("tip"), Eigen::Vector3d(1.5, 0.0, 0.0));
  const IkResult result = solver.solve({target}, start, IkOptions{});
  EXPECT_TRUE(result.reached);
  EXPECT_GT(result.attempts, 1);
  EXPECT_EQ(result.dofs[head], -2.0);
}

TEST(IkRestarts, ASkeletonWithoutDofsReportsItsTargets) {
  const Skeleton fixed = skeletonFromUrdf(kFixedArm);
  ASSERT_EQ(fixed.dofCount(), 0);
  IkSolver solver(fixed);
  const int tip = fixed.effectorIndex("tip");
  // Where the tip already is: reached without an iteration.
  const IkResult here = solver.solve({IkTarget::atPosition(tip, Eigen::Vector3d(1.0, 0.0, 0.0))},
                                     Eigen::VectorXd(), IkOptions{});
  EXPECT_TRUE(here.reached);
  EXPECT_EQ(here.summary.reason, TerminationReason::ConvergedOnResidual);
  EXPECT_EQ(here.dofs.size(), 0);
  EXPECT_EQ(here.totalIterations, 0);
  EXPECT_EQ(here.summary.finalCost, 0.0);
  // Elsewhere: the distance is reported, the cost is its square, and nothing can lower it.
  const IkResult away = solver.solve({IkTarget::atPosition(tip, Eigen::Vector3d(1.0, 2.0, 0.0))},
                                     Eigen::VectorXd(), IkOptions{});
  EXPECT_FALSE(away.reached);
  EXPECT_EQ(away.summary.reason, TerminationReason::ConvergedOnGradient);
  EXPECT_DOUBLE_EQ(away.targets[0].positionError, 2.0);
  EXPECT_DOUBLE_EQ(away.summary.finalCost, 4.0);
  EXPECT_EQ(away.summary.initialCost, away.summary.finalCost);
  EXPECT_EQ(away.attempts, 0);
  // There is no Jacobian to check, and the error says why.
  try {
    solver.checkJacobian({IkTarget::atPosition(tip, Eigen::Vector3d(1.0, 2.0, 0.0))}, Eigen::VectorXd());
    ADD_FAILURE() << "checkJacobian on a skeleton without DOFs did not throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "skeleton");
    EXPECT_NE(std::string(e.what()).find("no DOFs"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace articulate
