// Shortcuts that forward kinematics and the Jacobian take for speed, each held to the bits of the
// plain computation it replaces: an effector's identity rotation composed by timesIdentity()
// (math/times_identity.h) instead of a full 3x3 product, and checkDofs()'s one-pass finiteness
// test in front of the per-entry one that names the bad entry.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/presets/presets.h"
#include "math/times_identity.h"
#include "test_support.h"

namespace articulate {
namespace {

bool sameBits(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 9) == 0;
}

// An entry that is often an exact signed zero or +-1 (whose products by the identity's zeros decide
// the signs of zero results), otherwise any magnitude.
double trickyEntry(std::mt19937_64& rng) {
  switch (rng() % 8) {
    case 0:
      return 0.0;
    case 1:
      return -0.0;
    case 2:
      return rng() % 2 ? 1.0 : -1.0;
    case 3:
      return (rng() % 2 ? 1.0 : -1.0) * std::numeric_limits<double>::denorm_min();
    case 4:
      return testing::uniform(rng, -1e300, 1e300);
    default:
      return testing::uniform(rng, -1.0, 1.0);
  }
}

// `point` on joint `joint` with rotation `rotation`, appended to the Panda arm's effectors.
Skeleton armWithEffectors(const std::vector<EffectorSpec>& extra) {
  const Skeleton arm = pandaArm();
  std::vector<EffectorSpec> effectors = arm.effectors();
  effectors.insert(effectors.end(), extra.begin(), extra.end());
  return Skeleton(arm.joints(), effectors, arm.name());
}

TEST(TimesIdentity, BitIdenticalToTheFullProductWithSignedZeros) {
  const Skeleton arm = pandaArm();  // its flange's rotation: the identity as the Skeleton stores it
  const Eigen::Matrix3d identity = arm.effectorRotation(0);
  std::mt19937_64 rng(5);
  int copyDiffers = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Eigen::Matrix3d r;
    for (int k = 0; k < 9; ++k) r.data()[k] = trickyEntry(rng);
    Eigen::Matrix3d full, fast;
    full.noalias() = r * identity;
    detail::timesIdentity(r, fast);
    ASSERT_TRUE(sameBits(fast, full)) << "trial " << trial << "\n" << r;
    copyDiffers += !sameBits(r, full);
  }
  // The products by zero matter: a plain copy of r would differ in the sign of some zeros.
  EXPECT_GT(copyDiffers, 100);
}

// Poses with exact zeros and quarter turns, whose frames hold exact (signed) zeros.
Eigen::VectorXd zeroHeavyPose(const Skeleton& skeleton, std::mt19937_64& rng) {
  Eigen::VectorXd q = testing::randomPose(skeleton, rng, 3.0);
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (rng() % 2)
      q[i] = static_cast<double>(static_cast<int>(rng() % 5) - 2) * (rng() % 2 ? 1.5707963267948966 : 0.0);
  return q;
}

TEST(EffectorRotation, IdentityTakesTheShortcutWithTheFullProductsBits) {
  const Eigen::Quaterniond quarter(Eigen::AngleAxisd(1.5707963267948966, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond nearlyIdentity(Eigen::AngleAxisd(1e-17, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond tilted(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const Skeleton skeleton =
      armWithEffectors({testing::effector("nearly", "panda_joint7", {0.1, 0, 0}, nearlyIdentity),
                        testing::effector("quarter", "panda_joint5", {0, 0.2, 0}, quarter),
                        testing::effector("tilted", "panda_joint3", {0, 0, 0.1}, tilted),
                        testing::effector("base", "panda_joint1")});
  const bool expectIdentity[] = {true, true, false, false, true};
  ASSERT_EQ(skeleton.effectorCount(), 5);
  for (int e = 0; e < skeleton.effectorCount(); ++e)
    EXPECT_EQ(skeleton.compiledEffector(e).rotationIsIdentity, expectIdentity[e])
        << skeleton.effector(e).name;
  std::mt19937_64 rng(9);
  KinematicState state;
  int negativeZeros = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::VectorXd q = zeroHeavyPose(skeleton, rng);
    forwardKinematicsUnchecked(skeleton, q, state);
    for (int e = 0; e < skeleton.effectorCount(); ++e) {
      const Frame& joint = state.joints[static_cast<size_t>(skeleton.effectorJoint(e))];
      Eigen::Matrix3d full;
      full.noalias() = joint.rotation * skeleton.effectorRotation(e);
      ASSERT_TRUE(sameBits(state.effectors[static_cast<size_t>(e)].rotation, full))
          << skeleton.effector(e).name << " trial " << trial;
      for (int k = 0; k < 9; ++k)
        negativeZeros += joint.rotation.data()[k] == 0.0 && std::signbit(joint.rotation.data()[k]);
    }
  }
  EXPECT_GT(negativeZeros, 0) << "the poses should give frames with -0 entries";
}

// A chain of `n` revolute joints (one DOF each) with a tip effector.
Skeleton chainOf(int n) {
  std::vector<JointSpec> joints;
  for (int k = 0; k < n; ++k)
    joints.push_back(testing::joint("j" + std::to_string(k), k == 0 ? "" : "j" + std::to_string(k - 1),
                                    JointType::Revolute, Offset::planar(0.5, 0.0)));
  return Skeleton(joints, {testing::effector("tip", "j" + std::to_string(n - 1), {0.5, 0, 0})});
}

TEST(CheckDofs, EveryNonFiniteEntryIsNamedAndExtremeFiniteOnesPass) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (int n = 1; n <= 9; ++n) {  // odd and even lengths: the one-pass test works in pairs
    const Skeleton chain = chainOf(n);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    const double extremes[] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                               -0.0, std::numeric_limits<double>::denorm_min()};
    for (Eigen::Index i = 0; i < n; ++i) q[i] = extremes[i % 4];
    KinematicState state;
    EXPECT_NO_THROW(chain.checkDofs(q)) << n;
    forwardKinematics(chain, Eigen::VectorXd::Zero(n), state);
    Eigen::MatrixXd jacobian;
    for (int p = 0; p < n; ++p) {
      for (double value : bad) {
        Eigen::VectorXd withBad = q;
        withBad[p] = value;
        const std::string field = "dofs[" + std::to_string(p) + "]";
        EXPECT_EQ(testing::thrownField([&] { chain.checkDofs(withBad); }), field) << n << " " << value;
        EXPECT_EQ(testing::thrownField([&] { forwardKinematics(chain, withBad, state); }), field);
        EXPECT_EQ(testing::thrownField([&] { effectorJacobian(chain, withBad, state, 0, jacobian); }), field);
        if (p + 1 < n) {  // two bad entries: the first is named
          withBad[n - 1] = bad[0];
          EXPECT_EQ(testing::thrownField([&] { chain.checkDofs(withBad); }), field);
        }
      }
    }
  }
}

}  // namespace
}  // namespace articulate
