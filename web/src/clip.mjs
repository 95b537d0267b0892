// clip.mjs — the Clip class: built-in and JSON keyframe clips, sampled by time.
import { checkNumber, describe, fail } from './checks.mjs';
import { Handle, live, token } from './runtime.mjs';

/** The Clip class of runtime `rt`; `Skeleton` is the class clips are made for. */
export function createClipClass(rt, Skeleton) {
  const { m, enter, read } = rt;

  // The C++ handle of a live Skeleton of this module instance.
  function skeletonHandle(skeleton) {
    if (!(skeleton instanceof Skeleton)) fail('skeleton', `expected a Skeleton (got ${describe(skeleton)})`);
    return skeleton[live];
  }

  class Clip extends Handle {
    /** Internal: use Clip.preset() or Clip.fromJSON(). */
    constructor(key, handle) {
      if (key !== token) fail('Clip', 'use Clip.preset() or Clip.fromJSON()');
      super(rt, handle, 'clip');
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
      const length = rt.writeText(name, 'clip');
      return new Clip(token, enter(() => m.ClipHandle.fromPreset(length, owner)));
    }

    /** Parses an `articulate-clip` JSON document for `skeleton`. */
    static fromJSON(text, skeleton) {
      const owner = skeletonHandle(skeleton);
      const length = rt.writeText(text, 'json');
      return new Clip(token, enter(() => m.ClipHandle.fromJson(length, owner)));
    }

    /** Every key: [{time, values: Float64Array}], in time order. */
    get keys() {
      const handle = this[live];
      const count = this.keyCount, n = this.dofCount;
      const out = read(enter(() => handle.keys()), count + count * n);
      return Array.from({ length: count }, (_, k) => ({
        time: out[k], values: out.slice(count + k * n, count + (k + 1) * n),
      }));
    }

    /** The pose at time `t` seconds (clamped, or wrapped for a loop). */
    sample(t) {
      const handle = this[live];
      checkNumber(t, 't');
      return read(enter(() => handle.sample(t)), this.dofCount);
    }

    /** The clip as an `articulate-clip` JSON document. */
    toJSON() {
      const handle = this[live];
      return enter(() => handle.toJson());
    }
  }

  return Clip;
}
