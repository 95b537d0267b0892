// arm7/draw.mjs — draws the 3D arm scene: ground, links (depth-sorted capsules), joints coloured
// by how near their limits they are, the tool frame, and the target gizmo (frame axes and the
// rotation ring).
import { drawBone, drawGround, drawJointDisc, drawSky, line } from '../../draw3d.mjs';
import { axes } from '../../quat.mjs';

export const RING = 46;  // CSS pixel radius of the rotation ring around the target
const AXIS_COLORS = ['#d7263d', '#1c9a4a', '#2f6fd0'];

/** Joint colour by the fraction of its range left to the nearer limit. */
export const limitColor = (f) => (f < 0.05 ? [215, 38, 61] : f < 0.15 ? [240, 160, 40] : [250, 250, 250]);

function segments(model) {
  const { sk } = model;
  const index = new Map(sk.jointNames.map((n, i) => [n, i]));
  const segs = sk.joints.filter((j) => j.parent !== '').map((j) => [model.jointPosition(index.get(j.parent)), model.jointPosition(index.get(j.name)), index.get(j.parent)]);
  sk.effectors.forEach((e) => segs.push([model.jointPosition(index.get(e.joint)), model.toolPositionOf(e.name), index.get(e.joint)]));
  // A pedestal from the ground up to each root joint.
  sk.joints.forEach((j, i) => {
    if (j.parent !== '') return;
    const p = model.jointPosition(i), g = [...p];
    g[model.zUp ? 2 : 1] = 0;
    segs.push([g, p, i]);
  });
  return segs;
}

function drawArm(ctx, cam, model) {
  const { sk } = model;
  const items = segments(model).map(([a, b, j]) => {
    const pa = cam.project(a), pb = cam.project(b);
    return { bone: true, pa, pb, depth: (pa[2] + pb[2]) / 2, j };
  });
  sk.joints.forEach((jt, i) => {
    const p = cam.project(model.jointPosition(i));
    items.push({ bone: false, p, depth: p[2] - 0.02, i, jt });
  });
  items.sort((a, b) => b.depth - a.depth);
  for (const it of items) {
    if (it.bone) {
      drawBone(ctx, it.pa, it.pb, Math.max(3, 0.07 * cam.pixelsPerMeter(it.depth)), [226, 230, 236]);
      continue;
    }
    const f = it.jt.dofCount ? Math.min(...Array.from({ length: it.jt.dofCount }, (_, k) => model.limitFraction(it.jt.firstDof + k))) : 0.5;
    drawJointDisc(ctx, it.p, Math.max(3, 0.04 * cam.pixelsPerMeter(it.depth)), 0, limitColor(f));
  }
}

function drawFrame(ctx, cam, at, q, length, width) {
  const o = cam.project(at);
  axes(q).forEach((ax, k) => {
    ctx.strokeStyle = AXIS_COLORS[k];
    ctx.lineWidth = width;
    line(ctx, o, cam.project(at.map((v, i) => v + length * ax[i])));
  });
}

function drawGizmo(ctx, cam, model, active) {
  const { s } = model;
  const c = cam.project(s.target);
  if (c[2] < cam.near) return;
  ctx.strokeStyle = active === 'rotate' ? '#e06c00' : 'rgba(47, 111, 208, 0.75)';
  ctx.lineWidth = active === 'rotate' ? 4 : 3;
  ctx.beginPath();
  ctx.arc(c[0], c[1], RING, 0, 2 * Math.PI);
  ctx.stroke();
  if (s.useOrientation) drawFrame(ctx, cam, s.target, s.orientation, 0.12, 3);
  ctx.fillStyle = active === 'move' ? '#e06c00' : s.lastResult && !s.lastResult.reached ? '#d7263d' : '#1c9a4a';
  ctx.beginPath();
  ctx.arc(c[0], c[1], 7, 0, 2 * Math.PI);
  ctx.fill();
}

/** `cam` projects the camera's (y-up) space, `wcam` the skeleton's world (see worldCamera). */
export function drawScene(view, cam, wcam, model, { active, playing }) {
  cam.update(view.width, view.height);
  const ctx = drawSky(view);
  drawGround(ctx, cam, { extent: 1, step: 0.1 });
  drawArm(ctx, wcam, model);
  if (model.s.useOrientation) drawFrame(ctx, wcam, model.toolPosition(), model.toolOrientation(), 0.08, 1.5);
  if (!playing) drawGizmo(ctx, wcam, model, active);
}
