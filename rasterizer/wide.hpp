// The wide path's one door to SIMD: GCC 12's std::experimental::simd (the Parallelism TS v2,
// in libstdc++ and usable from clang 14; no new dependency).
//
// Why this layer (a choice of dependency is argued where it is made). The three candidates
// Debian 12 has:
//   - std::experimental::simd: in the compilers' standard library already (no package, nothing
//     for a course's machine to install); value semantics and operators, so wide code reads
//     like the scalar GLM code it mirrors; the operations are the compiler's vector
//     extensions, which honour -ffp-contract=off (no FMA) and never approximate a division or
//     a square root. Weak points, both met here: fixed_size ABIs whose operators GCC 12 can
//     leave out of line in a large function (process_block is flattened, inline.hpp), and no
//     gather (the sampler reads each lane's texels as 16-byte Float4s and transposes them,
//     below).
//   - Google Highway (libhwy-dev 1.0.3): run-time dispatch and gathers, but a new build
//     dependency, a functional style (Mul(d, a, b)) far from the scalar code a student reads, and
//     MulAdd/ApproximateReciprocal in its vocabulary that must never be used here.
//   - xsimd (libxsimd-dev 8.1): operators too, but also a new dependency, and its batch
//     functions (pow, log, fma) are its own approximations, which would bypass glass_math.hpp.
// The width is fixed at 8 lanes (two quads); the instruction set is a build option.
//
// A WFloat is 8 float lanes. Every operation below is the IEEE operation per lane that the
// scalar code performs (add, subtract, multiply, divide, square root, compare, select), so
// a template written once over a lane type F (float or WFloat) computes, lane for lane, the
// bits its scalar instantiation computes. What would break that is excluded by the build:
// -ffp-contract=off (no fused multiply-add) and no -ffast-math (no approximate reciprocal or
// square root). With AVX2 (the GLASS_SIMD build option, CMakeLists.txt) a WFloat is one
// 256-bit register; on the x86-64 baseline it is two SSE registers: the same bits either way.
//
// Where the standard library has no usable <experimental/simd> (libc++ 14's is declarations
// only, MSVC has none), wide_portable.hpp stands in: the same names, each operation lane by
// lane, so the same bits. The build chooses at configure time (GLASS_LANES, CMakeLists.txt,
// which says which in a message) and defines GLASS_PORTABLE_LANES; without the build, libstdc++
// gets std::experimental::simd and any other library the portable type. Nothing outside this
// file names std::experimental: stdx below is whichever of the two the build chose.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <tuple>
#include <type_traits>

#ifndef GLASS_PORTABLE_LANES
#if defined(__GLIBCXX__) && __has_include(<experimental/simd>)
#define GLASS_PORTABLE_LANES 0
#else
#define GLASS_PORTABLE_LANES 1
#endif
#endif
#if GLASS_PORTABLE_LANES
#include "wide_portable.hpp"
#else
#include <experimental/simd>
#endif

#include "math.hpp"

namespace glass {

#if GLASS_PORTABLE_LANES
namespace stdx = portable_simd;
#else
namespace stdx = std::experimental;
#endif

inline constexpr int kWideLanes = 8;  // two 2x2 quads side by side: a 4x2 block of pixels
using WFloat = stdx::fixed_size_simd<float, kWideLanes>;
using WDouble = stdx::fixed_size_simd<double, kWideLanes>;
using WInt = stdx::fixed_size_simd<std::int32_t, kWideLanes>;
using WMask = WFloat::mask_type;  // one bool per lane; fixed_size masks convert between element types

// The lane-generic vocabulary: one spelling for a scalar (one lane) and for 8 lanes.
inline float select(bool m, float a, float b) { return m ? a : b; }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline std::int32_t select(bool m, std::int32_t a, std::int32_t b) { return m ? a : b; }
template <class T, class A>
inline stdx::simd<T, A> select(const typename stdx::simd<T, A>::mask_type& m, const stdx::simd<T, A>& a,
                               const stdx::simd<T, A>& b) {
  stdx::simd<T, A> r = b;
  stdx::where(m, r) = a;
  return r;
}
inline WFloat select(const WMask& m, const WFloat& a, const WFloat& b) { return select<float, WFloat::abi_type>(m, a, b); }

// all_of, any_of and none_of: Glass's own for one lane (a bool), declared here only, and the
// lane type's for 8 (std::experimental's or the portable type's). libc++'s <experimental/simd>,
// whose all_of(bool) would clash with Glass's, is never used: the portable type stands in for it.
inline bool any_of(bool m) { return m; }
inline bool all_of(bool m) { return m; }
inline bool none_of(bool m) { return !m; }
using stdx::all_of;
using stdx::any_of;
using stdx::none_of;


// Conversions, each the C++ conversion per lane (float(d) rounds to nearest, int(f) truncates).
template <class To, class From>
inline To lane_cast(const From& x) {
  if constexpr (std::is_arithmetic_v<From>) return To(x);
  else return stdx::static_simd_cast<To>(x);
}

// The lane type of the same width with another element: lane_of<double, float> = double,
// lane_of<double, WFloat> = WDouble.
template <class T, class F>
using lane_of = std::conditional_t<std::is_arithmetic_v<F>, T, stdx::fixed_size_simd<T, kWideLanes>>;

// One lane of a wide value, and the lanes from an array.
inline float lane(const WFloat& w, int i) { return w[std::size_t(i)]; }
inline WFloat load_lanes(const float* p) { return WFloat(p, stdx::element_aligned); }
inline void store_lanes(const WFloat& w, float* p) { w.copy_to(p, stdx::element_aligned); }

// std::bit_cast lane by lane (a double's bits as a std::uint64_t, and back): a copy of the
// object's bytes, both types holding their 8 lanes in order and nothing else (hence the
// static_assert; memcpy rather than std::bit_cast, which the TS's simd, not formally trivially
// copyable, does not take). The Parallelism TS alone: libstdc++ 12's __proposed::simd_bit_cast
// is an extension that GCC 11 and libc++ lack. GCC compiles the copy away: pow, log2 and exp2
// (glass_math.hpp) run as fast as with simd_bit_cast under AVX2, faster with SSE2 alone.
template <class To, class From>
[[gnu::always_inline]] inline To bit_cast_lanes(const From& x) {
  static_assert(To::size() == From::size() && sizeof(To) == sizeof(From) &&
                sizeof(typename To::value_type) * To::size() == sizeof(To));
  To to;
  std::memcpy(static_cast<void*>(&to), static_cast<const void*>(&x), sizeof to);
  return to;
}


// GLSL's vectors over 8 lanes: WVec3 is what glm::vec3 is, lane by lane, and each function
// below performs GLM's operations in GLM's order (glm::dot is (x·x' + y·y') + z·z', length is
// sqrt(dot(v, v)), a vector divided by a scalar divides each component), so wide code that
// mirrors scalar GLM code expression for expression computes its bits.
struct WVec2 {
  WFloat x, y;
  vec2 lane(int i) const { return {x[std::size_t(i)], y[std::size_t(i)]}; }
};
struct WVec3 {
  WFloat x, y, z;
  WVec3() = default;
  WVec3(WFloat x_, WFloat y_, WFloat z_) : x(x_), y(y_), z(z_) {}
  explicit WVec3(const vec3& v) : x(v.x), y(v.y), z(v.z) {}  // the same value in every lane
  vec3 lane(int i) const { return {x[std::size_t(i)], y[std::size_t(i)], z[std::size_t(i)]}; }
  void set_lane(int i, const vec3& v) {
    x[std::size_t(i)] = v.x, y[std::size_t(i)] = v.y, z[std::size_t(i)] = v.z;
  }
};
struct WVec4 {
  WFloat x, y, z, w;
  WVec4() = default;
  WVec4(WFloat x_, WFloat y_, WFloat z_, WFloat w_) : x(x_), y(y_), z(z_), w(w_) {}
  WVec4(const WVec3& v, WFloat w_) : x(v.x), y(v.y), z(v.z), w(w_) {}
  explicit WVec4(const vec4& v) : x(v.x), y(v.y), z(v.z), w(v.w) {}
  vec4 lane(int i) const {
    return {x[std::size_t(i)], y[std::size_t(i)], z[std::size_t(i)], w[std::size_t(i)]};
  }
  void set_lane(int i, const vec4& v) {
    x[std::size_t(i)] = v.x, y[std::size_t(i)] = v.y, z[std::size_t(i)] = v.z, w[std::size_t(i)] = v.w;
  }
  WVec3 xyz() const { return {x, y, z}; }  // vec3(v)
};

inline WVec3 operator+(const WVec3& a, const WVec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline WVec3 operator-(const WVec3& a, const WVec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline WVec3 operator-(const WVec3& a) { return {-a.x, -a.y, -a.z}; }
inline WVec3 operator*(const WVec3& a, const WVec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline WVec3 operator*(const WVec3& a, const WFloat& s) { return {a.x * s, a.y * s, a.z * s}; }
inline WVec3 operator*(const WFloat& s, const WVec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline WVec3 operator/(const WVec3& a, const WFloat& s) { return {a.x / s, a.y / s, a.z / s}; }
inline WVec3& operator+=(WVec3& a, const WVec3& b) { return a = a + b; }
inline WVec3& operator*=(WVec3& a, const WVec3& b) { return a = a * b; }
// A uniform (the same vec3 in every lane) against lanes, as GLM would with one lane each.
inline WVec3 operator+(const vec3& a, const WVec3& b) { return WVec3(a) + b; }
inline WVec3 operator-(const vec3& a, const WVec3& b) { return WVec3(a) - b; }
inline WVec3 operator-(const WVec3& a, const vec3& b) { return a - WVec3(b); }
inline WVec3 operator*(const vec3& a, const WVec3& b) { return WVec3(a) * b; }
inline WVec3 operator*(const WVec3& a, const vec3& b) { return a * WVec3(b); }
inline WVec3 operator*(const vec3& a, const WFloat& s) { return WVec3(a) * s; }

inline WVec2 operator+(const WVec2& a, const WVec2& b) { return {a.x + b.x, a.y + b.y}; }
inline WVec2 operator-(const WVec2& a, const WVec2& b) { return {a.x - b.x, a.y - b.y}; }
inline WVec2 operator*(const WVec2& a, const WFloat& s) { return {a.x * s, a.y * s}; }

// std::abs: the sign bit cleared (NaN stays NaN).
inline WFloat abs(const WFloat& v) { return stdx::abs(v); }
inline WFloat dot(const WVec3& a, const WVec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline WFloat length(const WVec3& v) { return stdx::sqrt(dot(v, v)); }
// std::max(a, b) is (a < b) ? b : a, std::min(a, b) is (b < a) ? b : a: the same lanes,
// NaN included (maxps and minps order their operands differently).
inline WFloat max(const WFloat& a, const WFloat& b) { return select(a < b, b, a); }
inline WFloat min(const WFloat& a, const WFloat& b) { return select(b < a, b, a); }
// std::clamp(v, lo, hi): (v < lo) ? lo : (hi < v) ? hi : v.
inline WFloat clamp(const WFloat& v, const WFloat& lo, const WFloat& hi) {
  return select(v < lo, lo, select(hi < v, hi, v));
}
inline WMask isfinite(const WFloat& v) { return stdx::isfinite(v); }
inline WVec3 select(const WMask& m, const WVec3& a, const WVec3& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
// ---- One body, two lane types -------------------------------------------------------------
// Glass's per-fragment arithmetic is written once, as a template over the lane type F: float
// (one pixel, the scalar path a student steps through, plain GLM types) or WFloat (8 pixels).
// Vec2<F>, Vec3<F>, Vec4<F> and Mask<F> name the matching types (glm::vec3 and bool for float,
// WVec3 and WMask for WFloat), and the functions below have a float overload that is the plain
// C++ or GLM operation, so a body such as
//
//   template <class F> F lambert(const Vec3<F>& n, const Vec3<F>& l) { return max(dot(n, l), F(0)); }
//
// reads like the lecture at F = float and computes, lane for lane, the same bits at F = WFloat.
// A branch on a lane value becomes a select; a rare case the common formula does not cover is
// computed by a float function for the lanes that need it (for_each_lane), inside the one body.
template <class F>
struct lane_types;
template <>
struct lane_types<float> {
  template <int L>
  using vec = glm::vec<L, float, glm::defaultp>;
  using vec2 = glm::vec2;
  using vec3 = glm::vec3;
  using vec4 = glm::vec4;
  using mask = bool;
};
template <>
struct lane_types<WFloat> {
  template <int L>
  using vec = std::tuple_element_t<std::size_t(L - 2), std::tuple<WVec2, WVec3, WVec4>>;
  using vec2 = WVec2;
  using vec3 = WVec3;
  using vec4 = WVec4;
  using mask = WMask;
};
template <class F>
using Vec2 = typename lane_types<F>::vec2;
template <class F>
using Vec3 = typename lane_types<F>::vec3;
template <class F>
using Vec4 = typename lane_types<F>::vec4;
template <class F>
using Mask = typename lane_types<F>::mask;

// The lane type of a value: WFloat for WFloat and WVecN, float for float and glm vectors.
template <class T>
using lane_t = std::conditional_t<std::is_same_v<std::remove_cvref_t<T>, WFloat> || std::is_same_v<std::remove_cvref_t<T>, WVec2> ||
                                      std::is_same_v<std::remove_cvref_t<T>, WVec3> || std::is_same_v<std::remove_cvref_t<T>, WVec4>,
                                  WFloat, float>;
// A varying member's type over 8 lanes: float -> WFloat, glm::vecN -> WVecN.
template <class T>
struct wide_counterpart;
template <>
struct wide_counterpart<float> {
  using type = WFloat;
};
template <int L>
struct wide_counterpart<glm::vec<L, float, glm::defaultp>> {
  using type = typename lane_types<WFloat>::template vec<L>;
};
template <class T>
using mask_t = Mask<lane_t<T>>;
template <class F>
inline constexpr bool is_wide = std::is_same_v<F, WFloat>;
// float or WFloat: a function over lanes takes no other type (an int argument converts to float).
template <class F>
concept LaneType = std::is_same_v<F, float> || std::is_same_v<F, WFloat>;

// The float overloads of the wide functions above: each the C++ or GLM operation itself
// (std::max is (a < b) ? b : a, as max() above).
inline float max(float a, float b) { return (a < b) ? b : a; }
inline float min(float a, float b) { return (b < a) ? b : a; }
inline float clamp(float v, float lo, float hi) { return (v < lo) ? lo : (hi < v) ? hi : v; }
inline double max(double a, double b) { return (a < b) ? b : a; }
inline double min(double a, double b) { return (b < a) ? b : a; }
inline bool isfinite(float v) { return std::isfinite(v); }
inline bool isfinite(double v) { return std::isfinite(v); }
inline bool isnan(float v) { return std::isnan(v); }
inline bool isinf(float v) { return std::isinf(v); }
inline float abs(float v) { return std::abs(v); }
inline float sqrt(float v) { return std::sqrt(v); }
inline double sqrt(double v) { return std::sqrt(v); }
inline float floor(float v) { return std::floor(v); }
inline WMask isnan(const WFloat& v) { return stdx::isnan(v); }
inline WMask isinf(const WFloat& v) { return stdx::isinf(v); }
inline WFloat sqrt(const WFloat& v) { return stdx::sqrt(v); }
inline WDouble sqrt(const WDouble& v) { return stdx::sqrt(v); }
// floor in lanes, with floor(−0) = −0 as std::floor (the scalar path's) gives it: libstdc++ 12's
// stdx::floor without SSE4.1's roundps (GLASS_SIMD=baseline) returns +0 for −0, and u − floor(u)
// (repeat wrapping) then has the other sign of zero. ±0 is its own floor, so it is kept as it is.
inline WFloat floor(const WFloat& v) { return select(v == 0.0f, v, stdx::floor(v)); }
inline vec2 select(bool m, const vec2& a, const vec2& b) { return m ? a : b; }
inline vec3 select(bool m, const vec3& a, const vec3& b) { return m ? a : b; }
inline vec4 select(bool m, const vec4& a, const vec4& b) { return m ? a : b; }
inline WVec2 select(const WMask& m, const WVec2& a, const WVec2& b) { return {select(m, a.x, b.x), select(m, a.y, b.y)}; }
inline WVec4 select(const WMask& m, const WVec4& a, const WVec4& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z), select(m, a.w, b.w)};
}

// vec3(v) of a vec4, and glm::normalize(v) in lanes: v * inversesqrt(dot(v, v)), GLM's
// inversesqrt being 1 / sqrt (a float vector normalises with glm::normalize itself).
inline vec3 xyz(const vec4& v) { return vec3(v); }
inline WVec3 xyz(const WVec4& v) { return v.xyz(); }
inline WVec3 normalize(const WVec3& v) { return v * (1.0f / sqrt(dot(v, v))); }

// glm::cross(x, y), component for component as GLM computes it.
inline WVec3 cross(const WVec3& x, const WVec3& y) {
  return {x.y * y.z - y.y * x.z, x.z * y.x - y.z * x.x, x.x * y.y - y.x * x.y};
}

// Lane i of a value (a float or glm vector is its own only lane), and setting it.
inline float lane(float x, int) { return x; }
inline bool lane(bool m, int) { return m; }
inline bool lane(const WMask& m, int i) { return m[std::size_t(i)]; }
inline const vec2& lane(const vec2& v, int) { return v; }
inline const vec3& lane(const vec3& v, int) { return v; }
inline const vec4& lane(const vec4& v, int) { return v; }
inline vec2 lane(const WVec2& v, int i) { return v.lane(i); }
inline vec3 lane(const WVec3& v, int i) { return v.lane(i); }
inline vec4 lane(const WVec4& v, int i) { return v.lane(i); }
inline void set_lane(float& x, int, float v) { x = v; }
inline void set_lane(WFloat& x, int i, float v) { x[std::size_t(i)] = v; }
inline void set_lane(vec3& x, int, const vec3& v) { x = v; }
inline void set_lane(vec4& x, int, const vec4& v) { x = v; }
inline void set_lane(WVec3& x, int i, const vec3& v) { x.set_lane(i, v); }
inline void set_lane(WVec4& x, int i, const vec4& v) { x.set_lane(i, v); }

// How many lanes a mask holds (a bool: 0 or 1), and fn(i) for each lane it holds, in order.
inline int count_lanes(bool m) { return m ? 1 : 0; }
inline int count_lanes(const WMask& m) { return stdx::popcount(m); }
template <class Fn>
[[gnu::always_inline]] inline void for_each_lane(bool m, Fn&& fn) {
  if (m) fn(0);
}
template <class Fn>
[[gnu::always_inline]] inline void for_each_lane(const WMask& m, Fn&& fn) {
  if (none_of(m)) [[likely]]
    return;
  for (int i = 0; i < kWideLanes; ++i)
    if (m[std::size_t(i)]) fn(i);
}

// glm::mat3 * vec3: each row (m[0][i]·x + m[1][i]·y) + m[2][i]·z.
inline WVec3 operator*(const mat3& m, const WVec3& v) {
  return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z, m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
          m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
}
// glm::mat2 * vec2: each row m[0][i]·x + m[1][i]·y.
inline WVec2 operator*(const glm::mat2& m, const WVec2& v) {
  return {m[0][0] * v.x + m[1][0] * v.y, m[0][1] * v.x + m[1][1] * v.y};
}

// ---- Texels: four floats a lane, then lanes -------------------------------------------------
// A texel is 4 floats side by side (glm::vec4); its reads are cheapest as one 16-byte load, not
// four float loads into four channels' lanes. Float4 is such a texel in one register (GCC's and
// clang's vector extension, on every target: SSE, AVX, NEON), with the IEEE operations per
// element that glm::vec4's operators perform one by one, so arithmetic on Float4 gives each
// channel the bits it would get as a float (or as one lane of a WFloat). transpose_lanes turns
// 8 of them (one per lane) into the 4 channels' WFloats: the texels of 8 lanes gathered.
using Float4 = float __attribute__((vector_size(16)));
inline Float4 load_float4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
namespace detail {
using Float8 = float __attribute__((vector_size(32)));
// GCC before 12 has no __builtin_shufflevector (GCC's own __builtin_shuffle takes the indices
// as a vector and cannot join two vectors into a longer one; clang has only the former).
#if defined(__clang__) || __GNUC__ >= 12
#define GLASS_SHUFFLE_VECTOR 1
#define GLASS_SHUFFLE(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#else
#define GLASS_SHUFFLE_VECTOR 0
using Index4 = std::int32_t __attribute__((vector_size(16)));
#define GLASS_SHUFFLE(a, b, ...) __builtin_shuffle(a, b, Index4{__VA_ARGS__})
#endif
// The two halves' channel c (lanes 0-3 from r, 4-7 from r + 4) as 8 floats.
inline void transpose_half(const Float4* r, Float4 (&channel)[4]) {
  const Float4 lo01 = GLASS_SHUFFLE(r[0], r[1], 0, 4, 1, 5), hi01 = GLASS_SHUFFLE(r[0], r[1], 2, 6, 3, 7);
  const Float4 lo23 = GLASS_SHUFFLE(r[2], r[3], 0, 4, 1, 5), hi23 = GLASS_SHUFFLE(r[2], r[3], 2, 6, 3, 7);
  channel[0] = GLASS_SHUFFLE(lo01, lo23, 0, 1, 4, 5), channel[1] = GLASS_SHUFFLE(lo01, lo23, 2, 3, 6, 7);
  channel[2] = GLASS_SHUFFLE(hi01, hi23, 0, 1, 4, 5), channel[3] = GLASS_SHUFFLE(hi01, hi23, 2, 3, 6, 7);
}
inline WFloat join_halves(const Float4& a, const Float4& b) {
  alignas(32) float lanes[kWideLanes];
#if GLASS_SHUFFLE_VECTOR  // one 32-byte store, which the 32-byte load can take from the store buffer
  const Float8 v = GLASS_SHUFFLE(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
  std::memcpy(lanes, &v, sizeof v);
#else
  std::memcpy(lanes, &a, sizeof a);
  std::memcpy(lanes + 4, &b, sizeof b);
#endif
  return load_lanes(lanes);
}
#undef GLASS_SHUFFLE
#undef GLASS_SHUFFLE_VECTOR
}  // namespace detail
// r[l] is lane l's (x, y, z, w): the result's x holds every lane's x, and so on. Moves only.
inline WVec4 transpose_lanes(const Float4 (&r)[kWideLanes]) {
  Float4 low[4], high[4];
  detail::transpose_half(&r[0], low);
  detail::transpose_half(&r[4], high);
  return {detail::join_halves(low[0], high[0]), detail::join_halves(low[1], high[1]),
          detail::join_halves(low[2], high[2]), detail::join_halves(low[3], high[3])};
}

}  // namespace glass
