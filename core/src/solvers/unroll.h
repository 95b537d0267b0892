#pragma once
// Internal: full unrolling of the loops of the fixed-size kernels (solveFixed<K>, the dual sums
// for 3 and 6 rows, the small products). GCC unrolls none of their nested loops by itself, whose
// inner bounds start at the outer index: unrolled, a 6 x 6 solve runs in 366 instructions instead
// of 892, about 2.2x faster. Unrolling reorders nothing within a sum, so the bits are the same.
// GCC and Clang (Emscripten) read the pragma; other compilers get plain loops.

#if defined(__GNUC__) || defined(__clang__)
#define ARTICULATE_UNROLL_FIXED _Pragma("GCC unroll 8")
#else
#define ARTICULATE_UNROLL_FIXED
#endif
