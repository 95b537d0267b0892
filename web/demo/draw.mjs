// draw.mjs — canvas drawing helpers in world coordinates for the demo scenes (links, joints,
// targets, arrows, grid). Drawing stays here, out of the library wrapper (web/src/).

export const COLORS = {
  link: '#2f4858',
  ghost: 'rgba(47, 72, 88, 0.28)',
  joint: '#f6f7f9',
  tip: '#ff7a00',
  target: '#1c9a4a',
  unreachable: '#d7263d',
  reach: 'rgba(70, 140, 220, 0.13)',
  reachEdge: 'rgba(70, 140, 220, 0.55)',
  grid: 'rgba(0, 0, 0, 0.06)',
  axis: 'rgba(0, 0, 0, 0.25)',
  arrow1: '#7b2cbf',
  arrow2: '#0096c7',
};

/** Light grid with 1-unit lines and the axes. */
export function drawGrid(view, step = 0.5) {
  const { ctx } = view;
  const { xMin, xMax, yMin, yMax } = view.visible();
  ctx.lineWidth = 1;
  ctx.strokeStyle = COLORS.grid;
  ctx.beginPath();
  for (let x = Math.ceil(xMin / step) * step; x <= xMax; x += step) {
    const [px] = view.toScreen(x, 0);
    ctx.moveTo(px, 0);
    ctx.lineTo(px, view.height);
  }
  for (let y = Math.ceil(yMin / step) * step; y <= yMax; y += step) {
    const [, py] = view.toScreen(0, y);
    ctx.moveTo(0, py);
    ctx.lineTo(view.width, py);
  }
  ctx.stroke();
  ctx.strokeStyle = COLORS.axis;
  ctx.beginPath();
  const [ox, oy] = view.toScreen(0, 0);
  ctx.moveTo(0, oy);
  ctx.lineTo(view.width, oy);
  ctx.moveTo(ox, 0);
  ctx.lineTo(ox, view.height);
  ctx.stroke();
}

/** A chain of thick links through world points [[x, y], ...] with round joints. */
export function drawChain(view, points, { color = COLORS.link, width = 10, joints = true } = {}) {
  const { ctx } = view;
  const screen = points.map(([x, y]) => view.toScreen(x, y));
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath();
  screen.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
  ctx.stroke();
  if (!joints) return;
  for (const [x, y] of screen.slice(0, -1)) {
    ctx.fillStyle = COLORS.joint;
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(x, y, width * 0.45, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
}

/** A filled dot of `radius` CSS pixels at a world point. */
export function drawDot(view, [x, y], color, radius = 6) {
  const { ctx } = view;
  const [px, py] = view.toScreen(x, y);
  ctx.fillStyle = color;
  ctx.beginPath();
  ctx.arc(px, py, radius, 0, 2 * Math.PI);
  ctx.fill();
}

/** A drag handle: a ring with a cross, green when reached, red (with an X) when not. */
export function drawTarget(view, [x, y], { reached = true, radius = 13 } = {}) {
  const { ctx } = view;
  const [px, py] = view.toScreen(x, y);
  const color = reached ? COLORS.target : COLORS.unreachable;
  ctx.lineWidth = 3;
  ctx.strokeStyle = color;
  ctx.beginPath();
  ctx.arc(px, py, radius, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.lineWidth = 2;
  ctx.beginPath();
  if (reached) {
    ctx.moveTo(px - radius - 5, py);
    ctx.lineTo(px - radius + 5, py);
    ctx.moveTo(px + radius - 5, py);
    ctx.lineTo(px + radius + 5, py);
    ctx.moveTo(px, py - radius - 5);
    ctx.lineTo(px, py - radius + 5);
    ctx.moveTo(px, py + radius - 5);
    ctx.lineTo(px, py + radius + 5);
  } else {
    const d = radius * 0.6;
    ctx.moveTo(px - d, py - d);
    ctx.lineTo(px + d, py + d);
    ctx.moveTo(px + d, py - d);
    ctx.lineTo(px - d, py + d);
  }
  ctx.stroke();
}

/** Dashed line between two world points. */
export function drawDashed(view, a, b, color) {
  const { ctx } = view;
  ctx.save();
  ctx.setLineDash([6, 5]);
  ctx.lineWidth = 2;
  ctx.strokeStyle = color;
  ctx.beginPath();
  ctx.moveTo(...view.toScreen(...a));
  ctx.lineTo(...view.toScreen(...b));
  ctx.stroke();
  ctx.restore();
}

/**
 * Arrow from world point `from` along world vector `v`, with an optional label beyond its head;
 * `boxes` (shared between calls) keeps labels from overlapping each other.
 */
export function drawArrow(view, from, v, color, label = '', boxes = []) {
  const { ctx } = view;
  const [x0, y0] = view.toScreen(from[0], from[1]);
  const [x1, y1] = view.toScreen(from[0] + v[0], from[1] + v[1]);
  const angle = Math.atan2(y1 - y0, x1 - x0), len = Math.hypot(x1 - x0, y1 - y0);
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  ctx.lineWidth = 3;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  if (len > 2) {
    const head = Math.min(12, len * 0.5);
    ctx.beginPath();
    ctx.moveTo(x1, y1);
    ctx.lineTo(x1 - head * Math.cos(angle - 0.4), y1 - head * Math.sin(angle - 0.4));
    ctx.lineTo(x1 - head * Math.cos(angle + 0.4), y1 - head * Math.sin(angle + 0.4));
    ctx.closePath();
    ctx.fill();
  }
  if (label) {
    ctx.font = '13px system-ui, sans-serif';
    const right = Math.cos(angle) >= 0;
    drawLabel(view, [from[0] + v[0], from[1] + v[1]], label, { color, dx: right ? 8 : -8 - ctx.measureText(label).width, dy: Math.sin(angle) > 0 ? 16 : -6, boxes });
  }
}

/**
 * Text at a world point (CSS-pixel offset dx, dy), kept inside the canvas. `avoid`: world points
 * (e.g. joints of a chain) the text box must not cover; the label then tries the other sides.
 * Returns the box drawn {x, y, w, h} (CSS pixels) so callers can skip colliding labels.
 */
export function drawLabel(view, [x, y], text, { color = '#333', dx = 8, dy = -8, font = '13px system-ui, sans-serif', avoid = [], boxes = null } = {}) {
  const { ctx } = view;
  const [px, py] = view.toScreen(x, y);
  ctx.font = font;
  const w = ctx.measureText(text).width, h = 13;
  const near = avoid.map(([ax, ay]) => view.toScreen(ax, ay));
  const place = (ox, oy) => {
    const lx = Math.min(Math.max(4, px + ox), view.width - w - 4);
    const ly = Math.min(Math.max(h + 2, py + oy), view.height - 4);
    return { x: lx, y: ly - h, w, h };
  };
  const hits = (b) => near.some(([ax, ay]) => ax > b.x - 8 && ax < b.x + b.w + 8 && ay > b.y - 8 && ay < b.y + b.h + 8) ||
    (boxes ?? []).some((o) => b.x < o.x + o.w && o.x < b.x + b.w && b.y < o.y + o.h && o.y < b.y + b.h);
  const tries = [[dx, dy], [-Math.abs(dx) - w, dy], [dx, -dy + h], [-Math.abs(dx) - w, -dy + h]];
  const box = tries.map(([ox, oy]) => place(ox, oy)).find((b) => !hits(b));
  if (!box) return null;  // every side collides: hide it
  ctx.fillStyle = color;
  ctx.fillText(text, box.x, box.y + box.h);
  boxes?.push(box);
  return box;
}

/**
 * A joint-limit arc at world point `at`: the allowed range [lower, upper] (radians, relative to
 * the parent direction `base`) as a thin arc of `radius` world units, red when `value` is within
 * 10 % of the range from a limit. Unbounded joints draw nothing.
 */
export function drawLimitArc(view, at, base, lower, upper, value, radius) {
  if (!Number.isFinite(lower) || !Number.isFinite(upper)) return;
  const { ctx } = view;
  const [px, py] = view.toScreen(at[0], at[1]);
  const near = Math.min(value - lower, upper - value) < 0.1 * (upper - lower);
  ctx.strokeStyle = near ? COLORS.unreachable : 'rgba(47, 72, 88, 0.45)';
  ctx.lineWidth = near ? 3 : 2;
  ctx.beginPath();
  // Canvas angles run clockwise (y down): negate.
  ctx.arc(px, py, radius * view.scale, -(base + upper), -(base + lower));
  ctx.stroke();
}
