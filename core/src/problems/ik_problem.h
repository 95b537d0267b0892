#pragma once
// The IK objective as a LeastSquaresProblem: weighted target errors and the optional soft-limit
// rows as residuals; the minimal-change and prior terms as the problem's quadratic term.

#include <vector>

#include "articulate/problems/ik.h"
#include "kinematics/jacobian_columns.h"
#include "problems/constraint_set.h"
#include "problems/look_at_rows.h"

namespace articulate::detail {

class IkProblem : public LeastSquaresProblem {
 public:
  explicit IkProblem(const Skeleton& skeleton);

  /// Lays out the residual rows for these targets and options (validated beforehand). Allocates
  /// only when the layout grows.
  void configure(const std::vector<IkTarget>& targets, const IkOptions& options);

  int residualCount() const override { return rows_; }
  int parameterCount() const override { return skeleton_.dofCount(); }
  bool hasAnalyticJacobian() const override { return true; }
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& residuals, Eigen::MatrixXd* jacobian) override;
  bool residualsAcceptable(const Eigen::VectorXd& residuals) const override;
  /// The minimal-change and prior terms, folded into the normal equations as lambda I and
  /// w W^T W instead of 2 n residual rows.
  bool hasQuadraticTerm() const override { return regularization_ > 0.0 || priorActive_; }
  QuadraticHessian quadraticHessian() const override;
  double quadraticCost(const Eigen::VectorXd& x, Eigen::VectorXd* halfGradient) const override;
  /// With hard limits, the skeleton's swing-twist cones (Skeleton::projectToLimitsUnchecked()).
  bool hasProjection() const override { return projects_; }
  void project(Eigen::VectorXd& x) const override { skeleton_.projectToLimitsUnchecked(x); }
  /// Two per swing-twist limit: the cone's and the twist range's (Skeleton::swingTwistNormals()).
  int maxActiveNormals() const override {
    return projects_ ? 2 * static_cast<int>(skeleton_.swingTwistLimits().size()) : 0;
  }
  int activeNormals(const Eigen::VectorXd& x, Eigen::MatrixXd& normals) const override {
    return skeleton_.swingTwistNormals(x, normals);
  }

  /// Hard constraints as inequality rows (null or empty: none). Not owned.
  void setConstraints(ConstraintSet* constraints) { constraintSet_ = constraints; }
  int inequalityCount() const override { return constraintSet_ != nullptr ? constraintSet_->rowCount() : 0; }
  void evaluateInequalities(const Eigen::VectorXd& x, Eigen::VectorXd& values,
                            Eigen::MatrixXd* jacobian) override {
    constraintSet_->evaluate(x, values, jacobian);
  }

  /// Scalar constraints of the configured targets.
  int constraintCount() const { return constraints_; }
  /// Tests only: true makes the next configure() assemble the Jacobian through the motion table
  /// even where every target's effector is on a revoluteZChain() (whose columns are otherwise read
  /// straight from the joint frames), to compare the two paths.
  void setForceMotionTable(bool force) { forceMotionTable_ = force; }
  /// Fills per-target reports for `dofs`.
  void report(const Eigen::VectorXd& dofs, std::vector<TargetReport>& reports);

 private:
  struct TargetRows {
    int position = -1;                                   // first row of the position residual, or -1
    int orientation = -1;                                // first row of the orientation residual, or -1
    double positionScale = 0.0, orientationScale = 0.0;  // square roots of the weights
    Eigen::Matrix3d targetRotationTransposed;
    double targetAngle = 0.0;  // 2D orientation
    int positionSize = 0;      // rows of the position residual: dimension, or comRowCount() for a COM target
    Eigen::Matrix<double, 3, 2> groundBasis;  // COM target only (comGroundBasis())
    int lookAt = -1;                          // first row of the look-at residual, or -1
    double lookAtScale = 0.0;
    Eigen::Vector3d lookAtAxis = Eigen::Vector3d::UnitZ();  // unit, effector frame
    Eigen::Matrix<double, 3, 2> lookAtBasis;
  };

  int configureComTarget(const IkTarget& target, TargetRows& rows, int row);
  void configureLookAt(const IkTarget& target, TargetRows& rows, int& row);
  void configurePath(const std::vector<IkTarget>& targets);
  void placeFrames(const Eigen::VectorXd& x, bool motion);
  void updatePriorInformation(const PosePrior& prior, double weight);
  void factorPriorInformation();
  void placeColumns(const TargetRows& rows, int effector, const Eigen::Matrix3d& orientationMap,
                    Eigen::MatrixXd& J) const;
  bool placeArmColumns(const TargetRows& rows, int effector, const Eigen::Matrix3d& orientationMap,
                       Eigen::MatrixXd& J) const;
  void evaluateSoftLimits(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) const;

  const Skeleton& skeleton_;
  const std::vector<IkTarget>* targets_ = nullptr;
  const IkOptions* options_ = nullptr;
  KinematicState state_;
  // The joints (ascending) and effectors the targets read, when that is not the whole tree (no
  // centre-of-mass target, and some branch or effector unused): evaluate() places only these.
  std::vector<int> pathJoints_, pathEffectors_;
  std::vector<char> onPath_;
  bool partialPath_ = false;
  // Per effector: its path is a revoluteZChain(). directColumns_: every target's is (and no
  // centre-of-mass target), so evaluate() skips the motion table (forEachRevoluteZColumn()).
  std::vector<char> zChainEffector_;
  bool directColumns_ = false, forceMotionTable_ = false;
  // The pose whose frames (the targets' paths at least) state_ holds, when framesValid_: report()
  // reuses them instead of placing them again.
  Eigen::VectorXd framesAt_;
  bool framesValid_ = false;
  mutable Eigen::VectorXd priorOffset_, whitened_;
  // w W^T W of the configured prior, rebuilt only when the prior's whitening or weight changes.
  Eigen::MatrixXd priorInformation_, cachedWhitening_;
  // Its low-rank form (QuadraticHessian::lowRankBasis), when it has one: priorInformation_ =
  // priorShift_ I + priorBasis_ diag(priorScale_) priorBasis_^T.
  bool priorLowRank_ = false;
  Eigen::MatrixXd priorBasis_;
  Eigen::VectorXd priorScale_;
  double priorShift_ = 0.0;
  double cachedPriorWeight_ = -1.0;
  double regularization_ = 0.0;
  bool priorActive_ = false;
  std::vector<TargetRows> layout_;
  Eigen::MatrixXd comJacobian_;  // 3 x n workspace of centre-of-mass targets
  int dimension_;
  int rows_ = 0, constraints_ = 0;
  int limitRow_ = -1;
  bool targetsOnly_ = true;
  ConstraintSet* constraintSet_ = nullptr;
  bool projects_ = false;
  LookAtEvaluation lookAt_;
};

}  // namespace articulate::detail
