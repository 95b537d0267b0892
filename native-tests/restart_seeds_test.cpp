// The restart seeds' workspace table: ranked by the targets in the workspace's own units, and
// skipping the neighbourhood of attempts that failed.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/presets/presets.h"
#include "problems/ik_seeds.h"
#include "test_support.h"

namespace articulate {
namespace {

using detail::RestartSeeds;

// The first `count` ranked seeds for a pose target of `skeleton`'s first effector.
std::vector<Eigen::VectorXd> rankedSeeds(const Skeleton& skeleton, RestartSeeds& seeds,
                                         const IkTarget& target, const std::vector<Eigen::VectorXd>& failed,
                                         int count, const Eigen::VectorXd& start) {
  seeds.begin(skeleton, {target}, start, 1, false);
  for (const Eigen::VectorXd& stuck : failed) seeds.avoid(stuck);
  std::vector<Eigen::VectorXd> out;
  for (int restart = 1; restart <= count; ++restart) {
    Eigen::VectorXd q(skeleton.dofCount());
    seeds.seed(skeleton, restart, skeleton.restPose(), q);
    out.push_back(q);
  }
  return out;
}

std::vector<Eigen::VectorXd> rankedSeeds(const Skeleton& skeleton, RestartSeeds& seeds,
                                         const IkTarget& target, const std::vector<Eigen::VectorXd>& failed,
                                         int count) {
  return rankedSeeds(skeleton, seeds, target, failed, count, skeleton.restPose());
}

IkTarget poseOf(const Skeleton& skeleton, const Eigen::VectorXd& q) {
  KinematicState state;
  forwardKinematics(skeleton, q, state);
  const Frame& flange = state.effectors[0];
  return IkTarget::atPose(0, flange.translation, Eigen::Quaterniond(flange.rotation));
}

// The Panda with every length multiplied by `scale`: the same arm in other units.
Skeleton scaledPanda(double scale) {
  const Skeleton panda = pandaArm();
  std::vector<JointSpec> joints = panda.joints();
  std::vector<EffectorSpec> effectors = panda.effectors();
  for (JointSpec& joint : joints) joint.offset.translation *= scale;
  for (EffectorSpec& effector : effectors) effector.point *= scale;
  return Skeleton(joints, effectors, panda.name());
}

// RMS over DOFs of the difference divided by each DOF's range (the Panda's are all bounded).
double normalizedDistance(const Skeleton& skeleton, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::ArrayXd range = skeleton.upperLimits() - skeleton.lowerLimits();
  return std::sqrt(((a - b).array() / range).square().mean());
}

TEST(RestartSeeds, RankingDoesNotDependOnTheLengthUnit) {
  // Positions are weighed against orientations per squared workspace spread, so the same arm in
  // centimetres ranks the table as in metres (raw squared lengths would let positions dominate).
  const Skeleton metres = pandaArm(), centimetres = scaledPanda(100.0);
  RestartSeeds seedsM, seedsCm;
  Eigen::VectorXd q(7);
  q << 0.4, -0.9, 1.1, -2.2, 0.7, 2.5, -1.3;
  const IkTarget targetM = poseOf(metres, q), targetCm = poseOf(centimetres, q);
  const auto rankedM = rankedSeeds(metres, seedsM, targetM, {}, RestartSeeds::kRankedSeeds);
  const auto rankedCm = rankedSeeds(centimetres, seedsCm, targetCm, {}, RestartSeeds::kRankedSeeds);
  ASSERT_EQ(rankedM.size(), static_cast<size_t>(RestartSeeds::kRankedSeeds));
  for (size_t k = 0; k < rankedM.size(); ++k) EXPECT_EQ(rankedM[k], rankedCm[k]) << "seed " << k + 1;
}

TEST(RestartSeeds, RankedSeedsSkipTheNeighbourhoodOfFailedAttempts) {
  const Skeleton panda = pandaArm();
  RestartSeeds seeds;
  Eigen::VectorXd q(7);
  q << -1.2, 0.8, -0.6, -1.4, 2.1, 1.9, 0.5;
  const IkTarget target = poseOf(panda, q);
  // Without failures: the ranked entries in order.
  const auto all = rankedSeeds(panda, seeds, target, {}, RestartSeeds::kRankedSeeds);
  const std::vector<Eigen::VectorXd> failed = {all[0], all[3]};
  const auto kept = rankedSeeds(panda, seeds, target, failed, 6);
  for (const Eigen::VectorXd& seed : kept)
    for (const Eigen::VectorXd& stuck : failed)
      EXPECT_GE(normalizedDistance(panda, seed, stuck), RestartSeeds::kAvoidDistance);
  // The kept seeds are the unfiltered ranking with the near ones taken out, in the same order.
  std::vector<Eigen::VectorXd> expected;
  for (const Eigen::VectorXd& seed : all) {
    bool near = false;
    for (const Eigen::VectorXd& stuck : failed)
      near = near || normalizedDistance(panda, seed, stuck) < RestartSeeds::kAvoidDistance;
    if (!near) expected.push_back(seed);
  }
  ASSERT_GE(expected.size(), 3u);
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(kept[k], expected[k]) << "seed " << k + 1;
  EXPECT_NE(kept[0], all[0]);
}

// The ranking weighs the distance from the start too: score(q) = pose(q) + start(q), start(q) =
// kStartRankWeight * sum over DOFs of ((q - start) / range)^2, among the samples nearest the target
// pose (the same candidates for every start). Whatever the pose term is, the first seeds Y1 from
// start S1 and Y2 from S2 then satisfy start1(Y1) + start2(Y2) <= start1(Y2) +
// start2(Y1) (add score1(Y1) <= score1(Y2) to score2(Y2) <= score2(Y1)); and the start must matter:
// from the target's own configuration and from the rest pose, the first seeds differ.
TEST(RestartSeeds, RankingPrefersSamplesNearTheStart) {
  const Skeleton panda = pandaArm();
  RestartSeeds seeds;
  const auto startTerm = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& start) {
    const double n = static_cast<double>(panda.dofCount());
    return RestartSeeds::kStartRankWeight * n * std::pow(normalizedDistance(panda, q, start), 2);
  };
  std::mt19937_64 rng(3);
  int differing = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = testing::randomPose(panda, rng);
    const IkTarget target = poseOf(panda, q);
    const Eigen::VectorXd rest = panda.restPose();
    const Eigen::VectorXd y1 = rankedSeeds(panda, seeds, target, {}, 1, q)[0];
    const Eigen::VectorXd y2 = rankedSeeds(panda, seeds, target, {}, 1, rest)[0];
    EXPECT_LE(startTerm(y1, q) + startTerm(y2, rest), startTerm(y2, q) + startTerm(y1, rest) + 1e-12)
        << trial;
    differing += y1 != y2 ? 1 : 0;
  }
  EXPECT_GE(differing, 5);
}

}  // namespace
}  // namespace articulate
