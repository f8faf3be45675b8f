// The wide path's one door to SIMD: GCC 12's std::experimental::simd (the Parallelism TS v2,
// in libstdc++ and usable from clang 14; no new dependency).
//
// Why this layer (the choice DESIGN.md asks to be argued; DESIGN.md lives outside the
// repository, so the argument is kept here). The three candidates Debian 12 has:
//   - std::experimental::simd: in the compilers' standard library already (no package, nothing
//     for a course's machine to install); value semantics and operators, so wide code reads
//     like the scalar GLM code it mirrors; the operations are the compiler's vector
//     extensions, which honour -ffp-contract=off (no FMA) and never approximate a division or
//     a square root. Weak points, both met here: fixed_size ABIs whose operators GCC 12 can
//     leave out of line in a large function (process_block is flattened, inline.hpp), and no
//     gather (texels are read lane by lane).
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
#pragma once

#include <bit>
#include <cstdint>
#include <experimental/simd>

#include "math.hpp"

namespace glass {

namespace stdx = std::experimental;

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
// glm::mat3 * vec3: each row (m[0][i]·x + m[1][i]·y) + m[2][i]·z.
inline WVec3 operator*(const mat3& m, const WVec3& v) {
  return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z, m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
          m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
}

}  // namespace glass
