// main.mjs — the demo shell: loads Articulate, switches scenes (picker + URL hash), runs the
// requestAnimationFrame loop, routes keyboard input to the scene, keeps undo / redo and the
// URL state, and publishes the read-only test hook.
//
// Scene modules (scenes/<name>/index.mjs) export `title`, `fit` (world rectangle to keep
// visible) and `create({ik, view, controls, panel, invalidate, onChange, setHelp, exportJSON,
// skeleton?})`, which returns { frame(now) -> boolean (true: keep animating), state(),
// snapshot(), restore(snap), key(e) -> handled?, dispose() } and, for skeleton scenes,
// skeleton / getPose() / setPose(dofs). 3D scenes also return toScreen(x, y, z) and
// toClient(x, y, z). Pointer handlers only record input and call invalidate(); the solve runs
// in frame(), inside requestAnimationFrame, so a burst of events costs one solve per frame.
// onChange() marks an undo step (end of a drag, a settings change).
//
// Test hook — window.articulateDemo, read-only (getters; assigning throws in strict mode):
//   ready, scene, frames, frameTimes (ms per frame, last 240), errors, state (scene snapshot
//   for tests), lastResult, tip, target, toClient(x, y[, z]), toCanvasPixel(x, y[, z]),
//   canUndo, canRedo, shareURL() (the URL that restores the current state), warmUpSolves (solves
//   the idle warm-up has run since the scene appeared).
import createArticulate from '../src/articulate.mjs';
import { createView } from './view.mjs';
import { createPanel } from './panel.mjs';
import { copyText, createHistory, encodeState, exportJSON, parseHash } from './share.mjs';

const SCENES = {
  'two-link': () => import('./scenes/two-link/index.mjs'),
  lamp: () => import('./scenes/lamp/index.mjs'),
  optimization: () => import('./scenes/optimization/index.mjs'),
  arm7: () => import('./scenes/arm7/index.mjs'),
  human: () => import('./scenes/human/index.mjs'),
  robot: () => import('./scenes/robot/index.mjs'),
};
const $ = (id) => document.getElementById(id);
const canvas = $('view'), controls = $('controls'), panelRoot = $('panel'), picker = $('scene-picker');
const help = $('scene-help'), loadStatus = $('load-status');
const box = { text: $('share-text'), message: (m) => ($('share-message').textContent = m) };

const errors = [];
addEventListener('error', (e) => errors.push(String(e.message)));
addEventListener('unhandledrejection', (e) => errors.push(String(e.reason?.message ?? e.reason)));

let current = null;  // {name, scene, view, panel}
const frameTimes = [], tickTimes = [];
const history = createHistory();
let frames = 0, ready = false, scheduled = false, restoring = false, lastFps = 0;

function invalidate() {
  if (scheduled) return;
  scheduled = true;
  requestAnimationFrame(tick);
}

/** Frame time and, while animating, the frame rate (updated four times a second). */
function measure(now, ms) {
  frameTimes.push(ms);
  if (frameTimes.length > 240) frameTimes.shift();
  tickTimes.push(now);
  while (tickTimes.length && now - tickTimes[0] > 1000) tickTimes.shift();
  if (now - lastFps < 250) return;
  lastFps = now;
  const recent = frameTimes.slice(-30), mean = recent.reduce((a, b) => a + b, 0) / recent.length;
  // A rate only means something while frames keep coming (drags, clips); idle pages draw nothing.
  current.panel.fps(`${mean.toFixed(1)} ms/frame${tickTimes.length >= 10 ? ` · ${tickTimes.length} fps` : ''}`);
}

function tick(now) {
  scheduled = false;
  if (!current) return;
  const t0 = performance.now();
  const again = current.scene.frame(now);
  measure(now, performance.now() - t0);
  frames += 1;
  if (again) invalidate();
}

function onChange() {
  if (restoring || !current) return;
  if (history.push(current.scene.snapshot())) updateUndo();
}
function updateUndo() {
  $('undo').disabled = !history.canUndo;
  $('redo').disabled = !history.canRedo;
}
function restore(snap) {
  if (!snap) return;
  restoring = true;
  try {
    current.scene.restore(snap);
  } finally {
    restoring = false;
  }
  updateUndo();
  invalidate();
}

/**
 * Throws an Error naming the field (`s.dofs[2]`) where `value` differs in shape from `like` (a
 * fresh snapshot of the same scene): same keys, same types, number arrays of the same length,
 * finite numbers.
 */
function checkShape(value, like, path = 's') {
  if (Array.isArray(like) && (like.length === 0 || typeof like[0] === 'string')) {
    // Lists of names (the human's pinned effectors) vary in length; the scene checks the names.
    if (!Array.isArray(value) || !value.every((v) => typeof v === 'string')) throw new Error(`${path}: expected an array of names`);
  } else if (Array.isArray(like)) {
    if (!Array.isArray(value) || value.length !== like.length) throw new Error(`${path}: expected an array of ${like.length}`);
    value.forEach((v, i) => checkShape(v, like[i], `${path}[${i}]`));
  } else if (like !== null && typeof like === 'object') {
    if (value === null || typeof value !== 'object' || Array.isArray(value)) throw new Error(`${path}: expected an object`);
    for (const key of Object.keys(value)) if (!Object.hasOwn(like, key)) throw new Error(`${path}.${key}: unknown field`);
    for (const key of Object.keys(like)) checkShape(value[key], like[key], `${path}.${key}`);
  } else if (typeof value !== typeof like || (typeof value === 'number' && !Number.isFinite(value))) {
    throw new Error(`${path}: expected ${typeof like === 'number' ? 'a finite number' : `a ${typeof like}`}`);
  }
}

/**
 * Restores a snapshot from a URL. A malformed one (wrong shape, or values the scene rejects on
 * its first frame) is reported in the share box and false is returned: the caller starts afresh.
 */
function tryRestore(snap) {
  try {
    checkShape(snap, current.scene.snapshot());
    restore(snap);
    current.scene.frame(performance.now());
    return true;
  } catch (e) {
    restoring = false;
    box.message(`the link's state was ignored: ${e.message}`);
    $('share').open = true;
    replaceHash(`#${current.name}`);
    return false;
  }
}

async function show(name, ik, { snap = null, skeleton = null } = {}) {
  if (!Object.hasOwn(SCENES, name)) name = 'two-link';
  const module = await SCENES[name]();
  if (current) {
    current.scene.dispose();
    current.view.dispose();
    current.panel.dispose();
  }
  controls.innerHTML = '';
  picker.value = name;
  document.title = `Articulate demo: ${module.title}`;
  const panel = createPanel(panelRoot);
  const holder = { scene: null };
  const view = createView(canvas, { fit: module.fit, onResize: () => holder.scene && invalidate() });
  const setHelp = (text) => help.textContent !== text && (help.textContent = text);
  const scene = module.create({ ik, view, controls, panel, invalidate, onChange, setHelp, skeleton, exportJSON: (f, t) => exportJSON(box, f, t) });
  holder.scene = scene;
  current = { name, scene, view, panel };
  history.reset(scene.snapshot());
  if (snap && !tryRestore(snap)) return show(name, ik, { skeleton });
  history.reset(scene.snapshot());
  updateUndo();
  if (parseHash(location.hash).name !== name || !snap) replaceHash(`#${name}`);
  invalidate();
  warmUp();
}
/**
 * While the page is idle after a scene appears: the panel's text once, then the scene's own
 * warm-up solve (scene.warmUp, optional) for up to WARM_UP_MS in all. V8 runs WebAssembly in a
 * slow first tier and the first text in a font costs a browser 100-400 ms, so without this the
 * first frame of the first drag takes a third of a second. Any pointer or key press ends it.
 */
const WARM_UP_MS = 400;
let warmUpRun = 0, warmUpSolves = 0;

/**
 * A scene's warm-up: its own (scene.warmUp), or for a skeleton scene one default solve of its
 * first effector 1 cm above where it is, which leaves the scene untouched. The skeleton is read
 * for every solve: a scene may replace it (a robot file dropped during the warm-up) and dispose
 * the old one.
 */
function warmUpOf(scene) {
  if (scene.warmUp) return scene.warmUp;
  if (!scene.skeleton || !scene.getPose || scene.skeleton.effectorNames.length === 0) return null;
  return () => {
    const sk = scene.skeleton;
    const initial = scene.getPose(), p = sk.forward(initial).effectors;
    const position = sk.dimension === 2 ? [p[0], p[1] + 0.01] : [p[0], p[1] + 0.01, p[2]];
    sk.solve({ targets: [{ effector: sk.effectorNames[0], position }], initial, history: true });
  };
}
const whenIdle = window.requestIdleCallback?.bind(window) ?? ((fn) => setTimeout(() => fn({ timeRemaining: () => 12 }), 50));
function warmUp() {
  const run = ++warmUpRun, solve = warmUpOf(current.scene);
  let spent = 0, panelDone = false;
  warmUpSolves = 0;
  const slice = (deadline) => {
    if (run !== warmUpRun || !current) return;
    const start = performance.now();
    try {
      if (!panelDone) current.panel.warmUp();
      panelDone = true;
      while (solve && deadline.timeRemaining() > 4 && spent + performance.now() - start < WARM_UP_MS) {
        solve();
        warmUpSolves += 1;
      }
    } catch (e) {
      errors.push(`warm-up: ${e.message}`);
      return;
    }
    spent += performance.now() - start;
    if (solve && spent < WARM_UP_MS) whenIdle(slice);
  };
  whenIdle(slice);
}
for (const type of ['pointerdown', 'keydown']) addEventListener(type, () => ++warmUpRun, { capture: true });

const replaceHash = (hash) => window.history.replaceState(null, '', hash);
const shareURL = () => `${location.origin}${location.pathname}#${current.name}&s=${encodeState(current.scene.snapshot())}`;

function bindKeys() {
  // A drag on the canvas takes focus from the form controls, so arrow keys meant for the scene
  // never change a <select> (and the keyboard user can go on with the arrow keys).
  canvas.addEventListener('pointerdown', () => {
    if (document.activeElement !== canvas) document.activeElement?.blur?.();
    canvas.focus({ preventScroll: true });
  });
  canvas.addEventListener('keydown', (e) => {
    if (!current?.scene.key?.(e)) return;
    e.preventDefault();
    invalidate();
  });
  canvas.addEventListener('keyup', (e) => e.key.startsWith('Arrow') && onChange());
  addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || ['INPUT', 'TEXTAREA'].includes(document.activeElement?.tagName)) return;
    const key = e.key.toLowerCase();
    if (key === 'z' || key === 'y') {
      e.preventDefault();
      restore(key === 'y' || e.shiftKey ? history.redo() : history.undo());
    }
  });
  $('undo').addEventListener('click', () => restore(history.undo()));
  $('redo').addEventListener('click', () => restore(history.redo()));
}

function bindShare(ik, change) {
  const pose = () => current.scene.skeleton?.poseToJSON(current.scene.getPose());
  const guard = (fn) => async () => {
    try {
      await fn();
    } catch (e) {
      box.message(`error: ${e.message}`);
    }
  };
  $('share-link').addEventListener('click', guard(async () => {
    replaceHash(shareURL());
    await copyText(box, location.href, 'link');
  }));
  $('share-pose').addEventListener('click', guard(() => (pose() ? copyText(box, pose(), 'pose JSON') : box.message('this scene has no skeleton pose'))));
  $('share-export').addEventListener('click', guard(() => (pose() ? exportJSON(box, `${current.name}-pose.json`, pose()) : box.message('this scene has no skeleton pose'))));
  $('share-apply').addEventListener('click', guard(() => {
    if (!current.scene.skeleton) throw new Error('this scene has no skeleton pose');
    current.scene.setPose(current.scene.skeleton.poseFromJSON(box.text.value));
    onChange();
    invalidate();
    box.message('pose applied');
  }));
  $('share-skeleton').addEventListener('change', guard(async () => {
    const file = $('share-skeleton').files[0];
    if (!file) return;
    const skeleton = ik.Skeleton.fromJSON(await file.text());
    await change('arm7', { skeleton });
    box.message(`loaded ${skeleton.name || file.name}: ${skeleton.dofCount} DOFs, ${skeleton.effectorNames.length} effectors`);
  }));
  $('reset-all').addEventListener('click', () => change(current.name));
}

const hook = Object.freeze({
  get ready() { return ready; },
  get scene() { return current?.name ?? null; },
  get frames() { return frames; },
  get frameTimes() { return [...frameTimes]; },
  get errors() { return [...errors]; },
  get state() { return current ? structuredClone(current.scene.state()) : null; },
  get lastResult() { return this.state?.lastResult ?? null; },
  get tip() { return this.state?.tip ?? null; },
  get target() { return this.state?.target ?? null; },
  get canUndo() { return history.canUndo; },
  get canRedo() { return history.canRedo; },
  get warmUpSolves() { return warmUpSolves; },
  shareURL: () => shareURL(),
  toClient(x, y, z) { return current.scene.toClient ? current.scene.toClient(x, y, z) : current.view.toClient(x, y); },
  toCanvasPixel(x, y, z) {
    const [px, py] = current.scene.toScreen ? current.scene.toScreen(x, y, z) : current.view.toScreen(x, y);
    return [Math.round(px * current.view.dpr), Math.round(py * current.view.dpr)];
  },
});
Object.defineProperty(window, 'articulateDemo', { value: hook, writable: false, configurable: false });

try {
  const ik = await createArticulate();
  let switching = Promise.resolve();
  const change = (name, options) => {
    ready = false;
    switching = switching.then(() => show(name, ik, options)).then(() => requestAnimationFrame(() => (ready = true)));
    return switching;
  };
  bindKeys();
  bindShare(ik, change);
  picker.addEventListener('change', () => change(picker.value));
  addEventListener('hashchange', () => {
    const { name, snap } = parseHash(location.hash);
    if (Object.hasOwn(SCENES, name) && (name !== current?.name || snap)) change(name, { snap });
  });
  const start = parseHash(location.hash);
  if (start.error) errors.push(start.error);
  await change(start.name || 'two-link', { snap: start.snap });
  loadStatus.hidden = true;
  loadStatus.textContent = '';
} catch (e) {
  loadStatus.textContent = `could not start: ${e.message}`;
  loadStatus.className = 'error';
  throw e;
}
