#!/usr/bin/env node
// build.mjs — bundles the tiny page app.mjs + index.html twice, as a user of the npm package
// would: with esbuild into build/examples/esbuild/ and with Vite into build/examples/vite/, each
// with a copy of articulate_wasm.wasm next to the page. 'articulate-ik' resolves to this
// repository's web/src/articulate.mjs (an alias; from node_modules no alias is needed).
// Run by scripts/test-browser.sh; e2e-tests/examples.test.mjs opens both pages.
import { copyFile, mkdir, readFile, rm, writeFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..', '..');
const entry = join(root, 'web', 'src', 'articulate.mjs');
const wasm = join(root, 'build', 'wasm', 'articulate_wasm.wasm');
const out = join(root, 'build', 'examples');

async function withEsbuild() {
  const { build } = await import('esbuild');
  const dir = join(out, 'esbuild');
  await rm(dir, { recursive: true, force: true });
  await mkdir(dir, { recursive: true });
  await build({
    entryPoints: [join(here, 'app.mjs')], bundle: true, format: 'esm', platform: 'browser', target: 'es2022',
    outfile: join(dir, 'app.js'), alias: { 'articulate-ik': entry }, logLevel: 'warning',
  });
  const html = (await readFile(join(here, 'index.html'), 'utf8')).replace('./app.mjs', './app.js').replace('a bundler', 'esbuild');
  await writeFile(join(dir, 'index.html'), html);
  await copyFile(wasm, join(dir, 'articulate_wasm.wasm'));
  return dir;
}

async function withVite() {
  const { build } = await import('vite');
  const dir = join(out, 'vite');
  await build({
    root: here, base: './', logLevel: 'warn', configFile: false,
    resolve: { alias: { 'articulate-ik': entry } },
    build: { outDir: dir, emptyOutDir: true, target: 'es2022' },
  });
  const file = join(dir, 'index.html');
  await writeFile(file, (await readFile(file, 'utf8')).replace('a bundler', 'Vite'));
  await copyFile(wasm, join(dir, 'articulate_wasm.wasm'));
  return dir;
}

for (const [name, run] of [['esbuild', withEsbuild], ['vite', withVite]]) {
  const t0 = performance.now();
  const dir = await run();
  console.log(`build-examples: ${name} -> ${dir} (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
}
