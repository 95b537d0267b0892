// camera3d.mjs — an orbit camera with a pinhole (perspective) projection for the 3D scenes:
// world points (meters, y up) -> CSS pixels of the canvas and back. The camera circles `center`
// at `distance`; yaw turns it about the vertical axis (yaw 0 looks along -z, i.e. from +z at the
// front of a figure facing +z), pitch raises it above the horizon. Knows nothing about Articulate.

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const normalize = (a) => {
  const n = Math.hypot(a[0], a[1], a[2]) || 1;
  return [a[0] / n, a[1] / n, a[2] / n];
};

/** Pitch stays inside these radians so the camera never flips over the pole or looks from below. */
export const PITCH_MIN = -0.15;
export const PITCH_MAX = 1.45;

/**
 * Creates a camera. `fov` is the vertical field of view of the shorter canvas side (radians);
 * `near` (meters) is the clip distance used by clipSegment().
 */
export function createCamera({ center = [0, 0.9, 0], distance = 4, yaw = 0.6, pitch = 0.22, fov = 0.62, near = 0.05 } = {}) {
  const cam = {
    center: [...center],
    distance,
    yaw,
    pitch,
    fov,
    near,
    width: 1,  // CSS pixels of the canvas
    height: 1,
    eye: [0, 0, 0],
    forward: [0, 0, -1],  // unit viewing direction
    right: [1, 0, 0],
    up: [0, 1, 0],
    focal: 1,  // CSS pixels per unit of (lateral offset / depth)
    /** Recomputes the basis after changing yaw, pitch, distance, center or the canvas size. */
    update(width = cam.width, height = cam.height) {
      cam.width = width;
      cam.height = height;
      cam.pitch = Math.min(PITCH_MAX, Math.max(PITCH_MIN, cam.pitch));
      const cp = Math.cos(cam.pitch);
      const offset = [Math.sin(cam.yaw) * cp, Math.sin(cam.pitch), Math.cos(cam.yaw) * cp];
      cam.eye = cam.center.map((c, i) => c + cam.distance * offset[i]);
      cam.forward = normalize(sub(cam.center, cam.eye));
      cam.right = normalize(cross(cam.forward, [0, 1, 0]));
      cam.up = cross(cam.right, cam.forward);
      cam.focal = Math.min(width, height) / 2 / Math.tan(cam.fov / 2);
      return cam;
    },
    /** World point -> camera coordinates [x right, y up, depth along forward] (meters). */
    toCamera(p) {
      const d = sub(p, cam.eye);
      return [dot(d, cam.right), dot(d, cam.up), dot(d, cam.forward)];
    },
    /** World point -> [px, py, depth]: CSS pixel within the canvas and the depth in meters. */
    project(p) {
      const [x, y, z] = cam.toCamera(p);
      const k = cam.focal / Math.max(z, 1e-9);
      return [cam.width / 2 + x * k, cam.height / 2 - y * k, z];
    },
    /** CSS pixels per meter at `depth` (for perspective-correct sizes). */
    pixelsPerMeter(depth) {
      return cam.focal / Math.max(depth, 1e-9);
    },
    /** Unit direction of the ray through CSS pixel (px, py). */
    ray(px, py) {
      const a = (px - cam.width / 2) / cam.focal, b = -(py - cam.height / 2) / cam.focal;
      return normalize([0, 1, 2].map((i) => cam.forward[i] + a * cam.right[i] + b * cam.up[i]));
    },
    /**
     * The point under CSS pixel (px, py) on the plane through `anchor` parallel to the view plane
     * (normal = forward), so dragging keeps the point at the anchor's depth.
     */
    unprojectOnViewPlane(px, py, anchor) {
      const dir = cam.ray(px, py);
      const t = dot(sub(anchor, cam.eye), cam.forward) / dot(dir, cam.forward);
      return cam.eye.map((e, i) => e + t * dir[i]);
    },
    /**
     * The part of segment a-b in front of the near plane as two [px, py, depth] points, or null
     * when it is wholly behind (lines through the camera would otherwise wrap around the screen).
     */
    clipSegment(a, b) {
      let ca = cam.toCamera(a), cb = cam.toCamera(b);
      if (ca[2] < cam.near && cb[2] < cam.near) return null;
      const cut = (p, q) => {
        const t = (cam.near - p[2]) / (q[2] - p[2]);
        return p.map((v, i) => v + t * (q[i] - v));
      };
      if (ca[2] < cam.near) ca = cut(ca, cb);
      else if (cb[2] < cam.near) cb = cut(cb, ca);
      const screen = ([x, y, z]) => [cam.width / 2 + (x * cam.focal) / z, cam.height / 2 - (y * cam.focal) / z, z];
      return [screen(ca), screen(cb)];
    },
    /** Snapshot for the test hook. */
    state() {
      return {
        yaw: cam.yaw, pitch: cam.pitch, distance: cam.distance, center: [...cam.center], eye: [...cam.eye],
        forward: [...cam.forward], right: [...cam.right], up: [...cam.up], fov: cam.fov,
      };
    },
  };
  return cam.update();
}

/**
 * A view of `cam` for a world whose up axis is +z (robot arms, URDF): world (x, y, z) is shown
 * as the camera's (x, z, -y). Projects and unprojects world points, and reports the camera's
 * forward / right / up directions in world coordinates. With zUp false it is `cam` itself.
 */
export function worldCamera(cam, zUp) {
  if (!zUp) return cam;
  const toView = ([x, y, z]) => [x, z, -y];
  const toWorld = ([a, b, c]) => [a, -c, b];
  return {
    get near() { return cam.near; },
    get width() { return cam.width; },
    get height() { return cam.height; },
    get forward() { return toWorld(cam.forward); },
    get right() { return toWorld(cam.right); },
    get up() { return toWorld(cam.up); },
    project: (p) => cam.project(toView(p)),
    pixelsPerMeter: (depth) => cam.pixelsPerMeter(depth),
    unprojectOnViewPlane: (px, py, anchor) => toWorld(cam.unprojectOnViewPlane(px, py, toView(anchor))),
    toView,
  };
}
