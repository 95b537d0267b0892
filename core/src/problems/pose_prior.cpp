#include "articulate/problems/pose_prior.h"

#include <Eigen/Cholesky>

#include "articulate/error.h"
#include "model/validation.h"

namespace articulate {

PosePrior PosePrior::fit(const std::vector<Eigen::VectorXd>& poses, double varianceFloor) {
  if (poses.empty()) detail::throwError("poses", "at least one example pose is needed");
  detail::requirePositive(varianceFloor, "varianceFloor");
  const Eigen::Index n = poses.front().size();
  if (n == 0) detail::throwError("poses[0]", "must not be empty");
  for (size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].size() != n)
      detail::throwError(detail::indexed("poses", i),
                         "expected " + std::to_string(n) + " values, got " + std::to_string(poses[i].size()));
    detail::requireFinite(poses[i], detail::indexed("poses", i));
  }
  PosePrior prior;
  prior.mean = Eigen::VectorXd::Zero(n);
  for (const Eigen::VectorXd& pose : poses) prior.mean += pose;
  prior.mean /= static_cast<double>(poses.size());
  Eigen::MatrixXd covariance = varianceFloor * Eigen::MatrixXd::Identity(n, n);
  for (const Eigen::VectorXd& pose : poses) {
    const Eigen::VectorXd d = pose - prior.mean;
    covariance.noalias() += d * d.transpose() / static_cast<double>(poses.size());
  }
  // Sigma = L L^T  =>  Sigma^-1 = L^-T L^-1, so W = L^-1 (a triangular solve, not an inverse).
  const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  prior.whitening = llt.matrixL().solve(Eigen::MatrixXd::Identity(n, n));
  return prior;
}

double PosePrior::energy(const Eigen::VectorXd& pose) const {
  if (pose.size() != mean.size())
    detail::throwError(
        "pose", "expected " + std::to_string(mean.size()) + " values, got " + std::to_string(pose.size()));
  return (whitening * (pose - mean)).squaredNorm();
}

}  // namespace articulate
