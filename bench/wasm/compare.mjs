// Side-by-side comparison of WebAssembly builds in one Node process: each build directory (holding
// articulate_wasm.mjs and articulate_wasm.wasm, e.g. build/wasm and build/wasm-simd) is loaded
// through its own copy of web/src, and the builds are timed in alternating rounds on the same
// problems as bench/wasm/run.mjs (position IK with target arrays and through one TargetList, pose IK,
// forward(q, forwardBuffer()), the natural humanoid). The fastest round of each build is reported,
// with a SHA-256 over every result (DOFs, reached, attempts, iterations, FK positions): builds that
// differ in code generation only must print the same digest.
// --cpu times each pass by the process's CPU time (process.cpuUsage(): user + system, V8's background
// threads included) instead of wall time, which on a loaded machine counts the time the process
// waited for a core.
// A build given as DIR@ROOT is loaded through ROOT/web/src instead (e.g. /work/main/build/wasm@/work/main:
// another checkout's wrapper with its own build), to compare JavaScript changes too.
// Usage: node --expose-gc bench/wasm/compare.mjs [--rounds=20] [--cpu] [--only=REGEX] DIR[@ROOT] [DIR[@ROOT]...]   (see docs/benchmarks-wasm.md)

import { createHash } from 'node:crypto';
import { copyFileSync, cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import zlib from 'node:zlib';


const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const collect = typeof globalThis.gc === 'function' ? () => globalThis.gc() : () => {};

function parseArgs(argv) {
  const args = { rounds: 20, cpu: false, dirs: [] };
  for (const arg of argv) {
    let m;
    if ((m = arg.match(/^--rounds=(\d+)$/)) && Number(m[1]) >= 1) args.rounds = Number(m[1]);
    else if (arg === '--cpu') args.cpu = true;
    else if ((m = arg.match(/^--only=(.+)$/))) args.only = new RegExp(m[1]);
    else if (arg.startsWith('--')) throw new Error(`compare: unknown argument ${arg} (expected --rounds=N and build directories)`);
    else {
      const [dir, web = root] = arg.split('@');
      args.dirs.push({ dir: path.resolve(dir), web: path.resolve(web) });
    }
  }
  if (args.dirs.length === 0) throw new Error('compare: give at least one build directory');
  return args;
}

/** Loads the build in `dir` through a private copy of `web`/web/src (which imports ../../build/wasm). */
async function load({ dir, web }, scratch, k) {
  const base = path.join(scratch, String(k));
  cpSync(path.join(web, 'web/src'), path.join(base, 'web/src'), { recursive: true });
  mkdirSync(path.join(base, 'build/wasm'), { recursive: true });
  for (const file of ['articulate_wasm.mjs', 'articulate_wasm.wasm'])
    copyFileSync(path.join(dir, file), path.join(base, 'build/wasm', file));
  const { default: createArticulate } = await import(pathToFileURL(path.join(base, 'web/src/articulate.mjs')).href);
  const ik = await createArticulate();
  const bytes = readFileSync(path.join(dir, 'articulate_wasm.wasm'));
  return { dir, web, ik, bytes: bytes.length, gzip: zlib.gzipSync(bytes, { level: 9 }).length };
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  console.log(`compare: node ${process.version}, load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}, ` +
    `${args.rounds} alternating rounds (fastest reported, ${args.cpu ? 'process CPU time' : 'wall time'})` + (typeof globalThis.gc === 'function' ? ', gc before each pass' : ''));
  const scratch = mkdtempSync(path.join(os.tmpdir(), 'articulate-compare-'));
  try {
    const builds = [];
    for (let k = 0; k < args.dirs.length; k++) builds.push(await load(args.dirs[k], scratch, k));
    // Each build gets its own instance of the benchmark module (a distinct URL), so that V8 keeps
    // separate type feedback for each build's calls instead of one polymorphic call site for all.
    for (let k = 0; k < builds.length; k++) {
      const { makeBenchmarks } = await import(`./compare_cases.mjs?build=${k}`);
      builds[k].benchmarks = makeBenchmarks(builds[k].ik);
    }
    const names = Object.keys(builds[0].benchmarks).filter((n) => !args.only || args.only.test(n));
    for (const b of builds) b.best = Object.fromEntries(names.map((n) => [n, Infinity]));
    const warmRounds = 5;
    for (let round = 0; round < warmRounds + args.rounds; round++) {
      for (let j = 0; j < builds.length; j++) {
        const b = builds[(round + j) % builds.length]; // rotate which build runs first
        for (const n of names) {
          collect();
          const cpu0 = process.cpuUsage();
          const start = process.hrtime.bigint();
          const count = b.benchmarks[n].run();
          const wall = Number(process.hrtime.bigint() - start);
          const cpu = process.cpuUsage(cpu0);
          const ns = (args.cpu ? 1e3 * (cpu.user + cpu.system) : wall) / count;
          if (round >= warmRounds) b.best[n] = Math.min(b.best[n], ns);
        }
      }
    }
    for (const b of builds) {
      const hash = createHash('sha256');
      for (const n of names) b.benchmarks[n].digest(hash);
      b.digest = hash.digest('hex').slice(0, 16);
    }
    const header = ['', ...builds.map((b, k) => `${k}: ${path.relative(root, b.dir) || b.dir}` +
      (b.web === root ? '' : ` (JS of ${path.relative(root, b.web) || b.web})`))];
    const rows = [
      ['bytes', ...builds.map((b) => String(b.bytes))],
      ['gzip -9', ...builds.map((b) => String(b.gzip))],
      ...names.map((n) => [n, ...builds.map((b) => {
        const v = builds[0].benchmarks[n].ns ? b.best[n] : b.best[n] / 1e3;
        const ratio = b.best[n] / builds[0].best[n];
        return `${v.toPrecision(4)} (${ratio.toFixed(3)})`;
      })]),
      ['results SHA-256', ...builds.map((b) => b.digest)],
    ];
    const widths = header.map((h, c) => Math.max(h.length, ...rows.map((r) => r[c].length)));
    const line = (cells) => `| ${cells.map((x, c) => x.padEnd(widths[c])).join(' | ')} |`;
    console.log(line(header));
    console.log(`|${widths.map((w) => '-'.repeat(w + 2)).join('|')}|`);
    for (const r of rows) console.log(line(r));
    console.log('(in parentheses: time / the first build\'s time)');
  } finally {
    rmSync(scratch, { recursive: true, force: true });
  }
}

await main();
