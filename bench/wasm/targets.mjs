// The 1000 seeded Panda targets of bench/bench_targets.cpp, rebuilt in JavaScript: std::mt19937_64
// seed 20240601, each joint uniform within the 'arm7' limits, flange poses from Articulate's forward().

import { Mt19937_64, checkMt19937_64 } from './mt19937_64.mjs';

/** Number of targets, as kArmTargetCount. */
export const ARM_TARGET_COUNT = 1000;
/** Seed of the configuration sampler, as kArmSeed. */
export const ARM_SEED = 20240601n;

/**
 * Builds the targets with `arm` (an 'arm7' Skeleton of the WASM module).
 * @returns {{dofs: Float64Array, position: number[], orientation: number[]}[]} joint values (rad),
 *   flange position (m) and flange orientation (unit quaternion w, x, y, z).
 */
export function makeArmTargets(arm, count = ARM_TARGET_COUNT) {
  checkMt19937_64();
  const { lower, upper } = arm.limits;
  const rng = new Mt19937_64(ARM_SEED);
  const flange = arm.effectorIndex('flange');
  const targets = [];
  for (let t = 0; t < count; t++) {
    const dofs = new Float64Array(arm.dofCount);
    // Same expression and order of operations as the C++: lo + u * (hi - lo).
    for (let i = 0; i < arm.dofCount; i++) dofs[i] = lower[i] + rng.unitUniform() * (upper[i] - lower[i]);
    const fk = arm.forward(dofs);
    targets.push({
      dofs,
      position: Array.from(fk.effectors.subarray(3 * flange, 3 * flange + 3)),
      orientation: Array.from(fk.effectorOrientations.subarray(4 * flange, 4 * flange + 4)),
    });
  }
  return targets;
}
