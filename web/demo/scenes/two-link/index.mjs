// two-link/index.mjs — scene 1: the planar two-link arm (l1 = 1, l2 = 0.8).
// IK mode: drag the target (or move it with the arrow keys); the closed form (ik.twoLinkIK) or
// the numerical solver (LM, warm-started) places the arm; the other elbow solution is a ghost;
// the reachable annulus |l1 - l2| <= r <= l1 + l2 is shaded; an unreachable target is red with
// the arm at its closest pose. FK mode: sliders and the live formula. The built-in 'arm-motion'
// clip plays, pauses and scrubs with the formula and the Jacobian arrows live; key frames set
// from the current pose play back as a clip. Parts: model.mjs, draw.mjs, controls.mjs.
import { attachDrag } from '../../view.mjs';
import { arrowStep } from '../../keys.mjs';
import { formatNumber } from '../../panel.mjs';
import { oneOf } from '../../share.mjs';
import { createModel } from './model.mjs';
import { drawScene } from './draw.mjs';
import { createControls } from './controls.mjs';

export const title = 'Two-link arm';
export const fit = { xMin: -2.1, xMax: 2.1, yMin: -2.1, yMax: 2.1 };

export function create({ ik, view, controls, panel, invalidate, exportJSON, onChange, setHelp }) {
  const model = createModel(ik);
  const { s } = model;
  const ui = createControls(controls, { ik, model, invalidate, exportJSON, onChange });
  const help = () => (ui.player.playing ? 'Playing arm-motion: the formula and the Jacobian arrows follow the clip. Pause or scrub it under Animation.'
    : s.mode === 'fk' ? 'Forward mode: move the θ1 and θ2 sliders; the tip follows the formula below.'
      : 'Drag the target, or focus the canvas and use the arrow keys (Shift: larger steps). The shaded ring is the reachable workspace.');
  const moveTarget = (p) => {
    ui.player.pause();
    s.target = p;
    s.dirty = true;
    invalidate();
  };
  const detachDrag = attachDrag(view, { pick: () => s.mode === 'ik', move: moveTarget, end: onChange });

  function report() {
    const r = s.lastResult;
    panel.update({
      status: r.status, iterations: r.iterations, cost: r.cost, timeMs: r.timeMs, ok: r.reached,
      note: s.mode === 'fk' || ui.player.playing ? '' : r.reached ? `tip on target (error ${formatNumber(r.distance)})` : `unreachable: closest pose, ${formatNumber(r.distance)} short`,
    });
    panel.plot(s.costs.length ? [{ label: 'lm', color: '#2f6fd0', values: s.costs }] : []);
  }

  function frame(now) {
    const playing = ui.player.frame(now);
    if (playing) {
      ui.formula.textContent = model.forwardReport(`playing ${ui.player.label}`);
      report();
    } else if (s.dirty) {
      if (s.mode === 'ik') model.solve();
      else ui.formula.textContent = model.forwardReport();
      s.dirty = false;
      report();
    } else if (s.mode === 'fk') {
      ui.formula.textContent = model.forwardReport();
    }
    ui.sync();
    setHelp(help());
    drawScene(view, model, { playing });
    return playing;
  }

  return {
    frame,
    skeleton: model.arm,
    getPose: () => [...s.dofs],
    /** Applies a pose (pose JSON): in forward mode, so the pose is shown as given, not re-solved. */
    setPose(d) {
      ui.player.pause();
      s.dofs = [model.wrap(d[0]), model.wrap(d[1])];
      s.target = model.tipOf(s.dofs);
      if (s.mode === 'ik') ui.setMode('fk');
      s.dirty = true;
    },
    key(e) {
      const d = s.mode === 'ik' && arrowStep(e, 0.02);
      if (!d) return false;
      moveTarget([s.target[0] + d[0], s.target[1] + d[1]]);
      return true;
    },
    snapshot: () => ({ mode: s.mode, solver: s.solver, elbow: s.elbow, showJacobian: s.showJacobian, target: [...s.target], dofs: [...s.dofs] }),
    restore(snap) {
      oneOf(snap.mode, ['ik', 'fk'], 's.mode');
      oneOf(snap.solver, ['analytic', 'numerical'], 's.solver');
      oneOf(snap.elbow, ['down', 'up'], 's.elbow');
      ui.player.pause();
      Object.assign(s, { solver: snap.solver, elbow: snap.elbow, showJacobian: snap.showJacobian, target: [...snap.target], dofs: [...snap.dofs] });
      document.getElementById('tl-solver').value = s.solver;
      document.getElementById('tl-elbow').value = s.elbow;
      ui.jacobian.checked = s.showJacobian;
      s.mode = snap.mode === 'fk' ? 'ik' : snap.mode;
      ui.setMode(snap.mode);
      s.dofs = [...snap.dofs];
    },
    state: () => ({
      mode: s.mode, solver: s.solver, elbow: s.elbow, showJacobian: s.showJacobian,
      target: s.mode === 'ik' ? [...s.target] : null, tip: model.tipOf(s.dofs), dofs: [...s.dofs],
      ghost: s.ghost ? [...s.ghost] : null, reachable: s.reachable, unreachable: s.mode === 'ik' && !s.reachable && !ui.player.playing,
      jacobian: Array.from(model.arm.jacobian(s.dofs, 'tip').slice(0, 4)),
      playing: ui.player.playing, clipTime: ui.player.time, clipDuration: ui.player.clip.duration, clipName: ui.player.label,
      lastResult: s.lastResult && { ...s.lastResult }, costs: [...s.costs],
    }),
    dispose() {
      detachDrag();
      model.clip.dispose();
      model.arm.dispose();
    },
  };
}
