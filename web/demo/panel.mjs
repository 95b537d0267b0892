// panel.mjs — shared UI of the demo scenes: the live solver panel (status, iterations, cost,
// solve time), a log-scale plot of cost per iteration, and builders for labelled native controls
// (so everything is keyboard-reachable and screen-reader friendly).

/** One number format everywhere: 4 significant digits, exponent form below 1e-3 and from 1e4. */
const fmt = (v) => {
  if (!Number.isFinite(v)) return String(v);
  const r = Number(v.toPrecision(4));  // round first, so 0.00099999 reads 0.001
  return r === 0 ? '0' : Math.abs(r) < 1e-3 || Math.abs(r) >= 1e4 ? r.toExponential(3) : String(r);
};
export { fmt as formatNumber };
/** Fixed two decimals without a negative zero ("-0.00"), for angles and slider read-outs. */
export const fixed2 = (v) => (Math.abs(v) < 0.005 ? 0 : v).toFixed(2);

/**
 * The live panel inside `root`: `update({status, iterations, cost, timeMs, note, hint, ok})`,
 * `plot(series)` and `fps(text)`. Only a change of status is announced to screen readers (a
 * separate polite live region), never the per-frame numbers.
 */
export function createPanel(root) {
  root.innerHTML = `
    <dl class="stats">
      <div><dt>status</dt><dd data-field="status">—</dd></div>
      <div><dt>iterations</dt><dd data-field="iterations">—</dd></div>
      <div><dt>cost</dt><dd data-field="cost">—</dd></div>
      <div><dt>solve time</dt><dd data-field="time">—</dd></div>
    </dl>
    <p class="note" data-field="note"></p>
    <p class="hint" data-field="hint" hidden></p>
    <p class="sr-only" data-field="announce" role="status" aria-live="polite"></p>
    <figure class="plot">
      <canvas aria-label="cost per iteration, log scale" role="img"></canvas>
      <figcaption>cost per iteration (log scale) <span class="fps" data-field="fps"></span></figcaption>
    </figure>`;
  const field = (name) => root.querySelector(`[data-field="${name}"]`);
  const canvas = root.querySelector('canvas');
  let lastSeries = [], announced = '';
  const resize = new ResizeObserver(() => drawPlot(canvas, lastSeries));
  resize.observe(canvas);
  return {
    update({ status, iterations, cost, timeMs, note = '', hint = '', ok = null }) {
      const s = field('status');
      s.textContent = status ?? '—';
      s.title = s.textContent;
      s.className = ok === true ? 'ok' : ok === false ? 'bad' : '';
      field('iterations').textContent = iterations ?? '—';
      field('cost').textContent = cost === undefined ? '—' : fmt(cost);
      field('time').textContent = timeMs === undefined ? '—' : `${fmt(timeMs)} ms`;
      field('note').textContent = note;
      const h = field('hint');
      h.textContent = hint;
      h.hidden = !hint;
      const say = `${status ?? ''}${hint ? `. ${hint}` : ''}`;
      if (say !== announced) {
        announced = say;
        field('announce').textContent = say;
      }
    },
    /** Persistent frame-rate readout (text like "60 fps · 1.2 ms/frame"). */
    fps(text) {
      field('fps').textContent = text;
    },
    /** `series`: [{label, color, values: number[]}], cost per iteration (index 0 = start). */
    plot(series) {
      lastSeries = series;
      drawPlot(canvas, series);
    },
    /**
     * Draws a throw-away plot and then the current one again: the first text drawn in a font can
     * take a browser 100-400 ms (font matching and glyph rasterization), which would otherwise land
     * on the first frame of the first drag.
     */
    warmUp() {
      drawPlot(canvas, [
        { label: 'warm-up', color: '#888', values: [1, 1e-3, 1e-9, 0] },
        { label: '0123456789e-', color: '#888', values: [1e2, 1e-12] },
      ]);
      drawPlot(canvas, lastSeries);
    },
    dispose() {
      resize.disconnect();
      root.innerHTML = '';
    },
  };
}

function drawPlot(canvas, series) {
  const rect = canvas.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, rect.width), h = Math.max(1, rect.height);
  if (canvas.width !== Math.round(w * dpr)) canvas.width = Math.round(w * dpr);
  if (canvas.height !== Math.round(h * dpr)) canvas.height = Math.round(h * dpr);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  const floor = 1e-30;  // exact zeros (converged) are drawn at the bottom
  const all = series.flatMap((s) => s.values).filter((v) => Number.isFinite(v));
  if (all.length === 0) {
    ctx.fillStyle = '#888';
    ctx.font = '12px system-ui, sans-serif';
    ctx.fillText('no iterations', 8, h / 2);
    return;
  }
  const logs = all.map((v) => Math.log10(Math.max(v, floor)));
  let lo = Math.floor(Math.max(Math.min(...logs), Math.max(...logs) - 20));
  let hi = Math.ceil(Math.max(...logs));
  if (hi <= lo) hi = lo + 1;
  const n = Math.max(2, ...series.map((s) => s.values.length));
  const left = 40, right = 8, top = 8, bottom = 18;
  const px = (i) => left + (i / (n - 1)) * (w - left - right);
  const py = (v) => top + ((hi - Math.max(Math.log10(Math.max(v, floor)), lo)) / (hi - lo)) * (h - top - bottom);
  ctx.font = '10px system-ui, sans-serif';
  ctx.strokeStyle = 'rgba(0,0,0,0.1)';
  ctx.fillStyle = '#666';
  ctx.lineWidth = 1;
  const stride = Math.max(1, Math.ceil((hi - lo) / 5));
  for (let d = lo; d <= hi; d += stride) {
    const y = top + ((hi - d) / (hi - lo)) * (h - top - bottom);
    ctx.beginPath();
    ctx.moveTo(left, y);
    ctx.lineTo(w - right, y);
    ctx.stroke();
    ctx.fillText(`1e${d}`, 2, y + 3);
  }
  ctx.fillText('0', left, h - 4);
  ctx.fillText(String(n - 1), w - right - 14, h - 4);
  for (const s of series) {
    ctx.strokeStyle = s.color;
    ctx.fillStyle = s.color;
    ctx.lineWidth = 2;
    ctx.beginPath();
    s.values.forEach((v, i) => (i ? ctx.lineTo(px(i), py(v)) : ctx.moveTo(px(i), py(v))));
    ctx.stroke();
    if (s.values.length < 40) for (let i = 0; i < s.values.length; ++i) ctx.fillRect(px(i) - 1.5, py(s.values[i]) - 1.5, 3, 3);
  }
  if (series.length > 1) {
    // In the bottom margin, between the first and last iteration numbers: never over a curve.
    let x = left + 24;
    for (const s of series) {
      ctx.fillStyle = s.color;
      ctx.fillText(s.label, x, h - 4);
      x += ctx.measureText(s.label).width + 10;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Control builders. Each returns the input element; ids are prefixed per scene to stay unique.

function row(parent, labelText, input, output = null) {
  const wrap = document.createElement('div');
  wrap.className = 'control';
  const label = document.createElement('label');
  label.htmlFor = input.id;
  label.textContent = labelText;
  wrap.append(label, input);
  if (output) wrap.append(output);
  parent.append(wrap);
  return input;
}

/** A fieldset with a legend; returns it (append controls to it). */
export function group(parent, legend) {
  const fs = document.createElement('fieldset');
  const lg = document.createElement('legend');
  lg.textContent = legend;
  fs.append(lg);
  parent.append(fs);
  return fs;
}

/** <select> with `options` [[value, text], ...]. */
export function select(parent, id, labelText, options, value, onChange) {
  const el = document.createElement('select');
  el.id = id;
  for (const [v, text] of options) el.append(new Option(text, v, v === value, v === value));
  el.addEventListener('change', () => onChange(el.value));
  return row(parent, labelText, el);
}

/** Range slider with a live <output>; `format(value)` renders the number. */
export function slider(parent, id, labelText, { min, max, step, value, format = (v) => fmt(v) }, onInput) {
  const el = document.createElement('input');
  Object.assign(el, { type: 'range', id, min, max, step, value });
  const out = document.createElement('output');
  out.htmlFor = id;
  out.textContent = format(Number(value));
  el.addEventListener('input', () => {
    out.textContent = format(Number(el.value));
    onInput(Number(el.value));
  });
  el.setValue = (v) => {
    el.value = v;
    out.textContent = format(Number(el.value));
  };
  return row(parent, labelText, el, out);
}

/** Number input. */
export function number(parent, id, labelText, { min, max, step, value }, onChange) {
  const el = document.createElement('input');
  Object.assign(el, { type: 'number', id, min, max, step, value });
  el.addEventListener('change', () => {
    const v = Math.min(max, Math.max(min, Math.round(Number(el.value)) || min));
    el.value = v;
    onChange(v);
  });
  return row(parent, labelText, el);
}

/** Checkbox (label after the box). */
export function checkbox(parent, id, labelText, checked, onChange) {
  const wrap = document.createElement('div');
  wrap.className = 'control check';
  const el = document.createElement('input');
  Object.assign(el, { type: 'checkbox', id, checked });
  const label = document.createElement('label');
  label.htmlFor = id;
  label.textContent = labelText;
  el.addEventListener('change', () => onChange(el.checked));
  wrap.append(el, label);
  parent.append(wrap);
  return el;
}

/** Radio group inside a fieldset: `options` [[value, text], ...]. */
export function radios(parent, name, legend, options, value, onChange) {
  const fs = group(parent, legend);
  fs.className = 'radios';
  const inputs = options.map(([v, text]) => {
    const wrap = document.createElement('div');
    wrap.className = 'control check';
    const el = document.createElement('input');
    Object.assign(el, { type: 'radio', name, id: `${name}-${v}`, value: v, checked: v === value });
    el.addEventListener('change', () => el.checked && onChange(v));
    const label = document.createElement('label');
    label.htmlFor = el.id;
    label.textContent = text;
    wrap.append(el, label);
    fs.append(wrap);
    return el;
  });
  fs.setValue = (v) => inputs.forEach((el) => (el.checked = el.value === v));
  return fs;
}

/** Button. */
export function button(parent, id, text, onClick) {
  const el = document.createElement('button');
  el.type = 'button';
  el.id = id;
  el.textContent = text;
  el.addEventListener('click', onClick);
  parent.append(el);
  return el;
}
