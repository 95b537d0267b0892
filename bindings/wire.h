#pragma once
// Layouts of the numeric records exchanged with the JavaScript wrapper. Every record is a run of
// doubles; integers and booleans are stored as doubles. Each layout is one X-macro list of field
// names: it defines the C++ offsets below and, through contract.cpp, the offsets JavaScript reads
// at load (web/src/contract.mjs), so a field is added in exactly one place.

namespace articulate::wasm::wire {

// Field lists. X(name) per field, in record order.
// clang-format off

/// Header of a solve request, followed by the IK option pairs (options.h), `targetCount` Target
/// records, then `dofCount` initial values if `hasInitial`, then `dofCount` reference values if
/// `hasReference`, then `constraintRecordCount` Constraint records, then the support effector
/// indices of every balance constraint in order (`supportCount` each).
#define ARTICULATE_WIRE_SOLVE_REQUEST(X) \
  X(targetCount) X(hasInitial) X(hasReference) X(priorKind) X(constraintRecordCount)
/// One target of a solve request.
#define ARTICULATE_WIRE_TARGET(X) \
  X(effector) X(constrainPosition) X(positionX) X(positionY) X(positionZ) X(weight) \
  X(constrainOrientation) X(orientationW) X(orientationX) X(orientationY) X(orientationZ) \
  X(orientationWeight) X(centerOfMass) X(upX) X(upY) X(upZ) \
  X(constrainLookAt) X(lookAtX) X(lookAtY) X(lookAtZ) X(lookAtAxisX) X(lookAtAxisY) X(lookAtAxisZ) \
  X(lookAtWeight)
/// One hard constraint of a solve request (constraints.h): `kind` is an IkConstraint::Kind,
/// `index` the effector (half-space) or joint (link-half-space) index; for balance the normal
/// carries `up` and `supportCount` counts its support indices (0 for the other kinds).
#define ARTICULATE_WIRE_CONSTRAINT(X) \
  X(kind) X(index) X(normalX) X(normalY) X(normalZ) X(offset) X(margin) X(supportCount)
/// The SolverSummary fields, first in both a solve result and a leastSquares() result.
#define ARTICULATE_WIRE_SUMMARY(X) \
  X(reason) X(iterations) X(cost) X(initialCost) X(gradientNorm) X(residualEvaluations) \
  X(jacobianEvaluations) X(historyCount)
/// The IK fields of a solve result, after its Summary; followed by `dofCount` DOFs, a TargetResult
/// per target, a ConstraintResult per hard constraint and `historyCount` history records.
#define ARTICULATE_WIRE_SOLVE_RESULT(X) \
  X(reached) X(redundant) X(attempts) X(totalIterations) X(constraintCount) X(freeDofCount) X(feasible)
/// One target report of a solve result.
#define ARTICULATE_WIRE_TARGET_RESULT(X) X(positionError) X(orientationError) X(reached) X(lookAtError)
/// One hard-constraint report of a solve result (ConstraintReport).
#define ARTICULATE_WIRE_CONSTRAINT_RESULT(X) X(active) X(violation)
/// One history record, followed by the iterate (`parameterCount` values).
#define ARTICULATE_WIRE_HISTORY(X) X(iteration) X(cost) X(stepNorm) X(gradientNorm) X(damping) X(accepted)
/// Header of a leastSquares() request, followed by the least-squares option pairs (options.h),
/// x0 (n values), then the lower and upper bounds (n values each) if `hasBounds`.
#define ARTICULATE_WIRE_LS_REQUEST(X) X(hasBounds)
/// A twoLinkIK() result: the TwoLinkCase, the solution count, two solutions (theta1, theta2), the
/// closest pose and its tip, and the distance of that tip from the target.
#define ARTICULATE_WIRE_TWO_LINK(X) \
  X(kind) X(solutionCount) X(solution0Theta1) X(solution0Theta2) X(solution1Theta1) \
  X(solution1Theta2) X(closestTheta1) X(closestTheta2) X(closestTipX) X(closestTipY) X(distance)
/// The sections of a forward-kinematics buffer (a JavaScript ForwardBuffer), in buffer order:
/// X(name, count, width), `width` values per DOF, joint or effector (`count`, the ForwardLayout
/// member counting them). Positions are x, y, z; rotations 3 x 3 matrices, column-major (the
/// frame's x, y and z axes in world coordinates); orientations quaternions w, x, y, z, computed
/// from the rotations on request. The joint and effector rotations are adjacent, and so are the
/// orientations, so one call converts all.
#define ARTICULATE_WIRE_FORWARD_SECTIONS(X) \
  X(dofs, dofCount, 1) X(joints, jointCount, 3) X(effectors, effectorCount, 3) \
  X(jointRotations, jointCount, 9) X(effectorRotations, effectorCount, 9) \
  X(jointOrientations, jointCount, 4) X(effectorOrientations, effectorCount, 4)

// clang-format on
#define ARTICULATE_WIRE_ENUMERATOR(name) name,

// Offsets: wire::<record>::<field>, and wire::<record>::size.
namespace solve_request {
enum : int { ARTICULATE_WIRE_SOLVE_REQUEST(ARTICULATE_WIRE_ENUMERATOR) size };
}
namespace target {
enum : int { ARTICULATE_WIRE_TARGET(ARTICULATE_WIRE_ENUMERATOR) size };
}
namespace constraint {
enum : int { ARTICULATE_WIRE_CONSTRAINT(ARTICULATE_WIRE_ENUMERATOR) size };
}
namespace constraint_result {
enum : int { ARTICULATE_WIRE_CONSTRAINT_RESULT(ARTICULATE_WIRE_ENUMERATOR) size };
}
namespace summary {
enum : int { ARTICULATE_WIRE_SUMMARY(ARTICULATE_WIRE_ENUMERATOR) size };
}
/// Offsets from the start of the result, so after summary::size.
namespace solve_result {
enum : int { kFirst = summary::size - 1, ARTICULATE_WIRE_SOLVE_RESULT(ARTICULATE_WIRE_ENUMERATOR) size };
}
namespace target_result {
enum : int { ARTICULATE_WIRE_TARGET_RESULT(ARTICULATE_WIRE_ENUMERATOR) size };
}
namespace history {
enum : int { ARTICULATE_WIRE_HISTORY(ARTICULATE_WIRE_ENUMERATOR) size };
}
namespace ls_request {
enum : int { ARTICULATE_WIRE_LS_REQUEST(ARTICULATE_WIRE_ENUMERATOR) size };
}
/// A leastSquares() result: a Summary, then x (n values) and the history records.
namespace ls_result {
enum : int { size = summary::size };
}
namespace two_link {
enum : int { ARTICULATE_WIRE_TWO_LINK(ARTICULATE_WIRE_ENUMERATOR) size };
}

#undef ARTICULATE_WIRE_ENUMERATOR

/// Which pose prior a solve uses (solve_request::priorKind).
enum class PriorKind : int {
  None,
  Examples,  ///< humanoidExamplePrior() of the skeleton.
  Uploaded,  ///< The one last given to setPrior().
};

}  // namespace articulate::wasm::wire
