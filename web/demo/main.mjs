// main.mjs — the demo shell: loads Articulate, switches scenes (picker + URL hash), runs the
// requestAnimationFrame loop and publishes the read-only test hook.
//
// Scene modules (scenes/*.mjs) export `title`, `help`, `fit` (world rectangle to keep visible)
// and `create({ik, view, controls, panel, invalidate})`, which returns
//   { frame(now) -> boolean (true: keep animating), draw(), state() -> object, dispose() }.
// A 3D scene (human) also returns toScreen(x, y, z) and toClient(x, y, z), its own projection.
// Pointer handlers only record input and call invalidate(); the solve runs in frame(), inside
// requestAnimationFrame, so a burst of pointer events costs one solve per displayed frame.
//
// Test hook — window.articulateDemo, read-only (getters; assigning throws in strict mode):
//   ready        true once the module is loaded and the first scene has drawn
//   scene        current scene name: 'two-link' | 'lamp' | 'optimization' | 'human'
//   frames       frames drawn so far (all scenes)
//   frameTimes   ms spent in each of the last 240 frames (solve + draw; 60 fps needs < 16.7)
//   errors       messages of uncaught errors and rejections seen by the page
//   state        a fresh snapshot of the scene's state (scene-specific, see each scene's state())
//   lastResult   state.lastResult: the latest solver result summary
//   tip, target  state.tip / state.target: world [x, y] of the scene's effector and target
//   toClient(x, y[, z])  world point -> viewport coordinates (for page.mouse) in the current scene
//   toCanvasPixel(x, y[, z])  world point -> device pixel [px, py] in the canvas backing store
//                (z is used by the 3D human scene, whose camera projects [x, y, z] in meters)
import createArticulate from '../src/articulate.mjs';
import { createView } from './view.mjs';
import { createPanel } from './panel.mjs';

const SCENES = {
  'two-link': () => import('./scenes/two-link.mjs'),
  lamp: () => import('./scenes/lamp.mjs'),
  optimization: () => import('./scenes/optimization.mjs'),
  human: () => import('./scenes/human.mjs'),
};

const canvas = document.getElementById('view');
const controls = document.getElementById('controls');
const panelRoot = document.getElementById('panel');
const picker = document.getElementById('scene-picker');
const help = document.getElementById('scene-help');
const loadStatus = document.getElementById('load-status');

const errors = [];
addEventListener('error', (e) => errors.push(String(e.message)));
addEventListener('unhandledrejection', (e) => errors.push(String(e.reason?.message ?? e.reason)));

let current = null;  // {name, scene, view, panel}
const frameTimes = [];  // ms spent in scene.frame() (solve + draw), the last 240 frames
let frames = 0, ready = false, scheduled = false, switching = Promise.resolve();

function invalidate() {
  if (scheduled) return;
  scheduled = true;
  requestAnimationFrame(tick);
}

function tick(now) {
  scheduled = false;
  if (!current) return;
  const t0 = performance.now();
  const again = current.scene.frame(now);
  frameTimes.push(performance.now() - t0);
  if (frameTimes.length > 240) frameTimes.shift();
  frames += 1;
  if (again) invalidate();
}

async function show(name, ik) {
  if (!Object.hasOwn(SCENES, name)) name = 'two-link';
  const module = await SCENES[name]();
  if (current) {
    current.scene.dispose();
    current.view.dispose();
    current.panel.dispose();
  }
  controls.innerHTML = '';
  picker.value = name;
  help.textContent = module.help;
  document.title = `Articulate demo: ${module.title}`;
  const panel = createPanel(panelRoot);
  const holder = { scene: null };
  const view = createView(canvas, {
    fit: module.fit,
    onResize: () => holder.scene && invalidate(),
  });
  const scene = module.create({ ik, view, controls, panel, invalidate });
  holder.scene = scene;
  current = { name, scene, view, panel };
  if (location.hash.slice(1) !== name) history.replaceState(null, '', `#${name}`);
  invalidate();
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
  toClient(x, y, z) { return current.scene.toClient ? current.scene.toClient(x, y, z) : current.view.toClient(x, y); },
  toCanvasPixel(x, y, z) {
    const [px, py] = current.scene.toScreen ? current.scene.toScreen(x, y, z) : current.view.toScreen(x, y);
    return [Math.round(px * current.view.dpr), Math.round(py * current.view.dpr)];
  },
});
Object.defineProperty(window, 'articulateDemo', { value: hook, writable: false, configurable: false });

try {
  const ik = await createArticulate();
  const start = location.hash.slice(1) || 'two-link';
  const change = (name) => {
    ready = false;
    switching = switching.then(() => show(name, ik)).then(() => {
      requestAnimationFrame(() => (ready = true));
    });
    return switching;
  };
  picker.addEventListener('change', () => change(picker.value));
  addEventListener('hashchange', () => {
    const name = location.hash.slice(1);
    if (name !== current?.name && Object.hasOwn(SCENES, name)) change(name);
  });
  await change(start);
  loadStatus.hidden = true;
  loadStatus.textContent = '';
} catch (e) {
  loadStatus.textContent = `could not start: ${e.message}`;
  loadStatus.className = 'error';
  throw e;
}
