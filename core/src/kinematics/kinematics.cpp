#include "articulate/kinematics/kinematics.h"

#include <algorithm>
#include <cmath>

#include "articulate/error.h"
#include "articulate/math/rotation.h"
#include "kinematics/jacobian_columns.h"
#include "math/sincos.h"
#include "math/times_identity.h"

namespace articulate {

namespace {

inline Eigen::Matrix3d axisAngle(const Eigen::Vector3d& axis, double angle) {
  double s, c;
  detail::sinCos(angle, s, c);
  return c * Eigen::Matrix3d::Identity() + s * skew(axis) + (1.0 - c) * axis * axis.transpose();
}

inline void resize(const Skeleton& skeleton, KinematicState& state) {
  const size_t joints = static_cast<size_t>(skeleton.jointCount());
  const size_t effectors = static_cast<size_t>(skeleton.effectorCount());
  if (state.joints.size() != joints) state.joints.resize(joints);
  if (state.jointBases.size() != joints) state.jointBases.resize(joints);
  if (state.effectors.size() != effectors) state.effectors.resize(effectors);
}

}  // namespace

namespace {

// A joint's base frame (after its fixed offset, before its motion) as three axis columns and an
// origin, held in registers: building it in a Frame and reading that back would load 16 bytes that
// two narrower stores had just written, which the CPU cannot forward (about a dozen cycles per
// joint, a fifth of a 7-DOF pass).
struct BaseColumns {
  Eigen::Vector3d x, y, z, origin;
};

// The parent's frame (or the world) times the joint's offset.
inline BaseColumns placeBase(const detail::CompiledJoint& joint, const KinematicState& state) {
  if (joint.parent < 0)
    return {joint.offsetRotation.col(0), joint.offsetRotation.col(1), joint.offsetRotation.col(2),
            joint.offsetTranslation};
  const Frame& parent = state.joints[static_cast<size_t>(joint.parent)];
  const Eigen::Matrix3d& r = parent.rotation;
  BaseColumns base;
  base.origin = r * joint.offsetTranslation + parent.translation;
  if (joint.offsetPermutes) {
    base.x = joint.offsetSign[0] * r.col(joint.offsetColumn[0]);
    base.y = joint.offsetSign[1] * r.col(joint.offsetColumn[1]);
    base.z = joint.offsetSign[2] * r.col(joint.offsetColumn[2]);
  } else if (joint.offsetRotates) {
    base.x = r * joint.offsetRotation.col(0);
    base.y = r * joint.offsetRotation.col(1);
    base.z = r * joint.offsetRotation.col(2);
  } else {
    base.x = r.col(0);
    base.y = r.col(1);
    base.z = r.col(2);
  }
  return base;
}

inline void store(const BaseColumns& base, Frame& frame) {
  frame.rotation.col(0) = base.x;
  frame.rotation.col(1) = base.y;
  frame.rotation.col(2) = base.z;
  frame.translation = base.origin;
}

// The joint's own motion by its values `q`, applied to `frame` (which starts as the base).
inline void applyMotion(const detail::CompiledJoint& joint, const Frame& base, const double* q,
                        Frame& frame) {
  switch (joint.type) {
    case JointType::Fixed:
      break;
    case JointType::PlanarRevolute:
    case JointType::Revolute:  // about another axis than z: z axes take placeJoint()'s fast path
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
  const detail::CompiledEffector& effector = skeleton.compiledEffector(e);
  const Eigen::Vector3d& point = effector.point;
  const Frame& joint = state.joints[static_cast<size_t>(effector.joint)];
  Frame& frame = state.effectors[static_cast<size_t>(e)];
  // One expression (the product, then the sum, as two statements would give) stores once.
  frame.translation = joint.rotation * point + joint.translation;
  if (effector.rotationIsIdentity)
    detail::timesIdentity(joint.rotation, frame.rotation);
  else
    frame.rotation.noalias() = joint.rotation * skeleton.effectorRotation(e);
}

// Joint values: a follower reads its leader's value, scaled and offset.
inline const double* jointValues(const detail::CompiledJoint& joint, const Eigen::VectorXd& dofs,
                                 double& mimicValue) {
  const double* q = dofs.data() + joint.firstDof;
  if (!joint.mimic) return q;
  mimicValue = joint.mimicMultiplier * q[0] + joint.mimicOffset;
  return &mimicValue;
}

// A joint's moving frame from its base for every kind but the revolute-about-z fast path: out of
// line, so that the fast path stays small enough to inline into the loop over joints.
void placeMovingFrame(const detail::CompiledJoint& joint, const Frame& base, const Eigen::VectorXd& dofs,
                      Frame& frame) {
  double mimicValue = 0.0;
  frame = base;
  applyMotion(joint, base, jointValues(joint, dofs, mimicValue), frame);
}

// Joint k's base and moving frames, from its parent's (already placed) and its values; `sine` and
// `cosine` are those of its angle when it turnsAboutZ() (jacobian_columns.h). Without `Bases`, a
// z-turning joint's base frame is not stored (the other kinds need it for their motion).
template <bool Bases>
inline void placeJoint(const Skeleton& skeleton, int k, const Eigen::VectorXd& dofs, KinematicState& state,
                       double sine, double cosine) {
  const detail::CompiledJoint& joint = skeleton.compiled(k);
  const BaseColumns base = placeBase(joint, state);
  Frame& baseFrame = state.jointBases[static_cast<size_t>(k)];
  Frame& frame = state.joints[static_cast<size_t>(k)];
  if (detail::turnsAboutZ(joint)) {
    if (Bases) store(base, baseFrame);
    store({cosine * base.x + sine * base.y, cosine * base.y - sine * base.x, base.z, base.origin}, frame);
  } else {
    store(base, baseFrame);
    placeMovingFrame(joint, baseFrame, dofs, frame);
  }
}

// Places joints list[0..count) (or 0..count when `list` is null), in topological order. The sines
// and cosines of a batch of joints are computed first, in one loop that vectorizes.
template <bool Bases>
void placeJoints(const Skeleton& skeleton, const Eigen::VectorXd& dofs, KinematicState& state,
                 const int* list, int count) {
  constexpr int kBatch = 32;
  double angles[kBatch], sines[kBatch], cosines[kBatch];
  for (int first = 0; first < count; first += kBatch) {
    const int size = std::min(kBatch, count - first);
    for (int i = 0; i < size; ++i) {
      const detail::CompiledJoint& joint = skeleton.compiled(list ? list[first + i] : first + i);
      double mimicValue = 0.0;
      angles[i] = detail::turnsAboutZ(joint) ? jointValues(joint, dofs, mimicValue)[0] : 0.0;
    }
    detail::sinCosMany(angles, size, sines, cosines);
    for (int i = 0; i < size; ++i)
      placeJoint<Bases>(skeleton, list ? list[first + i] : first + i, dofs, state, sines[i], cosines[i]);
  }
}

// The frame arrays of a KinematicState, read once: the pass's stores of doubles could otherwise
// alias the vectors' pointers for all the compiler knows, and it would reload them for every joint.
struct ZPassFrames {
  Frame* joints;
  Frame* bases;
};

// Stores joint k's frames from its base in the revolute-z pass (a fixed joint's moving frame is
// its base): placeJoint()'s stores and arithmetic. `sines` and `cosines` start at DOF `firstDof`.
template <bool Bases>
inline void storeZJoint(const detail::ZPassJoint& joint, size_t k, const BaseColumns& base,
                        const double* sines, const double* cosines, int firstDof, const ZPassFrames& out) {
  Frame& frame = out.joints[k];
  if (joint.dof < 0) {
    store(base, out.bases[k]);
    store(base, frame);
    return;
  }
  const size_t i = static_cast<size_t>(joint.dof - firstDof);
  const double sine = sines[i], cosine = cosines[i];
  if (Bases) store(base, out.bases[k]);
  store({cosine * base.x + sine * base.y, cosine * base.y - sine * base.x, base.z, base.origin}, frame);
}

// The base of joint `joint` of the revolute-z pass (detail::ZPass) from its parent's frame,
// already placed: the arithmetic of placeBase() (the same Eigen expressions on the same types, so
// the same bits) without its branches on offset kind.
inline BaseColumns zJointBase(const detail::ZPassJoint& joint, const Frame& parent) {
  const double* r = parent.rotation.data();
  BaseColumns base;
  base.origin = parent.rotation * joint.offset + parent.translation;
  base.x = joint.sign[0].cwiseProduct(Eigen::Map<const Eigen::Vector3d>(r + joint.column[0]));
  base.y = joint.sign[1].cwiseProduct(Eigen::Map<const Eigen::Vector3d>(r + joint.column[1]));
  base.z = joint.sign[2].cwiseProduct(Eigen::Map<const Eigen::Vector3d>(r + joint.column[2]));
  return base;
}

// A root of the revolute-z pass: its base is its offset (placeBase() for a root).
inline BaseColumns zRootBase(const Skeleton& skeleton, const detail::ZPassJoint& joint, int k) {
  const Eigen::Matrix3d& offset = skeleton.compiled(k).offsetRotation;
  return {offset.col(0), offset.col(1), offset.col(2), joint.offset};
}

// Every joint by the revolute-z pass. Each moving joint owns the next DOF, so the angles are the
// DOF vector itself: its sines and cosines are computed in one batch, without gathering angles
// (in chunks of kBatch DOFs; a fixed joint belongs to the chunk it comes in).
template <bool Bases>
void placeZPass(const Skeleton& skeleton, const Eigen::VectorXd& dofs, KinematicState& state) {
  constexpr int kBatch = 32;
  const detail::ZPassJoint* joints = skeleton.zPass().joints.data();
  const ZPassFrames out{state.joints.data(), state.jointBases.data()};
  const int count = skeleton.jointCount();
  double sines[kBatch], cosines[kBatch];
  for (int first = 0; first < count;) {
    const int firstDof = skeleton.compiled(first).firstDof;
    const int endDof = std::min(skeleton.dofCount(), firstDof + kBatch);
    detail::sinCosMany(dofs.data() + firstDof, endDof - firstDof, sines, cosines);
    // The chunk's joints: all the rest when it ends at the last DOF, so that the loop does not test
    // each joint's DOF against the end.
    int end = first;
    if (endDof == skeleton.dofCount())
      end = count;
    else
      while (end < count && joints[end].dof < endDof) ++end;
    for (; first < end; ++first) {
      const detail::ZPassJoint& joint = joints[first];
      const BaseColumns base =
          joint.parent < 0 ? zRootBase(skeleton, joint, first) : zJointBase(joint, out.joints[joint.parent]);
      storeZJoint<Bases>(joint, static_cast<size_t>(first), base, sines, cosines, firstDof, out);
    }
  }
}

// Every joint, by the revolute-z pass when the skeleton has one.
template <bool Bases>
void placeAllJoints(const Skeleton& skeleton, const Eigen::VectorXd& dofs, KinematicState& state) {
  if (!skeleton.zPass().joints.empty())
    placeZPass<Bases>(skeleton, dofs, state);
  else
    placeJoints<Bases>(skeleton, dofs, state, nullptr, skeleton.jointCount());
}

}  // namespace

void forwardKinematicsUnchecked(const Skeleton& skeleton, const Eigen::VectorXd& dofs,
                                KinematicState& state) {
  resize(skeleton, state);
  placeAllJoints<true>(skeleton, dofs, state);
  for (int e = 0; e < skeleton.effectorCount(); ++e) placeEffector(skeleton, e, state);
}

void detail::forwardKinematicsOfJoints(const Skeleton& skeleton, const Eigen::VectorXd& dofs,
                                       KinematicState& state, const std::vector<int>& joints,
                                       const std::vector<int>& effectors) {
  resize(skeleton, state);
  placeJoints<true>(skeleton, dofs, state, joints.data(), static_cast<int>(joints.size()));
  for (int e : effectors) placeEffector(skeleton, e, state);
}

void detail::forwardKinematicsWithoutZBases(const Skeleton& skeleton, const Eigen::VectorXd& dofs,
                                            KinematicState& state, const std::vector<int>* joints,
                                            const std::vector<int>* effectors) {
  resize(skeleton, state);
  if (joints != nullptr)
    placeJoints<false>(skeleton, dofs, state, joints->data(), static_cast<int>(joints->size()));
  else
    placeAllJoints<false>(skeleton, dofs, state);
  if (effectors != nullptr)
    for (int e : *effectors) placeEffector(skeleton, e, state);
  else
    for (int e = 0; e < skeleton.effectorCount(); ++e) placeEffector(skeleton, e, state);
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
  const detail::CompiledEffector& compiled = skeleton.compiledEffector(effector);
  if (compiled.zChain) {  // detail::revoluteZChain(), decided when the skeleton was built
    // Every column is written when the chain owns every DOF: no zeroing first.
    if (compiled.coversDofs) {
      // resize() would check the size for overflow by a division even when it is unchanged.
      if (jacobian.rows() != 6 || jacobian.cols() != skeleton.dofCount())
        jacobian.resize(6, skeleton.dofCount());
    } else {
      jacobian.setZero(6, skeleton.dofCount());
    }
    detail::placeRevoluteZColumns(skeleton, state, effector, jacobian);
    return;
  }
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
