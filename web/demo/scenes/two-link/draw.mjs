// two-link/draw.mjs — draws the two-link scene: the reachable annulus, the arm and its ghost
// (the other elbow), the target, joint-limit arcs, Jacobian arrows and labels placed away from
// the links.
import { COLORS, drawArrow, drawChain, drawDashed, drawDot, drawGrid, drawLabel, drawLimitArc, drawTarget } from '../../draw.mjs';
import { L1, L2 } from './model.mjs';

function drawWorkspace(view) {
  const { ctx } = view;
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
}

/** Limit arcs of both joints (only finite limits are drawn). */
function drawLimits(view, model, points) {
  const [[l0, u0], [l1, u1]] = model.limitsOf();
  const d = model.s.dofs;
  drawLimitArc(view, points[0], 0, l0, u0, d[0], 0.28);
  drawLimitArc(view, points[1], d[0], l1, u1, d[1], 0.22);
}

export function drawScene(view, model, { playing }) {
  const { s } = model;
  view.begin();
  drawGrid(view);
  drawWorkspace(view);
  if (s.ghost) drawChain(view, model.points(s.ghost), { color: COLORS.ghost, width: 8, joints: false });
  const points = model.points(s.dofs);
  const tip = points[2];
  drawLimits(view, model, points);
  if (s.mode === 'ik' && !playing) {
    if (!s.reachable) drawDashed(view, tip, s.target, COLORS.unreachable);
    drawTarget(view, s.target, { reached: s.reachable });
    if (!s.reachable) drawLabel(view, s.target, 'unreachable', { color: COLORS.unreachable, dx: 16, dy: -14, font: 'bold 14px system-ui, sans-serif' });
  }
  drawChain(view, points);
  if (s.showJacobian || playing) {
    const [c1, c2] = model.columns(s.dofs);
    const k = 0.5;  // world units of arrow per unit joint rate
    const boxes = [];
    drawArrow(view, tip, [k * c1[0], k * c1[1]], COLORS.arrow1, 'J·e1 (θ̇1)', boxes);
    drawArrow(view, tip, [k * c2[0], k * c2[1]], COLORS.arrow2, 'J·e2 (θ̇2)', boxes);
  }
  drawDot(view, tip, COLORS.tip, 6);
  // "base" goes opposite the first link, outside the ring's inner hole.
  const a = s.dofs[0] + Math.PI;
  drawLabel(view, [0.34 * Math.cos(a), 0.34 * Math.sin(a)], 'base', { color: '#777', dx: -14, dy: 4, avoid: points });
}
