// What a caller gets with default options, through the JavaScript API: random reachable poses of
// arms built from published parameters, a drag of the lamp's head along a line and a circle, and
// the human with the demo's soft terms. The native tests (drag_tracking_test.cpp,
// work_counts_test.cpp) cover the same on longer runs.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';

const ik = await createArticulate();
const robot = (name) => ik.Skeleton.fromJSON(readFileSync(new URL(`../data/robots/${name}.json`, import.meta.url), 'utf8'));

// Same portable [0, 1) sequence on every platform (a 32-bit LCG is plenty for test inputs).
function random(seed) {
  let state = seed >>> 0;
  return () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 32;
  };
}

for (const name of ['ur5', 'iiwa14']) {
  test(`${name}: default options reach random poses from the rest pose, within limits`, () => {
    const arm = robot(name);
    const next = random(name.length);
    const q = new Float64Array(arm.dofCount);
    const { lower, upper } = arm.limits;
    let reached = 0;
    const count = 150;
    for (let k = 0; k < count; ++k) {
      for (let i = 0; i < q.length; ++i) q[i] = lower[i] + next() * (upper[i] - lower[i]);
      const fk = arm.forward(q);
      const res = arm.solve({ targets: [{ effector: 'flange', position: fk.effectors.subarray(0, 3),
        orientation: fk.effectorOrientations.subarray(0, 4) }] });
      for (let i = 0; i < q.length; ++i) {
        assert.ok(res.dofs[i] >= lower[i] && res.dofs[i] <= upper[i], `${name} case ${k} dof ${i}`);
      }
      if (res.reached) ++reached;
    }
    assert.ok(reached >= count - 1, `${name}: reached ${reached} of ${count}`);
  });
}

test('lamp: a drag along a line and around a circle never leaves a frame unreached or jumps', () => {
  const lamp = ik.Skeleton.preset('lamp');
  const rest = lamp.restPose;
  const fk = lamp.forward(rest);
  const at = (name) => { const e = lamp.effectorIndex(name); return [fk.effectors[3 * e], fk.effectors[3 * e + 1]]; };
  const head = at('head');
  const pins = [{ effector: 'foot', position: at('foot'), weight: 1000 }, { effector: 'base_top', position: at('base_top'), weight: 1000 }];
  const center = [1.0, 1.0], radius = 0.6;
  const path = [];
  for (let i = 0; i <= 120; ++i) path.push([head[0] + (center[0] + radius - head[0]) * i / 120, head[1] + (center[1] - head[1]) * i / 120]);
  for (let i = 1; i <= 960; ++i) path.push([center[0] + radius * Math.cos(2 * Math.PI * i / 480), center[1] + radius * Math.sin(2 * Math.PI * i / 480)]);
  let dofs = rest, unreached = 0, largest = 0;
  for (const point of path) {
    const res = lamp.solve({ targets: [{ effector: 'head', position: point }, ...pins], initial: dofs });
    if (!res.reached) ++unreached;
    for (let i = 0; i < dofs.length; ++i) largest = Math.max(largest, Math.abs(res.dofs[i] - dofs[i]));
    dofs = res.dofs;
  }
  assert.equal(unreached, 0);
  assert.ok(largest < 0.5, `largest step ${largest} rad`);
});

test('human with the demo\'s soft terms: solves stop at their minimum, not at the iteration cap', () => {
  const body = ik.Skeleton.preset('humanoid');
  const rest = body.restPose;
  const fk = body.forward(rest);
  const at = (name) => { const e = body.effectorIndex(name); return Array.from(fk.effectors.subarray(3 * e, 3 * e + 3)); };
  const hand = at('right_hand');
  const pins = ['left_foot', 'right_foot', 'left_toes', 'right_toes'].map((effector) => ({ effector, position: at(effector), weight: 1000 }));
  let dofs = rest, iterations = 0, worstPin = 0;
  const frames = 100;
  for (let k = 0; k < frames; ++k) {
    const phase = 2 * Math.PI * k / frames;
    const target = [hand[0] - 0.25 * Math.sin(phase), hand[1] + 0.35 * (1 - Math.cos(phase)), hand[2] + 0.3 * Math.sin(phase)];
    const res = body.solve({ targets: [{ effector: 'right_hand', position: target, weight: 10 }, ...pins], initial: dofs,
      maxIterations: 30, regularization: 1e-3, reference: rest, naturalness: { prior: 'examples', priorWeight: 1e-3 } });
    assert.notEqual(res.reason, 'iteration-limit', `frame ${k}`);
    iterations += res.iterations;
    for (const t of res.targets.slice(1)) worstPin = Math.max(worstPin, t.positionError);
    assert.ok(res.targets[0].positionError < 2e-3, `frame ${k}: hand ${res.targets[0].positionError} m off`);
    dofs = res.dofs;
  }
  assert.ok(iterations / frames < 10, `${iterations / frames} iterations per frame`);
  assert.ok(worstPin < 1e-4, `pins slip ${worstPin} m`);
});
