#pragma once
// Helpers shared by the tests: seeded sampling that gives identical sequences on every standard
// library, catching the field of an articulate::Error, and terse skeleton-spec builders.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "articulate/error.h"
#include "articulate/model/joint.h"
#include "articulate/model/skeleton.h"
#include "articulate/problems/ik.h"

namespace articulate::testing {

/// Pi, for sampling angles.
constexpr double kPi = 3.14159265358979323846;

/// Uniform [0, 1) from 53 bits (std::uniform_real_distribution differs between libraries).
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Uniform in [lo, hi).
inline double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

/// A unit vector, by rejection from the unit ball (the 0.1 floor keeps normalization well conditioned).
inline Eigen::Vector3d randomUnit(std::mt19937_64& rng) {
  for (;;) {
    const Eigen::Vector3d v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    if (v.norm() > 0.1 && v.norm() <= 1.0) return v.normalized();
  }
}

/// A rotation by an angle uniform in [-pi, pi) about a randomUnit() axis.
inline Eigen::Quaterniond randomRotation(std::mt19937_64& rng) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(uniform(rng, -kPi, kPi), randomUnit(rng)));
}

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

namespace detail {

// Runs `action` and describes how it ended: `read` of the articulate::Error it throws, a marker
// for any other exception (so the comparison fails instead of aborting the test), or `nothing`.
template <typename Action, typename Read>
std::string describeThrow(Action& action, Read read, const char* nothing) {
  try {
    action();
  } catch (const Error& error) {
    return read(error);
  } catch (...) {
    return "<other exception>";
  }
  return nothing;
}

}  // namespace detail

/// Field of the articulate::Error `action` throws; "<nothing thrown>" when it returns normally and
/// "<other exception>" when it throws anything else.
template <typename Action>
std::string thrownField(Action action) {
  return detail::describeThrow(
      action, [](const Error& error) { return error.field(); }, "<nothing thrown>");
}

/// Full message ("field: problem") of the articulate::Error `action` throws; empty when it returns
/// normally and "<other exception>" when it throws anything else.
template <typename Action>
std::string thrownMessage(Action action) {
  return detail::describeThrow(
      action, [](const Error& error) { return std::string(error.what()); }, "");
}

/// A joint with an axis (used by Revolute and Prismatic joints) and default DOFs.
inline JointSpec joint(const std::string& name, const std::string& parent, JointType type,
                       const Offset& offset = {}, const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ()) {
  JointSpec spec;  // members by name: JointSpec grows (masses, cones) without breaking this
  spec.name = name;
  spec.parent = parent;
  spec.type = type;
  spec.offset = offset;
  spec.axis = axis;
  return spec;
}

/// A joint with explicit DOF specs and the default axis. An initializer list (rather than a vector)
/// makes `{dof(...)}` and `{}` pick this overload over the axis one.
inline JointSpec joint(const std::string& name, const std::string& parent, JointType type,
                       const Offset& offset, std::initializer_list<DofSpec> dofs) {
  JointSpec spec = joint(name, parent, type, offset, Eigen::Vector3d::UnitZ());
  spec.dofs = dofs;
  return spec;
}

/// Two unit-length planar revolute joints `a` and `b` whose DOFs are locked (lower == upper ==
/// rest) at the angles `a` and `b` radians, with effector `tip` at the end of `b`.
inline Skeleton lockedTwoLink(double a, double b) {
  std::vector<JointSpec> joints(2);
  joints[0].name = "a";
  joints[0].type = JointType::PlanarRevolute;
  joints[0].dofs = {{"a", a, a, a}};
  joints[1].name = "b";
  joints[1].parent = "a";
  joints[1].type = JointType::PlanarRevolute;
  joints[1].offset = Offset::planar(1.0, 0.0);
  joints[1].dofs = {{"b", b, b, b}};
  return Skeleton(joints, {{"tip", "b", Eigen::Vector3d(1.0, 0.0, 0.0)}});
}

/// An effector at `point` (length units, in the joint's frame) with an optional frame rotation.
inline EffectorSpec effector(const std::string& name, const std::string& jointName,
                             const Eigen::Vector3d& point = Eigen::Vector3d::Zero(),
                             const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity()) {
  return EffectorSpec{name, jointName, point, rotation};
}

/// A rigid offset: `translation` in the parent frame and `rotation` (unit) relative to it.
inline Offset rigid(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation) {
  return Offset{translation, rotation};
}

/// The human scene's natural-posing options (web/demo/scenes/human, bench BM_HumanoidIk5_Natural):
/// minimal change toward the rest pose and `prior`, weight 1e-3 each, 30 iterations. `prior` must
/// outlive the options.
inline IkOptions humanSceneOptions(const Skeleton& body, const PosePrior& prior) {
  IkOptions options;
  options.maxIterations = 30;
  options.regularization = 1e-3;
  options.reference = body.restPose();
  options.naturalness.prior = &prior;
  options.naturalness.priorWeight = 1e-3;
  return options;
}

}  // namespace articulate::testing
