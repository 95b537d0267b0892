// optimization.mjs — scene 3: optimization as a tool. The contour plot of
//   F(x, y) = (3x + 2y - 5)^2 + (4x - 5y - 6)^2
// (a linear least-squares problem, minimum at (37/23, 2/23)) with the iterates of steepest
// descent, Gauss-Newton and Levenberg-Marquardt (ik.leastSquares with history: true) drawn on
// it. Click or drag to set the start point.
import { attachDrag } from '../view.mjs';
import { drawDot, drawLabel, drawTarget } from '../draw.mjs';
import { checkbox, formatNumber, group, number, slider } from '../panel.mjs';

export const title = 'Optimization as a tool';
export const help = 'Click or drag to set the start point; each method\'s iterates are drawn on the contours of F.';
export const fit = { xMin: -2, xMax: 5, yMin: -3, yMax: 3 };

const residuals = (p) => [3 * p[0] + 2 * p[1] - 5, 4 * p[0] - 5 * p[1] - 6];
const jacobian = () => [[3, 2], [4, -5]];
const F = (x, y) => (3 * x + 2 * y - 5) ** 2 + (4 * x - 5 * y - 6) ** 2;
const MINIMUM = [37 / 23, 2 / 23];
const METHODS = [
  ['sd', 'steepest descent', '#d77a00'],
  ['gn', 'Gauss-Newton', '#7b2cbf'],
  ['lm', 'Levenberg-Marquardt', '#2f6fd0'],
];

export function create({ ik, view, controls, panel, invalidate }) {
  const s = {
    start: [-1.2, 2.2],
    enabled: { sd: true, gn: true, lm: true },
    stepSize: 1,
    maxIterations: 50,
    runs: {},  // method -> {status, iterations, cost, timeMs, iterates: [[x, y], ...], costs}
    dirty: true,
  };
  const choose = group(controls, 'Methods');
  for (const [m, name] of METHODS) {
    checkbox(choose, `opt-${m}`, name, true, (v) => {
      s.enabled[m] = v;
      s.dirty = true;
      invalidate();
    });
  }
  const settings = group(controls, 'Settings');
  slider(settings, 'opt-step', 'Step size λ (sd, gn)', { min: 0.05, max: 2, step: 0.05, value: s.stepSize }, (v) => {
    s.stepSize = v;
    s.dirty = true;
    invalidate();
  });
  number(settings, 'opt-iterations', 'Iteration limit', { min: 1, max: 500, step: 1, value: s.maxIterations }, (v) => {
    s.maxIterations = v;
    s.dirty = true;
    invalidate();
  });
  const detachDrag = attachDrag(view, {
    move: (p) => {
      s.start = p;
      s.dirty = true;
      invalidate();
    },
  });

  function solve() {
    s.runs = {};
    for (const [m] of METHODS) {
      if (!s.enabled[m]) continue;
      const t0 = performance.now();
      const r = ik.leastSquares(residuals, s.start, {
        method: m, jacobian, history: true, stepSize: s.stepSize, maxIterations: s.maxIterations,
      });
      const timeMs = performance.now() - t0;
      s.runs[m] = {
        status: r.status, converged: r.converged, iterations: r.iterations, cost: r.cost, timeMs, x: Array.from(r.x),
        iterates: [[...s.start], ...r.history.filter((h) => h.accepted).map((h) => Array.from(h.x))],
        costs: [r.initialCost, ...r.history.map((h) => h.cost)],
      };
    }
  }

  // The contour image depends only on the canvas size: cache it.
  let background = null, backgroundKey = '';
  function contours() {
    const key = `${view.canvas.width}x${view.canvas.height}`;
    if (key === backgroundKey) return background;
    const w = view.canvas.width, h = view.canvas.height;
    const image = new ImageData(w, h);
    const band = new Float64Array(w * h);
    for (let j = 0; j < h; ++j) {
      for (let i = 0; i < w; ++i) {
        const [x, y] = view.toWorld(i / view.dpr, j / view.dpr);
        band[j * w + i] = Math.floor(2 * Math.log10(F(x, y) + 1e-3));  // two levels per decade
      }
    }
    for (let j = 0; j < h; ++j) {
      for (let i = 0; i < w; ++i) {
        const k = j * w + i, b = band[k];
        const t = Math.min(1, Math.max(0, (b + 6) / 14));
        const edge = (i + 1 < w && band[k + 1] !== b) || (j + 1 < h && band[k + w] !== b);
        const o = 4 * k;
        image.data[o] = edge ? 90 : 248 - 70 * t;
        image.data[o + 1] = edge ? 100 : 250 - 45 * t;
        image.data[o + 2] = edge ? 120 : 252 - 12 * t;
        image.data[o + 3] = 255;
      }
    }
    background = image;
    backgroundKey = key;
    return image;
  }

  function draw() {
    const ctx = view.begin();
    ctx.putImageData(contours(), 0, 0);
    ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    drawDot(view, MINIMUM, '#17803d', 5);
    drawLabel(view, MINIMUM, 'minimum (37/23, 2/23)', { color: '#17803d' });
    // Gauss-Newton first and wide: Levenberg-Marquardt often takes nearly the same first step.
    for (const [m, , color] of [METHODS[1], METHODS[0], METHODS[2]]) {
      const run = s.runs[m];
      if (!run) continue;
      ctx.strokeStyle = color;
      ctx.lineWidth = m === 'gn' ? 6 : 2;
      ctx.beginPath();
      run.iterates.forEach(([x, y], i) => (i ? ctx.lineTo(...view.toScreen(x, y)) : ctx.moveTo(...view.toScreen(x, y))));
      ctx.stroke();
      for (const p of run.iterates) drawDot(view, p, color, 3.5);
    }
    // Legend.
    ctx.font = '13px system-ui, sans-serif';
    METHODS.forEach(([m, name, color], i) => {
      if (!s.runs[m]) return;
      ctx.fillStyle = 'rgba(255, 255, 255, 0.85)';
      ctx.fillRect(8, 8 + 20 * i, 190, 20);
      ctx.fillStyle = color;
      ctx.fillRect(14, 15 + 20 * i, 18, 6);
      ctx.fillStyle = '#222';
      ctx.fillText(`${name} (${s.runs[m].iterations} it.)`, 38, 23 + 20 * i);
    });
    drawTarget(view, s.start, { reached: true, radius: 9 });
    drawLabel(view, s.start, 'start', { dx: 12, dy: 16 });
  }

  function frame() {
    if (s.dirty) {
      solve();
      s.dirty = false;
      const runs = METHODS.filter(([m]) => s.runs[m]);
      panel.update({
        status: runs.map(([m]) => `${m}: ${s.runs[m].status}`).join(', ') || 'no method selected',
        iterations: runs.map(([m]) => `${m} ${s.runs[m].iterations}`).join(' · '),
        cost: runs.length ? Math.min(...runs.map(([m]) => s.runs[m].cost)) : undefined,
        timeMs: runs.reduce((t, [m]) => t + s.runs[m].timeMs, 0),
        ok: runs.length ? runs.every(([m]) => s.runs[m].converged) : null,
        note: runs.map(([m]) => `${m}: F = ${formatNumber(s.runs[m].cost)} at (${s.runs[m].x.map((v) => v.toFixed(3)).join(', ')})`).join('; '),
      });
      panel.plot(runs.map(([m, , color]) => ({ label: m, color, values: s.runs[m].costs })));
    }
    draw();
    return false;
  }

  return {
    frame,
    state: () => ({
      start: [...s.start],
      target: [...MINIMUM],
      tip: null,
      stepSize: s.stepSize,
      maxIterations: s.maxIterations,
      runs: Object.fromEntries(Object.entries(s.runs).map(([m, r]) => [m, { ...r, iterateCount: r.iterates.length }])),
      lastResult: s.runs.lm ?? Object.values(s.runs)[0] ?? null,
    }),
    dispose() {
      detachDrag();
    },
  };
}
