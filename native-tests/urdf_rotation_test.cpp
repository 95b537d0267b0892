// rotationFromZ() (formats/urdf_common.h), which turns a planar URDF joint's frame onto its axis,
// against the Eigen function it replaced.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "formats/urdf_common.h"

namespace articulate::detail {
namespace {

std::uint64_t bits(double value) {
  std::uint64_t out = 0;
  std::memcpy(&out, &value, sizeof out);
  return out;
}

// It replaced Eigen's FromTwoVectors (and the JacobiSVD that pulls in) in the URDF reader.
// Outside a 1.4e-6 rad cone around -z it is the same formula, so the same bits.
TEST(RotationFromZ, GivesEigensFromTwoVectorsBitForBit) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Eigen::Vector3d> directions = {{0, 0, 1}, {0, 0, 5},  {1e-300, 0, 1}, {1, 0, 0},    {0, -1, 0},
                                             {1, 1, 1}, {0, 0, -1}, {0, 0, -3},     {0, 1e-5, -1}};
  for (int i = 0; i < 1000; ++i) directions.emplace_back(uniform(random), uniform(random), uniform(random));
  for (const Eigen::Vector3d& d : directions) {
    const Eigen::Quaterniond eigen = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d);
    const Eigen::Quaterniond ours = rotationFromZ(d);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(bits(ours.coeffs()[k]), bits(eigen.coeffs()[k])) << d.transpose();
  }
}

// Within the cone Eigen takes the axis from the SVD of [z; d], accurate to ~1e-8 there but of
// either sign (the wrong one turns z onto d's mirror image, up to 3e-6 rad off); this takes the
// normalized z x d, so that z lands on d to the 1e-8 the angle from 1 + cos allows.
TEST(RotationFromZ, AgreesWithEigenNearlyOpposite) {
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1e-9, 0, -1), Eigen::Vector3d(0, 1e-9, -1),
                                   Eigen::Vector3d(-1e-9, 2e-9, -1), Eigen::Vector3d(1e-7, -3e-7, -1)}) {
    const Eigen::Quaterniond eigen = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d);
    const Eigen::Quaterniond ours = rotationFromZ(d);
    EXPECT_EQ(bits(ours.w()), bits(eigen.w())) << d.transpose();
    EXPECT_LE(std::min((ours.vec() - eigen.vec()).norm(), (ours.vec() + eigen.vec()).norm()), 1e-7)
        << d.transpose();
    EXPECT_LE((ours * Eigen::Vector3d::UnitZ() - d.normalized()).norm(), 1e-8) << d.transpose();
    EXPECT_NEAR(ours.norm(), 1.0, 1e-15);
  }
}

}  // namespace
}  // namespace articulate::detail
