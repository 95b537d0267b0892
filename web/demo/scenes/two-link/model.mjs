// two-link/model.mjs — the two-link arm's state and solvers (no drawing, no DOM): the closed
// form (ik.twoLinkIK), the numerical LM solve warm-started from the current pose, forward
// kinematics with its formula, and the Jacobian.
export const L1 = 1, L2 = 0.8;
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));

export function createModel(ik) {
  const arm = ik.Skeleton.preset('two-link', { l1: L1, l2: L2 });
  const clip = ik.Clip.preset('arm-motion', arm);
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
    playing: false,
  };
  const tipOf = (d) => {
    const f = arm.forward(d).effectors;
    return [f[0], f[1]];
  };
  /** Base, elbow and tip of the arm at `d` as world points. */
  const points = (d) => {
    const f = arm.forward(d);
    return [[f.joints[0], f.joints[1]], [f.joints[3], f.joints[4]], [f.effectors[0], f.effectors[1]]];
  };
  /** The tip Jacobian's two columns [[dx/dθ1, dy/dθ1], [dx/dθ2, dy/dθ2]]. */
  const columns = (d) => {
    const J = arm.jacobian(d, 'tip');
    return [[J[0], J[2]], [J[1], J[3]]];
  };

  function solveAnalytic(x, y) {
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
  }

  function solveNumerical(x, y) {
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

  /** Solves for s.target with the chosen solver. */
  function solve() {
    const [x, y] = s.target;
    if (s.solver === 'analytic') solveAnalytic(x, y);
    else solveNumerical(x, y);
  }

  /** Forward kinematics of s.dofs with the worked formula; returns the formula text. */
  function forwardReport(status = 'forward kinematics') {
    const [a, b] = s.dofs;
    const x = L1 * Math.cos(a) + L2 * Math.cos(a + b), y = L1 * Math.sin(a) + L2 * Math.sin(a + b);
    s.reachable = true;
    s.ghost = null;
    s.costs = [];
    s.lastResult = { solver: 'forward', status, reached: true, iterations: 0, cost: 0, formula: [x, y] };
    return `x = l1 cos θ1 + l2 cos(θ1+θ2)\n  = ${L1}·cos(${a.toFixed(2)}) + ${L2}·cos(${(a + b).toFixed(2)}) = ${x.toFixed(3)}\n` +
      `y = l1 sin θ1 + l2 sin(θ1+θ2)\n  = ${L1}·sin(${a.toFixed(2)}) + ${L2}·sin(${(a + b).toFixed(2)}) = ${y.toFixed(3)}`;
  }

  const limitsOf = () => {
    const { lower, upper } = arm.limits;
    return [[lower[0], upper[0]], [lower[1], upper[1]]];
  };

  return { arm, clip, s, tipOf, points, columns, solve, forwardReport, limitsOf, wrap };
}
