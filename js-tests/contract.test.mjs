// The C++/JS contract: what the bindings publish (bindings/contract.cpp) is what the wrapper, the
// .d.ts and the behaviour agree on. Every test here fails if one side drifts from the other.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { assertClose, assertFieldError, root } from './support.mjs';

const ik = await createArticulate();
const dts = readFileSync(path.join(root, 'web/types/articulate.d.ts'), 'utf8');
const { contract } = ik;

// The body of `interface name { ... }` in the .d.ts.
function interfaceBody(name) {
  const start = dts.indexOf(`export interface ${name} {`);
  assert.ok(start >= 0, `interface ${name} in the .d.ts`);
  return dts.slice(start, dts.indexOf('\n}\n', start));
}

// The `@default` tag of property `key` in interface `name`, parsed like a JS literal.
function documentedDefault(name, key) {
  const body = interfaceBody(name);
  const at = body.search(new RegExp(`\\n  ${key}\\?:`));
  assert.ok(at >= 0, `${name}.${key} is declared`);
  const comment = body.slice(body.lastIndexOf('/**', at), at);
  const match = comment.match(/@default (\S+)/);
  assert.ok(match, `${name}.${key} has an @default tag`);
  const text = match[1].replace(/\*\/$/, '');
  if (text.startsWith("'")) return text.slice(1, -1);
  if (text === 'true' || text === 'false') return text === 'true';
  return Number(text);
}

test('every default in the .d.ts equals the C++ default the bindings publish', () => {
  const check = (iface, defaults) => {
    for (const [key, value] of Object.entries(defaults)) {
      if (typeof value === 'object') continue;
      assert.equal(documentedDefault(iface, key), value, `${iface}.${key}`);
    }
  };
  check('SolveOptions', ik.defaults.solve);
  check('Naturalness', ik.defaults.solve.naturalness);
  check('LeastSquaresOptions', ik.defaults.leastSquares);
  check('Target', contract.targetDefaults);
  // The option tables are not empty, so the loops above checked something.
  assert.ok(Object.keys(ik.defaults.solve).length >= 15);
  assert.ok(Object.keys(ik.defaults.leastSquares).length >= 12);
});

test('an omitted target weight means the C++ IkTarget default, which puts position first', () => {
  const { weight, orientationWeight, lookAtWeight } = contract.targetDefaults;
  assert.deepEqual([weight, orientationWeight, lookAtWeight], [1, 0.1, 1]);
  const arm7 = ik.Skeleton.preset('arm7');
  const fk = arm7.forward(new Float64Array([0.3, -0.4, 0.2, -2.0, 0.1, 1.8, 0.5]));
  const target = { effector: 'flange', position: Array.from(fk.effectors.subarray(0, 3)),
    orientation: Array.from(fk.effectorOrientations.subarray(0, 4)) };
  const omitted = arm7.solve({ targets: [target], restarts: 0, history: true });
  const given = arm7.solve({ targets: [{ ...target, weight, orientationWeight, lookAtWeight }], restarts: 0, history: true });
  const one = arm7.solve({ targets: [{ ...target, orientationWeight: 1 }], restarts: 0, history: true });
  assert.deepEqual(Array.from(omitted.dofs), Array.from(given.dofs));
  assert.equal(omitted.cost, given.cost);
  assert.equal(omitted.iterations, given.iterations);
  // The weight reaches the solver: weight 1 takes another path to the same pose target.
  assert.ok(omitted.reached && one.reached);
  assert.notDeepEqual(omitted.history.map((h) => h.cost), one.history.map((h) => h.cost));
});

test('the Reason union of the .d.ts lists exactly the C++ termination reasons, in order', () => {
  const union = dts.slice(dts.indexOf('export type Reason ='), dts.indexOf(';', dts.indexOf('export type Reason =')));
  const names = [...union.matchAll(/'([a-z-]+)'/g)].map((m) => m[1]);
  assert.deepEqual(names, [...ik.reasonNames]);
  assert.equal(new Set(ik.reasonNames).size, ik.reasonNames.length, 'distinct');
  assert.deepEqual(ik.reasonNames.filter((_, i) => contract.converged[i]),
    ['converged-on-residual', 'converged-on-gradient', 'converged-on-step', 'converged-on-cost']);
});

test('the StopName and method unions of the .d.ts match the C++ enum tables', () => {
  const union = (name) => {
    const at = dts.indexOf(`export type ${name} =`);
    return [...dts.slice(at, dts.indexOf(';', at)).matchAll(/'([a-z-]+)'/g)].map((m) => m[1]).sort();
  };
  assert.deepEqual(union('StopName'), [...contract.enums.stopRule].sort());
  assert.deepEqual(union('MethodName'), [...contract.enums.method, 'gn', 'lm', 'sd'].sort());
});

test('record layouts are dense, start at 0 (or after the summary) and have distinct offsets', () => {
  for (const [name, record] of Object.entries(contract.records)) {
    const offsets = Object.entries(record).filter(([k]) => k !== 'size').map(([, v]) => v)
      .sort((a, b) => a - b);
    const first = name === 'solveResult' || name === 'lsResult' ? contract.records.summary.size : 0;
    assert.deepEqual(offsets, offsets.map((_, i) => first + i), `${name} offsets`);
    assert.equal(record.size, first + offsets.length, `${name}.size`);
  }
});

test('omitted options behave exactly like the published defaults given explicitly', () => {
  const arm7 = ik.Skeleton.preset('arm7');
  const targets = [{ effector: 'flange', position: [0.4, 0.2, 0.5] }];
  const omitted = arm7.solve({ targets, restarts: 2 });
  const { naturalness, ...rest } = ik.defaults.solve;
  const explicit = arm7.solve({ targets, ...rest, naturalness: { ...naturalness }, restarts: 2 });
  assert.deepEqual([...explicit.dofs], [...omitted.dofs]);
  assert.equal(explicit.iterations, omitted.iterations);
  const fn = (x) => [10 * (x[1] - x[0] * x[0]), 1 - x[0]];
  const a = ik.leastSquares(fn, [-1.2, 1]);
  const b = ik.leastSquares(fn, [-1.2, 1], { ...ik.defaults.leastSquares });
  assert.deepEqual([...b.x], [...a.x]);
  assert.equal(b.iterations, a.iterations);
  arm7.dispose();
});

test('renamed options: new names work, former names are still accepted, both at once is an error', () => {
  const arm = ik.Skeleton.preset('two-link');
  const targets = [{ effector: 'tip', position: [1.2, 0.4] }];
  const now = arm.solve({ targets, stopRule: 'iterations', maxIterations: 3 });
  const before = arm.solve({ targets, stop: 'iterations', maxIterations: 3 });
  assert.equal(now.iterations, 3);
  assert.deepEqual([...before.dofs], [...now.dofs]);
  assert.equal(now.reason, now.status);
  assert.equal(now.targets[0].positionError, now.targets[0].error);
  assertFieldError(() => arm.solve({ targets, stop: 'change', stopRule: 'change' }), 'options.stop', 'renamed');
  const fn = (x) => [x[0] - 1];
  assert.equal(ik.leastSquares(fn, [0], { residualTolerance: 0.5 }).reason, 'converged-on-residual');
  assert.equal(ik.leastSquares(fn, [0], { tolerance: 0.5 }).iterations, ik.leastSquares(fn, [0], { residualTolerance: 0.5 }).iterations);
  assertFieldError(() => ik.leastSquares(fn, [0], { residualTolerance: 'x' }), 'options.residualTolerance', 'number');
  arm.dispose();
});

test('forward(q, out) writes into the caller-owned arrays and returns them', () => {
  const arm = ik.Skeleton.preset('two-link', { l1: 1, l2: 0.8 });
  const out = arm.forward([0, 0]);
  const { effectors } = out;
  const again = arm.forward([0.3, 0.5], out);
  assert.equal(again, out);
  assert.equal(again.effectors, effectors, 'same array, overwritten');
  assertClose(effectors, [Math.cos(0.3) + 0.8 * Math.cos(0.8), Math.sin(0.3) + 0.8 * Math.sin(0.8), 0], 1e-15);
  assert.deepEqual([...arm.forward([0.3, 0.5]).jointOrientations], [...out.jointOrientations]);
  assertFieldError(() => arm.forward([0, 0], { ...out, joints: new Float64Array(2) }), 'out.joints', 'Float64Array of 6');
  arm.dispose();
});

test('a TargetList solves exactly like the equivalent target array and updates in place', () => {
  const lamp = ik.Skeleton.preset('lamp');
  const list = lamp.targets([{ effector: 'head', position: [0.5, 1.0] }, { effector: 'foot', position: [0, 0] }]);
  const heads = [[0.5, 1.0], [0.7, 0.9], [0.2, 1.3]];
  let previous = lamp.restPose;
  for (const head of heads) {
    list.setPosition(0, head);
    const fromList = lamp.solve({ targets: list, initial: previous });
    const fromArray = lamp.solve({ targets: [{ effector: 'head', position: head }, { effector: 'foot', position: [0, 0] }], initial: previous });
    assert.deepEqual([...fromList.dofs], [...fromArray.dofs]);
    assert.ok(fromList.reached);
    assertClose(lamp.forward(fromList.dofs).effectors.subarray(0, 2), head, 1e-5, 'head reached');
    previous = fromList.dofs;
  }
  assertFieldError(() => list.setPosition(2, [0, 0]), 'index');
  assertFieldError(() => list.setPosition(0, [0, 'a']), 'targets[0].position[1]');
  assertFieldError(() => list.setOrientation(0, 0.5), 'targets[0]', 'without this constraint');
  assertFieldError(() => lamp.targets([{ effector: 'nose', position: [0, 0] }]), 'targets[0].effector');
  const other = ik.Skeleton.preset('lamp');
  assertFieldError(() => other.solve({ targets: list }), 'targets', 'another skeleton');
  other.dispose();
  lamp.dispose();
});

test('preset options are validated by the core: unknown names, value counts and values', () => {
  assertFieldError(() => ik.Skeleton.preset('two-link', { length: 1 }), 'options.length', 'l1, l2');
  assertFieldError(() => ik.Skeleton.preset('arm7', { l1: 1 }), 'options.l1', 'none');
  assertFieldError(() => ik.Skeleton.preset('lamp', { p0: [1, 2, 3] }), 'p0', 'expected 2 numbers');
  assertFieldError(() => ik.Skeleton.preset('lamp', { l0: [1, 2] }), 'l0', 'expected 1 number');
  assertFieldError(() => ik.Skeleton.preset('humanoid', { height: 'tall' }), 'height', 'number');
  const lamp = ik.Skeleton.preset('lamp', { p0: Float64Array.of(0.2, 0.1), l1: 2 });
  const fk = lamp.forward(Float64Array.of(0, 0, 0, 0, 0, 0));
  assertClose(fk.effectors.subarray(0, 2), [2 + 1 + 0.2, 0.2 + 0.1], 1e-15, 'head at rest angles 0');
  lamp.dispose();
});

test('the solve() option table of web/README.md states the C++ defaults', () => {
  const readme = readFileSync(path.join(root, 'web/README.md'), 'utf8');
  const table = readme.slice(readme.indexOf('### `skeleton.solve(options)`'), readme.indexOf('A target is `{effector'));
  const aliases = { lm: 'levenberg-marquardt', gn: 'gauss-newton', sd: 'steepest-descent' };
  const parse = (text) => {
    const t = text.replace(/`/g, '');
    if (t.startsWith("'")) return aliases[t.slice(1, -1)] ?? t.slice(1, -1);
    if (t === 'true' || t === 'false') return t === 'true';
    return Number(t);
  };
  let checked = 0;
  for (const [key, value] of Object.entries(ik.defaults.solve)) {
    if (typeof value === 'object') continue;
    const row = table.match(new RegExp(`\\n\\| \`${key}\` \\| ([^|]+) \\|`));
    assert.ok(row, `web/README.md documents ${key}`);
    assert.equal(parse(row[1].trim()), value, `web/README.md default of ${key}`);
    ++checked;
  }
  assert.ok(checked >= 14);
  const natural = table.match(/\| `naturalness` \| `\{\}` \| `\{([^}]+)\}`/)[1];
  for (const [key, value] of Object.entries(ik.defaults.solve.naturalness))
    assert.match(natural, new RegExp(`${key} = ${value}\\b`), `naturalness.${key}`);
});

test('metadata written by the bindings keeps names with quotes, backslashes, control characters and non-ASCII', () => {
  const arm = ik.Skeleton.preset('two-link');
  const doc = JSON.parse(arm.toJSON());
  const weird = 'a"b\\c\u0001d\u00e9\u{1F600}/\n';
  doc.name = weird;
  doc.joints[0].name = weird;
  doc.joints[1].parent = weird;
  doc.joints[0].dofs[0].name = `${weird}dof`;
  const skeleton = ik.Skeleton.fromJSON(JSON.stringify(doc));
  assert.equal(skeleton.name, weird);
  assert.equal(skeleton.jointNames[0], weird);
  assert.equal(skeleton.joints[1].parent, weird);
  assert.equal(skeleton.dofNames[0], `${weird}dof`);
  skeleton.dispose();
  arm.dispose();
});
