#pragma once
/// \file
/// Internal: the compiled form of a skeleton that the kinematics loops read. Not part of the API;
/// it may change in any release.

#include <Eigen/Core>
#include <vector>

#include "articulate/model/joint.h"

namespace articulate::detail {

/// Precomputed per-joint data that kinematics loops read instead of the JointSpec: the offset as
/// a matrix and flags that let the common cases (pure translation offsets, z axes) skip work.
struct CompiledJoint {
  JointType type;                     ///< Joint kind.
  int parent;                         ///< Parent index or -1.
  int firstDof;                       ///< First DOF index.
  Eigen::Matrix3d offsetRotation;     ///< Offset rotation as a matrix.
  Eigen::Vector3d offsetTranslation;  ///< Offset translation.
  bool offsetRotates;                 ///< False when the offset rotation is the identity.
  Eigen::Vector3d axis;               ///< Unit axis for revolute and prismatic joints.
  bool axisIsZ;            ///< True when the axis is +z, so a revolute joint needs one sine/cosine pair.
  bool mimic;              ///< True for a mimic joint: it reads DOF `firstDof` through the two numbers below.
  double mimicMultiplier;  ///< Value = mimicMultiplier * dofs[firstDof] + mimicOffset (mimic only).
  double mimicOffset;      ///< Radians or length units (mimic only).
  int motionSlot;          ///< Index of the joint's first entry in per-pose motion tables (== firstDof
                           ///< unless mimic; mimic joints get slots after the last DOF).
  bool offsetPermutes;     ///< The offset rotation is a signed permutation (quarter turns, such as DH
                           ///< twists of +-90 degrees): composing it only moves and negates columns.
  int offsetColumn[3];     ///< Column j of the offset rotation is offsetSign[j] * e_{offsetColumn[j]}
  double offsetSign[3];    ///< (offsetPermutes only).
};

/// True for a revolute joint about its own z axis (every DH joint): its motion is one sine/cosine
/// pair (forward kinematics computes a batch of them at once) and its column is z x (p - o), z.
inline bool turnsAboutZ(const CompiledJoint& joint) {
  return joint.axisIsZ && (joint.type == JointType::Revolute || joint.type == JointType::PlanarRevolute);
}

/// One joint of the revolute-z pass (ZPass), the packed form of its CompiledJoint: the only data
/// the pass reads per joint, in one small record the loop streams.
struct ZPassJoint {
  /// Offset translation (CompiledJoint::offsetTranslation).
  Eigen::Vector3d offset;
  /// Base column j is sign[j] (the same sign in all three entries) times the parent's rotation
  /// column whose first entry is at column[j] (0, 3 or 6): CompiledJoint::offsetSign and
  /// offsetColumn, or 1 and column j when the offset does not rotate (multiplying by 1 leaves
  /// every bit, so one code serves both). A vector rather than a number, so that the pass
  /// multiplies by it straight from memory instead of first copying the number into each entry.
  Eigen::Vector3d sign[3];
  /// First-entry index of each source column in the parent's rotation data (see `sign`).
  int column[3];
  /// Parent joint, or -1 for a root (whose base is its CompiledJoint's offset itself).
  int parent;
  /// The joint's DOF, or -1 for a fixed joint (whose moving frame is its base).
  int dof;
};

/// The revolute-z pass: every joint of the skeleton in topological order, when each is fixed or
/// turnsAboutZ() without mimicking, and each offset rotation is the identity or a signed
/// permutation (DH chains, the arm presets, URDF arms without grippers). Forward kinematics then
/// reads only these records, with no branch on joint kind or offset kind; the DOFs are then
/// numbered joint by joint, so the angles are the DOF vector itself.
struct ZPass {
  /// One record per joint; empty when the pass does not apply.
  std::vector<ZPassJoint> joints;
};

/// Per-effector data that forward kinematics and effectorJacobian() read instead of walking the
/// skeleton on every call.
struct CompiledEffector {
  /// Effector point in its joint's frame (EffectorSpec::point).
  Eigen::Vector3d point;
  /// Joint the effector is attached to.
  int joint;
  /// Every moving joint from the root to the effector's joint turnsAboutZ() and none is a mimic
  /// joint (revoluteZChain() in kinematics/jacobian_columns.h): its columns come from the frames.
  bool zChain;
  /// zChain, and those joints own every DOF: the Jacobian has no column to zero.
  bool coversDofs;
  /// The effector's rotation (Skeleton::effectorRotation()) is the identity, exactly: forward
  /// kinematics then composes it by detail::timesIdentity() (math/times_identity.h) instead
  /// of a full product.
  bool rotationIsIdentity;
};

/// One term of a Jacobian column: DOF `dof` moves the effector by `coefficient` times the motion
/// in slot `slot`. Used only on paths that contain mimic joints.
struct ColumnTerm {
  int dof;             ///< Column (DOF index).
  int slot;            ///< Motion slot (see CompiledJoint::motionSlot).
  double coefficient;  ///< 1 for a joint's own DOF, the mimic multiplier for a follower.
};

}  // namespace articulate::detail
