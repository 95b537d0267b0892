#pragma once
// The one place that knows how each joint kind moves an effector: every Jacobian in the library
// (effectorJacobian, the IK residuals) is assembled from these columns.

#include "articulate/kinematics.h"
#include "articulate/rotation.h"

namespace articulate::detail {

/// Calls visit(dofIndex, linear, angular) for every DOF that moves effector `effector`, where
/// `linear` is d(effector point)/d(dof) and `angular` the world angular velocity per unit rate
/// (zero for translations). `state` must hold forward kinematics at `dofs`.
template <typename Visit>
void forEachEffectorColumn(const Skeleton& skeleton, const Eigen::VectorXd& dofs, const KinematicState& state,
                           int effector, Visit&& visit) {
  const Eigen::Vector3d point = state.effectors[static_cast<size_t>(effector)].translation;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (int k : skeleton.movingAncestors(skeleton.effectorJoint(effector))) {
    const Skeleton::CompiledJoint& joint = skeleton.compiled(k);
    const Frame& base = state.jointBases[static_cast<size_t>(k)];
    const Frame& moved = state.joints[static_cast<size_t>(k)];
    const int d = joint.firstDof;
    const double* q = dofs.data() + d;
    const Eigen::Vector3d lever = point - moved.translation;
    switch (joint.type) {
      case JointType::Fixed:
        break;
      case JointType::PlanarRevolute:
      case JointType::Revolute: {
        const Eigen::Vector3d omega = joint.axisIsZ ? Eigen::Vector3d(base.rotation.col(2))
                                                    : Eigen::Vector3d(base.rotation * joint.axis);
        visit(d, omega.cross(lever), omega);
        break;
      }
      case JointType::Prismatic:
        visit(d, base.rotation * joint.axis, zero);
        break;
      case JointType::PlanarTranslation:
        visit(d, base.rotation.col(0), zero);
        visit(d + 1, base.rotation.col(1), zero);
        break;
      case JointType::Ball: {
        const Eigen::Matrix3d omega = base.rotation * leftJacobian(Eigen::Vector3d(q[0], q[1], q[2]));
        for (int c = 0; c < 3; ++c) visit(d + c, omega.col(c).cross(lever), omega.col(c));
        break;
      }
      case JointType::Free: {
        for (int c = 0; c < 3; ++c) visit(d + c, base.rotation.col(c), zero);
        const Eigen::Matrix3d omega = base.rotation * leftJacobian(Eigen::Vector3d(q[3], q[4], q[5]));
        for (int c = 0; c < 3; ++c) visit(d + 3 + c, omega.col(c).cross(lever), omega.col(c));
        break;
      }
    }
  }
}

}  // namespace articulate::detail
