// human.mjs — scene 4: the 53-DOF humanoid preset in 3D (meters, y up, facing +z), drawn on the
// 2D canvas with a perspective orbit camera (../camera3d.mjs). Drag a handle (head, hands, feet)
// to move its target in the plane through it parallel to the view plane; drag the background to
// orbit. Pinned effectors keep a target where they are (the feet by default, each pinned with its
// toes so the foot stays flat); released ones have a target only while dragged. Every frame with
// new input runs one Levenberg-Marquardt solve warm-started from the current pose, with a
// minimal-change weight toward the rest pose and the built-in 'examples' pose prior.
import { createCamera } from '../camera3d.mjs';
import { button, checkbox, formatNumber, group, slider } from '../panel.mjs';

export const title = '3D human';
export const help = 'Drag a ring (head, hands, feet) to move it in the view plane; drag the background to orbit the camera. Pinned effectors hold their place.';
// Unused by this scene (it projects with its own camera); main.mjs hands it to createView.
export const fit = { xMin: -1, xMax: 1, yMin: -1, yMax: 1 };

/** The draggable effectors, with the label drawn next to each handle. */
const HANDLES = [
  ['head', 'head'],
  ['left_hand', 'L hand'],
  ['right_hand', 'R hand'],
  ['left_foot', 'L foot'],
  ['right_foot', 'R foot'],
];
/** A pinned foot also pins its toes, so the foot cannot swivel about the ankle point. */
const COMPANION = { left_foot: 'left_toes', right_foot: 'right_toes' };
/**
 * Target weights against the soft terms (minimal change, prior; slider range 1e-4 .. 10): the
 * dragged target follows closely at the default weights, and pins are 100 times stiffer still,
 * so they win when the two compete.
 */
const PIN_WEIGHT = 1000;
const DRAG_WEIGHT = 10;
const MAX_ITERATIONS = 30;
/** Frames a solve may go on after the last input while it still hits the iteration limit. */
const SETTLE_FRAMES = 30;
const PICK_RADIUS = 12;  // CSS pixels
const ORBIT_RATE = 0.008;  // radians per CSS pixel
/** Log slider: position u in [0, 1] -> weight 0 (u = 0) or 10^(5u - 4), i.e. 1e-4 .. 10. */
const weightOf = (u) => (u <= 0 ? 0 : 10 ** (5 * u - 4));
const sliderOf = (w) => (w <= 0 ? 0 : Math.min(1, Math.max(0.01, (Math.log10(w) + 4) / 5)));

/** Bone radii in meters by child joint name (capsule thickness). */
const RADIUS = {
  spine_lower: 0.085, spine_mid: 0.095, chest: 0.1, neck: 0.045, head: 0.045,
  left_hip: 0.07, right_hip: 0.07, left_knee: 0.068, right_knee: 0.068, left_ankle: 0.052, right_ankle: 0.052,
  left_clavicle: 0.045, right_clavicle: 0.045, left_shoulder: 0.05, right_shoulder: 0.05,
  left_elbow: 0.046, right_elbow: 0.046, left_forearm: 0.04, right_forearm: 0.04, left_wrist: 0.036, right_wrist: 0.036,
};
const SIDE_COLOR = { left: [52, 104, 178], right: [196, 82, 58], center: [47, 72, 88] };
const BACKGROUND = [244, 246, 249];
const sideOf = (name) => (name.startsWith('left_') ? 'left' : name.startsWith('right_') ? 'right' : 'center');
const mix = (a, b, t) => a.map((v, i) => Math.round(v + (b[i] - v) * t));
const rgb = (c, alpha = 1) => `rgba(${c[0]}, ${c[1]}, ${c[2]}, ${alpha})`;
const dist3 = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

export function create({ ik, view, controls, panel, invalidate }) {
  const sk = ik.Skeleton.preset('humanoid');
  const rest = Array.from(sk.restPose);
  const jointIndex = new Map(sk.jointNames.map((n, i) => [n, i]));
  const effectorIndex = new Map(sk.effectorNames.map((n, i) => [n, i]));
  // Bones parent -> child from the API's joint list (zero-length ones, e.g. wrist -> wrist
  // deviation, are skipped when drawn), plus the segments out to the hand and foot effectors.
  const bones = sk.joints.filter((j) => j.parent !== '').map((j) => ({ from: ['joint', j.parent], to: ['joint', j.name], side: sideOf(j.name), radius: RADIUS[j.name] ?? 0.04 }));
  for (const side of ['left', 'right']) {
    bones.push(
      { from: ['joint', `${side}_wrist_deviation`], to: ['effector', `${side}_hand`], side, radius: 0.032 },
      { from: ['joint', `${side}_ankle_inversion`], to: ['effector', `${side}_toes`], side, radius: 0.034 },
      { from: ['effector', `${side}_foot`], to: ['effector', `${side}_toes`], side, radius: 0.03 },
      { from: ['joint', `${side}_ankle_inversion`], to: ['effector', `${side}_foot`], side, radius: 0.032 },
    );
  }

  const cam = createCamera({ center: [0, 0.88, 0], distance: 4.2, yaw: 0.55, pitch: 0.22 });
  const s = {
    dofs: [...rest],
    pinned: new Set(['left_foot', 'right_foot']),
    targets: {},  // effector name -> [x, y, z] (pinned or dragged ones, plus their companions)
    dragging: null,  // effector name while a handle is dragged
    releaseAfterSolve: false,
    settleFrames: 0,  // extra frames spent solving since the last input
    lastDrag: null,  // {effector, target, pointer}: the latest drag target and the CSS pixel it came from
    regularization: 1e-3,
    priorWeight: 1e-3,
    lastResult: null,
    costs: [],
    dirty: false,
    solves: 0,
  };
  let pose = sk.forward(s.dofs);
  const effectorAt = (name, f = pose) => {
    const i = effectorIndex.get(name);
    return [f.effectors[3 * i], f.effectors[3 * i + 1], f.effectors[3 * i + 2]];
  };
  const jointAt = (name, f = pose) => {
    const i = jointIndex.get(name);
    return [f.joints[3 * i], f.joints[3 * i + 1], f.joints[3 * i + 2]];
  };
  /** The joint frame's +z axis in world coordinates (the way a joint faces at rest). */
  const forwardOf = (name, f = pose) => {
    const i = jointIndex.get(name);
    const [w, x, y, z] = f.jointOrientations.slice(4 * i, 4 * i + 4);
    return [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)];
  };
  const pointOf = ([kind, name]) => (kind === 'joint' ? jointAt(name) : effectorAt(name));
  function pinHere(name) {
    s.targets[name] = effectorAt(name);
    if (COMPANION[name]) s.targets[COMPANION[name]] = effectorAt(COMPANION[name]);
  }
  function release(name) {
    delete s.targets[name];
    if (COMPANION[name]) delete s.targets[COMPANION[name]];
  }
  for (const name of s.pinned) pinHere(name);

  // ---- controls
  const pins = group(controls, 'Pinned effectors');
  for (const [name, label] of HANDLES) {
    checkbox(pins, `human-pin-${name}`, label, s.pinned.has(name), (on) => {
      if (on) {
        s.pinned.add(name);
        pinHere(name);
      } else {
        s.pinned.delete(name);
        if (s.dragging !== name) release(name);
      }
      s.dirty = true;
      s.settleFrames = 0;
      invalidate();
    });
  }
  const weights = group(controls, 'Solver (Levenberg-Marquardt)');
  const fmtWeight = (u) => formatNumber(weightOf(u));
  const regSlider = slider(weights, 'human-regularization', 'Minimal change', { min: 0, max: 1, step: 0.01, value: sliderOf(s.regularization), format: fmtWeight }, (u) => {
    s.regularization = weightOf(u);
    s.dirty = true;
    s.settleFrames = 0;
    invalidate();
  });
  const priorSlider = slider(weights, 'human-prior', 'Naturalness prior', { min: 0, max: 1, step: 0.01, value: sliderOf(s.priorWeight), format: fmtWeight }, (u) => {
    s.priorWeight = weightOf(u);
    s.dirty = true;
    s.settleFrames = 0;
    invalidate();
  });
  const actions = group(controls, 'Pose and camera');
  button(actions, 'human-reset', 'Reset pose', () => {
    s.dofs = [...rest];
    pose = sk.forward(s.dofs);
    s.dragging = null;
    s.targets = {};
    for (const name of s.pinned) pinHere(name);
    s.lastResult = null;
    s.costs = [];
    s.dirty = false;
    report();
    invalidate();
  });
  button(actions, 'human-front', 'Front view', () => {
    cam.yaw = 0;
    cam.pitch = 0.12;
    invalidate();
  });
  regSlider.setValue(sliderOf(s.regularization));
  priorSlider.setValue(sliderOf(s.priorWeight));

  // ---- pointer input: a handle within PICK_RADIUS starts a target drag, anywhere else orbits.
  const { canvas } = view;
  let active = null;  // {id, kind: 'target' | 'orbit', anchor?, x, y}
  const local = (e) => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  const handlePosition = (name) => s.targets[name] ?? effectorAt(name);
  function pickHandle(px, py) {
    let best = null, bestD = PICK_RADIUS;
    for (const [name] of HANDLES) {
      const [hx, hy, depth] = cam.project(handlePosition(name));
      const d = Math.hypot(hx - px, hy - py);
      if (depth > cam.near && d <= bestD) [best, bestD] = [name, d];
    }
    return best;
  }
  function dragTo(px, py) {
    const name = active.name;
    const target = cam.unprojectOnViewPlane(px, py, active.anchor);
    s.targets[name] = target;
    const companion = COMPANION[name];
    if (companion && active.companion) s.targets[companion] = active.companion.map((v, i) => v + target[i] - active.anchor[i]);
    s.lastDrag = { effector: name, target: [...target], pointer: [px, py] };
    s.dirty = true;
    s.settleFrames = 0;
  }
  const down = (e) => {
    if (active !== null || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const [px, py] = local(e);
    const name = pickHandle(px, py);
    canvas.setPointerCapture?.(e.pointerId);
    e.preventDefault();
    if (name) {
      const anchor = handlePosition(name);
      // Only a pinned foot drags its toes target along; a released foot moves by its heel alone.
      const companion = COMPANION[name] && s.pinned.has(name) ? s.targets[COMPANION[name]] ?? effectorAt(COMPANION[name]) : null;
      active = { id: e.pointerId, kind: 'target', name, anchor, companion };
      s.dragging = name;
      s.releaseAfterSolve = false;
      dragTo(px, py);
    } else {
      active = { id: e.pointerId, kind: 'orbit', x: px, y: py };
    }
    invalidate();
  };
  const move = (e) => {
    const [px, py] = local(e);
    if (active === null) {
      canvas.style.cursor = pickHandle(px, py) ? 'grab' : 'move';
      return;
    }
    if (e.pointerId !== active.id) return;
    e.preventDefault();
    if (active.kind === 'target') {
      dragTo(px, py);
    } else {
      cam.yaw -= (px - active.x) * ORBIT_RATE;
      cam.pitch += (py - active.y) * ORBIT_RATE;
      cam.update();
      active.x = px;
      active.y = py;
    }
    invalidate();
  };
  const up = (e) => {
    if (active === null || e.pointerId !== active.id) return;
    if (active.kind === 'target') {
      // The last pointer position may not be solved yet: drop a released target after that solve.
      if (s.dirty) s.releaseAfterSolve = true;
      else finishDrag();
    }
    active = null;
    invalidate();
  };
  function finishDrag() {
    const name = s.dragging;
    s.dragging = null;
    s.releaseAfterSolve = false;
    if (name && !s.pinned.has(name)) release(name);
  }
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);

  // ---- solving
  function solve() {
    const names = Object.keys(s.targets);
    const targets = names.map((name) => {
      const owner = Object.keys(COMPANION).find((k) => COMPANION[k] === name) ?? name;
      return { effector: name, position: s.targets[name], weight: s.pinned.has(owner) ? PIN_WEIGHT : DRAG_WEIGHT };
    });
    const t0 = performance.now();
    const r = sk.solve({
      targets,
      initial: s.dofs,
      method: 'lm',
      maxIterations: MAX_ITERATIONS,
      regularization: s.regularization,
      reference: rest,
      naturalness: { prior: 'examples', priorWeight: s.priorWeight },
      history: true,
    });
    const timeMs = performance.now() - t0;
    s.solves += 1;
    s.dofs = Array.from(r.dofs);
    pose = sk.forward(s.dofs);
    s.costs = [r.initialCost, ...r.history.map((h) => h.cost)];
    s.lastResult = {
      status: r.status, converged: r.converged, reached: r.reached, iterations: r.iterations, cost: r.cost, initialCost: r.initialCost,
      timeMs, redundant: r.redundant, errors: Object.fromEntries(names.map((n, i) => [n, r.targets[i].error])),
    };
  }

  function report() {
    const r = s.lastResult;
    if (!r) {
      panel.update({ status: 'idle', note: 'drag a ring to solve' });
      panel.plot([]);
      return;
    }
    const label = Object.fromEntries(HANDLES);
    const errs = HANDLES.filter(([n]) => n in r.errors).map(([n]) => `${label[n]} ${formatNumber(r.errors[n])} m`);
    panel.update({
      status: r.status,
      iterations: r.iterations,
      cost: r.cost,
      timeMs: r.timeMs,
      // Soft terms keep targets from being met to the 1e-5 m tolerance; within 5 mm counts as met.
      ok: r.converged && Object.values(r.errors).every((e) => e < 5e-3),
      note: `errors: ${errs.join(', ') || 'no targets'}${r.redundant ? ' · redundant (infinitely many solutions)' : ''}`,
    });
    panel.plot([{ label: 'lm', color: '#2f6fd0', values: s.costs }]);
  }

  // ---- drawing
  function drawGround(ctx) {
    const extent = 2.5, step = 0.25;
    // Ground plane: a quad, then lines that fade with depth (fog) as a distance cue.
    const corners = [[-extent, 0, -extent], [extent, 0, -extent], [extent, 0, extent], [-extent, 0, extent]].map((p) => cam.project(p));
    if (corners.every((c) => c[2] > cam.near)) {
      ctx.fillStyle = 'rgba(206, 196, 178, 0.35)';
      ctx.beginPath();
      corners.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
      ctx.closePath();
      ctx.fill();
    }
    const depths = corners.map((c) => c[2]);
    const dMin = Math.min(...depths), dMax = Math.max(...depths);
    const lines = [];
    for (let k = -extent; k <= extent + 1e-9; k += step) {
      lines.push([[k, 0, -extent], [k, 0, extent], k], [[-extent, 0, k], [extent, 0, k], k]);
    }
    ctx.lineCap = 'butt';
    for (const [a, b, k] of lines) {
      // Split each line so the far part can be drawn fainter than the near part.
      const pieces = 10;
      const major = Math.abs(k - Math.round(k)) < 1e-9;
      for (let i = 0; i < pieces; ++i) {
        const p = a.map((v, j) => v + ((b[j] - v) * i) / pieces), q = a.map((v, j) => v + ((b[j] - v) * (i + 1)) / pieces);
        const seg = cam.clipSegment(p, q);
        if (!seg) continue;
        const fog = Math.min(1, Math.max(0, ((seg[0][2] + seg[1][2]) / 2 - dMin) / (dMax - dMin || 1)));
        ctx.strokeStyle = `rgba(80, 70, 60, ${(major ? 0.42 : 0.2) * (1 - 0.75 * fog)})`;
        ctx.lineWidth = major ? 1.4 : 1;
        ctx.beginPath();
        ctx.moveTo(seg[0][0], seg[0][1]);
        ctx.lineTo(seg[1][0], seg[1][1]);
        ctx.stroke();
      }
    }
    // World axes at the origin: x red, z blue (the figure faces +z).
    for (const [axis, color] of [[[0.5, 0, 0], 'rgba(200, 40, 40, 0.7)'], [[0, 0, 0.5], 'rgba(40, 80, 200, 0.7)']]) {
      const seg = cam.clipSegment([0, 0, 0], axis);
      if (!seg) continue;
      ctx.strokeStyle = color;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(seg[0][0], seg[0][1]);
      ctx.lineTo(seg[1][0], seg[1][1]);
      ctx.stroke();
    }
  }

  // The figure squashed onto the ground (y = 0): a soft contact cue that shows height and depth.
  // Drawn opaque on its own canvas and laid down once with alpha, so overlaps do not darken.
  const shadow = document.createElement('canvas');
  function drawShadow(ctx, segments) {
    if (shadow.width !== view.canvas.width || shadow.height !== view.canvas.height) {
      shadow.width = view.canvas.width;
      shadow.height = view.canvas.height;
    }
    const sc = shadow.getContext('2d');
    sc.setTransform(1, 0, 0, 1, 0, 0);
    sc.clearRect(0, 0, shadow.width, shadow.height);
    sc.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    sc.lineCap = 'round';
    sc.strokeStyle = '#282832';
    for (const { a, b, radius } of segments) {
      const pa = cam.project([a[0], 0, a[2]]), pb = cam.project([b[0], 0, b[2]]);
      if (pa[2] < cam.near || pb[2] < cam.near) continue;
      sc.lineWidth = 2 * radius * cam.pixelsPerMeter((pa[2] + pb[2]) / 2);
      sc.beginPath();
      sc.moveTo(pa[0], pa[1]);
      sc.lineTo(pb[0], pb[1]);
      sc.stroke();
    }
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalAlpha = 0.14;
    ctx.drawImage(shadow, 0, 0);
    ctx.restore();
  }

  function draw() {
    cam.update(view.width, view.height);
    const ctx = view.begin();
    const sky = ctx.createLinearGradient(0, 0, 0, view.height);
    sky.addColorStop(0, '#e9eef4');
    sky.addColorStop(1, rgb(BACKGROUND));
    ctx.fillStyle = sky;
    ctx.fillRect(0, 0, view.width, view.height);
    drawGround(ctx);

    const segments = bones.map((b) => ({ a: pointOf(b.from), b: pointOf(b.to), side: b.side, radius: b.radius })).filter((g) => dist3(g.a, g.b) > 1e-6);
    const headCenter = jointAt('head').map((v, i) => (v + effectorAt('head')[i]) / 2);
    const face = forwardOf('head');
    drawShadow(ctx, [...segments, { a: headCenter, b: headCenter, radius: 0.1 }]);

    // Depth-sorted primitives, far first; the fog factor (0 nearest .. 1 farthest part of the
    // figure) lightens and the perspective thins what is farther away.
    const items = [];
    for (const g of segments) {
      const pa = cam.project(g.a), pb = cam.project(g.b);
      items.push({ kind: 'bone', pa, pb, depth: (pa[2] + pb[2]) / 2, side: g.side, radius: g.radius });
    }
    for (const name of sk.jointNames) {
      const p = cam.project(jointAt(name));
      items.push({ kind: 'joint', p, depth: p[2] - 0.03, side: sideOf(name) });
    }
    const hp = cam.project(headCenter);
    items.push({ kind: 'head', p: hp, depth: hp[2], radius: 0.105 });
    const depths = items.map((it) => it.depth);
    const dMin = Math.min(...depths), dMax = Math.max(...depths);
    const fogOf = (d) => Math.min(1, Math.max(0, (d - dMin) / (dMax - dMin || 1)));
    items.sort((a, b) => b.depth - a.depth);
    ctx.lineCap = 'round';
    for (const it of items) {
      const fog = fogOf(it.depth);
      if (it.kind === 'bone') {
        const base = mix(SIDE_COLOR[it.side], BACKGROUND, 0.5 * fog);
        const w = Math.max(2, 2 * it.radius * cam.pixelsPerMeter(it.depth));
        ctx.strokeStyle = rgb(mix(base, [20, 24, 30], 0.45));
        ctx.lineWidth = w + 2;
        line(ctx, it.pa, it.pb);
        ctx.strokeStyle = rgb(base);
        ctx.lineWidth = w;
        line(ctx, it.pa, it.pb);
        // A highlight stripe along the upper side makes the capsule read as round.
        ctx.strokeStyle = rgb(mix(base, [255, 255, 255], 0.45), 0.55);
        ctx.lineWidth = w * 0.3;
        const dx = it.pb[0] - it.pa[0], dy = it.pb[1] - it.pa[1], len = Math.hypot(dx, dy) || 1;
        let nx = -dy / len, ny = dx / len;
        if (ny > 0) [nx, ny] = [-nx, -ny];
        const o = w * 0.22;
        line(ctx, [it.pa[0] + nx * o, it.pa[1] + ny * o], [it.pb[0] + nx * o, it.pb[1] + ny * o]);
      } else if (it.kind === 'joint') {
        const r = Math.max(1.5, 0.018 * cam.pixelsPerMeter(it.depth));
        ctx.fillStyle = rgb(mix([250, 250, 250], BACKGROUND, 0.3 * fog));
        ctx.strokeStyle = rgb(mix([30, 40, 50], BACKGROUND, 0.5 * fog));
        ctx.lineWidth = 1.2;
        ctx.beginPath();
        ctx.arc(it.p[0], it.p[1], r, 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
      } else {
        const r = it.radius * cam.pixelsPerMeter(it.depth);
        const base = mix([226, 186, 150], BACKGROUND, 0.4 * fog);
        const g = ctx.createRadialGradient(it.p[0] - r * 0.35, it.p[1] - r * 0.4, r * 0.1, it.p[0], it.p[1], r);
        g.addColorStop(0, rgb(mix(base, [255, 255, 255], 0.55)));
        g.addColorStop(1, rgb(mix(base, [90, 60, 40], 0.35)));
        ctx.fillStyle = g;
        ctx.strokeStyle = rgb(mix(base, [20, 24, 30], 0.6));
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.arc(it.p[0], it.p[1], r, 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
        // Nose: shows which way the face points.
        const nose = cam.project(headCenter.map((v, i) => v + 0.1 * face[i]));
        ctx.fillStyle = rgb(mix(base, [90, 60, 40], 0.3));
        ctx.beginPath();
        ctx.arc(nose[0], nose[1], Math.max(1.5, 0.022 * cam.pixelsPerMeter(nose[2])), 0, 2 * Math.PI);
        if (nose[2] < it.depth) ctx.fill();
      }
    }
    drawHandles(ctx);
    ctx.font = '12px system-ui, sans-serif';
    ctx.fillStyle = 'rgba(29, 39, 51, 0.7)';
    ctx.fillText('solid ring: pinned · dashed ring: free · drag the background to orbit', 10, view.height - 10);
  }

  function line(ctx, a, b) {
    ctx.beginPath();
    ctx.moveTo(a[0], a[1]);
    ctx.lineTo(b[0], b[1]);
    ctx.stroke();
  }

  function drawHandles(ctx) {
    ctx.font = '12px system-ui, sans-serif';
    for (const [name, label] of HANDLES) {
      const target = s.targets[name];
      const at = effectorAt(name);
      const h = target ?? at;
      const [px, py, depth] = cam.project(h);
      if (depth < cam.near) continue;
      const pinned = s.pinned.has(name), dragged = s.dragging === name;
      const color = dragged ? '#e06c00' : pinned ? '#1c9a4a' : '#5d6b7a';
      if (target && dist3(target, at) > 1e-3) {
        const [ex, ey] = cam.project(at);
        ctx.save();
        ctx.setLineDash([5, 4]);
        ctx.strokeStyle = '#d7263d';
        ctx.lineWidth = 1.5;
        line(ctx, [ex, ey], [px, py]);
        ctx.restore();
      }
      if (dragged || (target && !pinned)) {
        // Drop line to the ground: where the target is in depth.
        const g = cam.project([h[0], 0, h[2]]);
        ctx.save();
        ctx.setLineDash([3, 4]);
        ctx.strokeStyle = 'rgba(224, 108, 0, 0.7)';
        ctx.lineWidth = 1.2;
        line(ctx, [px, py], [g[0], g[1]]);
        ctx.restore();
        ctx.fillStyle = 'rgba(224, 108, 0, 0.5)';
        ctx.beginPath();
        ctx.ellipse(g[0], g[1], 6, 2.5, 0, 0, 2 * Math.PI);
        ctx.fill();
      }
      ctx.lineWidth = 2.5;
      ctx.strokeStyle = color;
      ctx.fillStyle = pinned || dragged ? 'rgba(255, 255, 255, 0.75)' : 'rgba(255, 255, 255, 0.35)';
      ctx.beginPath();
      ctx.arc(px, py, 9, 0, 2 * Math.PI);
      ctx.fill();
      if (!pinned && !dragged) ctx.setLineDash([4, 3]);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = color;
      ctx.beginPath();
      ctx.arc(px, py, pinned || dragged ? 3.5 : 2, 0, 2 * Math.PI);
      ctx.fill();
      ctx.fillStyle = 'rgba(29, 39, 51, 0.85)';
      ctx.fillText(label, px + 12, py - 8);
    }
  }

  function frame() {
    let again = false;
    if (s.dirty) {
      solve();
      s.dirty = false;
      // A solve cut off by the iteration limit goes on in the next frames (warm-started), so the
      // pose settles even when the pointer has stopped or been released; a released effector's
      // drag target is dropped once that settling is done.
      const unsettled = s.lastResult.status === 'iteration-limit' && s.settleFrames < SETTLE_FRAMES;
      if (unsettled) {
        s.settleFrames += 1;
        s.dirty = true;
        again = true;
      } else if (s.releaseAfterSolve) {
        finishDrag();
      }
      report();
    }
    draw();
    return again;
  }
  report();

  const project = (x, y, z) => cam.project([x, y, z ?? 0]);
  return {
    frame,
    draw,
    /** World point -> CSS pixel of the canvas (main.mjs's hook uses it for 3D points). */
    toScreen: (x, y, z) => project(x, y, z).slice(0, 2),
    toClient(x, y, z) {
      const r = canvas.getBoundingClientRect();
      const [px, py] = project(x, y, z);
      return [r.left + px, r.top + py];
    },
    state: () => ({
      effectors: Object.fromEntries(sk.effectorNames.map((n) => [n, effectorAt(n)])),
      handles: HANDLES.map(([n]) => n),
      targets: Object.fromEntries(HANDLES.map(([n]) => [n, s.targets[n] ? [...s.targets[n]] : null])),
      pinned: HANDLES.map(([n]) => n).filter((n) => s.pinned.has(n)),
      dragging: s.dragging,
      settling: s.dirty,  // a solve is pending (new input, or still settling after the iteration limit)
      lastDrag: s.lastDrag && { effector: s.lastDrag.effector, target: [...s.lastDrag.target], pointer: [...s.lastDrag.pointer] },
      camera: cam.state(),
      regularization: s.regularization,
      priorWeight: s.priorWeight,
      dofs: [...s.dofs],
      restPose: [...rest],
      solves: s.solves,
      lastResult: s.lastResult && { ...s.lastResult, errors: { ...s.lastResult.errors } },
      costs: [...s.costs],
    }),
    dispose() {
      canvas.removeEventListener('pointerdown', down);
      canvas.removeEventListener('pointermove', move);
      canvas.removeEventListener('pointerup', up);
      canvas.removeEventListener('pointercancel', up);
      canvas.style.cursor = '';
      sk.dispose();
    },
  };
}
