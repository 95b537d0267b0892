// optimization/index.mjs — scene 3: optimization as a tool. The contour plot of a linear
// least-squares problem with the iterates of steepest descent, Gauss-Newton and
// Levenberg-Marquardt drawn on it. Click or drag (or use the arrow keys) to set the start point;
// step through the iterations one at a time or play them; turn the line search off to see steps
// above 1 overshoot. Parts: model.mjs, draw.mjs (and the controls below).
import { attachDrag } from '../../view.mjs';
import { arrowStep } from '../../keys.mjs';
import { button, checkbox, formatNumber, group, number, slider } from '../../panel.mjs';
import { createModel, METHODS, MINIMUM } from './model.mjs';
import { inRange } from '../../share.mjs';
import { createContours, drawScene } from './draw.mjs';

export const title = 'Optimization as a tool';
export const fit = { xMin: -2, xMax: 5, yMin: -3, yMax: 3 };
const ITERATION_MS = 350;

function createControls(controls, { s, change, ui }) {
  const choose = group(controls, 'Methods');
  ui.methods = {};
  for (const [m, name] of METHODS) ui.methods[m] = checkbox(choose, `opt-${m}`, name, true, (v) => change({ enabled: { ...s.enabled, [m]: v } }));
  const settings = group(controls, 'Settings');
  ui.step = slider(settings, 'opt-step', 'Step size λ (sd, gn)', { min: 0.05, max: 3, step: 0.05, value: s.stepSize, format: (v) => v.toFixed(2) }, (v) => change({ stepSize: v }));
  ui.lineSearch = checkbox(settings, 'opt-line-search', 'line search (halve steps that raise F)', s.lineSearch, (v) => change({ lineSearch: v }));
  ui.iterations = number(settings, 'opt-iterations', 'Iteration limit', { min: 1, max: 500, step: 1, value: s.maxIterations }, (v) => change({ maxIterations: v }));
  const steps = group(controls, 'Iterations');
  ui.next = button(steps, 'opt-next', 'Next iteration', () => {
    ui.playing = false;
    s.shown = Number.isFinite(s.shown) ? s.shown + 1 : 1;
    ui.changed();
  });
  ui.play = button(steps, 'opt-play', 'Play iterations', () => {
    ui.playing = !ui.playing;
    if (ui.playing) s.shown = 0;
    ui.changed();
  });
  ui.all = button(steps, 'opt-all', 'Show all', () => {
    ui.playing = false;
    s.shown = Infinity;
    ui.changed();
  });
}

/** One short status for all runs: "converged-on-residual (all)" or "sd: diverged, gn: ..." . */
function statusLine(pairs) {
  if (pairs.length === 0) return 'no method selected';
  if (pairs.every(([, st]) => st === pairs[0][1])) return pairs.length > 1 ? `${pairs[0][1]} (all)` : `${pairs[0][0]}: ${pairs[0][1]}`;
  return pairs.map(([m, st]) => `${m}: ${st}`).join(', ');
}

export function create({ ik, view, controls, panel, invalidate, onChange, setHelp }) {
  const model = createModel(ik);
  const { s } = model;
  const ui = { playing: false };
  ui.changed = () => {
    ui.reported = false;
    invalidate();
  };
  const change = (patch) => {
    Object.assign(s, patch);
    s.dirty = true;
    onChange();
    invalidate();
  };
  createControls(controls, { s, change, ui });
  const setStart = (p) => {
    s.start = p;
    s.dirty = true;
    invalidate();
  };
  const detachDrag = attachDrag(view, { move: setStart, end: onChange });
  const contours = createContours(view);
  let lastStep = 0;

  function report() {
    const runs = METHODS.filter(([m]) => s.runs[m]);
    const shown = Number.isFinite(s.shown) ? ` · showing ${Math.min(s.shown, model.longest())} of ${model.longest()}` : '';
    panel.update({
      status: statusLine(runs.map(([m]) => [m, s.runs[m].diverged ? 'diverged' : s.runs[m].status])),
      iterations: runs.map(([m]) => `${m} ${s.runs[m].iterations}`).join(' · ') + shown,
      cost: runs.length ? Math.min(...runs.map(([m]) => s.runs[m].cost)) : undefined,
      timeMs: runs.reduce((t, [m]) => t + s.runs[m].timeMs, 0),
      ok: runs.length ? runs.every(([m]) => s.runs[m].converged) : null,
      note: runs.map(([m]) => `${m}: F = ${formatNumber(s.runs[m].cost)} at (${s.runs[m].x.map((v) => formatNumber(v)).join(', ')})`).join('; '),
    });
    const cut = (v) => (Number.isFinite(s.shown) ? v.slice(0, s.shown + 1) : v);
    panel.plot(runs.map(([m, , color]) => ({ label: m, color, values: cut(s.runs[m].costs) })));
  }

  function frame(now) {
    if (ui.playing && now - lastStep >= ITERATION_MS) {
      lastStep = now;
      s.shown += 1;
      if (s.shown >= model.longest()) ui.playing = false;
      ui.reported = false;
    }
    if (s.dirty) {
      model.solve();
      s.dirty = false;
      ui.reported = false;
    }
    if (!ui.reported) {
      ui.reported = true;
      report();
    }
    ui.play.textContent = ui.playing ? 'Pause iterations' : 'Play iterations';
    ui.play.setAttribute('aria-pressed', String(ui.playing));
    setHelp('Click or drag to set the start point (arrow keys move it). Step or play the iterations; turn the line search off to see large steps overshoot.');
    drawScene(view, model, contours);
    return ui.playing;
  }

  return {
    frame,
    key(e) {
      const d = arrowStep(e, 0.05);
      if (!d) return false;
      setStart([s.start[0] + d[0], s.start[1] + d[1]]);
      return true;
    },
    snapshot: () => ({ start: [...s.start], enabled: { ...s.enabled }, stepSize: s.stepSize, lineSearch: s.lineSearch, maxIterations: s.maxIterations }),
    restore(snap) {
      inRange(snap.stepSize, 0.05, 3, 's.stepSize');
      inRange(snap.maxIterations, 1, 500, 's.maxIterations', true);
      Object.assign(s, structuredClone(snap), { dirty: true, shown: Infinity });
      for (const [m] of METHODS) ui.methods[m].checked = s.enabled[m];
      ui.step.setValue(s.stepSize);
      ui.lineSearch.checked = s.lineSearch;
      ui.iterations.value = s.maxIterations;
    },
    state: () => ({
      start: [...s.start], target: [...MINIMUM], tip: null,
      stepSize: s.stepSize, lineSearch: s.lineSearch, maxIterations: s.maxIterations, shown: Number.isFinite(s.shown) ? s.shown : null, playing: ui.playing,
      runs: Object.fromEntries(Object.entries(s.runs).map(([m, r]) => [m, { ...r, iterateCount: r.iterates.length }])),
      lastResult: s.runs.lm ?? Object.values(s.runs)[0] ?? null,
    }),
    dispose() {
      detachDrag();
    },
  };
}
