#pragma once
/// \file
/// Seeded benchmark inputs shared by every benchmark file. All targets are built once, outside the
/// timed loops, from std::mt19937_64 with the project's portable [0, 1) conversion, so every run (and
/// every machine) solves exactly the same problems.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "articulate/model/skeleton.h"
#include "articulate/problems/ik.h"

namespace articulate_bench {

/// Number of random Panda configurations every 7-DOF benchmark cycles through.
constexpr int kArmTargetCount = 1000;
/// Seed of the Panda configuration sampler.
constexpr std::uint64_t kArmSeed = 20240601;
/// Perturbed humanoid poses generated per humanoidExamplePoses() entry.
constexpr int kHumanoidPosesPerExample = 40;
/// Number of humanoidExamplePoses() entries (documented as nine).
constexpr int kHumanoidExampleCount = 9;
/// Total humanoid cases, the iteration count of the humanoid benchmark.
constexpr int kHumanoidCaseCount = kHumanoidPosesPerExample * kHumanoidExampleCount;
/// Seed of the humanoid perturbation sampler.
constexpr std::uint64_t kHumanoidSeed = 20240602;
/// Half-width of the uniform per-DOF perturbation applied to the humanoid examples. Radians (and
/// meters for the root translation).
constexpr double kHumanoidPerturbation = 0.15;
/// Number of humanoid cases perturbed from the rest pose (humanoidRestCases()), which
/// bench/wasm/humanoid.mjs rebuilds in JavaScript from the same seed.
constexpr int kHumanoidRestCaseCount = 200;
/// Seed of the rest-pose perturbation sampler.
constexpr std::uint64_t kHumanoidRestSeed = 20240603;
/// Position and orientation tolerance of the full-pose benchmarks, for Articulate and KDL alike.
/// Meters and radians.
constexpr double kPoseTolerance = 1e-5;

/// A uniformly random in-limit Panda configuration and its flange pose.
struct ArmTarget {
  /// Joint values q1..q7, radians, within the pandaArm() limits.
  Eigen::VectorXd dofs;
  /// Flange pose computed by Articulate's forward kinematics of `dofs`.
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
};

/// The pandaArm() skeleton, built once.
const articulate::Skeleton& pandaSkeleton();

/// kArmTargetCount configurations drawn uniformly within the Panda limits (seed kArmSeed), with
/// their flange poses. Built on first use.
const std::vector<ArmTarget>& armTargets();

/// One humanoid IK problem: five position targets and the warm start to solve them from.
struct HumanoidCase {
  /// Targets for head, left_hand, right_hand, left_foot and right_foot, in that order, at the
  /// effector positions of a perturbed example pose.
  std::vector<articulate::IkTarget> targets;
  /// The unperturbed example pose the solve starts from.
  Eigen::VectorXd warmStart;
};

/// The humanoid() skeleton (default height), built once.
const articulate::Skeleton& humanoidSkeleton();

/// kHumanoidPosesPerExample cases per humanoidExamplePoses() entry (seed kHumanoidSeed): each DOF of
/// the example is moved by a uniform offset in +-kHumanoidPerturbation and clamped to its limits.
/// Built on first use.
const std::vector<HumanoidCase>& humanoidCases();

/// kHumanoidRestCaseCount cases from the humanoid's rest pose (seed kHumanoidRestSeed): each DOF is
/// moved by a uniform offset in +-kHumanoidPerturbation (rest[i] + (2u - 1) * 0.15) and the pose
/// clamped to the limits (clampToLimits); warm start = the rest pose. Only public data (the preset,
/// its rest pose and limits), so the WebAssembly benchmark builds the very same problems.
const std::vector<HumanoidCase>& humanoidRestCases();

}  // namespace articulate_bench
