// Articulate's WebAssembly build on the seeded Panda targets, mirroring the native benchmarks:
// BM_PositionIk7_Articulate (flange position, defaults + 10 restarts), BM_PoseIk7_Articulate/
// iter30_restarts25 (full flange pose) and BM_Fk7_Articulate (forward kinematics).

import { timePasses } from './timing.mjs';

/** Solves every problem from the rest pose (mid-limits); success = reached and within limits.
 * `prepare(i)`, when given, runs before solve i inside the timed loop (e.g. moving a TargetList). */
function runSolves(arm, problems, repetitions, prepare = null) {
  const { lower, upper } = arm.limits;
  const dofs = new Float64Array(problems.length * arm.dofCount);
  const reached = new Uint8Array(problems.length);
  let attempts = 0, iterations = 0;
  const pass = () => {
    attempts = iterations = 0;
    for (let i = 0; i < problems.length; i++) {
      if (prepare) prepare(i);
      const result = arm.solve(problems[i]);
      reached[i] = result.reached ? 1 : 0;
      attempts += result.attempts;
      iterations += result.totalIterations;
      dofs.set(result.dofs, i * arm.dofCount);
    }
  };
  const timing = timePasses(pass, problems.length, repetitions);
  // Limits are checked outside the timed loop, like the native benchmark's withinLimits().
  let successes = 0;
  for (let i = 0; i < problems.length; i++) {
    let inside = true;
    for (let k = 0; k < arm.dofCount; k++) {
      const q = dofs[i * arm.dofCount + k];
      if (q < lower[k] || q > upper[k]) inside = false;
    }
    if (reached[i] && inside) successes++;
  }
  return {
    perSolveUs: timing.perItemNs / 1e3,
    medianUs: timing.medianPerItemNs / 1e3,
    success: successes / problems.length,
    attempts: attempts / problems.length,
    solverIterations: iterations / problems.length,
    dofs,
  };
}

/** BM_PositionIk7_Articulate in WASM: position-only flange targets, default options, restarts 10. */
export function positionIk(arm, targets, repetitions) {
  const problems = targets.map((t) => ({ targets: [{ effector: 'flange', position: t.position }], restarts: 10 }));
  return runSolves(arm, problems, repetitions);
}

/** As positionIk, through one reusable TargetList moved with setPosition() before each solve (the drag path). */
export function positionIkTargetList(arm, targets, repetitions) {
  const list = arm.targets([{ effector: 'flange', position: targets[0].position }]);
  const request = { targets: list, restarts: 10 };
  const problems = targets.map(() => request);
  return runSolves(arm, problems, repetitions, (i) => list.setPosition(0, targets[i].position));
}

/** BM_PoseIk7_Articulate/iter30_restarts25 in WASM: full flange pose, tolerance 1e-5 m and rad, hard limits. */
export function poseIk(arm, targets, repetitions) {
  const problems = targets.map((t) => ({
    targets: [{ effector: 'flange', position: t.position, orientation: t.orientation }],
    tolerance: 1e-5,
    hardLimits: true,
    maxIterations: 30,
    restarts: 25,
  }));
  return runSolves(arm, problems, repetitions);
}

/**
 * BM_Fk7_Articulate in WASM: skeleton.forward(q) over the target configurations, `inner` times per
 * pass. `out`: 'fresh' (forward(q): fresh typed arrays per call), 'arrays' (forward(q, out) into
 * the arrays of one previous result) or 'result' (forward(q, out) into one forwardBuffer(), in
 * wasm memory; positions only, as the native benchmark, so no quaternion is computed).
 */
export function forwardKinematics(arm, targets, repetitions, inner = 20, out = 'fresh') {
  let sink = 0;
  const reused = { fresh: undefined, arrays: arm.forward(targets[0].dofs), result: arm.forwardBuffer() }[out];
  const pass = () => {
    for (let r = 0; r < inner; r++)
      for (let i = 0; i < targets.length; i++) sink += arm.forward(targets[i].dofs, reused).effectors[0];
  };
  const timing = timePasses(pass, targets.length * inner, repetitions);
  if (out === 'result') reused.dispose();
  if (!Number.isFinite(sink)) throw new Error('forward: non-finite flange position');
  return { perCallNs: timing.perItemNs, medianNs: timing.medianPerItemNs };
}
