// robot/index.mjs — scene "Robot (URDF)": a robot read with Skeleton.fromURDF() in 3D (z up). It
// opens with a built-in Panda-type arm with a gripper (one finger a mimic joint); "Open URDF…"
// or dropping a .urdf file on the page loads any other robot, and a bad file's error (with its
// element and attribute, or XML line and column) shows in the page while the previous robot stays.
// Drag the target's centre to move the tool link in the view plane, its ring to turn it about the
// view axis; drag elsewhere to orbit, Shift-drag to pan, wheel or pinch to zoom. Keys: arrows
// move the target (Shift: larger steps), q/e and r/f turn it, a/d/w/s orbit, +/- zoom. Every
// change solves the tool's full pose (default options, warm-started from the current pose).
// Parts: model.mjs, draw.mjs, controls.mjs.
import { createCamera, worldCamera } from '../../camera3d.mjs';
import { attachOrbit, fitCamera } from '../../orbit3d.mjs';
import { arrowStep, cameraKey } from '../../keys.mjs';
import { formatNumber } from '../../panel.mjs';
import { createGizmo } from '../../gizmo.mjs';
import { normalize } from '../../quat.mjs';
import { createModel } from './model.mjs';
import { drawScene, RING } from './draw.mjs';
import { createControls } from './controls.mjs';

export const title = 'Robot (URDF)';
export const fit = { xMin: -1, xMax: 1, yMin: -1, yMax: 1 };
const HOME = { center: [0.2, 0.45, 0], distance: 2.2, yaw: 0.9, pitch: 0.3 };

/** A tenth of the robot's extent at its start pose (m): the scale of bones, discs and frames. */
function robotSize(model) {
  const pts = [...model.sk.jointNames.map((_, i) => model.jointPosition(i)), model.toolPosition()];
  const lo = [0, 1, 2].map((k) => Math.min(...pts.map((p) => p[k]))), hi = [0, 1, 2].map((k) => Math.max(...pts.map((p) => p[k])));
  return Math.min(1, Math.max(0.02, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 10));
}

/** The solver panel for the latest solve. */
function report(panel, s) {
  const r = s.lastResult;
  if (!r) {
    panel.update({ status: 'idle', note: 'drag the target (ring: turn it)' });
    panel.plot([]);
    return;
  }
  panel.update({
    status: r.status, iterations: r.iterations, cost: r.cost, timeMs: r.timeMs, ok: r.reached,
    note: `position error ${formatNumber(r.positionError)} m${s.useOrientation ? `, orientation error ${formatNumber(r.orientationError)} rad` : ''}${r.attempts > 1 ? ` · ${r.attempts} attempts` : ''}`,
  });
  panel.plot([{ label: 'lm', color: '#2f6fd0', values: s.costs }]);
}

/** The test hook's snapshot of the scene. */
function robotState(model, cam, wcam, message) {
  const { s, sk } = model;
  return {
    robot: sk.name, source: model.source, builtIn: model.urdf === '', tool: model.tool, dofNames: [...sk.dofNames], links: [...sk.effectorNames],
    linkPositions: sk.effectorNames.map((_, i) => model.linkFrame(i).p), mimics: [...model.mimics], visuals: sk.urdfVisuals.length, dofs: [...s.dofs], lower: model.lower, upper: model.upper,
    limitFractions: s.dofs.map((_, i) => model.limitFraction(i)),
    target: [...s.target], orientation: [...s.orientation], useOrientation: s.useOrientation, tip: model.toolPosition(), toolOrientation: model.toolOrientation(),
    camera: cam.state(), view: { right: wcam.right, up: wcam.up, forward: wcam.forward },
    solves: s.solves, lastResult: s.lastResult && { ...s.lastResult }, costs: [...s.costs], message: { ...message },
  };
}

export function create({ ik, view, controls, panel, invalidate, onChange, setHelp }) {
  let model = createModel(ik);
  let size = robotSize(model);
  const message = { text: '', error: false };
  const cam = createCamera(HOME);
  const wcam = worldCamera(cam, true);
  const gizmo = createGizmo(() => model.s, wcam, RING);
  const fitAll = () => fitCamera(cam, [...model.sk.jointNames.map((_, i) => model.jointPosition(i)), model.toolPosition(), model.s.target].map(wcam.toView));
  const say = (text, error = false) => {
    Object.assign(message, { text, error });
    ui.message(text, error);
  };
  /** Makes `next` the robot on screen (disposing the previous one). */
  const adopt = (next) => {
    model.sk.dispose();
    model = next;
    size = robotSize(model);
    ui.rebuild(model);
  };
  const describe = (m) => `${m.sk.name || m.source}: ${m.sk.dofCount} DOFs, ${m.sk.effectorNames.length} links${m.mimics.length ? `, ${m.mimics.length} mimic` : ''}; tool ${m.tool}`;
  /** Loads URDF text; a bad file leaves the robot as it was and shows where the problem is. */
  function load(text, source) {
    let next;
    try {
      next = createModel(ik, text, source);
    } catch (e) {
      say(`${source}: ${e.message} (the previous robot stays loaded)`, true);
      invalidate();
      return false;
    }
    adopt(next);
    cam.update(view.width, view.height);
    fitAll();
    say(`loaded ${describe(model)}`);
    report(panel, model.s);
    onChange();
    invalidate();
    return true;
  }
  const loadFile = async (file) => load(await file.text(), file.name);
  const actions = {
    onFile: loadFile,
    onBuiltIn: () => load('', 'built-in'),
    joint(i, v) {
      const d = [...model.s.dofs];
      d[i] = v;
      model.setPose(d);
      model.syncTarget();
      model.s.lastResult = null;
      invalidate();
    },
    reset() {
      model.setPose(model.start);
      model.syncTarget();
      model.s.lastResult = null;
      onChange();
      invalidate();
    },
    orientation(v) {
      model.s.useOrientation = v;
      model.s.dirty = true;
      onChange();
      invalidate();
    },
    front() {
      Object.assign(cam, { yaw: 0, pitch: 0.15 });
      invalidate();
    },
    fit() {
      fitAll();
      invalidate();
    },
  };
  const ui = createControls(controls, { actions, onChange });
  ui.rebuild(model);
  say(describe(model));
  const input = attachOrbit(view.canvas, cam, {
    pick: (px, py) => gizmo.pick(px, py),
    start: (kind, px, py) => gizmo.start(kind, px, py),
    drag: (px, py) => gizmo.drag(px, py),
    end: () => {
      gizmo.end();
      onChange();
    },
    changed: invalidate,
  });
  const dropped = attachDrop(loadFile);

  function frame() {
    const { s } = model;
    if (s.dirty) {
      s.dirty = false;
      try {
        model.solve();
      } catch (e) {
        say(`solve: ${e.message}`, true);  // shown in the page; the pose stays as it was
      }
      report(panel, s);
    }
    ui.sync(model);
    setHelp(matchMedia('(pointer: coarse)').matches
      ? 'Drag the target dot to move the tool, its ring to turn it; drag elsewhere to orbit, pinch to zoom. Open a .urdf file for your robot.'
      : 'Drag the target dot to move the tool, its ring to turn it; drag elsewhere to orbit, Shift-drag to pan, wheel to zoom. Keys: arrows move, q/e and r/f turn, a/d/w/s orbit. Open or drop a .urdf file.');
    drawScene(view, cam, wcam, model, { active: gizmo.active(), size });
    return false;
  }
  report(panel, model.s);
  return sceneAPI({ ik, view, cam, wcam, gizmo, frame, message, dispose: () => [input.dispose(), dropped(), model.sk.dispose()],
    model: () => model, adopt, say: (m) => say(describe(m)) });
}

/** Drag-and-drop of a file anywhere on the page; returns the detach function. */
function attachDrop(onFile) {
  const mark = (on) => document.body.classList.toggle('robot-drop', on);
  const over = (e) => {
    if (![...(e.dataTransfer?.types ?? [])].includes('Files')) return;
    e.preventDefault();
    e.dataTransfer.dropEffect = 'copy';
    mark(true);
  };
  const leave = (e) => e.relatedTarget === null && mark(false);
  const drop = (e) => {
    mark(false);
    const file = e.dataTransfer?.files?.[0];
    if (!file) return;
    e.preventDefault();
    onFile(file);
  };
  document.addEventListener('dragover', over);
  document.addEventListener('dragleave', leave);
  document.addEventListener('drop', drop);
  return () => {
    mark(false);
    document.removeEventListener('dragover', over);
    document.removeEventListener('dragleave', leave);
    document.removeEventListener('drop', drop);
  };
}

/** The scene contract of main.mjs on top of the wiring above. */
function sceneAPI({ ik, view, cam, wcam, gizmo, frame, message, dispose, model, adopt, say }) {
  const project = (x, y, z) => wcam.project([x, y, z ?? 0]);
  return {
    frame,
    get skeleton() { return model().sk; },
    getPose: () => [...model().s.dofs],
    setPose(d) {
      model().setPose(d);
      model().syncTarget();
      model().s.lastResult = null;
    },
    key(e) {
      const { s } = model();
      const turn = { q: [wcam.forward, -0.05], e: [wcam.forward, 0.05], r: [wcam.right, 0.05], f: [wcam.right, -0.05] }[e.key.toLowerCase()];
      if (turn && s.useOrientation && !e.ctrlKey && !e.metaKey) {
        gizmo.turn(turn[0], turn[1] * (e.shiftKey ? 5 : 1));
        return true;
      }
      if (cameraKey(e, cam)) return true;
      const d = arrowStep(e, 0.01);
      if (!d) return false;
      s.target = s.target.map((v, i) => v + d[0] * wcam.right[i] + d[1] * wcam.up[i]);
      s.dirty = true;
      return true;
    },
    snapshot() {
      const m = model();
      return { urdf: m.urdf, source: m.source, pose: m.sk.poseToJSON(m.s.dofs), target: [...m.s.target], orientation: [...m.s.orientation], useOrientation: m.s.useOrientation, camera: { yaw: cam.yaw, pitch: cam.pitch, distance: cam.distance, center: [...cam.center] } };
    },
    restore(snap) {
      if (snap.urdf !== model().urdf) {
        const next = createModel(ik, snap.urdf, snap.source);  // throws for a bad file: nothing changed
        adopt(next);
        say(next);
      }
      const m = model();
      m.setPose(m.sk.poseFromJSON(snap.pose));
      Object.assign(m.s, { target: [...snap.target], orientation: normalize([...snap.orientation]), useOrientation: snap.useOrientation, lastResult: null, dirty: false });
      Object.assign(cam, structuredClone(snap.camera));
      cam.update();
    },
    toScreen: (x, y, z) => project(x, y, z).slice(0, 2),
    toClient(x, y, z) {
      const r = view.canvas.getBoundingClientRect();
      const [px, py] = project(x, y, z);
      return [r.left + px, r.top + py];
    },
    state: () => robotState(model(), cam, wcam, message),
    dispose,
  };
}
