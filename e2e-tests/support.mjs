// support.mjs — shared fixtures of the browser tests: starts scripts/serve.mjs on a free port and
// launches /usr/bin/chromium (headless) through playwright-core.
import { spawn } from 'node:child_process';
import { mkdtemp, mkdir, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const root = fileURLToPath(new URL('..', import.meta.url));
export const screenshotDir = join(root, 'build', 'screenshots');
const executablePath = process.env.ARTICULATE_CHROMIUM ?? '/usr/bin/chromium';
const args = ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-sync'];

/** Starts the static server on a free port; resolves {url (the origin, ending in /), demoURL, stop()} once it prints its URL. */
export function startServer() {
  const child = spawn(process.execPath, [join(root, 'scripts', 'serve.mjs')], {
    env: { ...process.env, PORT: '0' },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  return new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error(`serve.mjs did not start: ${out}`)), 10000);
    child.stdout.on('data', (chunk) => {
      out += chunk;
      const m = /serve: (http:\/\/127\.0\.0\.1:\d+\/)web\/demo\/\n/.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve({ url: m[1], demoURL: `${m[1]}web/demo/`, output: () => out, stop: () => new Promise((done) => { child.once('exit', done); child.kill('SIGTERM'); }) });
      }
    });
    child.stderr.on('data', (chunk) => (out += chunk));
    child.once('exit', (code) => reject(new Error(`serve.mjs exited with ${code}: ${out}`)));
  });
}

/** Launches Chromium with a fresh profile folder; returns {context, close()}. */
export async function launchBrowser() {
  const profile = await mkdtemp(join(tmpdir(), 'articulate-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath, args, headless: true, viewport: { width: 1200, height: 800 }, deviceScaleFactor: 1, hasTouch: true,
  });
  return {
    context,
    async close() {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/** Opens `url` in a new page, collecting console errors and page errors into `page.problems`. */
export async function openDemo(context, url) {
  const page = await context.newPage();
  page.problems = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') page.problems.push(`console: ${msg.text()}`);
  });
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => page.problems.push(`requestfailed: ${r.url()}`));
  await page.goto(url);
  try {
    await page.waitForFunction(() => window.articulateDemo?.ready === true, null, { timeout: 15000 });
  } catch (e) {
    throw new Error(`demo did not become ready: ${e.message}; page problems: ${page.problems.join(' | ') || 'none'}`);
  }
  return page;
}

/** Waits for two animation frames, so that pending input has been solved and drawn. */
export function settle(page) {
  return page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** Switches the scene with the picker (a real <select> change) and waits until it is ready. */
export async function pickScene(page, name) {
  await page.selectOption('#scene-picker', name);
  await page.waitForFunction((n) => window.articulateDemo.scene === n && window.articulateDemo.ready, name);
  await settle(page);
}

/** Drags with real mouse events from world point `from` to world point `to`. */
export async function drag(page, from, to, steps = 12) {
  const a = await page.evaluate(([x, y]) => window.articulateDemo.toClient(x, y), from);
  const b = await page.evaluate(([x, y]) => window.articulateDemo.toClient(x, y), to);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  await page.mouse.move(b[0], b[1], { steps });
  await page.mouse.up();
  await settle(page);
}

/** Drags with a real touch sequence (CDP touchStart / touchMove / touchEnd) between world points. */
export async function touchDrag(page, from, to, steps = 8) {
  const a = await page.evaluate(([x, y]) => window.articulateDemo.toClient(x, y), from);
  const b = await page.evaluate(([x, y]) => window.articulateDemo.toClient(x, y), to);
  const cdp = await page.context().newCDPSession(page);
  const point = (t) => [{ x: a[0] + (b[0] - a[0]) * t, y: a[1] + (b[1] - a[1]) * t, id: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: point(0) });
  for (let i = 1; i <= steps; ++i) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: point(i / steps) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
  await settle(page);
}

/** RGBA of the canvas backing-store pixel under world point [x, y]. */
export function pixelAt(page, [x, y]) {
  return page.evaluate(([wx, wy]) => {
    const [px, py] = window.articulateDemo.toCanvasPixel(wx, wy);
    return Array.from(document.getElementById('view').getContext('2d').getImageData(px, py, 1, 1).data);
  }, [x, y]);
}

export async function screenshot(page, name) {
  await mkdir(screenshotDir, { recursive: true });
  await page.screenshot({ path: join(screenshotDir, `${name}.png`) });
}

/** The canvas rectangle in viewport coordinates and the viewport size. */
export function canvasBox(page) {
  return page.evaluate(() => {
    const r = document.getElementById('view').getBoundingClientRect();
    return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: innerWidth, height: innerHeight };
  });
}

export const state = (page) => page.evaluate(() => window.articulateDemo.state);
