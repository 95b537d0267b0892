// contract.mjs — what the C++ bindings tell the wrapper at load (bindings/contract.cpp): record
// layouts, enum names, the converged reasons, option tables with their C++ defaults, size limits
// and preset names. Nothing here is typed by hand, so the two sides cannot drift apart.
import { checkBoolean, checkEnum, checkInteger, checkNumber, fail } from './checks.mjs';

const deepFreeze = (value) => {
  if (value !== null && typeof value === 'object') {
    for (const inner of Object.values(value)) deepFreeze(inner);
    Object.freeze(value);
  }
  return value;
};

// The accepted names of an enum option: every name and alias, less the excluded ones.
function enumTable(enums, descriptor) {
  const { names, aliases } = enums[descriptor.enum];
  const excluded = (descriptor.excluded ?? '').split(',');
  const table = {};
  names.forEach((name, value) => {
    if (!excluded.includes(name)) table[name] = value;
  });
  for (const [alias, value] of Object.entries(aliases)) if (!excluded.includes(names[value])) table[alias] = value;
  return table;
}

const fromJson = (value) => (value === 'Infinity' ? Infinity : value === '-Infinity' ? -Infinity : value);

// One option of an options table, ready to encode: its object path, accepted keys and encoder.
function compileOption(descriptor, enums) {
  const path = descriptor.name.split('.');
  const key = path[path.length - 1];
  const group = path.length > 1 ? path[0] : null;
  const formerKey = descriptor.formerName ?? null;
  let encode;
  if (descriptor.kind === 'enum') {
    const table = enumTable(enums, descriptor);
    encode = (value, field) => checkEnum(value, field, table);
  } else if (descriptor.kind === 'integer') {
    encode = (value, field) => checkInteger(value, field, descriptor.lowest, descriptor.highest);
  } else if (descriptor.kind === 'boolean') {
    encode = (value, field) => (checkBoolean(value, field) ? 1 : 0);
  } else {
    encode = (value, field) => checkNumber(value, field);
  }
  const prefix = group === null ? 'options.' : `options.${group}.`;
  return {
    name: descriptor.name, group, key, formerKey, encode, default: fromJson(descriptor.default),
    field: `${prefix}${key}`, formerField: formerKey === null ? null : `${prefix}${formerKey}`,
  };
}

/** An options table: keys for checkObject(), defaults, and write() sending (given, value) pairs. */
function compileTable(descriptors, enums) {
  const options = descriptors.map((d) => compileOption(d, enums));
  const keysOf = (group) => options.filter((o) => o.group === group)
    .flatMap((o) => (o.formerKey === null ? [o.key] : [o.key, o.formerKey]));
  const defaults = {};
  for (const o of options) {
    const target = o.group === null ? defaults : (defaults[o.group] ??= {});
    target[o.key] = o.default;
  }
  // Per group (null: top level), each accepted key with its option and its pair's index.
  const byKey = new Map();
  options.forEach((o, index) => {
    if (!byKey.has(o.group)) byKey.set(o.group, new Map());
    byKey.get(o.group).set(o.key, { o, index, former: false });
    if (o.formerKey !== null) byKey.get(o.group).set(o.formerKey, { o, index, former: true });
  });
  // Writes the pair of every option `from` gives (`group`'s keys); keys of no option are skipped.
  function writeGiven(from, group, f64, base) {
    const table = byKey.get(group);
    for (const name in from) {
      const entry = table.get(name);
      const value = from[name];
      if (entry === undefined || value === undefined) continue;
      const { o, index, former } = entry;
      // The 0.x name of a renamed option: accepted, but not together with the new one.
      if (former && from[o.key] !== undefined) fail(o.formerField, `renamed to '${o.key}'; give only one of them`);
      f64[base + 2 * index] = 1;
      f64[base + 2 * index + 1] = o.encode(value, former ? o.formerField : o.field);
    }
  }
  return {
    size: 2 * options.length,
    keys: keysOf(null),
    groupKeys: (group) => keysOf(group),
    defaults: deepFreeze(defaults),
    /**
     * Writes one (given, value) pair per option at f64[base...]; `groups` maps a group name to its
     * object. Only the options given are visited: the others are written as not given at once.
     */
    write(source, groups, f64, base) {
      // A loop: TypedArray.fill() costs twice as much on these 2 x 19 values.
      for (let i = base, end = base + 2 * options.length; i < end; ++i) f64[i] = 0;
      writeGiven(source, null, f64, base);
      for (const group in groups) if (byKey.has(group)) writeGiven(groups[group], group, f64, base);
    },
  };
}

/** Reads and compiles the contract of module `m`. */
export function readContract(m) {
  const raw = JSON.parse(m.contract());
  const names = (table) => Object.freeze([...raw.enums[table].names]);
  return Object.freeze({
    records: deepFreeze(raw.records),
    reasonNames: names('terminationReason'),
    converged: Object.freeze([...raw.converged]),
    twoLinkCases: names('twoLinkCase'),
    priorKinds: Object.freeze(Object.fromEntries(raw.enums.priorKind.names.map((name, i) => [name, i]))),
    enums: deepFreeze(Object.fromEntries(Object.entries(raw.enums).map(([k, v]) => [k, v.names]))),
    solveOptions: compileTable(raw.options.solve, raw.enums),
    leastSquaresOptions: compileTable(raw.options.leastSquares, raw.enums),
    limits: deepFreeze(raw.limits),
    targetDefaults: deepFreeze(raw.targetDefaults),
    presetNames: Object.freeze([...raw.presets]),
    clipNames: Object.freeze([...raw.clips]),
  });
}
