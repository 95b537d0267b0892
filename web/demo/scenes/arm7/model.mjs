// arm7/model.mjs — the 7-DOF arm (preset 'arm7', Panda-like, meters) or a skeleton loaded from
// JSON: its pose, the tool target (position and orientation of the last effector), an LM solve
// warm-started from the current pose, joint limits, and the scene's own motion clip.
import { limitFraction } from '../../gizmo.mjs';
import { angleBetween } from '../../quat.mjs';

/** Hand-picked poses within the Panda's limits; the motion loops through them. */
const ARM7_MOTION = [
  [0, 0, 0, -1.5708, 0, 1.8675, 0],
  [0.8, 0.35, 0, -1.2, 0, 1.6, 0.8],
  [0.2, -0.3, 0.4, -2.3, 0.3, 2.2, -0.4],
  [-0.8, 0.5, -0.3, -1.9, -0.2, 2.6, 0.6],
];

/** A looping articulate-clip through `poses`, 1.5 s apart; monotone cubic never overshoots a key, so (with neighbouring keys less than π apart, as angles wrap the short way) the motion stays within the limits the keys respect. */
function motionJSON(sk, poses) {
  const keys = [...poses, poses[0]].map((values, i) => ({ time: 1.5 * i, values }));
  return JSON.stringify({ format: 'articulate-clip', version: 1, name: 'reach', interpolation: 'monotone-cubic', loop: true, dofs: [...sk.dofNames], keys });
}

/** For a loaded skeleton: the rest pose and two poses 0.35 rad (or units) either side, within limits. */
function genericMotion(sk) {
  const rest = Array.from(sk.restPose), { lower, upper } = sk.limits;
  const clamp = (v, i) => Math.min(upper[i], Math.max(lower[i], v));
  return [rest, rest.map((v, i) => clamp(v + 0.35, i)), rest, rest.map((v, i) => clamp(v - 0.35, i))];
}

export function createModel(ik, loaded = null) {
  const sk = loaded ?? ik.Skeleton.preset('arm7');
  if (sk.effectorNames.length === 0) throw new Error('skeleton: has no effectors to drag');
  const rest = Array.from(sk.restPose);
  const tool = sk.effectorNames[sk.effectorNames.length - 1];
  const toolIndex = sk.effectorNames.length - 1;
  const clip = ik.Clip.fromJSON(motionJSON(sk, loaded ? genericMotion(sk) : ARM7_MOTION), sk);
  const { lower, upper } = sk.limits;
  const s = { dofs: [...rest], target: null, orientation: null, useOrientation: sk.dimension === 3, lastResult: null, costs: [], dirty: false, solves: 0 };
  const m = { sk, rest, tool, clip, s, zUp: !loaded, lower: Array.from(lower), upper: Array.from(upper), pose: sk.forward(rest) };
  m.setPose = (dofs) => {
    s.dofs = Array.from(dofs);
    m.pose = sk.forward(s.dofs);
  };
  m.toolPosition = () => Array.from(m.pose.effectors.slice(3 * toolIndex, 3 * toolIndex + 3));
  m.toolOrientation = () => Array.from(m.pose.effectorOrientations.slice(4 * toolIndex, 4 * toolIndex + 4));
  m.toolPositionOf = (name) => {
    const i = sk.effectorIndex(name);
    return Array.from(m.pose.effectors.slice(3 * i, 3 * i + 3));
  };
  m.jointPosition = (i) => Array.from(m.pose.joints.slice(3 * i, 3 * i + 3));
  /** The target snaps to the tool (after FK changes). */
  m.syncTarget = () => {
    s.target = m.toolPosition();
    s.orientation = m.toolOrientation();
  };
  /** Fraction of DOF i's range to its nearer limit (gizmo.mjs). */
  m.limitFraction = (i) => limitFraction(m.lower, m.upper, s.dofs, i);
  m.solve = () => {
    const target = { effector: tool, position: s.target };
    if (s.useOrientation) target.orientation = s.orientation;
    const t0 = performance.now();
    const r = sk.solve({ targets: [target], initial: s.dofs, method: 'lm', maxIterations: 50, history: true });
    const timeMs = performance.now() - t0;
    s.solves += 1;
    m.setPose(r.dofs);
    s.costs = [r.initialCost, ...r.history.map((h) => h.cost)];
    const t = r.targets[0];
    s.lastResult = {
      status: r.status, converged: r.converged, reached: r.reached, iterations: r.iterations, cost: r.cost, timeMs,
      positionError: t.error, orientationError: s.useOrientation ? angleBetween(m.toolOrientation(), s.orientation) : 0, redundant: r.redundant,
    };
  };
  m.syncTarget();
  return m;
}
