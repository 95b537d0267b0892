// The demo's lamp dragged for a minute as a new user drags it: its base pinned, the floor under
// every link and the bulb (the scene's defaults), one warm-started solve per pointer move along a
// seeded wander that leaves the lamp's reach now and then and comes back.
//
// With the floor, some of these paths lead the lamp into a dead end: the branch of solutions it
// is on ends (the elbow lies on the floor and the head joint is at its limit), and the only
// solutions left are on the mirrored branch, several radians away. No solver that follows the
// target frame by frame can avoid that jump; it could only have been avoided by switching branch
// long before, which needs to know where the pointer goes next. What the solver must do is
// reach every reachable frame, keep the floor, and jump only where the jump is forced.
//
// "Reachable" and "forced" are decided by an independent enumeration of the lamp's whole solution
// set for each head target (a fine grid over theta1, closed-form theta2 and theta3 on both
// branches), not by the solver.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/presets/presets.h"
#include "articulate/problems/constraints.h"
#include "articulate/problems/ik.h"

namespace articulate {
namespace {

constexpr double kMaxJump = 0.5;      // radians per frame, as in drag_tracking_test.cpp
constexpr double kGridSlack = 0.02;   // radians the theta1 grid may be off the true nearest solution
constexpr double kHeadMargin = 0.07;  // the drawn bulb's radius (web/demo/scenes/lamp/model.mjs)
constexpr double kFeasible = 1e-9;    // constraint violation allowed at a returned pose
constexpr int kFrames = 1055;         // one minute of pointer moves in the demo

// The head target of every frame: the new-user wander of /web/demo (a pointer with momentum
// toward a Lissajous goal, a 3-second excursion out of reach every 15 seconds, seeded jitter),
// clamped to the scene's room as the page clamps it.
std::vector<Eigen::Vector2d> wander(const Eigen::Vector2d& start) {
  std::uint64_t seed = 7;
  auto jitter = [&seed] {
    seed = (seed * 1103515245u + 12345u) % 2147483648u;
    return static_cast<double>(seed) / 2147483648.0 - 0.5;
  };
  Eigen::Vector2d p = start, v = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> path;
  for (int frame = 0; frame < kFrames; ++frame) {
    const double phase = static_cast<double>(frame) / kFrames;
    const bool far = std::fmod(phase * 4.0, 1.0) > 0.8;
    const Eigen::Vector2d goal = far ? Eigen::Vector2d(4.0, 1.0)
                                     : Eigen::Vector2d(1.0 + 0.8 * std::sin(6.3 * phase * 3.0),
                                                       0.9 + 0.6 * std::cos(6.3 * phase * 5.0));
    for (int i = 0; i < 2; ++i) v[i] = 0.8 * v[i] + 0.02 * (goal[i] - p[i]) + 0.01 * jitter();
    p += v;
    path.emplace_back(std::clamp(p.x(), -1.2, 2.4), std::clamp(p.y(), kHeadMargin, 2.4));
  }
  return path;
}

// Every solution (theta1, theta2, theta3) of the default lamp with its base at the origin that puts
// the head at `head`, within the joint limits and with every link and the bulb above the floor.
std::vector<Eigen::Vector3d> feasibleSolutions(const Eigen::Vector2d& head) {
  const LampOptions lamp;
  const double reach = lamp.p0.norm(), headAngle = std::atan2(lamp.p0.y(), lamp.p0.x()), limit = 2.6;
  auto wrap = [](double a) { return std::atan2(std::sin(a), std::cos(a)); };
  std::vector<Eigen::Vector3d> solutions;
  constexpr int kSteps = 8000;
  for (int i = 0; i <= kSteps; ++i) {
    const double t1 = -limit + 2.0 * limit * i / kSteps;
    const Eigen::Vector2d elbow(lamp.l1 * std::cos(t1), lamp.l0 + lamp.l1 * std::sin(t1));
    const Eigen::Vector2d d = head - elbow;
    const double dist = d.norm();
    if (dist > lamp.l2 + reach || dist < std::abs(lamp.l2 - reach) || elbow.y() < 0.0) continue;
    // The neck lies on the circle of radius l2 about the elbow and |p0| about the head.
    const double a = (lamp.l2 * lamp.l2 - reach * reach + dist * dist) / (2.0 * dist);
    const double h = std::sqrt(std::max(0.0, lamp.l2 * lamp.l2 - a * a));
    for (double side : {-1.0, 1.0}) {
      const Eigen::Vector2d neck = elbow + (a * d + side * h * Eigen::Vector2d(-d.y(), d.x())) / dist;
      const double t2 = wrap(std::atan2(neck.y() - elbow.y(), neck.x() - elbow.x()) - t1);
      const double t3 = wrap(std::atan2(head.y() - neck.y(), head.x() - neck.x()) - headAngle - t1 - t2);
      if (std::abs(t2) <= limit && std::abs(t3) <= limit && neck.y() >= 0.0 && head.y() >= kHeadMargin)
        solutions.emplace_back(t1, t2, t3);
    }
  }
  return solutions;
}

// The largest change of one arm angle from `pose` to the nearest of `solutions` (infinity if none).
double nearestChange(const std::vector<Eigen::Vector3d>& solutions, const Eigen::VectorXd& pose) {
  double nearest = INFINITY;
  for (const Eigen::Vector3d& s : solutions)
    nearest = std::min(nearest, (s - pose.tail<3>()).cwiseAbs().maxCoeff());
  return nearest;
}

struct WanderStats {
  int reachable = 0, reached = 0, forcedJumps = 0, avoidableJumps = 0;
  double worstViolation = 0.0;
  // Solver iterations and attempts over the frames with a reachable and an unreachable target.
  long reachableIterations = 0, unreachableIterations = 0, unreachableAttempts = 0;
};

WanderStats dragTheLampOverItsFloor() {
  const Skeleton lampSkeleton = lamp();
  const int head = lampSkeleton.effectorIndex("head"), foot = lampSkeleton.effectorIndex("foot"),
            top = lampSkeleton.effectorIndex("base_top");
  std::vector<IkConstraint> constraints;
  for (int j = 0; j < lampSkeleton.jointCount(); ++j)
    constraints.push_back(IkConstraint::linkHalfSpace(j, Eigen::Vector3d::UnitY(), 0.0));
  constraints.push_back(IkConstraint::halfSpace(head, Eigen::Vector3d::UnitY(), 0.0, kHeadMargin));
  const KinematicState rest = forwardKinematics(lampSkeleton, lampSkeleton.restPose());
  // The demo pins the foot and the top of the post at 1000 times the head's weight.
  std::vector<IkTarget> targets{
      IkTarget::atPosition(head, Eigen::Vector3d::Zero()),
      IkTarget::atPosition(foot, rest.effectors[static_cast<size_t>(foot)].translation, 1000.0),
      IkTarget::atPosition(top, rest.effectors[static_cast<size_t>(top)].translation, 1000.0)};
  IkSolver solver(lampSkeleton);
  IkResult result;
  Eigen::VectorXd dofs = lampSkeleton.restPose();
  bool previousReached = true;
  WanderStats stats;
  for (const Eigen::Vector2d& goal :
       wander(rest.effectors[static_cast<size_t>(head)].translation.head<2>())) {
    targets[0].position = Eigen::Vector3d(goal.x(), goal.y(), 0.0);
    solver.solve(targets, constraints, dofs, IkOptions{}, result);
    const std::vector<Eigen::Vector3d> solutions = feasibleSolutions(goal);
    if (!solutions.empty()) {
      ++stats.reachable;
      stats.reached += result.reached ? 1 : 0;
      stats.reachableIterations += result.totalIterations;
    } else {
      stats.unreachableIterations += result.totalIterations;
      stats.unreachableAttempts += result.attempts;
    }
    for (const ConstraintReport& report : result.constraints)
      stats.worstViolation = std::max(stats.worstViolation, report.violation);
    const double jump = (result.dofs - dofs).cwiseAbs().maxCoeff();
    if (previousReached && result.reached && jump > kMaxJump) {
      const bool forced = nearestChange(solutions, dofs) > kMaxJump - kGridSlack;
      ++(forced ? stats.forcedJumps : stats.avoidableJumps);
    }
    previousReached = result.reached;
    dofs = result.dofs;
  }
  return stats;
}

TEST(LampFloorDrag, AMinuteOfDraggingReachesEveryReachableFrameAndJumpsOnlyWhereForced) {
  const WanderStats stats = dragTheLampOverItsFloor();
  const int unreachable = kFrames - stats.reachable;
  std::printf(
      "lamp floor drag: %d reachable frames, %.2f iterations each; %d unreachable, %.2f iterations and %.2f "
      "attempts each\n",
      stats.reachable, static_cast<double>(stats.reachableIterations) / stats.reachable, unreachable,
      static_cast<double>(stats.unreachableIterations) / unreachable,
      static_cast<double>(stats.unreachableAttempts) / unreachable);
  EXPECT_LE(stats.worstViolation, kFeasible);
  EXPECT_GT(stats.reachable, 700);  // premise: most of the minute is within reach
  EXPECT_EQ(stats.reached, stats.reachable);
  EXPECT_EQ(stats.avoidableJumps, 0);
  // Out of reach stays cheap (issue 9: at most 3 times a reachable frame). The pins prove the head
  // and the post's top too far apart, so these frames take one attempt where they took 21 (235
  // iterations) before that proof.
  EXPECT_EQ(stats.unreachableAttempts, unreachable);
  EXPECT_LT(stats.unreachableIterations * stats.reachable, 3 * stats.reachableIterations * unreachable);
  // Premise: this wander does run into the dead end described above (twice, at the time of
  // writing). If the solver ever learns to leave a branch before it ends, this can drop to 0.
  EXPECT_GE(stats.forcedJumps, 1);
}

}  // namespace
}  // namespace articulate
