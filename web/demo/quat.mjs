// quat.mjs — unit quaternions [w, x, y, z] (Articulate's order) for the 3D scenes' orientation
// gizmo: products, axis-angle, rotating vectors, the frame axes. Knows nothing about Articulate.

export function multiply([aw, ax, ay, az], [bw, bx, by, bz]) {
  return [
    aw * bw - ax * bx - ay * by - az * bz,
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
  ];
}

/** Rotation by `angle` radians about the unit `axis`. */
export function fromAxisAngle(axis, angle) {
  const n = Math.hypot(...axis) || 1, s = Math.sin(angle / 2) / n;
  return [Math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s];
}

export function normalize(q) {
  const n = Math.hypot(...q) || 1;
  return q.map((v) => v / n);
}

/** v rotated by q. */
export function rotate(q, v) {
  const [w, x, y, z] = multiply(multiply(q, [0, ...v]), [q[0], -q[1], -q[2], -q[3]]);
  return [x, y, z].map((c) => c + 0 * w);
}

/** The frame's x, y and z axes in world coordinates. */
export const axes = (q) => [rotate(q, [1, 0, 0]), rotate(q, [0, 1, 0]), rotate(q, [0, 0, 1])];

/** Angle between two orientations, radians in [0, pi]. */
export const angleBetween = (a, b) => 2 * Math.acos(Math.min(1, Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])));
