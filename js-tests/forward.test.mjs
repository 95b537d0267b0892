// skeleton.forwardBuffer(): forward kinematics computed in place in wasm memory. Same bits as
// forward(q), lazily computed quaternions, rotations consistent with them, bad input rejected
// without changing the result, views that survive memory growth, no allocation per call.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { assertClose, assertFieldError } from './support.mjs';

const ik = await createArticulate();

// A pose inside the limits, different per DOF.
function somePose(skeleton, phase) {
  const { lower, upper } = skeleton.limits;
  return Float64Array.from(skeleton.restPose, (rest, k) => {
    const lo = Number.isFinite(lower[k]) ? lower[k] : rest - 1, hi = Number.isFinite(upper[k]) ? upper[k] : rest + 1;
    return lo + (0.5 + 0.4 * Math.sin(phase + 1.7 * k)) * (hi - lo);
  });
}

// The rotation matrix (column-major) of quaternion [w, x, y, z].
function matrixOf([w, x, y, z]) {
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y),
  ];
}

test('forward(q, forwardBuffer) gives the same bits as forward(q) on every preset', () => {
  for (const name of ik.presetNames) {
    const skeleton = ik.Skeleton.preset(name);
    const out = skeleton.forwardBuffer();
    for (let trial = 0; trial < 5; ++trial) {
      const q = somePose(skeleton, trial);
      const fresh = skeleton.forward(q);
      assert.equal(skeleton.forward(q, out), out);
      assert.deepEqual([...out.dofs], [...q], `${name}: dofs`);
      for (const key of ['joints', 'effectors', 'jointOrientations', 'effectorOrientations'])
        assert.deepEqual([...out[key]], [...fresh[key]], `${name}: ${key}`);
      const J = skeleton.jointNames.length, E = skeleton.effectorNames.length;
      assert.equal(out.jointRotations.length, 9 * J);
      assert.equal(out.effectorRotations.length, 9 * E);
      for (let e = 0; e < E; ++e)
        assertClose(out.effectorRotations.subarray(9 * e, 9 * e + 9),
          matrixOf(out.effectorOrientations.subarray(4 * e, 4 * e + 4)), 1e-12, `${name}: effector ${e} rotation`);
      for (let j = 0; j < J; ++j)
        assertClose(out.jointRotations.subarray(9 * j, 9 * j + 9),
          matrixOf(out.jointOrientations.subarray(4 * j, 4 * j + 4)), 1e-12, `${name}: joint ${j} rotation`);
    }
    assert.deepEqual(out.jointNames, skeleton.jointNames);
    assert.deepEqual(out.effectorNames, skeleton.effectorNames);
    assert.equal(out.skeleton, skeleton);
    out.dispose();
    skeleton.dispose();
  }
});

test('a new buffer holds the rest pose; quaternions follow the latest forward(); forward(out.dofs, out) recomputes in place', () => {
  const arm = ik.Skeleton.preset('two-link', { l1: 1, l2: 0.8 });
  const out = arm.forwardBuffer();
  const rest = arm.forward(arm.restPose);
  assert.deepEqual([...out.dofs], [...arm.restPose], 'a new buffer holds the rest pose');
  assert.deepEqual([...out.effectorOrientations], [...rest.effectorOrientations]);
  arm.forward([0.3, 0.5], out);
  assertClose(out.effectorOrientations, [Math.cos(0.4), 0, 0, Math.sin(0.4)], 1e-15, 'tip at 0.8 rad');
  arm.forward([0.1, 0.1], out);
  assertClose(out.effectorOrientations, [Math.cos(0.1), 0, 0, Math.sin(0.1)], 1e-15, 'tip at 0.2 rad');
  out.dofs[1] = 0.5;
  arm.forward(out.dofs, out);
  assertClose(out.effectors, [Math.cos(0.1) + 0.8 * Math.cos(0.6), Math.sin(0.1) + 0.8 * Math.sin(0.6), 0], 1e-15);
  assertClose(out.effectorOrientations, [Math.cos(0.3), 0, 0, Math.sin(0.3)], 1e-15, 'tip at 0.6 rad');
  out.dispose();
  arm.dispose();
});

test('bad input names the field, leaves the result unchanged and the module working', () => {
  const arm = ik.Skeleton.preset('arm7');
  const lamp = ik.Skeleton.preset('lamp');
  const out = arm.forwardBuffer();
  const q = somePose(arm, 1);
  arm.forward(q, out);
  const before = { dofs: [...out.dofs], joints: [...out.joints], effectors: [...out.effectors] };
  const bad = Float64Array.from(q);
  bad[3] = NaN;
  assertFieldError(() => arm.forward(bad, out), 'dofs[3]', 'finite');
  assertFieldError(() => arm.forward([1, 2], out), 'dofs', 'expected 7 numbers (got 2)');
  assertFieldError(() => arm.forward('q', out), 'dofs', 'expected 7 numbers');
  assertFieldError(() => lamp.forward(lamp.restPose, out), 'out', 'another skeleton');
  assert.deepEqual({ dofs: [...out.dofs], joints: [...out.joints], effectors: [...out.effectors] }, before);
  assert.deepEqual([...arm.forward(q, out).effectors], before.effectors, 'still working');
  const other = arm.forwardBuffer();
  other.dispose();
  other.dispose();
  assert.equal(other.disposed, true);
  assertFieldError(() => arm.forward(q, other), 'forwardBuffer', 'used after dispose()');
  assertFieldError(() => other.joints, 'forwardBuffer', 'used after dispose()');
  lamp.dispose();
  arm.dispose();
  assertFieldError(() => arm.forward(q, out), 'skeleton', 'used after dispose()');
  assert.deepEqual([...out.effectors], before.effectors, 'a result outlives its skeleton');
  out.dispose();
});

test('typed-array poses: a Float64Array skips the per-element checks, but a wrong length or a non-finite value is still an Error that changes nothing', () => {
  const arm = ik.Skeleton.preset('arm7');
  const out = arm.forwardBuffer();
  const q = somePose(arm, 5);
  arm.forward(q, out);
  const snapshot = () => ({ dofs: [...out.dofs], joints: [...out.joints], effectors: [...out.effectors],
    jointRotations: [...out.jointRotations], effectorRotations: [...out.effectorRotations] });
  const before = snapshot();
  assertFieldError(() => arm.forward(new Float64Array(6), out), 'dofs', 'expected 7 numbers (got 6)');
  assertFieldError(() => arm.forward(new Float64Array(8), out), 'dofs', 'expected 7 numbers (got 8)');
  for (const [k, bad] of [[0, -Infinity], [6, Infinity], [2, NaN]]) {
    const pose = Float64Array.from(q);
    pose[k] = bad;
    assertFieldError(() => arm.forward(pose, out), `dofs[${k}]`, 'must be finite');
  }
  assertFieldError(() => arm.forward(new BigInt64Array(7), out), 'dofs', 'expected 7 numbers (got a BigInt64Array of 7)');
  assert.deepEqual(snapshot(), before, 'every rejected pose left the result unchanged');
  // The other array kinds give the same bits as a Float64Array of the same values.
  const f32 = Float32Array.from(q), asDoubles = Float64Array.from(f32);
  const expected = [...arm.forward(asDoubles).effectors];
  assert.deepEqual([...arm.forward(f32, out).effectors], expected, 'Float32Array');
  assert.deepEqual([...arm.forward([...asDoubles], out).effectors], expected, 'plain array');
  assert.deepEqual([...out.dofs], [...asDoubles]);
  // A Float64Array viewing wasm memory (another buffer's DOFs) is copied before it is read.
  const other = arm.forwardBuffer();
  arm.forward(q, other);
  arm.forward(other.dofs, out);
  assert.deepEqual(snapshot(), before, 'the same pose through a view of wasm memory gives the same bits');
  other.dispose();
  out.dispose();
  arm.dispose();
});

test('jacobian() and centerOfMass() after forward(q, forwardBuffer()) match a fresh skeleton (the buffer path fills less of the shared state)', () => {
  for (const name of ['arm7', 'humanoid', 'lamp']) {
    const skeleton = ik.Skeleton.preset(name), fresh = ik.Skeleton.preset(name);
    const out = skeleton.forwardBuffer();
    const q = somePose(skeleton, 6), other = somePose(skeleton, 7);
    for (let e = 0; e < skeleton.effectorNames.length; ++e) {
      skeleton.forward(other, out);
      assert.deepEqual([...skeleton.jacobian(q, e)], [...fresh.jacobian(q, e)], `${name}: effector ${e}`);
    }
    if (skeleton.totalMass > 0) {
      skeleton.forward(other, out);
      assert.deepEqual(skeleton.centerOfMass(q), fresh.centerOfMass(q), `${name}: centre of mass`);
    }
    out.dispose();
    skeleton.dispose();
    fresh.dispose();
  }
});

test('views are remade after wasm memory grows; arrays taken before it are detached', () => {
  const arm = ik.Skeleton.preset('arm7');
  const out = arm.forwardBuffer();
  const q = somePose(arm, 2);
  arm.forward(q, out);
  const joints = [...out.joints], orientations = [...out.effectorOrientations];
  const held = out.effectors;
  const heapBefore = ik.memory().heapBytes;
  // A 15 MB document does not fit the 16 MB initial memory: the text buffer grows it (and the
  // parse fails).
  assert.throws(() => arm.poseFromJSON(' '.repeat(15 << 20)), /^Error: /);
  assert.ok(ik.memory().heapBytes > heapBefore, 'memory grew');
  assert.equal(held.length, 0, 'an array taken before the growth is detached');
  assert.deepEqual([...out.joints], joints);
  assert.deepEqual([...out.effectorOrientations], orientations);
  const fresh = arm.forward(somePose(arm, 3));
  arm.forward(somePose(arm, 3), out);
  assert.deepEqual([...out.effectors], [...fresh.effectors]);
  out.dispose();
  arm.dispose();
});

test('repeated forward() calls into a forwardBuffer allocate nothing; dispose() frees it', () => {
  const arm = ik.Skeleton.preset('humanoid');
  const q = somePose(arm, 4);
  arm.forward(q);  // sizes the skeleton's own state
  const start = ik.memory();
  const out = arm.forwardBuffer();
  for (let i = 0; i < 100; ++i) arm.forward(q, out).effectorOrientations;  // eslint-disable-line no-unused-expressions
  const before = ik.memory();
  for (let i = 0; i < 10000; ++i) {
    q[i % q.length] += 1e-6;
    arm.forward(q, out).effectorOrientations;  // eslint-disable-line no-unused-expressions
  }
  assert.deepEqual(ik.memory(), before);
  out.dispose();
  assert.equal(ik.memory().mallocBytes, start.mallocBytes, 'the buffer is freed');
  arm.dispose();
});
