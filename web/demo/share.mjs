// share.mjs — undo / redo of scene snapshots, the scene state in the URL (#scene&s=...), and the
// "Share and export" box: copy a link, copy / paste pose JSON, export JSON files, load a
// skeleton JSON file. Scenes provide snapshot() / restore(snap) and, with a skeleton,
// getPose() / setPose(dofs); main.mjs wires the rest.

/** Encodes a snapshot for the URL hash (JSON, percent-encoded). */
export const encodeState = (snap) => encodeURIComponent(JSON.stringify(snap));
/** The scene name and snapshot of a hash like "#lamp&s=...", or {name: '', snap: null}. */
export function parseHash(hash) {
  const [name, ...rest] = hash.replace(/^#/, '').split('&');
  const param = rest.find((p) => p.startsWith('s='));
  if (!param) return { name, snap: null };
  try {
    return { name, snap: JSON.parse(decodeURIComponent(param.slice(2))) };
  } catch (e) {
    return { name, snap: null, error: `URL state: ${e.message}` };
  }
}

/** Undo and redo stacks of JSON snapshots; push() ignores a snapshot equal to the current one. */
export function createHistory(limit = 100) {
  const done = [], undone = [];
  return {
    reset(snap) {
      done.length = 0;
      undone.length = 0;
      done.push(JSON.stringify(snap));
    },
    push(snap) {
      const text = JSON.stringify(snap);
      if (done[done.length - 1] === text) return false;
      done.push(text);
      if (done.length > limit) done.shift();
      undone.length = 0;
      return true;
    },
    /** The snapshot to restore, or null when there is nothing to undo. */
    undo() {
      if (done.length < 2) return null;
      undone.push(done.pop());
      return JSON.parse(done[done.length - 1]);
    },
    redo() {
      if (!undone.length) return null;
      done.push(undone.pop());
      return JSON.parse(done[done.length - 1]);
    },
    get canUndo() { return done.length > 1; },
    get canRedo() { return undone.length > 0; },
  };
}

/** Offers `text` as a download named `filename` and shows it in the share box's text area. */
export function exportJSON(box, filename, text) {
  box.text.value = text;
  box.message(`${filename}: ${text.length} characters (downloaded, and shown below)`);
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  a.download = filename;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

/** Copies text to the clipboard when the browser allows it; the text area always shows it. */
export async function copyText(box, text, what) {
  box.text.value = text;
  try {
    await navigator.clipboard.writeText(text);
    box.message(`${what} copied to the clipboard`);
  } catch {
    box.message(`${what} is in the text area below (the clipboard is not available here)`);
  }
}

/** Throws `${path}: expected one of ...` unless `value` is in `allowed` (for restore()). */
export function oneOf(value, allowed, path) {
  if (!allowed.includes(value)) throw new Error(`${path}: expected one of ${allowed.join(', ')} (got ${JSON.stringify(value)})`);
}

/** Throws `${path}: expected a number in [lo, hi]` unless lo <= value <= hi (integer when asked). */
export function inRange(value, lo, hi, path, integer = false) {
  if (!(value >= lo && value <= hi) || (integer && !Number.isInteger(value))) {
    throw new Error(`${path}: expected ${integer ? 'an integer' : 'a number'} in [${lo}, ${hi}] (got ${value})`);
  }
}
