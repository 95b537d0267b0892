// URDF and DH through the JavaScript API: Skeleton.fromURDF(), toURDF(), urdfVisuals and
// Skeleton.fromDH(), against closed forms, the C++ URDF files and round trips; bad input names the
// element and leaves the module working.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { assertClose, assertFieldError, root } from './support.mjs';

const ik = await createArticulate();
const urdf = (name) => fs.readFileSync(path.join(root, 'native-tests', 'data', 'urdf', name), 'utf8');
const HALF_PI = Math.PI / 2;

// Deterministic pose inside the limits (unbounded DOFs within [-1, 1]).
function pose(skeleton, seed) {
  const { lower, upper } = skeleton.limits;
  let s = seed;
  const next = () => { s = (s * 1103515245 + 12345) % 2147483648; return s / 2147483648; };
  return Float64Array.from(lower, (lo, i) => {
    const a = Number.isFinite(lo) ? lo : -1, b = Number.isFinite(upper[i]) ? upper[i] : 1;
    return a + (b - a) * next();
  });
}

// 4x4 row-major helpers for an independent composition of the UR5 file's transforms.
const mul = (A, B) => A.map((row) => [0, 1, 2, 3].map((c) => row.reduce((s, v, k) => s + v * B[k][c], 0)));
const trans = (x, y, z) => [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]];
const rotX = (t) => [[1, 0, 0, 0], [0, Math.cos(t), -Math.sin(t), 0], [0, Math.sin(t), Math.cos(t), 0], [0, 0, 0, 1]];
const rotZ = (t) => [[Math.cos(t), -Math.sin(t), 0, 0], [Math.sin(t), Math.cos(t), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
// UR5 joint origins: xyz then roll (only roll is used in the file), axes all z.
const UR5 = [[0, 0, 0, 0], [0, 0, 0.089159, HALF_PI], [-0.425, 0, 0, 0], [-0.39225, 0, 0, 0], [0, 0, 0.10915, HALF_PI],
  [0, 0, 0.09465, -HALF_PI]];

test('fromURDF: UR5 flange matches an independent composition of the file', () => {
  const arm = ik.Skeleton.fromURDF(urdf('ur5.urdf'));
  assert.equal(arm.name, 'ur5');
  assert.deepEqual(arm.dofNames, ['shoulder_pan_joint', 'shoulder_lift_joint', 'elbow_joint', 'wrist_1_joint',
    'wrist_2_joint', 'wrist_3_joint']);
  assert.equal(arm.effectorNames.length, 8);
  for (let seed = 1; seed <= 5; ++seed) {
    const q = pose(arm, seed);
    let T = trans(0, 0, 0);
    UR5.forEach(([x, y, z, roll], i) => { T = mul(mul(mul(T, trans(x, y, z)), rotX(roll)), rotZ(q[i])); });
    T = mul(T, trans(0, 0, 0.0823));
    const f = arm.forward(q);
    const e = arm.effectorIndex('flange');
    assertClose(Array.from(f.effectors.slice(3 * e, 3 * e + 3)), [T[0][3], T[1][3], T[2][3]], 1e-12, 'flange');
  }
  arm.dispose();
});

test('fromURDF: Panda with a mimic finger, visuals and safety limits', () => {
  const text = urdf('panda.urdf');
  const arm = ik.Skeleton.fromURDF(text);
  assert.equal(arm.dofCount, 8);
  assert.equal(arm.joints.find((j) => j.name === 'panda_finger_joint2').dofCount, 0, 'a mimic joint owns no DOF');
  const q = pose(arm, 3);
  const f = arm.forward(q);
  // The fingers move apart symmetrically: the right one mimics the left along -y of the hand.
  const l = arm.effectorIndex('panda_leftfinger'), r = arm.effectorIndex('panda_rightfinger'), h = arm.effectorIndex('panda_hand');
  const gap = Math.hypot(...[0, 1, 2].map((k) => f.effectors[3 * l + k] - f.effectors[3 * r + k]));
  assertClose(gap, 2 * q[7], 1e-12, 'finger gap');
  const mid = [0, 1, 2].map((k) => (f.effectors[3 * l + k] + f.effectors[3 * r + k]) / 2 - f.effectors[3 * h + k]);
  assertClose(Math.hypot(...mid), 0.0584, 1e-12, 'finger midpoint');
  assert.equal(arm.urdfVisuals.length, 4);
  assert.deepEqual(arm.urdfVisuals[1], { link: 'panda_hand', shape: 'box', size: [0.05, 0.2, 0.06], mesh: '',
    origin: { translation: [0, 0, 0], rotation: [1, 0, 0, 0] } });
  assert.equal(ik.Skeleton.fromURDF(text, { useSafetyLimits: true }).limits.upper[0], 2.8);
  assert.deepEqual(ik.Skeleton.preset('two-link').urdfVisuals, []);
});

test('toURDF round trip gives bit-identical forward kinematics', () => {
  for (const file of ['ur5.urdf', 'panda.urdf', 'torso.urdf', 'mobile_base.urdf']) {
    const first = ik.Skeleton.fromURDF(urdf(file));
    const second = ik.Skeleton.fromURDF(first.toURDF());
    assert.deepEqual(second.dofNames, first.dofNames, file);
    const q = pose(first, 11);
    const a = first.forward(q), b = second.forward(q);
    first.effectorNames.forEach((name, i) => {
      const j = second.effectorIndex(name);
      assert.deepEqual(Array.from(b.effectors.slice(3 * j, 3 * j + 3)), Array.from(a.effectors.slice(3 * i, 3 * i + 3)), `${file} ${name}`);
    });
  }
});

test('pose IK on the URDF arms reaches random reachable poses', () => {
  for (const [file, tip] of [['ur5.urdf', 'flange'], ['panda.urdf', 'panda_hand']]) {
    const arm = ik.Skeleton.fromURDF(urdf(file));
    const { lower, upper } = arm.limits;
    const mid = Float64Array.from(lower, (lo, i) => (lo + upper[i]) / 2);
    const e = arm.effectorIndex(tip);
    let reached = 0;
    const trials = 100;
    for (let t = 0; t < trials; ++t) {
      const f = arm.forward(pose(arm, 100 + t));
      const target = { effector: tip, position: f.effectors.slice(3 * e, 3 * e + 3),
        orientation: f.effectorOrientations.slice(4 * e, 4 * e + 4) };
      const result = arm.solve({ targets: [target], initial: mid, restarts: 25, maxIterations: 30 });
      if (!result.reached) continue;
      ++reached;
      const g = arm.forward(result.dofs);
      const error = Math.hypot(...[0, 1, 2].map((k) => g.effectors[3 * e + k] - target.position[k]));
      assert.ok(error < 2e-5, `${file}: reached but ${error} m away`);
    }
    assert.ok(reached >= 0.99 * trials, `${file}: ${reached}/${trials}`);
  }
});

test('a robot of fixed joints only loads and solves: its targets are reported, nothing moves', () => {
  const statue = ik.Skeleton.fromURDF(`<robot name="statue"><link name="base"/><link name="tip"/>
    <joint name="mount" type="fixed"><parent link="base"/><child link="tip"/><origin xyz="0 0 1"/></joint></robot>`);
  assert.equal(statue.dofCount, 0);
  const here = statue.solve({ targets: [{ effector: 'tip', position: [0, 0, 1] }] });
  assert.equal(here.reached, true);
  assert.equal(here.reason, 'converged-on-residual');
  const away = statue.solve({ targets: [{ effector: 'tip', position: [0, 0.5, 1] }] });
  assert.equal(away.reached, false);
  assert.equal(away.reason, 'converged-on-gradient');
  assert.equal(away.dofs.length, 0);
  assert.equal(away.targets[0].positionError, 0.5);
  assert.equal(away.cost, 0.25);
  statue.dispose();
});

test('fromDH: UR5 (standard) and Panda (modified) match their URDF files to 1e-12', () => {
  const t = 2 * Math.PI;
  const ur5 = ik.Skeleton.fromDH([
    { d: 0.089159, alpha: HALF_PI, lower: -t, upper: t }, { a: -0.425, lower: -t, upper: t },
    { a: -0.39225, lower: -Math.PI, upper: Math.PI }, { d: 0.10915, alpha: HALF_PI, lower: -t, upper: t },
    { d: 0.09465, alpha: -HALF_PI, lower: -t, upper: t }, { d: 0.0823, lower: -t, upper: t }]);
  const panda = ik.Skeleton.fromDH([
    { d: 0.333 }, { alpha: -HALF_PI }, { alpha: HALF_PI, d: 0.316 }, { a: 0.0825, alpha: HALF_PI, lower: -3.0718, upper: -0.0698 },
    { a: -0.0825, alpha: -HALF_PI, d: 0.384 }, { alpha: HALF_PI }, { a: 0.088, alpha: HALF_PI, name: 'wrist' }],
  { convention: 'modified', tool: { translation: [0, 0, 0.107] } });
  assert.equal(panda.dofNames[6], 'wrist');
  assert.equal(panda.limits.upper[3], -0.0698);
  for (const [dh, file, link] of [[ur5, 'ur5.urdf', 'flange'], [panda, 'panda.urdf', 'panda_link8']]) {
    const robot = ik.Skeleton.fromURDF(urdf(file));
    for (let seed = 1; seed <= 5; ++seed) {
      const q = pose(dh, seed).map((v) => Math.max(-2.8, Math.min(v, 2.8)));
      const full = robot.restPose;
      full.set(q);
      const a = dh.forward(q), b = robot.forward(full);
      const i = dh.effectorIndex('flange'), j = robot.effectorIndex(link);
      assertClose(Array.from(a.effectors.slice(3 * i, 3 * i + 3)), Array.from(b.effectors.slice(3 * j, 3 * j + 3)), 1e-12, file);
      assertClose(Array.from(a.effectorOrientations.slice(4 * i, 4 * i + 4)).map((v, k, all) => v * Math.sign(all[0])),
        Array.from(b.effectorOrientations.slice(4 * j, 4 * j + 4)).map((v, k, all) => v * Math.sign(all[0])), 1e-12, file);
    }
  }
});

test('bad URDF and DH input names the element and the module keeps working', () => {
  const two = '<link name="a"/><link name="b"/>';
  assertFieldError(() => ik.Skeleton.fromURDF('<robot><link name="a"></robot>'), 'xml', 'line 1');
  assertFieldError(() => ik.Skeleton.fromURDF('<robot/>'), 'robot', 'no <link>');
  assertFieldError(() => ik.Skeleton.fromURDF(`<robot>${two}<joint name="j" type="revolute"><parent link="a"/><child link="b"/>`
    + '<limit lower="2" upper="1"/></joint></robot>'), 'robot/joint[1]/limit@lower', 'above');
  assertFieldError(() => ik.Skeleton.fromURDF(`<robot>${two}<joint name="j" type="revolute"><parent link="a"/><child link="b"/>`
    + '<limit lower="-1" upper="1"/><mimic joint="j"/></joint></robot>'), 'robot/joint[1]/mimic@joint', 'itself');
  assertFieldError(() => ik.Skeleton.fromURDF(42), 'urdf', 'expected a string');
  assertFieldError(() => ik.Skeleton.fromURDF('<robot/>', { safety: true }), 'options.safety', 'unknown option');
  assertFieldError(() => ik.Skeleton.fromDH([{ a: 'x' }]), 'rows[0].a', 'expected a number');
  assertFieldError(() => ik.Skeleton.fromDH([{ lower: 1, upper: 0 }]), 'rows[0].lower', 'above');
  assertFieldError(() => ik.Skeleton.fromDH([{ type: 'screw' }]), 'rows[0].type');
  assertFieldError(() => ik.Skeleton.fromDH([], { convention: 'craig' }), 'options.convention');
  assertFieldError(() => ik.Skeleton.fromDH([]), 'rows', 'at least one row');
  assertFieldError(() => ik.Skeleton.preset('humanoid').toURDF(), 'joints[1].type', 'ball');
  const arm = ik.Skeleton.fromURDF(urdf('ur5.urdf'));
  assert.equal(arm.dofCount, 6);
});
