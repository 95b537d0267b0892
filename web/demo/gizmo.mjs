// gizmo.mjs — the tool-target gizmo of the 3D arm scenes (arm7, robot): drag its centre to move
// the target in the view plane, its ring to turn the target about the view direction.
import { fromAxisAngle, multiply, normalize } from './quat.mjs';

/**
 * Gizmo input on the scene state `stateOf()` returns ({target, orientation, useOrientation,
 * dirty}), seen through camera `cam`, with a ring of `ring` CSS pixels: 'move' (centre) or
 * 'rotate' (ring) drags.
 */
export function createGizmo(stateOf, cam, ring) {
  let grab = null;
  return {
    pick(px, py) {
      const s = stateOf();
      const [cx, cy, depth] = cam.project(s.target);
      if (depth < cam.near) return null;
      const d = Math.hypot(px - cx, py - cy);
      return d < 14 ? 'move' : Math.abs(d - ring) < 9 && s.useOrientation ? 'rotate' : null;
    },
    start(kind, px, py) {
      const s = stateOf();
      const [cx, cy] = cam.project(s.target);
      grab = { kind, anchor: [...s.target], angle: Math.atan2(py - cy, px - cx) };
    },
    drag(px, py) {
      const s = stateOf();
      if (grab.kind === 'move') {
        s.target = cam.unprojectOnViewPlane(px, py, grab.anchor);
      } else {
        const [cx, cy] = cam.project(s.target);
        const a = Math.atan2(py - cy, px - cx);
        this.turn(cam.forward, a - grab.angle);
        grab.angle = a;
      }
      s.dirty = true;
    },
    end() {
      grab = null;
    },
    /** Turns the target orientation by `angle` radians about the world `axis`. */
    turn(axis, angle) {
      const s = stateOf();
      s.orientation = normalize(multiply(fromAxisAngle(axis, angle), s.orientation));
      s.dirty = true;
    },
    active: () => grab?.kind ?? null,
  };
}

/** Fraction of DOF `i`'s range to its nearer limit (0 at a limit, 0.5 mid-range); 0.5 when unbounded. */
export function limitFraction(lower, upper, dofs, i) {
  const lo = lower[i], hi = upper[i];
  if (!Number.isFinite(lo) || !Number.isFinite(hi) || hi <= lo) return 0.5;
  return Math.min(dofs[i] - lo, hi - dofs[i]) / (hi - lo);
}
