// The humanoid natural-posing benchmark BM_HumanoidIk5_NaturalFromRest in WebAssembly, on the same
// problems: bench/bench_targets.cpp humanoidRestCases() rebuilt from the same seed (std::mt19937_64
// 20240603, rest[i] + (2u - 1) * 0.15 per DOF, clampToLimits) and solved with the demo's weights.

import { Mt19937_64, checkMt19937_64 } from './mt19937_64.mjs';
import { timePasses } from './timing.mjs';

/** As kHumanoidRestCaseCount, kHumanoidRestSeed and kHumanoidPerturbation. */
export const HUMANOID_REST_CASES = 200;
export const HUMANOID_REST_SEED = 20240603n;
const PERTURBATION = 0.15;
const EFFECTORS = ['head', 'left_hand', 'right_hand', 'left_foot', 'right_foot'];

/** The cases' target lists (head, hands, feet at a perturbed pose's effector positions). */
export function makeHumanoidRestCases(body) {
  checkMt19937_64();
  const rng = new Mt19937_64(HUMANOID_REST_SEED);
  const rest = body.restPose;
  const indices = EFFECTORS.map((name) => body.effectorIndex(name));
  const cases = [];
  for (let k = 0; k < HUMANOID_REST_CASES; k++) {
    const pose = new Float64Array(body.dofCount);
    // Same expression and order of operations as the C++: rest + (2u - 1) * 0.15.
    for (let i = 0; i < body.dofCount; i++) pose[i] = rest[i] + (2.0 * rng.unitUniform() - 1.0) * PERTURBATION;
    const e = body.forward(body.clampToLimits(pose)).effectors;
    cases.push(indices.map((index) => ({ effector: index, position: [e[3 * index], e[3 * index + 1], e[3 * index + 2]] })));
  }
  return cases;
}

/** One solve per case from the rest pose with minimal change and the example prior at 1e-3, 30 iterations. */
export function naturalHumanoid(body, cases, repetitions) {
  const rest = body.restPose;
  const requests = cases.map((targets) => ({
    targets, initial: rest, reference: rest, regularization: 1e-3, maxIterations: 30,
    naturalness: { prior: 'examples', priorWeight: 1e-3 },
  }));
  let iterations = 0;
  const pass = () => {
    iterations = 0;
    for (const request of requests) iterations += body.solve(request).totalIterations;
  };
  const timing = timePasses(pass, requests.length, repetitions);
  return { perSolveUs: timing.perItemNs / 1e3, medianUs: timing.medianPerItemNs / 1e3, solverIterations: iterations / requests.length };
}
