#pragma once
// The one place that knows how each joint kind moves an effector: every Jacobian in the library
// (effectorJacobian, the IK residuals) is assembled from these columns.

#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/math/rotation.h"

namespace articulate::detail {

/// One joint's share of computeDofMotion(): the slots of joint `k` (`motion` already sized).
inline void setJointMotion(const Skeleton& skeleton, int k, const Eigen::VectorXd& dofs,
                           const KinematicState& state, DofMotion& motion) {
  const Skeleton::CompiledJoint& joint = skeleton.compiled(k);
  const Frame& base = state.jointBases[static_cast<size_t>(k)];
  const Eigen::Vector3d& jointOrigin = state.joints[static_cast<size_t>(k)].translation;
  const size_t d = static_cast<size_t>(joint.motionSlot);
  const double* q = dofs.data() + d;
  auto set = [&](size_t index, const Eigen::Vector3d& direction, bool rotates) {
    motion.axis[index] = direction;
    motion.origin[index] = jointOrigin;
    motion.rotational[index] = rotates;
  };
  switch (joint.type) {
    case JointType::Fixed:
      break;
    case JointType::PlanarRevolute:
    case JointType::Revolute:
      set(d,
          joint.axisIsZ ? Eigen::Vector3d(base.rotation.col(2)) : Eigen::Vector3d(base.rotation * joint.axis),
          true);
      break;
    case JointType::Prismatic:
      set(d, base.rotation * joint.axis, false);
      break;
    case JointType::PlanarTranslation:
      set(d, base.rotation.col(0), false);
      set(d + 1, base.rotation.col(1), false);
      break;
    case JointType::Ball: {
      const Eigen::Matrix3d omega = base.rotation * leftJacobian(Eigen::Vector3d(q[0], q[1], q[2]));
      for (size_t c = 0; c < 3; ++c) set(d + c, omega.col(static_cast<Eigen::Index>(c)), true);
      break;
    }
    case JointType::Free: {
      for (size_t c = 0; c < 3; ++c) set(d + c, base.rotation.col(static_cast<Eigen::Index>(c)), false);
      const Eigen::Matrix3d omega = base.rotation * leftJacobian(Eigen::Vector3d(q[3], q[4], q[5]));
      for (size_t c = 0; c < 3; ++c) set(d + 3 + c, omega.col(static_cast<Eigen::Index>(c)), true);
      break;
    }
  }
}

// turnsAboutZ() is in articulate/detail/compiled_joint.h (the Skeleton precomputes with it).

/// True when every moving joint from the root to `joint` turnsAboutZ() and none is a mimic joint
/// (a DH chain, a URDF arm of z axes): their columns can be read straight from the joint frames,
/// without the motion table that ball joints and mimic sums need.
inline bool revoluteZChain(const Skeleton& skeleton, int joint) {
  if (skeleton.pathHasMimic(joint)) return false;
  for (int k : skeleton.movingAncestors(joint))
    if (!turnsAboutZ(skeleton.compiled(k))) return false;
  return true;
}

/// a x b in scalar code: the products and differences of Eigen's cross() (so the same bits), which
/// compilers otherwise pack into two-lane operations with a shuffle for every one they save.
inline Eigen::Vector3d crossProduct(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Eigen::Vector3d(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                         a.x() * b.y() - a.y() * b.x());
}

/// forEachEffectorColumn() for an effector on a revoluteZChain(), read straight from the joint frames
/// in `state` (no motion table): visit(dofIndex, z x (p - o), z) per moving joint, the values
/// setJointMotion() and forEachPointColumn() give for these joints, bit for bit, since the moving
/// frame's z axis is the base's (the turn is about it).
template <typename Visit>
void forEachRevoluteZColumn(const Skeleton& skeleton, const KinematicState& state, int effector,
                            Visit&& visit) {
  // The point and the frame array are read once: the visitors' stores of doubles could otherwise
  // alias them for all the compiler knows, and it would reload them for every column.
  const Eigen::Vector3d point = state.effectors[static_cast<size_t>(effector)].translation;
  const Frame* frames = state.joints.data();
  for (int k : skeleton.movingAncestors(skeleton.effectorJoint(effector))) {
    const Frame& frame = frames[k];
    const Eigen::Vector3d axis = frame.rotation.col(2);
    visit(skeleton.compiled(k).firstDof, crossProduct(axis, point - frame.translation), axis);
  }
}

/// The Jacobian columns of effector `effector` on a revoluteZChain() into `jacobian` (6 x DOFs,
/// other columns untouched), by forEachRevoluteZColumn().
inline void placeRevoluteZColumns(const Skeleton& skeleton, const KinematicState& state, int effector,
                                  Eigen::MatrixXd& jacobian) {
  double* data = jacobian.data();
  forEachRevoluteZColumn(skeleton, state, effector,
                         [data](int dof, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
                           double* column = data + 6 * dof;
                           Eigen::Map<Eigen::Vector3d> linearPart(column), angularPart(column + 3);
                           linearPart = linear;
                           angularPart = angular;
                         });
}

inline void sizeDofMotion(const Skeleton& skeleton, DofMotion& motion) {
  const size_t n = static_cast<size_t>(skeleton.motionSlotCount());
  if (motion.axis.size() != n) {
    motion.axis.resize(n);
    motion.origin.resize(n);
    motion.rotational.resize(n);
  }
}

/// Fills `motion` (see DofMotion in kinematics.h) for one pose: the world-frame motion of every DOF
/// (and every mimic joint, in the slots after the DOFs). A
/// rotational DOF turns the subtree about `axis` (angular velocity per unit rate) through `origin`; a
/// translational DOF moves it along `axis`. Computed once per pose and shared by all effectors, so ball
/// joints evaluate their exponential-map Jacobian once, not once per target.
inline void computeDofMotion(const Skeleton& skeleton, const Eigen::VectorXd& dofs,
                             const KinematicState& state, DofMotion& motion) {
  sizeDofMotion(skeleton, motion);
  for (int k = 0; k < skeleton.jointCount(); ++k) setJointMotion(skeleton, k, dofs, state, motion);
}

/// computeDofMotion() for the joints in `joints` only (the slots of the others keep stale values),
/// after forwardKinematicsOfJoints() with the same list.
inline void computeDofMotionOfJoints(const Skeleton& skeleton, const Eigen::VectorXd& dofs,
                                     const KinematicState& state, const std::vector<int>& joints,
                                     DofMotion& motion) {
  sizeDofMotion(skeleton, motion);
  for (int k : joints) setJointMotion(skeleton, k, dofs, state, motion);
}

/// forwardKinematicsUnchecked() restricted to `joints` (ascending, closed under parents) and the
/// effectors in `effectors` (each on one of those joints): the frames a problem reads when its
/// targets lie on a few branches of a larger tree (a URDF arm's fingers, sensors, other links).
/// The other frames in `state` keep stale values.
void forwardKinematicsOfJoints(const Skeleton& skeleton, const Eigen::VectorXd& dofs, KinematicState& state,
                               const std::vector<int>& joints, const std::vector<int>& effectors);

/// forwardKinematicsUnchecked() (or, with `joints` and `effectors`, forwardKinematicsOfJoints()),
/// except that the base frames of joints that turnsAboutZ() keep stale values: for readers that need
/// only the joint and effector frames, such as forEachRevoluteZColumn() (12 stores per joint fewer).
void forwardKinematicsWithoutZBases(const Skeleton& skeleton, const Eigen::VectorXd& dofs,
                                    KinematicState& state, const std::vector<int>* joints,
                                    const std::vector<int>* effectors);

// forEachEffectorColumn() for a path with mimic joints: sums each DOF's terms (its own motion and
// multiplier x each follower's) before one visit per DOF, since visitors assign columns.
template <typename Visit>
void forEachMimicPathColumn(const Skeleton& skeleton, const DofMotion& motion, const Eigen::Vector3d& point,
                            int joint, Visit&& visit) {
  const std::vector<Skeleton::ColumnTerm>& terms = skeleton.columnTerms(joint);
  for (size_t t = 0; t < terms.size();) {
    const int dof = terms[t].dof;
    Eigen::Vector3d linear = Eigen::Vector3d::Zero(), angular = Eigen::Vector3d::Zero();
    for (; t < terms.size() && terms[t].dof == dof; ++t) {
      const size_t slot = static_cast<size_t>(terms[t].slot);
      const double c = terms[t].coefficient;
      if (motion.rotational[slot]) {
        linear += c * motion.axis[slot].cross(point - motion.origin[slot]);
        angular += c * motion.axis[slot];
      } else {
        linear += c * motion.axis[slot];
      }
    }
    visit(dof, linear, angular);
  }
}

/// Calls visit(dofIndex, linear, angular) once for every DOF that moves the world point `point`
/// rigidly attached to joint `joint`'s moving frame (its own motion and its ancestors', mimic
/// followers summed into their leaders): effector points, the bodies' centres of mass, the end
/// points of constrained links.
template <typename Visit>
void forEachPointColumn(const Skeleton& skeleton, const DofMotion& motion, const Eigen::Vector3d& point,
                        int joint, Visit&& visit) {
  if (skeleton.pathHasMimic(joint)) {
    forEachMimicPathColumn(skeleton, motion, point, joint, visit);
    return;
  }
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (int k : skeleton.movingAncestors(joint)) {
    const int first = skeleton.compiled(k).firstDof;
    for (int d = first; d < first + skeleton.ownDofCount(k); ++d) {
      const size_t i = static_cast<size_t>(d);
      if (motion.rotational[i])
        visit(d, motion.axis[i].cross(point - motion.origin[i]), motion.axis[i]);
      else
        visit(d, motion.axis[i], zero);
    }
  }
}

/// Calls visit(dofIndex, linear, angular) once for every DOF that moves effector `effector`
/// (summing the DOF's own motion and that of every mimic joint following it), where
/// `linear` is d(effector point)/d(dof) and `angular` the world angular velocity per unit rate
/// (zero for translations). `motion` must be computed at the pose `state` holds.
template <typename Visit>
void forEachEffectorColumn(const Skeleton& skeleton, const DofMotion& motion, const KinematicState& state,
                           int effector, Visit&& visit) {
  forEachPointColumn(skeleton, motion, state.effectors[static_cast<size_t>(effector)].translation,
                     skeleton.effectorJoint(effector), visit);
}

}  // namespace articulate::detail
