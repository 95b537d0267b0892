// The npm package: `npm pack`, install the tarball into an empty folder, import it by name.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { test } from 'node:test';

import { root } from './support.mjs';

test('npm pack -> npm install ./articulate-ik-0.1.0.tgz -> import createArticulate from "articulate-ik"', async () => {
  const dir = await mkdtemp(path.join(os.tmpdir(), 'articulate-pack-'));
  try {
    const npm = (args, cwd) => execFileSync('npm', args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    // prepack rebuilds the wasm (a no-op when build/wasm is current).
    const packed = JSON.parse(npm(['pack', '--json', '--pack-destination', dir], root));
    const files = packed[0].files.map((f) => f.path).sort();
    assert.ok(files.includes('build/wasm/articulate_wasm.wasm'), files.join(', '));
    assert.ok(files.includes('web/types/articulate.d.ts'));
    assert.ok(!files.some((f) => f.startsWith('core/') || f.startsWith('js-tests/')), 'sources stay out');
    const app = path.join(dir, 'app');
    await writeFile(path.join(dir, 'package.json'), '{}');
    execFileSync('mkdir', [app]);
    await writeFile(path.join(app, 'package.json'), JSON.stringify({ name: 'app', private: true, type: 'module' }));
    npm(['install', '--no-audit', '--no-fund', '--offline', path.join(dir, packed[0].filename)], app);
    await writeFile(path.join(app, 'main.mjs'), `
      import createArticulate from 'articulate-ik';
      const ik = await createArticulate();
      const arm = ik.Skeleton.preset('two-link', { l1: 1, l2: 0.8 });
      const res = arm.solve({ targets: [{ effector: 'tip', position: [1.2, 0.4] }] });
      console.log(JSON.stringify({ status: res.status, reached: res.reached }));
    `);
    const out = execFileSync(process.execPath, ['main.mjs'], { cwd: app, encoding: 'utf8' });
    assert.deepEqual(JSON.parse(out), { status: 'converged-on-residual', reached: true });
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
});
