// features.test.mjs — one test per defect fixed in the demo (issue 11), in headless Chromium with
// real mouse, touch and keyboard input, checked through window.articulateDemo: keyboard moves and
// focus, the landscape phone layout, undo / redo, the URL state round trip, line search off
// diverging, single-stepping, the arm-motion clip, the 7-DOF arm drag, key frames. Also saves a
// screenshot of every scene at desktop, phone portrait and phone landscape in build/screenshots/.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasBox, drag, launchBrowser, openDemo, pickScene, screenshot, settle, startServer, state } from './support.mjs';

const dist = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));
const SCENES = ['two-link', 'lamp', 'optimization', 'arm7', 'human'];
const VIEWPORTS = { desktop: { width: 1280, height: 800 }, phone: { width: 390, height: 844 }, landscape: { width: 844, height: 390 } };

let server, browser, page;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  page = await openDemo(browser.context, server.demoURL);
});
after(async () => {
  await browser?.close();
  await server?.stop();
});

/** Real mouse drag between two viewport points. */
async function mouseDrag(a, b, steps = 10) {
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  await page.mouse.move(b[0], b[1], { steps });
  await page.mouse.up();
  await settle(page);
}
const toClient = (p) => page.evaluate((q) => window.articulateDemo.toClient(...q), p);

describe('keyboard', () => {
  test('a canvas drag takes focus from the picker; arrows move the target (Shift: 10x)', async () => {
    await pickScene(page, 'two-link');
    await page.focus('#scene-picker');
    const s0 = await state(page);
    await drag(page, s0.target, [1.0, 0.5]);
    assert.equal(await page.evaluate(() => document.activeElement.id), 'view', 'the canvas has focus after a drag');
    const s1 = await state(page);
    await page.keyboard.press('ArrowDown');
    await settle(page);
    const s2 = await state(page);
    assert.equal(await page.evaluate(() => window.articulateDemo.scene), 'two-link', 'ArrowDown did not switch the scene');
    assert.ok(Math.abs(s2.target[1] - (s1.target[1] - 0.02)) < 1e-12 && s2.target[0] === s1.target[0], `down by 0.02: ${s1.target} -> ${s2.target}`);
    await page.keyboard.press('Shift+ArrowRight');
    await settle(page);
    const s3 = await state(page);
    assert.ok(Math.abs(s3.target[0] - (s2.target[0] + 0.2)) < 1e-12, 'Shift: ten times the step');
    assert.ok(dist(s3.tip, s3.target) < 1e-9, 'the arm follows the keyboard-moved target');
  });

  test('3D: Tab cycles the handles on the canvas, arrows move the selected one, keys orbit', async () => {
    await pickScene(page, 'human');
    await page.focus('#view');
    const s0 = await state(page);
    await page.keyboard.press('Tab');
    const s1 = await state(page);
    assert.equal(await page.evaluate(() => document.activeElement.id), 'view', 'Tab stays on the canvas while cycling');
    assert.notEqual(s1.selected, s0.selected);
    await page.keyboard.press('d');
    const s2 = await state(page);
    assert.ok(Math.abs(s2.camera.yaw - (s1.camera.yaw - 0.06)) < 1e-12, 'd orbits the camera');
    while ((await state(page)).selected !== 'right_hand') await page.keyboard.press('Shift+Tab');
    const hand0 = (await state(page)).effectors.right_hand;
    for (let i = 0; i < 4; ++i) await page.keyboard.press('Shift+ArrowUp');
    await page.waitForFunction(() => !window.articulateDemo.state.settling && window.articulateDemo.state.dragging === null);
    const s3 = await state(page);
    const up = s3.camera.up;
    const rise = s3.effectors.right_hand.map((v, i) => v - hand0[i]).reduce((a, v, i) => a + v * up[i], 0);
    assert.ok(rise > 0.3, `the hand moved up the screen by ${rise} m (asked 0.4 m)`);
    assert.ok(dist(s3.effectors.left_foot, s3.targets.left_foot) < 1e-3, 'the pinned foot held');
  });

  test('the live region announces status changes only, not every frame', async () => {
    await pickScene(page, 'lamp');
    const live = await page.evaluate(() => [...document.querySelectorAll('[aria-live]')].map((e) => e.dataset.field ?? e.id));
    assert.deepEqual(live, ['announce'], 'one live region');
    const s = await state(page);
    const changes = await page.evaluate(() => {
      const el = document.querySelector('[data-field="announce"]');
      let n = 0;
      new MutationObserver(() => (n += 1)).observe(el, { childList: true, characterData: true, subtree: true });
      window.__announceCount = () => n;
    });
    void changes;
    await drag(page, s.head, [1.3, 1.1], 20);
    const n = await page.evaluate(() => window.__announceCount());
    assert.ok(n <= 3, `a 20-step drag announced ${n} times`);
  });
});

describe('text', () => {
  test('help matches the mode; "Elbow (analytic)" is disabled in numerical mode', async () => {
    await pickScene(page, 'two-link');
    assert.match(await page.textContent('#scene-help'), /Drag the target/);
    await page.check('#tl-mode-fk');
    await settle(page);
    assert.match(await page.textContent('#scene-help'), /Forward mode: move the θ1 and θ2 sliders/);
    await page.check('#tl-mode-ik');
    await page.selectOption('#tl-solver', 'numerical');
    await settle(page);
    assert.equal(await page.isDisabled('#tl-elbow'), true);
    await page.selectOption('#tl-solver', 'analytic');
    await settle(page);
    assert.equal(await page.isDisabled('#tl-elbow'), false);
    // Fixed-height status and note: a drag does not move the plot below them.
    await pickScene(page, 'optimization');
    const top = () => page.evaluate(() => document.querySelector('#panel canvas').getBoundingClientRect().top);
    const before = await top();
    await drag(page, (await state(page)).start, [4.5, -2.5]);
    assert.equal(await top(), before, 'the cost plot stays put');
  });
});

describe('layout', () => {
  test('phone landscape: the page fits the viewport, the figure is on screen, the status is visible', async (t) => {
    await page.setViewportSize(VIEWPORTS.landscape);
    t.after(() => page.setViewportSize({ width: 1200, height: 800 }));
    for (const name of ['lamp', 'human']) {
      await pickScene(page, name);
      const box = await canvasBox(page);
      const fits = await page.evaluate(() => ({
        scroll: document.documentElement.scrollHeight, panel: document.getElementById('panel').getBoundingClientRect().toJSON(),
      }));
      assert.ok(box.bottom <= box.height + 0.5 && box.top >= 0, `${name}: canvas ${box.top}..${box.bottom} in ${box.height}`);
      assert.ok(fits.scroll <= box.height + 1, `${name}: no vertical page scroll (${fits.scroll})`);
      assert.ok(fits.panel.top >= 0 && fits.panel.top < box.height - 40, `${name}: status panel in view`);
      const s = await state(page);
      const points = name === 'human' ? [s.effectors.head, s.effectors.left_foot, s.effectors.right_foot] : [s.head, s.foot];
      for (const p of points) {
        const [x, y] = await toClient(p);
        assert.ok(x >= box.left && x <= box.right && y >= box.top && y <= box.bottom, `${name}: ${p} drawn at ${x}, ${y} inside the canvas`);
      }
    }
  });

  test('3D: a two-finger pinch zooms and a two-finger drag pans', async () => {
    await pickScene(page, 'human');
    const box = await canvasBox(page);
    const c0 = (await state(page)).camera;
    const cx = (box.left + box.right) / 2, cy = box.top + 60;  // above the figure: no handle there
    const cdp = await page.context().newCDPSession(page);
    const fingers = (spread, shift = 0) => [{ x: cx - spread + shift, y: cy, id: 1 }, { x: cx + spread + shift, y: cy, id: 2 }];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: fingers(30) });
    for (let k = 1; k <= 6; ++k) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: fingers(30 + 10 * k) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await settle(page);
    const c1 = (await state(page)).camera;
    assert.ok(Math.abs(c1.distance - c0.distance * (60 / 180)) < 0.02 * c0.distance, `spread x3 zooms in x3: ${c0.distance} -> ${c1.distance}`);
    assert.ok(Math.abs(c1.yaw - c0.yaw) < 1e-12, 'a pinch does not orbit');
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: fingers(40) });
    for (let k = 1; k <= 5; ++k) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: fingers(40, 20 * k) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await cdp.detach();
    await settle(page);
    const c2 = (await state(page)).camera;
    assert.ok(dist(c2.center, c1.center) > 0.05 && Math.abs(c2.distance - c1.distance) < 1e-9, 'two fingers moving together pan');
    await page.click('#reset-all');
    await page.waitForFunction(() => window.articulateDemo.ready);
  });

  test('3D: wheel zooms toward the cursor, Fit frames the figure; the dragged target stays on the canvas', async () => {
    await pickScene(page, 'human');
    const box = await canvasBox(page);
    const d0 = (await state(page)).camera.distance;
    await page.mouse.move(box.left + 200, box.top + 200);
    await page.mouse.wheel(0, -300);
    await settle(page);
    assert.ok((await state(page)).camera.distance < d0 * 0.8, 'wheel zoomed in');
    await page.click('#human-fit');
    await settle(page);
    const s = await state(page);
    for (const p of [s.effectors.head, s.effectors.left_foot]) {
      const [x, y] = await toClient(p);
      assert.ok(y > box.top && y < box.bottom && x > box.left && x < box.right, 'fit shows the figure');
    }
    // Drag the head ring far above the canvas: the target stops at the canvas edge.
    await mouseDrag(await toClient(s.effectors.head), [(box.left + box.right) / 2, box.top - 300]);
    await page.waitForFunction(() => !window.articulateDemo.state.settling && window.articulateDemo.state.dragging === null);
    const last = (await state(page)).lastDrag;
    assert.ok(last.pointer[1] >= 0, `target pointer y ${last.pointer[1]} stays on the canvas`);
    await page.click('#human-reset');
  });
});

describe('undo, redo and sharing', () => {
  test('undo / redo step through the drags of the lamp', async () => {
    await pickScene(page, 'lamp');
    const a = await state(page);
    await drag(page, a.head, [1.2, 1.2]);
    const b = await state(page);
    await drag(page, b.head, [0.8, 1.5]);
    const c = await state(page);
    assert.ok(dist(b.dofs, c.dofs) > 0.05);
    await page.click('#undo');
    await settle(page);
    assert.ok(dist((await state(page)).dofs, b.dofs) < 1e-12, 'undo restores the pose after the first drag');
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.ok(dist((await state(page)).dofs, a.dofs) < 1e-12, 'Ctrl+Z: back to the start');
    assert.equal(await page.isDisabled('#undo'), true);
    await page.click('#redo');
    await page.click('#redo');
    await settle(page);
    const r = await state(page);
    assert.ok(dist(r.dofs, c.dofs) < 1e-12 && dist(r.target, c.target) < 1e-12, 'redo twice: the last drag again');
  });

  test('the share URL restores scene, settings and pose in a fresh page; pose JSON round-trips', async () => {
    await pickScene(page, 'lamp');
    await page.selectOption('#lamp-method', 'gn');
    await page.uncheck('#lamp-line-search');
    await page.fill('#lamp-step', '0.5');
    await drag(page, (await state(page)).head, [1.0, 1.4]);
    const s = await state(page);
    const url = await page.evaluate(() => window.articulateDemo.shareURL());
    const other = await openDemo(browser.context, url);
    const t = await state(other);
    assert.equal(await other.evaluate(() => window.articulateDemo.scene), 'lamp');
    assert.deepEqual([t.method, t.lineSearch, t.stepSize], ['gn', false, 0.5]);
    assert.ok(dist(t.dofs, s.dofs) === 0 && dist(t.target, s.target) === 0, 'exact pose and target');
    assert.equal(await other.isChecked('#lamp-line-search'), false);
    assert.deepEqual(other.problems, []);
    await other.close();
    // Copy pose JSON, change the pose, apply the JSON: the pose comes back.
    await page.click('#share summary');
    await page.click('#share-pose');
    const json = await page.inputValue('#share-text');
    assert.match(json, /articulate-pose/);
    await page.click('#lamp-reset');
    await page.click('#share-apply');
    await settle(page);
    assert.ok(dist((await state(page)).dofs, s.dofs) < 1e-12, 'pose JSON applied');
    await page.fill('#share-text', '{"format": "articulate-pose", "version": 1, "dofs": {"nope": 1}}');
    await page.click('#share-apply');
    assert.match(await page.textContent('#share-message'), /^error: .*nope/);
    await page.click('#reset-all');
    await page.waitForFunction(() => window.articulateDemo.ready);
    const fresh = await state(page);
    assert.deepEqual([fresh.method, fresh.lineSearch, fresh.stepSize], ['lm', true, 1]);
    await page.click('#share summary');
  });
});

describe('sharing every scene', () => {
  test('each scene\'s share URL restores its snapshot exactly in a fresh page', async () => {
    for (const name of SCENES) {
      await pickScene(page, name);
      const s = await state(page);
      // Change something first: a drag on the scene's own target (2D) or a keyboard nudge (3D).
      await page.focus('#view');
      for (const key of ['ArrowUp', 'ArrowUp', 'ArrowLeft']) await page.keyboard.press(key);
      await settle(page);
      await page.waitForFunction(() => !window.articulateDemo.state.settling);
      const url = await page.evaluate(() => window.articulateDemo.shareURL());
      const snap = JSON.parse(decodeURIComponent(new URL(url).hash.split('&s=')[1]));
      const other = await openDemo(browser.context, url);
      const url2 = await other.evaluate(() => window.articulateDemo.shareURL());
      const snap2 = JSON.parse(decodeURIComponent(new URL(url2).hash.split('&s=')[1]));
      assert.deepEqual(snap2, snap, `${name}: the restored page shares the same state`);
      assert.notDeepEqual((await state(other)).dofs ?? (await state(other)).start, s.dofs ?? s.start, `${name}: the state changed before sharing`);
      assert.deepEqual(other.problems, []);
      assert.deepEqual(await other.evaluate(() => window.articulateDemo.errors), []);
      await other.close();
    }
  });

  test('a malformed URL state is ignored with a message naming the field', async () => {
    await pickScene(page, 'lamp');
    const good = JSON.parse(decodeURIComponent(new URL(await page.evaluate(() => window.articulateDemo.shareURL())).hash.split('&s=')[1]));
    const other = await openDemo(browser.context, `${server.demoURL}#lamp&s=${encodeURIComponent(JSON.stringify({ ...good, dofs: [1, 2] }))}`);
    assert.equal(await other.evaluate(() => window.articulateDemo.scene), 'lamp');
    const s = await state(other);
    assert.deepEqual(s.dofs, s.restPose, 'the defaults');
    assert.match(await other.textContent('#share-message'), /ignored: s\.dofs: expected an array of 6/);
    await other.close();
    // Right shape, bad value: the solver's own message names the option.
    const third = await openDemo(browser.context, `${server.demoURL}#lamp&s=${encodeURIComponent(JSON.stringify({ ...good, method: 'newton' }))}`);
    assert.match(await third.textContent('#share-message'), /ignored: s\.method: expected one of lm, gn, sd/);
    assert.equal((await state(third)).method, 'lm');
    assert.deepEqual(await third.evaluate(() => window.articulateDemo.errors), []);
    await third.close();
    // The human's pinned list may differ in length from the defaults; unknown names are refused.
    await pickScene(page, 'human');
    await page.uncheck('#human-pin-left_foot');
    await page.check('#human-pin-head');
    await page.check('#human-pin-right_hand');
    const human = await openDemo(browser.context, await page.evaluate(() => window.articulateDemo.shareURL()));
    assert.deepEqual((await state(human)).pinned, ['head', 'right_hand', 'right_foot']);
    const snap = JSON.parse(decodeURIComponent(new URL(await human.evaluate(() => window.articulateDemo.shareURL())).hash.split('&s=')[1]));
    await human.close();
    const bad = await openDemo(browser.context, `${server.demoURL}#human&s=${encodeURIComponent(JSON.stringify({ ...snap, pinned: ['tail'] }))}`);
    assert.match(await bad.textContent('#share-message'), /ignored: s\.pinned\[0\]: expected one of head/);
    assert.deepEqual((await state(bad)).pinned, ['left_foot', 'right_foot']);
    await bad.close();
    await page.click('#reset-all');
    await page.waitForFunction(() => window.articulateDemo.ready);
  });
});

describe('teaching controls', () => {
  test('optimization: with line search off a step above 1 diverges; on, it converges', async () => {
    await pickScene(page, 'optimization');
    await page.fill('#opt-step', '3');
    await settle(page);
    let s = await state(page);
    assert.ok(s.runs.sd.converged, 'line search on: converges even at step 3');
    await page.uncheck('#opt-line-search');
    await settle(page);
    s = await state(page);
    assert.equal(s.lineSearch, false);
    assert.ok(s.runs.sd.cost > 1e6 * (await page.evaluate(() => 1)), `steepest descent diverged: F = ${s.runs.sd.cost}`);
    assert.ok(s.runs.sd.costs[3] > s.runs.sd.costs[2] && s.runs.sd.costs[2] > s.runs.sd.costs[1], 'cost grows every step');
    assert.match(await page.textContent('#panel [data-field="status"]'), /sd: diverged/);
    await screenshot(page, 'optimization-diverging');
    await page.check('#opt-line-search');
    await page.fill('#opt-step', '1');
  });

  test('single-step: one iteration per click, and Play runs them', async () => {
    await pickScene(page, 'optimization');
    await page.click('#opt-next');
    await settle(page);
    assert.equal((await state(page)).shown, 1);
    await page.click('#opt-next');
    await settle(page);
    assert.equal((await state(page)).shown, 2);
    await pickScene(page, 'lamp');
    await page.uncheck('#lamp-auto');
    await page.selectOption('#lamp-method', 'sd');
    await drag(page, (await state(page)).head, [1.3, 1.2]);
    assert.equal((await state(page)).lastResult, null, 'no solve while "solve on every drag" is off');
    const costs = [];
    for (let i = 0; i < 3; ++i) {
      await page.click('#lamp-next');
      await settle(page);
      costs.push((await state(page)).lastResult.cost);
    }
    const s = await state(page);
    assert.equal(s.lastResult.iterations, 3);
    assert.equal(s.costs.length, 4);
    assert.ok(costs[2] < costs[1] && costs[1] < costs[0], `each iteration lowers the cost ${costs}`);
    assert.match(s.hint, /Steepest descent crawls/, 'the crawling hint says why');
    assert.match(await page.textContent('#panel [data-field="hint"]'), /long, narrow valley; Gauss-Newton and LM rescale/);
    await page.click('#lamp-iterate');
    await page.waitForFunction(() => window.articulateDemo.state.lastResult.iterations >= 6);
    await page.click('#lamp-iterate');
    assert.equal((await state(page)).iterating, false);
    await page.click('#reset-all');
    await page.waitForFunction(() => window.articulateDemo.ready);
  });
});

describe('animation', () => {
  test('two-link: arm-motion plays, pauses and scrubs with the formula and Jacobian live', async () => {
    await pickScene(page, 'two-link');
    await page.click('#tl-clip-play');
    await page.waitForTimeout(200);
    const a = await state(page);
    await page.waitForTimeout(300);
    const b = await state(page);
    assert.equal(a.playing, true);
    assert.equal(a.clipName, 'arm-motion');
    assert.ok(b.clipTime !== a.clipTime && dist(a.dofs, b.dofs) > 1e-6, 'time and pose advance');
    const formula = await page.textContent('#tl-formula');
    assert.ok(await page.isVisible('#tl-formula'), 'the formula shows while playing');
    assert.match(formula, /x = l1 cos θ1/);
    await page.click('#tl-clip-play');
    const p = await state(page);
    assert.equal(p.playing, false);
    const [x] = p.tip;
    assert.match(await page.textContent('#tl-formula'), new RegExp(`= ${x.toFixed(3)}`), 'the formula matches the paused pose');
    await page.fill('#tl-clip-time', '0.5');
    await settle(page);
    const q = await state(page);
    assert.ok(Math.abs(q.clipTime - 0.5) < 1e-12 && dist(q.dofs, p.dofs) > 1e-6, 'scrubbing sets the pose');
    // The Jacobian in the hook is the one at the scrubbed pose: check one column by differences.
    const [t1, t2] = q.dofs, h = 1e-6;
    const fx = (u, v) => Math.cos(u) + 0.8 * Math.cos(u + v);
    assert.ok(Math.abs(q.jacobian[0] - (fx(t1 + h, t2) - fx(t1 - h, t2)) / (2 * h)) < 1e-6);
  });

  test('key frames set from the current pose play back as a clip (lamp)', async () => {
    await pickScene(page, 'lamp');
    await page.click('#lamp-key-add');
    const k0 = (await state(page)).dofs;
    await drag(page, (await state(page)).head, [1.0, 1.6]);
    await page.click('#lamp-key-add');
    const k1 = (await state(page)).dofs;
    assert.match(await page.textContent('#lamp-key-count'), /2 keys/);
    await page.click('#lamp-key-keys');
    await page.waitForTimeout(100);
    assert.equal((await state(page)).playing, true);
    await page.click('#lamp-play');
    await page.fill('#lamp-time', '1');
    await settle(page);
    assert.ok(dist((await state(page)).dofs, k1) < 1e-9, 'at t = 1 s the clip is at the second key');
    await page.fill('#lamp-time', '0');
    await settle(page);
    assert.ok(dist((await state(page)).dofs, k0) < 1e-9, 'at t = 0 the first key');
  });
});

describe('7-DOF arm', () => {
  test('dragging the target moves the tool onto it (position and orientation); the ring turns it', async () => {
    await pickScene(page, 'arm7');
    const s0 = await state(page);
    assert.equal(s0.tool, 'flange');
    // A drop point in the view plane through the target (the gizmo moves in that plane).
    const { up, right } = s0.view;
    const goal = s0.target.map((v, i) => v + 0.15 * up[i] - 0.1 * right[i]);
    await mouseDrag(await toClient(s0.target), await toClient(goal));
    const s1 = await state(page);
    assert.ok(dist(s1.target, goal) < 0.03, `target ${s1.target} near the drop point ${goal}`);
    assert.equal(s1.lastResult.reached, true, s1.lastResult.status);
    assert.ok(dist(s1.tip, s1.target) < 1e-4, `tool ${s1.tip} on target ${s1.target}`);
    assert.ok(s1.lastResult.orientationError < 1e-4);
    s1.dofs.forEach((v, i) => assert.ok(v >= s1.lower[i] - 1e-12 && v <= s1.upper[i] + 1e-12, `q${i + 1} within limits`));
    // Turn with the ring: grab it at the right, drag to the bottom (a quarter turn on screen).
    const [cx, cy] = await toClient(s1.target);
    await mouseDrag([cx + 46, cy], [cx, cy + 46], 8);
    const s2 = await state(page);
    const dot = s2.orientation.reduce((a, v, i) => a + v * s1.orientation[i], 0);
    const turned = 2 * Math.acos(Math.min(1, Math.abs(dot)));
    assert.ok(Math.abs(turned - Math.PI / 2) < 0.1, `the ring turned the target by ${turned} rad`);
    assert.ok(s2.lastResult.orientationError < 1e-3 || !s2.lastResult.reached, 'the tool follows the turn when it can');
    await screenshot(page, 'arm7-dragged');
  });

  test('joint sliders: forward kinematics, limits coloured; the motion plays', async () => {
    await pickScene(page, 'arm7');
    await page.fill('#arm7-q3', '-3.06');  // q4's range is -3.0718 .. -0.0698
    await settle(page);
    const s = await state(page);
    assert.ok(Math.abs(s.dofs[3] + 3.06) < 1e-3, `q4 = ${s.dofs[3]} (the slider's 0.001 steps)`);
    assert.ok(s.limitFractions[3] < 0.05);
    assert.ok(await page.evaluate(() => document.getElementById('arm7-q3').parentElement.classList.contains('near-limit')));
    assert.ok(dist(s.target, s.tip) < 1e-12, 'the target follows the tool under FK');
    await page.click('#arm7-play');
    await page.waitForTimeout(300);
    const a = await state(page);
    await page.waitForTimeout(200);
    const b = await state(page);
    assert.ok(a.playing && dist(a.dofs, b.dofs) > 1e-6, 'the arm moves');
    for (const p of [a, b]) p.dofs.forEach((v, i) => assert.ok(v >= p.lower[i] && v <= p.upper[i], `motion keeps q${i + 1} = ${v} within its limits`));
    await page.click('#arm7-play');
  });
});

describe('human weights', () => {
  test('at the top of both weight sliders the pins hold to 1 mm and the dragged hand still follows', async () => {
    await pickScene(page, 'human');
    await page.fill('#human-regularization', '1');
    await page.fill('#human-prior', '1');
    await settle(page);
    const s0 = await state(page);
    assert.ok(s0.regularization > 0.03 && s0.priorWeight > 0.03, `top of the range ${s0.regularization}, ${s0.priorWeight}`);
    const hand = s0.effectors.right_hand;
    const goal = hand.map((v, i) => v + 0.45 * s0.camera.up[i] - 0.2 * s0.camera.right[i]);
    const from = await toClient(hand), to = await toClient(goal);
    await page.mouse.move(from[0], from[1]);
    await page.mouse.down();
    await page.mouse.move(to[0], to[1], { steps: 20 });
    await page.waitForFunction(() => !window.articulateDemo.state.settling);
    const s = await state(page);  // still holding the mouse: the target is live
    const target = s.targets.right_hand;
    await page.mouse.up();
    for (const pin of ['left_foot', 'left_toes', 'right_foot', 'right_toes']) {
      assert.ok(dist(s.effectors[pin], s0.effectors[pin]) < 1e-3, `${pin} slipped ${dist(s.effectors[pin], s0.effectors[pin])} m`);
    }
    const miss = dist(s.effectors.right_hand, target), moved = dist(s.effectors.right_hand, hand);
    assert.ok(moved > 0.35 && miss < 0.1, `the hand followed ${moved} m of ${dist(target, hand)} m (${miss} m short)`);
    assert.ok(miss > 1e-3, 'the soft terms visibly pull at the top of the range');
    await page.click('#reset-all');
    await page.waitForFunction(() => window.articulateDemo.ready);
  });
});

describe('load skeleton JSON', () => {
  test('a skeleton file opens in the 3D arm scene and solves; a bad file names the problem', async () => {
    const skeleton = {
      format: 'articulate-skeleton', version: 1, name: 'my-arm',
      joints: [
        { name: 'shoulder', type: 'planar-revolute', dofs: [{ name: 'a', rest: 0.3 }] },
        { name: 'elbow', parent: 'shoulder', type: 'planar-revolute', offset: { translation: [0.6, 0, 0] }, dofs: [{ name: 'b', rest: 0.6 }] },
      ],
      effectors: [{ name: 'hand', joint: 'elbow', point: [0.5, 0, 0] }],
    };
    await page.click('#share summary');
    await page.setInputFiles('#share-skeleton', { name: 'my-arm.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(skeleton)) });
    await page.waitForFunction(() => window.articulateDemo.scene === 'arm7' && window.articulateDemo.ready && window.articulateDemo.state.skeleton === 'my-arm');
    await settle(page);
    const s0 = await state(page);
    assert.equal(s0.tool, 'hand');
    assert.equal(s0.dofs.length, 2);
    assert.match(await page.textContent('#share-message'), /my-arm: 2 DOFs, 1 effectors/);
    // FK check against the closed form of the two links (0.6 and 0.5) at the rest pose.
    const fk = [0.6 * Math.cos(0.3) + 0.5 * Math.cos(0.9), 0.6 * Math.sin(0.3) + 0.5 * Math.sin(0.9)];
    assert.ok(Math.abs(s0.tip[0] - fk[0]) < 1e-12 && Math.abs(s0.tip[1] - fk[1]) < 1e-12);
    const { up, right } = s0.view;
    const goal = s0.target.map((v, i) => v + 0.2 * up[i] - 0.3 * right[i]);
    await mouseDrag(await toClient(s0.target), await toClient(goal));
    const s1 = await state(page);
    assert.equal(s1.lastResult.reached, true, s1.lastResult.status);
    assert.ok(Math.hypot(s1.tip[0] - s1.target[0], s1.tip[1] - s1.target[1]) < 1e-4);
    await page.setInputFiles('#share-skeleton', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"format": "articulate-skeleton", "version": 1, "joints": [{"name": "a", "type": "hinge"}]}') });
    await page.waitForFunction(() => document.getElementById('share-message').textContent.startsWith('error'));
    assert.match(await page.textContent('#share-message'), /joints\[0\]\.type/);
    assert.equal((await state(page)).skeleton, 'my-arm', 'a bad file changes nothing');
    await page.click('#share summary');
    assert.deepEqual(await page.evaluate(() => window.articulateDemo.errors), []);
  });
});

describe('screenshots', () => {
  test('every scene at desktop, phone portrait and phone landscape, with no errors', async (t) => {
    t.after(() => page.setViewportSize({ width: 1200, height: 800 }));
    for (const [size, viewport] of Object.entries(VIEWPORTS)) {
      await page.setViewportSize(viewport);
      for (const name of SCENES) {
        await pickScene(page, name);
        await screenshot(page, `${name}-${size}`);
        // The canvas and the solver status are both on the first screen (visible while dragging).
        const r = await page.evaluate(() => ({
          status: document.querySelector('#panel [data-field="status"]').getBoundingClientRect().bottom,
          canvas: document.getElementById('view').getBoundingClientRect().toJSON(), width: document.documentElement.scrollWidth,
        }));
        assert.ok(r.status <= viewport.height && r.canvas.bottom <= viewport.height + 0.5, `${name} ${size}: status at ${r.status}, canvas to ${r.canvas.bottom}`);
        assert.ok(r.width <= viewport.width, `${name} ${size}: no horizontal scroll (${r.width})`);
      }
    }
    assert.deepEqual(page.problems, []);
    assert.deepEqual(await page.evaluate(() => window.articulateDemo.errors), []);
  });
});
