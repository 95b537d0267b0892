// human/index.mjs — scene 4: the 53-DOF humanoid preset in 3D (meters, y up, facing +z), drawn
// on the 2D canvas with a perspective orbit camera. Drag a handle (head, hands, feet) to move its
// target in the plane through it parallel to the view plane; drag the background to orbit,
// Shift-drag or two fingers to pan, the wheel or a pinch to zoom. Keyboard: Tab picks a handle,
// the arrow keys move it (Shift: larger steps), a/d/w/s orbit, +/- zoom. Pinned effectors keep
// a target where they are (the feet by default, each pinned with its toes); released ones have a
// target only while dragged. Parts: model.mjs, draw.mjs, controls.mjs.
import { createCamera } from '../../camera3d.mjs';
import { attachOrbit, fitCamera } from '../../orbit3d.mjs';
import { arrowStep, cameraKey, cycle } from '../../keys.mjs';
import { formatNumber } from '../../panel.mjs';
import { oneOf } from '../../share.mjs';
import { COMPANION, createModel, HANDLES } from './model.mjs';
import { drawScene } from './draw.mjs';
import { createControls, sliderOf } from './controls.mjs';

export const title = '3D human';
// Unused by this scene (it projects with its own camera); main.mjs hands it to createView.
export const fit = { xMin: -1, xMax: 1, yMin: -1, yMax: 1 };
/** Frames a solve may go on after the last input while it still hits the iteration limit. */
const SETTLE_FRAMES = 30;
const PICK_RADIUS = 12;  // CSS pixels
const HOME = { center: [0, 0.88, 0], distance: 4.2, yaw: 0.55, pitch: 0.22 };

/** Handle dragging: a handle moves in the view plane through where it was grabbed. */
function createDragging(model, cam) {
  const { s } = model;
  let grab = null;  // {name, anchor, companion}
  const d = {};
  d.pick = (px, py) => {
    let best = null, bestD = PICK_RADIUS;
    for (const [name] of HANDLES) {
      const [hx, hy, depth] = cam.project(model.handlePosition(name));
      const dd = Math.hypot(hx - px, hy - py);
      if (depth > cam.near && dd <= bestD) [best, bestD] = [name, dd];
    }
    return best;
  };
  d.moveTo = (name, target) => {
    s.targets[name] = target;
    if (COMPANION[name] && grab?.companion) s.targets[COMPANION[name]] = grab.companion.map((v, i) => v + target[i] - grab.anchor[i]);
    s.dirty = true;
    s.settleFrames = 0;
  };
  d.start = (name) => {
    const anchor = model.handlePosition(name);
    // Only a pinned foot drags its toes target along; a released foot moves by its heel alone.
    const companion = COMPANION[name] && s.pinned.has(name) ? s.targets[COMPANION[name]] ?? model.effectorAt(COMPANION[name]) : null;
    grab = { name, anchor, companion };
    s.dragging = name;
    s.releaseAfterSolve = false;
  };
  d.drag = (px, py) => {
    const target = cam.unprojectOnViewPlane(px, py, grab.anchor);
    s.lastDrag = { effector: grab.name, target: [...target], pointer: [px, py] };
    d.moveTo(grab.name, target);
  };
  d.end = () => {
    // The last pointer position may not be solved yet: drop a released target after that solve.
    if (s.dirty) s.releaseAfterSolve = true;
    else d.finish();
  };
  d.finish = () => {
    const name = s.dragging;
    s.dragging = null;
    s.releaseAfterSolve = false;
    grab = null;
    if (name && !s.pinned.has(name)) model.release(name);
  };
  /** Keyboard: moves handle `name` by (dx, dy) meters along the screen's right and up. */
  d.nudge = (name, dx, dy) => {
    if (s.dragging !== name) d.start(name);
    const from = model.handlePosition(name);
    d.moveTo(name, from.map((v, i) => v + dx * cam.right[i] + dy * cam.up[i]));
    s.releaseAfterSolve = true;
  };
  return d;
}

/** The solver panel for the latest human solve. */
function reportHuman(panel, s) {
  const r = s.lastResult;
  if (!r) {
    panel.update({ status: 'idle', note: 'drag a ring to solve' });
    panel.plot([]);
    return;
  }
  const label = Object.fromEntries(HANDLES);
  const errs = HANDLES.filter(([n]) => n in r.errors).map(([n]) => `${label[n]} ${formatNumber(r.errors[n])} m`);
  panel.update({
    status: r.status, iterations: r.iterations, cost: r.cost, timeMs: r.timeMs,
    // Soft terms keep targets from being met to the 1e-5 m tolerance; within 5 mm counts as met.
    ok: r.converged && Object.values(r.errors).every((e) => e < 5e-3),
    note: `errors: ${errs.join(', ') || 'no targets'}${r.redundant ? ' · redundant' : ''}`,
  });
  panel.plot([{ label: 'lm', color: '#2f6fd0', values: s.costs }]);
}

/** The test hook's snapshot of the human scene. */
function humanState(model, cam, selected) {
  const { s } = model;
  const names = HANDLES.map(([n]) => n);
  return {
    effectors: Object.fromEntries(model.sk.effectorNames.map((n) => [n, model.effectorAt(n)])),
    handles: names, selected,
    targets: Object.fromEntries(names.map((n) => [n, s.targets[n] ? [...s.targets[n]] : null])),
    pinned: names.filter((n) => s.pinned.has(n)),
    dragging: s.dragging,
    settling: s.dirty,  // a solve is pending (new input, or still settling after the iteration limit)
    lastDrag: s.lastDrag && { effector: s.lastDrag.effector, target: [...s.lastDrag.target], pointer: [...s.lastDrag.pointer] },
    floor: s.floor, balance: s.balance, showBalance: s.showBalance, showCones: s.showCones, lookAt: s.lookAt, lookPoint: s.lookPoint && [...s.lookPoint],
    support: model.balance(),
    camera: cam.state(), regularization: s.regularization, priorWeight: s.priorWeight, prior: sliderOf(s.priorWeight),
    dofs: [...s.dofs], restPose: [...model.rest], solves: s.solves,
    lastResult: s.lastResult && { ...s.lastResult, errors: { ...s.lastResult.errors } }, costs: [...s.costs],
  };
}

/** Reset, front-view and fit buttons of the human scene. */
function createActions(model, cam, { report, onChange, invalidate }) {
  const { s } = model;
  return {
    reset() {
      model.setPose(model.rest);
      model.resetTargets();
      s.lastResult = null;
      s.costs = [];
      s.dirty = false;
      report();
      onChange();
      invalidate();
    },
    front() {
      Object.assign(cam, { yaw: 0, pitch: 0.12 });
      invalidate();
    },
    fit() {
      fitCamera(cam, [...model.sk.effectorNames.map(model.effectorAt), ...model.sk.jointNames.map(model.jointAt)]);
      invalidate();
    },
  };
}

export function create({ view, ik, controls, panel, invalidate, onChange, setHelp }) {
  const model = createModel(ik);
  const { s } = model;
  const cam = createCamera(HOME);
  const dragging = createDragging(model, cam);
  const shadow = document.createElement('canvas');
  let selected = 'right_hand';
  const changed = () => {
    s.dirty = true;
    s.settleFrames = 0;
    invalidate();
  };
  const actions = createActions(model, cam, { report: () => report(), onChange, invalidate });
  const ui = createControls(controls, { model, changed, redraw: invalidate, onChange, actions });
  // Look-at: the head looks at the point under the pointer, halfway between the head and the eye.
  const look = (e) => {
    if (!s.lookAt || s.dragging) return;
    const r = view.canvas.getBoundingClientRect();
    const head = model.effectorAt('head');
    s.lookPoint = cam.unprojectOnViewPlane(e.clientX - r.left, e.clientY - r.top, head.map((v, i) => (v + cam.eye[i]) / 2));
    changed();
  };
  view.canvas.addEventListener('pointermove', look);
  const input = attachOrbit(view.canvas, cam, {
    pick: dragging.pick,
    start: (name, px, py) => {
      selected = name;
      dragging.start(name);
      dragging.drag(px, py);
    },
    drag: dragging.drag,
    end: () => {
      dragging.end();
      onChange();
    },
    changed: invalidate,
  });

  const report = () => reportHuman(panel, s);

  function frame() {
    let again = false;
    if (s.dirty) {
      model.solve();
      s.dirty = false;
      // A solve cut off by the iteration limit goes on in the next frames (warm-started), so the
      // pose settles after the pointer stops; a released drag target is dropped once settled.
      if (s.lastResult.status === 'iteration-limit' && s.settleFrames < SETTLE_FRAMES) {
        s.settleFrames += 1;
        s.dirty = true;
        again = true;
      } else if (s.releaseAfterSolve) {
        dragging.finish();
      }
      report();
    }
    setHelp(matchMedia('(pointer: coarse)').matches
      ? 'Drag a ring to move it; drag elsewhere to orbit; pinch to zoom, two fingers to pan. Solid ring: pinned.'
      : 'Drag a ring (solid: pinned, dashed: free); drag elsewhere to orbit, Shift-drag to pan, wheel to zoom. Keys: Tab picks, arrows move, a/d/w/s orbit, +/- zoom.');
    drawScene(view, cam, model, { shadow, selected, balance: s.showBalance ? model.balance() : null });
    return again;
  }
  report();

  const project = (x, y, z) => cam.project([x, y, z ?? 0]);
  const names = HANDLES.map(([n]) => n);
  return {
    frame,
    warmUp: model.warmUp,
    skeleton: model.sk,
    getPose: () => [...s.dofs],
    setPose(d) {
      model.setPose(d);
      model.resetTargets();
      s.lastResult = null;
    },
    key(e) {
      const next = cycle(e, names.indexOf(selected), names.length);
      if (next !== null) {
        selected = names[next];
        return true;
      }
      if (cameraKey(e, cam)) return true;
      const d = arrowStep(e, 0.01);
      if (!d) return false;
      dragging.nudge(selected, d[0], d[1]);
      s.settleFrames = 0;
      return true;
    },
    snapshot: () => ({ dofs: [...s.dofs], pinned: [...s.pinned], regularization: s.regularization, priorWeight: s.priorWeight, floor: s.floor, balance: s.balance, camera: { yaw: cam.yaw, pitch: cam.pitch, distance: cam.distance, center: [...cam.center] } }),
    restore(snap) {
      snap.pinned.forEach((n, i) => oneOf(n, HANDLES.map(([h]) => h), `s.pinned[${i}]`));
      if (snap.regularization < 0 || snap.priorWeight < 0) throw new Error('s.regularization, s.priorWeight: must not be negative');
      for (const key of ['floor', 'balance']) {
        if (snap[key] !== undefined && typeof snap[key] !== 'boolean') throw new Error(`s.${key}: expected true or false (got ${snap[key]})`);
      }
      Object.assign(s, { floor: snap.floor ?? true, balance: snap.balance ?? true, regularization: snap.regularization, priorWeight: snap.priorWeight, pinned: new Set(snap.pinned), lastResult: null, costs: [], dirty: false });
      Object.assign(cam, structuredClone(snap.camera));
      model.setPose(snap.dofs);
      model.resetTargets();
      ui.sync();
    },
    /** World point -> CSS pixel of the canvas (main.mjs's hook uses it for 3D points). */
    toScreen: (x, y, z) => project(x, y, z).slice(0, 2),
    toClient(x, y, z) {
      const r = view.canvas.getBoundingClientRect();
      const [px, py] = project(x, y, z);
      return [r.left + px, r.top + py];
    },
    state: () => humanState(model, cam, selected),
    dispose() {
      view.canvas.removeEventListener('pointermove', look);
      input.dispose();
      model.sk.dispose();
    },
  };
}
