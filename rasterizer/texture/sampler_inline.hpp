// The sampler's per-fragment path, inline (included by sampler.hpp; see sampler.cpp for the
// rest and for the formulas' sources). Inlining changes no arithmetic (-ffp-contract=off): the
// same operations in the same order as when these were out-of-line calls, so the same bits.
//
// Written once over the lane type (wide.hpp, "One body, two lane types"): texture(),
// texture_lod() and texture_grad() take uv as a glm::vec2 (one fragment) or a WVec2 (8 lanes,
// with the mask of lanes to read), and the arithmetic they share (the wrap's reduction, the
// level of detail, its clamp, the bilinear and trilinear blends) is one template each. In lanes
// the texels of the common filters are gathered (each lane's four as 16-byte loads, blended as a
// Float4 and transposed into channels, filter_bilinear): bilinear at
// one level, and trilinear where every active lane reads the same two levels, when every lane's
// four texels lie inside the level. Anything else (nearest filters, mixed magnification and
// minification in one block, lanes on different levels, footprints over the edge, anisotropy)
// reads each active lane through the float function. Either way every lane reads the texels the
// one-fragment path reads, with the same weights, and counts what it counts (texture samples,
// texels fetched).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "../glass_math.hpp"
#include "../wide.hpp"
#include "../pipeline/counters.hpp"
#include "../pipeline/trace.hpp"

namespace glass {

namespace detail {

// sampler.cpp: the four texels of a bilinear footprint that wrapping or the border reaches
// (texel_at for each); and a traced sample's texels and inputs.
void bilinear_texels_at_edge(const MipLevel& level, int i, int j, const SamplerState& s, vec4 (&t)[4]);
void trace_bilinear(const MipLevel& level, int i, int j, float fx, float fy, const SamplerState& s);
void trace_sample(vec2 uv, float lambda);
vec4 texture_grad_anisotropic(const Sampler2D& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy, float px, float py);

// The coordinate brought into one period before it is scaled to texels, so that
// u = 1e6 + 0.25 reads what u = 0.25 reads (to float precision) and no index overflows:
// repeat into [0, 1), mirrored repeat into [0, 2), the clamps into [−1, 2] (enough to
// reach every texel and the border). NaN reads as 0; an infinity clamps to its edge
// under the clamps, and reads as 0 under the repeats (it has no fraction).
template <class F>
inline F reduce(const F& u, Wrap wrap) {
  F r = u;
  switch (wrap) {
    case Wrap::repeat: r = select(isinf(u), F(0.0f), u - floor(u)); break;
    case Wrap::mirrored_repeat: r = select(isinf(u), F(0.0f), u - 2.0f * floor(u * 0.5f)); break;
    case Wrap::clamp_to_edge:
    case Wrap::clamp_to_border: r = clamp(u, F(-1.0f), F(2.0f)); break;
  }
  return select(isnan(u), F(0.0f), r);
}

// |d| in level-0 texels, in double (no overflow for any float d); NaN gives +infinity.
template <class V2>
inline lane_t<V2> length_in_texels(const Texture& t, V2 d) {
  using F = lane_t<V2>;
  using D = lane_of<double, F>;
  const D x = lane_cast<D>(d.x) * double(t.width()), y = lane_cast<D>(d.y) * double(t.height());
  const F r = lane_cast<F>(sqrt(x * x + y * y));
  return select(isnan(r), F(std::numeric_limits<float>::infinity()), r);  // NaN iff the double was NaN
}

// λ + bias clamped to [min_lod, max_lod]: std::clamp's result wherever min_lod <= max_lod and
// nothing is NaN. Defined for every SamplerState a shader may hold (settings.hpp): a NaN λ or
// lod_bias gives the coarsest level (as a NaN footprint does), a NaN bound is no bound, and
// min_lod > max_lod gives max_lod (D3D's order, min(max(λ, min_lod), max_lod)).
template <class F>
inline F clamp_lod(const F& lambda, const SamplerState& s) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  F l = select(isnan(lambda), F(inf), lambda) + s.lod_bias;
  l = select(isnan(l), F(inf), l);
  l = select(l < s.min_lod, F(s.min_lod), l);
  l = select(l > s.max_lod, F(s.max_lod), l);
  return l;
}

// The blends, each once: a + (b − a)·f is written a·(1 − f) + b·f (GL's equation 8.11), for a
// texel (vec4) or one channel of 8 lanes.
template <class T, class F>
inline T blend(const T& a, const T& b, const F& f) {
  return a * (1.0f - f) + b * f;
}
// Bilinear: t0 t1 the lower row, t2 t3 the upper, fx and fy the fractions (equation 8.11).
template <class T, class F>
inline T blend_bilinear(const T& t0, const T& t1, const T& t2, const T& t3, const F& fx, const F& fy) {
  return blend(blend(t0, t1, fx), blend(t2, t3, fx), fy);
}

inline vec4 filter_level(const MipLevel& level, vec2 uv, const SamplerState& s, Filter filter) {
  return filter == Filter::nearest ? sample_nearest(level, uv, s) : sample_bilinear(level, uv, s);
}

// Minification at level of detail λ > 0 (GL 4.6, section 8.14.3).
inline vec4 minify(const Texture& t, vec2 uv, float lod, const SamplerState& s) {
  const int last = t.level_count() - 1;
  switch (s.mip_filter) {
    case MipFilter::none: return filter_level(t.level(0), uv, s, s.min_filter);
    case MipFilter::nearest: {
      // d = ceil(λ + 1/2) − 1 for λ > 1/2, else 0 (equation 8.26), at most the last level.
      const int d = lod > 0.5f ? int(std::min(std::ceil(lod + 0.5f) - 1.0f, float(last))) : 0;
      return filter_level(t.level(d), uv, s, s.min_filter);
    }
    case MipFilter::linear: {
      if (lod >= float(last)) return filter_level(t.level(last), uv, s, s.min_filter);
      const int d = int(std::floor(lod));
      const float f = lod - float(d);
      // in this order: traces list the finer level first
      const vec4 finer = filter_level(t.level(d), uv, s, s.min_filter);
      const vec4 coarser = filter_level(t.level(d + 1), uv, s, s.min_filter);
      return blend(finer, coarser, f);
    }
  }
  return vec4(0);
}

// One filtered read at level of detail `lod` (before bias and clamping): what texture_lod
// does, without counting it as a sample (texture_grad's probes are one sample together).
inline vec4 sample_at_lod(const Sampler2D& sampler, vec2 uv, float lod) {
  const SamplerState& s = sampler.state;
  const float lambda = clamp_lod(lod, s);
  if (tracing()) [[unlikely]]
    trace_sample(uv, lambda);
  if (lambda <= 0.0f)  // magnification (or the base level exactly)
    return filter_level(sampler.texture->level(0), uv, s, s.mag_filter);
  return minify(*sampler.texture, uv, lambda, s);
}

}  // namespace detail

inline vec4 sample_bilinear(const MipLevel& level, vec2 uv, const SamplerState& s) {
  const float x = detail::reduce(uv.x, s.wrap_u) * float(level.width) - 0.5f;
  const float y = detail::reduce(uv.y, s.wrap_v) * float(level.height) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  const int i = int(x0), j = int(y0);
  if (tracing()) [[unlikely]]
    detail::trace_bilinear(level, i, j, fx, fy, s);
  counters().texels_fetched += 4;
  vec4 t[4];
  if (i >= 0 && j >= 0 && i + 1 < level.width && j + 1 < level.height) [[likely]] {
    // All four inside the level: every wrap mode reads them as they are, so no index is wrapped
    // (the same texels as the edge path; wrap_index's integer divisions were most of a sample's time).
    const vec4* row = &level.texel(i, j);
    t[0] = row[0], t[1] = row[1], t[2] = row[level.width], t[3] = row[level.width + 1];
  } else {
    detail::bilinear_texels_at_edge(level, i, j, s, t);
  }
  return detail::blend_bilinear(t[0], t[1], t[2], t[3], fx, fy);
}

namespace detail {

// ---- The lanes' gather: the texels of 8 lanes at once, for the common filters --------------

// One level's bilinear footprint for every lane (sample_bilinear's coordinates): `ok` when
// every active lane's four texels are inside the level.
struct BilinearLanes {
  WFloat fx, fy;
  int index[kWideLanes];  // of each lane's first texel; 0 for inactive lanes
  bool ok = false;
};

inline BilinearLanes bilinear_lanes(const MipLevel& level, const WVec2& uv, const SamplerState& s, const WMask& active) {
  BilinearLanes b;
  const WFloat x = detail::reduce(uv.x, s.wrap_u) * float(level.width) - 0.5f;
  const WFloat y = detail::reduce(uv.y, s.wrap_v) * float(level.height) - 0.5f;
  const WFloat x0 = floor(x), y0 = floor(y);
  b.fx = x - x0, b.fy = y - y0;
  // x0 and y0 are in [-1.5, size] (reduce keeps coordinates within [-1, 2] of the period), so
  // the conversions are exact; inactive lanes are read as 0.
  const WFloat xi = select(active, x0, WFloat(0.0f)), yi = select(active, y0, WFloat(0.0f));
  const WMask inside = xi >= 0.0f && yi >= 0.0f && xi + 1.0f < float(level.width) && yi + 1.0f < float(level.height);
  if (!all_of(inside)) return b;
  for (int l = 0; l < kWideLanes; ++l) b.index[l] = int(yi[std::size_t(l)]) * level.width + int(xi[std::size_t(l)]);
  b.ok = true;
  return b;
}

// sample_bilinear's blend on the footprint `b` found: each lane's four texels read as four
// 16-byte loads and blended as one Float4 (blend_bilinear, the one template, at Float4: each
// channel's bits as the float path's), then the 8 results turned into channels.
inline WVec4 filter_bilinear(const MipLevel& level, const BilinearLanes& b, const WMask& active) {
  counters().texels_fetched += 4 * std::uint64_t(count_lanes(active));
  static_assert(sizeof(vec4) == 4 * sizeof(float), "a texel is 4 floats side by side");
  const float* texels = &level.texels.data()->x;
  const std::size_t row = 4 * std::size_t(level.width);
  alignas(32) float fx[kWideLanes], fy[kWideLanes];
  store_lanes(b.fx, fx), store_lanes(b.fy, fy);
  Float4 r[kWideLanes];
  for (int l = 0; l < kWideLanes; ++l) {
    const float* t = texels + 4 * std::size_t(b.index[l]);
    r[l] = blend_bilinear(load_float4(t), load_float4(t + 4), load_float4(t + row), load_float4(t + row + 4), fx[l],
                          fy[l]);
  }
  return transpose_lanes(r);
}

// sample_at_lod in lanes where the filters allow (the header says which); false, having read
// and counted nothing, where a lane needs the float function.
inline bool sample_at_lod_lanes(const Sampler2D& sampler, const WVec2& uv, const WFloat& lod, const WMask& active,
                                WVec4& out) {
  const SamplerState& s = sampler.state;
  const Texture& t = *sampler.texture;
  if (none_of(active)) return false;
  const WFloat lambda = clamp_lod(lod, s);
  const WMask magnified = lambda <= 0.0f;
  if (all_of(magnified || !active)) {  // every lane magnified: level 0's mag filter
    if (s.mag_filter != Filter::linear) return false;
    const BilinearLanes b = bilinear_lanes(t.level(0), uv, s, active);
    if (!b.ok) return false;
    out = filter_bilinear(t.level(0), b, active);
    return true;
  }
  if (any_of(magnified && active) || s.min_filter != Filter::linear) return false;
  if (s.mip_filter == MipFilter::none) {
    const BilinearLanes b = bilinear_lanes(t.level(0), uv, s, active);
    if (!b.ok) return false;
    out = filter_bilinear(t.level(0), b, active);
    return true;
  }
  if (s.mip_filter != MipFilter::linear) return false;
  // Trilinear, when every active lane is between the same two levels d and d + 1.
  const int last = t.level_count() - 1;
  if (any_of(active && lambda >= float(last))) return false;
  const WFloat floor_lambda = floor(lambda);
  int d = -1;
  for (int l = 0; l < kWideLanes; ++l)
    if (active[std::size_t(l)]) {
      const int dl = int(floor_lambda[std::size_t(l)]);
      if (d >= 0 && dl != d) return false;
      d = dl;
    }
  const BilinearLanes finer = bilinear_lanes(t.level(d), uv, s, active);
  const BilinearLanes coarser = bilinear_lanes(t.level(d + 1), uv, s, active);
  if (!finer.ok || !coarser.ok) return false;
  const WFloat f = lambda - float(d);
  const WVec4 a = filter_bilinear(t.level(d), finer, active), c = filter_bilinear(t.level(d + 1), coarser, active);
  out = WVec4(blend(a.x, c.x, f), blend(a.y, c.y, f), blend(a.z, c.z, f), blend(a.w, c.w, f));
  return true;
}

// read(lane) for each lane in `active`, into that lane (the others 0); one fragment: read(0).
template <class M, class Read>
inline auto per_active_lane(const M& active, Read&& read) {
  if constexpr (std::is_same_v<M, bool>) {
    return active ? read(0) : vec4(0);
  } else {
    WVec4 out(WFloat(0.0f), WFloat(0.0f), WFloat(0.0f), WFloat(0.0f));
    for_each_lane(active, [&](int i) { out.set_lane(i, read(i)); });
    return out;
  }
}

// sample_at_lod for uv in lanes: the gather where it applies, else each lane's float sample.
template <class V2, class F>
inline Vec4<F> sample_at_lod(const Sampler2D& sampler, V2 uv, F lod, mask_t<V2> active) {
  if constexpr (is_wide<F>) {
    WVec4 out;
    if (sample_at_lod_lanes(sampler, uv, lod, active, out)) return out;
  }
  return per_active_lane(active, [&](int i) { return sample_at_lod(sampler, lane(uv, i), lane(lod, i)); });
}

}  // namespace detail

// ---- What a shader calls: uv a glm::vec2, or a WVec2 with the lanes to read ----------------

// textureLod(sampler, uv, lod): `lod` before the sampler's bias and clamp.
template <class V2>
inline Vec4<lane_t<V2>> texture_lod(const Sampler2D& sampler, V2 uv, lane_t<V2> lod,
                                    mask_t<V2> active = mask_t<V2>(true)) {
  counters().texture_samples += std::uint64_t(count_lanes(active));
  return detail::sample_at_lod(sampler, uv, lod, active);
}

// texture2D(sampler, uv): level 0's filter (textureLod at 0).
template <class V2>
inline Vec4<lane_t<V2>> texture(const Sampler2D& sampler, V2 uv, mask_t<V2> active = mask_t<V2>(true)) {
  return texture_lod(sampler, uv, lane_t<V2>(0.0f), active);
}
template <class V2>
inline Vec4<lane_t<V2>> texture2D(const Sampler2D& sampler, V2 uv, mask_t<V2> active = mask_t<V2>(true)) {
  return texture(sampler, uv, active);
}

// textureGrad(sampler, uv, dFdx(uv), dFdy(uv)): λ = log2(ρ) from the footprint. Anisotropic
// filtering (max_anisotropy > 1 with mipmaps) is sampler.cpp's texture_grad_anisotropic, per lane.
template <class V2>
inline Vec4<lane_t<V2>> texture_grad(const Sampler2D& sampler, V2 uv, V2 duv_dx, V2 duv_dy,
                                     mask_t<V2> active = mask_t<V2>(true)) {
  using F = lane_t<V2>;
  counters().texture_samples += std::uint64_t(count_lanes(active));
  const Texture& t = *sampler.texture;
  const SamplerState& s = sampler.state;
  const F px = detail::length_in_texels(t, duv_dx), py = detail::length_in_texels(t, duv_dy);
  if (std::clamp(s.max_anisotropy, 1, 16) == 1 || s.mip_filter == MipFilter::none)
    return detail::sample_at_lod(sampler, uv, glass::log2(max(px, py)), active);
  return detail::per_active_lane(active, [&](int i) {
    return detail::texture_grad_anisotropic(sampler, lane(uv, i), lane(duv_dx, i), lane(duv_dy, i), lane(px, i),
                                            lane(py, i));
  });
}

// The same with uv as a glm::vec2 by name, so that braces ({0.5f, 0.5f}) still make one.
inline vec4 texture_lod(const Sampler2D& sampler, vec2 uv, float lod) { return texture_lod<vec2>(sampler, uv, lod); }
inline vec4 texture(const Sampler2D& sampler, vec2 uv) { return texture<vec2>(sampler, uv); }
inline vec4 texture2D(const Sampler2D& sampler, vec2 uv) { return texture2D<vec2>(sampler, uv); }
inline vec4 texture_grad(const Sampler2D& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return texture_grad<vec2>(sampler, uv, duv_dx, duv_dy);
}

}  // namespace glass
