// The Panda chain in modified DH form, for the peers that build their own kinematic model. Joint i:
// RotX(alpha[i]) TransX(a[i]) TransZ(d[i]) then a rotation q_i about the new local z; the flange is
// TransZ(FLANGE_D) after joint 7. Each peer's forward kinematics is checked against Articulate's
// 'arm7' preset before it is timed.

/** Link lengths a_{i-1}, meters. */
export const A = [0, 0, 0, 0.0825, -0.0825, 0, 0.088];
/** Link offsets d_i, meters. */
export const D = [0.333, 0, 0.316, 0, 0.384, 0, 0];
/** Link twists alpha_{i-1}, radians. */
export const ALPHA = [0, -Math.PI / 2, Math.PI / 2, Math.PI / 2, -Math.PI / 2, Math.PI / 2, Math.PI / 2];
/** Flange offset along joint 7's z, meters. */
export const FLANGE_D = 0.107;
/** Joint limits, radians. */
export const LOWER = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973];
export const UPPER = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973];
/** Mid-limit start pose (Articulate's rest pose of 'arm7'). */
export const MID = LOWER.map((lo, i) => 0.5 * (lo + UPPER[i]));

/**
 * The fixed part of joint i as a translation + rotation about x:
 * RotX(alpha) TransX(a) TransZ(d) = Trans(a, -sin(alpha) d, cos(alpha) d) RotX(alpha).
 */
export function jointOffset(i) {
  const s = Math.sin(ALPHA[i]), c = Math.cos(ALPHA[i]);
  return { position: [A[i], -s * D[i], c * D[i]], alpha: ALPHA[i] };
}

/** Maps an angle (any branch) to the 2-pi window centered on joint i's limits, for limit checks. */
export function wrapToLimits(i, angle) {
  const center = 0.5 * (LOWER[i] + UPPER[i]);
  const twoPi = 2 * Math.PI;
  return center + ((((angle - center + Math.PI) % twoPi) + twoPi) % twoPi) - Math.PI;
}

/** True when every joint is within its limits, allowing `slack` radians (float32 peers round limits). */
export function withinLimits(q, slack = 0) {
  for (let i = 0; i < 7; i++) if (q[i] < LOWER[i] - slack || q[i] > UPPER[i] + slack) return false;
  return true;
}
