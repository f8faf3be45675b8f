// The sampler's per-fragment path, inline (included by sampler.hpp; see sampler.cpp for the
// rest and for the formulas' sources). Inlining changes no arithmetic (-ffp-contract=off): the
// same operations in the same order as when these were out-of-line calls, so the same bits.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "../glass_math.hpp"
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
inline float reduce(float u, Wrap wrap) {
  if (std::isnan(u)) return 0.0f;
  switch (wrap) {
    case Wrap::repeat: return std::isinf(u) ? 0.0f : u - std::floor(u);
    case Wrap::mirrored_repeat: return std::isinf(u) ? 0.0f : u - 2.0f * std::floor(u * 0.5f);
    case Wrap::clamp_to_edge:
    case Wrap::clamp_to_border: return std::clamp(u, -1.0f, 2.0f);
  }
  return 0.0f;
}

inline float length_in_texels(const Texture& t, vec2 d) {
  const double x = double(d.x) * t.width(), y = double(d.y) * t.height();
  const double r = std::sqrt(x * x + y * y);
  return std::isnan(r) ? std::numeric_limits<float>::infinity() : float(r);
}

// λ + bias clamped to [min_lod, max_lod]: std::clamp's result wherever min_lod <= max_lod and
// nothing is NaN. Defined for every SamplerState a shader may hold (settings.hpp): a NaN λ or
// lod_bias gives the coarsest level (as a NaN footprint does), a NaN bound is no bound, and
// min_lod > max_lod gives max_lod (D3D's order, min(max(λ, min_lod), max_lod)).
inline float clamp_lod(float lambda, const SamplerState& s) {
  if (std::isnan(lambda)) lambda = std::numeric_limits<float>::infinity();
  float l = lambda + s.lod_bias;
  if (std::isnan(l)) l = std::numeric_limits<float>::infinity();
  if (l < s.min_lod) l = s.min_lod;
  if (l > s.max_lod) l = s.max_lod;
  return l;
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
      return finer * (1 - f) + coarser * f;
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
  const vec4 bottom = t[0] * (1 - fx) + t[1] * fx;
  const vec4 top = t[2] * (1 - fx) + t[3] * fx;
  return bottom * (1 - fy) + top * fy;
}

inline vec4 texture(const Sampler2D& sampler, vec2 uv) { return texture_lod(sampler, uv, 0.0f); }

inline vec4 texture_lod(const Sampler2D& sampler, vec2 uv, float lod) {
  ++counters().texture_samples;
  return detail::sample_at_lod(sampler, uv, lod);
}

// Anisotropic filtering (max_anisotropy > 1 with mipmaps) is sampler.cpp's
// texture_grad_anisotropic; here the one-probe case.
inline vec4 texture_grad(const Sampler2D& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  ++counters().texture_samples;
  const Texture& t = *sampler.texture;
  const SamplerState& s = sampler.state;
  const float px = detail::length_in_texels(t, duv_dx), py = detail::length_in_texels(t, duv_dy);
  if (std::clamp(s.max_anisotropy, 1, 16) == 1 || s.mip_filter == MipFilter::none)
    return detail::sample_at_lod(sampler, uv, glass::log2(std::max(px, py)));
  return detail::texture_grad_anisotropic(sampler, uv, duv_dx, duv_dy, px, py);
}

}  // namespace glass
