#include "sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../pipeline/counters.hpp"
#include "../pipeline/trace.hpp"

namespace glass {

namespace {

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
  const float u = detail::reduce(uv.x, s.wrap_u), v = detail::reduce(uv.y, s.wrap_v);
  const int i = int(std::floor(u * float(level.width))), j = int(std::floor(v * float(level.height)));
  if (tracing()) [[unlikely]]
    trace_texel(level, i, j, 1.0f, s);
  return fetch(level, i, j, s);
}

namespace detail {

void bilinear_texels_at_edge(const MipLevel& level, int i, int j, const SamplerState& s, vec4 (&t)[4]) {
  t[0] = texel_at(level, i, j, s), t[1] = texel_at(level, i + 1, j, s);
  t[2] = texel_at(level, i, j + 1, s), t[3] = texel_at(level, i + 1, j + 1, s);
}

void trace_bilinear(const MipLevel& level, int i, int j, float fx, float fy, const SamplerState& s) {
  trace_texel(level, i, j, (1 - fx) * (1 - fy), s), trace_texel(level, i + 1, j, fx * (1 - fy), s);
  trace_texel(level, i, j + 1, (1 - fx) * fy, s), trace_texel(level, i + 1, j + 1, fx * fy, s);
}

void trace_sample(vec2 uv, float lambda) {
  trace("sample.uv", uv);
  trace("sample.lod", lambda);
}

}  // namespace detail

vec4 sample_nearest(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v) {
  return sample_nearest(t.level(0), uv, with_wraps(wrap_u, wrap_v));
}
vec4 sample_bilinear(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v) {
  return sample_bilinear(t.level(0), uv, with_wraps(wrap_u, wrap_v));
}


float footprint_texels(const Texture& t, vec2 duv_dx, vec2 duv_dy) {
  return std::max(detail::length_in_texels(t, duv_dx), detail::length_in_texels(t, duv_dy));
}

float texture_lod(const Texture& t, const SamplerState& s, vec2 duv_dx, vec2 duv_dy) {
  return detail::clamp_lod(glass::log2(footprint_texels(t, duv_dx, duv_dy)), s);
}

// Anisotropic filtering as EXT_texture_filter_anisotropic describes it: with the
// footprint's longer axis P_max and shorter P_min (in texels), take
// N = min(ceil(P_max / P_min), max_anisotropy) probes spread evenly along the longer
// axis, each filtered at λ = log2(P_max / N), and average them.
vec4 detail::texture_grad_anisotropic(const Sampler2D& sampler, vec2 uv, vec2 duv_dx, vec2 duv_dy, float px, float py) {
  const int max_aniso = std::clamp(sampler.state.max_anisotropy, 1, 16);
  const float p_max = std::max(px, py), p_min = std::min(px, py);
  const vec2 major = px >= py ? duv_dx : duv_dy;
  // A point footprint (both axes 0) needs one probe; a line (one axis 0) the most allowed.
  const float ratio = p_max == 0 ? 1.0f : p_min > 0 ? std::ceil(p_max / p_min) : float(max_aniso);
  const int n = std::isfinite(ratio) ? std::clamp(int(std::min(ratio, 16.0f)), 1, max_aniso) : max_aniso;
  const float lod = glass::log2(p_max / float(n));
  if (n == 1) return sample_at_lod(sampler, uv, lod);
  vec4 sum(0);
  for (int k = 0; k < n; ++k) {
    const float offset = (float(k) + 0.5f) / float(n) - 0.5f;  // evenly over [−½, ½] of the major axis
    sum += sample_at_lod(sampler, uv + offset * major, lod);
  }
  return sum / float(n);
}

}  // namespace glass
