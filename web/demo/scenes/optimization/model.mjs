// optimization/model.mjs — the least-squares problem of scene 3 and its runs (no drawing, no DOM):
//   F(x, y) = (3x + 2y - 5)^2 + (4x - 5y - 6)^2, minimum at (37/23, 2/23),
// solved from the start point by steepest descent, Gauss-Newton and Levenberg-Marquardt with
// ik.leastSquares(..., {history: true}); `shown` limits the iterates drawn (single-stepping).
export const residuals = (p) => [3 * p[0] + 2 * p[1] - 5, 4 * p[0] - 5 * p[1] - 6];
const jacobian = () => [[3, 2], [4, -5]];
export const F = (x, y) => (3 * x + 2 * y - 5) ** 2 + (4 * x - 5 * y - 6) ** 2;
export const MINIMUM = [37 / 23, 2 / 23];
export const METHODS = [
  ['sd', 'steepest descent', '#d77a00'],
  ['gn', 'Gauss-Newton', '#7b2cbf'],
  ['lm', 'Levenberg-Marquardt', '#2f6fd0'],
];

export function createModel(ik) {
  const s = {
    start: [-1.2, 2.2],
    enabled: { sd: true, gn: true, lm: true },
    stepSize: 1,
    lineSearch: true,
    maxIterations: 50,
    shown: Infinity,  // iterations drawn (Infinity: all); single-stepping counts up from 0
    runs: {},  // method -> {status, iterations, cost, timeMs, iterates: [[x, y], ...], costs}
    dirty: true,
  };
  function run(m) {
    const t0 = performance.now();
    const r = ik.leastSquares(residuals, s.start, {
      method: m, jacobian, history: true, stepSize: s.stepSize, lineSearch: s.lineSearch, maxIterations: s.maxIterations,
    });
    const timeMs = performance.now() - t0;
    const accepted = r.history.filter((h) => h.accepted || !s.lineSearch);
    return {
      status: r.status, converged: r.converged, iterations: r.iterations, cost: r.cost, timeMs, x: Array.from(r.x),
      iterates: [[...s.start], ...accepted.map((h) => Array.from(h.x))],
      costs: [r.initialCost, ...r.history.map((h) => h.cost)],
      diverged: !Number.isFinite(r.cost) || r.cost > r.initialCost,
    };
  }
  function solve() {
    s.runs = {};
    for (const [m] of METHODS) if (s.enabled[m]) s.runs[m] = run(m);
  }
  /** The longest run's iteration count (how far single-stepping can go). */
  const longest = () => Math.max(0, ...Object.values(s.runs).map((r) => r.iterates.length - 1));
  return { s, solve, longest };
}
