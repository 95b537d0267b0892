// targets.mjs — encoding of IK targets into the wire target record (layout from the contract),
// and TargetList: a reusable, pre-validated list whose positions, orientations and look-at points can be updated
// in place each frame and passed to solve() without re-validation or allocation.
import { checkNumber, checkNumbers, checkObject, describe, fail, isNumberList, optional } from './checks.mjs';

const TARGET_KEYS = ['effector', 'position', 'weight', 'orientation', 'orientationWeight', 'lookAt', 'axis', 'lookAtWeight'];
const COM_TARGET_KEYS = ['centerOfMass', 'up', 'weight'];
const FIELD_MEMBERS = [...new Set([...TARGET_KEYS, ...COM_TARGET_KEYS])];

const CACHED_FIELD_NAMES = 64;

function makeFieldNames(i) {
  const target = `targets[${i}]`;
  return Object.freeze(Object.fromEntries([['target', target], ...FIELD_MEMBERS.map((m) => [m, `${target}.${m}`])]));
}

// The field names of target i for error messages: `target` ("targets[i]") and one per member
// ("targets[i].position", ...). Kept for the first indices: building them on every solve cost
// ~90 ns per target, more than the checks themselves.
const fieldNames = [];
function fieldsOf(i) {
  if (i >= CACHED_FIELD_NAMES) return makeFieldNames(i);
  return (fieldNames[i] ??= makeFieldNames(i));
}

/** Encoders of target records for the contract `c`. */
export function createTargetCodec(c) {
  const T = c.records.target, D = c.targetDefaults;

  function writePosition(position, field, dimension, f64, p) {
    checkNumbers(position, field, dimension === 2 ? [2, 3] : [3]);
    f64[p + T.positionX] = position[0];
    f64[p + T.positionY] = position[1];
    f64[p + T.positionZ] = position.length === 3 ? position[2] : 0;
  }

  function writeOrientation(orientation, field, dimension, f64, p) {
    if (typeof orientation === 'number' && dimension === 2) {
      // A 2D orientation is an angle about z: the quaternion (cos a/2, 0, 0, sin a/2).
      f64[p + T.orientationW] = Math.cos(orientation / 2);
      f64[p + T.orientationX] = f64[p + T.orientationY] = 0;
      f64[p + T.orientationZ] = Math.sin(orientation / 2);
      return;
    }
    if (!isNumberList(orientation))
      fail(field, `expected a quaternion [w, x, y, z]${dimension === 2 ? ' or an angle' : ''} (got ${describe(orientation)})`);
    checkNumbers(orientation, field, [4]);
    f64[p + T.orientationW] = orientation[0];
    f64[p + T.orientationX] = orientation[1];
    f64[p + T.orientationY] = orientation[2];
    f64[p + T.orientationZ] = orientation[3];
  }

  const { writeLookAt, writeLookAtTarget } = createLookAtWriters(T, D);
  const writeComTarget = createComWriter(c, T, writePosition, writeLookAtTarget);

  /** Validates target `i` of `skeleton` and writes its record at f64[p]. */
  function writeTarget(skeleton, target, i, f64, p) {
    const f = fieldsOf(i);
    if (target !== null && typeof target === 'object' && 'centerOfMass' in target)
      return writeComTarget(skeleton, target, f, f64, p);
    checkObject(target, f.target, TARGET_KEYS);
    f64[p + T.centerOfMass] = 0;
    [f64[p + T.upX], f64[p + T.upY], f64[p + T.upZ]] = c.targetDefaults.up;
    f64[p + T.effector] = skeleton.effectorIndex(target.effector, f.effector);
    const { position, orientation } = target;
    if (position === undefined && orientation === undefined && target.lookAt === undefined)
      fail(f.target, 'needs a position, an orientation or a lookAt point');
    f64[p + T.constrainPosition] = position === undefined ? 0 : 1;
    if (position === undefined) f64[p + T.positionX] = f64[p + T.positionY] = f64[p + T.positionZ] = 0;
    else writePosition(position, f.position, skeleton.dimension, f64, p);
    f64[p + T.weight] = checkNumber(optional(target.weight, D.weight), f.weight);
    f64[p + T.constrainOrientation] = orientation === undefined ? 0 : 1;
    if (orientation === undefined) {
      f64[p + T.orientationW] = 1;
      f64[p + T.orientationX] = f64[p + T.orientationY] = f64[p + T.orientationZ] = 0;
    } else {
      writeOrientation(orientation, f.orientation, skeleton.dimension, f64, p);
    }
    f64[p + T.orientationWeight] = checkNumber(optional(target.orientationWeight, D.orientationWeight), f.orientationWeight);
    writeLookAtTarget(skeleton, target, f, f64, p);
  }

  /** Targets of one skeleton, validated once; update them in place and pass the list to solve(). */
  class TargetList {
    #skeleton;
    #records;

    constructor(skeleton, targets) {
      if (!Array.isArray(targets)) fail('targets', `expected an array of targets (got ${describe(targets)})`);
      this.#skeleton = skeleton;
      this.#records = new Float64Array(T.size * targets.length);
      targets.forEach((target, i) => writeTarget(skeleton, target, i, this.#records, T.size * i));
      this.length = targets.length;
      Object.freeze(this);
    }

    /** The skeleton the list was made for. */
    get skeleton() {
      return this.#skeleton;
    }

    /** The encoded records (internal: read by solve()). */
    get records() {
      return this.#records;
    }

    #check(i, what) {
      if (!Number.isInteger(i) || i < 0 || i >= this.length)
        fail('index', `expected a target index in [0, ${this.length - 1}] (got ${describe(i)})`);
      if (this.#records[T.size * i + what] === 0) fail(fieldsOf(i).target, 'was made without this constraint');
    }

    /** Moves target `i` to `position` (2 or 3 numbers for 2D skeletons, 3 for 3D). */
    setPosition(i, position) {
      this.#check(i, T.constrainPosition);
      writePosition(position, fieldsOf(i).position, this.#skeleton.dimension, this.#records, T.size * i);
      return this;
    }

    /** Turns target `i` to `orientation` (a quaternion [w, x, y, z], or an angle in 2D). */
    setOrientation(i, orientation) {
      this.#check(i, T.constrainOrientation);
      writeOrientation(orientation, fieldsOf(i).orientation, this.#skeleton.dimension, this.#records, T.size * i);
      return this;
    }

    /** Moves the point look-at target `i` looks at (2 or 3 numbers for 2D skeletons, 3 for 3D). */
    setLookAt(i, point) {
      this.#check(i, T.constrainLookAt);
      writeLookAt(point, fieldsOf(i).lookAt, this.#skeleton.dimension, this.#records, T.size * i);
      return this;
    }
  }

  return { writeTarget, TargetList, targetSize: T.size };
}

/** The writer of centre-of-mass targets for the contract `c` (record layout `T`). */
function createComWriter(c, T, writePosition, writeLookAtTarget) {
  // A centre-of-mass target { centerOfMass, up?, weight? }: its ground projection at that point's.
  // `f`: the target's field names (fieldsOf()).
  function writeComTarget(skeleton, target, f, f64, p) {
    checkObject(target, f.target, COM_TARGET_KEYS);
    f64[p + T.centerOfMass] = f64[p + T.constrainPosition] = 1;
    f64[p + T.effector] = f64[p + T.constrainOrientation] = 0;
    writePosition(target.centerOfMass, f.centerOfMass, skeleton.dimension, f64, p);
    // The core checks finiteness too, but names its field `position`.
    Array.from(target.centerOfMass).forEach((v, k) => Number.isFinite(v) || fail(`${f.centerOfMass}[${k}]`, `must be finite (got ${v})`));
    const up = optional(target.up, c.targetDefaults.up);
    checkNumbers(up, f.up, [3]);
    [f64[p + T.upX], f64[p + T.upY], f64[p + T.upZ]] = up;
    f64[p + T.weight] = checkNumber(optional(target.weight, c.targetDefaults.weight), f.weight);
    f64[p + T.orientationW] = 1;
    f64[p + T.orientationWeight] = c.targetDefaults.orientationWeight;
    f64[p + T.orientationX] = f64[p + T.orientationY] = f64[p + T.orientationZ] = 0;
    writeLookAtTarget(skeleton, {}, f, f64, p);  // no look-at: the fields at their defaults
  }
  return writeComTarget;
}

/** Writers of the look-at fields of the target record layout `T` (defaults `D`: the contract's). */
function createLookAtWriters(T, D) {
  // The JS names (`lookAt`, `axis`) differ from the core's, so finiteness is checked here.
  function checkFinite(values, field) {
    for (let i = 0; i < values.length; ++i)
      if (!Number.isFinite(values[i])) fail(`${field}[${i}]`, `must be finite (got ${values[i]})`);
  }

  function writeLookAt(point, field, dimension, f64, p) {
    checkNumbers(point, field, dimension === 2 ? [2, 3] : [3]);
    checkFinite(point, field);
    f64[p + T.lookAtX] = point[0];
    f64[p + T.lookAtY] = point[1];
    f64[p + T.lookAtZ] = point.length === 3 ? point[2] : 0;
  }

  // The look-at axis in the effector frame (default +z, as IkTarget::lookAtAxis); any non-zero length.
  function writeLookAtAxis(axis, field, dimension, f64, p) {
    checkNumbers(axis, field, [3]);
    checkFinite(axis, field);
    if (Math.hypot(axis[0], axis[1], dimension === 2 ? 0 : axis[2]) === 0)
      fail(field, dimension === 2 ? 'must have a non-zero x-y part in a 2D skeleton' : 'must not be the zero vector');
    f64[p + T.lookAtAxisX] = axis[0];
    f64[p + T.lookAtAxisY] = axis[1];
    f64[p + T.lookAtAxisZ] = axis[2];
  }

  // `f`: the target's field names (fieldsOf()).
  function writeLookAtTarget(skeleton, target, f, f64, p) {
    const { lookAt } = target;
    f64[p + T.constrainLookAt] = lookAt === undefined ? 0 : 1;
    if (lookAt === undefined) {
      if (target.axis !== undefined) fail(f.axis, 'is only meaningful with lookAt');
      f64[p + T.lookAtX] = f64[p + T.lookAtY] = f64[p + T.lookAtZ] = 0;
      f64[p + T.lookAtAxisX] = f64[p + T.lookAtAxisY] = 0;
      f64[p + T.lookAtAxisZ] = 1;
    } else {
      writeLookAt(lookAt, f.lookAt, skeleton.dimension, f64, p);
      writeLookAtAxis(optional(target.axis, [0, 0, 1]), f.axis, skeleton.dimension, f64, p);
    }
    f64[p + T.lookAtWeight] = checkNumber(optional(target.lookAtWeight, D.lookAtWeight), f.lookAtWeight);
  }
  return { writeLookAt, writeLookAtTarget };
}
