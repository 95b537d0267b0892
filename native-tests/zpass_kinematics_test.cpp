// The revolute-z pass (detail::ZPass): skeletons whose joints are all fixed or revolute about z,
// with identity or quarter-turn offsets, take a forward-kinematics pass of their own. Its frames
// must be bit-identical to the general path's, which each test gets from a twin skeleton: the same
// joints plus a prismatic joint on a root of its own, which disqualifies the pass without changing
// any other joint's arithmetic. They must also agree with a plain product of transforms.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "articulate/formats/urdf.h"
#include "articulate/kinematics/kinematics.h"
#include "articulate/presets/presets.h"
#include "kinematics/jacobian_columns.h"
#include "test_support.h"

namespace articulate {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

std::string urdfPath(const std::string& name) {
  return std::string(ARTICULATE_TEST_DATA_DIR) + "/urdf/" + name;
}

bool sameBits(const Frame& a, const Frame& b) {
  return std::memcmp(a.rotation.data(), b.rotation.data(), sizeof(double) * 9) == 0 &&
         std::memcmp(a.translation.data(), b.translation.data(), sizeof(double) * 3) == 0;
}

// `skeleton` plus a prismatic joint on a root of its own (so the general path places it).
Skeleton generalTwin(const Skeleton& skeleton) {
  std::vector<JointSpec> joints = skeleton.joints();
  JointSpec slider;
  slider.name = "twin_slider";
  slider.type = JointType::Prismatic;
  slider.axis = Eigen::Vector3d::UnitX();
  joints.push_back(slider);
  return Skeleton(joints, skeleton.effectors(), skeleton.name());
}

// `skeleton` without joint `cut` and what hangs below it (a URDF arm's hand and fingers).
Skeleton cutAt(const Skeleton& skeleton, const std::string& cut) {
  std::vector<JointSpec> joints;
  std::vector<char> dropped(static_cast<size_t>(skeleton.jointCount()), 0);
  for (int k = 0; k < skeleton.jointCount(); ++k) {
    const int parent = skeleton.parentIndex(k);
    dropped[static_cast<size_t>(k)] =
        skeleton.joint(k).name == cut || (parent >= 0 && dropped[static_cast<size_t>(parent)]);
    if (!dropped[static_cast<size_t>(k)]) joints.push_back(skeleton.joint(k));
  }
  std::vector<EffectorSpec> effectors;
  for (const EffectorSpec& e : skeleton.effectors())
    if (!dropped[static_cast<size_t>(skeleton.jointIndex(e.joint))]) effectors.push_back(e);
  return Skeleton(joints, effectors, skeleton.name());
}

// A pose with some exact zeros and quarter turns (whose sines and cosines are exact, so frames hold
// signed zeros) among random values.
Eigen::VectorXd mixedPose(const Skeleton& skeleton, std::mt19937_64& rng, int trial) {
  Eigen::VectorXd q = testing::randomPose(skeleton, rng, 3.0);
  if (trial % 3 == 0)
    for (Eigen::Index i = 0; i < q.size(); ++i)
      if (rng() % 2 == 0)
        q[i] = static_cast<double>(static_cast<int>(rng() % 5) - 2) * (rng() % 2 ? kHalfPi : 0.0);
  return q;
}

// Frames of the pass and of the general path (by the twin, joints matched by name) over poses;
// also the pass without z bases (detail::forwardKinematicsWithoutZBases) for the joint frames.
void expectPassMatchesGeneralPath(const Skeleton& skeleton, uint64_t seed) {
  ASSERT_FALSE(skeleton.zPass().joints.empty()) << skeleton.name() << " should take the pass";
  const Skeleton twin = generalTwin(skeleton);
  ASSERT_TRUE(twin.zPass().joints.empty());
  std::mt19937_64 rng(seed);
  KinematicState fast, lean, general;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::VectorXd q = mixedPose(skeleton, rng, trial);
    Eigen::VectorXd qt = twin.restPose();
    for (int d = 0; d < skeleton.dofCount(); ++d)
      qt[twin.dofIndex(skeleton.dofNames()[static_cast<size_t>(d)])] = q[d];
    forwardKinematics(skeleton, q, fast);
    detail::forwardKinematicsWithoutZBases(skeleton, q, lean, nullptr, nullptr);
    forwardKinematics(twin, qt, general);
    for (int k = 0; k < skeleton.jointCount(); ++k) {
      const size_t i = static_cast<size_t>(k),
                   t = static_cast<size_t>(twin.jointIndex(skeleton.joint(k).name));
      EXPECT_TRUE(sameBits(fast.joints[i], general.joints[t])) << skeleton.name() << " joint " << k;
      EXPECT_TRUE(sameBits(fast.jointBases[i], general.jointBases[t])) << skeleton.name() << " base " << k;
      EXPECT_TRUE(sameBits(lean.joints[i], general.joints[t])) << skeleton.name() << " lean joint " << k;
      if (!detail::turnsAboutZ(skeleton.compiled(k))) {
        EXPECT_TRUE(sameBits(lean.jointBases[i], general.jointBases[t]))
            << skeleton.name() << " lean base " << k;
      }
    }
    for (int e = 0; e < skeleton.effectorCount(); ++e) {
      EXPECT_TRUE(
          sameBits(fast.effectors[static_cast<size_t>(e)], general.effectors[static_cast<size_t>(e)]));
      EXPECT_TRUE(
          sameBits(lean.effectors[static_cast<size_t>(e)], general.effectors[static_cast<size_t>(e)]));
    }
  }
}

// World frames by a plain product of transforms: parent * offset * rotation about z.
std::vector<Eigen::Isometry3d> productOfTransforms(const Skeleton& skeleton, const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> world(static_cast<size_t>(skeleton.jointCount()));
  for (int k = 0; k < skeleton.jointCount(); ++k) {
    const JointSpec& joint = skeleton.joint(k);
    Eigen::Isometry3d local = Eigen::Translation3d(joint.offset.translation) * joint.offset.rotation;
    if (joint.type != JointType::Fixed)
      local = local * Eigen::AngleAxisd(q[skeleton.firstDof(k)], Eigen::Vector3d::UnitZ());
    const int parent = skeleton.parentIndex(k);
    world[static_cast<size_t>(k)] = parent < 0 ? local : world[static_cast<size_t>(parent)] * local;
  }
  return world;
}

void expectPassMatchesProduct(const Skeleton& skeleton, uint64_t seed) {
  std::mt19937_64 rng(seed);
  KinematicState state;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::VectorXd q = mixedPose(skeleton, rng, trial);
    forwardKinematics(skeleton, q, state);
    const std::vector<Eigen::Isometry3d> world = productOfTransforms(skeleton, q);
    for (int k = 0; k < skeleton.jointCount(); ++k) {
      const Frame& frame = state.joints[static_cast<size_t>(k)];
      EXPECT_LT((frame.rotation - world[static_cast<size_t>(k)].rotation()).cwiseAbs().maxCoeff(), 1e-14)
          << k;
      EXPECT_LT((frame.translation - world[static_cast<size_t>(k)].translation()).cwiseAbs().maxCoeff(),
                1e-14)
          << k;
    }
  }
}

Eigen::Vector3d randomPoint(std::mt19937_64& rng, double size) {
  return Eigen::Vector3d(testing::uniform(rng, -size, size), testing::uniform(rng, -size, size),
                         testing::uniform(rng, -size, size));
}

// A random tree of revolute-z and fixed joints with identity or quarter-turn offsets, several
// roots, effectors with quarter-turn rotations; more joints than one batch of sines (32).
Skeleton randomZTree(uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::vector<JointSpec> joints;
  for (int k = 0; k < count; ++k) {
    JointSpec joint;
    joint.name = "j" + std::to_string(k);
    if (k >= 2)
      joint.parent = "j" + std::to_string(rng() % 4 == 0 ? rng() % static_cast<uint64_t>(k)
                                                         : static_cast<uint64_t>(k - 1));
    joint.type = rng() % 4 == 0 ? JointType::Fixed : JointType::Revolute;
    joint.axis = Eigen::Vector3d::UnitZ();
    const uint64_t turn = rng() % 4;  // none, a quarter turn, a half turn, a cycle of the axes
    if (turn == 1 || turn == 2)
      joint.offset.rotation = Eigen::AngleAxisd(static_cast<double>(turn) * (rng() % 2 ? kHalfPi : -kHalfPi),
                                                Eigen::Vector3d::Unit(static_cast<int>(rng() % 3)));
    if (turn == 3) joint.offset.rotation = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5);
    if (rng() % 5 != 0) joint.offset.translation = randomPoint(rng, 0.3);
    joints.push_back(joint);
  }
  std::vector<EffectorSpec> effectors;
  for (int e = 0; e < 4; ++e) {
    EffectorSpec effector;
    effector.name = "e" + std::to_string(e);
    effector.joint = "j" + std::to_string(rng() % static_cast<uint64_t>(count));
    effector.point = randomPoint(rng, 1.0);
    if (e % 2) effector.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(-kHalfPi, Eigen::Vector3d::UnitY()));
    effectors.push_back(effector);
  }
  return Skeleton(joints, effectors, "random-z-tree");
}

TEST(ZPassKinematics, PresetsMatchTheGeneralPathBitForBit) {
  expectPassMatchesGeneralPath(pandaArm(), 1);
  expectPassMatchesGeneralPath(twoLinkArm(), 2);
  EXPECT_TRUE(humanoid().zPass().joints.empty());  // ball joints: the general path
  EXPECT_TRUE(lamp().zPass().joints.empty());      // a planar translation
}

TEST(ZPassKinematics, UrdfArmsMatchTheGeneralPathBitForBit) {
  expectPassMatchesGeneralPath(loadUrdf(urdfPath("ur5.urdf")), 3);
  const Skeleton panda = loadUrdf(urdfPath("panda.urdf"));
  EXPECT_TRUE(panda.zPass().joints.empty());  // prismatic fingers, the hand's eighth of a turn
  expectPassMatchesGeneralPath(cutAt(panda, "panda_hand_joint"), 4);
}

TEST(ZPassKinematics, RandomTreesMatchTheGeneralPathBitForBit) {
  for (uint64_t seed : {5u, 6u, 7u}) expectPassMatchesGeneralPath(randomZTree(seed, 45), seed);
  expectPassMatchesGeneralPath(randomZTree(8, 5), 8);
}

TEST(ZPassKinematics, FramesMatchAProductOfTransforms) {
  expectPassMatchesProduct(pandaArm(), 9);
  expectPassMatchesProduct(loadUrdf(urdfPath("ur5.urdf")), 10);
  expectPassMatchesProduct(randomZTree(11, 45), 11);
}

// effectorJacobian() writes every column of an effector whose chain owns every DOF and zeroes the
// others for an effector further up: a matrix filled before must not leak into them. Both must be
// the general path's columns (the motion table), bit for bit.
TEST(ZPassKinematics, JacobianColumnsMatchTheGeneralPath) {
  std::vector<EffectorSpec> effectors = pandaArm().effectors();
  EffectorSpec elbow;
  elbow.name = "elbow";
  elbow.joint = pandaArm().joint(3).name;
  elbow.point = Eigen::Vector3d(0.1, 0.0, 0.05);
  effectors.push_back(elbow);
  const Skeleton arm(pandaArm().joints(), effectors, "arm7-elbow");
  ASSERT_TRUE(arm.compiledEffector(0).coversDofs);
  ASSERT_TRUE(arm.compiledEffector(1).zChain && !arm.compiledEffector(1).coversDofs);
  std::mt19937_64 rng(12);
  KinematicState state;
  Eigen::MatrixXd jacobian;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = mixedPose(arm, rng, trial);
    forwardKinematics(arm, q, state);
    detail::computeDofMotion(arm, q, state, state.motion);
    for (int e : {0, 1, 0}) {
      effectorJacobian(arm, q, state, e, jacobian);
      Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, arm.dofCount());
      detail::forEachEffectorColumn(
          arm, state.motion, state, e,
          [&](int column, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
            expected.block<3, 1>(0, column) = linear;
            expected.block<3, 1>(3, column) = angular;
          });
      ASSERT_EQ(jacobian.rows(), 6);
      ASSERT_EQ(jacobian.cols(), arm.dofCount());
      EXPECT_EQ(std::memcmp(jacobian.data(), expected.data(), sizeof(double) * 42), 0) << e;
      if (e == 1) {
        EXPECT_TRUE(jacobian.rightCols(3).isZero(0.0));
      }
    }
  }
}

}  // namespace
}  // namespace articulate
