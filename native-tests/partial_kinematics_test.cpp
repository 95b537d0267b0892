// The IK residuals place only the joints and effectors their targets read
// (detail::forwardKinematicsOfJoints, computeDofMotionOfJoints): those frames and motions must be
// bit-identical to the full pass, on a URDF robot whose fingers and extra links are off the path.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "articulate/formats/urdf.h"
#include "articulate/presets/presets.h"
#include "articulate/problems/ik.h"
#include "kinematics/jacobian_columns.h"
#include "test_support.h"

namespace articulate {
namespace {

std::string dataPath(const std::string& name) {
  return std::string(ARTICULATE_TEST_DATA_DIR) + "/urdf/" + name;
}

TEST(PartialKinematics, PathFramesAndMotionsMatchTheFullPass) {
  const Skeleton robot = loadUrdf(dataPath("panda.urdf"));
  const int hand = robot.effectorIndex("panda_hand");
  std::vector<int> joints, effectors{hand};
  std::vector<char> onPath(static_cast<size_t>(robot.jointCount()), 0);
  for (int k = robot.effectorJoint(hand); k >= 0; k = robot.parentIndex(k))
    onPath[static_cast<size_t>(k)] = 1;
  for (int k = 0; k < robot.jointCount(); ++k)
    if (onPath[static_cast<size_t>(k)]) joints.push_back(k);
  ASSERT_LT(static_cast<int>(joints.size()), robot.jointCount());  // the fingers are off the path

  std::mt19937_64 rng(99);
  KinematicState full, partial;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = testing::randomPose(robot, rng);
    forwardKinematicsUnchecked(robot, q, full);
    detail::computeDofMotion(robot, q, full, full.motion);
    detail::forwardKinematicsOfJoints(robot, q, partial, joints, effectors);
    detail::computeDofMotionOfJoints(robot, q, partial, joints, partial.motion);
    for (int k : joints) {
      const size_t i = static_cast<size_t>(k);
      EXPECT_EQ(partial.joints[i].translation, full.joints[i].translation) << k;
      EXPECT_EQ(partial.joints[i].rotation, full.joints[i].rotation) << k;
      EXPECT_EQ(partial.jointBases[i].rotation, full.jointBases[i].rotation) << k;
    }
    EXPECT_EQ(partial.effectors[static_cast<size_t>(hand)].translation,
              full.effectors[static_cast<size_t>(hand)].translation);
    EXPECT_EQ(partial.effectors[static_cast<size_t>(hand)].rotation,
              full.effectors[static_cast<size_t>(hand)].rotation);
    detail::forEachEffectorColumn(
        robot, partial.motion, partial, hand,
        [&](int dof, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
          const size_t slot = static_cast<size_t>(dof);
          EXPECT_EQ(partial.motion.axis[slot], full.motion.axis[slot]) << dof;
          EXPECT_EQ(partial.motion.origin[slot], full.motion.origin[slot]) << dof;
          (void)linear;
          (void)angular;
        });
  }
}

// The IK residuals of revolute-z arms place frames without the z joints' base frames
// (detail::forwardKinematicsWithoutZBases): every joint and effector frame, and the base frames of
// the other joint kinds, must be bit-identical to the full pass, over the whole tree and a path;
// on the humanoid too, whose ball joints keep their bases.
TEST(PartialKinematics, FramesWithoutZBasesMatchTheFullPass) {
  const Skeleton robot = loadUrdf(dataPath("panda.urdf"));
  const Skeleton body = humanoid();
  const int hand = robot.effectorIndex("panda_hand");
  std::vector<int> joints, effectors{hand};
  for (int k = robot.effectorJoint(hand); k >= 0; k = robot.parentIndex(k)) joints.insert(joints.begin(), k);
  std::mt19937_64 rng(98);
  for (int trial = 0; trial < 30; ++trial) {
    for (const Skeleton* skeleton : {&robot, &body}) {
      const bool partialPath = skeleton == &robot && trial % 2 == 1;
      const Eigen::VectorXd q = testing::randomPose(*skeleton, rng);
      KinematicState full, lean;
      forwardKinematicsUnchecked(*skeleton, q, full);
      detail::forwardKinematicsWithoutZBases(*skeleton, q, lean, partialPath ? &joints : nullptr,
                                             partialPath ? &effectors : nullptr);
      std::vector<int> placed = joints;
      if (!partialPath) {
        placed.clear();
        for (int k = 0; k < skeleton->jointCount(); ++k) placed.push_back(k);
      }
      for (int k : placed) {
        const size_t i = static_cast<size_t>(k);
        EXPECT_EQ(lean.joints[i].translation, full.joints[i].translation) << k;
        EXPECT_EQ(lean.joints[i].rotation, full.joints[i].rotation) << k;
        if (!detail::turnsAboutZ(skeleton->compiled(k))) {
          EXPECT_EQ(lean.jointBases[i].rotation, full.jointBases[i].rotation) << k;
          EXPECT_EQ(lean.jointBases[i].translation, full.jointBases[i].translation) << k;
        }
      }
      for (int e = 0; e < skeleton->effectorCount(); ++e) {
        if (partialPath && e != hand) continue;
        const size_t i = static_cast<size_t>(e);
        EXPECT_EQ(lean.effectors[i].translation, full.effectors[i].translation) << e;
        EXPECT_EQ(lean.effectors[i].rotation, full.effectors[i].rotation) << e;
      }
    }
  }
}

// The IK Jacobian on the partial path still matches central differences, with a target on the
// hand (partial) and with one on a finger too (a different, larger path).
TEST(PartialKinematics, IkJacobianOnAPartialPathMatchesDifferences) {
  const Skeleton robot = loadUrdf(dataPath("panda.urdf"));
  IkSolver solver(robot);
  std::mt19937_64 rng(5);
  const int hand = robot.effectorIndex("panda_hand");
  const int finger = robot.effectorIndex("panda_leftfinger");
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = testing::randomPose(robot, rng);
    const IkTarget onHand =
        IkTarget::atPose(hand, Eigen::Vector3d(0.3, 0.1, 0.5), Eigen::Quaterniond::Identity());
    const IkTarget onFinger = IkTarget::atPosition(finger, Eigen::Vector3d(0.2, -0.1, 0.4));
    for (const std::vector<IkTarget>& targets :
         {std::vector<IkTarget>{onHand}, std::vector<IkTarget>{onHand, onFinger}}) {
      const JacobianCheck check = solver.checkJacobian(targets, q, IkOptions{});
      EXPECT_LE(check.maxAbsoluteError, 1e-7) << targets.size();
    }
  }
}

}  // namespace
}  // namespace articulate
