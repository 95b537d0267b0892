#pragma once
// Writes a SolverSummary and its history in the wire layout (wire.h SummaryRecord and
// HistoryRecord), shared by skeleton solves and leastSquares().

#include <vector>

#include "articulate/least_squares.h"
#include "wire.h"

namespace articulate::wasm {

/// Writes the SummaryRecord of `summary` at `out`.
inline void writeSummary(const SolverSummary& summary, double* out) {
  using namespace wire;
  out[kReason] = static_cast<double>(summary.reason);
  out[kIterations] = summary.iterations;
  out[kCost] = summary.finalCost;
  out[kInitialCost] = summary.initialCost;
  out[kGradientNorm] = summary.gradientNorm;
  out[kResidualEvaluations] = summary.residualEvaluations;
  out[kJacobianEvaluations] = summary.jacobianEvaluations;
  out[kHistoryCount] = static_cast<double>(summary.history.size());
}

/// Writes every record of `history` from `p` on and returns the position after the last one.
inline double* writeHistory(const std::vector<IterationRecord>& history, double* p) {
  using namespace wire;
  for (const IterationRecord& record : history) {
    p[kIteration] = record.iteration;
    p[kHistoryCost] = record.cost;
    p[kStepNorm] = record.stepNorm;
    p[kHistoryGradientNorm] = record.gradientNorm;
    p[kDamping] = record.damping;
    p[kAccepted] = record.accepted;
    p += kHistoryRecordSize;
    for (Eigen::Index i = 0; i < record.x.size(); ++i) *p++ = record.x[i];
  }
  return p;
}

}  // namespace articulate::wasm
