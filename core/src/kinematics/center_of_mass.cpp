#include "articulate/kinematics/center_of_mass.h"

#include <string>

#include "articulate/error.h"
#include "kinematics/center_of_mass_detail.h"
#include "kinematics/jacobian_columns.h"

namespace articulate {

namespace {

void requireMass(const Skeleton& skeleton) {
  if (!(skeleton.totalMass() > 0.0))
    throw Error("skeleton.totalMass",
                "is 0: no joint has a mass, so the skeleton has no centre of mass (set JointSpec::mass, "
                "`mass` in the JSON format or <inertial> in URDF)");
}

void requireState(const Skeleton& skeleton, const KinematicState& state) {
  if (state.joints.size() != static_cast<size_t>(skeleton.jointCount()) ||
      state.jointBases.size() != static_cast<size_t>(skeleton.jointCount()))
    throw Error("state", "does not belong to this skeleton (run forwardKinematics first)");
}

// World position of joint k's body centre of mass.
inline Eigen::Vector3d bodyCenter(const Skeleton& skeleton, const KinematicState& state, int k) {
  const Frame& frame = state.joints[static_cast<size_t>(k)];
  return frame.apply(skeleton.joint(k).centerOfMass);
}

}  // namespace

Eigen::Vector3d centerOfMassUnchecked(const Skeleton& skeleton, const KinematicState& state) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k : skeleton.massiveJoints()) sum += skeleton.joint(k).mass * bodyCenter(skeleton, state, k);
  return sum / skeleton.totalMass();
}

Eigen::Vector3d centerOfMass(const Skeleton& skeleton, const KinematicState& state) {
  requireMass(skeleton);
  requireState(skeleton, state);
  return centerOfMassUnchecked(skeleton, state);
}

namespace detail {

void centerOfMassJacobianFromMotion(const Skeleton& skeleton, const DofMotion& motion,
                                    const KinematicState& state, Eigen::Ref<Eigen::MatrixXd> out) {
  out.setZero();
  const double inverseTotal = 1.0 / skeleton.totalMass();
  for (int k : skeleton.massiveJoints()) {
    const double weight = skeleton.joint(k).mass * inverseTotal;
    forEachPointColumn(skeleton, motion, bodyCenter(skeleton, state, k), k,
                       [&](int column, const Eigen::Vector3d& linear, const Eigen::Vector3d&) {
                         out.col(column) += weight * linear;
                       });
  }
}

void centerOfMassJacobianBySubtrees(const Skeleton& skeleton, const DofMotion& motion,
                                    const KinematicState& state, Eigen::Ref<Eigen::MatrixXd> out,
                                    std::vector<Eigen::Vector3d>& moments, std::vector<double>& masses) {
  const int joints = skeleton.jointCount();
  for (int k = 0; k < joints; ++k)
    if (skeleton.isMimic(k)) return centerOfMassJacobianFromMotion(skeleton, motion, state, out);
  moments.assign(static_cast<size_t>(joints), Eigen::Vector3d::Zero());
  masses.assign(static_cast<size_t>(joints), 0.0);
  for (int k : skeleton.massiveJoints()) {
    const double mass = skeleton.joint(k).mass;
    moments[static_cast<size_t>(k)] = mass * bodyCenter(skeleton, state, k);
    masses[static_cast<size_t>(k)] = mass;
  }
  for (int k = joints - 1; k > 0; --k) {  // topological order: every parent precedes its children
    const int parent = skeleton.parentIndex(k);
    if (parent < 0) continue;
    moments[static_cast<size_t>(parent)] += moments[static_cast<size_t>(k)];
    masses[static_cast<size_t>(parent)] += masses[static_cast<size_t>(k)];
  }
  const double inverseTotal = 1.0 / skeleton.totalMass();
  out.setZero();
  for (int k = 0; k < joints; ++k) {
    const Eigen::Vector3d& moment = moments[static_cast<size_t>(k)];
    const double mass = masses[static_cast<size_t>(k)];
    const int first = skeleton.compiled(k).firstDof;
    for (int d = first; d < first + skeleton.ownDofCount(k); ++d) {
      const size_t i = static_cast<size_t>(d);
      out.col(d) = motion.rotational[i]
                       ? Eigen::Vector3d(motion.axis[i].cross(moment - mass * motion.origin[i]))
                       : Eigen::Vector3d(mass * motion.axis[i]);
      out.col(d) *= inverseTotal;
    }
  }
}

}  // namespace detail

void centerOfMassJacobianUnchecked(const Skeleton& skeleton, const Eigen::VectorXd& dofs,
                                   const KinematicState& state, Eigen::Ref<Eigen::MatrixXd> out) {
  detail::computeDofMotion(skeleton, dofs, state, state.motion);
  detail::centerOfMassJacobianFromMotion(skeleton, state.motion, state, out);
}

void centerOfMassJacobian(const Skeleton& skeleton, const Eigen::VectorXd& dofs, const KinematicState& state,
                          Eigen::Ref<Eigen::MatrixXd> out) {
  skeleton.checkDofs(dofs);
  requireState(skeleton, state);
  if (out.rows() != 3 || out.cols() != skeleton.dofCount())
    throw Error("out", "must be 3 x " + std::to_string(skeleton.dofCount()) + ", not " +
                           std::to_string(out.rows()) + " x " + std::to_string(out.cols()));
  requireMass(skeleton);
  centerOfMassJacobianUnchecked(skeleton, dofs, state, out);
}

}  // namespace articulate
