// human/model.mjs — the 53-DOF humanoid's state and solver (no drawing, no DOM): pose accessors,
// the bones to draw, pinned and dragged targets, and one LM solve warm-started from the current
// pose with a minimal-change weight toward the rest pose and the built-in 'examples' prior, a
// floor under every link and the centre of mass kept over the feet (physics.mjs), and optionally
// the head looking at the pointer.
import { balanceOf, constraintsOf, lookTargetsOf } from './physics.mjs';

/** The draggable effectors, with the label drawn next to each handle. */
export const HANDLES = [['head', 'head'], ['left_hand', 'L hand'], ['right_hand', 'R hand'], ['left_foot', 'L foot'], ['right_foot', 'R foot']];
/** A pinned foot also pins its toes, so the foot cannot swivel about the ankle point. */
export const COMPANION = { left_foot: 'left_toes', right_foot: 'right_toes' };
/**
 * Target weights against the soft terms (minimal change, prior; slider range 1e-5 .. 0.0316, see
 * controls.mjs): the dragged target still follows at the top of the range, and pins are 100
 * times stiffer still, so they hold to under a millimetre when the two compete.
 */
export const PIN_WEIGHT = 1000;
export const DRAG_WEIGHT = 10;
const MAX_ITERATIONS = 30;

/** Bone radii in meters by child joint name (capsule thickness). */
const RADIUS = {
  spine_lower: 0.085, spine_mid: 0.095, chest: 0.1, neck: 0.045, head: 0.045,
  left_hip: 0.07, right_hip: 0.07, left_knee: 0.068, right_knee: 0.068, left_ankle: 0.052, right_ankle: 0.052,
  left_clavicle: 0.045, right_clavicle: 0.045, left_shoulder: 0.05, right_shoulder: 0.05,
  left_elbow: 0.046, right_elbow: 0.046, left_forearm: 0.04, right_forearm: 0.04, left_wrist: 0.036, right_wrist: 0.036,
};
export const sideOf = (name) => (name.startsWith('left_') ? 'left' : name.startsWith('right_') ? 'right' : 'center');
export const dist3 = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** Bones parent -> child from the joint list, plus the segments out to the hands and feet. */
function bonesOf(sk) {
  const bones = sk.joints.filter((j) => j.parent !== '').map((j) => ({ from: ['joint', j.parent], to: ['joint', j.name], side: sideOf(j.name), radius: RADIUS[j.name] ?? 0.04 }));
  for (const side of ['left', 'right']) {
    bones.push(
      { from: ['joint', `${side}_wrist_deviation`], to: ['effector', `${side}_hand`], side, radius: 0.032 },
      { from: ['joint', `${side}_ankle_inversion`], to: ['effector', `${side}_toes`], side, radius: 0.034 },
      { from: ['effector', `${side}_foot`], to: ['effector', `${side}_toes`], side, radius: 0.03 },
      { from: ['joint', `${side}_ankle_inversion`], to: ['effector', `${side}_foot`], side, radius: 0.032 },
    );
  }
  return bones;
}

export function createModel(ik) {
  const sk = ik.Skeleton.preset('humanoid');
  const rest = Array.from(sk.restPose);
  const jointIndex = new Map(sk.jointNames.map((n, i) => [n, i]));
  const effectorIndex = new Map(sk.effectorNames.map((n, i) => [n, i]));
  const s = {
    dofs: [...rest], pinned: new Set(['left_foot', 'right_foot']),
    targets: {},  // effector name -> [x, y, z] (pinned or dragged ones, plus their companions)
    dragging: null, releaseAfterSolve: false, settleFrames: 0, lastDrag: null,
    regularization: 1e-3, priorWeight: 1e-3, lastResult: null, costs: [], dirty: false, solves: 0,
    floor: true, balance: true, showBalance: true, showCones: false, lookAt: false, lookPoint: null,
  };
  const m = { sk, rest, s, bones: bonesOf(sk), pose: sk.forward(s.dofs) };
  const at3 = (a, i) => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];
  m.effectorAt = (name) => at3(m.pose.effectors, effectorIndex.get(name));
  m.jointAt = (name) => at3(m.pose.joints, jointIndex.get(name));
  /** The joint frame's +z axis in world coordinates (the way a joint faces at rest). */
  m.forwardOf = (name) => {
    const i = jointIndex.get(name);
    const [w, x, y, z] = m.pose.jointOrientations.slice(4 * i, 4 * i + 4);
    return [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)];
  };
  /** The joint frame's orientation in world coordinates, a quaternion [w, x, y, z]. */
  m.orientationOf = (name) => {
    const i = jointIndex.get(name);
    return Array.from(m.pose.jointOrientations.slice(4 * i, 4 * i + 4));
  };
  m.pointOf = ([kind, name]) => (kind === 'joint' ? m.jointAt(name) : m.effectorAt(name));
  m.handlePosition = (name) => s.targets[name] ?? m.effectorAt(name);
  m.pinHere = (name) => {
    s.targets[name] = m.effectorAt(name);
    if (COMPANION[name]) s.targets[COMPANION[name]] = m.effectorAt(COMPANION[name]);
  };
  m.release = (name) => {
    delete s.targets[name];
    if (COMPANION[name]) delete s.targets[COMPANION[name]];
  };
  m.setPose = (dofs) => {
    s.dofs = Array.from(dofs);
    m.pose = sk.forward(s.dofs);
  };
  m.resetTargets = () => {
    s.dragging = null;
    s.targets = {};
    for (const name of s.pinned) m.pinHere(name);
  };
  m.solve = () => solveHuman(m);
  /**
   * One solve of a right-hand drag just off the current pose, with the state put back as it was:
   * the page runs a few of these while idle, so that the browser has compiled the solver's hot
   * code before the first real drag frame.
   */
  m.warmUp = () => {
    const saved = { dofs: s.dofs, targets: s.targets, costs: s.costs, lastResult: s.lastResult, solves: s.solves, pose: m.pose };
    const hand = m.effectorAt('right_hand');
    s.targets = { ...s.targets, right_hand: [hand[0], hand[1] + 0.02, hand[2]] };
    try {
      solveHuman(m);
    } finally {
      Object.assign(s, { dofs: saved.dofs, targets: saved.targets, costs: saved.costs, lastResult: saved.lastResult, solves: saved.solves });
      m.pose = saved.pose;
    }
  };
  /** The hard constraints for the current toggles, validated once per change of them. */
  let constraints = null, constraintsKey = '';
  m.constraints = () => {
    const key = `${s.floor}/${s.balance}`;
    if (key !== constraintsKey) [constraints, constraintsKey] = [sk.constraints(constraintsOf(sk, s)), key];
    return constraints;
  };
  m.balance = () => balanceOf(m);
  m.resetTargets();
  return m;
}

function solveHuman(m) {
  const { s, sk } = m;
  const names = Object.keys(s.targets);
  const targets = names.map((name) => {
    const owner = Object.keys(COMPANION).find((k) => COMPANION[k] === name) ?? name;
    return { effector: name, position: s.targets[name], weight: s.pinned.has(owner) ? PIN_WEIGHT : DRAG_WEIGHT };
  });
  targets.push(...lookTargetsOf(s));
  const t0 = performance.now();
  const r = sk.solve({
    targets, constraints: m.constraints(), initial: s.dofs, method: 'lm', maxIterations: MAX_ITERATIONS, regularization: s.regularization, reference: m.rest,
    naturalness: { prior: 'examples', priorWeight: s.priorWeight }, history: true,
  });
  const timeMs = performance.now() - t0;
  s.solves += 1;
  m.setPose(r.dofs);
  s.costs = [r.initialCost, ...r.history.map((h) => h.cost)];
  s.lastResult = {
    status: r.status, converged: r.converged, reached: r.reached, iterations: r.iterations, cost: r.cost, initialCost: r.initialCost,
    timeMs, redundant: r.redundant, errors: Object.fromEntries(names.map((n, i) => [n, r.targets[i].error])),
    feasible: r.feasible, activeConstraints: r.constraints.filter((c) => c.active).length,
    lookAtError: s.lookAt && s.lookPoint ? r.targets[names.length].lookAtError : null,
  };
}
