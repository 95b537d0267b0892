#include "problems/ik_seeds.h"

#include <algorithm>
#include <cmath>

#include "articulate/math/rotation.h"

namespace articulate::detail {

namespace {
// Fixed, so the table is the same for every solver and every platform.
constexpr std::uint64_t kTableSeed = 0x5eed7ab1e;

// A uniform sample of DOF i: within finite limits, else start +- pi.
double sampleDof(const Skeleton& skeleton, int i, double start, std::mt19937_64& rng) {
  const double lo = skeleton.lowerLimits()[i], hi = skeleton.upperLimits()[i];
  const double u = unitUniform(rng);
  // hi - lo overflows for huge finite limits (+-1e308): sample those like unbounded DOFs.
  if (std::isfinite(hi - lo)) return lo + u * (hi - lo);
  return start + (2.0 * u - 1.0) * kPi;
}

}  // namespace

bool isTranslationDof(const Skeleton& skeleton, int dof) {
  const int joint = skeleton.dofJoint(dof);
  switch (skeleton.joint(joint).type) {
    case JointType::Prismatic:
    case JointType::PlanarTranslation:
      return true;
    case JointType::Free:
      return dof - skeleton.firstDof(joint) < 3;
    default:
      return false;
  }
}

bool RestartSeeds::tableApplies(const Skeleton& skeleton) {
  if (skeleton.dofCount() > kMaxTableDofs) return false;
  for (int i = 0; i < skeleton.dofCount(); ++i) {
    const bool bounded = std::isfinite(skeleton.upperLimits()[i] - skeleton.lowerLimits()[i]);
    if (!bounded && isTranslationDof(skeleton, i)) return false;
  }
  return true;
}

void RestartSeeds::build(const Skeleton& skeleton) {
  const int n = skeleton.dofCount(), effectors = skeleton.effectorCount();
  dofs_.resize(n, kTableSize);
  positions_.resize(static_cast<size_t>(kTableSize) * static_cast<size_t>(effectors));
  rotations_.resize(positions_.size());
  std::mt19937_64 rng(kTableSeed);
  Eigen::VectorXd q(n);
  for (int s = 0; s < kTableSize; ++s) {
    for (int i = 0; i < n; ++i) q[i] = sampleDof(skeleton, i, skeleton.restPose()[i], rng);
    skeleton.projectToLimitsUnchecked(q);  // into the swing-twist cones, if any
    dofs_.col(s) = q;
    forwardKinematicsUnchecked(skeleton, q, state_);
    for (int e = 0; e < effectors; ++e) {
      const size_t at = static_cast<size_t>(s) * static_cast<size_t>(effectors) + static_cast<size_t>(e);
      positions_[at] = state_.effectors[static_cast<size_t>(e)].translation;
      rotations_[at] = Eigen::Quaterniond(state_.effectors[static_cast<size_t>(e)].rotation);
    }
  }
  inverseRanges_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double range = skeleton.upperLimits()[i] - skeleton.lowerLimits()[i];
    inverseRanges_[i] = std::isfinite(range) && range > 0.0 ? 1.0 / range : 1.0 / (2.0 * kPi);
  }
  weighPositions(effectors);
  built_ = true;
}

void RestartSeeds::weighPositions(int effectors) {
  positionWeights_.assign(static_cast<size_t>(effectors), kPositionRankWeight);
  for (int e = 0; e < effectors; ++e) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int s = 0; s < kTableSize; ++s) mean += positions_[sampleAt(s, e, effectors)];
    mean /= kTableSize;
    double spread = 0.0;  // mean squared distance from the mean
    for (int s = 0; s < kTableSize; ++s)
      spread += (positions_[sampleAt(s, e, effectors)] - mean).squaredNorm();
    spread /= kTableSize;
    // An effector that never moves ranks every sample alike by position: any weight will do.
    if (spread > 0.0) positionWeights_[static_cast<size_t>(e)] = kPositionRankWeight / spread;
  }
}

void RestartSeeds::prepare(const Skeleton& skeleton) {
  if (built_ || !tableApplies(skeleton)) return;
  build(skeleton);
  ranked_.resize(kTableSize);
  avoided_.resize(skeleton.dofCount(), kRankedSeeds + 1);
}

void RestartSeeds::begin(const Skeleton& skeleton, const std::vector<IkTarget>& targets, std::uint64_t seed,
                         bool nearby) {
  rng_.seed(seed);  // seeding costs ~3000 instructions: only when restarting
  nearby_ = nearby;
  avoidedCount_ = 0;
  nextRanked_ = 0;
  useTable_ = tableApplies(skeleton);
  if (!useTable_) return;
  prepare(skeleton);
  const size_t effectors = static_cast<size_t>(skeleton.effectorCount());
  const int dimension = skeleton.dimension();
  for (int s = 0; s < kTableSize; ++s) ranked_[static_cast<size_t>(s)] = {0.0, s};
  // Target by target over the table, each sample's terms added in the same order as sample by
  // sample, with each target's normalized orientation computed once instead of once per sample.
  for (const IkTarget& target : targets) {
    if (target.centerOfMass) continue;  // the table holds effector poses only
    const Eigen::Quaterniond orientation = target.orientation.normalized();
    for (int s = 0; s < kTableSize; ++s) {
      const size_t at = static_cast<size_t>(s) * effectors + static_cast<size_t>(target.effector);
      double& distance = ranked_[static_cast<size_t>(s)].first;
      if (target.constrainPosition) {
        Eigen::Vector3d offset = positions_[at] - target.position;
        if (dimension == 2) offset.z() = 0.0;
        distance +=
            target.weight * positionWeights_[static_cast<size_t>(target.effector)] * offset.squaredNorm();
      }
      if (target.constrainOrientation) {
        // 8 (1 - |cos(angle / 2)|) ~ angle^2 for small angles, and stays bounded for large ones.
        const double cosHalf = std::min(1.0, std::abs(rotations_[at].dot(orientation)));
        distance += target.orientationWeight * 8.0 * (1.0 - cosHalf);
      }
    }
  }
  // The nearest kRankedDepth, in order: a linear selection, then a sort of those few (the pairs
  // are distinct, so every standard library gives the same order).
  const auto depth = ranked_.begin() + std::min(kRankedDepth, kTableSize);
  std::nth_element(ranked_.begin(), depth, ranked_.end());
  std::sort(ranked_.begin(), depth);
}

void RestartSeeds::seed(const Skeleton& skeleton, int restart, const Eigen::VectorXd& start,
                        Eigen::VectorXd& out) {
  if (nearby_ && restart <= kNearbySeeds) {
    // Near the start first: a drag that lost its way along a limit or a redundant direction
    // usually has a solution a small move away, and a near one keeps the pose from jumping.
    for (int i = 0; i < skeleton.dofCount(); ++i)
      out[i] = start[i] + (2.0 * unitUniform(rng_) - 1.0) * kNearbyRadius;
    return;
  }
  if (nearby_) restart -= kNearbySeeds;
  if (useTable_ && restart <= kRankedSeeds) {
    // The nearest entries in order, past those near a failed attempt's result.
    while (nextRanked_ < std::min(kRankedDepth, kTableSize)) {
      const int sample = ranked_[static_cast<size_t>(nextRanked_++)].second;
      if (avoided(sample)) continue;
      out = dofs_.col(sample);
      return;
    }
  }
  for (int i = 0; i < skeleton.dofCount(); ++i) out[i] = sampleDof(skeleton, i, start[i], rng_);
}

void RestartSeeds::avoid(const Eigen::VectorXd& stuck) {
  if (!useTable_ || avoidedCount_ == avoided_.cols()) return;
  avoided_.col(avoidedCount_++) = stuck;
}

bool RestartSeeds::avoided(int sample) const {
  const double limit = kAvoidDistance * kAvoidDistance * static_cast<double>(dofs_.rows());
  for (int k = 0; k < avoidedCount_; ++k)
    if ((dofs_.col(sample) - avoided_.col(k)).cwiseProduct(inverseRanges_).squaredNorm() < limit) return true;
  return false;
}

}  // namespace articulate::detail
