// human.test.mjs — end-to-end tests of the 3D human scene (web/demo/scenes/human.mjs) in headless
// Chromium: real mouse events on the canvas (handle drags in the view plane, background orbit),
// checked through the window.articulateDemo hook. Saves build/screenshots/human.png.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, openDemo, screenshot, settle, startServer, state } from './support.mjs';

const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const toClient = (page, p) => page.evaluate((q) => window.articulateDemo.toClient(...q), p);

/** Real mouse drag from viewport point `a` to `b`. */
async function mouseDrag(page, a, b, steps = 12) {
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  await page.mouse.move(b[0], b[1], { steps });
  await page.mouse.up();
  // The scene keeps solving (at most 30 frames) until the pose settles, then drops the drag target.
  await page.waitForFunction(() => !window.articulateDemo.state.settling && window.articulateDemo.state.dragging === null);
  await settle(page);
}

let server, browser, page;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  page = await openDemo(browser.context, `${server.url}web/demo/#human`);
});
after(async () => {
  await browser?.close();
  await server?.stop();
});

describe('human scene', () => {
  test('the idle warm-up solves before the first drag and leaves the scene as it was', async () => {
    const fresh = await openDemo(browser.context, `${server.url}web/demo/#human`);
    await fresh.waitForFunction(() => window.articulateDemo.warmUpSolves >= 3);
    await settle(fresh);
    const s = await state(fresh);
    assert.deepEqual(s.dofs, s.restPose);
    assert.equal(s.solves, 0);
    assert.equal(s.lastResult, null);
    assert.deepEqual(s.costs, []);
    assert.equal(s.targets.right_hand, null);
    assert.deepEqual(await fresh.evaluate(() => window.articulateDemo.errors), []);
    // A key press ends the warm-up at once: the count stays where it was.
    await fresh.keyboard.press('Shift');
    const count = await fresh.evaluate(() => window.articulateDemo.warmUpSolves);
    await fresh.waitForTimeout(300);
    assert.equal(await fresh.evaluate(() => window.articulateDemo.warmUpSolves), count);
    assert.deepEqual(fresh.problems, []);
    await fresh.close();
  });

  test('loads from #human with no console errors, feet pinned, at the rest pose', async () => {
    assert.equal(await page.evaluate(() => window.articulateDemo.scene), 'human');
    assert.equal(await page.inputValue('#scene-picker'), 'human');
    const s = await state(page);
    assert.deepEqual(s.pinned, ['left_foot', 'right_foot']);
    assert.equal(s.targets.right_hand, null);
    assert.ok(dist(s.targets.left_foot, s.effectors.left_foot) < 1e-12);
    assert.deepEqual(s.dofs, s.restPose);
    // The humanoid is 1.75 m tall, feet on the ground.
    assert.ok(Math.abs(s.effectors.head[1] - 1.75) < 1e-9 && Math.abs(s.effectors.left_foot[1]) < 1e-9);
    assert.deepEqual(page.problems, []);
    assert.deepEqual(await page.evaluate(() => window.articulateDemo.errors), []);
  });

  test('dragging the right hand ring moves the hand to the drop point; the pinned feet stay put', async () => {
    const s0 = await state(page);
    const hand0 = s0.effectors.right_hand;
    const from = await toClient(page, hand0);
    // A reachable drop point in the view plane through the hand: 0.4 m up, 0.15 m left on screen.
    const to = await toClient(page, hand0.map((v, i) => v + 0.4 * s0.camera.up[i] - 0.15 * s0.camera.right[i]));
    await mouseDrag(page, from, to);
    const s = await state(page);
    assert.equal(s.dragging, null, 'drag finished');
    assert.equal(s.targets.right_hand, null, 'a released hand has no target after the drag');
    assert.equal(s.lastDrag.effector, 'right_hand');
    const goal = s.lastDrag.target;
    // The target lies under the drop point, in the plane through the hand parallel to the view plane.
    const back = await toClient(page, goal);
    assert.ok(Math.hypot(back[0] - to[0], back[1] - to[1]) < 0.5, `target projects to ${back}, dropped at ${to}`);
    assert.ok(Math.abs(dot(goal, s.camera.forward) - dot(hand0, s.camera.forward)) < 1e-9, 'target at the hand depth');
    const before = dist(hand0, goal), after = dist(s.effectors.right_hand, goal);
    assert.ok(before > 0.4, `drop point ${before} m away`);
    assert.ok(after < 0.01, `hand ${after} m from the drop point (was ${before})`);
    for (const foot of ['left_foot', 'right_foot', 'left_toes', 'right_toes']) {
      assert.ok(dist(s.effectors[foot], s0.effectors[foot]) < 1e-3, `${foot} moved ${dist(s.effectors[foot], s0.effectors[foot])} m`);
    }
    assert.ok(s.solves >= 2, `solved per frame while dragging (${s.solves})`);
    assert.ok(s.costs.length >= 2 && s.lastResult.iterations >= 1 && s.lastResult.iterations <= 30);
    assert.match(await page.textContent('#panel [data-field="status"]'), /converged|iteration-limit|stalled/);
    await screenshot(page, 'human');
    assert.deepEqual(page.problems, []);
  });

  test('dragging the background orbits the camera without changing the pose', async () => {
    const s0 = await state(page);
    const box = await page.evaluate(() => {
      const r = document.getElementById('view').getBoundingClientRect();
      return { left: r.left, top: r.top, width: r.width, height: r.height };
    });
    const start = [box.left + 30, box.top + 30];  // top-left corner: sky, no handle
    await mouseDrag(page, start, [start[0] + 120, start[1] + 40], 8);
    const s = await state(page);
    assert.ok(Math.abs(s.camera.yaw - s0.camera.yaw) > 0.5, `yaw ${s0.camera.yaw} -> ${s.camera.yaw}`);
    assert.ok(s.camera.pitch > s0.camera.pitch, `pitch ${s0.camera.pitch} -> ${s.camera.pitch}`);
    assert.equal(s.solves, s0.solves, 'orbiting does not solve');
    assert.deepEqual(s.dofs, s0.dofs);
    // The eye stays on the orbit sphere around the center.
    assert.ok(Math.abs(dist(s.camera.eye, s.camera.center) - s.camera.distance) < 1e-9);
  });

  test('pin toggles: a pinned hand holds while the other hand is dragged; a released foot has no target', async () => {
    await page.check('#human-pin-right_hand');
    await settle(page);
    let s = await state(page);
    assert.ok(s.pinned.includes('right_hand'));
    const held = s.effectors.right_hand;
    assert.ok(dist(s.targets.right_hand, held) < 1e-3, 'pinned where it is');
    const from = await toClient(page, s.effectors.left_hand);
    await mouseDrag(page, from, await toClient(page, s.effectors.left_hand.map((v, i) => v + 0.3 * s.camera.up[i])));
    s = await state(page);
    assert.equal(s.lastDrag.effector, 'left_hand');
    assert.ok(dist(s.effectors.left_hand, s.lastDrag.target) < 0.01, `left hand ${dist(s.effectors.left_hand, s.lastDrag.target)} m off`);
    assert.ok(dist(s.effectors.right_hand, held) < 1e-3, `pinned right hand moved ${dist(s.effectors.right_hand, held)} m`);
    await page.uncheck('#human-pin-left_foot');
    await settle(page);
    s = await state(page);
    assert.deepEqual(s.pinned, ['right_hand', 'right_foot']);
    assert.equal(s.targets.left_foot, null);
    assert.deepEqual(page.problems, []);
  });

  test('sliders set the weights; reset restores the rest pose and re-pins in place', async () => {
    await page.fill('#human-prior', '0.6');
    await page.fill('#human-regularization', '0');
    await settle(page);
    let s = await state(page);
    assert.ok(Math.abs(s.priorWeight - 10 ** (3.5 * 0.6 - 5)) < 1e-12, `prior weight ${s.priorWeight}`);
    assert.equal(s.regularization, 0);
    assert.match(await page.textContent('output[for="human-prior"]'), /^0\.001259/);
    await page.click('#human-reset');
    await settle(page);
    s = await state(page);
    assert.deepEqual(s.dofs, s.restPose);
    assert.ok(dist(s.targets.right_hand, s.effectors.right_hand) < 1e-12);
    assert.deepEqual(page.problems, []);
  });
});
