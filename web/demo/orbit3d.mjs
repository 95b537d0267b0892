// orbit3d.mjs — pointer, wheel and touch input of the 3D scenes on top of camera3d.mjs: a
// pointer that lands on a handle drags it (the scene decides what that means), elsewhere it
// orbits; Shift-drag or the right/middle button pans; the wheel zooms toward the cursor; two
// fingers pinch-zoom and pan. Drag points are clamped inside the canvas, so a target cannot be
// dragged off it. Knows nothing about Articulate.

const MARGIN = 8;  // CSS pixels kept between a dragged handle and the canvas edge
const ORBIT_RATE = 0.008;  // radians per CSS pixel
export const DISTANCE_MIN = 0.4, DISTANCE_MAX = 30;

/** Pans the camera so the scene moves by (dx, dy) CSS pixels at the orbit center's depth. */
export function pan(cam, dx, dy) {
  const k = cam.distance / cam.focal;
  cam.center = cam.center.map((c, i) => c - k * (dx * cam.right[i] - dy * cam.up[i]));
  cam.update();
}

/** Zooms by `factor` (< 1: closer), keeping the world point under CSS pixel (px, py) in place. */
export function zoom(cam, factor, px = cam.width / 2, py = cam.height / 2) {
  const d = Math.min(DISTANCE_MAX, Math.max(DISTANCE_MIN, cam.distance * factor));
  const dx = px - cam.width / 2, dy = py - cam.height / 2;
  pan(cam, dx, dy);  // bring the point to the middle ...
  cam.distance = d;
  cam.update();
  pan(cam, -dx, -dy);  // ... zoom there, and move it back under the cursor
}

/** Points the camera at the bounding sphere of `points` (world, meters) so all of them show. */
export function fitCamera(cam, points) {
  const lo = [0, 1, 2].map((i) => Math.min(...points.map((p) => p[i])));
  const hi = [0, 1, 2].map((i) => Math.max(...points.map((p) => p[i])));
  cam.center = lo.map((v, i) => (v + hi[i]) / 2);
  const radius = Math.max(0.1, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2);
  cam.distance = Math.min(DISTANCE_MAX, (1.15 * radius) / Math.sin(cam.fov / 2));
  cam.update();
}

/**
 * Attaches the input to `canvas`. Callbacks: pick(px, py) -> handle id or null; start(id, px, py)
 * and drag(px, py) while a handle moves; end() on release; changed() after any camera change.
 * Returns {dispose(), active()}.
 */
export function attachOrbit(canvas, cam, { pick, start, drag, end, changed }) {
  const pointers = new Map();  // pointerId -> [px, py]
  let active = null;  // {id, kind: 'handle' | 'orbit' | 'pan' | 'pinch', x, y, spread?}
  const local = (e) => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  const clamp = ([px, py]) => [Math.min(cam.width - MARGIN, Math.max(MARGIN, px)), Math.min(cam.height - MARGIN, Math.max(MARGIN, py))];
  const pinchState = () => {
    const [a, b] = [...pointers.values()];
    return { kind: 'pinch', x: (a[0] + b[0]) / 2, y: (a[1] + b[1]) / 2, spread: Math.hypot(a[0] - b[0], a[1] - b[1]) || 1 };
  };
  function down(e) {
    const p = local(e);
    pointers.set(e.pointerId, p);
    canvas.setPointerCapture?.(e.pointerId);
    e.preventDefault();
    if (pointers.size === 2 && active?.kind !== 'handle') {
      active = pinchState();
      return;
    }
    if (active !== null) return;
    const id = e.button === 0 && !e.shiftKey ? pick(...p) : null;
    if (id !== null && id !== undefined) {
      active = { id: e.pointerId, kind: 'handle' };
      start(id, ...clamp(p));
    } else {
      active = { id: e.pointerId, kind: e.button === 0 && !e.shiftKey ? 'orbit' : 'pan', x: p[0], y: p[1] };
    }
    changed();
  }
  function move(e) {
    const p = local(e);
    if (!pointers.has(e.pointerId)) {
      canvas.style.cursor = pick(...p) !== null ? 'grab' : 'move';
      return;
    }
    pointers.set(e.pointerId, p);
    e.preventDefault();
    if (active?.kind === 'pinch') {
      if (pointers.size < 2) return;
      const next = pinchState();
      pan(cam, next.x - active.x, next.y - active.y);
      zoom(cam, active.spread / next.spread, next.x, next.y);
      active = next;
    } else if (active?.kind === 'handle' && e.pointerId === active.id) {
      drag(...clamp(p));
    } else if (active && e.pointerId === active.id) {
      if (active.kind === 'orbit') {
        cam.yaw -= (p[0] - active.x) * ORBIT_RATE;
        cam.pitch += (p[1] - active.y) * ORBIT_RATE;
        cam.update();
      } else {
        pan(cam, p[0] - active.x, p[1] - active.y);
      }
      [active.x, active.y] = p;
    }
    changed();
  }
  function up(e) {
    if (!pointers.delete(e.pointerId)) return;
    if (active?.kind === 'handle' && e.pointerId === active.id) end();
    if (active?.kind === 'pinch' || active?.id === e.pointerId) active = null;
    changed();
  }
  function wheel(e) {
    e.preventDefault();
    const [px, py] = local(e);
    zoom(cam, Math.exp(Math.max(-1, Math.min(1, e.deltaY * 0.0015))), px, py);
    changed();
  }
  const contextMenu = (e) => e.preventDefault();
  const listeners = [['pointerdown', down], ['pointermove', move], ['pointerup', up], ['pointercancel', up], ['wheel', wheel], ['contextmenu', contextMenu]];
  for (const [name, fn] of listeners) canvas.addEventListener(name, fn, name === 'wheel' ? { passive: false } : undefined);
  return {
    active: () => active,
    dispose() {
      for (const [name, fn] of listeners) canvas.removeEventListener(name, fn);
      canvas.style.cursor = '';
    },
  };
}
