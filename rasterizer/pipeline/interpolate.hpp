// Interpolation: from a pixel's edge values to its depth and varyings.
//
// Screen-space barycentrics λ_i = E_i / (2·area) are exact ratios of integers.
// Depth (z/w) is affine in screen space, so it is interpolated with λ directly.
// A perspective-correct varying a is affine in screen space only after dividing by w:
//   a = Σ λ_i a_i q_i / Σ λ_i q_i,  q_i = 1/w_i
// (Heckbert and Moreton, "Interpolation for polygon texture mapping and shading", 1991),
// i.e. a = Σ μ_i a_i with the perspective-corrected barycentrics μ_i = λ_i q_i / Σ λ_j q_j.
// Both are evaluated as a_0 + μ_1 (a_1 − a_0) + μ_2 (a_2 − a_0), the same sum since the
// weights add up to 1, but exact for a value that is the same at the three vertices
// (float weights do not add up to exactly 1).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "../wide.hpp"
#include "inline.hpp"
#include "options.hpp"
#include "rasterize_halfspace.hpp"
#include "setup.hpp"

namespace glass {

// Everything from the barycentrics on is written once over the lane type (wide.hpp): λ and μ
// are a vec3 for one pixel (process_fragment, the code to step through) or a WVec3 for a block
// of 8 (process_block, wide_fragment.hpp), and each lane computes the bits its pixel would.

template <int N>
GLASS_INLINE_FRAGMENT inline vec3 screen_barycentrics(const Triangle<N>& t, const EdgeValues& e) {
  return vec3(float(e[0]), float(e[1]), float(e[2])) * t.inv_area2;
}

template <int N, class V>
GLASS_INLINE_FRAGMENT inline lane_t<V> interpolate_depth(const Triangle<N>& t, const V& lambda) {
  using F = lane_t<V>;
  return clamp(t.z[0] + lambda.y * t.z_deltas[0] + lambda.z * t.z_deltas[1], F(0.0f), F(1.0f));
}

// Σ λ_i q_i, the perspective divide's denominator.
template <int N, class V>
GLASS_INLINE_FRAGMENT inline lane_t<V> perspective_denominator(const Triangle<N>& t, const V& lambda) {
  return lambda.x * t.q[0] + lambda.y * t.q[1] + lambda.z * t.q[2];
}

namespace detail {
// varying_weights where 1/Σ λ q is not finite: Σ λ q below 1/FLT_MAX (w up to 3.4e38 makes
// q = 1/w a denormal), so 1/Σ is infinite and r·∞ gives NaN for a zero r_i. In double the same
// quotient is finite, in [0, 1] (some λ_i >= 1/3 inside the triangle, every q_i > 0), so μ stays
// a weight (fuzz/: rasterizer).
template <int N>
vec3 varying_weights_in_double(const Triangle<N>& t, const vec3& lambda) {
  const glm::dvec3 rd(double(lambda[0]) * t.q[0], double(lambda[1]) * t.q[1], double(lambda[2]) * t.q[2]);
  return vec3(rd / (rd[0] + rd[1] + rd[2]));
}
}  // namespace detail

// The weights the varyings are blended with (unused for flat interpolation): λ itself, or the
// perspective-corrected μ_i = λ_i q_i / Σ λ_j q_j. `active`: the lanes whose rare case is taken.
template <int N, class V>
GLASS_INLINE_FRAGMENT inline V varying_weights(const Triangle<N>& t, const V& lambda, Interpolation mode,
                                               const mask_t<V>& active = mask_t<V>(true)) {
  if (mode != Interpolation::perspective) return lambda;
  const V r(lambda.x * t.q[0], lambda.y * t.q[1], lambda.z * t.q[2]);
  const lane_t<V> inv = 1.0f / (r.x + r.y + r.z);
  const auto rare = active && !isfinite(inv);
  if (none_of(rare)) [[likely]]
    return r * inv;
  V mu = r * inv;
  for_each_lane(rare, [&](int i) { set_lane(mu, i, detail::varying_weights_in_double(t, lane(lambda, i))); });
  return mu;
}

// a_0 + μ_1 (a_1 − a_0) + μ_2 (a_2 − a_0) for each of the N floats, into out[0, N).
template <int N, class V, class Out>
GLASS_INLINE_FRAGMENT inline void interpolate_varyings_into(const Triangle<N>& t, const V& mu, Out& out) {
  for (int k = 0; k < N; ++k)
    out[std::size_t(k)] = t.varyings[0][std::size_t(k)] + mu.y * t.varying_deltas[0][std::size_t(k)] +
                          mu.z * t.varying_deltas[1][std::size_t(k)];
}

template <int N>
GLASS_INLINE_FRAGMENT inline Floats<N> interpolate_varyings(const Triangle<N>& t, const vec3& mu, Interpolation mode) {
  if (mode == Interpolation::flat) return t.provoking;
  Floats<N> out;
  interpolate_varyings_into(t, mu, out);
  return out;
}

namespace detail {
// varying_derivatives in double, for one pixel whose float result overflowed: with 1/w spanning
// 1e20 (w clipped at kMinW) to 1e-35 in one triangle, q_i g_i / D reaches 1e65, and ∞ − ∞ is NaN.
// The same formulas in double keep every intermediate finite, so the result is the correctly
// rounded derivative: ±∞ only where the true value is beyond float's range, never NaN (fuzz/: the
// rasterizer target).
template <int N>
Floats<N> varying_derivatives_in_double(const Triangle<N>& t, const vec3& lambda, const vec3& mu, Interpolation mode,
                                        int axis) {
  Floats<N> out{};
  double dmu_wide[3], g_wide[3];
  for (int i = 0; i < 3; ++i)
    g_wide[i] = double(axis == 0 ? t.edges[i].a : t.edges[i].b) * double(kSubpixelScale) / double(t.area2);
  for (int i = 0; i < 3; ++i) dmu_wide[i] = g_wide[i];
  if (mode == Interpolation::perspective) {
    double d = 0, dd = 0;
    for (int i = 0; i < 3; ++i) d += double(lambda[i]) * t.q[i], dd += g_wide[i] * t.q[i];
    for (int i = 0; i < 3; ++i) dmu_wide[i] = (t.q[i] * g_wide[i] - double(mu[i]) * dd) / d;
  }
  for (int k = 0; k < N; ++k)
    out[k] = float(dmu_wide[1] * t.varying_deltas[0][k] + dmu_wide[2] * t.varying_deltas[1][k]);
  return out;
}
}  // namespace detail

// The exact derivative of each interpolated varying along window x (axis 0) or y
// (axis 1, downwards: the next row), per pixel, into out[0, N). With g_i = dλ_i/dx (constant
// over the triangle) and D = Σ λ_j q_j, the quotient rule gives
//   dμ_i/dx = q_i g_i / D − μ_i (Σ g_j q_j) / D.
// A lane of `lanes` whose float result is not finite takes the double formulas.
template <int N, class V, class Out>
void varying_derivatives_into(const Triangle<N>& t, const V& lambda, const V& mu, Interpolation mode, int axis,
                              Out& out, const mask_t<V>& lanes = mask_t<V>(true)) {
  using F = lane_t<V>;
  for (int k = 0; k < N; ++k) out[std::size_t(k)] = F(0.0f);
  if (mode == Interpolation::flat) return;
  float g[3];
  for (int i = 0; i < 3; ++i)
    g[i] = float(double(axis == 0 ? t.edges[i].a : t.edges[i].b) * double(kSubpixelScale) / double(t.area2));
  F dmu1(g[1]), dmu2(g[2]);
  if (mode == Interpolation::perspective) {
    const F d = perspective_denominator(t, lambda);
    const float dd = g[0] * t.q[0] + g[1] * t.q[1] + g[2] * t.q[2];
    dmu1 = (t.q[1] * g[1] - mu.y * dd) / d;
    dmu2 = (t.q[2] * g[2] - mu.z * dd) / d;
  }
  // Σ dμ_i = 0, so d/dx (a_0 + μ_1 Δ_1 + μ_2 Δ_2) = dμ_1 Δ_1 + dμ_2 Δ_2.
  mask_t<V> finite(true);
  for (int k = 0; k < N; ++k) {
    out[std::size_t(k)] = dmu1 * t.varying_deltas[0][std::size_t(k)] + dmu2 * t.varying_deltas[1][std::size_t(k)];
    finite = finite && isfinite(out[std::size_t(k)]);
  }
  for_each_lane(lanes && !finite, [&](int i) {
    const Floats<N> d = detail::varying_derivatives_in_double(t, lane(lambda, i), lane(mu, i), mode, axis);
    for (int k = 0; k < N; ++k) set_lane(out[std::size_t(k)], i, d[std::size_t(k)]);
  });
}

template <int N>
Floats<N> varying_derivatives(const Triangle<N>& t, const vec3& lambda, const vec3& mu, Interpolation mode, int axis) {
  Floats<N> out;
  varying_derivatives_into(t, lambda, mu, mode, axis, out);
  return out;
}

}  // namespace glass

namespace glass {

// The varyings as interpolated at the centre of pixel (x, y), inside the triangle or not:
// what a GPU's helper invocation in a 2x2 quad computes. Where the perspective divide
// has no meaning so far outside (Σ λ q <= 0: past the horizon), it returns the
// screen-space (noperspective) extrapolation instead: finite, never NaN.
template <int N>
Floats<N> varyings_at(const Triangle<N>& t, int x, int y, Interpolation mode) {
  const std::int64_t cx = std::int64_t(x) * kSubpixelScale + kSubpixelScale / 2;
  const std::int64_t cy = std::int64_t(y) * kSubpixelScale + kSubpixelScale / 2;
  const EdgeValues e{t.edges[0].at(cx, cy), t.edges[1].at(cx, cy), t.edges[2].at(cx, cy)};
  const vec3 lambda = screen_barycentrics(t, e);
  if (mode == Interpolation::perspective && !(lambda[0] * t.q[0] + lambda[1] * t.q[1] + lambda[2] * t.q[2] > 0))
    return interpolate_varyings(t, lambda, Interpolation::noperspective);
  return interpolate_varyings(t, varying_weights(t, lambda, mode), mode);
}

// varyings_at in double, for quad_derivatives when float overflows: far outside a sliver
// λ reaches 2^58 and an extrapolated varying passes float's range on both pixels of the quad,
// whose difference ∞ − ∞ is NaN. Here every intermediate stays finite (|λ q / Σ λ q| and the
// varyings are bounded far below 1e308), so the difference is finite before it is rounded.
template <int N>
std::array<double, N> varyings_at_wide(const Triangle<N>& t, int x, int y, Interpolation mode) {
  std::array<double, N> out;
  if (mode == Interpolation::flat) {
    for (int k = 0; k < N; ++k) out[k] = t.provoking[k];
    return out;
  }
  const std::int64_t cx = std::int64_t(x) * kSubpixelScale + kSubpixelScale / 2;
  const std::int64_t cy = std::int64_t(y) * kSubpixelScale + kSubpixelScale / 2;
  double mu[3];
  for (int i = 0; i < 3; ++i) mu[i] = double(t.edges[i].at(cx, cy)) / double(t.area2);
  if (mode == Interpolation::perspective) {
    const double d = mu[0] * t.q[0] + mu[1] * t.q[1] + mu[2] * t.q[2];
    if (d > 0)
      for (int i = 0; i < 3; ++i) mu[i] = mu[i] * t.q[i] / d;
  }
  for (int k = 0; k < N; ++k)
    out[k] = t.varyings[0][k] + mu[1] * t.varying_deltas[0][k] + mu[2] * t.varying_deltas[1][k];
  return out;
}

// Which pixels of the 2x2 quad that pixel (x, y) belongs to (the quad at even coordinates, as
// a GPU shades them) the triangle covers: bit k for pixel ((x & ~1) + k % 2, (y & ~1) + k / 2).
// The others are the quad's helper lanes: shaded for the differences, never written.
template <int N>
unsigned quad_coverage(const Triangle<N>& t, int x, int y) {
  unsigned bits = 0;
  for (int k = 0; k < 4; ++k) bits |= unsigned(covers_centre(t.edges, (x & ~1) + k % 2, (y & ~1) + k / 2)) << k;
  return bits;
}

// GPU-style derivatives (GLSL's dFdxFine, dFdyFine): the difference across the 2x2 quad
// that pixel (x, y) belongs to, along x (axis 0) or y (axis 1, downwards). Never NaN: where
// the float difference is not finite it is taken again in double (±∞ only if it truly is).
template <int N>
Floats<N> quad_derivatives(const Triangle<N>& t, int x, int y, Interpolation mode, int axis) {
  const int x0 = axis == 0 ? (x & ~1) : x, y0 = axis == 1 ? (y & ~1) : y;
  const Floats<N> a = varyings_at(t, x0, y0, mode);
  const Floats<N> b = varyings_at(t, x0 + (axis == 0), y0 + (axis == 1), mode);
  Floats<N> d;
  bool finite = true;
  for (int k = 0; k < N; ++k) {
    d[k] = b[k] - a[k];
    finite = finite && std::isfinite(d[k]);
  }
  if (finite) return d;
  const std::array<double, N> aw = varyings_at_wide(t, x0, y0, mode);
  const std::array<double, N> bw = varyings_at_wide(t, x0 + (axis == 0), y0 + (axis == 1), mode);
  for (int k = 0; k < N; ++k) d[k] = float(bw[k] - aw[k]);
  return d;
}

}  // namespace glass
