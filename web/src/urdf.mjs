// URDF and DH tables for the JavaScript API: Skeleton.fromURDF(), skeleton.toURDF(),
// skeleton.urdfVisuals and Skeleton.fromDH(). Installed by articulate.mjs (one grouped call), which
// passes the module, the Skeleton class and its private helpers; everything else lives here.

const DH_ROW_KEYS = ['a', 'alpha', 'd', 'theta', 'type', 'lower', 'upper', 'name'];
const DH_VALUES_PER_ROW = 7;

/**
 * Adds the URDF and DH entry points to `Skeleton`.
 * @param m the Emscripten module
 * @param api {Skeleton, token, handleOf, enter, writeText, inputBase, fail, describe, checkObject,
 *   checkNumber, checkBoolean, checkNumbers}
 */
export function installUrdf(m, api) {
  const { Skeleton, token, handleOf, enter, writeText, inputBase, fail, describe, checkObject } = api;
  const visualsOf = new WeakMap();

  function readVisuals() {
    return Object.freeze(JSON.parse(enter(() => m.urdfTakeVisuals())).map((v) => Object.freeze({
      link: v.link,
      shape: v.shape,
      size: Object.freeze(v.size),
      mesh: v.mesh,
      origin: Object.freeze({ translation: Object.freeze(v.origin.translation), rotation: Object.freeze(v.origin.rotation) }),
    })));
  }

  function fromURDF(text, options = {}) {
    checkObject(options, 'options', ['useSafetyLimits']);
    const safety = options.useSafetyLimits === undefined ? false : api.checkBoolean(options.useSafetyLimits,
      'options.useSafetyLimits');
    if (typeof text === 'string' && text.length > api.limits.maxUrdfBytes)
      fail('urdf', `document is at least ${text.length} bytes, more than the ${api.limits.maxUrdfBytes} allowed (articulate::limits::kMaxUrdfBytes)`);
    const length = writeText(text, 'urdf');
    const handle = enter(() => m.urdfSkeleton(length, safety));
    const visuals = readVisuals();
    const skeleton = new Skeleton(token, handle);
    visualsOf.set(skeleton, visuals);
    return skeleton;
  }

  function toURDF() {
    const handle = handleOf(this);
    return enter(() => m.urdfFromSkeleton(handle));
  }

  // One DH row into the input buffer at `p` (doubles); returns its name ('' for the default).
  function writeRow(row, i, f64, p) {
    const field = `rows[${i}]`;
    checkObject(row, field, DH_ROW_KEYS);
    for (const key of ['a', 'alpha', 'd', 'theta']) f64[p++] = row[key] === undefined ? 0 : api.checkNumber(row[key], `${field}.${key}`);
    const type = row.type === undefined ? 'revolute' : row.type;
    if (type !== 'revolute' && type !== 'prismatic')
      fail(`${field}.type`, `expected 'revolute' or 'prismatic' (got ${describe(type)})`);
    f64[p++] = type === 'prismatic' ? 1 : 0;
    f64[p++] = row.lower === undefined || row.lower === null ? -Infinity : api.checkNumber(row.lower, `${field}.lower`);
    f64[p++] = row.upper === undefined || row.upper === null ? Infinity : api.checkNumber(row.upper, `${field}.upper`);
    if (row.name === undefined) return '';
    if (typeof row.name !== 'string' || row.name.includes('\n'))
      fail(`${field}.name`, `expected a string without line breaks (got ${describe(row.name)})`);
    return row.name;
  }

  function fromDH(rows, options = {}) {
    if (!Array.isArray(rows)) fail('rows', `expected an array of rows (got ${describe(rows)})`);
    if (rows.length > api.limits.maxDofs) fail('rows', `has ${rows.length} rows, more than the ${api.limits.maxDofs} allowed (articulate::limits::kMaxDofs)`);
    checkObject(options, 'options', ['convention', 'tool']);
    const convention = options.convention === undefined ? 'standard' : options.convention;
    if (convention !== 'standard' && convention !== 'modified')
      fail('options.convention', `expected 'standard' or 'modified' (got ${describe(convention)})`);
    const tool = options.tool === undefined ? {} : checkObject(options.tool, 'options.tool', ['translation', 'rotation']);
    const translation = tool.translation === undefined ? [0, 0, 0] : api.checkNumbers(tool.translation, 'options.tool.translation', [3]);
    const rotation = tool.rotation === undefined ? [1, 0, 0, 0] : api.checkNumbers(tool.rotation, 'options.tool.rotation', [4]);
    const base = inputBase(DH_VALUES_PER_ROW * (rows.length + 1));
    const f64 = m.HEAPF64;
    [...translation, ...rotation].forEach((v, k) => { f64[base + k] = v; });
    const names = rows.map((row, i) => writeRow(row, i, f64, base + DH_VALUES_PER_ROW * (i + 1)));
    const joined = names.some((name) => name !== '') ? names.join('\n') : '';
    const length = joined === '' ? 0 : writeText(joined, 'rows');
    return new Skeleton(token, enter(() => m.dhSkeleton(rows.length, convention === 'modified' ? 1 : 0, length)));
  }

  Object.defineProperty(Skeleton, 'fromURDF', { value: fromURDF, writable: false, enumerable: false });
  Object.defineProperty(Skeleton, 'fromDH', { value: fromDH, writable: false, enumerable: false });
  Object.defineProperty(Skeleton.prototype, 'toURDF', { value: toURDF, writable: false, enumerable: false });
  Object.defineProperty(Skeleton.prototype, 'urdfVisuals', {
    get() { return visualsOf.get(this) ?? Object.freeze([]); },
    enumerable: false,
  });
}
