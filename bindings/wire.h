#pragma once
// Layouts of the numeric records exchanged with web/src/articulate.mjs (the `WIRE` table there
// must match). Every record is a run of doubles; integers and booleans are stored as doubles.

namespace articulate::wasm::wire {

/// Header of a solve request, followed by `targetCount` target records, then `dofCount` initial
/// values if `hasInitial`, then `dofCount` reference values if `hasReference`.
enum SolveRequest : int {
  kTargetCount,
  kHasInitial,
  kHasReference,
  kMethod,    ///< Method enum value.
  kStopRule,  ///< StopRule enum value.
  kJacobian,  ///< JacobianMode enum value.
  kMaxIterations,
  kStepSize,
  kTolerance,
  kStepTolerance,
  kRegularization,
  kLimitWeight,
  kLimitMargin,
  kPriorWeight,
  kPriorKind,  ///< PriorKind.
  kHardLimits,
  kRestarts,
  kSeed,
  kHistory,
  kLineSearch,
  kMaxSeconds,  ///< IkOptions::maxSeconds (infinity for none).
  kSolveRequestSize
};

/// Which pose prior a solve uses.
enum PriorKind : int {
  kNoPrior,
  kExamplesPrior,  ///< Fitted from humanoidExamplePoses() of the skeleton.
  kUploadedPrior,  ///< The one last given to setPrior().
};

/// One target of a solve request.
enum Target : int {
  kEffector,
  kConstrainPosition,
  kPositionX,
  kPositionY,
  kPositionZ,
  kWeight,
  kConstrainOrientation,
  kOrientationW,
  kOrientationX,
  kOrientationY,
  kOrientationZ,
  kOrientationWeight,
  kTargetSize
};

/// The SolverSummary fields, first in both a solve result and a leastSquares() result.
enum SummaryRecord : int {
  kReason,  ///< TerminationReason enum value.
  kIterations,
  kCost,
  kInitialCost,
  kGradientNorm,
  kResidualEvaluations,
  kJacobianEvaluations,
  kHistoryCount,
  kSummarySize
};

/// Header of a solve result: a SummaryRecord, then the IK fields below; followed by `dofCount`
/// DOFs, a TargetResult per target and `historyCount` history records.
enum SolveResult : int {
  kReached = kSummarySize,
  kRedundant,
  kAttempts,
  kTotalIterations,
  kConstraintCount,
  kFreeDofCount,
  kSolveResultSize
};

/// One target report of a solve result.
enum TargetResult : int { kPositionError, kOrientationError, kTargetReached, kTargetResultSize };

/// One history record, followed by the iterate (`parameterCount` values).
enum HistoryRecord : int {
  kIteration,
  kHistoryCost,
  kStepNorm,
  kHistoryGradientNorm,
  kDamping,
  kAccepted,
  kHistoryRecordSize
};

/// Options of a leastSquares() request, followed by x0 (n values), then the lower and upper
/// bounds (n values each) if `hasBounds`.
enum LeastSquaresRequest : int {
  kLsMethod,
  kLsStopRule,
  kLsJacobian,
  kLsMaxIterations,
  kLsStepSize,
  kLsLineSearch,
  kLsStepTolerance,
  kLsResidualTolerance,
  kLsGradientTolerance,
  kLsHistory,
  kLsHasBounds,
  kLsFiniteDifferenceStep,
  kLsInitialDamping,
  kLsMaxSeconds,  ///< SolverOptions::maxSeconds (infinity for none).
  kLsRequestSize
};

/// Header of a leastSquares() result: a SummaryRecord alone; followed by x (n values) and the
/// history records.
constexpr int kLsResultSize = kSummarySize;

}  // namespace articulate::wasm::wire
