// Node benchmark of Articulate's WebAssembly build, in one process run:
//  - Articulate WASM vs the native build (Google Benchmark binary, run as a child process) on the same
//    1000 seeded Panda problems: position IK, full-pose IK, forward kinematics;
//  - Articulate WASM vs three.js CCDIKSolver and closed-chain-ik on the same position targets;
//  - the size of build/wasm/articulate_wasm.wasm, raw and gzipped.
// Usage: node --expose-gc bench/wasm/run.mjs [--repetitions=5] [--native=<articulate_bench path> | --no-native]
// See docs/benchmarks-wasm.md.

import { readFileSync, statSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';

import createArticulate from '../../web/src/articulate.mjs';
import { forwardKinematics, poseIk, positionIk, positionIkTargetList } from './articulate_wasm.mjs';
import { ClosedChainPanda } from './closed_chain_peer.mjs';
import { makeHumanoidRestCases, naturalHumanoid } from './humanoid.mjs';
import { runNative } from './native.mjs';
import { withinLimits } from './panda.mjs';
import { ThreeCcdPanda } from './three_ccd_peer.mjs';
import { makeArmTargets } from './targets.mjs';
import { timePasses } from './timing.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const TOLERANCE = 1e-5; // meters, every position benchmark
const FK_CHECK = { three: 1e-9, closedChain: 1e-6 }; // meters; closed-chain-ik computes in float32
const PEER_LIMIT_SLACK = 1e-6; // radians; closed-chain-ik stores its limits as float32

function parseArgs(argv) {
  const args = { repetitions: 5, native: path.join(root, 'build/native/bench/articulate_bench') };
  for (const arg of argv) {
    let m;
    if ((m = arg.match(/^--repetitions=(\d+)$/)) && Number(m[1]) >= 1) args.repetitions = Number(m[1]);
    else if ((m = arg.match(/^--native=(.+)$/))) args.native = path.resolve(m[1]);
    else if (arg === '--no-native') args.native = null;
    else throw new Error(`bench-wasm: unknown argument ${arg} (expected --repetitions=N, --native=PATH, --no-native)`);
  }
  return args;
}

/**
 * Runs every WASM benchmark once, untimed, before any is timed. V8 compiles the module with its
 * baseline compiler first and optimizes hot functions later, in the background: the first few
 * thousand solves run 5-10x slower, and one warm-up pass per benchmark left the first table row
 * (PositionIk7 with target arrays) at 25-37 us against ~7 us warm.
 */
function warmUp(arm, targets) {
  for (let k = 0; k < 3; k++) {
    positionIk(arm, targets, 1);
    positionIkTargetList(arm, targets, 1);
    poseIk(arm, targets, 1);
    forwardKinematics(arm, targets, 1, 2, 'result');
  }
}

/** Largest |peer FK - Articulate FK| over the targets' configurations; throws above `limit` meters. */
function checkForward(name, peer, targets, limit) {
  let worst = 0;
  for (const t of targets) {
    const p = peer.forward(t.dofs);
    for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(p[k] - t.position[k]));
  }
  if (!(worst <= limit)) throw new Error(`${name}: flange FK differs from Articulate's by ${worst} m (> ${limit})`);
  return worst;
}

/**
 * Success of a peer's solutions, judged the same way for every peer: Articulate's float64 forward()
 * of the returned joint values within TOLERANCE of the target, and the joints within limits.
 */
function judge(arm, targets, dofs) {
  let successes = 0, worstReached = 0;
  for (let i = 0; i < targets.length; i++) {
    const q = dofs.subarray(7 * i, 7 * i + 7);
    const e = arm.forward(q).effectors;
    const p = targets[i].position;
    const err = Math.hypot(e[0] - p[0], e[1] - p[1], e[2] - p[2]);
    if (err <= TOLERANCE && withinLimits(q, PEER_LIMIT_SLACK)) {
      successes++;
      worstReached = Math.max(worstReached, err);
    }
  }
  return successes / targets.length;
}

/** Times a peer's solve(position, out, offset) over all targets and judges its solutions. */
function runPeer(arm, targets, repetitions, solveOne) {
  const dofs = new Float64Array(7 * targets.length);
  let extra = 0;
  const pass = () => {
    extra = 0;
    for (let i = 0; i < targets.length; i++) extra += solveOne(targets[i].position, dofs, 7 * i) || 0;
  };
  const timing = timePasses(pass, targets.length, repetitions);
  return { perSolveUs: timing.perItemNs / 1e3, medianUs: timing.medianPerItemNs / 1e3, success: judge(arm, targets, dofs), extra: extra / targets.length };
}

const fmt = (x, digits = 3) => (x === undefined || x === null || Number.isNaN(x) ? '' : Number(x).toPrecision(digits));
const pct = (x) => (x === undefined ? '' : `${(100 * x).toFixed(1)}%`);

function printTable(header, rows) {
  const widths = header.map((h, c) => Math.max(h.length, ...rows.map((r) => String(r[c]).length)));
  const line = (cells) => `| ${cells.map((x, c) => String(x).padEnd(widths[c])).join(' | ')} |`;
  console.log(line(header));
  console.log(`|${widths.map((w) => '-'.repeat(w + 2)).join('|')}|`);
  for (const r of rows) console.log(line(r));
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const cpus = os.cpus();
  console.log(`bench-wasm: node ${process.version}, ${cpus.length} x ${cpus[0]?.model ?? 'cpu'}, ` +
    `load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}, repetitions ${args.repetitions} (fastest pass reported)` +
    (typeof globalThis.gc === 'function' ? ', gc before each pass' : ''));

  const wasmPath = path.join(root, 'build/wasm/articulate_wasm.wasm');
  const wasmBytes = readFileSync(wasmPath);
  const ik = await createArticulate();
  const arm = ik.Skeleton.preset('arm7');
  const targets = makeArmTargets(arm);
  console.log(`bench-wasm: ${targets.length} Panda targets (mt19937_64 seed 20240601, checked against std::mt19937_64)`);

  // Native first, so its child process does not compete with the timed JavaScript passes.
  let native = null;
  if (args.native) {
    try {
      native = runNative(args.native, args.repetitions).results;
    } catch (err) {
      console.log(`bench-wasm: native benchmarks skipped: ${err.message.split('\n')[0]}`);
    }
  }

  const three = new ThreeCcdPanda({ passes: 100 });
  const closedChain = new ClosedChainPanda({ maxIterations: 100, tolerance: TOLERANCE });
  const fkDev = {
    three: checkForward('three.js CCDIKSolver chain', three, targets, FK_CHECK.three),
    closedChain: checkForward('closed-chain-ik chain', closedChain, targets, FK_CHECK.closedChain),
  };
  console.log(`bench-wasm: peer FK vs Articulate forward(), max |dp| over 1000 configurations: ` +
    `three.js ${fkDev.three.toExponential(2)} m, closed-chain-ik ${fkDev.closedChain.toExponential(2)} m (float32)`);

  const reps = args.repetitions;
  warmUp(arm, targets);
  const wasm = {
    positionIk: positionIk(arm, targets, reps),
    poseIk: poseIk(arm, targets, reps),
    fk: forwardKinematics(arm, targets, reps),
    positionIkList: positionIkTargetList(arm, targets, reps),
    fkOut: forwardKinematics(arm, targets, reps, 20, 'arrays'),
    fkResult: forwardKinematics(arm, targets, reps, 20, 'result'),
  };
  const body = ik.Skeleton.preset('humanoid');
  wasm.humanoidNatural = naturalHumanoid(body, makeHumanoidRestCases(body), reps);
  const peers = {
    ccd: runPeer(arm, targets, reps, (p, out, o) => three.solve(p, out, o)),
    ccdStop: runPeer(arm, targets, reps, (p, out, o) => three.solveUntil(p, TOLERANCE, out, o)),
    closedChain: runPeer(arm, targets, reps, (p, out, o) => {
      closedChain.solve(p, out, o);
    }),
  };

  const base = wasm.positionIk.perSolveUs;
  console.log('\nPosition-only flange targets (3 constraints, 7 DOFs), from mid-limits, success at 1e-5 m within limits' +
    ' (times: fastest of the timed passes; median pass for the spread):\n');
  printTable(
    ['benchmark', 'mean time per solve (us)', 'median pass (us)', 'success', 'time / Articulate WASM', 'notes'],
    [
      ['Articulate WASM (LM, restarts 10)', fmt(base), fmt(wasm.positionIk.medianUs), pct(wasm.positionIk.success), '1', `attempts ${fmt(wasm.positionIk.attempts, 4)}, solver iterations ${fmt(wasm.positionIk.solverIterations, 4)}`],
      ...(native ? [['Articulate native BM_PositionIk7_Articulate', fmt(native.positionIk.timeNs / 1e3), '', pct(native.positionIk.success), fmt(native.positionIk.timeNs / 1e3 / base), `attempts ${fmt(native.positionIk.attempts, 4)}, solver iterations ${fmt(native.positionIk.solverIterations, 4)}`]] : []),
      ['three.js CCDIKSolver (iteration 100)', fmt(peers.ccd.perSolveUs), fmt(peers.ccd.medianUs), pct(peers.ccd.success), fmt(peers.ccd.perSolveUs / base), 'runs all 100 passes unless no link moves'],
      ['three.js CCDIKSolver (<= 100 passes, stop at 1e-5 m)', fmt(peers.ccdStop.perSolveUs), fmt(peers.ccdStop.medianUs), pct(peers.ccdStop.success), fmt(peers.ccdStop.perSolveUs / base), `mean passes ${fmt(peers.ccdStop.extra, 4)}`],
      ['closed-chain-ik Solver (maxIterations 100)', fmt(peers.closedChain.perSolveUs), fmt(peers.closedChain.medianUs), pct(peers.closedChain.success), fmt(peers.closedChain.perSolveUs / base), 'float32, finite-difference Jacobian'],
    ],
  );

  console.log('\nArticulate WASM vs native on the same problems (wall time, fastest pass / fastest native repetition;' +
    ' aim WASM/native <= 1.5):\n');
  const nativeRow = (label, wasmNs, wasmMedianNs, key, unit) => {
    const n = native?.[key];
    const scale = unit === 'us' ? 1e3 : 1;
    return [label, fmt(wasmNs / scale), fmt(wasmMedianNs / scale), n ? fmt(n.timeNs / scale) : 'n/a', n ? fmt(wasmNs / n.timeNs) : 'n/a'];
  };
  printTable(
    ['benchmark', 'WASM', 'WASM median pass', 'native', 'WASM / native'],
    [
      nativeRow('PositionIk7 (us/solve)', wasm.positionIk.perSolveUs * 1e3, wasm.positionIk.medianUs * 1e3, 'positionIk', 'us'),
      nativeRow('PositionIk7, one TargetList moved per solve (us/solve)', wasm.positionIkList.perSolveUs * 1e3, wasm.positionIkList.medianUs * 1e3, 'positionIk', 'us'),
      nativeRow('PoseIk7 iter30_restarts25 (us/solve)', wasm.poseIk.perSolveUs * 1e3, wasm.poseIk.medianUs * 1e3, 'poseIk', 'us'),
      nativeRow('Fk7 (ns/call)', wasm.fk.perCallNs, wasm.fk.medianNs, 'fk', 'ns'),
      nativeRow('Fk7, forward(q, out) (ns/call)', wasm.fkOut.perCallNs, wasm.fkOut.medianNs, 'fk', 'ns'),
      nativeRow('Fk7, forward(q, forwardBuffer()) (ns/call; aim WASM/native <= 2)', wasm.fkResult.perCallNs, wasm.fkResult.medianNs, 'fk', 'ns'),
      nativeRow('HumanoidIk5 natural from rest (us/solve; aim WASM/native <= 2)', wasm.humanoidNatural.perSolveUs * 1e3,
        wasm.humanoidNatural.medianUs * 1e3, 'humanoidNatural', 'us'),
    ],
  );
  console.log(`HumanoidIk5 natural from rest: solver iterations per solve WASM ${fmt(wasm.humanoidNatural.solverIterations, 4)}` +
    (native ? `, native ${fmt(native.humanoidNatural.solverIterations, 4)}` : ''));
  console.log(`\nPoseIk7 iter30_restarts25 success: WASM ${pct(wasm.poseIk.success)}` +
    (native ? `, native ${pct(native.poseIk.success)}` : '') +
    `; attempts WASM ${fmt(wasm.poseIk.attempts, 4)}` + (native ? `, native ${fmt(native.poseIk.attempts, 4)}` : ''));
  console.log('WASM Fk7 is skeleton.forward(q) from JavaScript (fresh typed arrays per call); the forward(q, out) row refills the' +
    ' arrays of one previous result, the forwardBuffer() row computes in place in wasm memory (positions read, no quaternions).');

  const gzip = zlib.gzipSync(wasmBytes, { level: 9 }).length;
  console.log(`\n.wasm size: ${statSync(wasmPath).size} bytes (${(statSync(wasmPath).size / 1024).toFixed(1)} KiB; aim < 300 KB), ` +
    `gzip -9: ${gzip} bytes (${(gzip / 1024).toFixed(1)} KiB)`);
  arm.dispose();
  body.dispose();
}

main().catch((err) => {
  console.error(`bench-wasm: ${err.stack ?? err}`);
  process.exit(1);
});
