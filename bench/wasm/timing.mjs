// Wall-clock timing of whole passes over the target set with process.hrtime.bigint: one untimed
// warm-up pass (JIT, caches, wasm tier-up), then `repetitions` timed passes. The fastest pass is
// reported: on a shared machine, noise (other processes, CPU steal) only ever adds time.
// With `node --expose-gc` every pass starts from a collected heap, so one benchmark's garbage is not
// collected on the next one's clock (collections caused by the pass itself still count).

const collect = typeof globalThis.gc === 'function' ? () => globalThis.gc() : () => {};

/**
 * Times `pass()` (one pass over `count` items).
 * @returns {{perItemNs: number, medianPerItemNs: number, passesNs: number[]}} nanoseconds per item of
 *   the fastest pass and of the median pass, and every pass's total.
 */
export function timePasses(pass, count, repetitions) {
  collect();
  pass(); // warm-up
  const passesNs = [];
  for (let r = 0; r < repetitions; r++) {
    collect();
    const start = process.hrtime.bigint();
    pass();
    passesNs.push(Number(process.hrtime.bigint() - start));
  }
  const sorted = [...passesNs].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  const median = sorted.length % 2 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  return { perItemNs: sorted[0] / count, medianPerItemNs: median / count, passesNs };
}
