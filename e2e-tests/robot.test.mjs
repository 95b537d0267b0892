// robot.test.mjs — the "Robot (URDF)" demo scene (issue 13, item 5) in headless Chromium with real
// mouse and keyboard input, checked through window.articulateDemo: the built-in arm (mimic finger),
// dragging and turning the tool target onto a full pose, loading a UR5-type URDF through the
// page's file input and by drag-and-drop, broken files reported in the page with their location
// while the previous robot keeps working, undo across loads, the URL state round trip, and
// screenshots at desktop, phone portrait and phone landscape (build/screenshots/robot-*.png).
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { canvasBox, launchBrowser, openDemo, root, screenshot, settle, startServer, state } from './support.mjs';

const dist = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));
const UR5 = readFileSync(join(root, 'native-tests', 'data', 'urdf', 'ur5.urdf'), 'utf8');
const VIEWPORTS = { desktop: { width: 1280, height: 800 }, phone: { width: 390, height: 844 }, landscape: { width: 844, height: 390 } };

/** 4x4 row-major products for an independent modified-DH (Craig) forward kinematics of the Panda. */
const matmul = (A, B) => A.map((row) => B[0].map((_, j) => row.reduce((t, v, k) => t + v * B[k][j], 0)));
const rotX = (t) => [[1, 0, 0, 0], [0, Math.cos(t), -Math.sin(t), 0], [0, Math.sin(t), Math.cos(t), 0], [0, 0, 0, 1]];
const rotZ = (t) => [[Math.cos(t), -Math.sin(t), 0, 0], [Math.sin(t), Math.cos(t), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
const trans = (x, y, z) => [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]];
/** Franka's published modified-DH table (a, d, alpha), the flange (d = 0.107), the hand (-45°) and the tcp (0.1034 m). */
function pandaTcp(q) {
  const a = [0, 0, 0, 0.0825, -0.0825, 0, 0.088], d = [0.333, 0, 0.316, 0, 0.384, 0, 0];
  const alpha = [0, -Math.PI / 2, Math.PI / 2, Math.PI / 2, -Math.PI / 2, Math.PI / 2, Math.PI / 2];
  let T = trans(0, 0, 0);
  for (let i = 0; i < 7; ++i) T = matmul(T, matmul(matmul(rotX(alpha[i]), trans(a[i], 0, 0)), matmul(rotZ(q[i]), trans(0, 0, d[i]))));
  T = matmul(T, matmul(trans(0, 0, 0.107), matmul(rotZ(-Math.PI / 4), trans(0, 0, 0.1034))));
  return [T[0][3], T[1][3], T[2][3]];
}

let server, browser, page;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  page = await openDemo(browser.context, `${server.demoURL}#robot`);
  await page.setViewportSize(VIEWPORTS.desktop);
  await settle(page);
});
after(async () => {
  await browser?.close();
  await server?.stop();
});

const toClient = (p) => page.evaluate((q) => window.articulateDemo.toClient(...q), p);
async function mouseDrag(a, b, steps = 10) {
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  await page.mouse.move(b[0], b[1], { steps });
  await page.mouse.up();
  await settle(page);
}
/** Drops a file named `name` holding `text` on the canvas, as a file dragged from the desktop. */
async function dropFile(target, name, text) {
  await target.evaluate(([n, t]) => {
    const dt = new DataTransfer();
    dt.items.add(new File([t], n, { type: 'application/xml' }));
    document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, [name, text]);
}
/** Chooses a file in the scene's "Open URDF…" input and waits until the message changes. */
async function openFile(name, text) {
  const before = (await state(page)).message.text;
  await page.setInputFiles('#robot-file', { name, mimeType: 'application/xml', buffer: Buffer.from(text) });
  await page.waitForFunction((m) => window.articulateDemo.state.message.text !== m, before);
  await settle(page);
  return state(page);
}
/** Drags the target by (du, dv) meters along the view's up / right and asserts the tool reached it. */
async function dragTool(du, dv, { orientation = true } = {}) {
  const s0 = await state(page);
  const { up, right } = s0.view;
  const goal = s0.target.map((v, i) => v + du * up[i] + dv * right[i]);
  await mouseDrag(await toClient(s0.target), await toClient(goal));
  const s = await state(page);
  assert.ok(dist(s.target, goal) < 0.02, `target ${s.target} near the drop point ${goal}`);
  assert.equal(s.lastResult.reached, true, s.lastResult.status);
  assert.ok(dist(s.tip, s.target) < 1e-4, `tool ${s.tip} on target ${s.target}`);
  if (orientation) assert.ok(s.lastResult.orientationError < 1e-4 && s.lastResult.toolAngle < 1e-3, `orientation kept: ${s.lastResult.toolAngle} rad`);
  s.dofs.forEach((v, i) => assert.ok(v >= s.lower[i] - 1e-12 && v <= s.upper[i] + 1e-12, `${s.dofNames[i]} = ${v} within limits`));
  return s;
}

describe('Robot (URDF) scene', () => {
  test('opens with the built-in arm: 7 revolute joints, a gripper whose right finger mimics the left', async () => {
    const s = await state(page);
    assert.equal(page.problems.length, 0, page.problems.join(' | '));
    assert.equal(s.robot, 'panda-type arm');
    assert.equal(s.tool, 'tcp');
    assert.deepEqual(s.mimics, ['finger_right']);
    assert.equal(s.dofNames.length, 8, 'the mimic finger is not a DOF of its own');
    assert.equal(await page.locator('#controls input[type=range]').count(), 8);
    // Each finger slides finger_left's value along the hand's ±y: they are 2 q apart.
    const gap = (st) => dist(st.linkPositions[st.links.indexOf('left_finger')], st.linkPositions[st.links.indexOf('right_finger')]);
    assert.ok(Math.abs(gap(s) - 2 * s.dofs[7]) < 1e-12, `gap ${gap(s)} = 2 × ${s.dofs[7]}`);
    await page.fill('#robot-q7', '0.039');
    await settle(page);
    const s1 = await state(page);
    assert.ok(Math.abs(gap(s1) - 0.078) < 1e-9, `after the slider, gap ${gap(s1)}`);
    assert.ok(await page.evaluate(() => document.getElementById('robot-q7').parentElement.classList.contains('near-limit')), '0.039 of 0 .. 0.04 is near the limit');
    // The URDF's tcp agrees with an independent modified-DH composition, at a pose applied as pose JSON.
    const q = [0.3, -0.5, 0.2, -2.0, 0.4, 1.9, -0.6, 0.01];
    await page.click('#share summary');
    await page.fill('#share-text', JSON.stringify({ format: 'articulate-pose', version: 1, dofs: Object.fromEntries(s.dofNames.map((n, i) => [n, q[i]])) }));
    await page.click('#share-apply');
    await settle(page);
    const sq = await state(page);
    assert.deepEqual(sq.dofs, q);
    assert.ok(dist(sq.tip, pandaTcp(q)) < 1e-12, `tcp ${sq.tip} vs DH ${pandaTcp(q)}`);
    await page.click('#share summary');
    // The tcp sits 0.1034 m along the hand's z from the flange.
    const tcp = s1.tip, flange = s1.linkPositions[s1.links.indexOf('flange')];
    assert.ok(Math.abs(dist(tcp, flange) - 0.1034) < 1e-12);
    await page.click('#robot-reset');
    await settle(page);
    assert.deepEqual((await state(page)).dofs, [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.02], 'Reset pose: the ready pose');
  });

  test('dragging the target moves the tool onto its full pose; the ring and q/e keys turn it', async () => {
    await dragTool(0.12, -0.1);
    const s1 = await state(page);
    const [cx, cy] = await toClient(s1.target);
    await mouseDrag([cx + 46, cy], [cx, cy + 46], 8);  // a quarter turn on screen with the ring
    const s2 = await state(page);
    const turned = (a, b) => 2 * Math.acos(Math.min(1, Math.abs(a.reduce((t, v, i) => t + v * b[i], 0))));
    assert.ok(Math.abs(turned(s2.orientation, s1.orientation) - Math.PI / 2) < 0.1, `the ring turned ${turned(s2.orientation, s1.orientation)} rad`);
    assert.ok(s2.lastResult.reached && s2.lastResult.orientationError < 1e-4, s2.lastResult.status);
    await page.focus('#view');
    for (let k = 0; k < 4; ++k) await page.keyboard.press('e');
    await settle(page);
    const s3 = await state(page);
    assert.ok(Math.abs(turned(s3.orientation, s2.orientation) - 0.2) < 1e-9, `four e presses turn 0.2 rad: ${turned(s3.orientation, s2.orientation)}`);
    assert.ok(s3.lastResult.reached && turned(s3.toolOrientation, s3.orientation) < 1e-3, 'the tool follows the keys');
    await screenshot(page, 'robot-dragged');
  });

  test('a UR5-type URDF loads through the file input: zero-pose FK, the tool follows a drag', async () => {
    const s = await openFile('ur5.urdf', UR5);
    assert.equal(s.message.error, false, s.message.text);
    assert.match(s.message.text, /loaded ur5: 6 DOFs, 8 links; tool flange/);
    assert.equal(s.robot, 'ur5');
    assert.deepEqual(s.dofs, [0, 0, 0, 0, 0, 0], 'symmetric limits: the start pose is mid-limits');
    // UR5 standard DH at q = 0: flange at (a2 + a3, -(d4 + d6), d1 - d5).
    const expected = [-0.425 - 0.39225, -(0.10915 + 0.0823), 0.089159 - 0.09465];
    assert.ok(dist(s.tip, expected) < 1e-12, `flange ${s.tip} vs ${expected}`);
    assert.equal(await page.locator('#controls input[type=range]').count(), 6);
    await dragTool(0.1, 0.15);
    assert.ok(await page.evaluate(() => window.articulateDemo.canUndo));
    await screenshot(page, 'robot-ur5');
  });

  test('broken files show their location in the page; the previous robot stays and still solves', async () => {
    const badLimit = UR5.replace(/(<joint name="elbow_joint"[\s\S]*?<limit lower=")[^"]*/, '$1abc');
    assert.notEqual(badLimit, UR5);
    const s = await openFile('bad-limit.urdf', badLimit);
    assert.equal(s.message.error, true);
    assert.match(s.message.text, /^bad-limit\.urdf: robot\/joint\[3\]\/limit@lower: .*abc/);
    assert.match(await page.textContent('#robot-message'), /robot\/joint\[3\]\/limit@lower/);
    assert.ok(await page.isVisible('#robot-message'));
    assert.equal(await page.getAttribute('#robot-message', 'role'), 'alert');
    const t = await openFile('truncated.urdf', UR5.slice(0, 900));
    assert.match(t.message.text, /truncated\.urdf: xml: line \d+, column \d+/);
    assert.equal(t.robot, 'ur5', 'the UR5 is still loaded');
    assert.deepEqual(t.dofs, s.dofs, 'and its pose is unchanged');
    const fixedOnly = '<robot name="statue"><link name="base"/><link name="head"/><joint name="neck" type="fixed"><parent link="base"/><child link="head"/></joint></robot>';
    const f = await openFile('statue.urdf', fixedOnly);
    assert.match(f.message.text, /statue\.urdf: robot: has no movable joints/);
    assert.equal(f.robot, 'ur5');
    await dragTool(-0.1, 0.05);
    assert.deepEqual(page.problems, []);
    await screenshot(page, 'robot-error');
  });

  test('drag-and-drop of a .urdf file loads it; undo goes back to the previous robot', async () => {
    await dropFile(page, 'panda.urdf', readFileSync(join(root, 'native-tests', 'data', 'urdf', 'panda.urdf'), 'utf8'));
    await page.waitForFunction(() => window.articulateDemo.state.source === 'panda.urdf');
    await settle(page);
    const s = await state(page);
    assert.equal(s.message.error, false, s.message.text);
    assert.ok(s.mimics.length >= 1, 'the Panda-type file has a mimic finger');
    await dragTool(0.08, 0.08);
    await page.click('#undo');  // back to the pose before the drag
    await page.click('#undo');  // back to the UR5
    await settle(page);
    const u = await state(page);
    assert.equal(u.robot, 'ur5');
    await page.click('#redo');
    await settle(page);
    assert.equal((await state(page)).source, 'panda.urdf');
  });

  test('a file dropped during the idle warm-up loads, and the warm-up goes on with the new robot', async () => {
    // No pointer or key press first, which would end the warm-up: it must not reach for the robot
    // the load disposed.
    const fresh = await openDemo(browser.context, `${server.demoURL}#robot`);
    try {
      await dropFile(fresh, 'ur5.urdf', UR5);
      await fresh.waitForFunction(() => window.articulateDemo.state.source === 'ur5.urdf');
      await fresh.waitForTimeout(600);  // past WARM_UP_MS
      const s = await state(fresh);
      assert.equal(s.message.error, false, s.message.text);
      assert.deepEqual(await fresh.evaluate(() => window.articulateDemo.errors), []);
      assert.ok((await fresh.evaluate(() => window.articulateDemo.warmUpSolves)) > 0);
      assert.deepEqual(fresh.problems, []);
    } finally {
      await fresh.close();
    }
  });

  test('a branched torso (5 joints per arm) follows the position alone once the orientation is off', async () => {
    const s0 = await openFile('torso.urdf', readFileSync(join(root, 'native-tests', 'data', 'urdf', 'torso.urdf'), 'utf8'));
    assert.equal(s0.message.error, false, s0.message.text);
    await page.uncheck('#robot-orientation');
    await settle(page);
    const s = await dragTool(0.06, -0.06, { orientation: false });
    assert.equal(s.useOrientation, false);
    assert.ok(s.lastResult.orientationError === 0, 'no orientation target');
    await page.focus('#view');
    await page.keyboard.press('ArrowUp');
    await settle(page);
    const k = await state(page);
    assert.ok(Math.abs(dist(k.target, s.target) - 0.01) < 1e-9, 'ArrowUp moves the target 1 cm');
    assert.ok(k.lastResult.reached && dist(k.tip, k.target) < 1e-4);
    await page.keyboard.press('q');
    await settle(page);
    assert.deepEqual((await state(page)).orientation, k.orientation, 'q/e do nothing without the orientation');
  });

  test('the shared link restores the robot, the pose and the target', async () => {
    const loaded = await openFile('ur5.urdf', UR5);
    const ur5URL = await page.evaluate(() => window.articulateDemo.shareURL());
    const copy = await openDemo(browser.context, ur5URL);
    const c = await copy.evaluate(() => window.articulateDemo.state);
    assert.equal(c.robot, 'ur5', 'a loaded robot travels in the link');
    assert.deepEqual(c.dofs, loaded.dofs);
    await copy.close();
    await page.click('#robot-builtin');
    await settle(page);
    await dragTool(-0.1, -0.1);
    const s = await state(page);
    const url = await page.evaluate(() => window.articulateDemo.shareURL());
    const other = await openDemo(browser.context, url);
    const r = await other.evaluate(() => window.articulateDemo.state);
    assert.equal(r.robot, 'panda-type arm');
    assert.deepEqual(r.dofs, s.dofs);
    assert.deepEqual(r.target, s.target);
    await other.close();
  });

  test('screenshots at desktop, phone portrait and phone landscape; the robot and controls fit', async () => {
    await page.click('#reset-all');
    await page.waitForFunction(() => window.articulateDemo.ready && window.articulateDemo.scene === 'robot');
    for (const [name, size] of Object.entries(VIEWPORTS)) {
      await page.setViewportSize(size);
      // Click "Fit" without scrolling the page or the side panel, so the screenshot shows the page top.
      await page.evaluate(() => {
        document.getElementById('robot-fit').click();
        document.querySelector('aside').scrollTop = 0;
        scrollTo(0, 0);
      });
      await settle(page);
      const box = await canvasBox(page);
      assert.ok(box.bottom <= box.height + 1 && box.right <= box.width + 1, `${name}: canvas inside the viewport`);
      const s = await state(page);
      for (const p of [...s.linkPositions, s.target]) {
        const [x, y] = await toClient(p);
        assert.ok(x >= box.left && x <= box.right && y >= box.top && y <= box.bottom, `${name}: ${p} on the canvas`);
      }
      await screenshot(page, `robot-${name}`);
    }
    await page.setViewportSize(VIEWPORTS.desktop);
  });
});
