// keys.mjs — keyboard helpers shared by the scenes: arrow keys move the selected target
// (Shift: ten times the step), and the camera keys of the 3D scenes. Knows nothing about Articulate.

/** The [dx, dy] (world units, y up) an arrow key asks for, or null for any other key. */
export function arrowStep(e, step) {
  const k = e.shiftKey ? 10 * step : step;
  switch (e.key) {
    case 'ArrowLeft': return [-k, 0];
    case 'ArrowRight': return [k, 0];
    case 'ArrowUp': return [0, k];
    case 'ArrowDown': return [0, -k];
    default: return null;
  }
}

/**
 * Orbit / zoom keys of a 3D camera: a / d yaw, w / s pitch, + / - zoom. Returns true when the key
 * changed the camera.
 */
export function cameraKey(e, cam) {
  const k = e.shiftKey ? 0.25 : 0.06;
  switch (e.key.toLowerCase()) {
    case 'a': cam.yaw += k; break;
    case 'd': cam.yaw -= k; break;
    case 'w': cam.pitch += k; break;
    case 's': cam.pitch -= k; break;
    case '+': case '=': cam.distance = Math.max(0.5, cam.distance / 1.1); break;
    case '-': case '_': cam.distance = Math.min(20, cam.distance * 1.1); break;
    default: return false;
  }
  cam.update();
  return true;
}

/** Next index when Tab (or Shift+Tab) cycles through `count` items; null when it leaves the list. */
export function cycle(e, index, count) {
  if (e.key !== 'Tab' || count < 2) return null;
  const next = index + (e.shiftKey ? -1 : 1);
  return next < 0 || next >= count ? null : next;
}
