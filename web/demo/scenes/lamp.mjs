// lamp.mjs — scene 2: the 2D desk lamp (6 DOF: base x, y, theta0..theta3). Drag the head point;
// the solver of your choice (steepest descent, Gauss-Newton, Levenberg-Marquardt) runs once per
// frame, warm-started from the current pose, with the chosen step size, iteration limit,
// stopping rule, Jacobian and minimal-change weight toward the rest pose. The foot can be pinned
// to where it stands (a second target). "Play hop" plays the built-in 'lamp-hop' clip.
import { attachDrag } from '../view.mjs';
import { COLORS, drawChain, drawDashed, drawDot, drawGrid, drawTarget } from '../draw.mjs';
import { button, checkbox, formatNumber, group, number, select, slider } from '../panel.mjs';

// Weight of the foot and post pins relative to the head target (weight 1).
const PIN_WEIGHT = 1000;

export const title = '2D lamp';
export const help = 'Drag anywhere to move the lamp head target. Pick a method and its settings on the right; play the hop clip.';
export const fit = { xMin: -1.2, xMax: 2.4, yMin: -0.3, yMax: 2.4 };

const METHOD_COLORS = { sd: '#d77a00', gn: '#7b2cbf', lm: '#2f6fd0' };

export function create({ ik, view, controls, panel, invalidate }) {
  const lamp = ik.Skeleton.preset('lamp');
  const clip = ik.Clip.preset('lamp-hop', lamp);
  const rest = Array.from(lamp.restPose);
  const s = {
    method: 'lm',
    stepSize: 1,
    maxIterations: 100,
    stop: 'either',
    jacobian: 'analytic',
    regularization: 0,
    pinFoot: true,
    dofs: [...rest],
    target: null,
    foot: null,
    baseTop: null,  // pinned top of the base post
    lastResult: null,
    costs: [],
    dirty: false,
    playing: false,
    clipTime: 0,
    clipStart: 0,
    solves: 0,
  };
  const fk = (d) => lamp.forward(d);
  const head0 = fk(rest).effectors;
  s.target = [head0[0], head0[1]];
  s.foot = [head0[3], head0[4]];
  s.baseTop = [head0[6], head0[7]];

  // ---- controls
  const solver = group(controls, 'Solver');
  select(solver, 'lamp-method', 'Method', [['lm', 'Levenberg-Marquardt'], ['gn', 'Gauss-Newton'], ['sd', 'steepest descent']], s.method, (v) => change({ method: v }));
  slider(solver, 'lamp-step', 'Step size λ', { min: 0.05, max: 2, step: 0.05, value: s.stepSize }, (v) => change({ stepSize: v }));
  number(solver, 'lamp-iterations', 'Iteration limit', { min: 1, max: 1000, step: 1, value: s.maxIterations }, (v) => change({ maxIterations: v }));
  select(solver, 'lamp-stop', 'Stopping rule', [['either', 'either (change or limit)'], ['change', 'small change'], ['iterations', 'fixed iterations']], s.stop, (v) => change({ stop: v }));
  select(solver, 'lamp-jacobian', 'Jacobian', [['analytic', 'analytic'], ['forward', 'forward differences'], ['central', 'central differences']], s.jacobian, (v) => change({ jacobian: v }));
  slider(solver, 'lamp-regularization', 'Minimal change', { min: 0, max: 1, step: 0.01, value: s.regularization }, (v) => change({ regularization: v }));
  checkbox(solver, 'lamp-pin', 'pin the base (foot and post)', s.pinFoot, (v) => change({ pinFoot: v }));
  const actions = group(controls, 'Pose and animation');
  button(actions, 'lamp-reset', 'Reset to rest pose', () => {
    stopClip();
    s.dofs = [...rest];
    syncTargetsToPose();
    s.lastResult = null;
    s.costs = [];
    report();
    invalidate();
  });
  const play = button(actions, 'lamp-play', 'Play hop', () => (s.playing ? stopClip() : startClip()));
  const scrub = slider(actions, 'lamp-time', 'Clip time', { min: 0, max: clip.duration, step: 0.01, value: 0, format: (v) => `${v.toFixed(2)} s` }, (v) => {
    stopClip();
    s.clipTime = v;
    s.dofs = Array.from(clip.sample(v));
    syncTargetsToPose();
    invalidate();
  });

  function change(patch) {
    Object.assign(s, patch);
    if ('pinFoot' in patch && patch.pinFoot) syncTargetsToPose();
    s.dirty = true;
    invalidate();
  }
  function syncTargetsToPose() {
    const f = fk(s.dofs).effectors;
    s.target = [f[0], f[1]];
    s.foot = [f[3], f[4]];
    s.baseTop = [f[6], f[7]];
  }
  function startClip() {
    s.playing = true;
    s.clipStart = performance.now() - s.clipTime * 1000;
    play.textContent = 'Pause hop';
    play.setAttribute('aria-pressed', 'true');
    panel.plot([]);
    invalidate();
  }
  function stopClip() {
    if (!s.playing) return;
    s.playing = false;
    play.textContent = 'Play hop';
    play.setAttribute('aria-pressed', 'false');
    syncTargetsToPose();
  }

  const detachDrag = attachDrag(view, {
    move: (p) => {
      stopClip();
      s.target = p;
      s.dirty = true;
      invalidate();
    },
  });

  // ---- solving
  function solve() {
    const targets = [{ effector: 'head', position: s.target }];
    // The foot sits on the base translation joint, so its angle is fixed; pinning the top of the
    // post (which moves with theta0) as well keeps the base flat. The pins outweigh the head
    // target: at equal weight, a head dragged low behind the lamp lets a warm start roll the base
    // over (theta0 near 4.5 rad), a compromise it never climbs back out of.
    if (s.pinFoot) {
      targets.push({ effector: 'foot', position: s.foot, weight: PIN_WEIGHT },
        { effector: 'base_top', position: s.baseTop, weight: PIN_WEIGHT });
    }
    const options = {
      targets,
      initial: s.dofs,
      method: s.method,
      stop: s.stop,
      jacobian: s.jacobian,
      maxIterations: s.maxIterations,
      stepSize: s.stepSize,
      regularization: s.regularization,
      reference: rest,
      history: true,
    };
    const t0 = performance.now();
    const r = lamp.solve(options);
    const timeMs = performance.now() - t0;
    s.solves += 1;
    s.dofs = Array.from(r.dofs);
    s.costs = [r.initialCost, ...r.history.map((h) => h.cost)];
    s.lastResult = {
      method: s.method, status: r.status, converged: r.converged, reached: r.reached, iterations: r.iterations, cost: r.cost,
      initialCost: r.initialCost, headError: r.targets[0].error, footError: s.pinFoot ? r.targets[1].error : null, redundant: r.redundant, timeMs,
    };
  }

  function report() {
    const r = s.lastResult;
    if (!r) {
      panel.update({ status: s.playing ? 'playing lamp-hop' : 'idle', note: 'drag to solve' });
      panel.plot([]);
      return;
    }
    panel.update({
      status: r.status,
      iterations: r.iterations,
      cost: r.cost,
      timeMs: r.timeMs,
      ok: r.reached,
      note: `head error ${formatNumber(r.headError)}${r.footError === null ? '' : `, foot error ${formatNumber(r.footError)}`}${r.redundant ? ' · redundant (infinitely many solutions)' : ''}`,
    });
    panel.plot([{ label: r.method, color: METHOD_COLORS[r.method], values: s.costs }]);
  }

  // ---- drawing
  function draw() {
    const ctx = view.begin();
    drawGrid(view);
    // Floor.
    const [, fy] = view.toScreen(0, 0);
    ctx.fillStyle = 'rgba(120, 100, 80, 0.12)';
    ctx.fillRect(0, fy, view.width, view.height - fy);
    const f = fk(s.dofs);
    const E = f.effectors;
    const foot = [E[3], E[4]], top = [E[6], E[7]], elbow = [E[9], E[10]], neck = [E[12], E[13]], head = [E[0], E[1]];
    // Base plate: a slab along the base's x axis (its rotation is theta0).
    const a = s.dofs[2], c = Math.cos(a), sn = Math.sin(a);
    const plate = [[-0.25, 0], [0.25, 0], [0.2, 0.06], [-0.2, 0.06]].map(([u, v]) => view.toScreen(foot[0] + c * u - sn * v, foot[1] + sn * u + c * v));
    ctx.fillStyle = '#2f4858';
    ctx.beginPath();
    plate.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    ctx.closePath();
    ctx.fill();
    drawChain(view, [foot, top, elbow, neck], { width: 9 });
    // Shade: a cone from the neck (last joint) opening toward the head point.
    const dx = head[0] - neck[0], dy = head[1] - neck[1], len = Math.hypot(dx, dy) || 1;
    const ux = dx / len, uy = dy / len, w = 0.16;
    const shade = [[neck[0] - uy * 0.04, neck[1] + ux * 0.04], [head[0] - uy * w, head[1] + ux * w], [head[0] + uy * w, head[1] - ux * w], [neck[0] + uy * 0.04, neck[1] - ux * 0.04]]
      .map(([x, y]) => view.toScreen(x, y));
    ctx.fillStyle = '#e0a100';
    ctx.beginPath();
    shade.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    ctx.closePath();
    ctx.fill();
    ctx.fillStyle = 'rgba(255, 230, 120, 0.9)';
    ctx.beginPath();
    ctx.arc(...view.toScreen(...head), 0.07 * view.scale, 0, 2 * Math.PI);
    ctx.fill();
    if (!s.playing) {
      const reached = s.lastResult ? s.lastResult.headError < 1e-3 : true;
      if (!reached) drawDashed(view, head, s.target, COLORS.unreachable);
      drawTarget(view, s.target, { reached });
      if (s.pinFoot) drawDot(view, s.foot, 'rgba(28, 154, 74, 0.7)', 5);
    }
    drawDot(view, head, COLORS.tip, 6);
  }

  function frame(now) {
    if (s.playing) {
      s.clipTime = ((now - s.clipStart) / 1000) % clip.duration;
      if (s.clipTime < 0) s.clipTime += clip.duration;
      s.dofs = Array.from(clip.sample(s.clipTime));
      scrub.setValue(s.clipTime);
      const e = fk(s.dofs).effectors;
      s.target = [e[0], e[1]];
      panel.update({ status: 'playing lamp-hop', note: `t = ${s.clipTime.toFixed(2)} s of ${clip.duration.toFixed(2)} s` });
    } else if (s.dirty) {
      solve();
      s.dirty = false;
      report();
    }
    draw();
    return s.playing;
  }
  report();

  return {
    frame,
    state: () => {
      const e = fk(s.dofs).effectors;
      return {
        method: s.method, stepSize: s.stepSize, maxIterations: s.maxIterations, stop: s.stop, jacobian: s.jacobian,
        regularization: s.regularization, pinFoot: s.pinFoot,
        target: [...s.target], tip: [e[0], e[1]], head: [e[0], e[1]], foot: [e[3], e[4]], footTarget: [...s.foot],
        dofs: [...s.dofs], restPose: [...rest], playing: s.playing, clipTime: s.clipTime, clipDuration: clip.duration,
        solves: s.solves, lastResult: s.lastResult && { ...s.lastResult }, costs: [...s.costs],
      };
    },
    dispose() {
      detachDrag();
      clip.dispose();
      lamp.dispose();
    },
  };
}
