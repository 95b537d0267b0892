// articulate.mjs — the JavaScript API of Articulate (forward and inverse kinematics) over its
// WebAssembly build. One file for Node (>= 18, ES modules) and browsers:
//
//   import createArticulate from 'articulate-ik';
//   const ik = await createArticulate();
//
// The Emscripten loader (build/wasm/articulate_wasm.mjs, built with -sENVIRONMENT=web,worker, so
// it holds no Node-specific code) is driven from here: in Node the .wasm is read with
// fs/promises and handed over as `wasmBinary`; in browsers it is fetched from next to the
// loader (import.meta.url), unless `locateFile` or `wasmBinary` say otherwise.
//
// Calls into wasm exchange numbers through buffers in linear memory (see bindings/exchange.h and
// bindings/wire.h; the WIRE table below must match wire.h). Option objects are validated here
// (names and types, so typos fail loudly); values are validated by the C++ core, whose
// articulate::Error messages ("field: problem") arrive as JavaScript Errors unchanged.
//
// Every call into wasm goes through a guard that restores the wasm stack pointer when it throws:
// Emscripten does not, and each thrown error would otherwise leak shadow stack.
import createArticulateModule from '../../build/wasm/articulate_wasm.mjs';
import { installUrdf } from './urdf.mjs';  // URDF / DH entry points (issue 13)

const WASM_URL = new URL('../../build/wasm/articulate_wasm.wasm', import.meta.url);
const isNode = typeof process === 'object' && process?.versions?.node != null && typeof window === 'undefined';

// Offsets into the numeric records; must match bindings/wire.h.
const WIRE = Object.freeze({
  solveRequest: {
    targetCount: 0, hasInitial: 1, hasReference: 2, method: 3, stopRule: 4, jacobian: 5, maxIterations: 6,
    stepSize: 7, tolerance: 8, stepTolerance: 9, regularization: 10, limitWeight: 11, limitMargin: 12,
    priorWeight: 13, priorKind: 14, hardLimits: 15, restarts: 16, seed: 17, history: 18, lineSearch: 19,
    maxSeconds: 20, size: 21,
  },
  target: { size: 12 },
  // First in both results: the SolverSummary fields.
  summary: {
    reason: 0, iterations: 1, cost: 2, initialCost: 3, gradientNorm: 4, residualEvaluations: 5,
    jacobianEvaluations: 6, historyCount: 7, size: 8,
  },
  solveResult: {
    reached: 8, redundant: 9, attempts: 10, totalIterations: 11, constraintCount: 12, freeDofCount: 13, size: 14,
  },
  targetResult: { size: 3 },
  history: { size: 6 },
  lsRequest: {
    method: 0, stopRule: 1, jacobian: 2, maxIterations: 3, stepSize: 4, lineSearch: 5, stepTolerance: 6,
    residualTolerance: 7, gradientTolerance: 8, history: 9, hasBounds: 10, finiteDifferenceStep: 11,
    initialDamping: 12, maxSeconds: 13, size: 14,
  },
  lsResult: { size: 8 },
});

// Enum values of the core (articulate::Method, StopRule, JacobianMode), by accepted name.
const METHODS = { sd: 0, 'steepest-descent': 0, gn: 1, 'gauss-newton': 1, lm: 2, 'levenberg-marquardt': 2 };
const STOP_RULES = { change: 0, iterations: 1, either: 2 };
const JACOBIAN_MODES = { automatic: 0, analytic: 1, forward: 2, central: 3 };
const TWO_LINK_CASES = ['unreachable', 'one-solution', 'infinitely-many', 'two-solutions'];
const TERMINATION_REASON_COUNT = 8;

// Options of Skeleton.preset(), in the order bindings/skeleton_handle.cpp reads them.
const PRESET_OPTIONS = {
  'two-link': [['l1', 1], ['l2', 1]],
  lamp: [['l0', 1], ['l1', 1], ['l2', 1], ['p0', 2]],
  arm7: [],
  humanoid: [['height', 1]],
};

const SOLVE_KEYS = ['targets', 'initial', 'method', 'stop', 'jacobian', 'maxIterations', 'stepSize', 'lineSearch',
  'tolerance', 'stepTolerance', 'hardLimits', 'regularization', 'reference', 'naturalness', 'restarts', 'seed',
  'history', 'maxSeconds'];
const TARGET_KEYS = ['effector', 'position', 'weight', 'orientation', 'orientationWeight'];
const NATURALNESS_KEYS = ['limitWeight', 'limitMargin', 'priorWeight', 'prior'];
const LS_KEYS = ['method', 'stop', 'jacobian', 'maxIterations', 'stepSize', 'lineSearch', 'tolerance',
  'stepTolerance', 'gradientTolerance', 'lower', 'upper', 'history', 'finiteDifferenceStep', 'initialDamping',
  'maxSeconds'];

// ---------------------------------------------------------------------------------------------
// Validation helpers: every message is "field: problem", like the core's articulate::Error.

function describe(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return `an array of ${value.length}`;
  if (ArrayBuffer.isView(value)) return `a ${value.constructor.name} of ${value.length}`;
  if (typeof value === 'string') return `the string ${JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}...` : value)}`;
  if (typeof value === 'number') return String(value);
  return typeof value;
}

function fail(field, problem) {
  throw new Error(`${field}: ${problem}`);
}

function checkObject(value, field, allowed) {
  if (value === null || typeof value !== 'object' || Array.isArray(value))
    fail(field, `expected an object (got ${describe(value)})`);
  for (const key of Object.keys(value))
    if (!allowed.includes(key) && value[key] !== undefined)
      fail(field === 'options' ? `options.${key}` : `${field}.${key}`,
        `unknown option (expected one of: ${allowed.join(', ')})`);
  return value;
}

function checkNumber(value, field) {
  if (typeof value !== 'number') fail(field, `expected a number (got ${describe(value)})`);
  return value;
}

function checkInteger(value, field, lowest = -(2 ** 30), highest = 2 ** 30) {
  if (!Number.isInteger(value)) fail(field, `expected an integer (got ${describe(value)})`);
  if (value < lowest || value > highest) fail(field, `must be within [${lowest}, ${highest}] (got ${value})`);
  return value;
}

function checkBoolean(value, field) {
  if (typeof value !== 'boolean') fail(field, `expected true or false (got ${describe(value)})`);
  return value;
}

function checkEnum(value, field, table) {
  if (typeof value !== 'string' || !Object.hasOwn(table, value))
    fail(field, `expected one of ${Object.keys(table).map((k) => `'${k}'`).join(', ')} (got ${describe(value)})`);
  return table[value];
}

function isNumberList(value) {
  return Array.isArray(value) || (ArrayBuffer.isView(value) && !(value instanceof DataView));
}

// An array or typed array of numbers; `counts` lists the accepted lengths.
function checkNumbers(value, field, counts) {
  const expected = () => `${counts.join(' or ')} number${counts.length === 1 && counts[0] === 1 ? '' : 's'}`;
  if (!isNumberList(value)) fail(field, `expected ${expected()} (got ${describe(value)})`);
  if (counts !== null && !counts.includes(value.length)) fail(field, `expected ${expected()} (got ${value.length})`);
  if (Array.isArray(value))
    for (let i = 0; i < value.length; ++i)
      if (typeof value[i] !== 'number') fail(`${field}[${i}]`, `expected a number (got ${describe(value[i])})`);
  return value;
}

function optional(value, fallback) {
  return value === undefined ? fallback : value;
}

// ---------------------------------------------------------------------------------------------

/**
 * Loads the WebAssembly module and returns the Articulate API. Every call creates an independent
 * module instance; objects from one instance cannot be passed to another.
 * @param {object} [options] `wasmBinary` (bytes of articulate_wasm.wasm) or `locateFile`
 *   (`(name) => url`) to load the .wasm from elsewhere, e.g. after bundling.
 */
export default async function createArticulate(options = {}) {
  checkObject(options, 'options', ['wasmBinary', 'locateFile']);
  const moduleArg = { ...options };
  if (moduleArg.wasmBinary === undefined && isNode) {
    const fsp = 'node:fs/promises';  // a computed specifier keeps browser bundlers away
    const { readFile } = await import(/* webpackIgnore: true */ /* @vite-ignore */ fsp);
    moduleArg.wasmBinary = await readFile(WASM_URL);
  } else if (moduleArg.wasmBinary === undefined && moduleArg.locateFile === undefined) {
    moduleArg.locateFile = (path) => new URL(path, WASM_URL).href;
  }
  const m = await createArticulateModule(moduleArg);
  return buildApi(m);
}

export { createArticulate };

function buildApi(m) {
  const { stackSave, stackRestore } = m;

  // Runs `thunk` (a call into wasm); restores the wasm stack pointer if it throws.
  function enter(thunk) {
    const sp = stackSave();
    try {
      return thunk();
    } catch (e) {
      stackRestore(sp);
      throw e;
    }
  }

  // Input buffer management: `inputBase(count)` returns the HEAPF64 index of a buffer of at
  // least `count` doubles. Read m.HEAPF64 afterwards: memory growth replaces the view.
  let inputAddress = 0, inputCapacity = 0;
  function inputBase(count) {
    if (count > inputCapacity) {
      inputAddress = enter(() => m.reserveInput(count));
      inputCapacity = count;
    }
    return inputAddress >> 3;
  }
  // The core's size bounds (core/include/articulate/limits.h), also published as `ik.limits`.
  const limits = Object.freeze(Object.fromEntries(['maxJsonBytes', 'maxJsonValues', 'maxJsonDepth', 'maxJoints', 'maxDofs',
    'maxEffectors', 'maxTargets', 'maxIterations', 'maxRestarts', 'maxHistoryLength', 'maxHistoryValues',
    'maxParameters', 'maxResiduals', 'maxJacobianEntries'].map((name) => [name, m[name]])));
  const tooLarge = (what, limit, name) => `${what}, more than the ${limit} allowed (articulate::limits::${name})`;

  const encoder = new TextEncoder();
  // Copies `text` (UTF-8) into the text buffer; returns its length in bytes. An oversized document
  // is rejected before it is encoded or copied (UTF-8 takes at least one byte per UTF-16 unit).
  function writeText(text, field) {
    if (typeof text !== 'string') fail(field, `expected a string (got ${describe(text)})`);
    if (text.length > limits.maxJsonBytes) {
      fail(field, tooLarge(`document is at least ${text.length} bytes`, limits.maxJsonBytes, 'kMaxJsonBytes'));
    }
    const bytes = encoder.encode(text);
    if (bytes.length > limits.maxJsonBytes) {
      fail(field, tooLarge(`document is ${bytes.length} bytes`, limits.maxJsonBytes, 'kMaxJsonBytes'));
    }
    const address = enter(() => m.reserveText(bytes.length));
    m.HEAPU8.set(bytes, address);
    return bytes.length;
  }
  const read = (address, count) => m.HEAPF64.slice(address >> 3, (address >> 3) + count);

  const statusNames = [];
  for (let i = 0; i < TERMINATION_REASON_COUNT; ++i) statusNames.push(m.terminationReasonName(i));
  Object.freeze(statusNames);
  const presetNames = Object.freeze(m.namesJoined(0).split(','));
  const clipNames = Object.freeze(m.namesJoined(1).split(','));

  // Safety net: a wrapper collected without dispose() frees its C++ object. The registry holds
  // the handle (not the wrapper), so the handle lives exactly as long as its wrapper.
  const registry = new FinalizationRegistry((handle) => {
    if (!handle.isDeleted()) handle.delete();
  });
  const token = Symbol('internal');

  // The summary record (WIRE.summary) that skeleton solves and leastSquares() results start with;
  // `o` is the double index of the result in `f64`.
  function readSummary(f64, o) {
    const S = WIRE.summary;
    return {
      status: statusNames[f64[o + S.reason]],
      converged: f64[o + S.reason] <= 2,
      iterations: f64[o + S.iterations],
      cost: f64[o + S.cost],
      initialCost: f64[o + S.initialCost],
      gradientNorm: f64[o + S.gradientNorm],
      residualEvaluations: f64[o + S.residualEvaluations],
      jacobianEvaluations: f64[o + S.jacobianEvaluations],
    };
  }

  function readHistory(f64, base, count, n) {
    const history = [];
    let p = base;
    for (let k = 0; k < count; ++k) {
      history.push({
        iteration: f64[p], cost: f64[p + 1], stepNorm: f64[p + 2], gradientNorm: f64[p + 3], damping: f64[p + 4],
        accepted: f64[p + 5] !== 0, x: f64.slice(p + WIRE.history.size, p + WIRE.history.size + n),
      });
      p += WIRE.history.size + n;
    }
    return history;
  }

  // -------------------------------------------------------------------------------------------
  let handleOf;  // (skeleton) => its live C++ handle; set by Skeleton's static block
  class Skeleton {
    static {
      handleOf = (skeleton) => skeleton.#live;
    }

    #handle;
    #effectorIndex;
    #lower;
    #upper;
    #rest;
    #uploadedPrior = null;

    /** Internal: use Skeleton.preset() or Skeleton.fromJSON(). */
    constructor(key, handle) {
      if (key !== token) fail('Skeleton', 'use Skeleton.preset() or Skeleton.fromJSON()');
      this.#handle = handle;
      registry.register(this, handle, this);
      const meta = JSON.parse(enter(() => handle.metadata()));
      const n = meta.dofNames.length;
      this.name = meta.name;
      this.dimension = meta.dimension;
      this.dofCount = n;
      this.dofNames = Object.freeze(meta.dofNames);
      this.joints = Object.freeze(meta.joints.map((j) => Object.freeze(j)));
      this.jointNames = Object.freeze(meta.joints.map((j) => j.name));
      this.effectors = Object.freeze(meta.effectors.map((e) => Object.freeze(e)));
      this.effectorNames = Object.freeze(meta.effectors.map((e) => e.name));
      this.#effectorIndex = new Map(this.effectorNames.map((name, i) => [name, i]));
      const limits = read(enter(() => handle.limits()), 3 * n);
      this.#lower = limits.slice(0, n);
      this.#upper = limits.slice(n, 2 * n);
      this.#rest = limits.slice(2 * n);
      Object.freeze(this);
    }

    /** Builds a preset: 'two-link' {l1, l2}, 'lamp' {l0, l1, l2, p0}, 'arm7', 'humanoid' {height}. */
    static preset(name, options = {}) {
      if (typeof name !== 'string') fail('preset', `expected a preset name (got ${describe(name)})`);
      const spec = PRESET_OPTIONS[name];
      if (spec !== undefined) {
        checkObject(options, 'options', spec.map(([key]) => key));
        const base = inputBase(9);
        const f64 = m.HEAPF64;
        let p = base;
        for (const [key, count] of spec) {
          const value = options[key];
          f64[p++] = value === undefined ? 0 : 1;
          if (count === 1) {
            f64[p++] = value === undefined ? 0 : checkNumber(value, key);
          } else {
            const v = value === undefined ? [0, 0] : checkNumbers(value, key, [2]);
            f64[p++] = v[0];
            f64[p++] = v[1];
          }
        }
      }
      const length = writeText(name, 'preset');
      return new Skeleton(token, enter(() => m.SkeletonHandle.fromPreset(length)));
    }

    /** Parses an `articulate-skeleton` JSON document (docs/file-format.md). */
    static fromJSON(text) {
      const length = writeText(text, 'json');
      return new Skeleton(token, enter(() => m.SkeletonHandle.fromJson(length)));
    }

    get #live() {
      if (this.#handle === null) fail('skeleton', 'used after dispose()');
      return this.#handle;
    }

    /** Lower and upper limits per DOF (fresh copies; -Infinity / Infinity where unbounded). */
    get limits() {
      return { lower: this.#lower.slice(), upper: this.#upper.slice() };
    }

    /** The rest pose (a fresh copy). */
    get restPose() {
      return this.#rest.slice();
    }

    /** True once dispose() has freed the C++ object. */
    get disposed() {
      return this.#handle === null;
    }

    /** Frees the C++ object now; the skeleton is unusable afterwards. Safe to call twice. */
    dispose() {
      if (this.#handle === null) return;
      registry.unregister(this);
      this.#handle.delete();
      this.#handle = null;
    }

    /** The skeleton as an `articulate-skeleton` JSON document. */
    toJSON() {
      const handle = this.#live;
      return enter(() => handle.toJson());
    }

    /** Effector index for a name or an index; throws naming `field`. */
    effectorIndex(effector, field = 'effector') {
      if (typeof effector === 'string') {
        const index = this.#effectorIndex.get(effector);
        if (index === undefined)
          fail(field, `unknown effector '${effector}' (known: ${this.effectorNames.join(', ')})`);
        return index;
      }
      if (Number.isInteger(effector) && effector >= 0 && effector < this.effectorNames.length) return effector;
      fail(field, `expected an effector name or index (got ${describe(effector)})`);
    }

    // Copies a DOF vector into the input buffer at `base` (a HEAPF64 index).
    #writeDofs(dofs, field, base) {
      checkNumbers(dofs, field, [this.dofCount]);
      m.HEAPF64.set(dofs, base);
    }

    /** Forward kinematics: world positions and orientations of every joint and effector. */
    forward(dofs) {
      const handle = this.#live;
      this.#writeDofs(dofs, 'dofs', inputBase(this.dofCount));
      const frames = this.jointNames.length + this.effectorNames.length;
      const out = read(enter(() => handle.forward()), 7 * frames);
      const split = (first, count) => {
        const positions = new Float64Array(3 * count), orientations = new Float64Array(4 * count);
        for (let i = 0; i < count; ++i) {
          const p = 7 * (first + i);
          positions.set(out.subarray(p, p + 3), 3 * i);
          orientations.set(out.subarray(p + 3, p + 7), 4 * i);
        }
        return [positions, orientations];
      };
      const [joints, jointOrientations] = split(0, this.jointNames.length);
      const [effectors, effectorOrientations] = split(this.jointNames.length, this.effectorNames.length);
      return {
        joints, jointOrientations, effectors, effectorOrientations,
        jointNames: this.jointNames, effectorNames: this.effectorNames,
      };
    }

    /** 6 x dofCount geometric Jacobian of an effector, row-major (rows: dx, dy, dz, wx, wy, wz). */
    jacobian(dofs, effector = 0) {
      const handle = this.#live;
      const index = this.effectorIndex(effector);
      this.#writeDofs(dofs, 'dofs', inputBase(this.dofCount));
      return read(enter(() => handle.jacobian(index)), 6 * this.dofCount);
    }

    /** Inverse kinematics; see the README for every option and result field. */
    solve(request) {
      const handle = this.#live;
      const n = this.dofCount;
      checkObject(request, 'options', SOLVE_KEYS);
      const { targets } = request;
      if (!Array.isArray(targets)) fail('targets', `expected an array of targets (got ${describe(targets)})`);
      if (targets.length > limits.maxTargets) {
        fail('targets', tooLarge(`has ${targets.length} targets`, limits.maxTargets, 'kMaxTargets'));
      }
      const naturalness = optional(request.naturalness, {});
      checkObject(naturalness, 'options.naturalness', NATURALNESS_KEYS);
      const prior = optional(naturalness.prior, null);
      let priorKind = 0;
      if (prior === 'examples') {
        priorKind = 1;
      } else if (prior !== null) {
        this.#uploadPrior(prior);  // before the request: it uses the input buffer too
        priorKind = 2;
      }
      const initial = optional(request.initial, null);
      const reference = optional(request.reference, null);
      const R = WIRE.solveRequest;
      const size = R.size + WIRE.target.size * targets.length + (initial ? n : 0) + (reference ? n : 0);
      const base = inputBase(size);
      const f64 = m.HEAPF64;
      f64[base + R.targetCount] = targets.length;
      f64[base + R.hasInitial] = initial ? 1 : 0;
      f64[base + R.hasReference] = reference ? 1 : 0;
      f64[base + R.method] = checkEnum(optional(request.method, 'lm'), 'options.method', METHODS);
      f64[base + R.stopRule] = checkEnum(optional(request.stop, 'either'), 'options.stop', STOP_RULES);
      f64[base + R.jacobian] = checkEnum(optional(request.jacobian, 'analytic'), 'options.jacobian', JACOBIAN_MODES);
      f64[base + R.maxIterations] = checkInteger(optional(request.maxIterations, 100), 'options.maxIterations');
      f64[base + R.stepSize] = checkNumber(optional(request.stepSize, 1), 'options.stepSize');
      f64[base + R.tolerance] = checkNumber(optional(request.tolerance, 1e-5), 'options.tolerance');
      f64[base + R.stepTolerance] = checkNumber(optional(request.stepTolerance, 1e-12), 'options.stepTolerance');
      f64[base + R.regularization] = checkNumber(optional(request.regularization, 0), 'options.regularization');
      f64[base + R.limitWeight] = checkNumber(optional(naturalness.limitWeight, 0), 'options.naturalness.limitWeight');
      f64[base + R.limitMargin] = checkNumber(optional(naturalness.limitMargin, 0.1), 'options.naturalness.limitMargin');
      f64[base + R.priorWeight] = checkNumber(optional(naturalness.priorWeight, 0), 'options.naturalness.priorWeight');
      f64[base + R.priorKind] = priorKind;
      f64[base + R.hardLimits] = checkBoolean(optional(request.hardLimits, true), 'options.hardLimits') ? 1 : 0;
      f64[base + R.restarts] = checkInteger(optional(request.restarts, 0), 'options.restarts');
      f64[base + R.seed] = checkInteger(optional(request.seed, 1), 'options.seed', 0, Number.MAX_SAFE_INTEGER);
      const history = checkBoolean(optional(request.history, false), 'options.history');
      f64[base + R.history] = history ? 1 : 0;
      f64[base + R.lineSearch] = checkBoolean(optional(request.lineSearch, true), 'options.lineSearch') ? 1 : 0;
      f64[base + R.maxSeconds] = checkNumber(optional(request.maxSeconds, Infinity), 'options.maxSeconds');
      let p = base + R.size;
      for (let i = 0; i < targets.length; ++i, p += WIRE.target.size) this.#writeTarget(targets[i], i, f64, p);
      if (initial) {
        this.#writeDofs(initial, 'initial', p);
        p += n;
      }
      if (reference) this.#writeDofs(reference, 'options.reference', p);

      const address = enter(() => handle.solve());
      const out = m.HEAPF64;
      const o = address >> 3, S = WIRE.solveResult;
      const result = {
        dofs: out.slice(o + S.size, o + S.size + n),
        ...readSummary(out, o),
        totalIterations: out[o + S.totalIterations],
        attempts: out[o + S.attempts],
        reached: out[o + S.reached] !== 0,
        redundant: out[o + S.redundant] !== 0,
        constraintCount: out[o + S.constraintCount],
        freeDofCount: out[o + S.freeDofCount],
        targets: new Array(targets.length),
      };
      let t = o + S.size + n;
      for (let i = 0; i < targets.length; ++i, t += WIRE.targetResult.size)
        result.targets[i] = { error: out[t], orientationError: out[t + 1], reached: out[t + 2] !== 0 };
      if (history) result.history = readHistory(out, t, out[o + WIRE.summary.historyCount], n);
      return result;
    }

    #writeTarget(target, i, f64, p) {
      const field = `targets[${i}]`;
      checkObject(target, field, TARGET_KEYS);
      f64[p] = this.effectorIndex(target.effector, `${field}.effector`);
      const { position, orientation } = target;
      if (position === undefined && orientation === undefined) fail(field, 'needs a position or an orientation');
      f64[p + 1] = position === undefined ? 0 : 1;
      if (position !== undefined) {
        checkNumbers(position, `${field}.position`, this.dimension === 2 ? [2, 3] : [3]);
        f64[p + 2] = position[0];
        f64[p + 3] = position[1];
        f64[p + 4] = position.length === 3 ? position[2] : 0;
      } else {
        f64[p + 2] = f64[p + 3] = f64[p + 4] = 0;
      }
      f64[p + 5] = checkNumber(optional(target.weight, 1), `${field}.weight`);
      f64[p + 6] = orientation === undefined ? 0 : 1;
      if (orientation === undefined) {
        f64[p + 7] = 1;
        f64[p + 8] = f64[p + 9] = f64[p + 10] = 0;
      } else if (typeof orientation === 'number' && this.dimension === 2) {
        // A 2D orientation is an angle about z: the quaternion (cos a/2, 0, 0, sin a/2).
        f64[p + 7] = Math.cos(orientation / 2);
        f64[p + 8] = f64[p + 9] = 0;
        f64[p + 10] = Math.sin(orientation / 2);
      } else {
        if (!isNumberList(orientation))
          fail(`${field}.orientation`, `expected a quaternion [w, x, y, z]${this.dimension === 2 ? ' or an angle' : ''} (got ${describe(orientation)})`);
        checkNumbers(orientation, `${field}.orientation`, [4]);
        for (let k = 0; k < 4; ++k) f64[p + 7 + k] = orientation[k];
      }
      f64[p + 11] = checkNumber(optional(target.orientationWeight, 1), `${field}.orientationWeight`);
    }

    #uploadPrior(prior) {
      if (prior === this.#uploadedPrior) return;
      const field = 'options.naturalness.prior';
      if (prior === null || typeof prior !== 'object')
        fail(field, `expected 'examples' or a prior from fitPrior() (got ${describe(prior)})`);
      checkObject(prior, field, ['mean', 'whitening', 'dofCount']);
      const n = this.dofCount;
      checkNumbers(prior.mean, `${field}.mean`, [n]);
      checkNumbers(prior.whitening, `${field}.whitening`, [n * n]);
      const base = inputBase(n + n * n);
      m.HEAPF64.set(prior.mean, base);
      m.HEAPF64.set(prior.whitening, base + n);
      const handle = this.#live;
      enter(() => handle.setPrior());
      this.#uploadedPrior = prior;
    }

    /** Fits a Gaussian pose prior to example poses, for `naturalness.prior`. */
    fitPrior(poses, options = {}) {
      const handle = this.#live;
      checkObject(options, 'options', ['varianceFloor']);
      const varianceFloor = checkNumber(optional(options.varianceFloor, 0.05), 'options.varianceFloor');
      if (!Array.isArray(poses) || poses.length === 0)
        fail('poses', `expected a non-empty array of poses (got ${describe(poses)})`);
      const n = this.dofCount;
      const base = inputBase(poses.length * n);
      poses.forEach((pose, k) => this.#writeDofs(pose, `poses[${k}]`, base + k * n));
      const out = read(enter(() => handle.fitPrior(poses.length, varianceFloor)), n + n * n);
      return Object.freeze({ dofCount: n, mean: out.slice(0, n), whitening: out.slice(n) });
    }

    /** A DOF vector as an `articulate-pose` JSON document. */
    poseToJSON(dofs) {
      const handle = this.#live;
      this.#writeDofs(dofs, 'pose', inputBase(this.dofCount));
      return enter(() => handle.poseToJson());
    }

    /** Parses an `articulate-pose` JSON document into a DOF vector. */
    poseFromJSON(text) {
      const handle = this.#live;
      const length = writeText(text, 'json');
      return read(enter(() => handle.poseFromJson(length)), this.dofCount);
    }
  }

  // -------------------------------------------------------------------------------------------
  class Clip {
    #handle;

    /** Internal: use Clip.preset() or Clip.fromJSON(). */
    constructor(key, handle) {
      if (key !== token) fail('Clip', 'use Clip.preset() or Clip.fromJSON()');
      this.#handle = handle;
      registry.register(this, handle, this);
      const meta = JSON.parse(enter(() => handle.metadata()));
      this.name = meta.name;
      this.dofNames = Object.freeze(meta.dofNames);
      this.dofCount = meta.dofNames.length;
      this.keyCount = meta.keyCount;
      this.startTime = meta.startTime;
      this.endTime = meta.endTime;
      this.duration = meta.endTime - meta.startTime;
      this.loop = meta.loop;
      this.interpolation = meta.interpolation;
      Object.freeze(this);
    }

    /** A built-in clip ('lamp-hop', 'arm-motion'), for `skeleton` or its own preset. */
    static preset(name, skeleton) {
      if (typeof name !== 'string') fail('clip', `expected a clip name (got ${describe(name)})`);
      const owner = skeleton === undefined ? null : skeletonHandle(skeleton);
      const length = writeText(name, 'clip');
      return new Clip(token, enter(() => m.ClipHandle.fromPreset(length, owner)));
    }

    /** Parses an `articulate-clip` JSON document for `skeleton`. */
    static fromJSON(text, skeleton) {
      const owner = skeletonHandle(skeleton);
      const length = writeText(text, 'json');
      return new Clip(token, enter(() => m.ClipHandle.fromJson(length, owner)));
    }

    get #live() {
      if (this.#handle === null) fail('clip', 'used after dispose()');
      return this.#handle;
    }

    /** Every key: [{time, values: Float64Array}], in time order. */
    get keys() {
      const handle = this.#live;
      const count = this.keyCount, n = this.dofCount;
      const out = read(enter(() => handle.keys()), count + count * n);
      return Array.from({ length: count }, (_, k) => ({
        time: out[k], values: out.slice(count + k * n, count + (k + 1) * n),
      }));
    }

    /** The pose at time `t` seconds (clamped, or wrapped for a loop). */
    sample(t) {
      const handle = this.#live;
      checkNumber(t, 't');
      return read(enter(() => handle.sample(t)), this.dofCount);
    }

    /** The clip as an `articulate-clip` JSON document. */
    toJSON() {
      const handle = this.#live;
      return enter(() => handle.toJson());
    }

    get disposed() {
      return this.#handle === null;
    }

    /** Frees the C++ object now; the clip is unusable afterwards. Safe to call twice. */
    dispose() {
      if (this.#handle === null) return;
      registry.unregister(this);
      this.#handle.delete();
      this.#handle = null;
    }
  }

  // The C++ handle of a live Skeleton of this module instance.
  function skeletonHandle(skeleton) {
    if (!(skeleton instanceof Skeleton)) fail('skeleton', `expected a Skeleton (got ${describe(skeleton)})`);
    return handleOf(skeleton);
  }

  // -------------------------------------------------------------------------------------------
  function twoLinkIK(args) {
    checkObject(args, 'options', ['l1', 'l2', 'x', 'y']);
    const l1 = checkNumber(args.l1, 'l1'), l2 = checkNumber(args.l2, 'l2');
    const x = checkNumber(args.x, 'x'), y = checkNumber(args.y, 'y');
    const out = read(enter(() => m.twoLinkIK(l1, l2, x, y)), 11);
    const solutions = [];
    for (let i = 0; i < out[1]; ++i) solutions.push([out[2 + 2 * i], out[3 + 2 * i]]);
    return {
      reachable: out[0] !== 0,
      case: TWO_LINK_CASES[out[0]],
      solutions,
      closest: { angles: [out[6], out[7]], tip: [out[8], out[9]] },
      distance: out[10],
    };
  }

  function leastSquares(residualFn, x0, options = {}) {
    if (typeof residualFn !== 'function') fail('residuals', `expected a function (got ${describe(residualFn)})`);
    checkNumbers(x0, 'x0', null);
    const n = x0.length;
    if (n === 0) fail('x0', 'must have at least one entry');
    checkObject(options, 'options', LS_KEYS);
    const jacobianOption = optional(options.jacobian, 'automatic');
    const jacobianFn = typeof jacobianOption === 'function' ? jacobianOption : null;
    const jacobianMode = jacobianFn ? JACOBIAN_MODES.analytic
      : checkEnum(jacobianOption, 'options.jacobian', { automatic: 0, forward: 2, central: 3 });
    const lower = optional(options.lower, null), upper = optional(options.upper, null);
    if ((lower === null) !== (upper === null)) fail(lower === null ? 'options.lower' : 'options.upper', 'give both lower and upper bounds');

    // m: the length of the first residual vector.
    const first = residualFn(Float64Array.from(x0));
    if (first === null || first === undefined || first === false) fail('residuals', 'the residual function rejected x0');
    checkNumbers(first, 'residuals', null);
    const count = first.length;
    if (count === 0) fail('residuals', 'the residual function must return at least one number');

    const L = WIRE.lsRequest;
    const base = inputBase(L.size + n * (lower ? 3 : 1));
    const f64 = m.HEAPF64;
    f64[base + L.method] = checkEnum(optional(options.method, 'lm'), 'options.method', METHODS);
    f64[base + L.stopRule] = checkEnum(optional(options.stop, 'either'), 'options.stop', STOP_RULES);
    f64[base + L.jacobian] = jacobianMode;
    f64[base + L.maxIterations] = checkInteger(optional(options.maxIterations, 100), 'options.maxIterations');
    f64[base + L.stepSize] = checkNumber(optional(options.stepSize, 1), 'options.stepSize');
    f64[base + L.lineSearch] = checkBoolean(optional(options.lineSearch, true), 'options.lineSearch') ? 1 : 0;
    f64[base + L.stepTolerance] = checkNumber(optional(options.stepTolerance, 1e-12), 'options.stepTolerance');
    f64[base + L.residualTolerance] = checkNumber(optional(options.tolerance, 1e-10), 'options.tolerance');
    f64[base + L.gradientTolerance] = checkNumber(optional(options.gradientTolerance, 1e-14), 'options.gradientTolerance');
    const history = checkBoolean(optional(options.history, false), 'options.history');
    f64[base + L.history] = history ? 1 : 0;
    f64[base + L.hasBounds] = lower ? 1 : 0;
    f64[base + L.finiteDifferenceStep] = checkNumber(optional(options.finiteDifferenceStep, 0), 'options.finiteDifferenceStep');
    f64[base + L.initialDamping] = checkNumber(optional(options.initialDamping, 1e-3), 'options.initialDamping');
    f64[base + L.maxSeconds] = checkNumber(optional(options.maxSeconds, Infinity), 'options.maxSeconds');
    f64.set(x0, base + L.size);
    if (lower) {
      f64.set(checkNumbers(lower, 'options.lower', [n]), base + L.size + n);
      f64.set(checkNumbers(upper, 'options.upper', [n]), base + L.size + 2 * n);
    }

    // Called from C++: kind 0 writes `count` residuals, kind 1 the count x n Jacobian
    // (column-major) at outAddress. Returns 0 (ok), 1 (x outside the domain) or 2 (threw; the
    // error is kept and rethrown below).
    let callbackError = null;
    const trampoline = (kind, xAddress, outAddress) => {
      try {
        const x = read(xAddress, n);
        const value = kind === 0 ? residualFn(x) : jacobianFn(x);
        if (value === null || value === undefined || value === false) return 1;
        if (kind === 0) {
          checkNumbers(value, 'residuals', [count]);
          m.HEAPF64.set(value, outAddress >> 3);
        } else {
          writeJacobian(value, count, n, outAddress >> 3);
        }
        return 0;
      } catch (e) {
        callbackError = e;
        return 2;
      }
    };
    let address;
    try {
      address = enter(() => m.leastSquares(trampoline, count, n, jacobianFn !== null));
    } catch (e) {
      throw callbackError ?? e;
    }
    const out = m.HEAPF64;
    const o = address >> 3, S = WIRE.lsResult;
    const result = { x: out.slice(o + S.size, o + S.size + n), ...readSummary(out, o) };
    if (history) result.history = readHistory(out, o + S.size + n, out[o + WIRE.summary.historyCount], n);
    return result;
  }

  // A Jacobian from JavaScript: `rows` arrays of n numbers, or rows * n numbers row-major.
  function writeJacobian(value, rows, n, base) {
    const f64 = m.HEAPF64;
    if (Array.isArray(value) && value.length === rows && isNumberList(value[0])) {
      for (let i = 0; i < rows; ++i) {
        const row = checkNumbers(value[i], `jacobian[${i}]`, [n]);
        for (let j = 0; j < n; ++j) f64[base + j * rows + i] = row[j];
      }
      return;
    }
    if (!isNumberList(value) || value.length !== rows * n)
      fail('jacobian', `expected ${rows} rows of ${n} numbers or ${rows * n} numbers (got ${describe(value)})`);
    checkNumbers(value, 'jacobian', [rows * n]);
    for (let i = 0; i < rows; ++i) for (let j = 0; j < n; ++j) f64[base + j * rows + i] = value[i * n + j];
  }

  // --- URDF and DH (issue 13): Skeleton.fromURDF / fromDH, skeleton.toURDF() / urdfVisuals. ---
  installUrdf(m, { Skeleton, token, handleOf, enter, writeText, inputBase, fail, describe, checkObject,
    checkNumber, checkBoolean, checkNumbers });
  // --- end URDF and DH ---

  return Object.freeze({
    Skeleton,
    Clip,
    twoLinkIK,
    leastSquares,
    presetNames,
    clipNames,
    statusNames,
    limits,
    /** Linear memory size, bytes malloc has handed out and the wasm stack pointer (leak checks). */
    memory: () => ({ heapBytes: m.HEAP8.buffer.byteLength, mallocBytes: m.heapInUse(), stackPointer: stackSave() }),
  });
}
