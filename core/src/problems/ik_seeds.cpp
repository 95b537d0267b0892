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
  poses_.resize(kTableSize, kPoseComponents * effectors);
  std::mt19937_64 rng(kTableSeed);
  Eigen::VectorXd q(n);
  for (int s = 0; s < kTableSize; ++s) {
    for (int i = 0; i < n; ++i) q[i] = sampleDof(skeleton, i, skeleton.restPose()[i], rng);
    skeleton.projectToLimitsUnchecked(q);  // into the swing-twist cones, if any
    dofs_.col(s) = q;
    forwardKinematicsUnchecked(skeleton, q, state_);
    for (int e = 0; e < effectors; ++e) {
      const Frame& frame = state_.effectors[static_cast<size_t>(e)];
      const Eigen::Quaterniond rotation(frame.rotation);
      const double components[kPoseComponents] = {
          frame.translation.x(), frame.translation.y(), frame.translation.z(), rotation.w(),
          rotation.x(),          rotation.y(),          rotation.z()};
      for (int k = 0; k < kPoseComponents; ++k) poses_(s, kPoseComponents * e + k) = components[k];
    }
  }
  inverseRanges_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double range = skeleton.upperLimits()[i] - skeleton.lowerLimits()[i];
    inverseRanges_[i] = std::isfinite(range) && range > 0.0 ? 1.0 / range : 1.0 / (2.0 * kPi);
  }
  weighPositions(effectors);
  distances_.resize(kTableSize);
  built_ = true;
}

// Sums in a fixed order (no Eigen reductions, which vectorize natively and not in WebAssembly), so
// the weights are the same bits on every platform.
void RestartSeeds::weighPositions(int effectors) {
  positionWeights_.assign(static_cast<size_t>(effectors), kPositionRankWeight);
  for (int e = 0; e < effectors; ++e) {
    const double* x = &poses_(0, kPoseComponents * e);
    const double* y = x + kTableSize;
    const double* z = y + kTableSize;
    double mx = 0.0, my = 0.0, mz = 0.0;
    for (int s = 0; s < kTableSize; ++s) mx += x[s], my += y[s], mz += z[s];
    mx /= kTableSize, my /= kTableSize, mz /= kTableSize;
    double spread = 0.0;  // mean squared distance from the mean
    for (int s = 0; s < kTableSize; ++s)
      spread += (x[s] - mx) * (x[s] - mx) + (y[s] - my) * (y[s] - my) + (z[s] - mz) * (z[s] - mz);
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

void RestartSeeds::begin(const Skeleton& skeleton, const std::vector<IkTarget>& targets,
                         const Eigen::VectorXd& start, std::uint64_t seed, bool nearby) {
  seed_ = seed;
  rngSeeded_ = false;  // seeding costs ~3000 instructions: only for seeds that draw from it
  nearby_ = nearby;
  avoidedCount_ = 0;
  nextRanked_ = 0;
  useTable_ = tableApplies(skeleton);
  if (!useTable_) return;
  prepare(skeleton);
  std::fill(distances_.begin(), distances_.end(), 0.0);
  for (const IkTarget& target : targets) {
    if (target.centerOfMass) continue;  // the table holds effector poses only
    addDistances(target, skeleton.dimension() == 2);
  }
  for (int s = 0; s < kTableSize; ++s)
    ranked_[static_cast<size_t>(s)] = {distances_[static_cast<size_t>(s)], s};
  // The kStartCandidates nearest the targets get the start term, and the nearest kRankedDepth of
  // those by both are kept, in order: linear selections, then a sort of those few (the pairs are
  // distinct, so every standard library gives the same order).
  const auto candidates = ranked_.begin() + std::min(kStartCandidates, kTableSize);
  std::nth_element(ranked_.begin(), candidates, ranked_.end());
  for (auto entry = ranked_.begin(); entry != candidates; ++entry)
    entry->first += kStartRankWeight * startDistance(entry->second, start);
  const auto depth = ranked_.begin() + std::min(kRankedDepth, kTableSize);
  std::nth_element(ranked_.begin(), depth, candidates);
  std::sort(ranked_.begin(), depth);
}

// One target's terms over the whole table, a component per column, so the loops vectorize; the
// terms are summed in a fixed order on every platform.
void RestartSeeds::addDistances(const IkTarget& target, bool planar) {
  const double* x = &poses_(0, kPoseComponents * target.effector);
  const double* y = x + kTableSize;
  const double* z = y + kTableSize;
  const double* w = z + kTableSize;
  double* distance = distances_.data();
  if (target.constrainPosition) {
    const double weight = target.weight * positionWeights_[static_cast<size_t>(target.effector)];
    const double tx = target.position.x(), ty = target.position.y(), tz = planar ? 0.0 : target.position.z();
    const double zScale = planar ? 0.0 : 1.0;
    for (int s = 0; s < kTableSize; ++s) {
      const double dx = x[s] - tx, dy = y[s] - ty, dz = zScale * z[s] - tz;
      distance[s] += weight * (dx * dx + dy * dy + dz * dz);
    }
  }
  if (target.constrainOrientation) {
    // 8 (1 - |cos(angle / 2)|) ~ angle^2 for small angles, and stays bounded for large ones.
    const Eigen::Quaterniond o = target.orientation.normalized();
    const double weight = target.orientationWeight * 8.0;
    const double* qx = w + kTableSize;
    const double* qy = qx + kTableSize;
    const double* qz = qy + kTableSize;
    for (int s = 0; s < kTableSize; ++s) {
      const double cosHalf =
          std::min(1.0, std::abs(w[s] * o.w() + qx[s] * o.x() + qy[s] * o.y() + qz[s] * o.z()));
      distance[s] += weight * (1.0 - cosHalf);
    }
  }
}

// Sample `sample`'s squared distance from `start`, each DOF's difference divided by its range,
// summed in DOF order on every platform.
double RestartSeeds::startDistance(int sample, const Eigen::VectorXd& start) const {
  const double* q = &dofs_(0, sample);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < dofs_.rows(); ++i) {
    const double d = (q[i] - start[i]) * inverseRanges_[i];
    sum += d * d;
  }
  return sum;
}

void RestartSeeds::seed(const Skeleton& skeleton, int restart, const Eigen::VectorXd& start,
                        Eigen::VectorXd& out) {
  if (!rngSeeded_) {
    rng_.seed(seed_);
    rngSeeded_ = true;
  }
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
