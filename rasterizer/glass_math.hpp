// Glass's own log2, exp2 and pow, the transcendental functions a fragment shader calls (pow
// for the specular lobe, log2 for the texture LOD). The scalar path is the specification and
// the wide path is proven equal (docs/pipeline.md, 2x2 quads): each function is written once, as a
// template over the lane type F (float, or WFloat's 8 lanes), and both the scalar and the
// wide overload call that template, so the two give the same bits by construction. Nothing
// here calls the C library: glibc's powf is not the same function in its FMA and its SSE2
// builds, and an image must not depend on which one a machine loads. Only IEEE +, -, *, /,
// comparisons, selects, conversions and integer operations on the representation are used
// (no fused multiply-add: the build says -ffp-contract=off). Nothing branches per lane: a
// call takes one branch, on whether any of its lanes holds a special value; if one does,
// those lanes are given harmless arguments and their value from the table below is selected
// afterwards (see pow_lanes).
//
// Method. Every function works in double inside and rounds to float once, at the end, so
// the float result is the correctly rounded one unless the true value lies within the double
// error of a midpoint between two floats. That error is at most ~6e-16 relative for log2 and
// exp2 and grows with |y log2 x| for pow, to ~7e-14 where the result nears 2^+-128 (against
// 3e-8, half a float ulp): at most 0.5 + 1e-6 ulp always. In the test's sweeps (~150 million
// inputs) every result is the correctly rounded one, except where the true value is itself
// a midpoint (pow(1 + 2^-12, 2); many denormal pow results): those may round either way.
//
//   log2(x) = e + log2(m),   x = 2^e m,  m in [sqrt(1/2), sqrt(2))        (from the bits)
//   log2(m) = (2/ln 2) atanh(s) = s P(s^2),   s = (m - 1)/(m + 1),  |s| <= 3 - 2 sqrt(2)
//             P: degree 6 in z = s^2, minimax for relative error over z in [0, (3 - 2 sqrt 2)^2]
//             (series 2/ln2 (1 + z/3 + z^2/5 + ...) needs degree 10 for the same accuracy),
//             max relative error 1.7e-16 (2.0e-16 with the coefficients rounded to double).
//   exp2(t)  = 2^n 2^r,  n = round-to-nearest(t),  r = t - n in [-1/2, 1/2]  (exact)
//   2^r      = 1 + r Q(r),  Q: degree 9 (so 2^r by degree 10), minimax for the relative error
//             of 2^r over [-1/2, 1/2], max 2.2e-16; the constant term is exactly 1 so that
//             2^k is exact for integer k. (Taylor of e^(r ln 2) would need degree 12.)
//   pow(x,y) = exp2(y log2(x)), both halves and the product in double.
// The coefficients were found by the Remez exchange algorithm in 60-digit arithmetic (mpmath)
// and are written as hexadecimal literals, so they are exactly the doubles that were checked.
// Float inputs, denormals included, are normal numbers once converted to double, and 2^n is
// built from its exponent bits for n in [-200, 200] (t is clamped there first; every float
// result outside is 0 or inf), so p * 2^n is exact in double and the one float rounding
// gives the correctly rounded denormal, or 0 or inf, as IEEE conversion does.
//
// Special values (C99 Annex F for x >= 0; GLSL leaves pow undefined for x < 0):
//
//   log2(+-0) = -inf        log2(x < 0) = NaN       log2(+inf) = +inf     log2(NaN) = NaN
//   log2(1) = +0            log2(2^k) = k exactly   denormal x: correct
//   exp2(-inf) = +0         exp2(+inf) = +inf       exp2(NaN) = NaN       exp2(0) = 1
//   exp2(k) = 2^k exactly for integer k in [-149, 127]; overflow -> +inf; underflow -> the
//   correctly rounded denormal, then +0
//   pow(x, +-0) = 1 for every x, NaN included     pow(1, y) = 1 for every y, NaN included
//   pow(+-0, y > 0) = +0    pow(+-0, y < 0) = +inf  (-0 is taken as +0: no odd-integer sign)
//   pow(+inf, y > 0) = +inf pow(+inf, y < 0) = +0
//   pow(x > 0, +inf) = +inf if x > 1, +0 if x < 1;  pow(x > 0, -inf) = +0 if x > 1, +inf if x < 1
//   pow(x < 0, y) = NaN for y != 0 (C99 would give a real result for integer y; GLSL says
//   undefined, and a shader that relies on it is wrong on real GPUs too)
//   pow(NaN, y != 0) = pow(x != 1, NaN) = NaN
// Every NaN result is the default quiet NaN (0x7fc00000), whatever the arguments' payloads:
// which operand's payload x + y keeps is the compiler's choice (it may swap them), and a NaN
// should be the same bits in every build too.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

#include "wide.hpp"

namespace glass {

namespace detail {

using WUInt64 = stdx::fixed_size_simd<std::uint64_t, kWideLanes>;

// The bits of a double as an unsigned integer, and back (std::bit_cast per lane). Unsigned,
// so that the exponent arithmetic below wraps as intended and shifts are logical (AVX2 has
// a packed logical 64-bit shift, not an arithmetic one).
[[gnu::always_inline]] inline std::uint64_t bits_of_double(double x) { return std::bit_cast<std::uint64_t>(x); }
[[gnu::always_inline]] inline WUInt64 bits_of_double(const WDouble& x) {
  return bit_cast_lanes<WUInt64>(x);
}
[[gnu::always_inline]] inline double double_from_bits(std::uint64_t i) { return std::bit_cast<double>(i); }
[[gnu::always_inline]] inline WDouble double_from_bits(const WUInt64& i) {
  return bit_cast_lanes<WDouble>(i);
}

// select (wide.hpp), forced inline: GCC otherwise keeps wide.hpp's select out of line here,
// and a call per select (8 lanes through memory) costs more than the arithmetic. min and max
// are a < b ? a : b and a > b ? a : b, as std::experimental::min/max are (vminpd, vmaxpd),
// and only ever see finite values here. (GCC 12 calls libstdc++'s min/max out of line, built
// with other math flags; still faster here than a compare and a select through a bitmask.)
template <class T>
[[gnu::always_inline]] inline T pick(bool m, T a, T b) {
  return m ? a : b;
}
template <class T, class A>
[[gnu::always_inline]] inline stdx::simd<T, A> pick(const typename stdx::simd<T, A>::mask_type& m,
                                                    const stdx::simd<T, A>& a, stdx::simd<T, A> b) {
  stdx::where(m, b) = a;
  return b;
}
[[gnu::always_inline]] inline double min_lanes(double a, double b) { return a < b ? a : b; }
[[gnu::always_inline]] inline double max_lanes(double a, double b) { return a > b ? a : b; }
[[gnu::always_inline]] inline WDouble min_lanes(const WDouble& a, const WDouble& b) { return stdx::min(a, b); }
[[gnu::always_inline]] inline WDouble max_lanes(const WDouble& a, const WDouble& b) { return stdx::max(a, b); }

// log2(x) in double for a positive, finite, normal double x (every float but 0 converts to one).
template <class D>
[[gnu::always_inline]] inline D log2_positive(const D& x) {
  using U = lane_of<std::uint64_t, D>;
  constexpr std::uint64_t sqrt_half_bits = 0x3fe6a09e667f3bcdu;  // the double nearest sqrt(1/2)
  constexpr std::uint64_t one_bits = 0x3ff0000000000000u;        // 1.0: exponent field 1023
  // Subtracting sqrt(1/2)'s bits borrows from the exponent field exactly when the mantissa is
  // below sqrt(2)'s (fdlibm's e_log.c reduction): k - 1023 = e with x / 2^e in [sqrt(1/2), sqrt 2).
  // Adding 1023 in the exponent field first keeps the sum positive, so the shift is logical.
  const U bits = bits_of_double(x);
  const U k = (bits - U(sqrt_half_bits) + U(one_bits)) >> 52;
  const D m = double_from_bits(bits - (k << 52) + U(one_bits));
  // e = k - 1023 as a double without a 64-bit integer conversion (none in AVX2): 2^52 + k has
  // k in its low mantissa bits, and the subtraction is exact.
  const D e = double_from_bits(k | U(0x4330000000000000u)) - D(0x1p52 + 1023.0);
  const D f = m - D(1);  // exact (Sterbenz: m in [1/2, 2])
  const D s = f / (D(2) + f);
  const D z = s * s;
  const D p = D(0x1.71547652b82ffp+1) +
              z * (D(0x1.ec709dc39c9e6p-1) +
                   z * (D(0x1.2776c516a93c0p-1) +
                        z * (D(0x1.a617567728f2ap-2) +
                             z * (D(0x1.484fac1e59058p-2) +
                                  z * (D(0x1.0bb7be182d5bap-2) + z * D(0x1.f184c1f5a882cp-3))))));
  return e + s * p;  // m = 1 gives s = 0 and e + 0: log2(2^k) = k exactly, log2(1) = +0
}

// 2^t in double for a finite double t.
template <class D>
[[gnu::always_inline]] inline D exp2_finite(const D& t_in) {
  using U = lane_of<std::uint64_t, D>;
  // 2^-200 and 2^200 are already 0 and inf as floats, and keep 2^n a normal double.
  const D t = min_lanes(max_lanes(t_in, D(-200)), D(200));
  // Adding 1.5 * 2^52 rounds t to an integer in the current (nearest-even) mode and leaves
  // that integer in the low mantissa bits; subtracting it again gives n as a double.
  constexpr double shifter = 0x1.8p52;
  const D big = t + D(shifter);
  const D n = big - D(shifter);
  const D r = t - n;  // exact: in [-1/2, 1/2]
  const D q = D(0x1.62e42fefa3a12p-1) +
              r * (D(0x1.ebfbdff82c431p-3) +
                   r * (D(0x1.c6b08d703e17ap-5) +
                        r * (D(0x1.3b2ab6fbd6d03p-7) +
                             r * (D(0x1.5d87fe9b8f035p-10) +
                                  r * (D(0x1.4309126c013f3p-13) +
                                       r * (D(0x1.ffcb58ca1f571p-17) +
                                            r * (D(0x1.62c147a3496dfp-20) +
                                                 r * (D(0x1.b671b301af920p-24) + r * D(0x1.e3a906fca2244p-28)))))))));
  const D p = D(1) + r * q;
  // 2^n from its exponent field: n + 1023 in [823, 1223], with n = bits(big) - bits(1.5 * 2^52).
  const U biased = bits_of_double(big) - U(bits_of_double(shifter)) + U(1023);
  return p * double_from_bits(biased << 52);  // exact: a power of two, no double underflow
}

// Each function below computes its ordinary lanes (positive finite x, finite y) with the
// algorithm above and nothing else. Only when some lane is special are the special lanes
// given harmless arguments first and their table value (header comment) selected after:
// the test is of the whole batch, one branch, never per lane, and changes no lane's bits.
inline constexpr float kFloatInf = std::numeric_limits<float>::infinity();
inline constexpr float kFloatNaN = std::numeric_limits<float>::quiet_NaN();

template <class F>
[[gnu::always_inline]] inline F log2_lanes(const F& x) {
  using D = lane_of<double, F>;
  const auto ordinary = x > F(0) && x < F(kFloatInf);  // false for NaN
  const bool all_ordinary = all_of(ordinary);
  const F safe = all_ordinary ? x : pick(ordinary, x, F(1));
  const F r = lane_cast<F>(log2_positive(lane_cast<D>(safe)));
  if (all_ordinary) return r;
  F special = pick(x == F(0), F(-kFloatInf), F(kFloatNaN));  // NaN for x < 0 and x NaN
  special = pick(x == F(kFloatInf), F(kFloatInf), special);
  return pick(ordinary, r, special);
}

template <class F>
[[gnu::always_inline]] inline F exp2_lanes(const F& x) {
  using D = lane_of<double, F>;
  const auto ordinary = x - x == F(0);  // finite
  const bool all_ordinary = all_of(ordinary);
  const F safe = all_ordinary ? x : pick(ordinary, x, F(0));
  const F r = lane_cast<F>(exp2_finite(lane_cast<D>(safe)));
  if (all_ordinary) return r;
  const F special = pick(x != x, F(kFloatNaN), pick(x > F(0), F(kFloatInf), F(0)));
  return pick(ordinary, r, special);
}

template <class F>
[[gnu::always_inline]] inline F pow_lanes(const F& x, const F& y) {
  using D = lane_of<double, F>;
  const auto x_ordinary = x > F(0) && x < F(kFloatInf);
  const auto ordinary = x_ordinary && y - y == F(0);
  const bool all_ordinary = all_of(ordinary);
  const F safe_x = all_ordinary ? x : pick(ordinary, x, F(1));
  const F safe_y = all_ordinary ? y : pick(ordinary, y, F(0));
  // |t| < 2^128 * 150: finite, and exp2 clamps it.
  const F r = lane_cast<F>(exp2_finite(lane_cast<D>(safe_y) * log2_positive(lane_cast<D>(safe_x))));
  if (all_ordinary) return r;
  // Special lanes, in increasing priority. y = +-inf with x > 0: 0 or inf by which side of
  // 1 x is (x = 1 is caught last); x = +-0 and x = +inf by the sign of y.
  F special = pick((x > F(1)) == (y > F(0)), F(kFloatInf), F(0));
  special = pick(x == F(0), pick(y > F(0), F(0), F(kFloatInf)), special);
  special = pick(x == F(kFloatInf), pick(y > F(0), F(kFloatInf), F(0)), special);
  special = pick(x < F(0) || x != x || y != y, F(kFloatNaN), special);
  special = pick(x == F(1) || y == F(0), F(1), special);
  return pick(ordinary, r, special);
}

}  // namespace detail

// Forced inline like everything above: a call per fragment (clang declines to inline these
// otherwise) cost clang's scalar pow 4 times its inlined time in a loop.
[[gnu::always_inline]] inline float log2(float x) { return detail::log2_lanes(x); }
[[gnu::always_inline]] inline WFloat log2(const WFloat& x) { return detail::log2_lanes(x); }
[[gnu::always_inline]] inline float exp2(float x) { return detail::exp2_lanes(x); }
[[gnu::always_inline]] inline WFloat exp2(const WFloat& x) { return detail::exp2_lanes(x); }
[[gnu::always_inline]] inline float pow(float x, float y) { return detail::pow_lanes(x, y); }
[[gnu::always_inline]] inline WFloat pow(const WFloat& x, const WFloat& y) { return detail::pow_lanes(x, y); }

}  // namespace glass
