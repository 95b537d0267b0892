// Centre of mass and its analytic Jacobian: the position against an independent re-implementation
// (an effector at every body's centre of mass, forward kinematics, mass-weighted mean), the Jacobian
// against central differences of centerOfMass() on the humanoid, a mimic URDF and a 2D preset, and
// the validation of masses.

#include "articulate/kinematics/center_of_mass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "articulate/error.h"
#include "articulate/formats/io.h"
#include "articulate/formats/urdf.h"
#include "articulate/kinematics/kinematics.h"
#include "articulate/presets/presets.h"
#include "kinematics/center_of_mass_detail.h"
#include "kinematics/jacobian_columns.h"
#include "test_support.h"

namespace articulate {
namespace {

using testing::joint;
using testing::randomPose;
using testing::thrownField;
using testing::uniform;

// `skeleton` rebuilt with seeded random masses (some joints massless) and centres of mass.
Skeleton withRandomMasses(const Skeleton& skeleton, std::mt19937_64& rng) {
  std::vector<JointSpec> joints = skeleton.joints();
  for (size_t k = 0; k < joints.size(); ++k) {
    joints[k].mass = k % 4 == 3 ? 0.0 : uniform(rng, 0.1, 10.0);
    joints[k].centerOfMass = Eigen::Vector3d(uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3),
                                             skeleton.dimension() == 2 ? 0.0 : uniform(rng, -0.3, 0.3));
  }
  return Skeleton(joints, skeleton.effectors(), skeleton.name());
}

// Independent centre of mass: one effector per massive body at its centre of mass, forward
// kinematics, then the mass-weighted mean of the effector points.
Eigen::Vector3d referenceCenterOfMass(const Skeleton& skeleton, const Eigen::VectorXd& dofs) {
  std::vector<EffectorSpec> points;
  std::vector<double> masses;
  for (const JointSpec& spec : skeleton.joints()) {
    if (spec.mass == 0.0) continue;
    points.push_back({"com:" + spec.name, spec.name, spec.centerOfMass, Eigen::Quaterniond::Identity()});
    masses.push_back(spec.mass);
  }
  const Skeleton probe(skeleton.joints(), points);
  const KinematicState state = forwardKinematics(probe, dofs);
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (size_t i = 0; i < masses.size(); ++i) {
    weighted += masses[i] * state.effectors[i].translation;
    total += masses[i];
  }
  return weighted / total;
}

Eigen::MatrixXd numericComJacobian(const Skeleton& skeleton, const Eigen::VectorXd& dofs, double h) {
  Eigen::MatrixXd jacobian(3, skeleton.dofCount());
  KinematicState state;
  for (int j = 0; j < skeleton.dofCount(); ++j) {
    Eigen::VectorXd q = dofs;
    q[j] = dofs[j] + h;
    forwardKinematics(skeleton, q, state);
    const Eigen::Vector3d plus = centerOfMass(skeleton, state);
    q[j] = dofs[j] - h;
    forwardKinematics(skeleton, q, state);
    jacobian.col(j) = (plus - centerOfMass(skeleton, state)) / (2 * h);
  }
  return jacobian;
}

// Worst |analytic - numeric| / max(1, |numeric|) of the COM and its Jacobian over `poses` random
// poses; also checks the position against the reference.
void expectMatches(const Skeleton& skeleton, std::mt19937_64& rng, int poses) {
  KinematicState state;
  Eigen::MatrixXd analytic(3, skeleton.dofCount());
  double worstPosition = 0.0, worstJacobian = 0.0;
  for (int pose = 0; pose < poses; ++pose) {
    const Eigen::VectorXd dofs = randomPose(skeleton, rng);
    forwardKinematics(skeleton, dofs, state);
    const Eigen::Vector3d com = centerOfMass(skeleton, state);
    worstPosition = std::max(worstPosition, (com - referenceCenterOfMass(skeleton, dofs)).norm());
    centerOfMassJacobian(skeleton, dofs, state, analytic);
    const Eigen::MatrixXd numeric = numericComJacobian(skeleton, dofs, 1e-6);
    worstJacobian = std::max(
        worstJacobian, ((analytic - numeric).array().abs() / numeric.array().abs().max(1.0)).maxCoeff());
  }
  EXPECT_LT(worstPosition, 1e-12) << skeleton.name();
  EXPECT_LT(worstJacobian, 1e-7) << skeleton.name();
}

TEST(CenterOfMass, HumanoidMatchesReferenceAndCentralDifferences) {
  std::mt19937_64 rng(121);
  expectMatches(withRandomMasses(humanoid(), rng), rng, 20);
}

TEST(CenterOfMass, MimicUrdfMatchesReferenceAndCentralDifferences) {
  std::mt19937_64 rng(122);
  const Skeleton panda = loadUrdf(std::string(ARTICULATE_TEST_DATA_DIR) + "/urdf/panda.urdf");
  bool hasMimic = false;
  for (int k = 0; k < panda.jointCount(); ++k) hasMimic = hasMimic || panda.isMimic(k);
  ASSERT_TRUE(hasMimic);
  expectMatches(withRandomMasses(panda, rng), rng, 20);
}

TEST(CenterOfMass, PlanarPresetMatchesReferenceAndCentralDifferences) {
  std::mt19937_64 rng(123);
  const Skeleton planar = withRandomMasses(lamp(), rng);
  ASSERT_EQ(planar.dimension(), 2);
  expectMatches(planar, rng, 20);
  KinematicState state = forwardKinematics(planar, planar.restPose());
  Eigen::MatrixXd jacobian(3, planar.dofCount());
  centerOfMassJacobian(planar, planar.restPose(), state, jacobian);
  EXPECT_EQ(jacobian.row(2).cwiseAbs().maxCoeff(), 0.0);  // a planar skeleton's COM stays in z = 0
}

// Two point masses on a planar two-link arm: closed form.
TEST(CenterOfMass, TwoPointMassesClosedForm) {
  std::vector<JointSpec> joints = {joint("a", "", JointType::PlanarRevolute),
                                   joint("b", "a", JointType::PlanarRevolute, Offset::planar(1, 0))};
  joints[0].mass = 1.0;
  joints[0].centerOfMass = {0.5, 0, 0};
  joints[1].mass = 3.0;
  joints[1].centerOfMass = {1.0, 0, 0};
  const Skeleton arm(joints, {});
  EXPECT_DOUBLE_EQ(arm.totalMass(), 4.0);
  const double a = 0.3, b = -0.7;
  const KinematicState state = forwardKinematics(arm, Eigen::Vector2d(a, b));
  const Eigen::Vector3d expected =
      (1.0 * Eigen::Vector3d(0.5 * std::cos(a), 0.5 * std::sin(a), 0) +
       3.0 * Eigen::Vector3d(std::cos(a) + std::cos(a + b), std::sin(a) + std::sin(a + b), 0)) /
      4.0;
  EXPECT_LT((centerOfMass(arm, state) - expected).norm(), 1e-15);
  Eigen::MatrixXd jacobian(3, 2);
  centerOfMassJacobian(arm, Eigen::Vector2d(a, b), state, jacobian);
  // d/db of the second mass only: 3/4 * (-sin(a+b), cos(a+b)).
  EXPECT_NEAR(jacobian(0, 1), -0.75 * std::sin(a + b), 1e-15);
  EXPECT_NEAR(jacobian(1, 1), 0.75 * std::cos(a + b), 1e-15);
}

TEST(CenterOfMass, BadMassesNameTheField) {
  const auto build = [](double mass, const Eigen::Vector3d& com) {
    std::vector<JointSpec> joints = {joint("a", "", JointType::Revolute),
                                     joint("b", "a", JointType::Revolute)};
    joints[1].mass = mass;
    joints[1].centerOfMass = com;
    return Skeleton(joints, {});
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(thrownField([&] { build(-1.0, {0, 0, 0}); }), "joints[1].mass");
  EXPECT_EQ(thrownField([&] { build(nan, {0, 0, 0}); }), "joints[1].mass");
  EXPECT_EQ(thrownField([&] { build(inf, {0, 0, 0}); }), "joints[1].mass");
  EXPECT_EQ(thrownField([&] { build(1.0, {0, nan, 0}); }), "joints[1].centerOfMass[1]");
  EXPECT_EQ(thrownField([&] { build(1.0, {0, 0, -inf}); }), "joints[1].centerOfMass[2]");
  std::vector<JointSpec> huge = {joint("a", "", JointType::Revolute), joint("b", "a", JointType::Revolute)};
  huge[0].mass = huge[1].mass = std::numeric_limits<double>::max();
  EXPECT_EQ(thrownField([&] { Skeleton(huge, {}); }), "joints[1].mass");
}

TEST(CenterOfMass, MasslessSkeletonAndBadArgumentsAreErrors) {
  const Skeleton massless({joint("a", "", JointType::PlanarRevolute),
                           joint("b", "a", JointType::PlanarRevolute, Offset::planar(1, 0))},
                          {});
  ASSERT_EQ(massless.totalMass(), 0.0);
  KinematicState state = forwardKinematics(massless, massless.restPose());
  Eigen::MatrixXd jacobian(3, massless.dofCount());
  EXPECT_EQ(thrownField([&] { centerOfMass(massless, state); }), "skeleton.totalMass");
  EXPECT_EQ(thrownField([&] { centerOfMassJacobian(massless, massless.restPose(), state, jacobian); }),
            "skeleton.totalMass");
  std::mt19937_64 rng(124);
  const Skeleton arm = withRandomMasses(massless, rng);
  Eigen::MatrixXd wrongShape(3, arm.dofCount() + 1);
  EXPECT_EQ(thrownField([&] { centerOfMassJacobian(arm, arm.restPose(), state, wrongShape); }), "out");
  EXPECT_EQ(thrownField([&] { centerOfMassJacobian(arm, Eigen::VectorXd(1), state, jacobian); }), "dofs");
  EXPECT_EQ(thrownField([&] { centerOfMass(arm, KinematicState{}); }), "state");
}

// The humanoid at rest: de Leva's fractions sum to the body mass; the centre of mass lies on the
// sagittal plane midway between the feet, over the ankles (within the foot's length), at 0.571 of
// the stature (de Leva's segment masses on this preset's Drillis-Contini proportions; standing
// adults measure about 0.55-0.58, e.g. Winter's 0.55-0.56 H for the whole-body centre of gravity).
TEST(CenterOfMass, HumanoidRestCentreLiesBetweenTheFeetAtAPlausibleHeight) {
  for (const double height : {1.75, 1.6}) {
    HumanoidOptions options;
    options.height = height;
    options.mass = 80.0;
    const Skeleton body = humanoid(options);
    EXPECT_NEAR(body.totalMass(), 80.0, 1e-12);
    const KinematicState state = forwardKinematics(body, body.restPose());
    const Eigen::Vector3d com = centerOfMass(body, state);
    const Eigen::Vector3d left =
        state.effectors[static_cast<size_t>(body.effectorIndex("left_foot"))].translation;
    const Eigen::Vector3d right =
        state.effectors[static_cast<size_t>(body.effectorIndex("right_foot"))].translation;
    EXPECT_NEAR(com.x(), 0.5 * (left.x() + right.x()), 1e-12);  // symmetric body
    EXPECT_GT(com.z(), left.z() - 0.05 * height);
    EXPECT_LT(com.z(), left.z() + 0.11 * height);  // between heel and toes
    EXPECT_GT(com.y() / height, 0.55);
    EXPECT_LT(com.y() / height, 0.58);
    EXPECT_NEAR(com.y() / height, 0.571, 0.0015);
  }
  EXPECT_EQ(testing::thrownField([] { humanoid(HumanoidOptions{1.75, -1.0}); }), "mass");
  EXPECT_EQ(testing::thrownField([] { makePreset("humanoid", {{"mass", {0.0}}}); }), "mass");
  EXPECT_NEAR(makePreset("humanoid", {{"mass", {55.0}}}).totalMass(), 55.0, 1e-12);
}

// The 2D presets' documented masses, as closed forms.
TEST(CenterOfMass, PlanarPresetMassesClosedForm) {
  const Skeleton arm = twoLinkArm({1.0, 0.8});
  EXPECT_DOUBLE_EQ(arm.totalMass(), 1.8);
  const double a = 0.4, b = 0.9;
  const Eigen::Vector3d armCom = centerOfMass(arm, forwardKinematics(arm, Eigen::Vector2d(a, b)));
  EXPECT_NEAR(armCom.x(), (1.0 * 0.5 * std::cos(a) + 0.8 * (std::cos(a) + 0.4 * std::cos(a + b))) / 1.8,
              1e-15);
  EXPECT_NEAR(armCom.y(), (1.0 * 0.5 * std::sin(a) + 0.8 * (std::sin(a) + 0.4 * std::sin(a + b))) / 1.8,
              1e-15);
  const Skeleton desk = lamp();
  EXPECT_DOUBLE_EQ(desk.totalMass(), 2.0 + 0.5 + 0.5 + 0.6);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);  // everything straight along x above the post
  const Eigen::Vector3d lampCom = centerOfMass(desk, forwardKinematics(desk, zero));
  EXPECT_NEAR(lampCom.x(), (0.5 * 0.5 + 0.5 * 1.5 + 0.6 * 2.3) / 3.6, 1e-15);
  EXPECT_NEAR(lampCom.y(), (2.0 * 0.1 + 0.5 * 0.2 + 0.5 * 0.2 + 0.6 * 0.05) / 3.6, 1e-15);
  EXPECT_NEAR(pandaArm().totalMass(), 16.062132, 1e-12);
}

// panda.urdf carries the same identified link inertials as the arm7 preset (and a base link 0):
// both give the same centre of mass once link 0 is taken out.
TEST(CenterOfMass, PandaUrdfInertialsMatchTheArm7Preset) {
  const Skeleton urdf = loadUrdf(std::string(ARTICULATE_TEST_DATA_DIR) + "/urdf/panda.urdf");
  const Skeleton arm = pandaArm();
  const double link0 = 0.629769;
  const Eigen::Vector3d link0Com(-0.041018, -0.00014, 0.049974);
  EXPECT_NEAR(urdf.totalMass(), arm.totalMass() + link0, 1e-12);
  std::mt19937_64 rng(125);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = randomPose(arm, rng);
    Eigen::VectorXd full = Eigen::VectorXd::Zero(urdf.dofCount());
    full.head(7) = q;
    const Eigen::Vector3d weighted = urdf.totalMass() * centerOfMass(urdf, forwardKinematics(urdf, full));
    const Eigen::Vector3d expected =
        arm.totalMass() * centerOfMass(arm, forwardKinematics(arm, q)) + link0 * link0Com;
    EXPECT_LT((weighted - expected).norm(), 1e-12) << trial;
  }
}

// Masses survive skeleton -> URDF -> skeleton and skeleton -> JSON -> skeleton bit for bit.
TEST(CenterOfMass, MassesRoundTripThroughUrdfAndJson) {
  std::mt19937_64 rng(126);
  const Skeleton panda =
      withRandomMasses(loadUrdf(std::string(ARTICULATE_TEST_DATA_DIR) + "/urdf/panda.urdf"), rng);
  const Skeleton viaUrdf = skeletonFromUrdf(skeletonToUrdf(panda));
  const Skeleton viaJson = skeletonFromJson(skeletonToJson(panda));
  for (int k = 0; k < panda.jointCount(); ++k) {
    const JointSpec& spec = panda.joint(k);
    for (const Skeleton* copy : {&viaUrdf, &viaJson}) {
      const JointSpec& back = copy->joint(copy->jointIndex(spec.name));
      EXPECT_EQ(back.mass, spec.mass) << spec.name;
      EXPECT_EQ(back.centerOfMass, spec.centerOfMass) << spec.name;
    }
  }
  EXPECT_EQ(viaUrdf.totalMass(), panda.totalMass());
  const Skeleton massless = skeletonFromJson(
      R"({"format": "articulate-skeleton", "version": 1, "joints": [{"name": "a", "type": "fixed"}]})");
  EXPECT_EQ(massless.totalMass(), 0.0);
  EXPECT_EQ(skeletonToJson(massless).find("mass"), std::string::npos);
  EXPECT_EQ(skeletonToUrdf(massless).find("inertial"), std::string::npos);
}

// The subtree form of the centre-of-mass Jacobian (the constraint rows' balance) equals the
// per-body sum over each body's path, at random poses of the humanoid (a free root: translations
// and rotations) and of a planar arm.
TEST(CenterOfMass, SubtreeJacobianMatchesThePerBodySum) {
  std::mt19937_64 rng(20261218);
  for (const Skeleton& skeleton : {humanoid(), twoLinkArm({1.0, 0.5})}) {
    if (!(skeleton.totalMass() > 0.0)) continue;
    std::vector<Eigen::Vector3d> moments;
    std::vector<double> masses;
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = randomPose(skeleton, rng);
      const KinematicState state = forwardKinematics(skeleton, q);
      detail::computeDofMotion(skeleton, q, state, state.motion);
      Eigen::MatrixXd expected(3, skeleton.dofCount()), actual(3, skeleton.dofCount());
      detail::centerOfMassJacobianFromMotion(skeleton, state.motion, state, expected);
      detail::centerOfMassJacobianBySubtrees(skeleton, state.motion, state, actual, moments, masses);
      EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + expected.cwiseAbs().maxCoeff()))
          << trial;
    }
  }
}

}  // namespace
}  // namespace articulate
