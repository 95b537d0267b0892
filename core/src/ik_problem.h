#pragma once
// The IK objective as a LeastSquaresProblem: weighted target errors, then the optional
// minimal-change, soft-limit and prior rows.

#include <vector>

#include "articulate/ik.h"
#include "jacobian_columns.h"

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

  /// Scalar constraints of the configured targets.
  int constraintCount() const { return constraints_; }
  /// Fills per-target reports for `dofs`.
  void report(const Eigen::VectorXd& dofs, std::vector<TargetReport>& reports);

 private:
  struct TargetRows {
    int position = -1;                                   // first row of the position residual, or -1
    int orientation = -1;                                // first row of the orientation residual, or -1
    double positionScale = 0.0, orientationScale = 0.0;  // square roots of the weights
    Eigen::Matrix3d targetRotationTransposed;
    double targetAngle = 0.0;  // 2D orientation
  };

  const Skeleton& skeleton_;
  const std::vector<IkTarget>* targets_ = nullptr;
  const IkOptions* options_ = nullptr;
  KinematicState state_;
  DofMotion motion_;
  Eigen::VectorXd priorOffset_;
  std::vector<TargetRows> layout_;
  int dimension_;
  int rows_ = 0, constraints_ = 0;
  int regularizationRow_ = -1, limitRow_ = -1, priorRow_ = -1;
  bool targetsOnly_ = true;
};

/// Wraps an angle to (-pi, pi].
double wrapAngle(double angle);

}  // namespace articulate::detail
