// view.mjs — a canvas that fills its container: keeps the backing store at the CSS size times
// devicePixelRatio, maps world coordinates (y up) to CSS pixels, and turns pointer events (mouse,
// touch and pen alike) into world-space drag callbacks. Knows nothing about Articulate.

/**
 * Creates a view on `canvas`. `fit` is the world rectangle {xMin, xMax, yMin, yMax} that must stay
 * visible; the scale is uniform, so the longer side of the container shows more than asked.
 * `onResize()` is called after every size change (redraw there).
 */
export function createView(canvas, { fit, onResize }) {
  const ctx = canvas.getContext('2d');
  const view = {
    canvas,
    ctx,
    width: 1,  // CSS pixels
    height: 1,
    dpr: 1,
    scale: 1,  // CSS pixels per world unit
    originX: 0,  // CSS pixel of world x = 0
    originY: 0,
    fit: { ...fit },
    /** World point -> CSS pixel within the canvas. */
    toScreen(x, y) {
      return [view.originX + x * view.scale, view.originY - y * view.scale];
    },
    /** CSS pixel within the canvas -> world point. */
    toWorld(px, py) {
      return [(px - view.originX) / view.scale, (view.originY - py) / view.scale];
    },
    /** World point -> viewport (client) coordinates, as used by mouse events. */
    toClient(x, y) {
      const r = canvas.getBoundingClientRect();
      const [px, py] = view.toScreen(x, y);
      return [r.left + px, r.top + py];
    },
    /** Clears the canvas and sets a CSS-pixel transform for drawing. */
    begin() {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
      return ctx;
    },
    /** World rectangle currently visible. */
    visible() {
      const [xMin, yMax] = view.toWorld(0, 0);
      const [xMax, yMin] = view.toWorld(view.width, view.height);
      return { xMin, xMax, yMin, yMax };
    },
  };

  function layout() {
    const rect = canvas.getBoundingClientRect();
    view.width = Math.max(1, rect.width);
    view.height = Math.max(1, rect.height);
    view.dpr = window.devicePixelRatio || 1;
    const w = Math.round(view.width * view.dpr), h = Math.round(view.height * view.dpr);
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
    const { xMin, xMax, yMin, yMax } = view.fit;
    view.scale = Math.min(view.width / (xMax - xMin), view.height / (yMax - yMin));
    view.originX = view.width / 2 - ((xMin + xMax) / 2) * view.scale;
    view.originY = view.height / 2 + ((yMin + yMax) / 2) * view.scale;
    onResize?.();
  }
  const observer = new ResizeObserver(layout);
  observer.observe(canvas);
  // devicePixelRatio changes (browser zoom, moving to another screen) do not resize the element.
  const dprQuery = () => matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
  let query = dprQuery();
  const onDpr = () => {
    layout();
    query.removeEventListener('change', onDpr);
    query = dprQuery();
    query.addEventListener('change', onDpr);
  };
  query.addEventListener('change', onDpr);
  layout();
  view.layout = layout;
  view.dispose = () => {
    observer.disconnect();
    query.removeEventListener('change', onDpr);
  };
  return view;
}

/**
 * Pointer dragging on a view: `pick(world)` decides on pointerdown whether a drag starts (return
 * false to ignore), `move(world)` follows the pointer. Pointer capture keeps the drag alive when
 * the pointer leaves the canvas; `touch-action: none` in the CSS stops touch scrolling.
 * Returns a function that removes the listeners.
 */
export function attachDrag(view, { pick, move, end }) {
  const { canvas } = view;
  let active = null;
  const world = (e) => {
    const r = canvas.getBoundingClientRect();
    return view.toWorld(e.clientX - r.left, e.clientY - r.top);
  };
  const down = (e) => {
    if (active !== null || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const p = world(e);
    if (pick && pick(p) === false) return;
    active = e.pointerId;
    canvas.setPointerCapture?.(e.pointerId);
    e.preventDefault();
    move(p);
  };
  const moveListener = (e) => {
    if (e.pointerId !== active) return;
    e.preventDefault();
    move(world(e));
  };
  const up = (e) => {
    if (e.pointerId !== active) return;
    active = null;
    end?.();
  };
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', moveListener);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  return () => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', moveListener);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('pointercancel', up);
  };
}
