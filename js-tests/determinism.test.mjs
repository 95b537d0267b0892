// Determinism in WebAssembly: one fixed batch of varied solves (fixtures/determinism-batch.mjs: every
// preset and method, restarts with seeds, regularization, soft limits, both prior kinds, finite
// differences, stop rules, history, orientation targets, leastSquares) gives bit-identical results
// with fresh and with reused skeletons in one module instance, in a second instance and in a child
// Node process. Every Float64Array is compared byte for byte; statuses and counts exactly. (Agreement
// with the native build to 1e-12 is parity.test.mjs's job.)
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { buildBatch, bytesOf, digestOf, hashRecords, runFresh, runReused } from './fixtures/determinism-batch.mjs';
import { root } from './support.mjs';

const ik = await createArticulate();
const batch = buildBatch(ik);

// Asserts that records `b` equal `a` bit for bit, naming the first case and field that differ.
function assertBitIdentical(a, b, what) {
  assert.deepEqual(b.map((r) => r.label), a.map((r) => r.label), `${what}: case list`);
  a.forEach((ra, k) => {
    const rb = b[k];
    assert.equal(rb.status, ra.status, `${what}: ${ra.label}: status`);
    assert.deepEqual(rb.ints.map(Number), ra.ints.map(Number), `${what}: ${ra.label}: iterations, counts and flags`);
    assert.deepEqual(Object.keys(rb.arrays), Object.keys(ra.arrays), `${what}: ${ra.label}: fields`);
    for (const [name, array] of Object.entries(ra.arrays)) {
      const x = bytesOf(array), y = bytesOf(rb.arrays[name]);
      assert.equal(y.length, x.length, `${what}: ${ra.label}: ${name} length`);
      for (let i = 0; i < x.length; ++i)
        if (x[i] !== y[i]) {
          const d = i >> 3;
          assert.fail(`${what}: ${ra.label}: ${name}[${d}] differs: ${array[d]} vs ${rb.arrays[name][d]}`);
        }
    }
  });
}

const fresh = runFresh(ik, batch);

test('the batch is a real one: many cases, most solved, some not', () => {
  const solves = fresh.filter((r) => 'dofs' in r.arrays);
  const reached = solves.filter((r) => r.ints[7]).length;
  console.log(`determinism: ${fresh.length} cases (${solves.length} IK), ${reached} IK cases reached, `
    + `${solves.length - reached} not; FNV-1a ${hashRecords(fresh)}`);
  assert.ok(fresh.length >= 70, `${fresh.length} cases`);
  assert.ok(reached >= 40 && solves.length - reached >= 5, `${reached} of ${solves.length} reached`);
  assert.ok(new Set(fresh.map((r) => r.status)).size >= 4, 'several termination reasons');
});

test('fresh skeletons twice and reused skeletons in one module instance: bit-identical', () => {
  assertBitIdentical(fresh, runReused(ik, batch), 'reused');
  assertBitIdentical(fresh, runFresh(ik, batch), 'fresh again');  // after the reused run changed the heap
  assertBitIdentical(fresh, runReused(ik, batch), 'reused again');
});

test('a second module instance: bit-identical, fresh and reused', async () => {
  const other = await createArticulate();
  assertBitIdentical(fresh, runFresh(other, batch), 'second instance');
  assertBitIdentical(fresh, runReused(other, batch), 'second instance reused');
  // The batch built there (targets from its own forward kinematics) is the same batch.
  assert.equal(JSON.stringify(buildBatch(other).cases), JSON.stringify(batch.cases));
});

test('a child Node process: the same digest, byte for byte', () => {
  const script = path.join(root, 'js-tests/fixtures/determinism-batch.mjs');
  const child = spawnSync(process.execPath, [script], { encoding: 'utf8', maxBuffer: 256 * 1024 * 1024 });
  assert.equal(child.status, 0, child.stderr);
  const theirs = JSON.parse(child.stdout);
  const ours = digestOf(fresh);
  assert.equal(theirs.records.length, ours.records.length);
  ours.records.forEach((r, k) => assert.deepEqual(theirs.records[k], r, `child process: ${r.label}`));
  assert.equal(theirs.hash, ours.hash);
  console.log(`determinism: child process FNV-1a ${theirs.hash}`);
});

test('the comparison catches one flipped bit, a signed zero and one iteration', () => {
  const copy = (records) => records.map((r) => ({
    ...r, ints: [...r.ints], arrays: Object.fromEntries(Object.entries(r.arrays).map(([k, a]) => [k, a.slice()])),
  }));
  const flipped = copy(fresh);
  bytesOf(flipped[3].arrays.dofs)[0] ^= 1;  // lowest mantissa bit of dofs[0]
  assert.throws(() => assertBitIdentical(fresh, flipped, 'bit'), /dofs\[0\] differs/);
  assert.notEqual(hashRecords(flipped), hashRecords(fresh));
  const signed = copy(fresh);
  const zero = Float64Array.of(0);
  signed[0].arrays.zero = zero;
  const negative = copy(signed);
  negative[0].arrays.zero[0] = -0;  // equal by ===, different bits
  assert.throws(() => assertBitIdentical(signed, negative, 'zero'), /zero\[0\] differs/);
  assert.notEqual(hashRecords(signed), hashRecords(negative));
  const counted = copy(fresh);
  counted[5].ints[0] += 1;
  assert.throws(() => assertBitIdentical(fresh, counted, 'iterations'), /iterations, counts and flags/);
  assertBitIdentical(fresh, copy(fresh), 'copy');
});

test('one skeleton, options changed between solves and back: each solve as on a fresh skeleton', () => {
  // The bindings skip re-applying option pairs equal to the last ones (OptionCache): a change, a
  // return to earlier options and a solve after a rejected option must each still take effect.
  const request = (extra) => ({ targets: [{ effector: 'flange', position: [0.3, 0.2, 0.5] }], ...extra });
  const sequence = [{}, { maxIterations: 1 }, {}, { restarts: 0, regularization: 1e-3 }, { maxIterations: 0 }, {}];
  const reused = ik.Skeleton.preset('arm7');
  for (const extra of sequence) {
    const solveOn = (arm) => {
      try {
        const r = arm.solve(request(extra));
        return { reason: r.reason, iterations: r.totalIterations, dofs: Array.from(r.dofs) };
      } catch (e) {
        return { error: e.message };
      }
    };
    const fresh = ik.Skeleton.preset('arm7');
    assert.deepEqual(solveOn(reused), solveOn(fresh), JSON.stringify(extra));
    fresh.dispose();
  }
  reused.dispose();
});
