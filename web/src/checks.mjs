// checks.mjs — argument checks of the JavaScript API. Every message is "field: problem", like the
// core's articulate::Error, so callers see one error style whichever side found the problem.

/** A short description of `value` for error messages. */
export function describe(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return `an array of ${value.length}`;
  if (ArrayBuffer.isView(value)) return `a ${value.constructor.name} of ${value.length}`;
  if (typeof value === 'string') return `the string ${JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}...` : value)}`;
  if (typeof value === 'number') return String(value);
  return typeof value;
}

/** Throws `new Error('field: problem')`. */
export function fail(field, problem) {
  throw new Error(`${field}: ${problem}`);
}

/** A plain object whose defined keys are all in `allowed` (an array, or a Set for long lists). */
export function checkObject(value, field, allowed) {
  if (value === null || typeof value !== 'object' || Array.isArray(value))
    fail(field, `expected an object (got ${describe(value)})`);
  // for...in, not Object.keys(): no array per call (solve() checks its request every frame). It
  // also visits inherited keys, as the option writers (contract.mjs) read them.
  const isSet = allowed instanceof Set;
  for (const key in value)
    if (!(isSet ? allowed.has(key) : allowed.includes(key)) && value[key] !== undefined)
      fail(field === 'options' ? `options.${key}` : `${field}.${key}`,
        `unknown option (expected one of: ${[...allowed].join(', ')})`);
  return value;
}

export function checkNumber(value, field) {
  if (typeof value !== 'number') fail(field, `expected a number (got ${describe(value)})`);
  return value;
}

export function checkInteger(value, field, lowest = -(2 ** 30), highest = 2 ** 30) {
  if (!Number.isInteger(value)) fail(field, `expected an integer (got ${describe(value)})`);
  if (value < lowest || value > highest) fail(field, `must be within [${lowest}, ${highest}] (got ${value})`);
  return value;
}

export function checkBoolean(value, field) {
  if (typeof value !== 'boolean') fail(field, `expected true or false (got ${describe(value)})`);
  return value;
}

/** The value of `table[value]` for a name in `table`. */
export function checkEnum(value, field, table) {
  if (typeof value !== 'string' || !Object.hasOwn(table, value))
    fail(field, `expected one of ${Object.keys(table).map((k) => `'${k}'`).join(', ')} (got ${describe(value)})`);
  return table[value];
}

/** An array or a typed array of numbers (not a DataView, nor a BigInt64Array, whose values are BigInts). */
export function isNumberList(value) {
  return Array.isArray(value) || (ArrayBuffer.isView(value) && !(value instanceof DataView) &&
    !(value instanceof BigInt64Array) && !(value instanceof BigUint64Array));
}

/** An array or typed array of numbers; `counts` lists the accepted lengths (null: any). */
export function checkNumbers(value, field, counts) {
  const expected = () => (counts === null ? 'a list of numbers'
    : `${counts.join(' or ')} number${counts.length === 1 && counts[0] === 1 ? '' : 's'}`);
  if (!isNumberList(value)) fail(field, `expected ${expected()} (got ${describe(value)})`);
  if (counts !== null && !counts.includes(value.length)) fail(field, `expected ${expected()} (got ${value.length})`);
  if (Array.isArray(value))
    for (let i = 0; i < value.length; ++i)
      if (typeof value[i] !== 'number') fail(`${field}[${i}]`, `expected a number (got ${describe(value[i])})`);
  return value;
}

/** `value`, or `fallback` when it is undefined. */
export function optional(value, fallback) {
  return value === undefined ? fallback : value;
}
