// draw3d.mjs — drawing helpers of the 3D scenes on the 2D canvas, through a camera3d.mjs camera:
// sky, a fogged ground grid with world axes, lines and colours. Knows nothing about Articulate.

export const BACKGROUND = [244, 246, 249];
export const mix = (a, b, t) => a.map((v, i) => Math.round(v + (b[i] - v) * t));
export const rgb = (c, alpha = 1) => `rgba(${c[0]}, ${c[1]}, ${c[2]}, ${alpha})`;

export function line(ctx, a, b) {
  ctx.beginPath();
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.stroke();
}

/** Clears to a vertical sky gradient. */
export function drawSky(view) {
  const ctx = view.begin();
  const sky = ctx.createLinearGradient(0, 0, 0, view.height);
  sky.addColorStop(0, '#e9eef4');
  sky.addColorStop(1, rgb(BACKGROUND));
  ctx.fillStyle = sky;
  ctx.fillRect(0, 0, view.width, view.height);
  return ctx;
}

function drawGroundLines(ctx, cam, extent, step, depthRange) {
  const [dMin, dMax] = depthRange;
  ctx.lineCap = 'butt';
  for (let k = -extent; k <= extent + 1e-9; k += step) {
    const major = Math.abs(k - Math.round(k)) < 1e-9;
    for (const [a, b] of [[[k, 0, -extent], [k, 0, extent]], [[-extent, 0, k], [extent, 0, k]]]) {
      // Split each line so the far part can be drawn fainter than the near part.
      const pieces = 10;
      for (let i = 0; i < pieces; ++i) {
        const p = a.map((v, j) => v + ((b[j] - v) * i) / pieces), q = a.map((v, j) => v + ((b[j] - v) * (i + 1)) / pieces);
        const seg = cam.clipSegment(p, q);
        if (!seg) continue;
        const fog = Math.min(1, Math.max(0, ((seg[0][2] + seg[1][2]) / 2 - dMin) / (dMax - dMin || 1)));
        ctx.strokeStyle = `rgba(80, 70, 60, ${(major ? 0.42 : 0.2) * (1 - 0.75 * fog)})`;
        ctx.lineWidth = major ? 1.4 : 1;
        line(ctx, seg[0], seg[1]);
      }
    }
  }
}

/** The ground plane y = 0 (a quad and fogged grid lines) and the world x (red) and z (blue) axes. */
export function drawGround(ctx, cam, { extent = 2.5, step = 0.25 } = {}) {
  const corners = [[-extent, 0, -extent], [extent, 0, -extent], [extent, 0, extent], [-extent, 0, extent]].map((p) => cam.project(p));
  if (corners.every((c) => c[2] > cam.near)) {
    ctx.fillStyle = 'rgba(206, 196, 178, 0.35)';
    ctx.beginPath();
    corners.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    ctx.closePath();
    ctx.fill();
  }
  const depths = corners.map((c) => c[2]);
  drawGroundLines(ctx, cam, extent, step, [Math.min(...depths), Math.max(...depths)]);
  for (const [axis, color] of [[[0.5, 0, 0], 'rgba(200, 40, 40, 0.7)'], [[0, 0, 0.5], 'rgba(40, 80, 200, 0.7)']]) {
    const seg = cam.clipSegment([0, 0, 0], axis);
    if (!seg) continue;
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    line(ctx, seg[0], seg[1]);
  }
}

/** A capsule-looking bone from pa to pb ([px, py, depth]) of `width` CSS pixels in colour `base`. */
export function drawBone(ctx, pa, pb, width, base) {
  ctx.lineCap = 'round';
  ctx.strokeStyle = rgb(mix(base, [20, 24, 30], 0.45));
  ctx.lineWidth = width + 2;
  line(ctx, pa, pb);
  ctx.strokeStyle = rgb(base);
  ctx.lineWidth = width;
  line(ctx, pa, pb);
  // A highlight stripe along the upper side makes the capsule read as round.
  ctx.strokeStyle = rgb(mix(base, [255, 255, 255], 0.45), 0.55);
  ctx.lineWidth = width * 0.3;
  const dx = pb[0] - pa[0], dy = pb[1] - pa[1], len = Math.hypot(dx, dy) || 1;
  let nx = -dy / len, ny = dx / len;
  if (ny > 0) [nx, ny] = [-nx, -ny];
  const o = width * 0.22;
  line(ctx, [pa[0] + nx * o, pa[1] + ny * o], [pb[0] + nx * o, pb[1] + ny * o]);
}

/** A joint disc of radius r at p, faded by `fog` (0 near .. 1 far). */
export function drawJointDisc(ctx, p, r, fog, fill = [250, 250, 250]) {
  ctx.fillStyle = rgb(mix(fill, BACKGROUND, 0.3 * fog));
  ctx.strokeStyle = rgb(mix([30, 40, 50], BACKGROUND, 0.5 * fog));
  ctx.lineWidth = 1.2;
  ctx.beginPath();
  ctx.arc(p[0], p[1], r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
}
