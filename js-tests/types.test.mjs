// The TypeScript declarations compile against a usage file (tsc --noEmit, strict).
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { test } from 'node:test';

import { root } from './support.mjs';

test('tsc --noEmit accepts js-tests/types/usage.ts against web/types/articulate.d.ts', () => {
  const tsc = path.join(root, 'node_modules/typescript/bin/tsc');
  const run = spawnSync(process.execPath, [tsc, '--noEmit', '-p', path.join(root, 'js-tests/types/tsconfig.json')],
    { encoding: 'utf8' });
  assert.equal(run.status, 0, `${run.stdout}${run.stderr}`);
});
