// Numerical edge cases through the JavaScript API: the subset of
// native-tests/numerical_edge_cases_test.cpp whose outcome is fixed by construction (exact
// stationary points, zero iterations, validation, closed forms), with the same statuses as native.
// docs/numerical-edge-cases.md explains each status.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { assertClose, assertFieldError } from './support.mjs';

const ik = await createArticulate();
const arm = ik.Skeleton.preset('two-link', { l1: 1, l2: 0.8 });
const METHODS = ['lm', 'gn', 'sd'];
const budget = (method) => (method === 'sd' ? 2000 : 100);
// One attempt run to its own stopping tests, as in the native edge-case tests: what the defaults add
// (restarts when stuck, the early cost test) is tested in defaults.test.mjs.
const SINGLE = Object.freeze({ restarts: 0, costTolerance: 0 });

// Every number of a solve result is finite and the work is within the budget.
function assertSane(res, maxIterations, label) {
  for (const v of res.dofs) assert.ok(Number.isFinite(v), `${label}: dof ${v}`);
  for (const key of ['cost', 'initialCost', 'gradientNorm'])
    assert.ok(Number.isFinite(res[key]), `${label}: ${key} ${res[key]}`);
  for (const t of res.targets) {
    assert.ok(Number.isFinite(t.error), `${label}: target error ${t.error}`);
    assert.ok(Number.isFinite(t.orientationError), `${label}: orientation error ${t.orientationError}`);
  }
  assert.ok(res.iterations >= 0 && res.iterations <= maxIterations, `${label}: ${res.iterations} iterations`);
}

function assertSaneLs(res, maxIterations, label) {
  for (const v of res.x) assert.ok(Number.isFinite(v), `${label}: x ${v}`);
  for (const key of ['cost', 'initialCost', 'gradientNorm'])
    assert.ok(Number.isFinite(res[key]), `${label}: ${key} ${res[key]}`);
  assert.ok(res.iterations <= maxIterations, `${label}: ${res.iterations} iterations`);
}

test('straight two-link, target on its line: exact stationary point, zero iterations', () => {
  for (const x of [3, 1e6, 1.5, 0.2, 0, -3]) {
    for (const method of METHODS) {
      const res = arm.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [x, 0] }], initial: [0, 0], method,
        maxIterations: budget(method) });
      const label = `${method} x=${x}`;
      assertSane(res, budget(method), label);
      assert.equal(res.status, 'converged-on-gradient', label);
      assert.equal(res.iterations, 0, label);
      assert.equal(res.gradientNorm, 0, label);
      assert.deepEqual([...res.dofs], [0, 0], label);
      assert.equal(res.reached, false, label);
      assertClose(res.targets[0].error, Math.abs(1.8 - x), 1e-15, label);
    }
  }
});

test('one restart leaves the stationary start and reaches (1.5, 0)', () => {
  for (const method of METHODS) {
    const res = arm.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [1.5, 0] }], initial: [0, 0], method,
      maxIterations: budget(method), restarts: 1 });
    assertSane(res, budget(method), method);
    assert.equal(res.status, 'converged-on-residual', method);
    assert.equal(res.reached, true, method);
    assert.equal(res.attempts, 2, method);
  }
});

test('target exactly at full reach, and 1e-12 beyond it: solved in zero iterations', () => {
  for (const method of METHODS) {
    for (const x of [1.8, 1.8 * (1 + 1e-12)]) {
      const res = arm.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [x, 0] }], initial: [0, 0], method });
      assertSane(res, 100, method);
      assert.equal(res.status, 'converged-on-residual', method);
      assert.equal(res.iterations, 0, method);
      assert.equal(res.reached, true, method);
      assert.ok(res.targets[0].error <= 2e-12, `${method}: ${res.targets[0].error}`);
    }
  }
});

test('target at the base with equal links: reached folded (theta2 = pi)', () => {
  const equal = ik.Skeleton.preset('two-link', { l1: 1, l2: 1 });
  for (const method of METHODS) {
    const res = equal.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [0, 0] }], initial: [0.3, 1.0], method,
      maxIterations: budget(method) });
    assertSane(res, budget(method), method);
    assert.equal(res.status, 'converged-on-residual', method);
    assert.equal(res.reached, true, method);
    const wrapped = Math.abs(Math.atan2(Math.sin(res.dofs[1]), Math.cos(res.dofs[1])));
    assertClose(wrapped, Math.PI, 1e-5, method);
  }
  equal.dispose();
});

test('only zero-weight targets: nothing to minimize, the start comes back', () => {
  for (const method of METHODS) {
    const res = arm.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [1.2, 0.4], weight: 0 }], initial: [0.3, 0.5],
      method });
    assertSane(res, 100, method);
    assert.equal(res.status, 'converged-on-residual', method);
    assert.equal(res.iterations, 0, method);
    assert.equal(res.cost, 0, method);
    assert.deepEqual([...res.dofs], [0.3, 0.5], method);
    assert.equal(res.reached, false, method);  // the report still measures the real distance
    const tip = [Math.cos(0.3) + 0.8 * Math.cos(0.8), Math.sin(0.3) + 0.8 * Math.sin(0.8)];
    assertClose(res.targets[0].error, Math.hypot(tip[0] - 1.2, tip[1] - 0.4), 1e-14, method);
    assert.equal(res.constraintCount, 2, method);
  }
});

test('stepSize must be in (0, 10]: 0, negative, NaN and just above 10 name options.stepSize', () => {
  const targets = [{ effector: 'tip', position: [1.2, 0.4] }];
  assertFieldError(() => arm.solve({ ...SINGLE, targets, stepSize: 0 }), 'options.stepSize', 'must be positive (got 0)');
  assertFieldError(() => arm.solve({ ...SINGLE, targets, stepSize: -1 }), 'options.stepSize', 'must be positive');
  assertFieldError(() => arm.solve({ ...SINGLE, targets, stepSize: NaN }), 'options.stepSize', 'must be finite');
  assertFieldError(() => arm.solve({ ...SINGLE, targets, stepSize: 10.000000000000002 }), 'options.stepSize', 'at most 10');
  const residuals = (x) => [x[0] - 1];
  assertFieldError(() => ik.leastSquares(residuals, [0], { stepSize: 0 }), 'options.stepSize', 'must be positive (got 0)');
  // The ends of the range are accepted; a fixed step of 10 oscillates but stays finite.
  for (const method of ['gn', 'sd']) {
    const res = arm.solve({ ...SINGLE, targets, initial: [0.3, 0.5], method, stepSize: 10, lineSearch: false, maxIterations: 200 });
    assertSane(res, 200, method);
    assert.equal(res.status, 'iteration-limit', method);
    const tiny = arm.solve({ ...SINGLE, targets, initial: [0.3, 0.5], method, stepSize: 1e-12, stepTolerance: 0, maxIterations: 200 });
    assert.equal(tiny.status, 'iteration-limit', method);
    assert.ok(Math.hypot(tiny.dofs[0] - 0.3, tiny.dofs[1] - 0.5) <= 2e-9, method);
  }
});

test('all DOFs locked: immediate converged-on-gradient, dofs unchanged', () => {
  const locked = ik.Skeleton.fromJSON(JSON.stringify({
    format: 'articulate-skeleton', version: 1, name: 'locked',
    joints: [
      { name: 'a', type: 'planar-revolute', dofs: [{ name: 'a', rest: 0.4, lower: 0.4, upper: 0.4 }] },
      { name: 'b', parent: 'a', type: 'planar-revolute', offset: { translation: [1, 0] },
        dofs: [{ name: 'b', rest: -0.7, lower: -0.7, upper: -0.7 }] },
    ],
    effectors: [{ name: 'tip', joint: 'b', point: [1, 0] }],
  }));
  const tip = [Math.cos(0.4) + Math.cos(-0.3), Math.sin(0.4) + Math.sin(-0.3)];
  for (const method of METHODS) {
    for (const initial of [undefined, [1, 1]]) {
      const res = locked.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [0, 2] }], initial, method });
      assertSane(res, 100, method);
      assert.equal(res.status, 'converged-on-gradient', method);
      assert.equal(res.iterations, 0, method);
      assert.deepEqual([...res.dofs], [0.4, -0.7], method);
      assert.equal(res.freeDofCount, 0, method);
      assertClose(res.targets[0].error, Math.hypot(tip[0], tip[1] - 2), 1e-14, method);
    }
    // Locks are structural: they hold without hard limits too (a fixed defect).
    const free = locked.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [0, 2] }], method, hardLimits: false });
    assert.equal(free.status, 'converged-on-gradient', `${method} without hard limits`);
    assert.deepEqual([...free.dofs], [0.4, -0.7], `${method} without hard limits`);
  }
  locked.dispose();
});

test('target beyond 1e154: |r|^2 would overflow, so numerical-failure at the start with finite reports', () => {
  for (const method of METHODS) {
    const res = arm.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [1e200, 0] }], initial: [0.3, 0.6], method });
    assertSane(res, budget(method), method);
    assert.equal(res.status, 'numerical-failure', method);
    assert.equal(res.iterations, 0, method);
    assert.deepEqual([...res.dofs], [0.3, 0.6], method);
    assertClose(res.targets[0].error / 1e200, 1, 1e-12, method);
  }
});

test('two targets on one effector meet at their weighted mean', () => {
  const c1 = [1.2, 0.4], c2 = [0.8, 1.0], w1 = 1, w2 = 3;
  const mean = [(w1 * c1[0] + w2 * c2[0]) / (w1 + w2), (w1 * c1[1] + w2 * c2[1]) / (w1 + w2)];
  const minimum = w1 * Math.hypot(mean[0] - c1[0], mean[1] - c1[1]) ** 2 + w2 * Math.hypot(mean[0] - c2[0], mean[1] - c2[1]) ** 2;
  const expected = { lm: 'converged-on-step', gn: 'converged-on-gradient', sd: 'converged-on-step' };
  for (const method of METHODS) {
    const res = arm.solve({ ...SINGLE,
      targets: [{ effector: 'tip', position: c1, weight: w1 }, { effector: 'tip', position: c2, weight: w2 }],
      initial: [0.3, 0.5], method, maxIterations: budget(method),
    });
    assertSane(res, budget(method), method);
    assert.equal(res.status, expected[method], method);
    assert.equal(res.reached, false, method);
    assertClose(res.cost, minimum, 1e-9, method);
    const tip = arm.forward(res.dofs).effectors;
    assertClose([tip[0], tip[1]], mean, 1e-4, method);
  }
});

test('far and tiny targets: closest reach, never NaN', () => {
  for (const method of METHODS) {
    // 1e150 away: no step can change the 1e300 cost; LM runs out of damping after 11 trials.
    const huge = arm.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [0.6e150, 0.8e150] }], initial: [0.3, 0.6],
      method, maxIterations: budget(method) });
    assertSane(huge, budget(method), method);
    assert.equal(huge.status, method === 'lm' ? 'stalled' : 'iteration-limit', method);
    if (method === 'lm') assert.equal(huge.iterations, 11);
    assertClose(huge.targets[0].error, 1e150, 1e-15, method);
    // 1e-300 from the base of the unequal arm: the inner hole, missed by |l1 - l2| = 0.2.
    const tiny = arm.solve({ ...SINGLE, targets: [{ effector: 'tip', position: [1e-300, 1e-300] }], initial: [0.3, 0.6],
      method, maxIterations: budget(method) });
    assertSane(tiny, budget(method), method);
    assertClose(tiny.targets[0].error, 0.2, 1e-9, method);
    assert.equal(tiny.reached, false, method);
    assert.equal(tiny.status, method === 'gn' ? 'stalled' : 'converged-on-step', method);
  }
});

test('arm7 from the singular zero pose reaches a full pose without hard limits', () => {
  const panda = ik.Skeleton.preset('arm7');
  const ready = [0, -Math.PI / 4, 0, -3 * Math.PI / 4, 0, Math.PI / 2, Math.PI / 4];
  const fk = panda.forward(ready);
  const target = { effector: 'flange', position: [...fk.effectors.subarray(0, 3)],
    orientation: [...fk.effectorOrientations.subarray(0, 4)] };
  for (const method of METHODS) {
    const res = panda.solve({ ...SINGLE, targets: [target], initial: new Float64Array(7), method, hardLimits: false,
      maxIterations: budget(method) });
    assertSane(res, budget(method), method);
    assert.equal(res.status, 'converged-on-residual', method);
    assert.equal(res.reached, true, method);
  }
  panda.dispose();
});

test('already-solved start: zero iterations on every preset', () => {
  for (const name of ik.presetNames) {
    const skeleton = ik.Skeleton.preset(name);
    const { lower, upper } = skeleton.limits;
    const start = skeleton.restPose.map((rest, i) =>
      (Number.isFinite(lower[i]) && Number.isFinite(upper[i]) ? (lower[i] + upper[i]) / 2 : rest));
    const fk = skeleton.forward(start);
    const position = [...fk.effectors.subarray(0, 3)];
    for (const method of METHODS) {
      const res = skeleton.solve({ ...SINGLE, targets: [{ effector: 0, position }], initial: start, method });
      assert.equal(res.status, 'converged-on-residual', `${name} ${method}`);
      assert.equal(res.iterations, 0, `${name} ${method}`);
      assert.deepEqual([...res.dofs], [...start], `${name} ${method}`);
    }
    skeleton.dispose();
  }
});

test('leastSquares: constant residual (zero Jacobian) is stationary at the start', () => {
  for (const method of METHODS) {
    for (const jacobian of ['automatic', () => [[0, 0], [0, 0]]]) {
      const res = ik.leastSquares(() => [3, -4], [1, 2], { method, jacobian });
      assertSaneLs(res, 100, method);
      assert.equal(res.status, 'converged-on-gradient', method);
      assert.equal(res.iterations, 0, method);
      assert.equal(res.cost, 25, method);
      assert.deepEqual([...res.x], [1, 2], method);
    }
  }
});

test('leastSquares: NaN at the start is a numerical failure, x unchanged', () => {
  for (const method of METHODS) {
    for (const lineSearch of [true, false]) {
      const res = ik.leastSquares(() => [NaN], [1], { method, lineSearch });
      assertSaneLs(res, 100, method);
      assert.equal(res.status, 'numerical-failure', method);
      assert.equal(res.iterations, 0, method);
      assert.deepEqual([...res.x], [1], method);
    }
  }
});

test('leastSquares: NaN after a step (r = sqrt(4 - x) + 1)', () => {
  const residuals = (x) => [Math.sqrt(4 - x[0]) + 1];
  const jacobian = (x) => [[-0.5 / Math.sqrt(4 - x[0])]];
  for (const method of METHODS) {
    for (const lineSearch of [true, false]) {
      const label = `${method} lineSearch=${lineSearch}`;
      const res = ik.leastSquares(residuals, [0], { method, lineSearch, jacobian });
      assertSaneLs(res, 100, label);
      if (method !== 'lm' && !lineSearch) {
        // The full step lands at x = 12 (NaN) and must be accepted: fail and keep the last finite x.
        assert.equal(res.status, 'numerical-failure', label);
        assert.equal(res.iterations, 1, label);
        assert.deepEqual([...res.x], [0], label);
        assert.equal(res.cost, 9, label);
        continue;
      }
      assert.equal(res.status, method === 'lm' ? 'stalled' : 'converged-on-step', label);
      assert.ok(res.x[0] <= 4 && res.x[0] > 4 - 1e-9, `${label}: x = ${res.x[0]}`);
      assert.ok(res.cost >= 1 && res.cost < 1 + 1e-4, `${label}: cost = ${res.cost}`);
    }
  }
});

test('leastSquares: minimum at infinity (r = exp(-x)) stops on the gradient at x = 17', () => {
  const residuals = (x) => [Math.exp(-x[0])];
  const jacobian = (x) => [[-Math.exp(-x[0])]];
  for (const method of METHODS) {
    const res = ik.leastSquares(residuals, [0], { method, jacobian });
    assertSaneLs(res, 100, method);
    assert.equal(res.status, 'converged-on-gradient', method);
    assert.ok(res.gradientNorm <= 1e-14, method);
    if (method !== 'lm') {
      assert.equal(res.x[0], 17, method);
      assert.equal(res.iterations, 17, method);
    }
  }
});

test('leastSquares: already-solved start takes zero iterations', () => {
  for (const method of METHODS) {
    const res = ik.leastSquares((x) => [x[0] - 1], [1], { method, jacobian: () => [[1]] });
    assert.equal(res.status, 'converged-on-residual', method);
    assert.equal(res.iterations, 0, method);
    assert.equal(res.residualEvaluations, 1, method);
    assert.deepEqual([...res.x], [1], method);
  }
});
