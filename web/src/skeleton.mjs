// skeleton.mjs — the Skeleton class: presets and JSON documents, forward kinematics, Jacobians,
// inverse kinematics (solve), pose priors and pose documents.
import {
  checkNumber, checkNumbers, checkObject, describe, fail, isNumberList, optional,
} from './checks.mjs';
import { Handle, live, token } from './runtime.mjs';
import { createConstraintCodec } from './constraints.mjs';
import { computeForward, createForwardClass } from './forward.mjs';
import { createTargetCodec } from './targets.mjs';

const FORWARD_KEYS = ['joints', 'jointOrientations', 'effectors', 'effectorOrientations'];
const NO_OPTIONS = Object.freeze({});

// f64.set(values, at) for the few dozen values of a request: the loop costs about 2/3 as much.
function copyInto(f64, at, values) {
  for (let i = 0; i < values.length; ++i) f64[at + i] = values[i];
}

// Option values travel as numbers; a number list is sent as is, one number as one value.
function presetOptionValues(value, key) {
  if (typeof value === 'number') return [value];
  if (isNumberList(value)) return checkNumbers(value, key, null);
  return fail(key, `expected a number or a list of numbers (got ${describe(value)})`);
}

// The C++ handle of preset `name`: the preset name, option names and option values travel
// through the exchange buffers; the core checks them (makePreset()).
function presetHandle(rt, name, presetOptions) {
  const { m, enter, inputBase } = rt;
  const nameBytes = rt.encode(name, 'preset');
  if (presetOptions === null || typeof presetOptions !== 'object' || Array.isArray(presetOptions))
    fail('options', `expected an object (got ${describe(presetOptions)})`);
  const entries = Object.entries(presetOptions).filter(([, value]) => value !== undefined)
    .map(([key, value]) => [rt.encode(key, `options.${key}`), presetOptionValues(value, key)]);
  const base = inputBase(2 + entries.reduce((sum, [, values]) => sum + 2 + values.length, 0));
  const f64 = m.HEAPF64;
  f64[base] = nameBytes.length;
  f64[base + 1] = entries.length;
  let p = base + 2;
  for (const [keyBytes, values] of entries) {
    f64[p] = keyBytes.length;
    f64[p + 1] = values.length;
    f64.set(values, p + 2);
    p += 2 + values.length;
  }
  const length = rt.writeBytes(nameBytes, ...entries.map(([keyBytes]) => keyBytes));
  return enter(() => m.SkeletonHandle.fromPreset(length));
}

/**
 * What a module instance's skeletons share: the runtime `rt`, the contract `c`, the result
 * readers and the target codec, with the option keys precomputed.
 */
function createEnvironment(rt, c, readers) {
  const options = c.solveOptions;
  return {
    rt, c, readers, ...createTargetCodec(c), ...createConstraintCodec(c), options,
    ForwardBuffer: createForwardClass(rt), R: c.records.solveRequest,
    solveKeys: new Set(['targets', 'constraints', 'initial', 'reference', 'naturalness', ...options.keys]),
    naturalnessKeys: [...options.groupKeys('naturalness'), 'prior'],
  };
}

/** A skeleton of one module instance (see createSkeletonClass() for the public class). */
class SkeletonBase extends Handle {
#env;
  #effectorIndex;
  #lower;
  #upper;
  #rest;
  #uploadedPrior = null;
  #address;
  #forwardLayout;
  #scratch = null;  // the ForwardBuffer behind forward(q) and forward(q, arrays)

  /** Internal: use Skeleton.preset() or Skeleton.fromJSON(). */
  constructor(key, env, handle) {
    if (key !== token) fail('Skeleton', 'use Skeleton.preset() or Skeleton.fromJSON()');
    super(env.rt, handle, 'skeleton');
    this.#env = env;
    const { enter, read } = env.rt;
    const meta = JSON.parse(enter(() => handle.metadata()));
    const n = meta.dofNames.length;
    this.name = meta.name;
    this.dimension = meta.dimension;
    this.dofCount = n;
    this.dofNames = Object.freeze(meta.dofNames);
    this.totalMass = meta.totalMass;
    this.joints = Object.freeze(meta.joints.map((j) => Object.freeze({ ...j, centerOfMass: Object.freeze(j.centerOfMass) })));
    this.jointNames = Object.freeze(meta.joints.map((j) => j.name));
    this.effectors = Object.freeze(meta.effectors.map((e) => Object.freeze(e)));
    this.effectorNames = Object.freeze(meta.effectors.map((e) => e.name));
    this.#effectorIndex = new Map(this.effectorNames.map((name, i) => [name, i]));
    const bounds = read(enter(() => handle.limits()), 3 * n);
    this.#lower = bounds.slice(0, n);
    this.#upper = bounds.slice(n, 2 * n);
    this.#rest = bounds.slice(2 * n);
    this.#address = handle.address();
    this.#forwardLayout = Object.freeze(JSON.parse(handle.forwardLayout()));
    Object.freeze(this);
  }

  /** Lower and upper limits per DOF (fresh copies; -Infinity / Infinity where unbounded). */
  get limits() {
    return { lower: this.#lower.slice(), upper: this.#upper.slice() };
  }

  /** The rest pose (a fresh copy). */
  get restPose() {
    return this.#rest.slice();
  }

  /** The skeleton as an `articulate-skeleton` JSON document. */
  toJSON() {
    const handle = this[live];
    return this.#env.rt.enter(() => handle.toJson());
  }

  /** Effector index for a name or an index; throws naming `field`. */
  effectorIndex(effector, field = 'effector') {
    if (typeof effector === 'string') {
      const index = this.#effectorIndex.get(effector);
      if (index === undefined) fail(field, `unknown effector '${effector}' (known: ${this.effectorNames.join(', ')})`);
      return index;
    }
    if (Number.isInteger(effector) && effector >= 0 && effector < this.effectorNames.length) return effector;
    return fail(field, `expected an effector name or index (got ${describe(effector)})`);
  }

  // Copies a DOF vector into the input buffer at `base` (a HEAPF64 index).
  #writeDofs(dofs, field, base) {
    checkNumbers(dofs, field, [this.dofCount]);
    this.#env.rt.m.HEAPF64.set(dofs, base);
  }

  // Checks a plain `out` of forward(q, out) (a previous result) against the arrays of `from`.
  #checkForwardArrays(out, from) {
    if (out === null || typeof out !== 'object') fail('out', `expected a result of forward() (got ${describe(out)})`);
    for (const key of FORWARD_KEYS)
      if (!(out[key] instanceof Float64Array) || out[key].length !== from[key].length)
        fail(`out.${key}`, `expected a Float64Array of ${from[key].length} (got ${describe(out[key])})`);
  }

  /**
   * A forward-kinematics result in wasm memory for forward(q, out), holding the rest pose's:
   * computed in place, with no copy and no allocation per call (see ForwardBuffer). Free it with
   * dispose() when done.
   */
  forwardBuffer() {
    this[live];  // eslint-disable-line no-unused-expressions -- throws once disposed
    return this.forward(this.#rest, new this.#env.ForwardBuffer(token, this, this.#address, this.#forwardLayout));
  }

  /**
   * Forward kinematics: world positions and orientations (quaternions w, x, y, z) of every joint
   * and effector. `out` may be a forwardBuffer() (computed in place, the fastest), or a previous
   * result whose arrays are refilled; without it the result has fresh arrays.
   */
  forward(dofs, out) {
    this[live];  // eslint-disable-line no-unused-expressions -- throws once disposed
    const { ForwardBuffer } = this.#env;
    if (out instanceof ForwardBuffer) return out[computeForward](this, dofs);
    this.#scratch ??= this.forwardBuffer();
    const from = this.#scratch[computeForward](this, dofs);
    if (out === undefined) {
      const fresh = { jointNames: this.jointNames, effectorNames: this.effectorNames };
      for (const key of FORWARD_KEYS) fresh[key] = from[key].slice();
      return fresh;
    }
    this.#checkForwardArrays(out, from);
    for (const key of FORWARD_KEYS) out[key].set(from[key]);
    return out;
  }

  /** Frees the C++ skeleton now; the object is unusable afterwards. Safe to call twice. */
  dispose() {
    this.#scratch?.dispose();
    super.dispose();
  }

  /**
   * World position [x, y, z] of the centre of mass at `dofs`: the mass-weighted mean of the joints'
   * body centres (`joints[i].mass`, `joints[i].centerOfMass`). Throws when totalMass is 0.
   */
  centerOfMass(dofs) {
    const handle = this[live];
    const { enter, inputBase, read } = this.#env.rt;
    this.#writeDofs(dofs, 'dofs', inputBase(this.dofCount));
    return Array.from(read(enter(() => handle.centerOfMass()), 3));
  }

  /**
   * `dofs` clamped into every limit: each DOF into its box, then each ball joint's rotation into
   * its swing-twist cone and twist range (`joints[j].swingTwist`). Returns a new Float64Array.
   */
  clampToLimits(dofs) {
    const handle = this[live];
    const { enter, inputBase, read } = this.#env.rt;
    this.#writeDofs(dofs, 'dofs', inputBase(this.dofCount));
    return read(enter(() => handle.clampToLimits()), this.dofCount);
  }

  /** 6 x dofCount geometric Jacobian of an effector, row-major (rows: dx, dy, dz, wx, wy, wz). */
  jacobian(dofs, effector = 0) {
    const handle = this[live];
    const { enter, inputBase, read } = this.#env.rt;
    const index = this.effectorIndex(effector);
    this.#writeDofs(dofs, 'dofs', inputBase(this.dofCount));
    return read(enter(() => handle.jacobian(index)), 6 * this.dofCount);
  }

  /** A reusable, pre-validated target list for solve() (see TargetList). */
  targets(list) {
    this[live];  // eslint-disable-line no-unused-expressions -- throws once disposed
    const { rt, TargetList } = this.#env, { limits } = rt;
    if (Array.isArray(list) && list.length > limits.maxTargets)
      fail('targets', rt.tooLarge(`has ${list.length} targets`, limits.maxTargets, 'kMaxTargets'));
    return new TargetList(this, list);
  }

  /** A reusable, pre-validated constraint list for solve() (see ConstraintList). */
  constraints(list) {
    this[live];  // eslint-disable-line no-unused-expressions -- throws once disposed
    const { rt, ConstraintList } = this.#env, { limits } = rt;
    if (Array.isArray(list) && list.length > limits.maxConstraints)
      fail('constraints', rt.tooLarge(`has ${list.length} constraints`, limits.maxConstraints, 'kMaxConstraints'));
    return new ConstraintList(this, list);
  }

  // The number of constraints of a request's `constraints` (absent, an array or a ConstraintList).
  #constraintCount(constraints) {
    const { rt, ConstraintList } = this.#env, { limits } = rt;
    if (constraints === undefined) return 0;
    if (constraints instanceof ConstraintList) {
      if (constraints.skeleton !== this) fail('constraints', 'a ConstraintList made by another skeleton');
      return constraints.length;
    }
    if (!Array.isArray(constraints))
      fail('constraints', `expected an array of constraints or a ConstraintList (got ${describe(constraints)})`);
    if (constraints.length > limits.maxConstraints)
      fail('constraints', rt.tooLarge(`has ${constraints.length} constraints`, limits.maxConstraints, 'kMaxConstraints'));
    return constraints.length;
  }

  // A request's encoded constraints (validated unless they are a ConstraintList).
  #encodedConstraints(constraints, count) {
    const { ConstraintList, encodeConstraints } = this.#env;
    if (constraints instanceof ConstraintList) return constraints.records;
    return count === 0 ? null : encodeConstraints(this, constraints);
  }

  // The priorKind of a request's naturalness.prior (uploading a fitted prior first).
  #priorKind(prior) {
    const { c } = this.#env;
    if (prior === null) return c.priorKinds.none;
    if (prior === 'examples') return c.priorKinds.examples;
    this.#uploadPrior(prior);  // before the request: it uses the input buffer too
    return c.priorKinds.uploaded;
  }

  // The number of targets of a request's `targets` (an array or a TargetList of this skeleton).
  #targetCount(targets) {
    const { rt, TargetList } = this.#env, { limits } = rt;
    if (targets instanceof TargetList) {
      if (targets.skeleton !== this) fail('targets', 'a TargetList made by another skeleton');
      return targets.length;
    }
    if (!Array.isArray(targets)) fail('targets', `expected an array of targets or a TargetList (got ${describe(targets)})`);
    if (targets.length > limits.maxTargets)
      fail('targets', rt.tooLarge(`has ${targets.length} targets`, limits.maxTargets, 'kMaxTargets'));
    return targets.length;
  }

  /** Inverse kinematics; see the README for every option and result field. */
  solve(request) {
    const handle = this[live];
    const { rt: { m, enter, inputBase }, R, options, solveKeys, naturalnessKeys } = this.#env;
    const { TargetList, writeTarget, targetSize, readers } = this.#env;
    const n = this.dofCount;
    checkObject(request, 'options', solveKeys);
    const { targets } = request;
    const count = this.#targetCount(targets);
    const constraintCount = this.#constraintCount(request.constraints);
    const constraints = this.#encodedConstraints(request.constraints, constraintCount);
    const naturalness = request.naturalness === undefined ? NO_OPTIONS
      : checkObject(request.naturalness, 'options.naturalness', naturalnessKeys);
    const priorKind = this.#priorKind(optional(naturalness.prior, null));
    const initial = optional(request.initial, null), reference = optional(request.reference, null);
    const base = inputBase(R.size + options.size + targetSize * count + (initial ? n : 0) + (reference ? n : 0) +
      (constraints === null ? 0 : constraints.length));
    const f64 = m.HEAPF64;
    f64[base + R.targetCount] = count;
    f64[base + R.hasInitial] = initial ? 1 : 0;
    f64[base + R.hasReference] = reference ? 1 : 0;
    f64[base + R.priorKind] = priorKind;
    f64[base + R.constraintRecordCount] = constraintCount;
    options.write(request, naturalness === NO_OPTIONS ? NO_OPTIONS : { naturalness }, f64, base + R.size);
    let p = base + R.size + options.size;
    if (targets instanceof TargetList) copyInto(f64, p, targets.records);
    else for (let i = 0; i < count; ++i) writeTarget(this, targets[i], i, f64, p + targetSize * i);
    p += targetSize * count;
    if (initial) {
      this.#writeDofs(initial, 'initial', p);
      p += n;
    }
    if (reference) {
      this.#writeDofs(reference, 'options.reference', p);
      p += n;
    }
    if (constraints !== null) m.HEAPF64.set(constraints, p);
    const address = enter(() => handle.solve());
    return readers.readSolveResult(m.HEAPF64, address >> 3, n, count, request.history === true, constraintCount);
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
    const { m, enter, inputBase } = this.#env.rt;
    const base = inputBase(n + n * n);
    m.HEAPF64.set(prior.mean, base);
    m.HEAPF64.set(prior.whitening, base + n);
    const handle = this[live];
    enter(() => handle.setPrior());
    this.#uploadedPrior = prior;
  }

  /** Fits a Gaussian pose prior to example poses, for `naturalness.prior`. */
  fitPrior(poses, fitOptions = {}) {
    const handle = this[live];
    const { enter, inputBase, read } = this.#env.rt;
    checkObject(fitOptions, 'options', ['varianceFloor']);
    const varianceFloor = checkNumber(optional(fitOptions.varianceFloor, 0.05), 'options.varianceFloor');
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
    const handle = this[live];
    const { enter, inputBase } = this.#env.rt;
    this.#writeDofs(dofs, 'pose', inputBase(this.dofCount));
    return enter(() => handle.poseToJson());
  }

  /** Parses an `articulate-pose` JSON document into a DOF vector. */
  poseFromJSON(text) {
    const handle = this[live];
    const { rt } = this.#env;
    const length = rt.writeText(text, 'json');
    const { enter, read } = rt;
    return read(enter(() => handle.poseFromJson(length)), this.dofCount);
  }
}

/** The Skeleton class of one module instance: runtime `rt`, contract `c`, result `readers`. */
export function createSkeletonClass(rt, c, readers) {
  const env = createEnvironment(rt, c, readers);
  class Skeleton extends SkeletonBase {
    /** Internal: use Skeleton.preset() or Skeleton.fromJSON(). */
    constructor(key, handle) {
      super(key, env, handle);
    }

    /** Builds a preset: 'two-link' {l1, l2}, 'lamp' {l0, l1, l2, p0}, 'arm7', 'humanoid' {height, mass}. */
    static preset(name, presetOptions = {}) {
      return new Skeleton(token, presetHandle(rt, name, presetOptions));
    }

    /** Parses an `articulate-skeleton` JSON document (docs/file-format.md). */
    static fromJSON(text) {
      const length = rt.writeText(text, 'json');
      return new Skeleton(token, rt.enter(() => rt.m.SkeletonHandle.fromJson(length)));
    }
  }
  return { Skeleton };
}
