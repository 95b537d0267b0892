// robot.mjs — "Robot (URDF)": a robot read with Skeleton.fromURDF() drawn in 3D on the 2D canvas
// (perspective orbit camera, ../camera3d.mjs). It opens with a built-in Panda-type arm with a
// two-finger gripper (the second finger a mimic joint); "Open URDF…" or dropping a .urdf file on
// the page loads any other robot, and errors in the file are shown in the panel with their
// location. Primitive <visual> shapes are drawn as wireframes, everything else as bones between
// joint origins. Drag the tool ring to move the tool in the view plane, keys Q/E, A/D, W/S turn its
// orientation about the world z, y and x axes; joint sliders show the limits and turn red within
// 10 % of them. Each input runs one pose solve warm-started from the current pose.
//
// Not registered in main.mjs yet; to add it, put `robot: () => import('./scenes/robot.mjs'),`
// into main.mjs's scene table.
import { createCamera } from '../camera3d.mjs';
import { button, group, slider } from '../panel.mjs';

export const title = 'Robot (URDF)';
export const help = 'Drag the ring to move the tool; Q/E, A/D, W/S turn it; drag the background to orbit. Open or drop a .urdf file to load your robot.';
export const fit = { xMin: -1, xMax: 1, yMin: -1, yMax: 1 };

const HALF_PI = '1.5707963267948966';
/** The built-in robot: a Panda-type arm (Franka's published modified-DH numbers) and gripper. */
export const BUILT_IN_URDF = `<?xml version="1.0"?>
<robot name="panda-type arm">
  <link name="link0"><visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.11" length="0.1"/></geometry></visual></link>
  <link name="link1"/><link name="link2"/><link name="link3"/><link name="link4"/>
  <link name="link5"/><link name="link6"/><link name="link7"/><link name="flange"/>
  <link name="hand"><visual><origin xyz="0 0 0.03"/><geometry><box size="0.05 0.2 0.06"/></geometry></visual></link>
  <link name="left_finger"><visual><origin xyz="0 0.01 0.025"/><geometry><box size="0.02 0.015 0.05"/></geometry></visual></link>
  <link name="right_finger"><visual><origin xyz="0 -0.01 0.025"/><geometry><box size="0.02 0.015 0.05"/></geometry></visual></link>
  ${[
    ['joint1', 'link0', 'link1', '0 0 0.333', '0 0 0', -2.8973, 2.8973],
    ['joint2', 'link1', 'link2', '0 0 0', `-${HALF_PI} 0 0`, -1.7628, 1.7628],
    ['joint3', 'link2', 'link3', '0 -0.316 0', `${HALF_PI} 0 0`, -2.8973, 2.8973],
    ['joint4', 'link3', 'link4', '0.0825 0 0', `${HALF_PI} 0 0`, -3.0718, -0.0698],
    ['joint5', 'link4', 'link5', '-0.0825 0.384 0', `-${HALF_PI} 0 0`, -2.8973, 2.8973],
    ['joint6', 'link5', 'link6', '0 0 0', `${HALF_PI} 0 0`, -0.0175, 3.7525],
    ['joint7', 'link6', 'link7', '0.088 0 0', `${HALF_PI} 0 0`, -2.8973, 2.8973],
  ].map(([n, p, c, xyz, rpy, lo, hi]) => `<joint name="${n}" type="revolute"><parent link="${p}"/><child link="${c}"/>`
    + `<origin xyz="${xyz}" rpy="${rpy}"/><axis xyz="0 0 1"/><limit lower="${lo}" upper="${hi}" effort="87" velocity="2"/></joint>`).join('\n  ')}
  <joint name="flange_joint" type="fixed"><parent link="link7"/><child link="flange"/><origin xyz="0 0 0.107"/></joint>
  <joint name="hand_joint" type="fixed"><parent link="flange"/><child link="hand"/><origin rpy="0 0 -0.7853981633974483"/></joint>
  <joint name="finger_left" type="prismatic"><parent link="hand"/><child link="left_finger"/><origin xyz="0 0 0.0584"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/></joint>
  <joint name="finger_right" type="prismatic"><parent link="hand"/><child link="right_finger"/><origin xyz="0 0 0.0584"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/><mimic joint="finger_left"/></joint>
</robot>`;

const MAX_ITERATIONS = 30;
const PICK_RADIUS = 14;  // CSS pixels
const ORBIT_RATE = 0.008;  // radians per CSS pixel
const TURN_STEP = Math.PI / 36;  // radians per key press
const NEAR_LIMIT = 0.1;  // share of a joint's range that counts as "near the limit"

// URDF is z-up; the camera is y-up: world (x, y, z) is drawn at (x, z, -y).
const toView = (p) => [p[0], p[2], -p[1]];
const fromView = (v) => [v[0], -v[2], v[1]];
const qmul = (a, b) => [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
  a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]];
const rotate = (q, v) => {
  const [w, x, y, z] = q;
  const t = [2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])];
  return [v[0] + w * t[0] + y * t[2] - z * t[1], v[1] + w * t[1] + z * t[0] - x * t[2], v[2] + w * t[2] + x * t[1] - y * t[0]];
};
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const axisAngle = (axis, angle) => [Math.cos(angle / 2), ...axis.map((v) => v * Math.sin(angle / 2))];

/**
 * The effector to drag: among the links deepest in revolute joints, the last one in file order
 * that does not sit on a prismatic joint (so a gripper's hand wins over its fingers).
 */
function chooseTool(sk) {
  const depth = new Map(), type = new Map(sk.joints.map((j) => [j.name, j.type]));
  for (const j of sk.joints) depth.set(j.name, (j.parent === '' ? 0 : depth.get(j.parent)) + (j.type === 'revolute' ? 1 : 0));
  const deepest = Math.max(...sk.effectors.map((e) => depth.get(e.joint)));
  let tool = 0;
  sk.effectors.forEach((e, i) => {
    if (depth.get(e.joint) === deepest && type.get(e.joint) !== 'prismatic') tool = i;
  });
  return tool;
}

/** Wireframe segments (world points) of one visual shape at a link frame {p, q}. */
function shapeSegments(v, frame) {
  const place = (local) => add(frame.p, rotate(frame.q, add(v.origin.translation, rotate(v.origin.rotation, local))));
  const segs = [];
  if (v.shape === 'box') {
    const [x, y, z] = v.size.map((s) => s / 2);
    const c = [[-x, -y, -z], [x, -y, -z], [x, y, -z], [-x, y, -z], [-x, -y, z], [x, -y, z], [x, y, z], [-x, y, z]].map(place);
    for (const [a, b] of [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4], [0, 4], [1, 5], [2, 6], [3, 7]]) segs.push([c[a], c[b]]);
  } else if (v.shape === 'cylinder' || v.shape === 'sphere') {
    const r = v.size[0], h = v.shape === 'cylinder' ? v.size[1] / 2 : 0;
    const rings = v.shape === 'cylinder' ? [-h, h] : [0];
    for (const z of rings) {
      for (let k = 0; k < 16; ++k) {
        const a = (k / 16) * 2 * Math.PI, b = ((k + 1) / 16) * 2 * Math.PI;
        segs.push([place([r * Math.cos(a), r * Math.sin(a), z]), place([r * Math.cos(b), r * Math.sin(b), z])]);
        if (v.shape === 'sphere') segs.push([place([r * Math.cos(a), 0, r * Math.sin(a)]), place([r * Math.cos(b), 0, r * Math.sin(b)])]);
      }
    }
    if (v.shape === 'cylinder') for (let k = 0; k < 4; ++k) {
      const a = (k / 4) * 2 * Math.PI;
      segs.push([place([r * Math.cos(a), r * Math.sin(a), -h]), place([r * Math.cos(a), r * Math.sin(a), h])]);
    }
  }
  return segs;
}

// ---- drawing (module level: each takes the canvas context and the camera)

function drawSegment(ctx, cam, a, b) {
  const seg = cam.clipSegment(toView(a), toView(b));
  if (!seg) return;
  ctx.moveTo(seg[0][0], seg[0][1]);
  ctx.lineTo(seg[1][0], seg[1][1]);
}

function drawGrid(ctx, cam) {
  ctx.strokeStyle = 'rgba(90, 110, 130, 0.25)';
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let k = -5; k <= 5; ++k) {
    drawSegment(ctx, cam, [k * 0.2, -1, 0], [k * 0.2, 1, 0]);
    drawSegment(ctx, cam, [-1, k * 0.2, 0], [1, k * 0.2, 0]);
  }
  ctx.stroke();
}

/** Bones between joint origins, visual shapes as wireframes, joint origins as dots. */
function drawRobot(ctx, cam, sk, pose) {
  const n = sk.jointNames.length;
  const at = (i) => [pose.joints[3 * i], pose.joints[3 * i + 1], pose.joints[3 * i + 2]];
  const index = new Map(sk.jointNames.map((name, i) => [name, i]));
  ctx.strokeStyle = '#2f4858';
  ctx.lineWidth = 4;
  ctx.lineCap = 'round';
  ctx.beginPath();
  for (let i = 0; i < n; ++i) if (sk.joints[i].parent !== '') drawSegment(ctx, cam, at(index.get(sk.joints[i].parent)), at(i));
  ctx.stroke();
  ctx.strokeStyle = '#3468b2';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  const link = new Map(sk.effectorNames.map((name, i) => [name, i]));
  const frameOf = (e) => ({ p: Array.from(pose.effectors.slice(3 * e, 3 * e + 3)), q: Array.from(pose.effectorOrientations.slice(4 * e, 4 * e + 4)) });
  for (const v of sk.urdfVisuals) for (const [a, b] of shapeSegments(v, frameOf(link.get(v.link)))) drawSegment(ctx, cam, a, b);
  ctx.stroke();
  ctx.fillStyle = '#2f4858';
  for (let i = 0; i < n; ++i) {
    const [px, py, depth] = cam.project(toView(at(i)));
    if (depth > cam.near) ctx.fillRect(px - 2.5, py - 2.5, 5, 5);
  }
}

/** The tool target: a ring (red when the last solve missed it) and its x, y, z axes. */
function drawTool(ctx, cam, target, lastResult) {
  const [px, py, depth] = cam.project(toView(target.position));
  if (depth <= cam.near) return;
  ctx.strokeStyle = lastResult && !lastResult.reached ? '#c62828' : '#e07a1f';
  ctx.lineWidth = 2.5;
  ctx.beginPath();
  ctx.arc(px, py, PICK_RADIUS - 3, 0, 2 * Math.PI);
  ctx.stroke();
  for (const [x, y, z, color] of [[1, 0, 0, '#d32f2f'], [0, 1, 0, '#388e3c'], [0, 0, 1, '#1976d2']]) {
    ctx.strokeStyle = color;
    ctx.beginPath();
    drawSegment(ctx, cam, target.position, add(target.position, rotate(target.orientation, [0.08 * x, 0.08 * y, 0.08 * z])));
    ctx.stroke();
  }
}

/**
 * Pointer and keyboard input: dragging the tool ring moves the target in the view plane, dragging
 * elsewhere orbits, Q/E, A/D, W/S turn the target about world z, y, x. Returns a detach function.
 */
function attachInput(canvas, cam, s, invalidate) {
  const project = (p) => cam.project(toView(p));
  let active = null;
  const local = (e) => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  const down = (e) => {
    if (active !== null || !s.sk) return;
    const [px, py] = local(e);
    const [tx, ty] = project(s.target.position);
    active = { id: e.pointerId, kind: Math.hypot(px - tx, py - ty) <= PICK_RADIUS ? 'tool' : 'orbit', x: px, y: py };
    canvas.setPointerCapture?.(e.pointerId);
    e.preventDefault();
  };
  const move = (e) => {
    if (active === null || e.pointerId !== active.id) return;
    const [px, py] = local(e);
    if (active.kind === 'tool') {
      s.target.position = fromView(cam.unprojectOnViewPlane(px, py, toView(s.target.position)));
      s.dirty = true;
    } else {
      cam.yaw -= (px - active.x) * ORBIT_RATE;
      cam.pitch += (py - active.y) * ORBIT_RATE;
      cam.update();
    }
    active.x = px;
    active.y = py;
    invalidate();
  };
  const up = (e) => {
    if (active !== null && e.pointerId === active.id) active = null;
  };
  const KEYS = { q: [[0, 0, 1], 1], e: [[0, 0, 1], -1], a: [[0, 1, 0], 1], d: [[0, 1, 0], -1], w: [[1, 0, 0], 1], s: [[1, 0, 0], -1] };
  const key = (e) => {
    const turn = KEYS[e.key?.toLowerCase()];
    if (!turn || !s.sk || e.target?.tagName === 'INPUT') return;
    s.target.orientation = qmul(axisAngle(turn[0], turn[1] * TURN_STEP), s.target.orientation);
    s.dirty = true;
    invalidate();
  };
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  window.addEventListener('keydown', key);
  return () => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', move);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('pointercancel', up);
    window.removeEventListener('keydown', key);
  };
}


export function create({ ik, view, controls, invalidate }) {
  const { canvas } = view;
  const cam = createCamera({ center: [0, 0.45, 0], distance: 2.4, yaw: 0.7, pitch: 0.3 });
  const s = { sk: null, tool: 0, dofs: null, target: null, dirty: false, error: '', solves: 0, lastResult: null, sliders: [] };
  let pose = null;

  // ---- panel: file input, error line, joint sliders
  const files = group(controls, 'Robot');
  const input = document.createElement('input');
  Object.assign(input, { type: 'file', accept: '.urdf,.xml', id: 'robot-file', hidden: true });
  files.append(input);
  button(files, 'robot-open', 'Open URDF…', () => input.click());
  button(files, 'robot-builtin', 'Built-in arm', () => load(BUILT_IN_URDF, 'built-in'));
  const status = document.createElement('p');
  status.id = 'robot-status';
  status.setAttribute('role', 'status');
  files.append(status);
  const jointsGroup = group(controls, 'Joints');

  function showError(message) {
    s.error = message;
    status.textContent = message;
    status.style.color = '#b3261e';
  }
  function load(text, source) {
    let sk;
    try {
      sk = ik.Skeleton.fromURDF(text);
    } catch (e) {
      showError(`${source}: ${e.message}`);  // the robot on screen stays as it was
      invalidate();
      return false;
    }
    s.sk?.dispose();
    s.sk = sk;
    s.tool = chooseTool(sk);
    const { lower, upper } = sk.limits;
    const mid = (lo, hi, rest) => (Number.isFinite(lo) && Number.isFinite(hi) ? (lo + hi) / 2 : rest);
    s.dofs = Float64Array.from(lower, (lo, i) => {
      const v = mid(lo, upper[i], sk.restPose[i]);
      return Math.abs(v) < 1e-9 ? 0 : v;  // symmetric limits: exactly 0, not rounding noise
    });
    pose = sk.forward(s.dofs);
    s.target = { position: toolPosition(), orientation: toolOrientation() };
    s.error = '';
    status.textContent = `${sk.name || source}: ${sk.dofCount} DOFs, ${sk.effectorNames.length} links, tool ${sk.effectorNames[s.tool]}`;
    status.style.color = '';
    buildSliders();
    invalidate();
    return true;
  }
  function buildSliders() {
    jointsGroup.replaceChildren(jointsGroup.firstChild);
    const { lower, upper } = s.sk.limits;
    s.sliders = s.sk.dofNames.map((name, i) => {
      const lo = Number.isFinite(lower[i]) ? lower[i] : -Math.PI, hi = Number.isFinite(upper[i]) ? upper[i] : Math.PI;
      const el = slider(jointsGroup, `robot-dof-${i}`, name, { min: lo, max: hi, step: (hi - lo) / 1000 || 0.001, value: s.dofs[i] }, (v) => {
        s.dofs[i] = v;
        pose = s.sk.forward(s.dofs);
        s.target = { position: toolPosition(), orientation: toolOrientation() };
        colorSliders();
        invalidate();
      });
      return { el, lo, hi };
    });
    colorSliders();
  }
  function colorSliders() {
    s.sliders.forEach(({ el, lo, hi }, i) => {
      const margin = NEAR_LIMIT * (hi - lo);
      const near = s.dofs[i] <= lo + margin || s.dofs[i] >= hi - margin;
      el.style.accentColor = near ? '#c62828' : '';
      el.setValue(s.dofs[i]);
      el.dataset.nearLimit = String(near);
    });
  }
  input.addEventListener('change', async () => {
    const file = input.files[0];
    if (file) load(await file.text(), file.name);
    input.value = '';
  });
  const over = (e) => e.preventDefault();
  const drop = async (e) => {
    e.preventDefault();
    const file = e.dataTransfer?.files?.[0];
    if (file) load(await file.text(), file.name);
  };
  document.addEventListener('dragover', over);
  document.addEventListener('drop', drop);

  const toolPosition = () => Array.from(pose.effectors.slice(3 * s.tool, 3 * s.tool + 3));
  const toolOrientation = () => Array.from(pose.effectorOrientations.slice(4 * s.tool, 4 * s.tool + 4));
  const project = (p) => cam.project(toView(p));

  const detachInput = attachInput(canvas, cam, s, invalidate);

  function solve() {
    const result = s.sk.solve({
      targets: [{ effector: s.tool, position: s.target.position, orientation: s.target.orientation }],
      initial: s.dofs, maxIterations: MAX_ITERATIONS,
    });
    s.dofs = result.dofs;
    s.solves += 1;
    s.lastResult = { status: result.status, reached: result.reached, positionError: result.targets[0].positionError };
    pose = s.sk.forward(s.dofs);
    colorSliders();
  }

  function draw() {
    cam.update(view.width, view.height);
    const ctx = view.begin();
    ctx.fillStyle = '#f4f6f9';
    ctx.fillRect(0, 0, view.width, view.height);
    drawGrid(ctx, cam);
    if (s.sk) {
      drawRobot(ctx, cam, s.sk, pose);
      drawTool(ctx, cam, s.target, s.lastResult);
    }
    if (s.error) {
      ctx.fillStyle = '#b3261e';
      ctx.font = '13px system-ui, sans-serif';
      ctx.fillText(s.error.slice(0, 120), 12, view.height - 14);
    }
  }
  function frame() {
    if (s.dirty && s.sk) {
      s.dirty = false;
      solve();
    }
    draw();
    return false;
  }

  load(BUILT_IN_URDF, 'built-in');
  return {
    frame,
    draw,
    toScreen: (x, y, z) => project([x, y, z ?? 0]).slice(0, 2),
    toClient(x, y, z) {
      const r = canvas.getBoundingClientRect();
      const [px, py] = project([x, y, z ?? 0]);
      return [r.left + px, r.top + py];
    },
    /** Loads URDF text as the file picker does; returns false (and shows the error) when it is bad. */
    loadUrdf: (text, name = 'robot.urdf') => load(text, name),
    state: () => ({
      robot: s.sk?.name ?? null,
      tool: s.sk ? s.sk.effectorNames[s.tool] : null,
      toolPosition: s.sk ? toolPosition() : null,
      target: s.target && { position: [...s.target.position], orientation: [...s.target.orientation] },
      dofs: s.dofs ? [...s.dofs] : [],
      error: s.error,
      solves: s.solves,
      lastResult: s.lastResult && { ...s.lastResult },
      camera: cam.state(),
    }),
    dispose() {
      detachInput();
      document.removeEventListener('dragover', over);
      document.removeEventListener('drop', drop);
      s.sk?.dispose();
    },
  };
}
