// Bad input: every mistake throws an Error naming the field, and the module keeps working.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { assertFieldError } from './support.mjs';

const ik = await createArticulate();
const arm = ik.Skeleton.preset('two-link');
const hop = ik.Clip.preset('lamp-hop');
const good = { targets: [{ effector: 'tip', position: [1.2, 0.4] }] };
const withTarget = (target) => ({ targets: [{ effector: 'tip', position: [1.2, 0.4], ...target }] });

// [description, call, field named by the message, optional text the message must contain]
const cases = [
  ['missing targets', () => arm.solve({}), 'targets'],
  ['position of one number', () => arm.solve(withTarget({ position: [1] })), 'targets[0].position', 'expected 2 or 3 numbers'],
  ['position with a string', () => arm.solve(withTarget({ position: [1, 'a'] })), 'targets[0].position[1]'],
  ['unknown effector', () => arm.solve(withTarget({ effector: 'hand' })), 'targets[0].effector', 'tip'],
  ['negative weight (core)', () => arm.solve(withTarget({ weight: -1 })), 'targets[0].weight'],
  ['non-number weight', () => arm.solve(withTarget({ weight: '1' })), 'targets[0].weight', 'expected a number'],
  ['non-finite position (core)', () => arm.solve(withTarget({ position: [NaN, 0] })), 'targets[0].position[0]', 'finite'],
  ['non-unit quaternion (core)', () => arm.solve(withTarget({ orientation: [1, 1, 0, 0] })), 'targets[0].orientation', 'unit'],
  ['typo in a target key', () => arm.solve(withTarget({ wieght: 2 })), 'targets[0].wieght', 'unknown option'],
  ['typo in an option key', () => arm.solve({ ...good, maxIteration: 5 }), 'options.maxIteration', 'unknown option'],
  ['unknown method', () => arm.solve({ ...good, method: 'newton' }), 'options.method', "'lm'"],
  ['unknown stop rule', () => arm.solve({ ...good, stop: 'never' }), 'options.stop'],
  ['unknown jacobian mode', () => arm.solve({ ...good, jacobian: 'magic' }), 'options.jacobian'],
  ['maxIterations 0 (core)', () => arm.solve({ ...good, maxIterations: 0 }), 'options.maxIterations', 'at least 1'],
  ['fractional maxIterations', () => arm.solve({ ...good, maxIterations: 1.5 }), 'options.maxIterations', 'integer'],
  ['step size above 10 (core)', () => arm.solve({ ...good, stepSize: 20 }), 'options.stepSize'],
  ['negative tolerance (core)', () => arm.solve({ ...good, tolerance: -1 }), 'options.tolerance'],
  ['negative restarts (core)', () => arm.solve({ ...good, restarts: -1 }), 'options.restarts'],
  ['non-boolean hardLimits', () => arm.solve({ ...good, hardLimits: 'yes' }), 'options.hardLimits'],
  ['non-boolean slideToStart', () => arm.solve({ ...good, slideToStart: 1 }), 'options.slideToStart'],
  ['initial of the wrong length', () => arm.solve({ ...good, initial: [0] }), 'initial', 'expected 2 numbers'],
  ['non-finite initial (core)', () => arm.solve({ ...good, initial: [0, Infinity] }), 'initial[1]', 'finite'],
  ['reference of the wrong length', () => arm.solve({ ...good, reference: [0, 0, 0] }), 'options.reference'],
  ['zero limit margin (core)', () => arm.solve({ ...good, naturalness: { limitMargin: 0 } }), 'options.naturalness.limitMargin'],
  ['typo in naturalness', () => arm.solve({ ...good, naturalness: { limitWieght: 1 } }), 'options.naturalness.limitWieght'],
  ["'examples' prior on a non-humanoid", () => arm.solve({ ...good, naturalness: { prior: 'examples', priorWeight: 1 } }), 'options.naturalness.prior', 'humanoid'],
  ['prior of the wrong size', () => arm.solve({ ...good, naturalness: { prior: { mean: [0], whitening: [1] } } }), 'options.naturalness.prior.mean'],
  ['bad preset option (core)', () => ik.Skeleton.preset('two-link', { l1: -1 }), 'l1', 'positive'],
  ['unknown preset option', () => ik.Skeleton.preset('two-link', { length: 1 }), 'options.length'],
  ['unknown preset (core)', () => ik.Skeleton.preset('robot'), 'preset', 'two-link'],
  ['malformed skeleton JSON (core)', () => ik.Skeleton.fromJSON('{"format": '), 'json'],
  ['skeleton JSON with a bad field (core)', () => ik.Skeleton.fromJSON(arm.toJSON().replace('"elbow"', '"shoulder"')), 'joints[1].name'],
  ['forward with too few DOFs', () => arm.forward([1]), 'dofs', 'expected 2 numbers'],
  ['jacobian of an unknown effector', () => arm.jacobian([0, 0], 'nose'), 'effector'],
  ['twoLinkIK with NaN (core)', () => ik.twoLinkIK({ l1: 1, l2: 0.8, x: NaN, y: 0 }), 'x'],
  ['twoLinkIK with a missing length', () => ik.twoLinkIK({ l1: 1, x: 1, y: 0 }), 'l2'],
  ['leastSquares without a function', () => ik.leastSquares(null, [0]), 'residuals'],
  ['leastSquares residuals change length', () => {
    let calls = 0;
    ik.leastSquares(() => (++calls === 1 ? [1, 2] : [1]), [0]);
  }, 'residuals', 'expected 2 numbers'],
  ['leastSquares bad option (core)', () => ik.leastSquares((x) => [x[0] - 1], [0], { maxIterations: 0 }), 'options.maxIterations'],
  ['leastSquares jacobian of the wrong shape', () => ik.leastSquares((x) => [x[0] - 1], [0], { jacobian: () => [1, 2] }), 'jacobian'],
  ['clip sample at a string time', () => hop.sample('1'), 't'],
  ['unknown clip (core)', () => ik.Clip.preset('dance'), 'clip'],
  ['clip for the wrong skeleton (core)', () => ik.Clip.preset('lamp-hop', arm), 'skeleton'],
];

function assertStillSolves() {
  const res = arm.solve(good);
  assert.equal(res.reached, true);
  assert.equal(res.status, 'converged-on-residual');
}

for (const [description, call, field, contains] of cases) {
  test(`bad input: ${description} -> "${field}: ..." and the next solve works`, () => {
    assertFieldError(call, field, contains);
    assertStillSolves();
  });
}

test('an error thrown by a residual function reaches the caller unchanged', () => {
  class Mine extends Error {}
  const mine = new Mine('from the callback');
  assert.throws(() => ik.leastSquares(() => { throw mine; }, [0]), (e) => e === mine);
  let calls = 0;
  assert.throws(() => ik.leastSquares((x) => { if (++calls > 2) throw mine; return [x[0] - 1]; }, [0]), (e) => e === mine);
  assertStillSolves();
});

test('repeated errors leak neither heap nor stack', () => {
  const round = () => {
    for (const [, call] of cases) assert.throws(call);
    assertStillSolves();
  };
  for (let i = 0; i < 20; ++i) round();  // warm-up: buffers reach their final sizes
  const before = ik.memory();
  for (let i = 0; i < 200; ++i) round();
  const after = ik.memory();
  assert.equal(after.heapBytes, before.heapBytes);
  assert.equal(after.stackPointer, before.stackPointer);
  // No case creates an object that survives it, so nothing waits for the garbage collector.
  assert.equal(after.mallocBytes, before.mallocBytes);
});
