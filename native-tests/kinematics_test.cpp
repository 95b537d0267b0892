// Forward kinematics of hand-built skeletons against closed forms for every joint kind, effector
// frames, determinism and input checks; and the rotation-vector helpers in rotation.h (expMap,
// logMap, leftJacobian, leftJacobianInverse, skew) against independent formulas and finite differences.

#include "articulate/kinematics/kinematics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "articulate/error.h"
#include "articulate/math/rotation.h"
#include "test_support.h"

namespace articulate {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using testing::effector;
using testing::joint;
using testing::randomRotation;
using testing::randomUnit;
using testing::rigid;
using testing::thrownField;
using testing::uniform;

// Independent rotation for a rotation vector, via Eigen's angle-axis.
Eigen::Matrix3d angleAxis(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

// Rodrigues' formula applied to a vector: v rotated by `angle` about unit `axis`.
Eigen::Vector3d rodrigues(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& v) {
  return v * std::cos(angle) + axis.cross(v) * std::sin(angle) + axis * axis.dot(v) * (1.0 - std::cos(angle));
}

Eigen::Matrix3d rotZ(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// ---------------------------------------------------------------------------------------------
// Forward kinematics against closed forms.

TEST(KinematicsPlanar, TwoLinkFormula) {
  const double l1 = 1.3, l2 = 0.7;
  const Skeleton arm({joint("shoulder", "", JointType::PlanarRevolute),
                      joint("elbow", "shoulder", JointType::PlanarRevolute, Offset::planar(l1, 0))},
                     {effector("tip", "elbow", {l2, 0, 0})});
  std::mt19937_64 rng(1);
  KinematicState state;
  for (int trial = 0; trial < 100; ++trial) {
    const double t1 = uniform(rng, -2 * kPi, 2 * kPi), t2 = uniform(rng, -2 * kPi, 2 * kPi);
    forwardKinematics(arm, Eigen::Vector2d(t1, t2), state);
    const Frame& tip = state.effectors[0];
    EXPECT_NEAR(tip.translation.x(), l1 * std::cos(t1) + l2 * std::cos(t1 + t2), 1e-13);
    EXPECT_NEAR(tip.translation.y(), l1 * std::sin(t1) + l2 * std::sin(t1 + t2), 1e-13);
    EXPECT_EQ(tip.translation.z(), 0.0);
    EXPECT_LT(maxAbs(tip.rotation - rotZ(t1 + t2)), 1e-14);
    // The elbow joint sits at the end of link 1; its base is rotated by t1 only.
    EXPECT_NEAR(state.joints[1].translation.x(), l1 * std::cos(t1), 1e-14);
    EXPECT_NEAR(state.joints[1].translation.y(), l1 * std::sin(t1), 1e-14);
    EXPECT_LT(maxAbs(state.jointBases[1].rotation - rotZ(t1)), 1e-14);
    EXPECT_EQ(state.jointBases[0].rotation, Eigen::Matrix3d::Identity());
  }
}

TEST(KinematicsPlanar, ThreeLinkWithTranslationAndAngledOffsets) {
  // Lamp-like chain: T(x, y), then three revolutes with offsets that carry their own angles.
  const double a0 = 0.4, a1 = -0.3, l1 = 2.0, l2 = 1.5, l3 = 0.5;
  const Skeleton lamp({joint("base", "", JointType::PlanarTranslation, Offset::planar(0.1, -0.2, a0)),
                       joint("j1", "base", JointType::PlanarRevolute),
                       joint("j2", "j1", JointType::PlanarRevolute, Offset::planar(l1, 0, a1)),
                       joint("j3", "j2", JointType::PlanarRevolute, Offset::planar(l2, 0))},
                      {effector("head", "j3", {l3, 0, 0})});
  ASSERT_EQ(lamp.dimension(), 2);
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q(5);
    for (int i = 0; i < 5; ++i) q[i] = uniform(rng, -3, 3);
    const KinematicState state = forwardKinematics(lamp, q);
    const double c0 = std::cos(a0), s0 = std::sin(a0);
    const double bx = 0.1 + c0 * q[0] - s0 * q[1], by = -0.2 + s0 * q[0] + c0 * q[1];
    const double p1 = a0 + q[2], p2 = p1 + a1 + q[3], p3 = p2 + q[4];
    const double x = bx + l1 * std::cos(p1) + l2 * std::cos(p2) + l3 * std::cos(p3);
    const double y = by + l1 * std::sin(p1) + l2 * std::sin(p2) + l3 * std::sin(p3);
    EXPECT_NEAR(state.effectors[0].translation.x(), x, 1e-13);
    EXPECT_NEAR(state.effectors[0].translation.y(), y, 1e-13);
    EXPECT_LT(maxAbs(state.effectors[0].rotation - rotZ(p3)), 1e-14);
  }
}

TEST(KinematicsRevolute, ArbitraryAxisIsRodrigues) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d axis = randomUnit(rng);
    const Eigen::Vector3d origin(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const Eigen::Vector3d point(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const Skeleton skeleton({joint("hinge", "", JointType::Revolute,
                                   Offset::translate(origin.x(), origin.y(), origin.z()), axis)},
                            {effector("p", "hinge", point)});
    const double angle = uniform(rng, -4, 4);
    const KinematicState state = forwardKinematics(skeleton, Eigen::VectorXd::Constant(1, angle));
    EXPECT_LT((state.effectors[0].translation - (origin + rodrigues(axis, angle, point))).norm(), 1e-14);
    EXPECT_LT(maxAbs(state.joints[0].rotation - Eigen::AngleAxisd(angle, axis).toRotationMatrix()), 1e-14);
  }
  // Axis -z turns the other way than +z (the general path, not the z shortcut).
  const Skeleton minusZ({joint("h", "", JointType::Revolute, {}, -Eigen::Vector3d::UnitZ())},
                        {effector("p", "h", {1, 0, 0})});
  const KinematicState state = forwardKinematics(minusZ, Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_NEAR(state.effectors[0].translation.x(), std::cos(0.5), 1e-15);
  EXPECT_NEAR(state.effectors[0].translation.y(), -std::sin(0.5), 1e-15);
}

TEST(KinematicsRevolute, AxisIsExpressedInTheRotatedJointFrame) {
  // The offset rotates by 90 degrees about y, mapping the local z axis onto world +x.
  const Offset offset =
      rigid({1, 2, 3}, Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY())));
  const Skeleton skeleton({joint("h", "", JointType::Revolute, offset, Eigen::Vector3d::UnitZ())},
                          {effector("p", "h", {0, 1, 0})});
  for (double angle : {0.0, 0.3, -2.0}) {
    const KinematicState state = forwardKinematics(skeleton, Eigen::VectorXd::Constant(1, angle));
    // World: rotation about +x of the local y axis (which stays world y under the offset).
    const Eigen::Vector3d expected =
        Eigen::Vector3d(1, 2, 3) + rodrigues(Eigen::Vector3d::UnitX(), angle, {0, 1, 0});
    EXPECT_LT((state.effectors[0].translation - expected).norm(), 1e-15);
  }
}

TEST(KinematicsPrismatic, TranslatesAlongRotatedAxis) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Vector3d axis = randomUnit(rng), origin(0.5, -1, 2), point(0.1, 0.2, 0.3);
    const Eigen::Quaterniond q = randomRotation(rng);
    const Skeleton skeleton({joint("slide", "", JointType::Prismatic, rigid(origin, q), axis)},
                            {effector("p", "slide", point)});
    const double s = uniform(rng, -2, 2);
    const KinematicState state = forwardKinematics(skeleton, Eigen::VectorXd::Constant(1, s));
    const Eigen::Matrix3d rotation = q.toRotationMatrix();
    EXPECT_LT((state.effectors[0].translation - (origin + rotation * (axis * s + point))).norm(), 1e-14);
    EXPECT_LT(maxAbs(state.effectors[0].rotation - rotation), 1e-15);  // prismatic does not rotate
    EXPECT_LT((state.joints[0].translation - (origin + rotation * axis * s)).norm(), 1e-14);
    EXPECT_EQ(state.jointBases[0].translation, origin);
  }
}

TEST(KinematicsPlanarTranslation, IsTheLecturesTxy) {
  const Skeleton skeleton({joint("t", "", JointType::PlanarTranslation, Offset::planar(1, 1, kPi / 2))},
                          {effector("p", "t", {2, 0, 0})});
  const KinematicState state = forwardKinematics(skeleton, Eigen::Vector2d(3, 4));
  // The base is rotated by 90 degrees: local x = world y, local y = world -x.
  EXPECT_LT((state.joints[0].translation - Eigen::Vector3d(1 - 4, 1 + 3, 0)).norm(), 1e-14);
  EXPECT_LT((state.effectors[0].translation - Eigen::Vector3d(1 - 4, 1 + 3 + 2, 0)).norm(), 1e-14);
}

TEST(KinematicsBall, IsTheExponentialMap) {
  std::mt19937_64 rng(5);
  const Eigen::Quaterniond baseRotation = randomRotation(rng);
  const Skeleton skeleton({joint("root", "", JointType::Fixed, rigid({0, 0, 1}, baseRotation)),
                           joint("ball", "root", JointType::Ball, Offset::translate(0.2, 0, 0))},
                          {effector("p", "ball", {0, 0.5, 0.25})});
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d r = randomUnit(rng) * uniform(rng, 0, 3.1);
    const KinematicState state = forwardKinematics(skeleton, Eigen::VectorXd(r));
    const Eigen::Matrix3d base = baseRotation.toRotationMatrix();
    const Eigen::Vector3d center = Eigen::Vector3d(0, 0, 1) + base * Eigen::Vector3d(0.2, 0, 0);
    EXPECT_LT(
        (state.effectors[0].translation - (center + base * angleAxis(r) * Eigen::Vector3d(0, 0.5, 0.25)))
            .norm(),
        1e-14);
    EXPECT_LT(maxAbs(state.joints[1].rotation - base * angleAxis(r)), 1e-14);
    EXPECT_LT((state.joints[1].translation - center).norm(), 1e-15);  // a ball joint does not translate
  }
}

TEST(KinematicsFree, TranslationThenExponentialMap) {
  std::mt19937_64 rng(6);
  const Eigen::Quaterniond q = randomRotation(rng);
  const Eigen::Vector3d origin(1, -2, 0.5), point(0.3, -0.1, 0.7);
  const Skeleton skeleton({joint("root", "", JointType::Free, rigid(origin, q))},
                          {effector("p", "root", point)});
  EXPECT_EQ(skeleton.dofNames()[0], "root.x");
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd dofs(6);
    for (int i = 0; i < 6; ++i) dofs[i] = uniform(rng, -1.5, 1.5);
    const KinematicState state = forwardKinematics(skeleton, dofs);
    const Eigen::Matrix3d base = q.toRotationMatrix();
    const Eigen::Matrix3d rotation = base * angleAxis(dofs.tail<3>());
    const Eigen::Vector3d translation = origin + base * dofs.head<3>();
    EXPECT_LT((state.joints[0].translation - translation).norm(), 1e-14);
    EXPECT_LT(maxAbs(state.joints[0].rotation - rotation), 1e-14);
    EXPECT_LT((state.effectors[0].translation - (translation + rotation * point)).norm(), 1e-14);
  }
}

TEST(KinematicsFixed, RotatedOffsetsCompose) {
  std::mt19937_64 rng(7);
  std::vector<JointSpec> joints;
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> frames;
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector3d t(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const Eigen::Quaterniond q = randomRotation(rng);
    joints.push_back(joint("f" + std::to_string(k), k == 0 ? "" : "f" + std::to_string(k - 1),
                           JointType::Fixed, rigid(t, q)));
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    step.translate(t);
    step.rotate(q);
    expected = expected * step;
    frames.push_back(expected);
  }
  const Eigen::Quaterniond effectorRotation = randomRotation(rng);
  const Skeleton chain(joints, {effector("p", "f4", {0.5, 0.25, -1}, effectorRotation)});
  EXPECT_EQ(chain.dofCount(), 0);
  const KinematicState state = forwardKinematics(chain, Eigen::VectorXd());
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_LT((state.joints[k].translation - frames[k].translation()).norm(), 1e-14) << k;
    EXPECT_LT(maxAbs(state.joints[k].rotation - frames[k].rotation()), 1e-14) << k;
    EXPECT_EQ(state.joints[k].translation, state.jointBases[k].translation);
  }
  EXPECT_LT((state.effectors[0].translation - expected * Eigen::Vector3d(0.5, 0.25, -1)).norm(), 1e-14);
  EXPECT_LT(maxAbs(state.effectors[0].rotation - expected.rotation() * effectorRotation.toRotationMatrix()),
            1e-14);
  // Frame::apply is rotation * x + translation.
  EXPECT_LT((state.effectors[0].apply({1, 0, 0}) -
             (state.effectors[0].rotation.col(0) + state.effectors[0].translation))
                .norm(),
            1e-15);
}

TEST(KinematicsMixed, ChainMatchesMatrixProduct) {
  // free -> ball -> revolute(arbitrary) -> prismatic -> fixed(rotated) -> revolute(z), listed shuffled.
  std::mt19937_64 rng(8);
  const Eigen::Vector3d hingeAxis = randomUnit(rng), slideAxis = randomUnit(rng);
  const Eigen::Quaterniond q1 = randomRotation(rng), q2 = randomRotation(rng), q3 = randomRotation(rng);
  const Eigen::Quaterniond qe = randomRotation(rng);
  const Skeleton skeleton(
      {joint("flange", "slide", JointType::Fixed, rigid({0, 0.1, 0.2}, q3)),
       joint("wrist", "flange", JointType::Revolute, Offset::translate(0.3, 0, 0)),
       joint("root", "", JointType::Free, rigid({1, 0, 0}, q1)),
       joint("slide", "hinge", JointType::Prismatic, Offset::translate(0, 0, 0.4), slideAxis),
       joint("ball", "root", JointType::Ball, rigid({0, 0.5, 0}, q2)),
       joint("hinge", "ball", JointType::Revolute, Offset::translate(0.6, 0, 0), hingeAxis)},
      {effector("tool", "wrist", {0.1, 0.2, 0.3}, qe)});
  ASSERT_EQ(skeleton.dofCount(), 6 + 3 + 1 + 1 + 1);
  const auto transform = [](const Eigen::Vector3d& t, const Eigen::Matrix3d& r) {
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.linear() = r;
    m.translation() = t;
    return m;
  };
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::VectorXd dofs(12);
    for (int i = 0; i < 12; ++i) dofs[i] = uniform(rng, -1.2, 1.2);
    const KinematicState state = forwardKinematics(skeleton, dofs);
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    const Eigen::Isometry3d world =
        transform({1, 0, 0}, q1.toRotationMatrix()) *
        transform(dofs.head<3>(), angleAxis(dofs.segment<3>(3))) *
        transform({0, 0.5, 0}, q2.toRotationMatrix()) * transform(zero, angleAxis(dofs.segment<3>(6))) *
        transform({0.6, 0, 0}, I) *
        transform(zero, Eigen::AngleAxisd(dofs[9], hingeAxis).toRotationMatrix()) *
        transform({0, 0, 0.4}, I) * transform(slideAxis * dofs[10], I) *
        transform({0, 0.1, 0.2}, q3.toRotationMatrix()) * transform({0.3, 0, 0}, I) *
        transform(zero, rotZ(dofs[11])) * transform({0.1, 0.2, 0.3}, qe.toRotationMatrix());
    EXPECT_LT((state.effectors[0].translation - world.translation()).norm(), 1e-13);
    EXPECT_LT(maxAbs(state.effectors[0].rotation - world.rotation()), 1e-13);
  }
}

// A long DH-like chain of z revolutes (quarter-turn and oblique twists, one mimic follower, one
// angle far beyond 2 pi): more joints than forward kinematics computes sines for in one batch, so
// the batches' seams are crossed. Checked against the product of its transforms.
TEST(KinematicsRevolute, LongZChainMatchesMatrixProduct) {
  std::mt19937_64 rng(21);
  constexpr int kJoints = 70;
  std::vector<JointSpec> joints;
  std::vector<Eigen::Isometry3d> offsets;
  for (int k = 0; k < kJoints; ++k) {
    const double twist = k % 3 == 0 ? kPi / 2 : k % 3 == 1 ? -kPi / 2 : uniform(rng, -1.0, 1.0);
    const Eigen::Quaterniond rotation(Eigen::AngleAxisd(twist, Eigen::Vector3d::UnitX()));
    const Eigen::Vector3d translation(uniform(rng, -0.1, 0.1), uniform(rng, -0.1, 0.1),
                                      uniform(rng, 0.0, 0.2));
    joints.push_back(joint("j" + std::to_string(k), k == 0 ? "" : "j" + std::to_string(k - 1),
                           JointType::Revolute, rigid(translation, rotation)));
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
    offset.linear() = rotation.toRotationMatrix();
    offset.translation() = translation;
    offsets.push_back(offset);
  }
  joints[40].mimic = MimicSpec{"j39", -0.5, 0.25};
  const Skeleton skeleton(std::move(joints), {effector("tip", "j69", {0.0, 0.0, 0.1})});
  ASSERT_EQ(skeleton.dofCount(), kJoints - 1);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd dofs(kJoints - 1);
    for (Eigen::Index i = 0; i < dofs.size(); ++i) dofs[i] = uniform(rng, -3.0, 3.0);
    dofs[50] = 1e7 + trial;  // beyond the reduced range: this batch goes to libm
    const KinematicState state = forwardKinematics(skeleton, dofs);
    Eigen::Isometry3d world = Eigen::Isometry3d::Identity();
    for (int k = 0; k < kJoints; ++k) {
      const double angle = k < 40 ? dofs[k] : k == 40 ? -0.5 * dofs[39] + 0.25 : dofs[k - 1];
      world = world * offsets[static_cast<size_t>(k)];
      world.linear() = world.linear() * rotZ(angle);
      EXPECT_LT((state.joints[static_cast<size_t>(k)].translation - world.translation()).norm(), 1e-12) << k;
      EXPECT_LT(maxAbs(state.joints[static_cast<size_t>(k)].rotation - world.rotation()), 1e-12) << k;
    }
  }
}

TEST(KinematicsRoots, MultipleRootsAreIndependent) {
  const Skeleton skeleton(
      {joint("left", "", JointType::PlanarRevolute, Offset::planar(-1, 0)),
       joint("right", "", JointType::Prismatic, Offset::translate(1, 0, 0), Eigen::Vector3d::UnitY()),
       joint("leftTip", "left", JointType::Fixed, Offset::planar(2, 0))},
      {effector("a", "leftTip", {0, 0, 0}), effector("b", "right", {0, 0, 1})});
  const int left = skeleton.dofIndex("left"), right = skeleton.dofIndex("right");
  Eigen::Vector2d dofs;
  dofs[left] = kPi / 2;
  dofs[right] = 0.75;
  const KinematicState state = forwardKinematics(skeleton, dofs);
  EXPECT_LT((state.effectors[0].translation - Eigen::Vector3d(-1, 2, 0)).norm(), 1e-15);
  EXPECT_LT((state.effectors[1].translation - Eigen::Vector3d(1, 0.75, 1)).norm(), 1e-15);
  // Changing one root's DOF leaves the other tree alone, bit for bit.
  Eigen::Vector2d moved = dofs;
  moved[left] = -1.0;
  const KinematicState other = forwardKinematics(skeleton, moved);
  EXPECT_EQ(other.effectors[1].translation, state.effectors[1].translation);
  EXPECT_NE(other.effectors[0].translation, state.effectors[0].translation);
}

TEST(KinematicsEffectors, RotatedEffectorFrames) {
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()));
  const Skeleton skeleton({joint("a", "", JointType::PlanarRevolute)},
                          {effector("plain", "a", {1, 0, 0}), effector("tilted", "a", {1, 0, 0}, tilt),
                           effector("origin", "a", {0, 0, 0})});
  const double angle = 0.9;
  const KinematicState state = forwardKinematics(skeleton, Eigen::VectorXd::Constant(1, angle));
  EXPECT_LT(maxAbs(state.effectors[0].rotation - rotZ(angle)), 1e-15);
  EXPECT_LT(maxAbs(state.effectors[1].rotation - rotZ(angle) * tilt.toRotationMatrix()), 1e-15);
  EXPECT_EQ(state.effectors[1].translation,
            state.effectors[0].translation);  // rotation does not move the point
  EXPECT_LT((state.effectors[0].translation - Eigen::Vector3d(std::cos(angle), std::sin(angle), 0)).norm(),
            1e-15);
  EXPECT_EQ(state.effectors[2].translation, Eigen::Vector3d::Zero());
}

TEST(KinematicsDeterminism, RepeatedEvaluationIsBitIdentical) {
  const Skeleton skeleton(
      {joint("root", "", JointType::Free), joint("ball", "root", JointType::Ball, Offset::translate(0, 1, 0)),
       joint("hinge", "ball", JointType::Revolute, Offset::translate(0, 1, 0), Eigen::Vector3d(0.6, 0, 0.8))},
      {effector("tip", "hinge", {0, 0.5, 0})});
  std::mt19937_64 rng(9);
  KinematicState reused;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd dofs(10);
    for (int i = 0; i < 10; ++i) dofs[i] = uniform(rng, -2, 2);
    forwardKinematics(skeleton, dofs, reused);
    const KinematicState fresh = forwardKinematics(skeleton, dofs);
    KinematicState unchecked;
    forwardKinematicsUnchecked(skeleton, dofs, unchecked);
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(reused.joints[k].rotation, fresh.joints[k].rotation);
      EXPECT_EQ(reused.joints[k].translation, fresh.joints[k].translation);
      EXPECT_EQ(reused.jointBases[k].rotation, fresh.jointBases[k].rotation);
      EXPECT_EQ(unchecked.joints[k].translation, fresh.joints[k].translation);
    }
    EXPECT_EQ(reused.effectors[0].translation, fresh.effectors[0].translation);
    EXPECT_EQ(reused.effectors[0].rotation, fresh.effectors[0].rotation);
  }
}

TEST(KinematicsErrors, WrongLengthOrNonFiniteDofsThrow) {
  const Skeleton skeleton({joint("a", "", JointType::PlanarTranslation)}, {effector("p", "a", {1, 0, 0})});
  KinematicState state;
  EXPECT_EQ(thrownField([&] { forwardKinematics(skeleton, Eigen::Vector3d(1, 2, 3), state); }), "dofs");
  EXPECT_EQ(thrownField([&] { forwardKinematics(skeleton, Eigen::VectorXd::Zero(1)); }), "dofs");
  EXPECT_EQ(thrownField([&] { forwardKinematics(skeleton, Eigen::Vector2d(0, kNaN), state); }), "dofs[1]");
  EXPECT_EQ(thrownField([&] {
              forwardKinematics(skeleton, Eigen::Vector2d(std::numeric_limits<double>::infinity(), 0), state);
            }),
            "dofs[0]");
  // The state is sized by a successful call only.
  EXPECT_TRUE(state.joints.empty());
  forwardKinematics(skeleton, Eigen::Vector2d(0.5, 0), state);
  EXPECT_EQ(state.joints.size(), 1u);
  EXPECT_EQ(state.effectors[0].translation, Eigen::Vector3d(1.5, 0, 0));
}

// ---------------------------------------------------------------------------------------------
// rotation.h

TEST(KinematicsRotation, SkewIsCrossProduct) {
  std::mt19937_64 rng(10);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d a(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
    const Eigen::Vector3d b(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
    EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
    EXPECT_EQ(skew(a).transpose(), -skew(a));
  }
}

TEST(KinematicsRotation, ExpMapMatchesAngleAxisAndIsARotation) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const double angle = trial < 20 ? std::pow(10.0, -uniform(rng, 2, 14)) : uniform(rng, 0, 12);
    const Eigen::Vector3d r = randomUnit(rng) * angle;
    const Eigen::Matrix3d R = expMap(r);
    EXPECT_LT(maxAbs(R - angleAxis(r)), 2e-15) << angle;
    EXPECT_LT(maxAbs(R.transpose() * R - Eigen::Matrix3d::Identity()), 2e-15) << angle;
    EXPECT_NEAR(R.determinant(), 1.0, 2e-15) << angle;
    // The axis is fixed by the rotation.
    EXPECT_LT((R * r - r).norm(), 1e-14 * std::max(1.0, angle));
  }
  EXPECT_EQ(expMap(Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity());
}

TEST(KinematicsRotation, LogMapRoundTripIncludingNearZeroAndNearPi) {
  std::mt19937_64 rng(12);
  std::vector<double> angles = {0.0,        1e-300,     1e-15,      1e-12,      1e-9, 1e-6,
                                9.99e-5,    1e-4,       1.0001e-4,  1e-3,       0.5,  2.0,
                                kPi - 1e-3, kPi - 1e-6, kPi - 1e-9, kPi - 1e-12};
  for (int i = 0; i < 300; ++i) angles.push_back(uniform(rng, 0, kPi - 1e-6));
  for (double angle : angles) {
    for (int direction = 0; direction < 4; ++direction) {
      const Eigen::Vector3d r = randomUnit(rng) * angle;
      const Eigen::Vector3d back = logMap(expMap(r));
      // Near pi the rotation vector is determined to about eps / (pi - angle) in direction.
      const double tolerance = angle > kPi - 1e-6 ? 1e-9 : 2e-14 * std::max(1.0, angle);
      EXPECT_LT((back - r).norm(), tolerance) << "angle " << angle;
    }
  }
}

TEST(KinematicsRotation, LogMapAtPiAndBeyond) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d axis = randomUnit(rng);
    // Exactly pi: either sign of the axis is a valid answer.
    const Eigen::Vector3d atPi = logMap(expMap(kPi * axis));
    EXPECT_NEAR(atPi.norm(), kPi, 1e-12);
    EXPECT_LT(std::min((atPi - kPi * axis).norm(), (atPi + kPi * axis).norm()), 1e-7);
    EXPECT_LT(maxAbs(expMap(atPi) - expMap(kPi * axis)), 1e-14);
    // Angles above pi come back with angle in [0, pi] and the same rotation.
    const double angle = uniform(rng, kPi + 0.01, 2 * kPi - 0.01);
    const Eigen::Vector3d wrapped = logMap(expMap(angle * axis));
    EXPECT_LE(wrapped.norm(), kPi);
    EXPECT_LT((wrapped - (angle - 2 * kPi) * axis).norm(), 1e-13);
  }
}

TEST(KinematicsRotation, LeftJacobianMatchesFiniteDifferencesOfExpMap) {
  // d/dt exp(r + t e_k) exp(r)^T at t = 0 equals skew(J_l(r) e_k).
  std::mt19937_64 rng(14);
  const double h = 1e-5;
  std::vector<double> angles = {0.0, 1e-8, 5e-5, 1.5e-4, 1e-3, kPi - 1e-3};
  for (int i = 0; i < 40; ++i) angles.push_back(uniform(rng, 0, 3.0));
  for (double angle : angles) {
    const Eigen::Vector3d r = randomUnit(rng) * angle;
    const Eigen::Matrix3d J = leftJacobian(r);
    const Eigen::Matrix3d inverseRest = expMap(r).transpose();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
      const Eigen::Matrix3d derivative = (expMap(r + h * e) - expMap(r - h * e)) / (2 * h) * inverseRest;
      EXPECT_LT(maxAbs(derivative - skew(J.col(k))), 1e-9) << "angle " << angle << " k " << k;
    }
  }
}

TEST(KinematicsRotation, LeftJacobianMatchesTaylorSeriesNearSmallAngleSwitch) {
  // Both sides of the switch between series and closed form agree with the series to 1e-12.
  std::mt19937_64 rng(15);
  for (double angle : {1e-6, 5e-5, 9.999e-5, 1.0001e-4, 1.2e-4, 1.5e-4, 3e-4, 1e-3}) {
    const Eigen::Vector3d r = randomUnit(rng) * angle;
    const double t2 = angle * angle;
    const Eigen::Matrix3d k = skew(r);
    const Eigen::Matrix3d series = Eigen::Matrix3d::Identity() + (0.5 - t2 / 24 + t2 * t2 / 720) * k +
                                   (1.0 / 6 - t2 / 120 + t2 * t2 / 5040) * k * k;
    EXPECT_LT(maxAbs(leftJacobian(r) - series), 1e-12) << angle;
    const Eigen::Matrix3d expSeries = Eigen::Matrix3d::Identity() + (1 - t2 / 6 + t2 * t2 / 120) * k +
                                      (0.5 - t2 / 24 + t2 * t2 / 720) * k * k;
    EXPECT_LT(maxAbs(expMap(r) - expSeries), 1e-15) << angle;
  }
}

TEST(KinematicsRotation, LeftJacobianInverseTimesLeftJacobianIsIdentity) {
  std::mt19937_64 rng(16);
  std::vector<double> angles = {0.0,  1e-12, 1e-6, 5e-5, 9.999e-5, 1.0001e-4, 1.2e-4, 1.5e-4,    2e-4,
                                5e-4, 1e-3,  3e-3, 1e-2, 0.1,      1.0,       3.0,    kPi - 1e-9};
  for (int i = 0; i < 100; ++i) angles.push_back(uniform(rng, 0, kPi));
  for (double angle : angles) {
    const Eigen::Vector3d r = randomUnit(rng) * angle;
    const Eigen::Matrix3d product = leftJacobianInverse(r) * leftJacobian(r);
    EXPECT_LT(maxAbs(product - Eigen::Matrix3d::Identity()), 1e-12) << "angle " << angle;
  }
}

}  // namespace
}  // namespace articulate
