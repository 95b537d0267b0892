// demo.test.mjs — end-to-end tests of the interactive demo (web/demo/) in headless Chromium:
// real mouse events on the canvas, checked through the window.articulateDemo hook and by reading
// canvas pixels. Screenshots of each scene go to build/screenshots/.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { request } from 'node:http';
import { canvasBox, drag, launchBrowser, openDemo, pickScene, pixelAt, screenshot, settle, startServer, state, touchDrag } from './support.mjs';

const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
const TIP_ORANGE = [255, 122, 0];
const near = (rgba, rgb, tol = 40) => rgb.every((v, i) => Math.abs(rgba[i] - v) <= tol) && rgba[3] > 200;

// GET with the path sent exactly as given (fetch would normalize "..").
function rawGet(base, path) {
  const { hostname, port } = new URL(base);
  return new Promise((resolve, reject) => {
    const req = request({ hostname, port, path, method: 'GET' }, (res) => {
      let body = '';
      res.on('data', (c) => (body += c));
      res.on('end', () => resolve({ status: res.statusCode, body }));
    });
    req.on('error', reject);
    req.end();
  });
}

let server, browser, page;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  page = await openDemo(browser.context, `${server.url}web/demo/`);
});
after(async () => {
  await browser?.close();
  await server?.stop();
});

describe('server', () => {
  test('serves .wasm as application/wasm and refuses paths outside the root', async () => {
    const wasm = await fetch(`${server.url}build/wasm/articulate_wasm.wasm`);
    assert.equal(wasm.status, 200);
    assert.equal(wasm.headers.get('content-type'), 'application/wasm');
    const bytes = new Uint8Array(await wasm.arrayBuffer());
    assert.deepEqual([...bytes.slice(0, 4)], [0, 0x61, 0x73, 0x6d]);
    const mjs = await fetch(`${server.url}web/demo/main.mjs`);
    assert.match(mjs.headers.get('content-type'), /^text\/javascript/);
    assert.equal((await fetch(`${server.url}web/demo/no-such-file.js`)).status, 404);
    for (const path of ['/../../etc/passwd', '/..%2f..%2f..%2fetc%2fpasswd', '/web/../../../etc/passwd']) {
      const { status, body } = await rawGet(server.url, path);
      assert.ok(status === 403 || status === 404, `${path}: ${status}`);
      assert.doesNotMatch(body, /root:/);
    }
  });
});

describe('demo page', () => {
  test('loads with no console errors and shows the two-link scene', async () => {
    assert.equal(await page.evaluate(() => window.articulateDemo.scene), 'two-link');
    const s = await state(page);
    assert.equal(s.mode, 'ik');
    assert.ok(s.lastResult, 'the first frame solved');
    assert.deepEqual(page.problems, []);
    assert.deepEqual(await page.evaluate(() => window.articulateDemo.errors), []);
    // The hook is read-only.
    const writable = await page.evaluate(() => {
      try {
        window.articulateDemo.scene = 'lamp';
      } catch {
        // strict-mode modules throw; sloppy scripts ignore the write
      }
      window.articulateDemo = null;
      return window.articulateDemo?.scene;
    });
    assert.equal(writable, 'two-link');
  });

  test('two-link (analytic): dragging the target puts the tip on it, with the other elbow as a ghost', async () => {
    const before = await state(page);
    const goal = [0.4, 1.2];
    await drag(page, before.target, goal);
    const s = await state(page);
    assert.ok(dist(s.target, goal) < 0.02, `target ${s.target} follows the mouse to ${goal}`);
    assert.ok(dist(s.tip, s.target) < 1e-9, `tip ${s.tip} on target ${s.target}`);
    assert.equal(s.reachable, true);
    assert.equal(s.lastResult.status, 'two-solutions');
    assert.ok(s.ghost, 'other elbow solution shown');
    assert.ok(Math.sign(s.ghost[1]) === -Math.sign(s.dofs[1]));
    // The orange tip dot is drawn where the hook says the tip is.
    assert.ok(near(await pixelAt(page, s.tip), TIP_ORANGE), `tip pixel ${await pixelAt(page, s.tip)}`);
    // Cross-check the closed form with the formula x = l1 cos t1 + l2 cos(t1 + t2).
    const [t1, t2] = s.dofs;
    assert.ok(Math.abs(Math.cos(t1) + 0.8 * Math.cos(t1 + t2) - goal[0]) < 0.02);
    await screenshot(page, 'two-link-analytic');
  });

  test('two-link: an unreachable target is marked and the arm reaches toward it', async () => {
    const before = await state(page);
    const goal = [2.0, 0.9];
    await drag(page, before.target, goal);
    const s = await state(page);
    assert.equal(s.unreachable, true);
    assert.equal(s.lastResult.status, 'unreachable');
    // Closest pose: stretched (|tip| = l1 + l2) along the direction of the target.
    assert.ok(Math.abs(Math.hypot(...s.tip) - 1.8) < 1e-9);
    assert.ok(Math.abs(Math.atan2(s.tip[1], s.tip[0]) - Math.atan2(s.target[1], s.target[0])) < 1e-9);
    // The target is drawn red.
    const ring = await page.evaluate(([x, y]) => {
      const [px, py] = window.articulateDemo.toCanvasPixel(x, y);
      const d = document.getElementById('view').getContext('2d').getImageData(px - 14, py - 14, 29, 29).data;
      let red = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] > 180 && d[i + 1] < 80 && d[i + 2] < 90) red++;
      return red;
    }, s.target);
    assert.ok(ring > 30, `red pixels around the unreachable target: ${ring}`);
    assert.match(await page.textContent('#panel [data-field="note"]'), /unreachable/);
    await screenshot(page, 'two-link-unreachable');
  });

  test('two-link (numerical LM): reaches a reachable target, reports iterations and cost history', async () => {
    await page.selectOption('#tl-solver', 'numerical');
    await settle(page);
    const before = await state(page);
    const goal = [-0.6, 0.9];
    await drag(page, before.target, goal);
    const s = await state(page);
    assert.equal(s.lastResult.solver, 'numerical');
    assert.equal(s.reachable, true);
    assert.ok(s.lastResult.converged ?? s.lastResult.status.startsWith('converged'));
    assert.ok(dist(s.tip, s.target) < 1e-4, `tip ${s.tip} target ${s.target}`);
    assert.ok(s.costs.length >= 2, 'cost history plotted');
    assert.ok(near(await pixelAt(page, s.tip), TIP_ORANGE));
    const unreachable = [-1.9, -1.2];
    await drag(page, goal, unreachable);
    const u = await state(page);
    assert.equal(u.unreachable, true);
    assert.ok(Math.abs(Math.hypot(...u.tip) - 1.8) < 1e-3, `closest pose is stretched: |tip| = ${Math.hypot(...u.tip)}`);
  });

  test('two-link: FK sliders and Jacobian arrows', async () => {
    await page.check('#tl-mode-fk');
    await page.fill('#tl-theta1', '0.5');
    await page.fill('#tl-theta2', '0.7');
    await settle(page);
    const s = await state(page);
    assert.equal(s.mode, 'fk');
    assert.ok(Math.abs(s.dofs[0] - 0.5) < 1e-9 && Math.abs(s.dofs[1] - 0.7) < 1e-9, `sliders set ${s.dofs}`);
    const x = Math.cos(0.5) + 0.8 * Math.cos(1.2), y = Math.sin(0.5) + 0.8 * Math.sin(1.2);
    assert.ok(dist(s.tip, [x, y]) < 1e-12);
    assert.match(await page.textContent('#tl-formula'), new RegExp(`= ${x.toFixed(3)}`));
    await page.check('#tl-jacobian');
    await settle(page);
    const j = (await state(page)).jacobian;  // row-major 2 x 2 (position rows)
    assert.ok(Math.abs(j[0] - -y) < 1e-12 && Math.abs(j[2] - x) < 1e-12, `dtip/dtheta1 = (-y, x): ${j}`);
    await screenshot(page, 'two-link-fk-jacobian');
    assert.deepEqual(page.problems, []);
  });
});

describe('optimization scene', () => {
  test('draws the iterates of each method on the contour plot; a click sets the start point', async () => {
    await pickScene(page, 'optimization');
    const minimum = [37 / 23, 2 / 23];
    const before = await state(page);
    const start = [-1.5, -2.0];
    await drag(page, before.start, start, 3);
    const s = await state(page);
    assert.ok(dist(s.start, start) < 0.02, `start ${s.start}`);
    for (const m of ['sd', 'gn', 'lm']) {
      const run = s.runs[m];
      assert.ok(run, `${m} ran`);
      assert.ok(run.iterateCount > 1, `${m}: ${run.iterateCount} iterates`);
      assert.ok(dist(run.iterates[0], s.start) < 1e-12, `${m}: the path starts at the start point`);
      assert.ok(dist(run.x, minimum) < 1e-6, `${m}: ${run.x} (${run.status})`);
    }
    assert.ok(s.runs.gn.iterations <= 2, 'Gauss-Newton solves a linear problem in one step');
    // The first GN iterate is drawn in its colour near the minimum... the start ring is green.
    const px = await pixelAt(page, s.runs.sd.iterates[1]);
    assert.ok(Math.abs(px[0] - 0xd7) < 40 && Math.abs(px[1] - 0x7a) < 40 && px[2] < 60, `sd iterate pixel ${px}`);
    await page.uncheck('#opt-sd');
    await settle(page);
    assert.equal((await state(page)).runs.sd, undefined);
    await page.check('#opt-sd');
    await settle(page);
    await screenshot(page, 'optimization');
    assert.deepEqual(page.problems, []);
  });
});

describe('keyboard', () => {
  test('the scene picker and the controls work from the keyboard', async () => {
    await pickScene(page, 'two-link');
    // Tab from the scene picker visits every control of the scene.
    await page.focus('#scene-picker');
    const visited = [];
    for (let i = 0; i < 10; ++i) {
      await page.keyboard.press('Tab');
      visited.push(await page.evaluate(() => document.activeElement.id));
    }
    for (const id of ['tl-mode-ik', 'tl-solver', 'tl-elbow', 'tl-jacobian']) assert.ok(visited.includes(id), `${id} in tab order ${visited}`);
    await page.focus('#tl-solver');
    await page.keyboard.press('ArrowDown');
    await settle(page);
    assert.equal((await state(page)).solver, 'numerical');
    await page.focus('#tl-mode-ik');
    await page.keyboard.press('ArrowDown');  // radio group: moves to 'forward'
    await settle(page);
    assert.equal((await state(page)).mode, 'fk');
    await page.focus('#tl-theta1');
    const before = (await state(page)).dofs[0];
    await page.keyboard.press('ArrowRight');
    await settle(page);
    const after = (await state(page)).dofs[0];
    assert.equal(after, Number(await page.inputValue('#tl-theta1')));
    assert.ok(after > before && after - before < 0.0151, `slider steps by one 0.01 rad notch: ${before} -> ${after}`);
  });
});

describe('layout', () => {
  test('phone width: canvas fits the screen and controls stack below it', async (context) => {
    await page.setViewportSize({ width: 390, height: 844 });
    context.after(() => page.setViewportSize({ width: 1200, height: 800 }));
    await pickScene(page, 'two-link');
    await settle(page);
    const box = await page.evaluate(() => {
      const c = document.getElementById('view').getBoundingClientRect();
      const a = document.querySelector('aside').getBoundingClientRect();
      return { cw: c.width, ch: c.height, cbottom: c.bottom, atop: a.top, scroll: document.documentElement.scrollWidth, bw: c.width * devicePixelRatio, backing: document.getElementById('view').width };
    });
    assert.ok(box.cw <= 390 && box.cw > 300, `canvas width ${box.cw}`);
    assert.ok(box.atop >= box.cbottom - 1, 'controls below the canvas');
    assert.ok(box.scroll <= 390, `no horizontal scroll (${box.scroll})`);
    assert.equal(box.backing, Math.round(box.bw), 'backing store matches CSS size x devicePixelRatio');
    // A touch drag (no mouse events) moves the target and the arm follows.
    const s = await state(page);
    await touchDrag(page, s.target, [0.2, -1.1]);
    const t = await state(page);
    assert.ok(dist(t.target, [0.2, -1.1]) < 0.03, `touch moved the target to ${t.target}`);
    assert.ok(dist(t.tip, t.target) < 1e-9);
    assert.ok(near(await pixelAt(page, t.tip), TIP_ORANGE));
    await screenshot(page, 'two-link-phone');
  });
});

describe('lamp scene', () => {
  test('follows a head drag with LM and GN (within tolerance) and SD (closer than the start)', async () => {
    await pickScene(page, 'lamp');
    // The whole lamp (foot on the floor to the head) is inside the canvas, and the canvas
    // inside the viewport.
    const box = await canvasBox(page);
    assert.ok(box.bottom <= box.height && box.right <= box.width, `canvas ${JSON.stringify(box)}`);
    const rest = await state(page);
    for (const p of [rest.foot, rest.head]) {
      const [cx, cy] = await page.evaluate(([x, y]) => window.articulateDemo.toClient(x, y), p);
      assert.ok(cx > box.left && cx < box.right && cy > box.top && cy < box.bottom, `point ${p} at ${cx}, ${cy} inside the canvas`);
    }
    const goal = [0.75, 1.25];
    for (const method of ['lm', 'gn', 'sd']) {
      await page.click('#lamp-reset');
      await page.selectOption('#lamp-method', method);
      await settle(page);
      const start = await state(page);
      const startDistance = dist(start.head, goal);
      await drag(page, start.head, goal);
      const s = await state(page);
      assert.equal(s.lastResult.method, method);
      assert.ok(dist(s.target, goal) < 0.02, `${method}: target ${s.target}`);
      const d = dist(s.head, s.target);
      if (method === 'sd') assert.ok(d < 0.5 * startDistance, `sd: head ${d} from target, started ${startDistance}`);
      else assert.ok(d < 1e-3, `${method}: head ${s.head} vs target ${s.target} (${s.lastResult.status})`);
      assert.ok(dist(s.foot, s.footTarget) < (method === 'sd' ? 0.05 : 1e-3), `${method}: foot stays pinned`);
      assert.ok(s.costs.length >= 2);
      if (method === 'lm') await screenshot(page, 'lamp-lm');
      // Frame times are printed, not asserted (a loaded machine would make a timed test flaky);
      // the work per frame is bounded instead.
      const times = (await page.evaluate(() => window.articulateDemo.frameTimes)).slice(-10).sort((x, y) => x - y);
      console.log(`lamp ${method}: median frame (solve + draw) ${times[5].toFixed(2)} ms`);
      assert.ok(s.lastResult.iterations <= (method === 'sd' ? 100 : 30), `${method}: ${s.lastResult.iterations} iterations`);
    }
    assert.deepEqual(page.problems, []);
  });

  test('settings reach the solver: iteration limit, stopping rule, Jacobian, minimal change', async () => {
    await page.click('#lamp-reset');
    await page.selectOption('#lamp-method', 'sd');
    await page.fill('#lamp-iterations', '3');
    await page.press('#lamp-iterations', 'Enter');
    await page.selectOption('#lamp-stop', 'iterations');
    await page.selectOption('#lamp-jacobian', 'central');
    await settle(page);
    const start = await state(page);
    await drag(page, start.head, [0.6, 1.3], 1);
    const s = await state(page);
    assert.equal(s.maxIterations, 3);
    assert.equal(s.lastResult.iterations, 3);
    assert.equal(s.lastResult.status, 'iteration-limit');
    assert.equal(s.jacobian, 'central');
    // A strong pull toward the rest pose keeps the pose closer to it than without.
    const restDistance = (d, r) => Math.hypot(...d.map((v, i) => v - r[i]));
    await page.selectOption('#lamp-method', 'lm');
    await page.fill('#lamp-iterations', '100');
    await page.press('#lamp-iterations', 'Enter');
    await page.selectOption('#lamp-stop', 'either');
    await page.selectOption('#lamp-jacobian', 'analytic');
    await page.click('#lamp-reset');
    await drag(page, (await state(page)).head, [1.2, 0.9]);
    const free = await state(page);
    await page.click('#lamp-reset');
    await page.fill('#lamp-regularization', '1');
    await drag(page, (await state(page)).head, [1.2, 0.9]);
    const pulled = await state(page);
    assert.equal(pulled.regularization, 1);
    assert.ok(restDistance(pulled.dofs, pulled.restPose) < restDistance(free.dofs, free.restPose));
    await page.fill('#lamp-regularization', '0');
  });

  test('plays the lamp-hop clip: time and pose advance', async () => {
    await page.click('#lamp-play');
    await page.waitForTimeout(150);
    const a = await state(page);
    await page.waitForTimeout(300);
    const b = await state(page);
    assert.equal(a.playing, true);
    assert.ok(b.clipTime !== a.clipTime, `clip time ${a.clipTime} -> ${b.clipTime}`);
    assert.ok(b.dofs.some((v, i) => Math.abs(v - a.dofs[i]) > 1e-6), 'pose changes');
    await screenshot(page, 'lamp-hop');
    await page.click('#lamp-play');
    assert.equal((await state(page)).playing, false);
    assert.deepEqual(page.problems, []);
  });
});
