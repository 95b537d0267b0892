// Solving every frame must not grow memory: 100000 solves, linear memory and malloc use unchanged
// after warm-up.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';

const ik = await createArticulate();

test('100000 two-link solves leave HEAP8.buffer.byteLength and malloc use unchanged', () => {
  const arm = ik.Skeleton.preset('two-link');
  const target = [0, 0];
  const initial = new Float64Array(2);
  const request = { targets: [{ effector: 'tip', position: target }], initial };
  let reached = 0;
  const frame = (i) => {
    // A target moving on a circle inside the workspace, warm-started from the last pose.
    target[0] = 1.2 * Math.cos(i * 0.01);
    target[1] = 1.2 * Math.sin(i * 0.01);
    const res = arm.solve(request);
    initial.set(res.dofs);
    if (res.reached) ++reached;
  };
  for (let i = 0; i < 1000; ++i) frame(i);
  const before = ik.memory();
  for (let i = 1000; i < 101000; ++i) frame(i);
  const after = ik.memory();
  assert.equal(after.heapBytes, before.heapBytes);
  assert.equal(after.mallocBytes, before.mallocBytes);
  assert.equal(after.stackPointer, before.stackPointer);
  // Warm-started along a smooth path, (almost) every frame reaches its target.
  assert.ok(reached >= 100990, `${reached} of 101000 reached`);
});

test('10000 arm7 solves and forward calls leave memory unchanged', () => {
  const arm7 = ik.Skeleton.preset('arm7');
  const rest = arm7.restPose;
  const start = arm7.forward(rest).effectors;
  const frame = (i) => {
    const position = [start[0] + 0.1 * Math.cos(i * 0.05), start[1] + 0.1 * Math.sin(i * 0.05), start[2]];
    const res = arm7.solve({ targets: [{ effector: 'flange', position }], initial: rest });
    arm7.forward(res.dofs);
    return res.reached;
  };
  for (let i = 0; i < 200; ++i) frame(i);
  const before = ik.memory();
  let reached = 0;
  for (let i = 0; i < 10000; ++i) reached += frame(i) ? 1 : 0;
  const after = ik.memory();
  assert.equal(after.heapBytes, before.heapBytes);
  assert.equal(after.mallocBytes, before.mallocBytes);
  assert.equal(reached, 10000);
});
