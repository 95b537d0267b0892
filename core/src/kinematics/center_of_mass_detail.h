#pragma once
// Internal: the centre-of-mass Jacobian from DOF motion already computed for the pose (the IK
// problem computes it once per evaluation for all its rows).

#include <Eigen/Core>
#include <vector>

#include "articulate/kinematics/kinematics.h"

namespace articulate::detail {

/// Writes d(centre of mass)/d(dofs) into `out` (3 x dofCount) from `motion`, which must have been
/// computed by computeDofMotion() at the pose `state` holds. The total mass must be positive.
void centerOfMassJacobianFromMotion(const Skeleton& skeleton, const DofMotion& motion,
                                    const KinematicState& state, Eigen::Ref<Eigen::MatrixXd> out);

/// The same Jacobian in O(joints + DOFs) instead of O(bodies x depth): a DOF moves every body of
/// its joint's subtree alike, so its column is the subtree's mass moment about the DOF's axis,
/// axis x (S - m o) / M for a rotation about o and m axis / M for a translation, with S = sum of
/// m_k c_k and m = sum of m_k over the subtree, summed from the leaves up into `moments` and
/// `masses` (workspaces, sized here). With a mimic joint (a follower's motion belongs to its
/// leader's column) it falls back to centerOfMassJacobianFromMotion().
void centerOfMassJacobianBySubtrees(const Skeleton& skeleton, const DofMotion& motion,
                                    const KinematicState& state, Eigen::Ref<Eigen::MatrixXd> out,
                                    std::vector<Eigen::Vector3d>& moments, std::vector<double>& masses);

}  // namespace articulate::detail
