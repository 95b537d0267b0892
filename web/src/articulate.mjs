// articulate.mjs — the JavaScript API of Articulate (forward and inverse kinematics) over its
// WebAssembly build. One package for Node (>= 18, ES modules) and browsers:
//
//   import createArticulate from 'articulate-ik';
//   const ik = await createArticulate();
//
// The Emscripten loader (build/wasm/articulate_wasm.mjs, built with -sENVIRONMENT=web,worker, so
// it holds no Node-specific code) is driven from here: in Node the .wasm is read with
// fs/promises and handed over as `wasmBinary`; in browsers it is fetched from next to the
// loader (import.meta.url), unless `locateFile` or `wasmBinary` say otherwise.
//
// The modules (docs/architecture.md): contract.mjs reads the record layouts, enum names, option
// tables, defaults and limits the C++ bindings publish; runtime.mjs holds the guarded calls, the
// exchange buffers and the handle base; skeleton.mjs, targets.mjs, clip.mjs and least-squares.mjs
// are the API; checks.mjs the argument checks. Option objects are checked here for names and
// types (so typos fail loudly) and only the options the caller gave are sent, so the C++
// defaults apply; values are validated by the C++ core, whose articulate::Error messages
// ("field: problem") arrive as JavaScript Errors unchanged.
import createArticulateModule from '../../build/wasm/articulate_wasm.mjs';

import * as checks from './checks.mjs';
import { createClipClass } from './clip.mjs';
import { readContract } from './contract.mjs';
import { createLeastSquares } from './least-squares.mjs';
import { createReaders } from './results.mjs';
import { createRuntime, live, token } from './runtime.mjs';
import { createSkeletonClass } from './skeleton.mjs';
import { installUrdf } from './urdf.mjs';

const WASM_URL = new URL('../../build/wasm/articulate_wasm.wasm', import.meta.url);
const isNode = typeof process === 'object' && process?.versions?.node != null && typeof window === 'undefined';

/**
 * Loads the WebAssembly module and returns the Articulate API. Every call creates an independent
 * module instance; objects from one instance cannot be passed to another.
 * @param {object} [options] `wasmBinary` (bytes of articulate_wasm.wasm) or `locateFile`
 *   (`(name) => url`) to load the .wasm from elsewhere, e.g. after bundling.
 */
export default async function createArticulate(options = {}) {
  checks.checkObject(options, 'options', ['wasmBinary', 'locateFile']);
  const moduleArg = { ...options };
  if (moduleArg.wasmBinary === undefined && isNode) {
    const fsp = 'node:fs/promises';  // a computed specifier keeps browser bundlers away
    const { readFile } = await import(/* webpackIgnore: true */ /* @vite-ignore */ fsp);
    moduleArg.wasmBinary = await readFile(WASM_URL);
  } else if (moduleArg.wasmBinary === undefined && moduleArg.locateFile === undefined) {
    moduleArg.locateFile = (path) => new URL(path, WASM_URL).href;
  }
  return buildApi(await createArticulateModule(moduleArg));
}

export { createArticulate };

function buildApi(m) {
  const contract = readContract(m);
  const rt = createRuntime(m, contract.limits);
  const readers = createReaders(contract);
  const { Skeleton } = createSkeletonClass(rt, contract, readers);
  const Clip = createClipClass(rt, Skeleton);
  const { leastSquares, twoLinkIK } = createLeastSquares(rt, contract, readers);
  // Skeleton.fromURDF / fromDH, skeleton.toURDF() / urdfVisuals (urdf.mjs).
  installUrdf(m, { Skeleton, token, handleOf: (skeleton) => skeleton[live], enter: rt.enter,
    writeText: rt.writeText, inputBase: rt.inputBase, limits: contract.limits, ...checks });
  return Object.freeze({
    Skeleton,
    Clip,
    twoLinkIK,
    leastSquares,
    presetNames: contract.presetNames,
    clipNames: contract.clipNames,
    /** Every termination reason, in C++ enum order. */
    reasonNames: contract.reasonNames,
    /** @deprecated since 0.2: use reasonNames. */
    statusNames: contract.reasonNames,
    /** The core's size bounds (core/include/articulate/limits.h). */
    limits: contract.limits,
    /** The C++ defaults of every solve() and leastSquares() option. */
    defaults: Object.freeze({ solve: contract.solveOptions.defaults, leastSquares: contract.leastSquaresOptions.defaults }),
    /** The contract the bindings published (layouts, enums, option tables), for tests and tools. */
    contract,
    /** Linear memory size, bytes malloc has handed out and the wasm stack pointer (leak checks). */
    memory: () => ({ heapBytes: m.HEAP8.buffer.byteLength, mallocBytes: m.heapInUse(), stackPointer: m.stackSave() }),
  });
}
