// two-link/controls.mjs — the two-link scene's form controls: mode, solver and elbow, the FK
// sliders with the live formula, the Jacobian toggle, and the arm-motion clip with key frames.
import { checkbox, fixed2, group, radios, select, slider } from '../../panel.mjs';
import { createKeyframes, createPlayer } from '../../player.mjs';

export function createControls(controls, { ik, model, invalidate, exportJSON, onChange }) {
  const { s } = model;
  const dirty = () => {
    s.dirty = true;
    onChange();
    invalidate();
  };
  const ui = {};
  const mode = radios(controls, 'tl-mode', 'Mode', [['ik', 'inverse (drag target)'], ['fk', 'forward (sliders)']], s.mode, (v) => ui.setMode(v));
  mode.id = 'tl-mode-group';
  const ikGroup = group(controls, 'Inverse kinematics');
  select(ikGroup, 'tl-solver', 'Solver', [['analytic', 'closed form'], ['numerical', 'numerical (LM)']], s.solver, (v) => {
    s.solver = v;
    ui.elbow.disabled = v !== 'analytic';
    dirty();
  });
  ui.elbow = select(ikGroup, 'tl-elbow', 'Elbow (analytic)', [['down', 'down (θ2 > 0)'], ['up', 'up (θ2 < 0)']], s.elbow, (v) => {
    s.elbow = v;
    dirty();
  });
  const fkGroup = group(controls, 'Forward kinematics');
  fkGroup.hidden = true;
  const rad = (v) => `${fixed2(v)} rad`;
  ui.t1 = slider(fkGroup, 'tl-theta1', 'θ1', { min: -3.14, max: 3.14, step: 0.01, value: s.dofs[0], format: rad }, (v) => {
    s.dofs = [v, s.dofs[1]];
    dirty();
  });
  ui.t2 = slider(fkGroup, 'tl-theta2', 'θ2', { min: -3.14, max: 3.14, step: 0.01, value: s.dofs[1], format: rad }, (v) => {
    s.dofs = [s.dofs[0], v];
    dirty();
  });
  ui.formula = document.createElement('p');
  ui.formula.className = 'formula';
  ui.formula.id = 'tl-formula';
  controls.append(ui.formula);
  ui.jacobian = checkbox(controls, 'tl-jacobian', 'show Jacobian columns at the tip', s.showJacobian, (v) => {
    s.showJacobian = v;
    invalidate();
  });
  const anim = group(controls, 'Animation (arm-motion clip)');
  ui.player = createPlayer(anim, {
    id: 'tl-clip', label: 'arm-motion', clip: model.clip, invalidate,
    onPose: (dofs) => (s.dofs = dofs.map(model.wrap)),
    onStop: () => {
      s.target = model.tipOf(s.dofs);
      onChange();
    },
  });
  createKeyframes(anim, { ik, skeleton: model.arm, id: 'tl-key', getPose: () => s.dofs, player: ui.player, invalidate, onExport: (t) => exportJSON('two-link-clip.json', t) });
  ui.setMode = (v) => {
    if (v === 'ik' && s.mode === 'fk') s.target = model.tipOf(s.dofs);
    s.mode = v;
    mode.setValue(v);
    fkGroup.hidden = v !== 'fk';
    ikGroup.hidden = v !== 'ik';
    dirty();
  };
  ui.sync = () => {
    ui.t1.setValue(s.dofs[0]);
    ui.t2.setValue(s.dofs[1]);
    ui.formula.hidden = !(s.mode === 'fk' || ui.player.playing);
    ui.elbow.disabled = s.solver !== 'analytic';
  };
  return ui;
}
