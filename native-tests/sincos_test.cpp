// The shared sine-cosine kernel of forward kinematics (core/src/math/sincos.h) against libm.
#include "math/sincos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace {

// Distance in units in the last place between two finite doubles of any sign.
std::int64_t ulpDistance(double a, double b) {
  auto ordered = [](double d) {
    std::int64_t i;
    std::memcpy(&i, &d, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

TEST(SinCos, WithinTwoUlpsOfLibmOverJointAnglesAndBeyond) {
  std::mt19937_64 rng(7);
  const double ranges[] = {1e-8, 1.0, 3.5, 10.0, 1e3, 1e6};
  for (double range : ranges) {
    std::uniform_real_distribution<double> angle(-range, range);
    std::int64_t worstSine = 0, worstCosine = 0;
    for (int i = 0; i < 200000; ++i) {
      const double x = angle(rng);
      double s, c;
      articulate::detail::sinCos(x, s, c);
      worstSine = std::max(worstSine, ulpDistance(s, std::sin(x)));
      worstCosine = std::max(worstCosine, ulpDistance(c, std::cos(x)));
    }
    // Both are correctly rounded to within an ulp, so they differ by at most two.
    EXPECT_LE(worstSine, 2) << "range " << range;
    EXPECT_LE(worstCosine, 2) << "range " << range;
  }
}

TEST(SinCos, QuadrantsAndSpecialValues) {
  const double pi = 3.14159265358979323846;
  const double xs[] = {0.0, pi / 4, pi / 2, 3 * pi / 4, pi, -pi, 3 * pi / 2, -pi / 2, 2 * pi, 1e7, -3e9};
  for (double x : xs) {
    double s, c;
    articulate::detail::sinCos(x, s, c);
    EXPECT_LE(ulpDistance(s, std::sin(x)), 2) << x;
    EXPECT_LE(ulpDistance(c, std::cos(x)), 2) << x;
  }
  double s, c;
  articulate::detail::sinCos(std::numeric_limits<double>::infinity(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  articulate::detail::sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// sinCosMany() is what forward kinematics calls for a batch of joints: its vectorized loop must give
// sinCos()'s bits for every angle, and a batch with one angle out of the reduced range (or not a
// number) must still be right for all of them.
TEST(SinCos, ManyIsBitIdenticalToOneByOne) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  for (int count : {1, 2, 3, 7, 8, 31, 32}) {
    for (int outlier = -1; outlier < count; ++outlier) {
      std::vector<double> x(static_cast<size_t>(count)), s(x.size()), c(x.size());
      for (double& a : x) a = angle(rng);
      if (outlier >= 0)
        x[static_cast<size_t>(outlier)] = outlier % 3 == 0 ? 3e9 : outlier % 3 == 1 ? -1e7 : NAN;
      articulate::detail::sinCosMany(x.data(), count, s.data(), c.data());
      for (int i = 0; i < count; ++i) {
        double s1, c1;
        articulate::detail::sinCos(x[static_cast<size_t>(i)], s1, c1);
        const size_t k = static_cast<size_t>(i);
        if (std::isnan(x[k])) {
          EXPECT_TRUE(std::isnan(s[k]) && std::isnan(c[k]));
        } else {
          EXPECT_EQ(std::memcmp(&s[k], &s1, sizeof s1), 0) << "count " << count << " angle " << x[k];
          EXPECT_EQ(std::memcmp(&c[k], &c1, sizeof c1), 0) << "count " << count << " angle " << x[k];
        }
      }
    }
  }
}

// sinCosMany() tests its range by the sum of magnitudes: a batch whose angles are each within range
// but sum beyond it takes the one-by-one path, with the same bits.
TEST(SinCos, ManyWithALargeMagnitudeSumIsBitIdentical) {
  for (int count : {2, 7, 32}) {
    std::vector<double> x(static_cast<size_t>(count)), s(x.size()), c(x.size());
    for (size_t i = 0; i < x.size(); ++i)
      x[i] = (i % 2 ? -1.0 : 1.0) * (9.0e5 + 1234.5 * static_cast<double>(i));
    articulate::detail::sinCosMany(x.data(), count, s.data(), c.data());
    for (size_t i = 0; i < x.size(); ++i) {
      double s1, c1;
      articulate::detail::sinCosReduced(x[i], s1, c1);
      EXPECT_EQ(std::memcmp(&s[i], &s1, sizeof s1), 0) << x[i];
      EXPECT_EQ(std::memcmp(&c[i], &c1, sizeof c1), 0) << x[i];
    }
  }
}

// The bits of sinCosReduced() over every quadrant (angles in [-50, 50] and the multiples of pi/4
// up to +-10 pi), hashed: forward kinematics must keep its results to the bit, so any change to
// the kernel, the reduction or the quadrant's bit operations (rewritten for fewer instructions)
// must leave this hash, taken from the first version of the kernel, unchanged. The angles come
// from raw mt19937_64 bits, the same with every standard library.
TEST(SinCos, BitsAreThoseOfTheFirstKernel) {
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a
  auto mix = [&hash](double d) {
    unsigned char bytes[sizeof d];
    std::memcpy(bytes, &d, sizeof d);
    for (unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ull;
  };
  std::mt19937_64 rng(20261216);
  for (int i = 0; i < 100000; ++i) {
    double s, c;
    articulate::detail::sinCosReduced(static_cast<double>(rng() >> 11) * 0x1p-53 * 100.0 - 50.0, s, c);
    mix(s);
    mix(c);
  }
  for (int k = -40; k <= 40; ++k) {
    double s, c;
    articulate::detail::sinCosReduced(static_cast<double>(k) * 0.78539816339744830962, s, c);
    mix(s);
    mix(c);
  }
  EXPECT_EQ(hash, 0x09c117c824b3cc40ull);
}

}  // namespace
