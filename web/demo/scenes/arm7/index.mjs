// arm7/index.mjs — scene: the 7-DOF arm (preset 'arm7', Panda-like, meters) in 3D, or a skeleton
// loaded with "Load skeleton JSON". Drag the target's centre to move the tool target in the view
// plane, drag its ring to turn it about the view axis; drag elsewhere to orbit, Shift-drag to
// pan, wheel or pinch to zoom. Keys: arrows move the target (Shift: larger steps), q/e turn it
// about the view axis and r/f about the screen's horizontal, a/d/w/s orbit, +/- zoom. Joint
// sliders show the limits and turn orange / red near one. The arm has its own looping motion,
// and key frames set from the current pose play back. Parts: model.mjs, draw.mjs, controls.mjs.
import { createCamera, worldCamera } from '../../camera3d.mjs';
import { attachOrbit, fitCamera } from '../../orbit3d.mjs';
import { arrowStep, cameraKey } from '../../keys.mjs';
import { formatNumber } from '../../panel.mjs';
import { createGizmo } from '../../gizmo.mjs';
import { createModel } from './model.mjs';
import { drawScene, RING } from './draw.mjs';
import { createControls } from './controls.mjs';

export const title = '7-DOF arm';
export const fit = { xMin: -1, xMax: 1, yMin: -1, yMax: 1 };
const HOME = { center: [0.25, 0.4, 0], distance: 2.2, yaw: 0.9, pitch: 0.3 };

/** Button and slider actions of the arm scene. */
function createActions(model, cam, player, { fitAll, invalidate, onChange }) {
  const { s } = model;
  return {
    joint(i, v) {
      player().pause();
      const d = [...s.dofs];
      d[i] = v;
      model.setPose(d);
      model.syncTarget();
      s.lastResult = null;
      invalidate();
    },
    reset() {
      player().pause();
      model.setPose(model.rest);
      model.syncTarget();
      s.lastResult = null;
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
}

/** The solver panel for the latest arm solve. */
function reportArm(panel, s, playing) {
  const r = s.lastResult;
  if (!r) {
    panel.update({ status: playing ? 'playing motion' : 'idle', note: 'drag the target (ring: turn it)' });
    panel.plot([]);
    return;
  }
  panel.update({
    status: r.status, iterations: r.iterations, cost: r.cost, timeMs: r.timeMs, ok: r.reached,
    note: `position error ${formatNumber(r.positionError)} m${s.useOrientation ? `, orientation error ${formatNumber(r.orientationError)} rad` : ''}${r.redundant ? ' · redundant' : ''}`,
  });
  panel.plot([{ label: 'lm', color: '#2f6fd0', values: s.costs }]);
}

/** The test hook's snapshot of the arm scene. */
function armState(model, cam, wcam, player) {
  const { s } = model;
  return {
      skeleton: model.sk.name, tool: model.tool, dofs: [...s.dofs], restPose: [...model.rest], lower: model.lower, upper: model.upper,
      limitFractions: s.dofs.map((_, i) => model.limitFraction(i)),
      target: [...s.target], orientation: [...s.orientation], useOrientation: s.useOrientation,
      tip: model.toolPosition(), toolOrientation: model.toolOrientation(), camera: cam.state(),
      view: { right: wcam.right, up: wcam.up, forward: wcam.forward },  // camera directions in world coordinates
      playing: player.playing, clipTime: player.time, clipDuration: player.clip.duration,
      solves: s.solves, lastResult: s.lastResult && { ...s.lastResult }, costs: [...s.costs],
      };
}

export function create({ ik, view, controls, panel, invalidate, onChange, setHelp, exportJSON, skeleton = null }) {
  const model = createModel(ik, skeleton);
  const { s } = model;
  const cam = createCamera(HOME);
  // The arm7 preset is z-up (as in URDF); loaded skeletons use Articulate's y-up.
  const wcam = worldCamera(cam, !skeleton);
  const gizmo = createGizmo(() => model.s, wcam, RING);
  const toView = wcam.toView ?? ((p) => p);
  const fitAll = () => fitCamera(cam, [...model.sk.jointNames.map((_, i) => model.jointPosition(i)), model.toolPosition(), s.target].map(toView));
  const actions = createActions(model, cam, () => ui.player, { fitAll, invalidate, onChange });
  const ui = createControls(controls, { ik, model, invalidate, onChange, exportJSON, actions });
  const input = attachOrbit(view.canvas, cam, {
    pick: (px, py) => (ui.player.playing ? null : gizmo.pick(px, py)),
    start: (kind, px, py) => gizmo.start(kind, px, py),
    drag: (px, py) => gizmo.drag(px, py),
    end: () => {
      gizmo.end();
      onChange();
    },
    changed: invalidate,
  });
  if (skeleton) {
    cam.update(view.width, view.height);
    fitAll();
  }

  const report = () => reportArm(panel, s, ui.player.playing);

  function frame(now) {
    const playing = ui.player.frame(now);
    if (playing) {
      model.syncTarget();
      panel.update({ status: `playing ${ui.player.label}`, note: `t = ${ui.player.time.toFixed(2)} s of ${ui.player.clip.duration.toFixed(2)} s` });
    } else if (s.dirty) {
      model.solve();
      s.dirty = false;
      report();
    }
    ui.sync();
    setHelp(matchMedia('(pointer: coarse)').matches
      ? 'Drag the target dot to move the tool, its ring to turn it; drag elsewhere to orbit, pinch to zoom.'
      : 'Drag the target dot to move the tool, its ring to turn it; drag elsewhere to orbit, Shift-drag to pan, wheel to zoom. Keys: arrows move, q/e and r/f turn, a/d/w/s orbit.');
    drawScene(view, cam, wcam, model, { active: gizmo.active(), playing });
    return playing;
  }
  report();

  const project = (x, y, z) => wcam.project([x, y, z ?? 0]);
  return {
    frame,
    skeleton: model.sk,
    getPose: () => [...s.dofs],
    setPose(d) {
      ui.player.pause();
      model.setPose(d);
      model.syncTarget();
      s.lastResult = null;
    },
    key(e) {
      const turn = { q: [wcam.forward, -0.05], e: [wcam.forward, 0.05], r: [wcam.right, 0.05], f: [wcam.right, -0.05] }[e.key.toLowerCase()];
      if (turn && s.useOrientation) {
        ui.player.pause();
        gizmo.turn(turn[0], turn[1] * (e.shiftKey ? 5 : 1));
        return true;
      }
      if (cameraKey(e, cam)) return true;
      const d = arrowStep(e, 0.01);
      if (!d) return false;
      ui.player.pause();
      s.target = s.target.map((v, i) => v + d[0] * wcam.right[i] + d[1] * wcam.up[i]);
      s.dirty = true;
      return true;
    },
    snapshot: () => ({ dofs: [...s.dofs], target: [...s.target], orientation: [...s.orientation], useOrientation: s.useOrientation, camera: { yaw: cam.yaw, pitch: cam.pitch, distance: cam.distance, center: [...cam.center] } }),
    restore(snap) {
      ui.player.pause();
      model.setPose(snap.dofs);
      Object.assign(s, { target: [...snap.target], orientation: [...snap.orientation], useOrientation: snap.useOrientation, lastResult: null, dirty: false });
      Object.assign(cam, structuredClone(snap.camera));
    },
    toScreen: (x, y, z) => project(x, y, z).slice(0, 2),
    toClient(x, y, z) {
      const r = view.canvas.getBoundingClientRect();
      const [px, py] = project(x, y, z);
      return [r.left + px, r.top + py];
    },
    state: () => armState(model, cam, wcam, ui.player),
    dispose() {
      input.dispose();
      model.clip.dispose();
      model.sk.dispose();
    },
  };
}
