#pragma once
// Seeded sampling shared by the tests: identical sequences on every standard library.

#include <Eigen/Core>
#include <cmath>
#include <random>

#include "articulate/skeleton.h"

namespace articulate::testing {

/// Uniform [0, 1) from 53 bits (std::uniform_real_distribution differs between libraries).
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Uniform in [lo, hi).
inline double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

/// A pose drawn uniformly inside the limits; unbounded DOFs are drawn from [-range, range] about
/// the rest value.
inline Eigen::VectorXd randomPose(const Skeleton& skeleton, std::mt19937_64& rng, double range = 1.0) {
  Eigen::VectorXd q(skeleton.dofCount());
  for (int i = 0; i < skeleton.dofCount(); ++i) {
    double lo = skeleton.lowerLimits()[i], hi = skeleton.upperLimits()[i];
    if (!std::isfinite(lo)) lo = skeleton.restPose()[i] - range;
    if (!std::isfinite(hi)) hi = skeleton.restPose()[i] + range;
    q[i] = uniform(rng, lo, hi);
  }
  return q;
}

/// Midpoint of the limits (the rest value where unbounded).
inline Eigen::VectorXd midLimits(const Skeleton& skeleton) {
  Eigen::VectorXd q = skeleton.restPose();
  for (int i = 0; i < skeleton.dofCount(); ++i)
    if (std::isfinite(skeleton.lowerLimits()[i]) && std::isfinite(skeleton.upperLimits()[i]))
      q[i] = 0.5 * (skeleton.lowerLimits()[i] + skeleton.upperLimits()[i]);
  return q;
}

}  // namespace articulate::testing
