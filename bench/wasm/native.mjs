// Runs the native Google Benchmark binary on the benchmarks the WASM build mirrors and returns the
// fastest repetition's wall time (real_time, as the WASM side reports its fastest pass) and the
// counters, parsed from --benchmark_format=json.

import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';

/** Native benchmark name -> key used by run.mjs. */
export const NATIVE_BENCHMARKS = {
  BM_PositionIk7_Articulate: 'positionIk',
  'BM_PoseIk7_Articulate/iter30_restarts25': 'poseIk',
  BM_Fk7_Articulate: 'fk',
  BM_HumanoidIk5_NaturalFromRest: 'humanoidNatural',
};

const UNIT_NS = { ns: 1, us: 1e3, ms: 1e6, s: 1e9 };

/**
 * @returns {Record<string, {timeNs: number, cpuNs: number, success?: number, attempts?: number,
 *   solverIterations?: number}>} per key of NATIVE_BENCHMARKS, or throws with the reason.
 */
export function runNative(binary, repetitions) {
  if (!existsSync(binary))
    throw new Error(`${binary} not found (build it: cmake --build build/native --target articulate_bench)`);
  const filter = Object.keys(NATIVE_BENCHMARKS)
    .map((name) => `^${name}(/iterations:[0-9]+)?$`)
    .join('|');
  const args = [`--benchmark_filter=${filter}`, '--benchmark_format=json'];
  if (repetitions > 1) args.push(`--benchmark_repetitions=${repetitions}`);
  const stdout = execFileSync(binary, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], maxBuffer: 1 << 26 });
  // Google Benchmark writes NaN (and inf) for aggregates of a constant counter (a coefficient of
  // variation of 0 / 0), which JSON cannot hold.
  const report = JSON.parse(stdout.replace(/:\s*-?(NaN|nan|inf|Infinity)\b/g, ': null'));
  const results = {};
  for (const b of report.benchmarks) {
    if (b.run_type === 'aggregate') continue;
    const name = (b.run_name ?? b.name).replace(/\/iterations:\d+$/, '');
    const key = NATIVE_BENCHMARKS[name];
    if (!key) continue;
    const scale = UNIT_NS[b.time_unit];
    if (results[key] && results[key].timeNs <= b.real_time * scale) continue;
    results[key] = {
      timeNs: b.real_time * scale,
      cpuNs: b.cpu_time * scale,
      success: b.success,
      attempts: b.attempts,
      solverIterations: b.solverIterations,
    };
  }
  for (const [name, key] of Object.entries(NATIVE_BENCHMARKS))
    if (!results[key]) throw new Error(`native benchmark ${name} missing from the report`);
  return { results, context: report.context };
}
