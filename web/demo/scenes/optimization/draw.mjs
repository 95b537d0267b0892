// optimization/draw.mjs — the contour plot of F with axes and ticks, each method's iterates
// (up to the shown count), the minimum, the start point and a legend.
import { drawDot, drawLabel, drawTarget } from '../../draw.mjs';
import { F, METHODS, MINIMUM } from './model.mjs';

/** Contour image of F for the view (cached by canvas size). */
export function createContours(view) {
  let background = null, key = '';
  return () => {
    const k = `${view.canvas.width}x${view.canvas.height}`;
    if (k === key) return background;
    const w = view.canvas.width, h = view.canvas.height;
    const image = new ImageData(w, h);
    const band = new Float64Array(w * h);
    for (let j = 0; j < h; ++j) {
      for (let i = 0; i < w; ++i) {
        const [x, y] = view.toWorld(i / view.dpr, j / view.dpr);
        band[j * w + i] = Math.floor(2 * Math.log10(F(x, y) + 1e-3));  // two levels per decade
      }
    }
    for (let q = 0; q < w * h; ++q) {
      const b = band[q], t = Math.min(1, Math.max(0, (b + 6) / 14));
      const edge = (q % w + 1 < w && band[q + 1] !== b) || (q + w < w * h && band[q + w] !== b);
      image.data.set(edge ? [90, 100, 120, 255] : [248 - 70 * t, 250 - 45 * t, 252 - 12 * t, 255], 4 * q);
    }
    background = image;
    key = k;
    return image;
  };
}

/** x and y axes through the origin with a tick and number at every integer. */
function drawAxes(view) {
  const { ctx } = view;
  const { xMin, xMax, yMin, yMax } = view.visible();
  const [ox, oy] = view.toScreen(0, 0);
  ctx.strokeStyle = 'rgba(30, 40, 50, 0.6)';
  ctx.fillStyle = 'rgba(30, 40, 50, 0.8)';
  ctx.lineWidth = 1;
  ctx.font = '11px system-ui, sans-serif';
  ctx.beginPath();
  ctx.moveTo(0, oy);
  ctx.lineTo(view.width, oy);
  ctx.moveTo(ox, 0);
  ctx.lineTo(ox, view.height);
  for (let x = Math.ceil(xMin); x <= xMax; ++x) {
    const [px] = view.toScreen(x, 0);
    ctx.moveTo(px, oy - 4);
    ctx.lineTo(px, oy + 4);
    if (x !== 0) ctx.fillText(String(x), px - 3, oy + 15);
  }
  for (let y = Math.ceil(yMin); y <= yMax; ++y) {
    const [, py] = view.toScreen(0, y);
    ctx.moveTo(ox - 4, py);
    ctx.lineTo(ox + 4, py);
    if (y !== 0) ctx.fillText(String(y), ox + 7, py + 4);
  }
  ctx.stroke();
  ctx.fillText('x', view.width - 12, oy - 6);
  ctx.fillText('y', ox - 12, 12);
}

/** The legend in the bottom-right corner (far from the start point and the minimum); returns its box. */
function drawLegend(view, s) {
  const { ctx } = view;
  ctx.font = '13px system-ui, sans-serif';
  const rows = METHODS.filter(([m]) => s.runs[m]).map(([m, name, color]) => {
    const run = s.runs[m];
    return [`${name} (${run.iterations} it.${run.diverged ? ', diverged' : ''})`, color];
  });
  const w = Math.max(0, ...rows.map(([text]) => ctx.measureText(text).width)) + 44, h = 20 * rows.length;
  const x = view.width - w - 8, y = view.height - h - 8;
  rows.forEach(([text, color], i) => {
    ctx.fillStyle = 'rgba(255, 255, 255, 0.9)';
    ctx.fillRect(x, y + 20 * i, w, 20);
    ctx.fillStyle = color;
    ctx.fillRect(x + 6, y + 7 + 20 * i, 18, 6);
    ctx.fillStyle = '#222';
    ctx.fillText(text, x + 30, y + 15 + 20 * i);
  });
  return { x, y, w, h };
}

export function drawScene(view, model, contours) {
  const { s } = model;
  const ctx = view.begin();
  ctx.putImageData(contours(), 0, 0);
  ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
  drawAxes(view);
  drawDot(view, MINIMUM, '#17803d', 5);
  const boxes = [];
  // Gauss-Newton first and wide: Levenberg-Marquardt often takes nearly the same first step.
  for (const [m, , color] of [METHODS[1], METHODS[0], METHODS[2]]) {
    const run = s.runs[m];
    if (!run) continue;
    const pts = run.iterates.slice(0, s.shown + 1).filter((p) => p.every(Number.isFinite));
    ctx.strokeStyle = color;
    ctx.lineWidth = m === 'gn' ? 6 : 2;
    ctx.beginPath();
    pts.forEach(([x, y], i) => (i ? ctx.lineTo(...view.toScreen(x, y)) : ctx.moveTo(...view.toScreen(x, y))));
    ctx.stroke();
    for (const p of pts) drawDot(view, p, color, 3.5);
  }
  boxes.push(drawLegend(view, s));
  drawTarget(view, s.start, { reached: true, radius: 9 });
  drawLabel(view, s.start, 'start', { dx: 12, dy: 16, boxes });
  // Above the x axis: its tick numbers sit below it.
  drawLabel(view, MINIMUM, 'minimum (37/23, 2/23)', { color: '#17803d', dx: 10, dy: -12, boxes });
}
