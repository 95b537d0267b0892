// std::mt19937_64 in BigInt, bit-exact with the C++ standard library engine, and the project's portable
// [0, 1) conversion (rng() >> 11) * 0x1.0p-53. Lets the Node benchmark rebuild the native suite's
// seeded Panda targets (bench/bench_targets.cpp) without any helper program.

const N = 312;
const M = 156;
const MASK64 = (1n << 64n) - 1n;
const MATRIX_A = 0xb5026f5aa96619e9n;
const UPPER_MASK = 0xffffffff80000000n; // most significant 33 bits
const LOWER_MASK = 0x7fffffffn; // least significant 31 bits

/** std::mt19937_64 seeded like `std::mt19937_64 rng(seed)`. */
export class Mt19937_64 {
  /** @param {bigint | number} seed - the engine seed (default 5489, the C++ default). */
  constructor(seed = 5489n) {
    this.state = new Array(N);
    this.state[0] = BigInt(seed) & MASK64;
    for (let i = 1; i < N; i++) {
      const prev = this.state[i - 1];
      this.state[i] = (6364136223846793005n * (prev ^ (prev >> 62n)) + BigInt(i)) & MASK64;
    }
    this.index = N;
  }

  /** Regenerates the whole state block (the standard's "twist"). */
  twist() {
    const mt = this.state;
    for (let i = 0; i < N; i++) {
      const y = (mt[i] & UPPER_MASK) | (mt[(i + 1) % N] & LOWER_MASK);
      mt[i] = mt[(i + M) % N] ^ (y >> 1n) ^ (y & 1n ? MATRIX_A : 0n);
    }
    this.index = 0;
  }

  /** The next 64-bit output, as a BigInt in [0, 2^64). */
  next() {
    if (this.index >= N) this.twist();
    let x = this.state[this.index++];
    x ^= (x >> 29n) & 0x5555555555555555n;
    x ^= (x << 17n) & 0x71d67fffeda60000n;
    x ^= (x << 37n) & 0xfff7eee000000000n;
    x ^= x >> 43n;
    return x & MASK64;
  }

  /** Uniform [0, 1) with 53 random bits, exactly `(rng() >> 11) * 0x1.0p-53` of the C++ code. */
  unitUniform() {
    return Number(this.next() >> 11n) * 2 ** -53;
  }
}

/**
 * Throws unless this engine reproduces std::mt19937_64: the standard's required 10000th output of a
 * default-seeded engine, and the first outputs for the benchmark seed as printed by libstdc++.
 */
export function checkMt19937_64() {
  const standard = new Mt19937_64();
  let x = 0n;
  for (let i = 0; i < 10000; i++) x = standard.next();
  if (x !== 9981545732273789042n) throw new Error(`mt19937_64: 10000th output is ${x}, expected 9981545732273789042`);
  const seeded = new Mt19937_64(20240601n);
  const expected = [2131363353009838922n, 3365856385504734695n, 3091805213556246317n];
  for (const e of expected) {
    const got = seeded.next();
    if (got !== e) throw new Error(`mt19937_64(20240601): got ${got}, expected ${e}`);
  }
}
