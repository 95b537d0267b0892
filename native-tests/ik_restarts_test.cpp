// Restarts that cannot do better leave the pose alone (minimal change), a joint held at a bound
// of a full turn goes on from the same pose turned back, and skeletons with nothing to move are
// answered without a solve.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "articulate/error.h"
#include "articulate/formats/io.h"
#include "articulate/formats/urdf.h"
#include "articulate/kinematics/kinematics.h"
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

TEST(IkRestarts, AtAFullTurnBoundGoOnFromTheSamePoseTurnedBack) {
  // A UR5 (every joint +-2 pi): its shoulder lift 0.01 rad short of +2 pi, the target the pose
  // with the lift 0.03 further. On this side of the bound it is out of reach; the same pose with
  // the lift a full turn back (0.02 rad) reaches it, and no other joint needs to move.
  const Skeleton ur5 =
      skeletonFromUrdf(readTextFile(std::string(ARTICULATE_TEST_DATA_DIR) + "/urdf/ur5.urdf"));
  const int lift = ur5.dofIndex("shoulder_lift_joint"), flange = ur5.effectorIndex("flange");
  const double turn = 2.0 * static_cast<double>(EIGEN_PI);
  ASSERT_NEAR(ur5.upperLimits()[lift] - ur5.lowerLimits()[lift], 2.0 * turn, 1e-12);
  Eigen::VectorXd start(6);
  start << 0.4, turn - 0.01, -1.2, 0.7, 1.1, 0.3;
  Eigen::VectorXd past = start;
  past[lift] += 0.03;
  const KinematicState state = forwardKinematics(ur5, past);
  const IkTarget pose = IkTarget::atPose(flange, state.effectors[flange].translation,
                                         Eigen::Quaterniond(state.effectors[flange].rotation));
  IkSolver solver(ur5);
  const IkResult result = solver.solve({pose}, start, IkOptions{});
  EXPECT_TRUE(result.reached);
  EXPECT_EQ(result.attempts, 2);  // the first, held at the bound; then the turned one
  Eigen::VectorXd expected = past;
  expected[lift] -= turn;
  EXPECT_LT((result.dofs - expected).cwiseAbs().maxCoeff(), 1e-5) << result.dofs.transpose();
  // A position alone is redundant, so a reaching restart is slid toward the start: toward the
  // start turned the same full turn (the pose on the screen), not back to another branch. From
  // a drag's frame with the lift at +2 pi, the lift and elbow 0.05 further: the first attempt
  // stalls 11 mm short, and the result keeps every other joint within 0.02 rad.
  Eigen::VectorXd frame(6);
  frame << 3.698, turn, 0.948, -0.726, 0.967, -4.139;
  Eigen::VectorXd further = frame;
  further[lift] += 0.05;
  further[lift + 1] += 0.05;
  const KinematicState ahead = forwardKinematics(ur5, further);
  const IkTarget position = IkTarget::atPosition(flange, ahead.effectors[flange].translation);
  const IkResult slid = solver.solve({position}, frame, IkOptions{});
  EXPECT_TRUE(slid.reached);
  EXPECT_TRUE(slid.redundant);
  EXPECT_EQ(slid.attempts, 2);
  further[lift] -= turn;
  EXPECT_LT((slid.dofs - further).cwiseAbs().maxCoeff(), 0.02) << slid.dofs.transpose();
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
