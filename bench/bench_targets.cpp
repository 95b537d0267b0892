#include "bench_targets.h"

#include <random>
#include <string>

#include "articulate/kinematics/kinematics.h"
#include "articulate/presets/presets.h"

namespace articulate_bench {

namespace {

/// Uniform [0, 1) with 53 random bits; identical under libstdc++ and libc++.
double unitUniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::vector<ArmTarget> makeArmTargets() {
  const articulate::Skeleton& arm = pandaSkeleton();
  const int flange = arm.effectorIndex("flange");
  std::mt19937_64 rng(kArmSeed);
  articulate::KinematicState state;
  std::vector<ArmTarget> targets(static_cast<size_t>(kArmTargetCount));
  for (ArmTarget& target : targets) {
    target.dofs.resize(arm.dofCount());
    for (int i = 0; i < arm.dofCount(); ++i) {
      const double lo = arm.lowerLimits()[i], hi = arm.upperLimits()[i];
      target.dofs[i] = lo + unitUniform(rng) * (hi - lo);
    }
    articulate::forwardKinematics(arm, target.dofs, state);
    const articulate::Frame& frame = state.effectors[static_cast<size_t>(flange)];
    target.flange.linear() = frame.rotation;
    target.flange.translation() = frame.translation;
  }
  return targets;
}

std::vector<HumanoidCase> makeHumanoidCases() {
  const articulate::Skeleton& body = humanoidSkeleton();
  const std::vector<std::string> names = {"head", "left_hand", "right_hand", "left_foot", "right_foot"};
  std::vector<int> effectors;
  for (const std::string& name : names) effectors.push_back(body.effectorIndex(name));

  std::mt19937_64 rng(kHumanoidSeed);
  articulate::KinematicState state;
  std::vector<HumanoidCase> cases;
  for (const Eigen::VectorXd& example : articulate::humanoidExamplePoses(body)) {
    for (int k = 0; k < kHumanoidPosesPerExample; ++k) {
      Eigen::VectorXd pose = example;
      for (int i = 0; i < body.dofCount(); ++i)
        pose[i] += (2.0 * unitUniform(rng) - 1.0) * kHumanoidPerturbation;
      pose = body.clampToLimits(pose);
      articulate::forwardKinematics(body, pose, state);
      HumanoidCase c;
      for (int effector : effectors)
        c.targets.push_back(articulate::IkTarget::atPosition(
            effector, state.effectors[static_cast<size_t>(effector)].translation));
      c.warmStart = example;
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

// Targets of head, hands and feet at the effector positions of `pose`.
std::vector<articulate::IkTarget> humanoidTargets(const articulate::Skeleton& body,
                                                  const Eigen::VectorXd& pose) {
  articulate::KinematicState state;
  articulate::forwardKinematics(body, pose, state);
  std::vector<articulate::IkTarget> targets;
  for (const char* name : {"head", "left_hand", "right_hand", "left_foot", "right_foot"}) {
    const int effector = body.effectorIndex(name);
    targets.push_back(articulate::IkTarget::atPosition(
        effector, state.effectors[static_cast<size_t>(effector)].translation));
  }
  return targets;
}

std::vector<HumanoidCase> makeHumanoidRestCases() {
  const articulate::Skeleton& body = humanoidSkeleton();
  std::mt19937_64 rng(kHumanoidRestSeed);
  std::vector<HumanoidCase> cases;
  for (int k = 0; k < kHumanoidRestCaseCount; ++k) {
    Eigen::VectorXd pose = body.restPose();
    for (int i = 0; i < body.dofCount(); ++i)
      pose[i] += (2.0 * unitUniform(rng) - 1.0) * kHumanoidPerturbation;
    pose = body.clampToLimits(pose);
    HumanoidCase c;
    c.targets = humanoidTargets(body, pose);
    c.warmStart = body.restPose();
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace

const articulate::Skeleton& pandaSkeleton() {
  static const articulate::Skeleton skeleton = articulate::pandaArm();
  return skeleton;
}

const std::vector<ArmTarget>& armTargets() {
  static const std::vector<ArmTarget> targets = makeArmTargets();
  return targets;
}

const articulate::Skeleton& humanoidSkeleton() {
  static const articulate::Skeleton skeleton = articulate::humanoid();
  return skeleton;
}

const std::vector<HumanoidCase>& humanoidCases() {
  static const std::vector<HumanoidCase> cases = makeHumanoidCases();
  return cases;
}

const std::vector<HumanoidCase>& humanoidRestCases() {
  static const std::vector<HumanoidCase> cases = makeHumanoidRestCases();
  return cases;
}

}  // namespace articulate_bench
