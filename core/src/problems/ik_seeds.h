#pragma once
// Restart seeds for IK: a precomputed sample of the configuration space with the effector poses it
// reaches, ranked by how close those poses lie to the targets of a solve, then seeded uniform
// samples once the ranked ones are used up.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/problems/ik.h"

namespace articulate::detail {

class RestartSeeds {
 public:
  /// Configurations in the workspace table.
  static constexpr int kTableSize = 512;
  /// Restarts that start near the start pose (each DOF within kNearbyRadius of it).
  static constexpr int kNearbySeeds = 4;
  /// Half-width of the nearby seeds' box around the start, radians or length units.
  static constexpr double kNearbyRadius = 0.5;
  /// Restarts that start from ranked table entries, after the nearby ones, before uniform samples.
  static constexpr int kRankedSeeds = 12;
  /// Table entries ranked per solve: kRankedSeeds plus room for the ones skipped as too near a
  /// failed attempt.
  static constexpr int kRankedDepth = 4 * kRankedSeeds;
  /// Weight of the position term in the ranking, per squared workspace spread (the mean squared
  /// distance of the table's effector positions from their mean), against the orientation term's
  /// ~angle^2: a sample 30 % of the spread away ranks with one turned ~0.5 rad. Weighted alike in
  /// raw units (meters against radians), the nearest Panda samples lay 0.3-2 m from the target,
  /// and the position matters more than the orientation for which seeds reach.
  static constexpr double kPositionRankWeight = 2.5;
  /// Weight of the distance from the start in the ranking: the squared RMS per-DOF distance, each
  /// DOF's difference divided by its range (2 pi when unbounded), times the DOF count: for 7 DOFs a
  /// sample a tenth of every range away ranks with one turned ~0.37 rad further from the target
  /// orientation (the orientation term is ~angle^2). Among the samples near the target pose, those
  /// near the start come first: their restarts reach solutions nearer it, as a drag's previous
  /// frame and minimal change ask, and the slide back toward the start (IkSolver) has less to do.
  static constexpr double kStartRankWeight = 2.0;
  /// Table entries nearest the targets that get the start term before the final ranking: the
  /// start only reorders samples already near the target pose, and summing its term over the
  /// whole table cost more than the restarts it shortened saved.
  static constexpr int kStartCandidates = 2 * kRankedDepth;
  /// A ranked entry is skipped when its RMS per-DOF distance to the result of a failed attempt,
  /// each DOF's difference divided by its range (2 pi when unbounded), is below this: its restart
  /// would most likely fall into the same local minimum. Uniform samples lie ~0.41 apart.
  static constexpr double kAvoidDistance = 0.25;

  /// Largest skeleton (DOFs) the table serves; larger ones restart from uniform samples only.
  static constexpr int kMaxTableDofs = 64;

  /// True when the table can serve `skeleton`: at most kMaxTableDofs DOFs, each bounded or a
  /// rotation (an unbounded translation, such as a free root, would put every sample elsewhere).
  static bool tableApplies(const Skeleton& skeleton);

  /// Builds the table once when it applies, so solves after the first allocate nothing when they
  /// restart. About kTableSize forward-kinematics evaluations.
  void prepare(const Skeleton& skeleton);
  /// Ranks the table (built on first use, from a fixed seed, so results never depend on which
  /// solves came before) by the weighted distance of its effector poses to `targets` plus, for the
  /// kStartCandidates nearest them, kStartRankWeight times its distance from `start`; and reseeds
  /// the uniform sampler with `seed`.
  /// With `nearby`, the first kNearbySeeds seeds lie near the start.
  void begin(const Skeleton& skeleton, const std::vector<IkTarget>& targets, const Eigen::VectorXd& start,
             std::uint64_t seed, bool nearby);
  /// Writes seed number `restart` (1-based) into `out` (sized n): kNearbySeeds near `start` (when
  /// begun with `nearby`), then ranked table entries, then uniform samples within the limits
  /// (start +- pi for unbounded DOFs).
  void seed(const Skeleton& skeleton, int restart, const Eigen::VectorXd& start, Eigen::VectorXd& out);
  /// Records `stuck`, the result of an attempt that failed: later ranked seeds skip table entries
  /// near it (kAvoidDistance). At most kRankedSeeds + 1 are kept.
  void avoid(const Eigen::VectorXd& stuck);

 private:
  void build(const Skeleton& skeleton);
  // positionWeights_ from the spread of each effector's table positions.
  void weighPositions(int effectors);
  bool avoided(int sample) const;
  void addDistances(const IkTarget& target, bool planar);
  double startDistance(int sample, const Eigen::VectorXd& start) const;

  bool useTable_ = false, built_ = false, nearby_ = false;
  Eigen::MatrixXd dofs_;                 // n x kTableSize
  Eigen::VectorXd inverseRanges_;        // n: 1 / each DOF's range (2 pi when unbounded)
  std::vector<double> positionWeights_;  // per effector: kPositionRankWeight / spread^2
  Eigen::MatrixXd avoided_;              // n x (kRankedSeeds + 1): failed attempts' results
  int avoidedCount_ = 0;
  int nextRanked_ = 0;  // next entry of ranked_ to offer
  // Per effector, kPoseComponents columns of kTableSize: position x, y, z, quaternion w, x, y, z.
  static constexpr int kPoseComponents = 7;
  Eigen::MatrixXd poses_;
  std::vector<double> distances_;  // kTableSize: the ranking's weighted distances
  std::uint64_t seed_ = 0;
  bool rngSeeded_ = false;
  std::vector<std::pair<double, int>> ranked_;  // (distance, sample)
  KinematicState state_;
  std::mt19937_64 rng_;
};

/// True when DOF `dof` is a translation (length units): prismatic, planar translation, or one of a
/// free joint's first three; every other DOF is an angle.
bool isTranslationDof(const Skeleton& skeleton, int dof);

/// Uniform [0, 1) from 53 random bits: identical on every standard library, unlike
/// std::uniform_real_distribution.
inline double unitUniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace articulate::detail
