// forward.mjs — ForwardBuffer: a forward-kinematics result that lives in wasm linear memory, so
// skeleton.forward(q, out) writes it in place: no copy out of wasm, no allocation, no embind
// dispatch (plain wasm exports, bindings/module_bindings.cpp). Its arrays are views of the
// buffer laid out by the bindings (wire.h ARTICULATE_WIRE_FORWARD_SECTIONS); quaternions are
// computed from the rotation matrices the first time they are read after each forward().
import { checkNumbers, fail } from './checks.mjs';
import { Handle, live, token } from './runtime.mjs';

/** Key of a ForwardBuffer's update method, for skeleton.mjs. */
export const computeForward = Symbol('articulate.computeForward');

/** The ForwardBuffer class of the runtime `rt`. */
export function createForwardClass(rt) {
  const { m, inputBase } = rt;

  /** Heap-backed result of skeleton.forward(); make one with skeleton.forwardBuffer(). */
  class ForwardBuffer extends Handle {
    #skeleton;
    #skeletonAddress;
    #layout;
    #address;
    #heap = null;  // the HEAPF64 the views were made on: memory growth replaces it
    #views = null;
    #orientationsStale = true;

    /** Internal: use skeleton.forwardBuffer(). */
    constructor(key, skeleton, skeletonAddress, layout) {
      if (key !== token) fail('ForwardBuffer', 'use skeleton.forwardBuffer()');
      const buffer = new m.DoubleBuffer(layout.size);
      super(rt, buffer, 'forwardBuffer');
      this.#skeleton = skeleton;
      this.#skeletonAddress = skeletonAddress;
      this.#layout = layout;
      this.#address = buffer.address();
      this.jointNames = skeleton.jointNames;
      this.effectorNames = skeleton.effectorNames;
      Object.freeze(this);
    }

    // The views of every section, rebuilt after memory growth; throws once disposed.
    #sections() {
      if (this.#heap === m.HEAPF64) return this.#views;
      this[live];  // eslint-disable-line no-unused-expressions -- throws once disposed
      const heap = m.HEAPF64, base = this.#address >> 3, views = {};
      for (const [name, section] of Object.entries(this.#layout))
        if (name !== 'size') views[name] = heap.subarray(base + section[0], base + section[0] + section[1]);
      this.#heap = heap;
      this.#views = views;
      return views;
    }

    /** The skeleton this result belongs to. */
    get skeleton() {
      return this.#skeleton;
    }

    /** The DOFs of the last forward(); `forward(out.dofs, out)` recomputes in place. */
    get dofs() {
      return this.#sections().dofs;
    }

    /** World position (x, y, z) of every joint. */
    get joints() {
      return this.#sections().joints;
    }

    /** World position (x, y, z) of every effector. */
    get effectors() {
      return this.#sections().effectors;
    }

    /** World rotation of every joint, 3 x 3 column-major (the frame's x, y and z axes). */
    get jointRotations() {
      return this.#sections().jointRotations;
    }

    /** World rotation of every effector, 3 x 3 column-major. */
    get effectorRotations() {
      return this.#sections().effectorRotations;
    }

    /** World orientation (quaternion w, x, y, z) of every joint, computed on first read. */
    get jointOrientations() {
      return this.#orientations().jointOrientations;
    }

    /** World orientation (quaternion w, x, y, z) of every effector, computed on first read. */
    get effectorOrientations() {
      return this.#orientations().effectorOrientations;
    }

    // The views, with the quaternions brought up to date with the rotations.
    #orientations() {
      const views = this.#sections();
      if (this.#orientationsStale) {
        const { jointRotations, jointOrientations } = this.#layout;
        const count = this.#skeleton.jointNames.length + this.#skeleton.effectorNames.length;
        m._articulate_quaternions(this.#address + 8 * jointRotations[0], count, this.#address + 8 * jointOrientations[0]);
        this.#orientationsStale = false;
      }
      return views;
    }

    /** Internal (skeleton.forward()): forward kinematics of `dofs` for `skeleton` into this result. */
    [computeForward](skeleton, dofs) {
      if (skeleton !== this.#skeleton) fail('out', 'a ForwardBuffer made by another skeleton');
      const own = this.#sections().dofs;
      let address = this.#address + 8 * this.#layout.dofs[0];
      if (dofs !== own) {
        // Through the input buffer: a bad pose leaves this result unchanged. A Float64Array of
        // the right length holds numbers only: the C++ side checks that they are finite.
        const n = own.length;
        if (!(dofs instanceof Float64Array) || dofs.length !== n) checkNumbers(dofs, 'dofs', [n]);
        const base = inputBase(n), heap = m.HEAPF64;
        for (let k = 0; k < n; ++k) heap[base + k] = dofs[k];
        address = base << 3;
      }
      // Reports an Error by its result, so no wasm stack to restore (no rt.enter()).
      const error = m._articulate_forward(this.#skeletonAddress, address, this.#address, this.#layout.size);
      if (error !== 0) throw new Error(m.UTF8ToString(error));
      this.#orientationsStale = true;
      return this;
    }

    /** Frees the buffer now; the result is unusable afterwards. Safe to call twice. */
    dispose() {
      super.dispose();
      this.#heap = this.#views = null;
    }
  }
  return ForwardBuffer;
}
