// arm7/controls.mjs — the 3D arm scene's form controls: joint sliders within the limits (coloured
// near a limit), the orientation toggle, reset / front / fit, the motion clip and key frames.
import { button, checkbox, fixed2, group, slider } from '../../panel.mjs';
import { createKeyframes, createPlayer } from '../../player.mjs';

function jointSliders(controls, model, onJoint) {
  const fs = group(controls, 'Joints (forward kinematics)');
  return model.sk.dofNames.map((name, i) => {
    const finite = Number.isFinite(model.lower[i]) && Number.isFinite(model.upper[i]);
    const [min, max] = finite ? [model.lower[i], model.upper[i]] : [-Math.PI, Math.PI];
    const el = slider(fs, `arm7-q${i}`, name, { min, max, step: 0.001, value: model.s.dofs[i], format: fixed2 }, (v) => onJoint(i, v));
    el.title = finite ? `limits ${min.toFixed(2)} .. ${max.toFixed(2)}` : 'no limits';
    return el;
  });
}

export function createControls(controls, { ik, model, invalidate, onChange, exportJSON, actions }) {
  const { s } = model;
  const ui = {};
  ui.joints = jointSliders(controls, model, actions.joint);
  for (const el of ui.joints) el.addEventListener('change', onChange);
  const tool = group(controls, `Tool target (${model.tool})`);
  ui.orientation = checkbox(tool, 'arm7-orientation', 'match the orientation too', s.useOrientation, (v) => {
    s.useOrientation = v;
    s.dirty = true;
    onChange();
    invalidate();
  });
  ui.orientation.disabled = model.sk.dimension !== 3;
  button(tool, 'arm7-reset', 'Reset pose', actions.reset);
  button(tool, 'arm7-front', 'Front view', actions.front);
  button(tool, 'arm7-fit', 'Fit', actions.fit);
  const anim = group(controls, 'Animation');
  ui.player = createPlayer(anim, {
    id: 'arm7', label: 'motion', clip: model.clip, invalidate,
    onPose: (dofs) => model.setPose(dofs),
    onStop: () => model.syncTarget(),
  });
  createKeyframes(anim, { ik, skeleton: model.sk, id: 'arm7-key', getPose: () => s.dofs, player: ui.player, invalidate, onExport: (t) => exportJSON('arm7-clip.json', t) });
  ui.sync = () => {
    ui.joints.forEach((el, i) => {
      el.setValue(s.dofs[i]);
      const f = model.limitFraction(i);
      el.parentElement.classList.toggle('near-limit', f < 0.05);
      el.parentElement.classList.toggle('close-to-limit', f >= 0.05 && f < 0.15);
    });
    ui.orientation.checked = s.useOrientation;
  };
  return ui;
}
