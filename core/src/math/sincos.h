#pragma once
// Internal: sine and cosine of one angle together, as forward kinematics needs them for every
// revolute joint. One shared argument reduction and two short polynomials cost about half of
// separate std::sin and std::cos calls, and the results do not depend on the platform's libm, so
// native and WebAssembly builds agree to the bit.
//
// Reduction: x = n (pi/2) + r with |r| <= pi/4, Cody-Waite in three parts (the first two exact in
// 33 bits), good to well below an ulp for |x| < 2^20 (larger angles fall back to libm). Kernels:
// the fdlibm / FreeBSD msun __kernel_sin and __kernel_cos minimax polynomials on [-pi/4, pi/4]
// (error below 1 ulp). native-tests/sincos_test.cpp checks both against std::sin / std::cos.
// sinCosMany() does a batch of joints in one branch-free loop, which compilers vectorize (two
// angles per SSE2 instruction natively); the quadrant is applied by bit operations for that.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace articulate::detail {

/// Angles at or beyond this magnitude (and NaN, infinities) go to libm: 2^20 pi/2.
constexpr double kSinCosLargest = 1048576.0 * 1.57079632679489661923;

/// sinCos() for |x| < kSinCosLargest only, without the check, so that a loop over many angles
/// has no branch and vectorizes. Other inputs give meaningless values (without undefined
/// behaviour), which sinCosMany() computes and then replaces.
inline void sinCosReduced(double x, double& sine, double& cosine) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Part1 = 1.57079632673412561417e+00;      // first 33 bits of pi/2
  constexpr double kPio2Part2 = 6.07710050630396597660e-11;      // next 33 bits
  constexpr double kPio2Part2Tail = 2.02226624879595063154e-21;  // pi/2 - part1 - part2
  // Round to the nearest integer by the 1.5 * 2^52 shift (exact for |x * 2/pi| < 2^51; needs the
  // default rounding mode, which C++ programs run in, and no -ffast-math reassociation). The
  // shifted sum's low mantissa bits are n in two's complement, so n mod 4 is read from its bits.
  constexpr double kShift = 6755399441055744.0;
  const double shifted = x * kTwoOverPi + kShift;
  const double n = shifted - kShift;
  std::uint64_t quadrant;
  std::memcpy(&quadrant, &shifted, sizeof quadrant);
  const double r = ((x - n * kPio2Part1) - n * kPio2Part2) - n * kPio2Part2Tail;
  const double z = r * r, w = z * z;
  // __kernel_sin(r, 0, 0)
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double sr = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const double s = r + z * r * (S1 + z * sr);
  // __kernel_cos(r, 0)
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double cr = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z, one = 1.0 - hz;
  const double c = one + (((1.0 - one) - hz) + z * cr);
  // Quadrant n mod 4 by bit operations only (so a loop over many angles vectorizes): odd
  // quadrants swap sine and cosine (by XOR with their difference, fewer operations than two
  // selects), quadrants 2 and 3 negate the sine, 1 and 2 the cosine (bit 1 of n + 1 is bit 1 of n
  // XOR bit 0).
  std::uint64_t sBits, cBits;
  std::memcpy(&sBits, &s, sizeof sBits);
  std::memcpy(&cBits, &c, sizeof cBits);
  const std::uint64_t swap = (sBits ^ cBits) & (std::uint64_t{0} - (quadrant & 1));  // 0 when even
  const std::uint64_t sineSign = (quadrant & 2) << 62;
  const std::uint64_t cosineSign = sineSign ^ (quadrant << 63);
  const std::uint64_t sineBits = sBits ^ swap ^ sineSign;
  const std::uint64_t cosineBits = cBits ^ swap ^ cosineSign;
  std::memcpy(&sine, &sineBits, sizeof sine);
  std::memcpy(&cosine, &cosineBits, sizeof cosine);
}

inline void sinCos(double x, double& sine, double& cosine) {
  if (!(std::fabs(x) < kSinCosLargest)) {  // also NaN and infinities
    sine = std::sin(x);
    cosine = std::cos(x);
    return;
  }
  sinCosReduced(x, sine, cosine);
}

// sinCosMany() is inlined even where GCC and Clang judge it too large: the loop then knows that
// its outputs are the caller's own arrays (no alias checks) and the call goes away.
#if defined(__GNUC__)
#define ARTICULATE_SINCOS_MANY_INLINE inline __attribute__((always_inline))
#else
#define ARTICULATE_SINCOS_MANY_INLINE inline
#endif

/// sinCos() of angles[0..count); bit-identical to calling sinCos() on each. Two angles at a time
/// in straight-line code, which compilers pack into one SIMD pair; an odd count ends with the pair
/// of the last two angles, the one before last computed again (the same bits, rewritten): the
/// same packed code, where a scalar tail would take a quarter more instructions than a pair. The
/// range test is a running sum of magnitudes in the same pairs: the sum stays below
/// kSinCosLargest only when every angle does (NaN and infinities make it fail too); otherwise
/// every angle is redone by sinCos(), as a one-off test loop would.
ARTICULATE_SINCOS_MANY_INLINE void sinCosMany(const double* angles, int count, double* sines,
                                              double* cosines) {
  if (count == 1) {
    sinCos(angles[0], sines[0], cosines[0]);
    return;
  }
  double magnitude0 = 0.0, magnitude1 = 0.0;
  int i = 0;
  for (; i + 1 < count; i += 2) {
    sinCosReduced(angles[i], sines[i], cosines[i]);
    sinCosReduced(angles[i + 1], sines[i + 1], cosines[i + 1]);
    magnitude0 += std::fabs(angles[i]);
    magnitude1 += std::fabs(angles[i + 1]);
  }
  if (i < count) {  // odd count: the last pair overlaps the one before
    i = count - 2;
    sinCosReduced(angles[i], sines[i], cosines[i]);
    sinCosReduced(angles[i + 1], sines[i + 1], cosines[i + 1]);
    magnitude1 += std::fabs(angles[i + 1]);
  }
  if (!(magnitude0 + magnitude1 < kSinCosLargest))
    for (int k = 0; k < count; ++k) sinCos(angles[k], sines[k], cosines[k]);
}

}  // namespace articulate::detail
