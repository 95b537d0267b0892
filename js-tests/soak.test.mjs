// Long-session soak through the JavaScript API: one million interactive-style solves (targets dragged
// as in the demo, each frame warm-started from the last result) over every preset. Every result must
// be finite and within limits, reachable stretches reached, unreachable ones never reported reached,
// and the wasm heap size, malloc use and stack pointer unchanged after warm-up. memory.test.mjs
// covers the single-preset basics; this is the long, mixed session. Prints the memory numbers.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import v8 from 'node:v8';
import vm from 'node:vm';

import createArticulate from '../web/src/articulate.mjs';

const ik = await createArticulate();
const TWO_PI = 2 * Math.PI;

// A garbage collector without command-line flags: --expose-gc can be switched on at run time, and a
// new context then sees `gc`. Returns null if this Node refuses.
function findGc() {
  if (typeof globalThis.gc === 'function') return globalThis.gc;
  try {
    v8.setFlagsFromString('--expose-gc');
    const gc = vm.runInNewContext('gc');
    return typeof gc === 'function' ? gc : null;
  } catch {
    return null;
  }
}
const gc = findGc();

function snapshot() {
  if (gc) gc();
  const { rss, heapUsed } = process.memoryUsage();
  return { ...ik.memory(), rss, heapUsed };
}

// Upper bound on the distance from joint `stop`'s origin to `effector`: the rigid links along the
// chain (their lengths read from the rest pose), whatever the angles.
function reachBound(sk, stop, effector) {
  const fk = sk.forward(sk.restPose);
  const jointAt = (name) => Array.from(fk.joints.subarray(3 * sk.jointNames.indexOf(name), 3 * sk.jointNames.indexOf(name) + 3));
  const e = sk.effectorIndex(effector);
  const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  let name = sk.effectors[e].joint;
  let reach = distance(Array.from(fk.effectors.subarray(3 * e, 3 * e + 3)), jointAt(name));
  while (name !== stop) {
    const parent = sk.joints.find((j) => j.name === name).parent;
    reach += distance(jointAt(name), jointAt(parent));
    name = parent;
  }
  return reach;
}

// Counters of one scenario, checked at the end so a failure reports totals.
function makeTally(sk) {
  const { lower, upper } = sk.limits;
  return {
    solves: 0, nonFinite: 0, outsideLimits: 0, reachable: 0, reachedReachable: 0, unreachable: 0,
    falselyReached: 0, beatsBound: 0, iterations: 0, ms: 0,
    check(res) {
      ++this.solves;
      this.iterations += res.totalIterations;
      let finite = Number.isFinite(res.cost);
      for (const t of res.targets) finite &&= Number.isFinite(t.error) && Number.isFinite(t.orientationError);
      let inside = true;
      for (let i = 0; i < res.dofs.length; ++i) {
        finite &&= Number.isFinite(res.dofs[i]);
        inside &&= res.dofs[i] >= lower[i] && res.dofs[i] <= upper[i];
      }
      if (!finite) ++this.nonFinite;
      if (!inside) ++this.outsideLimits;
    },
    classify(isReachable, isUnreachable, reached) {
      if (isReachable) {
        ++this.reachable;
        if (reached) ++this.reachedReachable;
      }
      if (isUnreachable) {
        ++this.unreachable;
        if (reached) ++this.falselyReached;
      }
    },
  };
}

// The two-link arm (l1 = 1, l2 = 0.8): the angle sweeps while the radius oscillates through
// [0.25, 1.95], leaving the reachable annulus 0.2 <= r <= 1.8 twice per period.
function twoLinkDrag() {
  const sk = ik.Skeleton.preset('two-link', { l1: 1, l2: 0.8 });
  const position = [0, 0];
  const initial = Float64Array.of(0.3, 0.6);
  const request = { targets: [{ effector: 'tip', position }], initial };
  const tally = makeTally(sk);
  return {
    name: 'two-link', tally,
    frame(i) {
      const radius = 1.1 + 0.85 * Math.sin((TWO_PI * i) / 15000);
      const angle = 0.011 * i;
      position[0] = radius * Math.cos(angle);
      position[1] = radius * Math.sin(angle);
      const res = sk.solve(request);
      initial.set(res.dofs);
      tally.check(res);
      // The closed-form tip of the returned angles must match the reported error.
      const t1 = res.dofs[0], t12 = res.dofs[0] + res.dofs[1];
      const error = Math.hypot(Math.cos(t1) + 0.8 * Math.cos(t12) - position[0], Math.sin(t1) + 0.8 * Math.sin(t12) - position[1]);
      const bound = Math.max(0, radius - 1.8, 0.2 - radius);
      if (Math.abs(error - res.targets[0].error) > 1e-12 || error < bound - 1e-12) ++tally.beatsBound;
      tally.classify(radius >= 0.25 && radius <= 1.78, radius > 1.8 + 1e-4, res.reached);
    },
  };
}

// The lamp with its foot pinned at the origin and the head on a Lissajous figure that swells
// periodically beyond the arm's reach.
function lampDrag() {
  const sk = ik.Skeleton.preset('lamp');
  const position = [0, 0];
  const initial = sk.restPose;
  const request = { targets: [{ effector: 'head', position }, { effector: 'foot', position: [0, 0] }], initial };
  const reach = reachBound(sk, 'base_rot', 'head');
  const tally = makeTally(sk);
  return {
    name: 'lamp', tally,
    frame(i) {
      const swell = 1 + 0.45 * Math.max(0, Math.sin((TWO_PI * i) / 20000)) ** 4;
      position[0] = swell * 1.1 * Math.sin(0.0023 * i);
      position[1] = swell * (1.05 + 0.75 * Math.sin(0.0031 * i + 0.5));
      const res = sk.solve(request);
      initial.set(res.dofs);
      tally.check(res);
      const distance = Math.hypot(position[0], position[1]);
      // The pivot slides off its pin only by the foot error.
      if (res.targets[0].error + res.targets[1].error < distance - reach - 1e-12) ++tally.beatsBound;
      tally.classify(distance >= 0.5 && distance <= 2.2, distance > reach + 1e-4, res.reached);
    },
  };
}

// The 7-DOF arm's flange on a 3D Lissajous curve around its rest position, now and then pushed well
// out of reach; two seeded restarts (used only while unreached) free it from joint limits after.
function arm7Drag() {
  const sk = ik.Skeleton.preset('arm7');
  const fk = sk.forward(sk.restPose);
  const center = Array.from(fk.effectors.subarray(0, 3));
  const shoulder = Array.from(fk.joints.subarray(3, 6));  // q1 and q2 turn about the same point
  const reach = reachBound(sk, sk.jointNames[1], 'flange');
  const position = [0, 0, 0];
  const initial = sk.restPose;
  const request = { targets: [{ effector: 'flange', position }], initial, restarts: 2 };
  const tally = makeTally(sk);
  return {
    name: 'arm7', tally,
    frame(i) {
      const near = [center[0] + 0.13 * Math.sin(0.011 * i), center[1] + 0.15 * Math.sin(0.017 * i + 1),
        center[2] + 0.09 * Math.sin(0.007 * i + 2)];
      const out = Math.max(0, Math.sin((TWO_PI * i) / 4000)) ** 16;
      const d = [near[0] - shoulder[0], near[1] - shoulder[1], near[2] - shoulder[2]];
      const length = Math.hypot(...d);
      for (let k = 0; k < 3; ++k) position[k] = near[k] + (out * 0.6 * d[k]) / length;
      const res = sk.solve(request);
      initial.set(res.dofs);
      tally.check(res);
      const distance = Math.hypot(position[0] - shoulder[0], position[1] - shoulder[1], position[2] - shoulder[2]);
      if (res.targets[0].error < distance - reach - 1e-12) ++tally.beatsBound;
      tally.classify(out < 1e-6, distance > reach + 1e-4, res.reached);
    },
  };
}

// The humanoid as the demo drags it: feet and toes pinned (weight 1000), hands dragged (weight 10),
// 30 iterations per frame. `natural`: the right hand only, with the demo's minimal change and
// example prior (1e-3 each), whose pull leaves targets ~1e-4 short: reached within a millimetre.
function humanoidDrag(natural) {
  const sk = ik.Skeleton.preset('humanoid');
  const fk = sk.forward(sk.restPose);
  const at = (name) => Array.from(fk.effectors.subarray(3 * sk.effectorIndex(name), 3 * sk.effectorIndex(name) + 3));
  const targets = ['left_foot', 'left_toes', 'right_foot', 'right_toes'].map((effector) => ({ effector, position: at(effector), weight: 1000 }));
  const right = at('right_hand'), left = at('left_hand');
  targets.push({ effector: 'right_hand', position: [...right], weight: 10 });
  if (!natural) targets.push({ effector: 'left_hand', position: [...left], weight: 10 });
  const initial = sk.restPose;
  const request = natural
    ? { targets, initial, maxIterations: 30, regularization: 1e-3, reference: sk.restPose, naturalness: { prior: 'examples', priorWeight: 1e-3 }, tolerance: 1e-3 }
    : { targets, initial, maxIterations: 30 };
  const tally = makeTally(sk);
  return {
    name: natural ? 'humanoid-natural' : 'humanoid', tally,
    frame(i) {
      const a = 0.02 * i;
      const lift = 0.5 - 0.5 * Math.cos(Math.min(1, i / 200) * Math.PI);  // ease in
      const p = targets[4].position;
      p[0] = right[0] + lift * (0.1 + 0.12 * Math.cos(a));
      p[1] = right[1] + lift * (0.45 + 0.12 * Math.sin(a));
      p[2] = right[2] + lift * 0.3;
      if (!natural) {
        const q = targets[5].position;
        q[0] = left[0] + lift * (-0.05 + 0.1 * Math.sin(1.3 * a));
        q[1] = left[1] + lift * (0.3 + 0.08 * Math.sin(2.6 * a));
        q[2] = left[2] + lift * 0.25;
      }
      const res = sk.solve(request);
      initial.set(res.dofs);
      tally.check(res);
      tally.classify(true, false, res.reached);
    },
  };
}

test('one million warm-started drag solves over every preset: finite, within limits, memory unchanged', () => {
  // Shares of the million: mostly cheap 2D solves, as in the demo's default scenes.
  const plan = [[twoLinkDrag(), 700000, 0.999], [lampDrag(), 279700, 0.99], [arm7Drag(), 12000, 0.99],
    [humanoidDrag(false), 8000, 0.99], [humanoidDrag(true), 300, 0.99]];
  const ROUNDS = 100;  // interleaved, so both memory readings see every scenario
  assert.equal(plan.reduce((sum, [, count]) => sum + count, 0), 1000000);
  const next = plan.map(() => 0);
  let before = null;
  for (let round = 0; round < ROUNDS; ++round) {
    plan.forEach(([scenario, count], s) => {
      const start = performance.now();
      for (let k = 0; k < count / ROUNDS; ++k) scenario.frame(next[s]++);
      scenario.tally.ms += performance.now() - start;
    });
    // After 200000 solves every buffer is sized, the restart machinery's too, which a scenario first
    // sizes at its first stuck frame (malloc use is steady from round 10 on).
    if (round === 19) before = snapshot();
  }
  const after = snapshot();

  for (const [scenario, count, minimumReached] of plan) {
    const t = scenario.tally;
    console.log(`soak: ${scenario.name} ${t.solves} solves in ${(t.ms / 1000).toFixed(2)} s (${((1000 * t.ms) / t.solves).toFixed(2)} us each, `
      + `${(t.iterations / t.solves).toFixed(2)} iterations), reached ${t.reachedReachable}/${t.reachable} reachable, `
      + `${t.falselyReached}/${t.unreachable} unreachable reported reached`);
    assert.equal(t.solves, count, scenario.name);
    assert.equal(t.nonFinite, 0, `${scenario.name}: non-finite results`);
    assert.equal(t.outsideLimits, 0, `${scenario.name}: results outside the limits`);
    assert.equal(t.falselyReached, 0, `${scenario.name}: unreachable targets reported reached`);
    assert.equal(t.beatsBound, 0, `${scenario.name}: errors below the geometric bound or disagreeing with the pose`);
    assert.ok(t.reachable > t.solves / 2, `${scenario.name}: only ${t.reachable} reachable frames`);
    assert.ok(t.reachedReachable >= minimumReached * t.reachable,
      `${scenario.name}: reached ${t.reachedReachable} of ${t.reachable} reachable frames`);
  }
  const mib = (bytes) => (bytes / 1048576).toFixed(2);
  console.log(`soak: wasm heapBytes before ${before.heapBytes} after ${after.heapBytes}; mallocBytes before ${before.mallocBytes} `
    + `after ${after.mallocBytes}; stackPointer before ${before.stackPointer} after ${after.stackPointer}`);
  console.log(`soak: node rss before ${mib(before.rss)} MiB after ${mib(after.rss)} MiB; heapUsed before ${mib(before.heapUsed)} MiB `
    + `after ${mib(after.heapUsed)} MiB (${gc ? 'after gc' : 'no gc available'})`);
  assert.equal(after.heapBytes, before.heapBytes);
  assert.equal(after.mallocBytes, before.mallocBytes);
  assert.equal(after.stackPointer, before.stackPointer);
});
