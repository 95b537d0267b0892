// player.mjs — play / pause / scrub controls for an Articulate Clip, and key frames recorded
// from the current pose (the lecture's key-frame generation: poses set by hand, in-betweens
// interpolated by the Clip). Scenes call player.frame(now) each animation frame. Knows only the
// public Clip API (Clip.preset, Clip.fromJSON, clip.sample, clip.toJSON).
import { button, group, slider } from './panel.mjs';

/**
 * Play / pause and a time slider for `clip` inside `parent`. `onPose(dofs, t)` receives every
 * sampled pose (seconds); `onStop()` runs when playback pauses. Ids: `${id}-play`, `${id}-time`.
 */
export function createPlayer(parent, { id, label, clip, onPose, onStop, invalidate }) {
  const p = { clip, playing: false, time: 0, start: 0, label };
  const play = button(parent, `${id}-play`, `Play ${label}`, () => (p.playing ? p.pause() : p.play()));
  play.setAttribute('aria-pressed', 'false');
  const scrub = slider(parent, `${id}-time`, 'Clip time', { min: 0, max: clip.duration, step: 0.01, value: 0, format: (v) => `${v.toFixed(2)} s` }, (v) => {
    p.pause();
    p.time = v;
    onPose(Array.from(p.clip.sample(p.clip.startTime + v)), v);
    invalidate();
  });
  const setPlaying = (on) => {
    p.playing = on;
    play.textContent = `${on ? 'Pause' : 'Play'} ${p.label}`;
    play.setAttribute('aria-pressed', String(on));
  };
  Object.assign(p, {
    play() {
      if (p.playing) return;
      setPlaying(true);
      p.start = performance.now() - p.time * 1000;
      invalidate();
    },
    pause() {
      if (!p.playing) return;
      setPlaying(false);
      onStop?.();
    },
    /** Replaces the clip (e.g. one built from key frames) and its label; restarts at 0. */
    setClip(next, nextLabel = p.label) {
      p.pause();
      p.clip = next;
      p.label = nextLabel;
      p.time = 0;
      scrub.max = next.duration;
      scrub.setValue(0);
      setPlaying(false);
    },
    /** Advances playback to `now` (ms); returns true while playing. */
    frame(now) {
      if (!p.playing) return false;
      const d = p.clip.duration || 1;
      p.time = ((now - p.start) / 1000) % d;
      if (p.time < 0) p.time += d;
      scrub.setValue(p.time);
      onPose(Array.from(p.clip.sample(p.clip.startTime + p.time)), p.time);
      return true;
    },
  });
  return p;
}

/**
 * Key frames of `skeleton`: "Add key" stores getPose(); "Play keys" builds a looping monotone-cubic clip (no overshoot past a key)
 * (one second per key, back to the first key) with Clip.fromJSON and hands it to `player`;
 * "Export" shows the clip's articulate-clip JSON. Ids: `${id}-add`, `${id}-clear`, `${id}-keys`.
 */
export function createKeyframes(parent, { ik, skeleton, id, getPose, player, onExport, invalidate }) {
  const fs = group(parent, 'Key frames');
  const keys = [];
  const count = document.createElement('p');
  count.className = 'note';
  count.id = `${id}-count`;
  const update = () => (count.textContent = `${keys.length} key${keys.length === 1 ? '' : 's'} (one second apart)`);
  button(fs, `${id}-add`, 'Add key (current pose)', () => {
    keys.push(Array.from(getPose()));
    update();
  });
  button(fs, `${id}-keys`, 'Play keys', () => {
    if (keys.length < 2) {
      count.textContent = 'add at least two keys first';
      return;
    }
    const clip = ik.Clip.fromJSON(clipJSON(skeleton, keys), skeleton);
    player.setClip(clip, 'keys');
    player.play();
    invalidate();
  });
  button(fs, `${id}-clear`, 'Clear keys', () => {
    keys.length = 0;
    update();
  });
  button(fs, `${id}-export`, 'Export clip JSON', () => onExport(player.clip.toJSON()));
  fs.append(count);
  update();
  return { keys, clipJSON: () => clipJSON(skeleton, keys) };
}

/** An articulate-clip document: the keys one second apart, looping back to the first. */
export function clipJSON(skeleton, keys) {
  const loop = [...keys, keys[0]];
  return JSON.stringify({
    format: 'articulate-clip', version: 1, name: 'keys', interpolation: 'monotone-cubic', loop: true,
    dofs: [...skeleton.dofNames], keys: loop.map((values, i) => ({ time: i, values })),
  });
}
