// least-squares.mjs — leastSquares() over a JavaScript residual function, and the closed-form
// twoLinkIK().
import { checkNumber, checkNumbers, checkObject, describe, fail, isNumberList, optional } from './checks.mjs';

/** leastSquares() and twoLinkIK() of runtime `rt`, contract `c` and result readers `readers`. */
export function createLeastSquares(rt, c, readers) {
  const { m, enter, inputBase, read, limits, tooLarge } = rt;
  const options = c.leastSquaresOptions, L = c.records.lsRequest;
  const keys = [...options.keys, 'lower', 'upper'];

  // A Jacobian from JavaScript: `rows` arrays of n numbers, or rows * n numbers row-major,
  // written column-major at f64[base].
  function writeJacobian(value, rows, n, base) {
    const f64 = m.HEAPF64;
    if (Array.isArray(value) && value.length === rows && isNumberList(value[0])) {
      for (let i = 0; i < rows; ++i) {
        const row = checkNumbers(value[i], `jacobian[${i}]`, [n]);
        for (let j = 0; j < n; ++j) f64[base + j * rows + i] = row[j];
      }
      return;
    }
    if (!isNumberList(value) || value.length !== rows * n)
      fail('jacobian', `expected ${rows} rows of ${n} numbers or ${rows * n} numbers (got ${describe(value)})`);
    checkNumbers(value, 'jacobian', [rows * n]);
    for (let i = 0; i < rows; ++i) for (let j = 0; j < n; ++j) f64[base + j * rows + i] = value[i * n + j];
  }

  // The size checks of the core (FunctionProblem), under the caller's names.
  function checkSizes(count, n) {
    if (n > limits.maxParameters) fail('x0', tooLarge(`has ${n} entries`, limits.maxParameters, 'kMaxParameters'));
    if (count > limits.maxResiduals)
      fail('residuals', tooLarge(`returned ${count} numbers`, limits.maxResiduals, 'kMaxResiduals'));
    if (count * n > limits.maxJacobianEntries)
      fail('residuals', tooLarge(`${count} residuals x ${n} parameters make ${count * n} Jacobian entries`,
        limits.maxJacobianEntries, 'kMaxJacobianEntries'));
  }

  // Called from C++: kind 0 writes `count` residuals, kind 1 the count x n Jacobian (column-major)
  // at outAddress. Returns 0 (ok), 1 (x outside the domain) or 2 (threw; kept in state.error).
  function trampolineFor(residualFn, jacobianFn, count, n, state) {
    return (kind, xAddress, outAddress) => {
      try {
        const x = read(xAddress, n);
        const value = kind === 0 ? residualFn(x) : jacobianFn(x);
        if (value === null || value === undefined || value === false) return 1;
        if (kind === 0) {
          checkNumbers(value, 'residuals', [count]);
          m.HEAPF64.set(value, outAddress >> 3);
        } else {
          writeJacobian(value, count, n, outAddress >> 3);
        }
        return 0;
      } catch (e) {
        state.error = e;
        return 2;
      }
    };
  }

  // Writes the request (header, option pairs, x0, bounds) into the input buffer.
  function writeRequest(request, x0, lower, upper) {
    const n = x0.length, first = L.size + options.size;
    const base = inputBase(first + n * (lower ? 3 : 1));
    const f64 = m.HEAPF64;
    f64[base + L.hasBounds] = lower ? 1 : 0;
    options.write(request, {}, f64, base + L.size);
    f64.set(x0, base + first);
    if (lower) {
      f64.set(checkNumbers(lower, 'options.lower', [n]), base + first + n);
      f64.set(checkNumbers(upper, 'options.upper', [n]), base + first + 2 * n);
    }
  }

  function leastSquares(residualFn, x0, request = {}) {
    if (typeof residualFn !== 'function') fail('residuals', `expected a function (got ${describe(residualFn)})`);
    checkNumbers(x0, 'x0', null);
    const n = x0.length;
    if (n === 0) fail('x0', 'must have at least one entry');
    checkObject(request, 'options', keys);
    const jacobianFn = typeof request.jacobian === 'function' ? request.jacobian : null;
    // A Jacobian function leaves the mode at its default, 'automatic', which uses it.
    const sent = jacobianFn ? { ...request, jacobian: undefined } : request;
    const lower = optional(request.lower, null), upper = optional(request.upper, null);
    if ((lower === null) !== (upper === null)) fail(lower === null ? 'options.lower' : 'options.upper', 'give both lower and upper bounds');

    // m: the length of the first residual vector.
    const first = residualFn(Float64Array.from(x0));
    if (first === null || first === undefined || first === false) fail('residuals', 'the residual function rejected x0');
    checkNumbers(first, 'residuals', null);
    const count = first.length;
    if (count === 0) fail('residuals', 'the residual function must return at least one number');
    checkSizes(count, n);
    writeRequest(sent, x0, lower, upper);

    const state = { error: null };
    const trampoline = trampolineFor(residualFn, jacobianFn, count, n, state);
    let address;
    try {
      address = enter(() => m.leastSquares(trampoline, count, n, jacobianFn !== null));
    } catch (e) {
      throw state.error ?? e;
    }
    return readers.readLeastSquaresResult(m.HEAPF64, address >> 3, n, request.history === true);
  }

  function twoLinkIK(args) {
    checkObject(args, 'options', ['l1', 'l2', 'x', 'y']);
    const l1 = checkNumber(args.l1, 'l1'), l2 = checkNumber(args.l2, 'l2');
    const x = checkNumber(args.x, 'x'), y = checkNumber(args.y, 'y');
    const T = c.records.twoLink;
    const out = read(enter(() => m.twoLinkIK(l1, l2, x, y)), T.size);
    const solutions = [[out[T.solution0Theta1], out[T.solution0Theta2]], [out[T.solution1Theta1], out[T.solution1Theta2]]];
    return {
      reachable: c.twoLinkCases[out[T.kind]] !== 'unreachable',
      case: c.twoLinkCases[out[T.kind]],
      solutions: solutions.slice(0, out[T.solutionCount]),
      closest: { angles: [out[T.closestTheta1], out[T.closestTheta2]], tip: [out[T.closestTipX], out[T.closestTipY]] },
      distance: out[T.distance],
    };
  }

  return { leastSquares, twoLinkIK };
}
