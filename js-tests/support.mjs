// Shared helpers of the wasm test files (not a test file itself: node --test runs *.test.mjs).
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

/** Repository root. */
export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

/** Asserts |actual - expected| <= tolerance * max(1, |expected|) for numbers or number lists. */
export function assertClose(actual, expected, tolerance, label = 'value') {
  if (typeof expected === 'number') {
    const scale = Math.max(1, Math.abs(expected));
    assert.ok(Math.abs(actual - expected) <= tolerance * scale,
      `${label}: ${actual} differs from ${expected} by ${Math.abs(actual - expected)} (tolerance ${tolerance})`);
    return;
  }
  assert.equal(actual.length, expected.length, `${label}: length`);
  for (let i = 0; i < expected.length; ++i) assertClose(actual[i], expected[i], tolerance, `${label}[${i}]`);
}

/** Asserts that `fn` throws an Error whose message starts with `field: `. */
export function assertFieldError(fn, field, contains) {
  assert.throws(fn, (e) => {
    assert.ok(e instanceof Error, `expected an Error, got ${e}`);
    assert.ok(e.message.startsWith(`${field}: `), `message ${JSON.stringify(e.message)} should name ${field}`);
    if (contains) assert.ok(e.message.includes(contains), `message ${JSON.stringify(e.message)} should include ${contains}`);
    return true;
  });
}
