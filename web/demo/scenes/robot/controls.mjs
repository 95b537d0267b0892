// robot/controls.mjs — the URDF robot scene's form controls: "Open URDF…" (a file input), the
// built-in robot, the load message (errors with their location, in the page), reset / front /
// fit, and the joint sliders within the limits (orange / red near a limit), rebuilt per robot.
import { button, checkbox, fixed2, group, slider } from '../../panel.mjs';

/** The Robot fieldset; `onFile(file)` gets a chosen file. Returns {message(text, isError)}. */
function robotGroup(controls, { onFile, onBuiltIn }) {
  const fs = group(controls, 'Robot (URDF)');
  const label = document.createElement('label');
  label.className = 'file robot-file';
  label.textContent = 'Open URDF… ';
  const input = document.createElement('input');
  Object.assign(input, { type: 'file', id: 'robot-file', accept: '.urdf,.xml,application/xml,text/xml' });
  input.addEventListener('change', () => {
    const file = input.files[0];
    input.value = '';
    if (file) onFile(file);
  });
  label.append(input);
  fs.append(label);
  button(fs, 'robot-builtin', 'Built-in arm', onBuiltIn);
  const msg = document.createElement('p');
  msg.id = 'robot-message';
  msg.className = 'robot-message';
  msg.setAttribute('role', 'status');
  fs.append(msg);
  return {
    message(text, isError = false) {
      msg.textContent = text;
      msg.classList.toggle('error', isError);
      msg.setAttribute('role', isError ? 'alert' : 'status');
    },
  };
}

/** Joint sliders of `model` inside `fs` (emptied first); mimic joints listed as following. */
function jointSliders(fs, model, { onJoint, onChange }) {
  fs.replaceChildren(fs.firstChild);
  fs.classList.toggle('long-names', model.sk.dofNames.some((n) => n.length > 11));
  fs.firstChild.textContent = `Joints of ${model.sk.name || model.source} (${model.sk.dofCount} DOFs)`;
  const els = model.sk.dofNames.map((name, i) => {
    const finite = Number.isFinite(model.lower[i]) && Number.isFinite(model.upper[i]);
    const [min, max] = finite ? [model.lower[i], model.upper[i]] : [-Math.PI, Math.PI];
    const el = slider(fs, `robot-q${i}`, name, { min, max, step: Math.min(0.001, (max - min) / 400), value: model.s.dofs[i], format: fixed2 }, (v) => onJoint(i, v));
    el.title = finite ? `limits ${fixed2(min)} .. ${fixed2(max)}` : 'no limits';
    el.addEventListener('change', onChange);
    return el;
  });
  if (model.mimics.length) {
    const p = document.createElement('p');
    p.className = 'note robot-mimic';
    p.textContent = `${model.mimics.join(', ')}: mimic joint${model.mimics.length > 1 ? 's' : ''} (follow${model.mimics.length > 1 ? '' : 's'} its leader)`;
    fs.append(p);
  }
  return els;
}

export function createControls(controls, { actions, onChange }) {
  const ui = {};
  const robot = robotGroup(controls, actions);
  ui.message = robot.message;
  const tool = group(controls, 'Tool target');
  ui.toolLabel = tool.firstChild;
  ui.orientation = checkbox(tool, 'robot-orientation', 'match the orientation too', true, actions.orientation);
  button(tool, 'robot-reset', 'Reset pose', actions.reset);
  button(tool, 'robot-front', 'Front view', actions.front);
  button(tool, 'robot-fit', 'Fit', actions.fit);
  const joints = group(controls, 'Joints');
  joints.classList.add('robot-joints');
  /** Rebuilds the robot-specific controls after a load. */
  ui.rebuild = (model) => {
    ui.toolLabel.textContent = `Tool target (link ${model.tool})`;
    ui.joints = jointSliders(joints, model, { onJoint: actions.joint, onChange });
  };
  ui.sync = (model) => {
    ui.orientation.checked = model.s.useOrientation;
    ui.joints.forEach((el, i) => {
      el.setValue(model.s.dofs[i]);
      const f = model.limitFraction(i);
      el.parentElement.classList.toggle('near-limit', f < 0.05);
      el.parentElement.classList.toggle('close-to-limit', f >= 0.05 && f < 0.15);
    });
  };
  return ui;
}
