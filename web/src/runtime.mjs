// runtime.mjs — the per-instance plumbing every part of the API shares: guarded calls into wasm,
// the exchange buffers (bindings/exchange.h), text transfer, and the handle base class that owns
// one C++ object and frees it on dispose() or, as a safety net, when collected.
import { describe, fail } from './checks.mjs';

/** Key of a handle's live C++ object, for the modules of this package only. */
export const live = Symbol('articulate.live');
/** Proves a constructor call comes from this package's factories. */
export const token = Symbol('articulate.internal');

/** The runtime of one module instance `m`, with the contract's `limits`. */
export function createRuntime(m, limits) {
  const { stackSave, stackRestore } = m;

  // Runs `thunk` (a call into wasm); restores the wasm stack pointer if it throws, which
  // Emscripten does not do (each thrown error would otherwise leak shadow stack).
  function enter(thunk) {
    const sp = stackSave();
    try {
      return thunk();
    } catch (e) {
      stackRestore(sp);
      throw e;
    }
  }

  // The HEAPF64 index of an input buffer of at least `count` doubles. Read m.HEAPF64 afterwards:
  // memory growth replaces the view.
  let inputAddress = 0, inputCapacity = 0;
  function inputBase(count) {
    if (count > inputCapacity) {
      inputAddress = enter(() => m.reserveInput(count));
      inputCapacity = count;
    }
    return inputAddress >> 3;
  }

  const tooLarge = (what, limit, name) => `${what}, more than the ${limit} allowed (articulate::limits::${name})`;
  const encoder = new TextEncoder();
  // The UTF-8 bytes of `text`; an oversized document is rejected before it is encoded (UTF-8
  // takes at least one byte per UTF-16 unit).
  function encode(text, field) {
    if (typeof text !== 'string') fail(field, `expected a string (got ${describe(text)})`);
    if (text.length > limits.maxJsonBytes)
      fail(field, tooLarge(`document is at least ${text.length} bytes`, limits.maxJsonBytes, 'kMaxJsonBytes'));
    const bytes = encoder.encode(text);
    if (bytes.length > limits.maxJsonBytes)
      fail(field, tooLarge(`document is ${bytes.length} bytes`, limits.maxJsonBytes, 'kMaxJsonBytes'));
    return bytes;
  }
  // Copies byte arrays into the text buffer, back to back; returns their total length.
  function writeBytes(...parts) {
    const length = parts.reduce((sum, bytes) => sum + bytes.length, 0);
    const address = enter(() => m.reserveText(length));
    let offset = address;
    for (const bytes of parts) {
      m.HEAPU8.set(bytes, offset);
      offset += bytes.length;
    }
    return length;
  }
  const writeText = (text, field) => writeBytes(encode(text, field));
  const read = (address, count) => m.HEAPF64.slice(address >> 3, (address >> 3) + count);

  // A wrapper collected without dispose() frees its C++ object. The registry holds the handle
  // (not the wrapper), so the handle lives exactly as long as its wrapper.
  const registry = new FinalizationRegistry((handle) => {
    if (!handle.isDeleted()) handle.delete();
  });

  return { m, enter, inputBase, encode, writeBytes, writeText, read, tooLarge, limits, registry };
}

/** Base of Skeleton and Clip: owns one C++ handle of the runtime `rt`. */
export class Handle {
  #handle;
  #kind;
  #registry;

  constructor(rt, handle, kind) {
    this.#handle = handle;
    this.#kind = kind;
    this.#registry = rt.registry;
    rt.registry.register(this, handle, this);
  }

  /** The live C++ handle; throws once disposed. */
  get [live]() {
    if (this.#handle === null) fail(this.#kind, 'used after dispose()');
    return this.#handle;
  }

  /** True once dispose() has freed the C++ object. */
  get disposed() {
    return this.#handle === null;
  }

  /** Frees the C++ object now; the object is unusable afterwards. Safe to call twice. */
  dispose() {
    if (this.#handle === null) return;
    this.#registry.unregister(this);
    this.#handle.delete();
    this.#handle = null;
  }
}
