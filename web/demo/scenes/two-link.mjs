// two-link.mjs — scene 1: the planar two-link arm (l1 = 1, l2 = 0.8).
// IK mode: drag the target; the closed form (ik.twoLinkIK) or the numerical solver (sk.solve,
// Levenberg-Marquardt, warm-started from the current pose) places the arm; the other elbow
// solution is drawn as a ghost; the reachable annulus |l1 - l2| <= r <= l1 + l2 is shaded and an
// unreachable target is drawn red with the arm at its closest pose. FK mode: sliders for theta1,
// theta2 and the live tip from x = l1 cos t1 + l2 cos(t1 + t2), y = l1 sin t1 + l2 sin(t1 + t2).
// A toggle draws the Jacobian's columns (tip velocity per unit joint rate) at the tip.
import { attachDrag } from '../view.mjs';
import { COLORS, drawArrow, drawChain, drawDashed, drawDot, drawGrid, drawLabel, drawTarget } from '../draw.mjs';
import { checkbox, formatNumber, group, radios, select, slider } from '../panel.mjs';

export const title = 'Two-link arm';
export const help = 'Drag anywhere to move the target (mouse or touch). The shaded ring is the reachable workspace.';
export const fit = { xMin: -2.1, xMax: 2.1, yMin: -2.1, yMax: 2.1 };

const L1 = 1, L2 = 0.8;
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));

export function create({ ik, view, controls, panel, invalidate }) {
  const arm = ik.Skeleton.preset('two-link', { l1: L1, l2: L2 });
  const s = {
    mode: 'ik',  // 'ik' | 'fk'
    solver: 'analytic',  // 'analytic' | 'numerical'
    elbow: 'down',  // analytic: which of the two solutions is the arm ('down': theta2 > 0)
    showJacobian: false,
    target: [1.1, 0.7],
    dofs: [0.3, 0.9],
    ghost: null,  // the other elbow solution, or null
    reachable: true,
    lastResult: null,
    costs: [],
    dirty: true,
  };

  // ---- controls
  const modeGroup = radios(controls, 'tl-mode', 'Mode', [['ik', 'inverse (drag target)'], ['fk', 'forward (sliders)']], s.mode, (v) => {
    if (v === 'ik' && s.mode === 'fk') s.target = tipOf(s.dofs);
    s.mode = v;
    fkGroup.hidden = v !== 'fk';
    ikGroup.hidden = v !== 'ik';
    s.dirty = true;
    invalidate();
  });
  modeGroup.id = 'tl-mode-group';
  const ikGroup = group(controls, 'Inverse kinematics');
  select(ikGroup, 'tl-solver', 'Solver', [['analytic', 'analytic (closed form)'], ['numerical', 'numerical (LM)']], s.solver, (v) => {
    s.solver = v;
    s.dirty = true;
    invalidate();
  });
  select(ikGroup, 'tl-elbow', 'Elbow (analytic)', [['down', 'down (θ2 > 0)'], ['up', 'up (θ2 < 0)']], s.elbow, (v) => {
    s.elbow = v;
    s.dirty = true;
    invalidate();
  });
  const fkGroup = group(controls, 'Forward kinematics');
  fkGroup.hidden = true;
  const deg = (v) => `${v.toFixed(2)} rad`;
  const t1 = slider(fkGroup, 'tl-theta1', 'θ1', { min: -3.14, max: 3.14, step: 0.01, value: s.dofs[0], format: deg }, (v) => {
    s.dofs = [v, s.dofs[1]];
    s.dirty = true;
    invalidate();
  });
  const t2 = slider(fkGroup, 'tl-theta2', 'θ2', { min: -3.14, max: 3.14, step: 0.01, value: s.dofs[1], format: deg }, (v) => {
    s.dofs = [s.dofs[0], v];
    s.dirty = true;
    invalidate();
  });
  const formula = document.createElement('p');
  formula.className = 'formula';
  formula.id = 'tl-formula';
  formula.setAttribute('aria-live', 'polite');
  fkGroup.append(formula);
  checkbox(controls, 'tl-jacobian', 'show Jacobian columns at the tip', s.showJacobian, (v) => {
    s.showJacobian = v;
    invalidate();
  });

  const detachDrag = attachDrag(view, {
    pick: () => s.mode === 'ik',
    move: (p) => {
      s.target = p;
      s.dirty = true;
      invalidate();
    },
  });

  function tipOf(d) {
    const f = arm.forward(d).effectors;
    return [f[0], f[1]];
  }

  // ---- solving
  function solve() {
    const [x, y] = s.target;
    if (s.solver === 'analytic') {
      const t0 = performance.now();
      const r = ik.twoLinkIK({ l1: L1, l2: L2, x, y });
      const timeMs = performance.now() - t0;
      s.reachable = r.reachable;
      if (r.reachable) {
        const pick = s.elbow === 'up' && r.solutions.length > 1 ? 1 : 0;
        s.dofs = r.solutions[pick];
        s.ghost = r.solutions.length > 1 ? r.solutions[1 - pick] : null;
      } else {
        s.dofs = r.closest.angles;
        s.ghost = null;
      }
      s.costs = [];
      s.lastResult = { solver: 'analytic', status: r.case, reached: r.reachable, iterations: 0, cost: r.distance ** 2, distance: r.distance, timeMs };
    } else {
      const t0 = performance.now();
      const r = arm.solve({ targets: [{ effector: 'tip', position: [x, y] }], initial: s.dofs, method: 'lm', history: true });
      const timeMs = performance.now() - t0;
      s.dofs = [wrap(r.dofs[0]), wrap(r.dofs[1])];
      s.reachable = r.reached;
      // The mirror image of the arm in the line from the base to the tip is the other elbow.
      s.ghost = r.reached && Math.abs(s.dofs[1]) > 1e-6 ? [wrap(2 * Math.atan2(y, x) - s.dofs[0]), -s.dofs[1]] : null;
      s.costs = [r.initialCost, ...r.history.map((h) => h.cost)];
      s.lastResult = { solver: 'numerical', status: r.status, reached: r.reached, iterations: r.iterations, cost: r.cost, distance: r.targets[0].error, timeMs };
    }
    t1.setValue(s.dofs[0]);
    t2.setValue(s.dofs[1]);
  }

  function fkReport() {
    const [a, b] = s.dofs;
    const x = L1 * Math.cos(a) + L2 * Math.cos(a + b), y = L1 * Math.sin(a) + L2 * Math.sin(a + b);
    formula.textContent =
      `x = l1 cos θ1 + l2 cos(θ1+θ2)\n  = ${L1}·cos(${a.toFixed(2)}) + ${L2}·cos(${(a + b).toFixed(2)}) = ${x.toFixed(3)}\n` +
      `y = l1 sin θ1 + l2 sin(θ1+θ2)\n  = ${L1}·sin(${a.toFixed(2)}) + ${L2}·sin(${(a + b).toFixed(2)}) = ${y.toFixed(3)}`;
    s.reachable = true;
    s.ghost = null;
    s.costs = [];
    s.lastResult = { solver: 'forward', status: 'forward kinematics', reached: true, iterations: 0, cost: 0, formula: [x, y] };
  }

  // ---- drawing
  function draw() {
    const ctx = view.begin();
    drawGrid(view);
    // Reachable annulus.
    const [ox, oy] = view.toScreen(0, 0);
    ctx.fillStyle = COLORS.reach;
    ctx.beginPath();
    ctx.arc(ox, oy, (L1 + L2) * view.scale, 0, 2 * Math.PI);
    ctx.arc(ox, oy, Math.abs(L1 - L2) * view.scale, 0, 2 * Math.PI, true);
    ctx.fill('evenodd');
    ctx.strokeStyle = COLORS.reachEdge;
    ctx.lineWidth = 1;
    for (const r of [L1 + L2, Math.abs(L1 - L2)]) {
      ctx.beginPath();
      ctx.arc(ox, oy, r * view.scale, 0, 2 * Math.PI);
      ctx.stroke();
    }
    const pose = (d) => {
      const f = arm.forward(d);
      return [[f.joints[0], f.joints[1]], [f.joints[3], f.joints[4]], [f.effectors[0], f.effectors[1]]];
    };
    if (s.ghost) drawChain(view, pose(s.ghost), { color: COLORS.ghost, width: 8, joints: false });
    const points = pose(s.dofs);
    const tip = points[2];
    if (s.mode === 'ik') {
      if (!s.reachable) drawDashed(view, tip, s.target, COLORS.unreachable);
      drawTarget(view, s.target, { reached: s.reachable });
      if (!s.reachable) drawLabel(view, s.target, 'unreachable', { color: COLORS.unreachable, dx: 16, dy: -14, font: 'bold 14px system-ui, sans-serif' });
    }
    drawChain(view, points);
    if (s.showJacobian) {
      const J = arm.jacobian(s.dofs, 'tip');
      const k = 0.5;  // world units of arrow per unit joint rate
      drawArrow(view, tip, [k * J[0], k * J[2]], COLORS.arrow1, 'J·e1 (θ̇1)');
      drawArrow(view, tip, [k * J[1], k * J[3]], COLORS.arrow2, 'J·e2 (θ̇2)');
    }
    drawDot(view, tip, COLORS.tip, 6);
    drawLabel(view, [0, 0], 'base', { color: '#777', dx: 8, dy: 16 });
  }

  function frame() {
    if (s.dirty) {
      if (s.mode === 'ik') solve();
      else fkReport();
      s.dirty = false;
      const r = s.lastResult;
      panel.update({
        status: r.status,
        iterations: r.iterations,
        cost: r.cost,
        timeMs: r.timeMs,
        ok: r.reached,
        note: s.mode === 'fk' ? '' : r.reached ? `tip on target (error ${formatNumber(r.distance)})` : `unreachable: closest pose, ${formatNumber(r.distance)} short`,
      });
      panel.plot(s.costs.length ? [{ label: 'lm', color: '#2f6fd0', values: s.costs }] : []);
    }
    if (s.mode === 'fk') fkReport();
    draw();
    return false;
  }

  return {
    frame,
    state: () => ({
      mode: s.mode,
      solver: s.solver,
      elbow: s.elbow,
      showJacobian: s.showJacobian,
      target: s.mode === 'ik' ? [...s.target] : null,
      tip: tipOf(s.dofs),
      dofs: [...s.dofs],
      ghost: s.ghost ? [...s.ghost] : null,
      reachable: s.reachable,
      unreachable: s.mode === 'ik' && !s.reachable,
      jacobian: Array.from(arm.jacobian(s.dofs, 'tip').slice(0, 4)),
      lastResult: s.lastResult && { ...s.lastResult },
      costs: [...s.costs],
    }),
    dispose() {
      detachDrag();
      arm.dispose();
    },
  };
}
