#include "problems/ik_problem.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "articulate/math/rotation.h"
#include "kinematics/jacobian_columns.h"
#include "problems/com_rows.h"

namespace articulate::detail {

namespace {
double planarAngle(const Eigen::Matrix3d& rotation) { return std::atan2(rotation(1, 0), rotation(0, 0)); }

}  // namespace

IkProblem::IkProblem(const Skeleton& skeleton) : skeleton_(skeleton), dimension_(skeleton.dimension()) {
  // Full capacity once, so configure() never allocates.
  pathJoints_.reserve(static_cast<size_t>(skeleton.jointCount()));
  pathEffectors_.reserve(static_cast<size_t>(skeleton.effectorCount()));
  onPath_.resize(static_cast<size_t>(skeleton.jointCount()));
  framesAt_.resize(skeleton.dofCount());
  zChainEffector_.resize(static_cast<size_t>(skeleton.effectorCount()));
  for (int e = 0; e < skeleton.effectorCount(); ++e)
    zChainEffector_[static_cast<size_t>(e)] = revoluteZChain(skeleton, skeleton.effectorJoint(e));
}

void IkProblem::configurePath(const std::vector<IkTarget>& targets) {
  std::fill(onPath_.begin(), onPath_.end(), 0);
  pathEffectors_.clear();
  for (const IkTarget& target : targets) {
    if (target.centerOfMass) {  // every body's mass counts: the whole tree
      partialPath_ = false;
      directColumns_ = false;
      return;
    }
    if (std::find(pathEffectors_.begin(), pathEffectors_.end(), target.effector) == pathEffectors_.end())
      pathEffectors_.push_back(target.effector);
    for (int k = skeleton_.effectorJoint(target.effector); k >= 0 && !onPath_[static_cast<size_t>(k)];
         k = skeleton_.parentIndex(k))
      onPath_[static_cast<size_t>(k)] = 1;
  }
  directColumns_ = !forceMotionTable_;
  for (int effector : pathEffectors_)
    directColumns_ = directColumns_ && zChainEffector_[static_cast<size_t>(effector)];
  pathJoints_.clear();
  for (int k = 0; k < skeleton_.jointCount(); ++k)
    if (onPath_[static_cast<size_t>(k)]) pathJoints_.push_back(k);
  partialPath_ = static_cast<int>(pathJoints_.size()) < skeleton_.jointCount() ||
                 static_cast<int>(pathEffectors_.size()) < skeleton_.effectorCount();
}

void IkProblem::configure(const std::vector<IkTarget>& targets, const IkOptions& options) {
  targets_ = &targets;
  options_ = &options;
  framesValid_ = false;  // the new targets' frames may lie off the old path
  configurePath(targets);
  if (layout_.size() != targets.size()) layout_.resize(targets.size());
  int row = 0;
  constraints_ = 0;
  for (size_t i = 0; i < targets.size(); ++i) {
    const IkTarget& target = targets[i];
    TargetRows& rows = layout_[i];
    rows.position = rows.orientation = rows.lookAt = -1;
    if (target.centerOfMass) {
      row = configureComTarget(target, rows, row);
      continue;
    }
    rows.positionSize = dimension_;
    if (target.constrainPosition) {
      constraints_ += dimension_;
      if (target.weight > 0.0) {
        rows.position = row;
        rows.positionScale = std::sqrt(target.weight);
        row += dimension_;
      }
    }
    if (target.constrainOrientation) {
      const int size = dimension_ == 2 ? 1 : 3;
      constraints_ += size;
      if (target.orientationWeight > 0.0) {
        rows.orientation = row;
        rows.orientationScale = std::sqrt(target.orientationWeight);
        const Eigen::Matrix3d rotation = target.orientation.normalized().toRotationMatrix();
        rows.targetRotationTransposed = rotation.transpose();
        rows.targetAngle = planarAngle(rotation);
        row += size;
      }
    }
    configureLookAt(target, rows, row);
  }
  const int n = skeleton_.dofCount();
  limitRow_ = -1;
  if (options.naturalness.limitWeight > 0.0) {
    limitRow_ = row;
    row += n;
  }
  regularization_ = options.regularization;
  priorActive_ = options.naturalness.prior != nullptr && options.naturalness.priorWeight > 0.0;
  if (priorActive_) updatePriorInformation(*options.naturalness.prior, options.naturalness.priorWeight);
  targetsOnly_ = limitRow_ < 0 && !hasQuadraticTerm();
  projects_ = options.hardLimits && skeleton_.hasSwingTwistLimits();
  // Only zero-weight targets and the quadratic terms: one zero residual keeps the problem well formed.
  if (row == 0 && hasQuadraticTerm()) row = 1;
  rows_ = row;
}

// Lays out a centre-of-mass target's ground-projection rows from `row`; returns the next free row.
int IkProblem::configureComTarget(const IkTarget& target, TargetRows& rows, int row) {
  rows.positionSize = comRowCount(dimension_);
  constraints_ += rows.positionSize;
  if (comJacobian_.cols() != skeleton_.dofCount()) comJacobian_.resize(3, skeleton_.dofCount());
  if (!(target.weight > 0.0)) return row;
  rows.position = row;
  rows.positionScale = std::sqrt(target.weight);
  rows.groundBasis = comGroundBasis(target.up, dimension_);
  return row + rows.positionSize;
}

void IkProblem::configureLookAt(const IkTarget& target, TargetRows& rows, int& row) {
  rows.lookAt = -1;
  if (!target.constrainLookAt) return;
  const int size = dimension_ == 2 ? 1 : 2;
  constraints_ += size;
  if (!(target.lookAtWeight > 0.0)) return;
  rows.lookAt = row;
  rows.lookAtScale = std::sqrt(target.lookAtWeight);
  Eigen::Vector3d axis = target.lookAtAxis;
  if (dimension_ == 2) axis.z() = 0.0;
  rows.lookAtAxis = axis.normalized();
  rows.lookAtBasis = lookAtBasis(rows.lookAtAxis);
  row += size;
}

void IkProblem::updatePriorInformation(const PosePrior& prior, double weight) {
  if (weight == cachedPriorWeight_ && cachedWhitening_.rows() == prior.whitening.rows() &&
      cachedWhitening_ == prior.whitening)
    return;
  cachedWhitening_ = prior.whitening;
  cachedPriorWeight_ = weight;
  priorInformation_.noalias() = weight * (prior.whitening.transpose() * prior.whitening);
  factorPriorInformation();
}

namespace {
// Eigenvalues within this of the largest, relative to it, count as the largest (a fitted prior's
// variance floor: every direction no example explores).
constexpr double kRepeatedEigenvalue = 1e-11;
// The factored form is used only when it reproduces the dense matrix to this, relative to its
// largest entry, and has at most half as many directions as DOFs.
constexpr double kFactorAccuracy = 1e-12;
}  // namespace

/// The prior's information as c I + V diag(t) V^T, t < 0 (QuadraticHessian::lowRankBasis): a prior
/// fitted from k examples has Sigma = floor I + (rank < k), so every eigenvalue of Sigma^-1 but
/// k - 1 equals the largest. Found once per prior (configure() caches it), by eigendecomposition;
/// kept only when it reproduces the dense matrix.
void IkProblem::factorPriorInformation() {
  priorLowRank_ = false;
  const Eigen::Index n = priorInformation_.rows();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(priorInformation_);
  if (eigen.info() != Eigen::Success || n == 0) return;
  const Eigen::VectorXd& values = eigen.eigenvalues();  // ascending
  const double largest = values[n - 1];
  if (!(largest > 0.0)) return;
  Eigen::Index rank = 0;
  while (rank < n && values[rank] < largest * (1.0 - kRepeatedEigenvalue)) ++rank;
  if (rank == 0 || 2 * rank > n) return;
  priorShift_ = largest;
  priorBasis_ = eigen.eigenvectors().leftCols(rank);
  priorScale_ = values.head(rank).array() - largest;
  Eigen::MatrixXd rebuilt = priorBasis_ * priorScale_.asDiagonal() * priorBasis_.transpose();
  rebuilt.diagonal().array() += priorShift_;
  priorLowRank_ = (rebuilt - priorInformation_).cwiseAbs().maxCoeff() <=
                  kFactorAccuracy * priorInformation_.cwiseAbs().maxCoeff();
}

LeastSquaresProblem::QuadraticHessian IkProblem::quadraticHessian() const {
  QuadraticHessian hessian;
  hessian.identityWeight = regularization_;
  hessian.dense = priorActive_ ? &priorInformation_ : nullptr;
  if (priorActive_ && priorLowRank_) {
    hessian.lowRankBasis = &priorBasis_;
    hessian.lowRankScale = &priorScale_;
    hessian.lowRankShift = priorShift_;
  }
  return hessian;
}

double IkProblem::quadraticCost(const Eigen::VectorXd& x, Eigen::VectorXd* halfGradient) const {
  const IkOptions& options = *options_;
  double cost = 0.0;
  if (halfGradient != nullptr) halfGradient->setZero();
  if (regularization_ > 0.0) {
    const Eigen::VectorXd& reference =
        options.reference.size() == x.size() ? options.reference : skeleton_.restPose();
    priorOffset_ = x - reference;
    cost += regularization_ * priorOffset_.squaredNorm();
    if (halfGradient != nullptr) *halfGradient = regularization_ * priorOffset_;
  }
  if (priorActive_) {
    const PosePrior& prior = *options.naturalness.prior;
    priorOffset_ = x - prior.mean;
    whitened_.noalias() = prior.whitening * priorOffset_;
    cost += cachedPriorWeight_ * whitened_.squaredNorm();
    if (halfGradient != nullptr) halfGradient->noalias() += priorInformation_ * priorOffset_;
  }
  return cost;
}

// The frames (and, for a Jacobian, the DOF motions) that the targets read: their paths only, when
// configurePath() found that to be less than the whole tree.
void IkProblem::placeFrames(const Eigen::VectorXd& x, bool motion) {
  framesAt_ = x;
  framesValid_ = true;
  if (directColumns_) {  // every reader of state_ then needs joint and effector frames only
    forwardKinematicsWithoutZBases(skeleton_, x, state_, partialPath_ ? &pathJoints_ : nullptr,
                                   partialPath_ ? &pathEffectors_ : nullptr);
    return;
  }
  if (partialPath_)
    forwardKinematicsOfJoints(skeleton_, x, state_, pathJoints_, pathEffectors_);
  else
    forwardKinematicsUnchecked(skeleton_, x, state_);
  if (!motion || directColumns_) return;
  if (partialPath_)
    computeDofMotionOfJoints(skeleton_, x, state_, pathJoints_, state_.motion);
  else
    computeDofMotion(skeleton_, x, state_, state_.motion);
}

bool IkProblem::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) {
  placeFrames(x, jacobian != nullptr);
  r.setZero();
  if (jacobian != nullptr) jacobian->setZero();
  const std::vector<IkTarget>& targets = *targets_;
  for (size_t i = 0; i < targets.size(); ++i) {
    const TargetRows& rows = layout_[i];
    if (rows.position < 0 && rows.orientation < 0 && rows.lookAt < 0) continue;
    const IkTarget& target = targets[i];
    if (target.centerOfMass) {
      evaluateComRows(skeleton_, state_, target, rows.groundBasis, rows.positionScale, rows.position, r,
                      jacobian, comJacobian_);
      continue;
    }
    const Frame& frame = state_.effectors[static_cast<size_t>(target.effector)];
    if (rows.position >= 0)
      r.segment(rows.position, dimension_) =
          rows.positionScale * (frame.translation - target.position).head(dimension_);
    Eigen::Matrix3d orientationMap = Eigen::Matrix3d::Identity();
    if (rows.orientation >= 0) {
      if (dimension_ == 2) {
        r[rows.orientation] =
            rows.orientationScale * wrapAngle(planarAngle(frame.rotation) - rows.targetAngle);
      } else {
        // e = log(R R_target^T) is the world-frame rotation still to undo; de/dt = J_l^-1(e) omega.
        const Eigen::Vector3d error = logMap(frame.rotation * rows.targetRotationTransposed,
                                             jacobian != nullptr ? &orientationMap : nullptr);
        r.segment<3>(rows.orientation) = rows.orientationScale * error;
        orientationMap *= rows.orientationScale;
      }
    }
    const int lookAtSize = dimension_ == 2 ? 1 : 2;
    if (rows.lookAt >= 0) {
      evaluateLookAt(frame, rows.lookAtAxis, rows.lookAtBasis, target.lookAtPoint, dimension_,
                     jacobian != nullptr, lookAt_);
      r.segment(rows.lookAt, lookAtSize) = rows.lookAtScale * lookAt_.residual.head(lookAtSize);
    }
    if (jacobian != nullptr) placeColumns(rows, target.effector, orientationMap, *jacobian);
  }
  if (limitRow_ >= 0) evaluateSoftLimits(x, r, jacobian);
  return true;
}

// Target `rows`' Jacobian columns (the residuals' rows of evaluate() already formed): an arm's by
// placeArmColumns(), any other through a visitor over the effector's columns.
void IkProblem::placeColumns(const TargetRows& rows, int effector, const Eigen::Matrix3d& orientationMap,
                             Eigen::MatrixXd& J) const {
  if (placeArmColumns(rows, effector, orientationMap, J)) return;
  const int lookAtSize = dimension_ == 2 ? 1 : 2;
  auto place = [&](int column, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
    if (rows.position >= 0)
      J.block(rows.position, column, dimension_, 1) = rows.positionScale * linear.head(dimension_);
    if (rows.orientation >= 0) {
      if (dimension_ == 2)
        J(rows.orientation, column) = rows.orientationScale * angular.z();
      else
        J.block<3, 1>(rows.orientation, column) = orientationMap * angular;
    }
    if (rows.lookAt >= 0)
      J.block(rows.lookAt, column, lookAtSize, 1) =
          rows.lookAtScale * (lookAt_.angular * angular + lookAt_.linear * linear).head(lookAtSize);
  };
  if (directColumns_)
    forEachRevoluteZColumn(skeleton_, state_, effector, place);
  else
    forEachEffectorColumn(skeleton_, state_.motion, state_, effector, place);
}

// The Jacobian rows of a 3D position or full-pose target on a revolute-z chain (an arm's), with
// the column writes of evaluate()'s general visitor at fixed sizes: small enough to inline into
// the loop over joints, with the same products and so the same bits. False for any other target.
bool IkProblem::placeArmColumns(const TargetRows& rows, int effector, const Eigen::Matrix3d& orientationMap,
                                Eigen::MatrixXd& J) const {
  if (!directColumns_ || dimension_ != 3 || rows.position < 0 || rows.lookAt >= 0) return false;
  const Eigen::Index position = rows.position, orientation = rows.orientation, stride = J.rows();
  const double scale = rows.positionScale;
  double* data = J.data();
  if (orientation < 0) {
    forEachRevoluteZColumn(skeleton_, state_, effector,
                           [&](int column, const Eigen::Vector3d& linear, const Eigen::Vector3d&) {
                             Eigen::Map<Eigen::Vector3d>(data + column * stride + position) = scale * linear;
                           });
  } else {
    forEachRevoluteZColumn(skeleton_, state_, effector,
                           [&](int column, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
                             double* entries = data + column * stride;
                             Eigen::Map<Eigen::Vector3d>(entries + position) = scale * linear;
                             Eigen::Map<Eigen::Vector3d>(entries + orientation) = orientationMap * angular;
                           });
  }
  return true;
}

// The soft joint-limit rows: each DOF closer than limitMargin to a limit pays its intrusion.
void IkProblem::evaluateSoftLimits(const Eigen::VectorXd& x, Eigen::VectorXd& r,
                                   Eigen::MatrixXd* jacobian) const {
  const IkOptions& options = *options_;
  const double scale = std::sqrt(options.naturalness.limitWeight);
  const double margin = options.naturalness.limitMargin;
  const Eigen::VectorXd& lower = skeleton_.lowerLimits();
  const Eigen::VectorXd& upper = skeleton_.upperLimits();
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double below = std::max(0.0, lower[i] + margin - x[i]);  // 0 for infinite limits
    const double above = std::max(0.0, x[i] - (upper[i] - margin));
    r[limitRow_ + i] = scale * (above - below);
    if (jacobian != nullptr)
      (*jacobian)(limitRow_ + i, i) = scale * ((above > 0.0 ? 1.0 : 0.0) + (below > 0.0 ? 1.0 : 0.0));
  }
}

bool IkProblem::residualsAcceptable(const Eigen::VectorXd& r) const {
  if (!targetsOnly_) return false;
  const double tolerance = options_->tolerance;
  for (const TargetRows& rows : layout_) {
    if (rows.position >= 0 &&
        r.segment(rows.position, rows.positionSize).norm() > tolerance * rows.positionScale)
      return false;
    if (rows.orientation >= 0) {
      const int size = dimension_ == 2 ? 1 : 3;
      if (r.segment(rows.orientation, size).norm() > tolerance * rows.orientationScale) return false;
    }
    if (rows.lookAt >= 0 &&
        r.segment(rows.lookAt, dimension_ == 2 ? 1 : 2).norm() > tolerance * rows.lookAtScale)
      return false;
  }
  return true;
}

void IkProblem::report(const Eigen::VectorXd& dofs, std::vector<TargetReport>& reports) {
  // The solve's last evaluation is usually at its result: its frames are the ones to report.
  if (!framesValid_ || framesAt_ != dofs) {
    forwardKinematicsUnchecked(skeleton_, dofs, state_);
    framesAt_ = dofs;
    framesValid_ = true;
  }
  const std::vector<IkTarget>& targets = *targets_;
  if (reports.size() != targets.size()) reports.resize(targets.size());
  for (size_t i = 0; i < targets.size(); ++i) {
    const IkTarget& target = targets[i];
    TargetReport& out = reports[i];
    if (target.centerOfMass) {
      out.positionError = comGroundError(skeleton_, state_, target);
      out.orientationError = 0.0;
      out.reached = out.positionError <= options_->tolerance;
      continue;
    }
    const Frame& frame = state_.effectors[static_cast<size_t>(target.effector)];
    out.positionError =
        // stableNorm: a far (but finite) target gives a finite distance, not an overflow.
        target.constrainPosition ? (frame.translation - target.position).head(dimension_).stableNorm() : 0.0;
    out.orientationError = 0.0;
    if (target.constrainOrientation) {
      const Eigen::Matrix3d rotation = target.orientation.normalized().toRotationMatrix();
      out.orientationError = dimension_ == 2
                                 ? std::abs(wrapAngle(planarAngle(frame.rotation) - planarAngle(rotation)))
                                 : logMap(frame.rotation * rotation.transpose()).norm();
    }
    out.lookAtError = 0.0;
    if (target.constrainLookAt) {
      Eigen::Vector3d axis = target.lookAtAxis;
      if (dimension_ == 2) axis.z() = 0.0;
      out.lookAtError = lookAtAngle(frame, axis.normalized(), target.lookAtPoint, dimension_);
    }
    out.reached = out.positionError <= options_->tolerance && out.orientationError <= options_->tolerance &&
                  out.lookAtError <= options_->tolerance;
  }
}

}  // namespace articulate::detail
