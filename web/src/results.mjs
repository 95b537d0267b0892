// results.mjs — readers of the result records the bindings write (layouts from the contract):
// the solver summary both solve() and leastSquares() start with, IK target reports and history.

/** Result of Skeleton.solve() and leastSquares(); `status` is the 0.1 name of `reason`. */
export class SolverResult {
  /** @deprecated since 0.2: use `reason`. */
  get status() {
    return this.reason;
  }
}

/** One target report of a solve; `error` is the 0.1 name of `positionError`. */
export class TargetReport {
  constructor(positionError, orientationError, reached, lookAtError) {
    this.positionError = positionError;
    this.orientationError = orientationError;
    this.reached = reached;
    this.lookAtError = lookAtError;
  }

  /** @deprecated since 0.2: use `positionError`. */
  get error() {
    return this.positionError;
  }
}

// f64.slice(from, from + n) for the few values of a result: filling a new array costs about 2/3.
function copyOut(f64, from, n) {
  const out = new Float64Array(n);
  for (let i = 0; i < n; ++i) out[i] = f64[from + i];
  return out;
}

/** Readers over the contract `c`. */
export function createReaders(c) {
  const S = c.records.summary, H = c.records.history, T = c.records.targetResult;

  // Copies the summary record at f64[o] into `result`.
  function readSummary(f64, o, result) {
    const reason = f64[o + S.reason];
    result.reason = c.reasonNames[reason];
    result.converged = c.converged[reason];
    result.iterations = f64[o + S.iterations];
    result.cost = f64[o + S.cost];
    result.initialCost = f64[o + S.initialCost];
    result.gradientNorm = f64[o + S.gradientNorm];
    result.residualEvaluations = f64[o + S.residualEvaluations];
    result.jacobianEvaluations = f64[o + S.jacobianEvaluations];
    return result;
  }

  // The summary's history records from f64[base], each followed by an iterate of n values.
  function readHistory(f64, o, base, n) {
    const history = [];
    const count = f64[o + S.historyCount];
    for (let k = 0, p = base; k < count; ++k, p += H.size + n) {
      history.push({
        iteration: f64[p + H.iteration], cost: f64[p + H.cost], stepNorm: f64[p + H.stepNorm],
        gradientNorm: f64[p + H.gradientNorm], damping: f64[p + H.damping], accepted: f64[p + H.accepted] !== 0,
        x: f64.slice(p + H.size, p + H.size + n),
      });
    }
    return history;
  }

  function readTargets(f64, base, count) {
    const targets = new Array(count);
    for (let i = 0, t = base; i < count; ++i, t += T.size)
      targets[i] = new TargetReport(
        f64[t + T.positionError], f64[t + T.orientationError], f64[t + T.reached] !== 0, f64[t + T.lookAtError]);
    return targets;
  }

  // The hard-constraint reports from f64[base]: { active, violation } each.
  function readConstraints(f64, base, count) {
    const K = c.records.constraintResult;
    const constraints = new Array(count);
    for (let i = 0, p = base; i < count; ++i, p += K.size)
      constraints[i] = { active: f64[p + K.active] !== 0, violation: f64[p + K.violation] };
    return constraints;
  }

  /** A solve() result at f64[o] for n DOFs, `targetCount` targets and `constraintCount` constraints. */
  function readSolveResult(f64, o, n, targetCount, withHistory, constraintCount = 0) {
    const R = c.records.solveResult;
    const result = new SolverResult();
    result.dofs = copyOut(f64, o + R.size, n);
    readSummary(f64, o, result);
    result.totalIterations = f64[o + R.totalIterations];
    result.attempts = f64[o + R.attempts];
    result.reached = f64[o + R.reached] !== 0;
    result.redundant = f64[o + R.redundant] !== 0;
    result.constraintCount = f64[o + R.constraintCount];
    result.freeDofCount = f64[o + R.freeDofCount];
    result.targets = readTargets(f64, o + R.size + n, targetCount);
    const constraintBase = o + R.size + n + T.size * targetCount;
    result.feasible = f64[o + R.feasible] !== 0;
    result.constraints = readConstraints(f64, constraintBase, constraintCount);
    const historyBase = constraintBase + c.records.constraintResult.size * constraintCount;
    if (withHistory) result.history = readHistory(f64, o, historyBase, n);
    return result;
  }

  /** A leastSquares() result at f64[o] for n parameters. */
  function readLeastSquaresResult(f64, o, n, withHistory) {
    const size = c.records.lsResult.size;
    const result = new SolverResult();
    result.x = f64.slice(o + size, o + size + n);
    readSummary(f64, o, result);
    if (withHistory) result.history = readHistory(f64, o, o + size + n, n);
    return result;
  }

  return { readSolveResult, readLeastSquaresResult };
}
