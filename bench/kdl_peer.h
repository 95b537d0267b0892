// KDL peer for Articulate benchmarks.
//
// This header deliberately exposes no KDL types (only Eigen and std), so a
// benchmark translation unit can include it without KDL headers on its
// include path. All KDL objects live behind the pimpl in kdl_peer.cpp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

namespace articulate_bench {

/// The Franka-Panda-like 7-DOF arm in KDL, built from modified DH parameters
/// (Craig convention, T_i = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(q_i) TransZ(d_i)),
/// followed by a fixed flange TransZ(0.107).
///
/// Not thread-safe: each instance owns preallocated KDL solver state.
class KdlPandaPeer {
 public:
  /// Builds the chain, the FK solver (ChainFkSolverPos_recursive), the
  /// Jacobian solver (ChainJntToJacSolver) and the LMA IK solver
  /// (ChainIkSolverPos_LMA, weights L = (1,1,1,1,1,1), maxiter 500,
  /// eps_joints 1e-15).
  KdlPandaPeer();
  ~KdlPandaPeer();

  KdlPandaPeer(const KdlPandaPeer&) = delete;
  KdlPandaPeer& operator=(const KdlPandaPeer&) = delete;

  /// Number of joints (7).
  int dofCount() const;

  /// Flange pose for joint values q (size 7).
  Eigen::Isometry3d forward(const Eigen::VectorXd& q);

  /// 6x7 geometric Jacobian (linear rows first, then angular), reference
  /// point at the flange, base-frame coordinates.
  void jacobian(const Eigen::VectorXd& q, Eigen::Matrix<double, 6, 7>& jac);

  /// LMA IK for a full pose, starting at q0; writes KDL's result to q (also
  /// when it fails). Returns true when KDL reports success (E_NOERROR) AND the
  /// achieved position error <= positionTolerance (meters) AND the rotation
  /// error <= angleTolerance (radians), both re-measured with forward().
  ///
  /// KDL's LMA stops when the Euclidean norm of the weighted 6-D error twist
  /// (meters and radians mixed, weights all 1) drops below its eps; the peer
  /// uses eps = min(positionTolerance, angleTolerance), rebuilding the solver
  /// only when that value changes between calls.
  ///
  /// Joint limits are not respected (KDL LMA has none); check the result with
  /// withinLimits().
  bool solvePose(const Eigen::Isometry3d& target, const Eigen::VectorXd& q0, Eigen::VectorXd& q,
                 double positionTolerance, double angleTolerance);

  /// True when q has size 7 and every joint lies within the Panda limits
  /// (inclusive).
  static bool withinLimits(const Eigen::VectorXd& q);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl;
};

}  // namespace articulate_bench
