#pragma once
// The hard constraints of an IK solve as inequality rows c(theta) >= 0 for the solver
// (LeastSquaresProblem::evaluateInequalities), with their Jacobian and per-constraint reports.

#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/model/skeleton.h"
#include "articulate/problems/constraints.h"

namespace articulate::detail {

/// Throws Error naming the field (`constraints[2].normal`) for an invalid constraint list.
void validateConstraints(const Skeleton& skeleton, const std::vector<IkConstraint>& constraints);

class ConstraintSet {
 public:
  explicit ConstraintSet(const Skeleton& skeleton);

  /// Lays out one row per constrained point for these (validated) constraints. Allocates only
  /// when the layout grows.
  void configure(const std::vector<IkConstraint>& constraints);
  /// Number of inequality rows (0 without constraints).
  int rowCount() const { return static_cast<int>(rows_.size()); }
  /// Writes the slacks n . p - offset - margin (length units) at `x` and, when `jacobian` is not
  /// null, their rowCount() x dofCount() Jacobian.
  void evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& values, Eigen::MatrixXd* jacobian);
  /// Fills one report per constraint at `x`; true when every constraint holds within
  /// IkConstraint::kFeasibilityTolerance (always true without constraints).
  bool report(const Eigen::VectorXd& x, std::vector<ConstraintReport>& reports);

 private:
  struct Row {
    int constraint = 0;  // index into the constraint list
    int body = 0;        // joint whose moving frame carries the point
    int effector = -1;   // the point is this effector's, or
    int base = -1;       // the base of this (child) joint, or else the origin of `body`
    Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  // unit
    double bound = 0.0;                                 // offset + margin
    bool balance = false;                               // rows of a Balance are written by it
  };
  struct Balance {
    int constraint = 0, firstRow = 0, rowCount = 0;
    std::vector<int> support;
    Eigen::Vector3d up = Eigen::Vector3d::UnitY(), e1 = Eigen::Vector3d::UnitX(),
                    e2 = Eigen::Vector3d::UnitZ();
    double margin = 0.0;
  };
  void addLinkRows(int joint, const Row& row);
  void addBalance(int constraint, const IkConstraint& c);
  Eigen::Vector3d point(const Row& row) const;
  void writeLinkRow(const Row& row, const Eigen::Vector3d& p, Eigen::Index i, Eigen::MatrixXd& jacobian);
  void evaluateBalance(const Balance& balance, Eigen::VectorXd& values, Eigen::MatrixXd* jacobian);
  void convexHull(const Balance& balance);
  void writeEdgeRow(const Balance& balance, int row, int a, int b, Eigen::VectorXd& values,
                    Eigen::MatrixXd* jacobian);
  void writeIntervalRows(const Balance& balance, Eigen::VectorXd& values, Eigen::MatrixXd* jacobian);
  void effectorPointJacobian(int effector, Eigen::Matrix<double, 3, Eigen::Dynamic>& out) const;

  const Skeleton& skeleton_;
  std::vector<Row> rows_;
  int constraintCount_ = 0;
  KinematicState state_;
  Eigen::VectorXd values_;
  std::vector<Balance> balances_;  // the first balanceCount_ are configured
  size_t balanceCount_ = 0;
  // Per evaluation: the centre of mass, its Jacobian, support point Jacobians and the hull.
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
  Eigen::MatrixXd comJacobian_;
  std::vector<Eigen::Vector3d> subtreeMoments_;  // centerOfMassJacobianBySubtrees() workspaces
  std::vector<double> subtreeMasses_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> pointA_, pointB_;
  std::vector<int> hull_, order_;
  // writeLinkRow(): n x a and (n x a) . o (or n . a for a translation) per DOF, for the normal n.
  std::vector<Eigen::Vector3d> normalCross_;
  std::vector<double> normalOffset_;
  Eigen::Vector3d normalTermsNormal_ = Eigen::Vector3d::Zero();
  bool normalTermsValid_ = false;
};

}  // namespace articulate::detail
