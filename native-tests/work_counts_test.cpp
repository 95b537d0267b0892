// Work counters that guard speed in CI: fixed problem sets whose total iterations, residual
// evaluations and Jacobian evaluations are asserted exactly, so a change that makes the solver do
// more work fails the suite on any machine, however noisy. Times stay in the benchmarks. When a
// change lowers a count on purpose, update the expected value here and say why in CHANGELOG.md.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/presets/presets.h"
#include "articulate/problems/ik.h"
#include "test_support.h"

namespace articulate {
namespace {

// Recorded totals of the problem sets below (see the file comment).
constexpr long kPandaAttempts = 381, kPandaIterations = 4353, kPandaIterationsWithoutSlide = 3733;
constexpr long kHumanoidIterations = 1285, kHumanoidResidualEvaluations = 1485;
constexpr long kFarLampAttempts = 54, kFarLampIterations = 1440;
constexpr long kHumanoidFarHandIterations = 600;
constexpr long kHumanoidFarHandDefaultAttempts = 12, kHumanoidFarHandDefaultIterations = 713;

struct Work {
  long iterations = 0, residualEvaluations = 0, jacobianEvaluations = 0, attempts = 0;
  int reached = 0, solves = 0;

  void add(const IkResult& result) {
    iterations += result.totalIterations;
    residualEvaluations += result.summary.residualEvaluations;
    jacobianEvaluations += result.summary.jacobianEvaluations;
    attempts += result.attempts;
    reached += result.reached ? 1 : 0;
    ++solves;
  }
};

void print(const char* name, const Work& work) {
  std::printf(
      "%s: %d solves, %d reached, %ld attempts, %ld iterations, %ld residual and %ld Jacobian evaluations\n",
      name, work.solves, work.reached, work.attempts, work.iterations, work.residualEvaluations,
      work.jacobianEvaluations);
}

// 300 random in-limit Panda flange poses, each solved from the rest pose with `options`.
Work solvePandaPoses(const IkOptions& options) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  std::mt19937_64 rng(20261216);
  KinematicState state;
  Work work;
  for (int k = 0; k < 300; ++k) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = testing::uniform(rng, arm.lowerLimits()[i], arm.upperLimits()[i]);
    forwardKinematics(arm, q, state);
    const Frame& flange = state.effectors[0];
    work.add(solver.solve({IkTarget::atPose(0, flange.translation, Eigen::Quaterniond(flange.rotation))},
                          arm.restPose(), options));
  }
  return work;
}

TEST(WorkCounts, PandaPosesWithDefaults) {
  const Work work = solvePandaPoses(IkOptions{});
  print("panda poses", work);
  EXPECT_EQ(work.reached, 300);
  EXPECT_EQ(work.attempts, kPandaAttempts);
  EXPECT_EQ(work.iterations, kPandaIterations);
}

// The same poses without the slide back toward the start: the same attempts (the slide comes
// after the restart that reached), fewer iterations.
TEST(WorkCounts, PandaPosesWithoutTheSlideToTheStart) {
  IkOptions options;
  options.slideToStart = false;
  const Work work = solvePandaPoses(options);
  print("panda poses, no slide", work);
  EXPECT_EQ(work.reached, 300);
  EXPECT_EQ(work.attempts, kPandaAttempts);
  EXPECT_EQ(work.iterations, kPandaIterationsWithoutSlide);
}

// Targets beyond the arm's reach cost one attempt each: no restart can reach them.
TEST(WorkCounts, FarTargetsTakeOneAttempt) {
  const Skeleton arm = pandaArm();
  IkSolver solver(arm);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d direction = testing::randomUnit(rng);
    const Eigen::Vector3d target =
        Eigen::Vector3d(0.0, 0.0, 0.333) + testing::uniform(rng, 1.2, 3.0) * direction;
    const IkResult result = solver.solve({IkTarget::atPosition(0, target)}, arm.restPose());
    EXPECT_FALSE(result.reached);
    EXPECT_EQ(result.attempts, 1) << "target " << target.transpose();
  }
}

// The demo's lamp, its foot and the top of its post pinned at weight 1000, with the head target
// beyond reach of the pinned post: the base may translate, so the head alone is never out of
// reach, but the head and the post's pin together are (apart by more than the arm's lengths), so
// no restart can reach both. Restarts follow only an attempt that did not stretch the arm toward
// the target, at most 3 (before that proof, every far solve ran all 20), and every far solve ends
// at the closest reach. lamp_floor_drag_test.cpp compares far and reachable frames of a drag.
TEST(WorkCounts, PinnedLampFarHeadIsCheapAndEndsAtTheClosestReach) {
  const Skeleton lamp = articulate::lamp();
  IkSolver solver(lamp);
  const KinematicState rest = forwardKinematics(lamp, lamp.restPose());
  const int head = lamp.effectorIndex("head"), foot = lamp.effectorIndex("foot"),
            top = lamp.effectorIndex("base_top");
  const Eigen::Vector3d post = rest.effectors[static_cast<size_t>(top)].translation;
  const LampOptions sizes;
  const double reach = sizes.l1 + sizes.l2 + sizes.p0.norm();
  std::vector<IkTarget> targets = {
      IkTarget::atPosition(head, Eigen::Vector3d::Zero()),
      IkTarget::atPosition(foot, rest.effectors[static_cast<size_t>(foot)].translation, 1000.0),
      IkTarget::atPosition(top, post, 1000.0)};
  std::mt19937_64 rng(12);
  Work far;
  for (int k = 0; k < 50; ++k) {
    // Directions the stretched arm can point (theta1 within its limits of +-2.6 rad).
    const double angle = testing::uniform(rng, -2.4, 2.4);
    const double distance = reach * testing::uniform(rng, 1.02, 2.0);
    targets[0].position = post + distance * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    const IkResult result = solver.solve(targets, lamp.restPose());
    far.add(result);
    EXPECT_FALSE(result.reached);
    EXPECT_LE(result.attempts, 4) << "frame " << k;
    // The closest reach: the arm stretched toward the target from the post, which the pins let
    // give a little. Held exactly, the error would be distance - reach (the upper bound); moving
    // the post by d toward the target costs the two pins at least 1000 d^2 / 2, so the optimum
    // gains at most 1/501 of that.
    const double held = distance - reach;
    EXPECT_LE(result.targets[0].positionError, held + 1e-9) << "frame " << k;
    EXPECT_GE(result.targets[0].positionError, held * (1.0 - 1.0 / 501.0)) << "frame " << k;
  }
  print("pinned lamp, far head", far);
  EXPECT_EQ(far.attempts, kFarLampAttempts);
  EXPECT_EQ(far.iterations, kFarLampIterations);
}

// The human scene's targets at `state` (the rest pose): the right hand where it is at weight 10,
// the feet and toes pinned where they are at weight 1000.
std::vector<IkTarget> handAndPinnedFeet(const Skeleton& body, const KinematicState& state) {
  auto at = [&](const char* name) {
    return state.effectors[static_cast<size_t>(body.effectorIndex(name))].translation;
  };
  std::vector<IkTarget> targets = {
      IkTarget::atPosition(body.effectorIndex("right_hand"), at("right_hand"), 10.0)};
  for (const char* pin : {"left_foot", "right_foot", "left_toes", "right_toes"})
    targets.push_back(IkTarget::atPosition(body.effectorIndex(pin), at(pin), 1000.0));
  return targets;
}

// The human at its rest pose with the right hand and both feet and toes targeted where they are.
struct PinnedHumanAtRest {
  Skeleton body = humanoid();
  Eigen::VectorXd q = body.restPose();
  KinematicState state;
  std::vector<IkTarget> targets;
  PinnedHumanAtRest() {
    forwardKinematics(body, q, state);
    targets = handAndPinnedFeet(body, state);
  }
};

// The 3D human with the demo's settings (feet and toes pinned at weight 1000, the right hand
// dragged at weight 10, minimal change and prior 1e-3, 30 iterations) over a 200-frame drag.
TEST(WorkCounts, HumanoidDragWithSoftTerms) {
  const Skeleton body = humanoid();
  const PosePrior prior = PosePrior::fit(humanoidExamplePoses(body));
  IkSolver solver(body);
  KinematicState state;
  Eigen::VectorXd q = body.restPose();
  forwardKinematics(body, q, state);
  std::vector<IkTarget> targets = handAndPinnedFeet(body, state);
  const Eigen::Vector3d hand = targets[0].position;
  IkOptions options = testing::humanSceneOptions(body, prior);
  Work work;
  double worstPin = 0.0, worstHand = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double phase = 2.0 * 3.14159265358979323846 * k / 200.0;
    targets[0].position = hand + Eigen::Vector3d(-0.25 * std::sin(phase), 0.35 * (1.0 - std::cos(phase)),
                                                 0.3 * std::sin(phase));
    const IkResult result = solver.solve(targets, q, options);
    work.add(result);
    EXPECT_NE(result.summary.reason, TerminationReason::IterationLimit) << "frame " << k;
    worstHand = std::max(worstHand, result.targets[0].positionError);
    for (size_t i = 1; i < targets.size(); ++i)
      worstPin = std::max(worstPin, result.targets[i].positionError);
    q = result.dofs;
  }
  print("humanoid drag", work);
  EXPECT_LT(worstPin, 1e-4);   // pins slip less than 0.1 mm
  EXPECT_LT(worstHand, 2e-3);  // the hand follows within 2 mm against the soft terms
  EXPECT_EQ(work.attempts, 200);
  EXPECT_EQ(work.iterations, kHumanoidIterations);
  EXPECT_EQ(work.residualEvaluations, kHumanoidResidualEvaluations);
}

// The human scene's settings with the right hand dragged far out of reach of the pinned feet:
// the hand and a foot's pin lie farther apart than the limbs between them, so the soft solve
// keeps its compromise after one attempt (it ran 21, 636 iterations in all, before that proof).
TEST(WorkCounts, HumanoidHandFarFromItsPinnedFeetTakesOneAttempt) {
  PinnedHumanAtRest scene;
  const Skeleton& body = scene.body;
  const PosePrior prior = PosePrior::fit(humanoidExamplePoses(body));
  IkSolver solver(body);
  const Eigen::VectorXd& q = scene.q;
  std::vector<IkTarget>& targets = scene.targets;
  const Eigen::Vector3d hand = targets[0].position;
  const IkOptions options = testing::humanSceneOptions(body, prior);
  IkOptions once = options;
  once.restarts = 0;
  Work work;
  for (int k = 0; k < 20; ++k) {
    targets[0].position = hand + Eigen::Vector3d(0.5 + 0.1 * k, 1.5, 0.3);
    const IkResult result = solver.solve(targets, q, options);
    work.add(result);
    EXPECT_EQ(result.attempts, 1) << "frame " << k;
    // Nothing but the restarts is skipped: the pose is the single attempt's, to the bit.
    EXPECT_EQ(result.dofs, solver.solve(targets, q, once).dofs) << "frame " << k;
    // The pins give a little against a hand pulled 2 m away (weights 1000 and 10).
    for (size_t i = 1; i < targets.size(); ++i) EXPECT_LT(result.targets[i].positionError, 3e-2);
  }
  print("humanoid, hand far from the pinned feet", work);
  EXPECT_EQ(work.reached, 0);
  EXPECT_EQ(work.iterations, kHumanoidFarHandIterations);
}

// The same hand out of reach with default options (no soft terms): the proof allows kFarRestarts,
// and they end at the first that comes no closer than the best attempt (before that rule: all 4
// attempts each, 24 in all, and 1505 iterations). The restarts never return a farther reach.
TEST(WorkCounts, HumanoidHandFarWithDefaultsStopsWhenARestartComesNoCloser) {
  PinnedHumanAtRest scene;
  IkSolver solver(scene.body);
  const Eigen::VectorXd& q = scene.q;
  std::vector<IkTarget>& targets = scene.targets;
  const Eigen::Vector3d hand = targets[0].position;
  IkOptions once;
  once.restarts = 0;
  Work work;
  for (int k = 0; k < 6; ++k) {
    targets[0].position = hand + Eigen::Vector3d(0.5 + 0.3 * k, 1.5, 0.3);
    const IkResult result = solver.solve(targets, q, IkOptions());
    work.add(result);
    EXPECT_FALSE(result.reached) << "frame " << k;
    EXPECT_LE(result.summary.finalCost, solver.solve(targets, q, once).summary.finalCost) << "frame " << k;
  }
  print("humanoid, hand far from the pinned feet, defaults", work);
  EXPECT_EQ(work.attempts, kHumanoidFarHandDefaultAttempts);
  EXPECT_EQ(work.iterations, kHumanoidFarHandDefaultIterations);
}

}  // namespace
}  // namespace articulate
