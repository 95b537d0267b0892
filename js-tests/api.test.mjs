// The JavaScript API against closed forms and the core's documented behaviour.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { assertClose } from './support.mjs';

const ik = await createArticulate();
const l1 = 1, l2 = 0.8;
const arm = ik.Skeleton.preset('two-link', { l1, l2 });
const tipOf = (t1, t2) => [l1 * Math.cos(t1) + l2 * Math.cos(t1 + t2), l1 * Math.sin(t1) + l2 * Math.sin(t1 + t2)];

test('two-link skeleton metadata', () => {
  assert.equal(arm.name, 'two-link');
  assert.equal(arm.dofCount, 2);
  assert.deepEqual([...arm.dofNames], ['theta1', 'theta2']);
  assert.deepEqual([...arm.effectorNames], ['tip']);
  assert.deepEqual([...arm.jointNames], ['shoulder', 'elbow']);
  assert.equal(arm.dimension, 2);
  assert.deepEqual([...arm.limits.lower], [-Infinity, -Infinity]);
  assert.deepEqual([...arm.limits.upper], [Infinity, Infinity]);
  assert.deepEqual([...arm.restPose], [0, 0]);
  assert.equal(arm.joints[1].parent, 'shoulder');
  assert.equal(arm.joints[1].type, 'planar-revolute');
});

test('two-link forward kinematics equals the closed form', () => {
  for (const [t1, t2] of [[0.3, 0.5], [-1.2, 2.9], [3, -3]]) {
    const fk = arm.forward(Float64Array.of(t1, t2));
    assertClose(fk.effectors, [...tipOf(t1, t2), 0], 1e-15, 'tip');
    assertClose(fk.joints, [0, 0, 0, l1 * Math.cos(t1), l1 * Math.sin(t1), 0], 1e-15, 'joints');
    // Orientation of the tip frame: a rotation by t1 + t2 about z.
    assertClose(Math.abs(fk.effectorOrientations[0]), Math.abs(Math.cos((t1 + t2) / 2)), 1e-15, 'qw');
    assert.equal(fk.jointOrientations.length, 8);
    assert.equal(fk.effectorNames, arm.effectorNames);
  }
});

test('jacobian equals the closed form and is row-major 6 x n', () => {
  const [t1, t2] = [0.4, -0.9];
  const J = arm.jacobian([t1, t2], 'tip');
  const s1 = Math.sin(t1), c1 = Math.cos(t1), s12 = Math.sin(t1 + t2), c12 = Math.cos(t1 + t2);
  assertClose(J, [-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12, 0, 0, 0, 0, 0, 0, 1, 1], 1e-15);
  assert.deepEqual([...arm.jacobian([t1, t2], 0)], [...J]);
});

test('twoLinkIK: both solutions round-trip through forward kinematics', () => {
  const r = ik.twoLinkIK({ l1, l2, x: 1.2, y: 0.4 });
  assert.equal(r.reachable, true);
  assert.equal(r.case, 'two-solutions');
  assert.equal(r.solutions.length, 2);
  assert.ok(r.solutions[0][1] > 0 && r.solutions[1][1] < 0, 'elbow-down first');
  for (const [t1, t2] of r.solutions) {
    assertClose(tipOf(t1, t2), [1.2, 0.4], 1e-14, 'closed form tip');
    assertClose(arm.forward([t1, t2]).effectors.subarray(0, 2), [1.2, 0.4], 1e-14, 'wasm tip');
  }
  assertClose(r.closest.tip, [1.2, 0.4], 1e-14);
});

test('twoLinkIK: unreachable and boundary cases', () => {
  const far = ik.twoLinkIK({ l1, l2, x: 3, y: 4 });
  assert.equal(far.reachable, false);
  assert.equal(far.case, 'unreachable');
  assert.equal(far.solutions.length, 0);
  assertClose(far.distance, 5 - 1.8, 1e-14);
  assertClose(far.closest.tip, [1.8 * 0.6, 1.8 * 0.8], 1e-14);
  assert.equal(ik.twoLinkIK({ l1, l2, x: 1.8, y: 0 }).case, 'one-solution');
  assert.equal(ik.twoLinkIK({ l1: 1, l2: 1, x: 0, y: 0 }).case, 'infinitely-many');
});

for (const method of ['lm', 'gn', 'sd']) {
  test(`solve reaches a reachable target with method ${method}`, () => {
    const target = [1.2, 0.4];
    const res = arm.solve({ targets: [{ effector: 'tip', position: target }], initial: [0.3, 0.5], method,
      maxIterations: 500 });
    assert.equal(res.reached, true, res.status);
    assert.equal(res.status, 'converged-on-residual');
    assert.ok(res.dofs instanceof Float64Array);
    assertClose(tipOf(res.dofs[0], res.dofs[1]), target, 1e-5, 'tip');
    assert.ok(res.targets[0].error <= 1e-5);
    assert.ok(Math.abs(res.targets[0].error - Math.hypot(...tipOf(...res.dofs).map((v, i) => v - target[i]))) < 1e-12);
    assert.ok(res.iterations >= 1 && res.cost < 1e-10);
    assert.equal(res.redundant, false);
  });
}

test('solve: an unreachable target is not reached; the arm points at it', () => {
  const res = arm.solve({ targets: [{ effector: 'tip', position: [2.5, 1.0] }] });
  assert.equal(res.reached, false);
  assert.equal(res.targets[0].reached, false);
  assert.equal(res.converged, true);
  assertClose(res.targets[0].error, Math.hypot(2.5, 1) - 1.8, 1e-6);
  const tip = tipOf(res.dofs[0], res.dofs[1]);
  assertClose(Math.atan2(tip[1], tip[0]), Math.atan2(1, 2.5), 1e-6, 'direction');
});

test('solve: 2D orientation target as an angle, with history', () => {
  const lamp = ik.Skeleton.preset('lamp');
  const res = lamp.solve({
    targets: [{ effector: 'head', position: [1.0, 1.2], orientation: -0.3 }, { effector: 'foot', position: [0, 0] }],
    history: true,
  });
  assert.equal(res.reached, true, res.status);
  assert.equal(res.redundant, true);  // 6 DOFs, 5 constraints (2 + 1 + 2)
  assert.equal(res.constraintCount, 5);
  const fk = lamp.forward(res.dofs);
  const head = lamp.effectorIndex('head');
  assertClose(fk.effectors.subarray(3 * head, 3 * head + 2), [1.0, 1.2], 1e-5);
  const [w, , , z] = fk.effectorOrientations.subarray(4 * head, 4 * head + 4);
  assertClose(2 * Math.atan2(z, w), -0.3, 1e-5, 'angle');
  assert.equal(res.history.length, res.iterations);
  assert.equal(res.history.at(-1).cost, res.cost);
  assert.ok(res.history.at(-1).x instanceof Float64Array);
  assert.deepEqual([...res.history.at(-1).x], [...res.dofs]);
});

test('solve: arm7 position and quaternion target, redundancy, limits respected', () => {
  const arm7 = ik.Skeleton.preset('arm7');
  const { lower, upper } = arm7.limits;
  const h = Math.SQRT1_2;
  const res = arm7.solve({ targets: [{ effector: 'flange', position: [0.4, 0.2, 0.5], orientation: [0, h, h, 0] }],
    restarts: 5 });
  assert.equal(res.reached, true, res.status);
  assert.equal(res.redundant, true);  // 7 DOFs, 6 constraints
  for (let i = 0; i < 7; ++i) assert.ok(res.dofs[i] >= lower[i] && res.dofs[i] <= upper[i]);
  assert.ok(res.targets[0].orientationError <= 1e-5);
  assertClose(arm7.forward(res.dofs).effectors, [0.4, 0.2, 0.5], 1e-5);
});

test('solve: regularization keeps a redundant solve near the reference', () => {
  const arm7 = ik.Skeleton.preset('arm7');
  const reference = arm7.restPose;
  const start = arm7.forward(reference).effectors;
  const target = [start[0] + 0.05, start[1], start[2]];
  const plain = arm7.solve({ targets: [{ effector: 'flange', position: target }], initial: reference });
  const near = arm7.solve({ targets: [{ effector: 'flange', position: target }], initial: reference, reference,
    regularization: 1e-3, tolerance: 1e-3 });
  const dist = (q) => Math.hypot(...q.map((v, i) => v - reference[i]));
  assert.ok(dist(near.dofs) <= dist(plain.dofs) + 1e-9);
  assert.ok(near.targets[0].error < 1e-2);
});

test('solve: humanoid with the built-in example prior and a fitted prior', () => {
  const human = ik.Skeleton.preset('humanoid', { height: 1.8 });
  assert.equal(human.dofCount, 53);
  const rest = human.restPose;
  const request = (prior) => ({
    targets: [{ effector: 'right_hand', position: [-0.3, 1.3, 0.35] }],
    naturalness: { prior, priorWeight: 1e-3, limitWeight: 1 },
    tolerance: 1e-3, maxIterations: 200,
  });
  const withExamples = human.solve(request('examples'));
  assert.ok(withExamples.targets[0].error < 0.05, String(withExamples.targets[0].error));
  const prior = human.fitPrior([rest, withExamples.dofs], { varianceFloor: 0.05 });
  assert.equal(prior.mean.length, 53);
  assert.equal(prior.whitening.length, 53 * 53);
  assertClose(prior.mean[5], (rest[5] + withExamples.dofs[5]) / 2, 1e-15);
  const withFitted = human.solve(request(prior));
  assert.ok(withFitted.targets[0].error < 0.05);
});

test('Skeleton JSON and pose JSON round trips', () => {
  const lamp = ik.Skeleton.preset('lamp', { l0: 0.3, l1: 1.1, l2: 0.9, p0: [0.25, -0.1] });
  const copy = ik.Skeleton.fromJSON(lamp.toJSON());
  assert.equal(copy.toJSON(), lamp.toJSON());
  assert.deepEqual([...copy.dofNames], [...lamp.dofNames]);
  const q = Float64Array.of(0.1, 0.2, 0.3, 0.4, 0.5, -0.6);
  assert.deepEqual([...copy.forward(q).effectors], [...lamp.forward(q).effectors]);
  assert.deepEqual([...lamp.poseFromJSON(lamp.poseToJSON(q))], [...q]);
  assertClose(lamp.forward(lamp.restPose).effectors.subarray(3, 5), [0, 0], 0, 'foot at the origin');
});

test('leastSquares solves 3x+2y=5, 4x-5y=6 exactly', () => {
  for (const method of ['lm', 'gn']) {
    const res = ik.leastSquares((x) => [3 * x[0] + 2 * x[1] - 5, 4 * x[0] - 5 * x[1] - 6], [0, 0], { method });
    assertClose(res.x, [37 / 23, 2 / 23], 1e-10, method);
    assert.equal(res.converged, true);
    assert.ok(res.cost < 1e-20);
  }
});

test('leastSquares with an analytic Jacobian, bounds, history and stop rules', () => {
  const rosen = (x) => [10 * (x[1] - x[0] * x[0]), 1 - x[0]];
  const jac = (x) => [[-20 * x[0], 10], [-1, 0]];
  const res = ik.leastSquares(rosen, [-1.2, 1], { jacobian: jac, history: true, maxIterations: 200 });
  assertClose(res.x, [1, 1], 1e-8);
  assert.equal(res.history.length, res.iterations);
  const flat = ik.leastSquares(rosen, [-1.2, 1], { jacobian: (x) => [-20 * x[0], 10, -1, 0], maxIterations: 200 });
  assert.deepEqual([...flat.x], [...res.x]);
  const boxed = ik.leastSquares(rosen, [-1.2, 1], { lower: [-2, -2], upper: [0.5, 2], maxIterations: 200 });
  assert.ok(boxed.x[0] <= 0.5);
  assertClose(boxed.x[0], 0.5, 1e-6, 'pinned at the bound');
  const fixed = ik.leastSquares(rosen, [-1.2, 1], { stop: 'iterations', maxIterations: 3, method: 'sd' });
  assert.equal(fixed.iterations, 3);
  assert.equal(fixed.status, 'iteration-limit');
});

test('leastSquares: a residual function returning null rejects the point', () => {
  // sqrt(x) - 2 = 0 only exists for x >= 0; the solver backs off from negative trial points.
  const res = ik.leastSquares((x) => (x[0] < 0 ? null : [Math.sqrt(x[0]) - 2]), [9]);
  assertClose(res.x, [4], 1e-8);
});

test('Clip presets: sampling at key times returns the keys; clamping; JSON round trip', () => {
  const hop = ik.Clip.preset('lamp-hop');
  assert.equal(hop.name, 'lamp-hop');
  assert.deepEqual([...hop.dofNames], ['x', 'y', 'theta0', 'theta1', 'theta2', 'theta3']);
  assertClose(hop.duration, 1.8, 1e-15);
  assert.equal(hop.loop, false);
  const keys = hop.keys;
  assert.equal(keys.length, hop.keyCount);
  for (const key of keys) assert.deepEqual([...hop.sample(key.time)], [...key.values]);
  assert.deepEqual([...hop.sample(-5)], [...keys[0].values]);
  assert.deepEqual([...hop.sample(99)], [...keys.at(-1).values]);
  assertClose(keys.at(-1).values[0] - keys[0].values[0], 1, 1e-12, 'hop length');
  // Between keys, monotone cubic stays within the neighbouring keys.
  const mid = hop.sample((keys[1].time + keys[2].time) / 2);
  for (let i = 0; i < 6; ++i)
    assert.ok(mid[i] >= Math.min(keys[1].values[i], keys[2].values[i]) - 1e-12 &&
              mid[i] <= Math.max(keys[1].values[i], keys[2].values[i]) + 1e-12);
  const lamp = ik.Skeleton.preset('lamp');
  const copy = ik.Clip.fromJSON(hop.toJSON(), lamp);
  assert.deepEqual([...copy.sample(0.77)], [...hop.sample(0.77)]);

  const wave = ik.Clip.preset('arm-motion', arm);
  assert.equal(wave.loop, true);
  assertClose(wave.sample(0.3), wave.sample(0.3 + wave.duration), 1e-12, 'loop period');
  assert.deepEqual([...ik.presetNames], ['two-link', 'lamp', 'arm7', 'humanoid']);
  assert.deepEqual([...ik.clipNames], ['lamp-hop', 'arm-motion']);
});

test('dispose frees the C++ object; later use throws; FinalizationRegistry is only a safety net', () => {
  const before = ik.memory().mallocBytes;
  const tmp = ik.Skeleton.preset('humanoid');
  assert.ok(ik.memory().mallocBytes > before);
  tmp.dispose();
  tmp.dispose();
  assert.equal(tmp.disposed, true);
  assert.equal(ik.memory().mallocBytes, before);
  assert.throws(() => tmp.forward(tmp.restPose), /^Error: skeleton: used after dispose\(\)/);
  const clip = ik.Clip.preset('lamp-hop');
  clip.dispose();
  assert.throws(() => clip.sample(0), /clip: used after dispose/);
});
