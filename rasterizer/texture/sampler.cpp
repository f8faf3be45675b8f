#include "sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../pipeline/counters.hpp"
#include "../pipeline/trace.hpp"

namespace glass {

namespace {

// The coordinate brought into one period before it is scaled to texels, so that
// u = 1e6 + 0.25 reads what u = 0.25 reads (to float precision) and no index overflows:
// repeat into [0, 1), mirrored repeat into [0, 2), the clamps into [−1, 2] (enough to
// reach every texel and the border). NaN reads as 0; an infinity clamps to its edge
// under the clamps, and reads as 0 under the repeats (it has no fraction).
float reduce(float u, Wrap wrap) {
  if (std::isnan(u)) return 0.0f;
  switch (wrap) {
    case Wrap::repeat: return std::isinf(u) ? 0.0f : u - std::floor(u);
    case Wrap::mirrored_repeat: return std::isinf(u) ? 0.0f : u - 2.0f * std::floor(u * 0.5f);
    case Wrap::clamp_to_edge:
    case Wrap::clamp_to_border: return std::clamp(u, -1.0f, 2.0f);
  }
  return 0.0f;
}

// Texel (i, j) of the level after the wrap modes, or the border colour; not counted.
vec4 texel_at(const MipLevel& level, int i, int j, const SamplerState& s) {
  const int a = wrap_index(i, level.width, s.wrap_u), b = wrap_index(j, level.height, s.wrap_v);
  return (a < 0 || b < 0) ? s.border_color : level.texel(a, b);
}

vec4 fetch(const MipLevel& level, int i, int j, const SamplerState& s) {
  ++counters().texels_fetched;
  return texel_at(level, i, j, s);
}

// For a traced fragment: one texel a sample read, with its weight in that level's filter:
// [level width, level height, i, j (wrapped; −1 = border), weight, r, g, b, a].
void trace_texel(const MipLevel& level, int i, int j, float weight, const SamplerState& s) {
  const int a = wrap_index(i, level.width, s.wrap_u), b = wrap_index(j, level.height, s.wrap_v);
  const vec4 c = (a < 0 || b < 0) ? s.border_color : level.texel(a, b);
  const float values[9] = {float(level.width), float(level.height), float(a < 0 || b < 0 ? -1 : a),
                           float(a < 0 || b < 0 ? -1 : b), weight, c.r, c.g, c.b, c.a};
  detail::record_trace(*detail::active_fragment_trace, "texel", values, 9);
}

SamplerState with_wraps(Wrap u, Wrap v) {
  SamplerState s;
  s.wrap_u = u, s.wrap_v = v;
  return s;
}

}  // namespace

int wrap_index(int i, int size, Wrap wrap) {
  switch (wrap) {
    case Wrap::repeat: return ((i % size) + size) % size;
    case Wrap::mirrored_repeat: {
      const int k = ((i % (2 * size)) + 2 * size) % (2 * size);  // period 2·size: 0..size−1, then back
      return k < size ? k : 2 * size - 1 - k;
    }
    case Wrap::clamp_to_edge: return std::clamp(i, 0, size - 1);
    case Wrap::clamp_to_border: return (i < 0 || i >= size) ? -1 : i;
  }
  return 0;
}

vec4 sample_nearest(const MipLevel& level, vec2 uv, const SamplerState& s) {
  const float u = reduce(uv.x, s.wrap_u), v = reduce(uv.y, s.wrap_v);
  const int i = int(std::floor(u * float(level.width))), j = int(std::floor(v * float(level.height)));
  if (tracing()) [[unlikely]]
    trace_texel(level, i, j, 1.0f, s);
  return fetch(level, i, j, s);
}

vec4 sample_bilinear(const MipLevel& level, vec2 uv, const SamplerState& s) {
  const float x = reduce(uv.x, s.wrap_u) * float(level.width) - 0.5f;
  const float y = reduce(uv.y, s.wrap_v) * float(level.height) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  const int i = int(x0), j = int(y0);
  if (tracing()) [[unlikely]] {
    trace_texel(level, i, j, (1 - fx) * (1 - fy), s), trace_texel(level, i + 1, j, fx * (1 - fy), s);
    trace_texel(level, i, j + 1, (1 - fx) * fy, s), trace_texel(level, i + 1, j + 1, fx * fy, s);
  }
  counters().texels_fetched += 4;
  vec4 t00, t10, t01, t11;
  if (i >= 0 && j >= 0 && i + 1 < level.width && j + 1 < level.height) [[likely]] {
    // All four inside the level: every wrap mode reads them as they are, so no index is wrapped
    // (the same texels as below; wrap_index's integer divisions were most of a sample's time).
    const vec4* row = &level.texel(i, j);
    t00 = row[0], t10 = row[1], t01 = row[level.width], t11 = row[level.width + 1];
  } else {
    t00 = texel_at(level, i, j, s), t10 = texel_at(level, i + 1, j, s);
    t01 = texel_at(level, i, j + 1, s), t11 = texel_at(level, i + 1, j + 1, s);
  }
  const vec4 bottom = t00 * (1 - fx) + t10 * fx;
  const vec4 top = t01 * (1 - fx) + t11 * fx;
  return bottom * (1 - fy) + top * fy;
}

vec4 sample_nearest(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v) {
  return sample_nearest(t.level(0), uv, with_wraps(wrap_u, wrap_v));
}
vec4 sample_bilinear(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v) {
  return sample_bilinear(t.level(0), uv, with_wraps(wrap_u, wrap_v));
}

namespace {

float length_in_texels(const Texture& t, vec2 d) {
  const double x = double(d.x) * t.width(), y = double(d.y) * t.height();
  const double r = std::sqrt(x * x + y * y);
  return std::isnan(r) ? std::numeric_limits<float>::infinity() : float(r);
}

float clamp_lod(float lambda, const SamplerState& s) {
  if (std::isnan(lambda)) lambda = std::numeric_limits<float>::infinity();
  return std::clamp(lambda + s.lod_bias, s.min_lod, s.max_lod);
}

// Minification at level of detail λ > 0 (GL 4.6, section 8.14.3).
vec4 minify(const Texture& t, vec2 uv, float lod, const SamplerState& s) {
  const auto filter = [&](const MipLevel& level) {
    return s.min_filter == Filter::nearest ? sample_nearest(level, uv, s) : sample_bilinear(level, uv, s);
  };
  const int last = t.level_count() - 1;
  switch (s.mip_filter) {
    case MipFilter::none: return filter(t.level(0));
    case MipFilter::nearest: {
      // d = ceil(λ + 1/2) − 1 for λ > 1/2, else 0 (equation 8.26), at most the last level.
      const int d = lod > 0.5f ? int(std::min(std::ceil(lod + 0.5f) - 1.0f, float(last))) : 0;
      return filter(t.level(d));
    }
    case MipFilter::linear: {
      if (lod >= float(last)) return filter(t.level(last));
      const int d = int(std::floor(lod));
      const float f = lod - float(d);
      const vec4 finer = filter(t.level(d)), coarser = filter(t.level(d + 1));  // in this order: traces list finer first
      return finer * (1 - f) + coarser * f;
    }
  }
  return vec4(0);
}

}  // namespace

float footprint_texels(const Texture& t, vec2 duv_dx, vec2 duv_dy) {
  return std::max(length_in_texels(t, duv_dx), length_in_texels(t, duv_dy));
}

float texture_lod(const Texture& t, const SamplerState& s, vec2 duv_dx, vec2 duv_dy) {
  return clamp_lod(std::log2(footprint_texels(t, duv_dx, duv_dy)), s);
}

namespace {

// One filtered read at level of detail `lod` (before bias and clamping): what texture_lod
// does, without counting it as a sample (texture_grad's probes are one sample together).
vec4 sample_at_lod(const Sampler2D& sampler, vec2 uv, float lod) {
  const SamplerState& s = sampler.state;
  const float lambda = clamp_lod(lod, s);
  if (tracing()) [[unlikely]] {
    trace("sample.uv", uv);
    trace("sample.lod", lambda);
  }
  if (lambda <= 0.0f)  // magnification (or the base level exactly)
    return s.mag_filter == Filter::nearest ? sample_nearest(sampler.texture->level(0), uv, s)
                                           : sample_bilinear(sampler.texture->level(0), uv, s);
  return minify(*sampler.texture, uv, lambda, s);
}

}  // namespace

vec4 texture(const Sampler2D& sampler, vec2 uv) { return texture_lod(sampler, uv, 0.0f); }

vec4 texture_lod(const Sampler2D& sampler, vec2 uv, float lod) {
  ++counters().texture_samples;
  return sample_at_lod(sampler, uv, lod);
}

// Anisotropic filtering as EXT_texture_filter_anisotropic describes it: with the
// footprint's longer axis P_max and shorter P_min (in texels), take
// N = min(ceil(P_max / P_min), max_anisotropy) probes spread evenly along the longer
// axis, each filtered at λ = log2(P_max / N), and average them.
vec4 texture_grad(const Sampler2D& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  ++counters().texture_samples;
  const Texture& t = *sampler.texture;
  const SamplerState& s = sampler.state;
  const int max_aniso = std::clamp(s.max_anisotropy, 1, 16);
  const float px = length_in_texels(t, duv_dx), py = length_in_texels(t, duv_dy);
  if (max_aniso == 1 || s.mip_filter == MipFilter::none)
    return sample_at_lod(sampler, uv, std::log2(std::max(px, py)));
  const float p_max = std::max(px, py), p_min = std::min(px, py);
  const vec2 major = px >= py ? duv_dx : duv_dy;
  // A point footprint (both axes 0) needs one probe; a line (one axis 0) the most allowed.
  const float ratio = p_max == 0 ? 1.0f : p_min > 0 ? std::ceil(p_max / p_min) : float(max_aniso);
  const int n = std::isfinite(ratio) ? std::clamp(int(std::min(ratio, 16.0f)), 1, max_aniso) : max_aniso;
  const float lod = std::log2(p_max / float(n));
  if (n == 1) return sample_at_lod(sampler, uv, lod);
  vec4 sum(0);
  for (int k = 0; k < n; ++k) {
    const float offset = (float(k) + 0.5f) / float(n) - 0.5f;  // evenly over [−½, ½] of the major axis
    sum += sample_at_lod(sampler, uv + offset * major, lod);
  }
  return sum / float(n);
}

}  // namespace glass
