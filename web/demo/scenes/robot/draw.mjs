// robot/draw.mjs — draws the URDF robot scene: ground, the primitive <visual> shapes (box,
// cylinder, sphere) as wireframes in their link frames, every link as a bone between joint
// origins (mesh links included), joints coloured by how near their limits they are, the tool
// frame, and the target gizmo (frame axes and the rotation ring).
import { drawBone, drawGround, drawJointDisc, drawSky, line } from '../../draw3d.mjs';
import { axes, rotate } from '../../quat.mjs';

export const RING = 46;  // CSS pixel radius of the rotation ring around the target
const AXIS_COLORS = ['#d7263d', '#1c9a4a', '#2f6fd0'];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];

/** Joint colour by the fraction of its range left to the nearer limit. */
export const limitColor = (f) => (f < 0.05 ? [215, 38, 61] : f < 0.15 ? [240, 160, 40] : [250, 250, 250]);

/** Circle of radius r in the plane spanned by local axes a and b at height h along the third, 16 pieces. */
function circle(place, r, h, [a, b, c]) {
  const pts = [];
  for (let k = 0; k <= 16; ++k) {
    const t = (k / 16) * 2 * Math.PI, p = [0, 0, 0];
    p[a] = r * Math.cos(t);
    p[b] = r * Math.sin(t);
    p[c] = h;
    pts.push(place(p));
  }
  return pts.slice(1).map((p, k) => [pts[k], p]);
}

/** Wireframe segments (world points) of one primitive visual at its link frame {p, q}; [] for meshes. */
export function shapeSegments(v, frame) {
  const place = (local) => add(frame.p, rotate(frame.q, add(v.origin.translation, rotate(v.origin.rotation, local))));
  if (v.shape === 'box') {
    const [x, y, z] = v.size.map((d) => d / 2);
    const c = [[-x, -y, -z], [x, -y, -z], [x, y, -z], [-x, y, -z], [-x, -y, z], [x, -y, z], [x, y, z], [-x, y, z]].map(place);
    return [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4], [0, 4], [1, 5], [2, 6], [3, 7]].map(([a, b]) => [c[a], c[b]]);
  }
  if (v.shape === 'cylinder') {
    const [r, len] = v.size, h = len / 2;
    const sides = [0, 1, 2, 3].map((k) => {
      const t = (k / 4) * 2 * Math.PI;
      return [place([r * Math.cos(t), r * Math.sin(t), -h]), place([r * Math.cos(t), r * Math.sin(t), h])];
    });
    return [...circle(place, r, -h, [0, 1, 2]), ...circle(place, r, h, [0, 1, 2]), ...sides];
  }
  if (v.shape === 'sphere') {
    const r = v.size[0];
    return [...circle(place, r, 0, [0, 1, 2]), ...circle(place, r, 0, [0, 2, 1]), ...circle(place, r, 0, [1, 2, 0])];
  }
  return [];
}

function drawVisuals(ctx, cam, model) {
  const { sk } = model;
  const link = new Map(sk.effectorNames.map((name, i) => [name, i]));
  ctx.strokeStyle = 'rgba(52, 104, 178, 0.85)';
  ctx.lineWidth = 1.3;
  ctx.beginPath();
  for (const v of sk.urdfVisuals) {
    if (!link.has(v.link)) continue;
    for (const [a, b] of shapeSegments(v, model.linkFrame(link.get(v.link)))) {
      const pa = cam.project(a), pb = cam.project(b);
      if (pa[2] < cam.near || pb[2] < cam.near) continue;
      ctx.moveTo(pa[0], pa[1]);
      ctx.lineTo(pb[0], pb[1]);
    }
  }
  ctx.stroke();
}

/** Bones from each joint's parent origin to its own origin, and joint discs, depth-sorted. */
function drawLinks(ctx, cam, model, size) {
  const { sk } = model;
  const index = new Map(sk.jointNames.map((n, i) => [n, i]));
  const items = [];
  sk.joints.forEach((j, i) => {
    const p = cam.project(model.jointPosition(i));
    if (j.parent !== '') {
      const pa = cam.project(model.jointPosition(index.get(j.parent)));
      items.push({ bone: true, pa, pb: p, depth: (pa[2] + p[2]) / 2 });
    }
    if (j.type !== 'fixed') items.push({ bone: false, p, depth: p[2] - 0.02, j });
  });
  items.sort((a, b) => b.depth - a.depth);
  for (const it of items) {
    if ((it.bone ? Math.min(it.pa[2], it.pb[2]) : it.p[2]) < cam.near) continue;
    if (it.bone) {
      drawBone(ctx, it.pa, it.pb, Math.max(3, 0.45 * size * cam.pixelsPerMeter(it.depth)), [226, 230, 236]);
      continue;
    }
    const { j } = it;
    const f = j.dofCount ? Math.min(...Array.from({ length: j.dofCount }, (_, k) => model.limitFraction(j.firstDof + k))) : 0.5;
    drawJointDisc(ctx, it.p, Math.max(3, 0.22 * size * cam.pixelsPerMeter(it.depth)), 0, limitColor(f));
  }
}

function drawFrame(ctx, cam, at, q, length, width) {
  const o = cam.project(at);
  if (o[2] < cam.near) return;
  axes(q).forEach((ax, k) => {
    ctx.strokeStyle = AXIS_COLORS[k];
    ctx.lineWidth = width;
    line(ctx, o, cam.project(at.map((v, i) => v + length * ax[i])));
  });
}

function drawGizmo(ctx, cam, model, active, size) {
  const { s } = model;
  const c = cam.project(s.target);
  if (c[2] < cam.near) return;
  ctx.strokeStyle = active === 'rotate' ? '#e06c00' : 'rgba(47, 111, 208, 0.75)';
  ctx.lineWidth = active === 'rotate' ? 4 : 3;
  ctx.beginPath();
  ctx.arc(c[0], c[1], RING, 0, 2 * Math.PI);
  ctx.stroke();
  if (s.useOrientation) drawFrame(ctx, cam, s.target, s.orientation, 1.2 * size, 3);
  ctx.fillStyle = active === 'move' ? '#e06c00' : s.lastResult && !s.lastResult.reached ? '#d7263d' : '#1c9a4a';
  ctx.beginPath();
  ctx.arc(c[0], c[1], 7, 0, 2 * Math.PI);
  ctx.fill();
}

/**
 * `cam` projects the camera's (y-up) space, `wcam` the robot's z-up world; `size` (m) scales
 * bones, discs and frames to the robot (a tenth of its reach).
 */
export function drawScene(view, cam, wcam, model, { active, size }) {
  cam.update(view.width, view.height);
  const ctx = drawSky(view);
  drawGround(ctx, cam, { extent: Math.max(1, Math.ceil(10 * size)), step: 0.1 });
  drawVisuals(ctx, wcam, model);
  drawLinks(ctx, wcam, model, size);
  drawFrame(ctx, wcam, model.toolPosition(), model.toolOrientation(), 0.8 * size, 1.5);
  drawGizmo(ctx, wcam, model, active, size);
}
