// maxSeconds through the JavaScript API: a wall-clock budget that ends solve() and leastSquares()
// with status 'time-limit' after at least one iteration, stops restarts, and changes nothing when
// it is Infinity (the default).
import assert from 'node:assert/strict';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { assertFieldError } from './support.mjs';

const ik = await createArticulate();
const arm = ik.Skeleton.preset('two-link', { l1: 1, l2: 0.8 });
// Unreachable but not ruled out before trying (a reachable position with an orientation the two
// links cannot take there), so without a budget every restart runs.
const far = [{ effector: 'tip', position: [1.2, 0.4], orientation: 2.5 }];

test("statusNames includes 'time-limit'", () => {
  assert.ok(ik.statusNames.includes('time-limit'));
  assert.equal(new Set(ik.statusNames).size, ik.statusNames.length);
});

test('solve: a spent budget stops after one iteration and skips the restarts', () => {
  assert.equal(arm.solve({ targets: far, restarts: 50 }).attempts, 51);
  const res = arm.solve({ targets: far, restarts: 50, maxSeconds: 1e-300 });
  assert.equal(res.status, 'time-limit');
  assert.equal(res.converged, false);
  assert.equal(res.attempts, 1);
  assert.equal(res.iterations, 1);
  for (const v of res.dofs) assert.ok(Number.isFinite(v));
});

test('solve: Infinity and huge budgets give the very same result as none', () => {
  const arm7 = ik.Skeleton.preset('arm7');
  const request = { targets: [{ effector: 'flange', position: [0.4, 0.2, 0.5] }], restarts: 3 };
  const reference = arm7.solve(request);
  for (const maxSeconds of [Infinity, 1e300]) {
    const res = arm7.solve({ ...request, maxSeconds });
    assert.deepEqual([...res.dofs], [...reference.dofs]);
    assert.equal(res.status, reference.status);
    assert.equal(res.totalIterations, reference.totalIterations);
  }
  arm7.dispose();
});

test('leastSquares: a slow residual function is stopped by the clock', () => {
  const slow = (x) => {
    const until = performance.now() + 2;
    while (performance.now() < until) { /* 2 ms per evaluation */ }
    return [x[0] - 3];
  };
  const res = ik.leastSquares(slow, [0], {
    method: 'sd', stepSize: 1e-3, lineSearch: false, stop: 'iterations', maxIterations: 100000, maxSeconds: 0.05,
  });
  assert.equal(res.status, 'time-limit');
  assert.ok(res.iterations >= 1 && res.iterations <= 26, `${res.iterations} iterations`);
  assert.ok(Math.abs(res.x[0] - 3 * (1 - (1 - 1e-3) ** res.iterations)) < 1e-12);
});

test('maxSeconds must be a positive number', () => {
  for (const bad of [0, -1, NaN, -Infinity]) {
    assertFieldError(() => arm.solve({ targets: far, maxSeconds: bad }), 'options.maxSeconds');
    assertFieldError(() => ik.leastSquares((x) => [x[0]], [1], { maxSeconds: bad }), 'options.maxSeconds');
  }
  assertFieldError(() => arm.solve({ targets: far, maxSeconds: '1' }), 'options.maxSeconds');
  assert.equal(arm.solve({ targets: [{ effector: 'tip', position: [1.2, 0.4] }] }).reached, true);
});
