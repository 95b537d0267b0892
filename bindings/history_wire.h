#pragma once
// Writes solver history in the wire layout (wire.h HistoryRecord, each followed by its iterate),
// shared by skeleton solves and leastSquares().

#include <vector>

#include "articulate/least_squares.h"
#include "wire.h"

namespace articulate::wasm {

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
