// examples.test.mjs — the embedding paths as a new user meets them, in headless Chromium: the
// server's root URL and its one printed URL, the import-map page, the esbuild and Vite bundles
// (built by web/examples/bundle/build.mjs in scripts/test-browser.sh), the module Web Worker,
// and embed.html (viewport, devicePixelRatio, pointer capture, no failed requests).
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launchBrowser, startServer } from './support.mjs';

let server, browser;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
  await server?.stop();
});

/** Opens `path`, waits for body[data-result] and returns {result, problems}. */
async function run(path, context = browser.context) {
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`requestfailed: ${r.url()}`));
  page.on('response', (r) => r.status() >= 400 && problems.push(`${r.status()}: ${r.url()}`));
  await page.goto(`${server.url}${path}`);
  await page.waitForFunction(() => document.body?.dataset.result || document.body?.dataset.ready, null, { timeout: 15000 })
    .catch((e) => assert.fail(`${path} did not finish: ${e.message}; ${problems.join(' | ')}`));
  const result = await page.evaluate(() => (document.body.dataset.result ? JSON.parse(document.body.dataset.result) : null));
  return { page, result, problems };
}

describe('serving', () => {
  test('the server prints one URL, the demo, and the root redirects to it', async () => {
    const lines = server.output().trim().split('\n').filter((l) => l.startsWith('serve:'));
    assert.equal(lines.length, 1, `one line: ${lines}`);
    assert.equal(lines[0], `serve: ${server.demoURL}`);
    const root = await fetch(server.url, { redirect: 'manual' });
    assert.equal(root.status, 302);
    assert.equal(root.headers.get('location'), '/web/demo/');
    const examples = await (await fetch(`${server.url}web/examples/`)).text();
    for (const page of ['embed.html', 'import-map.html', 'worker.html', 'esbuild', 'vite']) assert.match(examples, new RegExp(page));
  });
});

describe('embedding', () => {
  test('import map: a bare `import ... from "articulate-ik"` works in a plain page', async () => {
    const { page, result, problems } = await run('web/examples/import-map.html');
    assert.deepEqual(problems, []);
    assert.equal(result.reached, true);
    // Independent check: the reported tip is the target (1e-5 m tolerance of the solver).
    assert.ok(Math.hypot(result.tip[0] - 0.4, result.tip[1] - 0.2, result.tip[2] - 0.5) < 2e-5, `tip ${result.tip}`);
    await page.close();
  });

  for (const bundler of ['esbuild', 'vite']) {
    test(`${bundler} bundle: the bundled page loads the module and solves`, async () => {
      const { page, result, problems } = await run(`build/examples/${bundler}/`);
      assert.deepEqual(problems, []);
      assert.equal(result.reached, true);
      assert.ok(Math.hypot(result.tip[0] - 0.9, result.tip[1] - 0.9) < 2e-5, `tip ${result.tip}`);
      // The page is the bundle, not the source: no request for web/src/.
      const sources = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name).filter((n) => n.includes('/web/src/')));
      assert.deepEqual(sources, []);
      await page.close();
    });
  }

  test('module Web Worker: solves off the main thread, posts the pose back, errors carry messages', async () => {
    const { page, result, problems } = await run('web/examples/worker.html');
    assert.deepEqual(problems, []);
    assert.equal(result.reached, true);
    assert.equal(result.dofs.length, 7);
    assert.ok(Math.hypot(result.effectors[0] - 0.4, result.effectors[1] + 0.2, result.effectors[2] - 0.6) < 2e-5);
    assert.match(result.error, /targets\[0\]\.position/, `error message: ${result.error}`);
    await page.close();
  });
});

describe('embed.html', () => {
  test('phone viewport, sharp at devicePixelRatio 3, drag kept past the canvas edge, no 404', async () => {
    const profile = await mkdtemp(join(tmpdir(), 'articulate-embed-'));
    const context = await chromium.launchPersistentContext(profile, {
      executablePath: process.env.ARTICULATE_CHROMIUM ?? '/usr/bin/chromium', headless: true, isMobile: true, hasTouch: true,
      viewport: { width: 390, height: 844 }, deviceScaleFactor: 3,
      args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-sync'],
    });
    try {
      const { page, problems } = await run('web/examples/embed.html', context);
      const box = await page.evaluate(() => {
        const c = document.getElementById('view'), r = c.getBoundingClientRect();
        return { width: r.width, backing: c.width, inner: innerWidth, lines: document.documentElement.outerHTML.split('\n').length };
      });
      assert.equal(box.inner, 390, 'the viewport meta gives a device-width layout (not 980 px)');
      assert.ok(box.width <= 390 && box.width > 300, `canvas ${box.width} px wide`);
      assert.equal(box.backing, Math.round(box.width * 3), 'backing store = CSS size x devicePixelRatio');
      // Drag from the canvas to far outside it: pointer capture keeps the drag, the target ends unreachable.
      const r = await page.evaluate(() => document.getElementById('view').getBoundingClientRect().toJSON());
      await page.mouse.move(r.left + r.width * 0.7, r.top + r.height * 0.4);
      await page.mouse.down();
      await page.mouse.move(r.left + r.width * 0.5, r.bottom + 200, { steps: 6 });
      await page.mouse.up();
      assert.match(await page.textContent('#status'), /converged-on-gradient|stalled|converged-on-step|converged-on-cost/, 'target below the canvas is out of reach');
      assert.deepEqual(problems, []);
      await page.close();
    } finally {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    }
  });
});
