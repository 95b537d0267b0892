// robot/model.mjs — the "Robot (URDF)" scene's model, no DOM: the built-in URDF (a Panda-type
// 7-DOF arm with a two-finger gripper, the second finger a mimic joint), a robot read with
// Skeleton.fromURDF(), the tool link chosen to drag, its pose target (position and orientation),
// the solve (default options, warm-started from the current pose) and joint-limit fractions.
// URDF is z-up, in meters and radians.
import { limitFraction } from '../../gizmo.mjs';
import { angleBetween } from '../../quat.mjs';

const HALF_PI = '1.5707963267948966';
/** Panda joint rows: name, parent link, child link, origin xyz, origin rpy, lower, upper (rad). */
const PANDA_JOINTS = [
  ['joint1', 'link0', 'link1', '0 0 0.333', '0 0 0', -2.8973, 2.8973],
  ['joint2', 'link1', 'link2', '0 0 0', `-${HALF_PI} 0 0`, -1.7628, 1.7628],
  ['joint3', 'link2', 'link3', '0 -0.316 0', `${HALF_PI} 0 0`, -2.8973, 2.8973],
  ['joint4', 'link3', 'link4', '0.0825 0 0', `${HALF_PI} 0 0`, -3.0718, -0.0698],
  ['joint5', 'link4', 'link5', '-0.0825 0.384 0', `-${HALF_PI} 0 0`, -2.8973, 2.8973],
  ['joint6', 'link5', 'link6', '0 0 0', `${HALF_PI} 0 0`, -0.0175, 3.7525],
  ['joint7', 'link6', 'link7', '0.088 0 0', `${HALF_PI} 0 0`, -2.8973, 2.8973],
];

/**
 * The built-in robot: a Panda-type arm from Franka's published modified-DH numbers (joint origins
 * Tx(a) Rx(alpha) Tz(d) per row), the flange 0.107 m past joint 7, a hand turned -45° about z, two
 * prismatic fingers (0 .. 0.04 m, finger_right a mimic of finger_left) and the tool centre point
 * `tcp` 0.1034 m in front of the flange, between the fingertips.
 */
export const BUILT_IN_URDF = `<?xml version="1.0"?>
<robot name="panda-type arm">
  <link name="link0"><visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.1" length="0.1"/></geometry></visual></link>
  <link name="link1"/><link name="link2"/><link name="link3"/><link name="link4"/>
  <link name="link5"/><link name="link6"/><link name="link7"/><link name="flange"/>
  <link name="hand"><visual><origin xyz="0 0 0.03"/><geometry><box size="0.05 0.2 0.06"/></geometry></visual></link>
  <link name="left_finger"><visual><origin xyz="0 0.01 0.025"/><geometry><box size="0.02 0.015 0.05"/></geometry></visual></link>
  <link name="right_finger"><visual><origin xyz="0 -0.01 0.025"/><geometry><box size="0.02 0.015 0.05"/></geometry></visual></link>
  <link name="tcp"/>
  ${PANDA_JOINTS.map(([n, p, c, xyz, rpy, lo, hi]) => `<joint name="${n}" type="revolute"><parent link="${p}"/><child link="${c}"/>`
    + `<origin xyz="${xyz}" rpy="${rpy}"/><axis xyz="0 0 1"/><limit lower="${lo}" upper="${hi}" effort="87" velocity="2"/></joint>`).join('\n  ')}
  <joint name="flange_joint" type="fixed"><parent link="link7"/><child link="flange"/><origin xyz="0 0 0.107"/></joint>
  <joint name="hand_joint" type="fixed"><parent link="flange"/><child link="hand"/><origin rpy="0 0 -0.7853981633974483"/></joint>
  <joint name="finger_left" type="prismatic"><parent link="hand"/><child link="left_finger"/><origin xyz="0 0 0.0584"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/></joint>
  <joint name="finger_right" type="prismatic"><parent link="hand"/><child link="right_finger"/><origin xyz="0 0 0.0584"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/><mimic joint="finger_left"/></joint>
  <joint name="tcp_joint" type="fixed"><parent link="hand"/><child link="tcp"/><origin xyz="0 0 0.1034"/></joint>
</robot>`;

/** Franka's "ready" pose (elbow bent, hand down) and half-open fingers; DOF order of BUILT_IN_URDF. */
const BUILT_IN_START = [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.02];

/**
 * The link to drag: among the links below the most revolute joints, the last one in file order
 * that does not sit on a prismatic joint (so a gripper's tcp or hand wins over its fingers).
 */
export function chooseTool(sk) {
  const depth = new Map(), type = new Map(sk.joints.map((j) => [j.name, j.type]));
  for (const j of sk.joints) depth.set(j.name, (j.parent === '' ? 0 : depth.get(j.parent)) + (j.type === 'revolute' ? 1 : 0));
  const deepest = Math.max(...sk.effectors.map((e) => depth.get(e.joint)));
  let tool = sk.effectors.length - 1;
  sk.effectors.forEach((e, i) => {
    if (depth.get(e.joint) === deepest && type.get(e.joint) !== 'prismatic') tool = i;
  });
  return tool;
}

/** Mid-limits where both limits are finite, the rest value elsewhere (exact 0 for symmetric limits). */
function startPose(sk) {
  const { lower, upper } = sk.limits;
  return Array.from(lower, (lo, i) => {
    const v = Number.isFinite(lo) && Number.isFinite(upper[i]) ? (lo + upper[i]) / 2 : sk.restPose[i];
    return Math.abs(v) < 1e-9 ? 0 : v;
  });
}

/**
 * Reads `urdf` ('' = the built-in robot) and returns the model; throws the parser's Error (naming
 * the element and attribute, or the XML line and column) for a bad file, having changed nothing.
 */
export function createModel(ik, urdf = '', source = 'built-in') {
  const sk = ik.Skeleton.fromURDF(urdf || BUILT_IN_URDF);
  const problem = sk.effectorNames.length === 0 ? 'has no links to drag' : sk.dofCount === 0 ? 'has no movable joints (0 DOFs) to solve for' : '';
  if (problem) {
    sk.dispose();
    throw new Error(`robot: ${problem}`);
  }
  const toolIndex = chooseTool(sk);
  const { lower, upper } = sk.limits;
  const s = { dofs: [], target: null, orientation: null, useOrientation: true, lastResult: null, costs: [], dirty: false, solves: 0 };
  const m = {
    sk, urdf, source, toolIndex, tool: sk.effectorNames[toolIndex], s, zUp: true,
    lower: Array.from(lower), upper: Array.from(upper), pose: null,
    start: urdf ? startPose(sk) : [...BUILT_IN_START],
    /** Joints that move without a DOF of their own: URDF mimic joints. */
    mimics: sk.joints.filter((j) => j.dofCount === 0 && j.type !== 'fixed').map((j) => j.name),
  };
  m.setPose = (dofs) => {
    if (dofs.length !== sk.dofCount) throw new Error(`pose: expected ${sk.dofCount} DOFs, got ${dofs.length}`);
    s.dofs = Array.from(dofs);
    m.pose = sk.forward(s.dofs);
  };
  const slice = (array, i, n) => Array.from(array.slice(n * i, n * i + n));
  m.toolPosition = () => slice(m.pose.effectors, toolIndex, 3);
  m.toolOrientation = () => slice(m.pose.effectorOrientations, toolIndex, 4);
  /** Frame of link (effector) `i`: position p (m) and orientation q [w, x, y, z]. */
  m.linkFrame = (i) => ({ p: slice(m.pose.effectors, i, 3), q: slice(m.pose.effectorOrientations, i, 4) });
  m.jointPosition = (i) => slice(m.pose.joints, i, 3);
  /** The target snaps to the tool (after FK changes). */
  m.syncTarget = () => {
    s.target = m.toolPosition();
    s.orientation = m.toolOrientation();
  };
  /** Fraction of DOF i's range to its nearer limit (gizmo.mjs). */
  m.limitFraction = (i) => limitFraction(m.lower, m.upper, s.dofs, i);
  m.solve = () => solveTool(m);
  m.setPose(m.start);
  m.syncTarget();
  return m;
}

/**
 * Solve of the tool link with the default options, warm-started from the current pose: the full
 * pose (position and orientation), or the position alone when the orientation is switched off
 * (a chain of fewer than six joints cannot reach most full poses).
 */
function solveTool(m) {
  const { sk, s } = m;
  const target = { effector: m.tool, position: s.target };
  if (s.useOrientation) target.orientation = s.orientation;
  const t0 = performance.now();
  const r = sk.solve({ targets: [target], initial: s.dofs, history: true });
  const timeMs = performance.now() - t0;
  s.solves += 1;
  m.setPose(r.dofs);
  s.costs = [r.initialCost, ...r.history.map((h) => h.cost)];
  const t = r.targets[0];
  s.lastResult = {
    status: r.reason, converged: r.converged, reached: r.reached, iterations: r.iterations, attempts: r.attempts, cost: r.cost, timeMs,
    positionError: t.positionError, orientationError: t.orientationError, toolAngle: s.useOrientation ? angleBetween(m.toolOrientation(), s.orientation) : 0, redundant: r.redundant,
  };
}
