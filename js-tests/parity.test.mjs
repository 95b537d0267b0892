// Native parity: replays the cases native-tests/parity_cases_test.cpp wrote (with the native
// build's results) through the wasm module; every number must agree to 1e-12 (relative to
// max(1, |value|)), every status, iteration count and flag exactly.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { assertClose, root } from './support.mjs';

const TOLERANCE = 1e-12;
const file = process.env.ARTICULATE_PARITY_CASES ?? path.join(root, 'build/native/native-tests/parity_cases.json');
const { cases } = JSON.parse(readFileSync(file, 'utf8'));  // missing file: the test run fails here
const ik = await createArticulate();

const skeletons = new Map();
function preset(name) {
  if (!skeletons.has(name)) skeletons.set(name, ik.Skeleton.preset(name, name === 'two-link' ? { l1: 1, l2: 0.8 } : {}));
  return skeletons.get(name);
}

// The residual functions of parity_cases_test.cpp, written identically.
const problems = {
  linear: (x) => [3 * x[0] + 2 * x[1] - 5, 4 * x[0] - 5 * x[1] - 6],
  rosenbrock: (x) => [10 * (x[1] - x[0] * x[0]), 1 - x[0]],
  circle: (x) => [x[0] * x[0] + x[1] * x[1] - 1, 0.1 * (x[0] - 2), 0.1 * (x[1] - 1)],
};

const check = {
  forward(c) {
    const fk = preset(c.preset).forward(c.dofs);
    assertClose(fk.joints, c.joints, TOLERANCE, 'joints');
    assertClose(fk.effectors, c.effectors, TOLERANCE, 'effectors');
  },
  jacobian(c) {
    assertClose(preset(c.preset).jacobian(c.dofs, c.effector), c.jacobian, TOLERANCE, 'jacobian');
  },
  solve(c) {
    const res = preset(c.preset).solve(c.request);
    assert.equal(res.status, c.status);
    assert.equal(res.iterations, c.iterations);
    assert.equal(res.totalIterations, c.totalIterations);
    assert.equal(res.reached, c.reached);
    assert.equal(res.redundant, c.redundant);
    assertClose(res.dofs, c.dofs, TOLERANCE, 'dofs');
    assertClose(res.cost, c.cost, TOLERANCE, 'cost');
    c.targets.forEach((t, i) => {
      assertClose(res.targets[i].error, t.error, TOLERANCE, `targets[${i}].error`);
      assertClose(res.targets[i].orientationError, t.orientationError, TOLERANCE, `targets[${i}].orientationError`);
      assert.equal(res.targets[i].reached, t.reached);
    });
  },
  twoLinkIK(c) {
    const r = ik.twoLinkIK(c.input);
    assert.equal(r.reachable, c.reachable);
    assert.equal(r.solutions.length, c.solutions.length);
    c.solutions.forEach((s, i) => assertClose(r.solutions[i], s, TOLERANCE, `solutions[${i}]`));
    assertClose(r.closest.angles, c.closest.angles, TOLERANCE, 'closest.angles');
    assertClose(r.closest.tip, c.closest.tip, TOLERANCE, 'closest.tip');
    assertClose(r.distance, c.distance, TOLERANCE, 'distance');
  },
  leastSquares(c) {
    const r = ik.leastSquares(problems[c.problem], c.x0, { method: c.method, maxIterations: c.maxIterations });
    assert.equal(r.status, c.status);
    assert.equal(r.iterations, c.iterations);
    assertClose(r.x, c.x, TOLERANCE, 'x');
    assertClose(r.cost, c.cost, TOLERANCE, 'cost');
  },
  clip(c) {
    const clip = ik.Clip.preset(c.clip);
    c.times.forEach((t, i) => assertClose(clip.sample(t), c.samples[i], TOLERANCE, `sample(${t})`));
  },
};

test('the native parity file has cases of every kind', () => {
  const kinds = new Set(cases.map((c) => c.kind));
  assert.deepEqual([...kinds].sort(), Object.keys(check).sort());
  assert.ok(cases.length >= 30, `${cases.length} cases`);
});

cases.forEach((c, i) => {
  const label = c.preset ?? c.problem ?? c.clip ?? JSON.stringify(c.input);
  test(`parity ${i}: ${c.kind} ${label}${c.request?.method ? ` ${c.request.method}` : ''}`, () => check[c.kind](c));
});
