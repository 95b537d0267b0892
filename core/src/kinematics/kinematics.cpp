#include "articulate/kinematics/kinematics.h"

#include <cmath>

#include "articulate/error.h"
#include "articulate/math/rotation.h"
#include "kinematics/jacobian_columns.h"
#include "math/sincos.h"

namespace articulate {

namespace {

// R * Rz(angle) without forming Rz: two columns mix, the third stays.
inline void rotateAboutLocalZ(Eigen::Matrix3d& r, double angle) {
  double s, c;
  detail::sinCos(angle, s, c);
  const Eigen::Vector3d x = r.col(0), y = r.col(1);
  r.col(0) = c * x + s * y;
  r.col(1) = c * y - s * x;
}

inline Eigen::Matrix3d axisAngle(const Eigen::Vector3d& axis, double angle) {
  double s, c;
  detail::sinCos(angle, s, c);
  return c * Eigen::Matrix3d::Identity() + s * skew(axis) + (1.0 - c) * axis * axis.transpose();
}

void resize(const Skeleton& skeleton, KinematicState& state) {
  const size_t joints = static_cast<size_t>(skeleton.jointCount());
  const size_t effectors = static_cast<size_t>(skeleton.effectorCount());
  if (state.joints.size() != joints) state.joints.resize(joints);
  if (state.jointBases.size() != joints) state.jointBases.resize(joints);
  if (state.effectors.size() != effectors) state.effectors.resize(effectors);
}

}  // namespace

namespace {

// The joint's frame after its fixed offset: the parent's frame (or the world) times the offset.
inline void placeBase(const detail::CompiledJoint& joint, const KinematicState& state, Frame& base) {
  if (joint.parent >= 0) {
    const Frame& parent = state.joints[static_cast<size_t>(joint.parent)];
    base.translation.noalias() = parent.rotation * joint.offsetTranslation;
    base.translation += parent.translation;
    if (joint.offsetPermutes) {
      for (int j = 0; j < 3; ++j)
        base.rotation.col(j) = joint.offsetSign[j] * parent.rotation.col(joint.offsetColumn[j]);
    } else if (joint.offsetRotates) {
      base.rotation.noalias() = parent.rotation * joint.offsetRotation;
    } else {
      base.rotation = parent.rotation;
    }
  } else {
    base.translation = joint.offsetTranslation;
    base.rotation = joint.offsetRotation;
  }
}

// The joint's own motion by its values `q`, applied to `frame` (which starts as the base).
inline void applyMotion(const detail::CompiledJoint& joint, const Frame& base, const double* q,
                        Frame& frame) {
  switch (joint.type) {
    case JointType::Fixed:
      break;
    case JointType::PlanarRevolute:
    case JointType::Revolute:
      if (joint.axisIsZ)
        rotateAboutLocalZ(frame.rotation, q[0]);
      else
        frame.rotation = base.rotation * axisAngle(joint.axis, q[0]);
      break;
    case JointType::Prismatic:
      frame.translation += base.rotation * (joint.axis * q[0]);
      break;
    case JointType::PlanarTranslation:
      frame.translation += base.rotation.col(0) * q[0] + base.rotation.col(1) * q[1];
      break;
    case JointType::Ball:
      frame.rotation = base.rotation * expMap(Eigen::Vector3d(q[0], q[1], q[2]));
      break;
    case JointType::Free:
      frame.translation += base.rotation * Eigen::Vector3d(q[0], q[1], q[2]);
      frame.rotation = base.rotation * expMap(Eigen::Vector3d(q[3], q[4], q[5]));
      break;
  }
}

inline void placeEffector(const Skeleton& skeleton, int e, KinematicState& state) {
  const Eigen::Vector3d& point = skeleton.effector(e).point;
  const Frame& joint = state.joints[static_cast<size_t>(skeleton.effectorJoint(e))];
  Frame& frame = state.effectors[static_cast<size_t>(e)];
  frame.translation.noalias() = joint.rotation * point;
  frame.translation += joint.translation;
  frame.rotation.noalias() = joint.rotation * skeleton.effectorRotation(e);
}

// Joint k's base and moving frames, from its parent's (already placed) and its values.
inline void placeJoint(const Skeleton& skeleton, int k, const Eigen::VectorXd& dofs, KinematicState& state) {
  const detail::CompiledJoint& joint = skeleton.compiled(k);
  Frame& base = state.jointBases[static_cast<size_t>(k)];
  placeBase(joint, state, base);
  Frame& frame = state.joints[static_cast<size_t>(k)];
  frame = base;
  const double* q = dofs.data() + joint.firstDof;
  double mimicValue = 0.0;
  if (joint.mimic) {  // a follower reads its leader's value, scaled and offset
    mimicValue = joint.mimicMultiplier * q[0] + joint.mimicOffset;
    q = &mimicValue;
  }
  // The common case inline: a revolute joint about its own z axis (every DH joint).
  if (joint.axisIsZ && (joint.type == JointType::Revolute || joint.type == JointType::PlanarRevolute))
    rotateAboutLocalZ(frame.rotation, q[0]);
  else
    applyMotion(joint, base, q, frame);
}

}  // namespace

void forwardKinematicsUnchecked(const Skeleton& skeleton, const Eigen::VectorXd& dofs,
                                KinematicState& state) {
  resize(skeleton, state);
  const int jointCount = skeleton.jointCount();
  for (int k = 0; k < jointCount; ++k) placeJoint(skeleton, k, dofs, state);
  for (int e = 0; e < skeleton.effectorCount(); ++e) placeEffector(skeleton, e, state);
}

void detail::forwardKinematicsOfJoints(const Skeleton& skeleton, const Eigen::VectorXd& dofs,
                                       KinematicState& state, const std::vector<int>& joints,
                                       const std::vector<int>& effectors) {
  resize(skeleton, state);
  for (int k : joints) placeJoint(skeleton, k, dofs, state);
  for (int e : effectors) placeEffector(skeleton, e, state);
}

void forwardKinematics(const Skeleton& skeleton, const Eigen::VectorXd& dofs, KinematicState& state) {
  skeleton.checkDofs(dofs);
  forwardKinematicsUnchecked(skeleton, dofs, state);
}

KinematicState forwardKinematics(const Skeleton& skeleton, const Eigen::VectorXd& dofs) {
  KinematicState state;
  forwardKinematics(skeleton, dofs, state);
  return state;
}

void effectorJacobian(const Skeleton& skeleton, const Eigen::VectorXd& dofs, const KinematicState& state,
                      int effector, Eigen::MatrixXd& jacobian) {
  skeleton.checkDofs(dofs);
  if (state.effectors.size() != static_cast<size_t>(skeleton.effectorCount()) ||
      state.joints.size() != static_cast<size_t>(skeleton.jointCount()))
    throw Error("state", "does not belong to this skeleton (run forwardKinematics first)");
  if (effector < 0 || effector >= skeleton.effectorCount())
    throw Error("effector", "index " + std::to_string(effector) + " is out of range");
  jacobian.setZero(6, skeleton.dofCount());
  detail::computeDofMotion(skeleton, dofs, state, state.motion);
  detail::forEachEffectorColumn(
      skeleton, state.motion, state, effector,
      [&](int column, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
        jacobian.block<3, 1>(0, column) = linear;
        jacobian.block<3, 1>(3, column) = angular;
      });
}

}  // namespace articulate
