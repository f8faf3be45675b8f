// The sampler over 8 lanes, for the shaders' wide fragment(): the level of detail is
// computed in lanes (length_in_texels in double, glass::log2, as the scalar texture_grad).
// The common filters are then computed in lanes too, operation for operation as the scalar
// sampler (sampler_inline.hpp): bilinear at one level, and trilinear where every active
// lane reads the same two levels, when every lane's four texels lie inside the level (the
// texels gathered lane by lane). Anything else (nearest filters, mixed magnification and
// minification in one block, lanes on different levels, footprints over the edge,
// anisotropy, odd sampler states) reads each active lane through the scalar sample_at_lod
// or the anisotropic probes. Either way every lane reads the texels the scalar path reads,
// with the same weights, and counts what it counts (texture samples, texels fetched).
#pragma once

#include <bit>
#include <limits>

#include "../glass_math.hpp"
#include "../wide.hpp"
#include "sampler.hpp"

namespace glass {

namespace detail {

inline WFloat length_in_texels(const Texture& t, const WVec2& d) {
  const WDouble x = lane_cast<WDouble>(d.x) * double(t.width()), y = lane_cast<WDouble>(d.y) * double(t.height());
  const WFloat r = lane_cast<WFloat>(stdx::sqrt(x * x + y * y));
  return select(stdx::isnan(r), WFloat(std::numeric_limits<float>::infinity()), r);  // NaN iff the double was NaN
}

// reduce() (sampler_inline.hpp), lane for lane.
inline WFloat reduce(const WFloat& u, Wrap wrap) {
  WFloat r = u;
  switch (wrap) {
    case Wrap::repeat: r = select(stdx::isinf(u), WFloat(0.0f), u - stdx::floor(u)); break;
    case Wrap::mirrored_repeat: r = select(stdx::isinf(u), WFloat(0.0f), u - 2.0f * stdx::floor(u * 0.5f)); break;
    case Wrap::clamp_to_edge:
    case Wrap::clamp_to_border: r = clamp(u, WFloat(-1.0f), WFloat(2.0f)); break;
  }
  return select(stdx::isnan(u), WFloat(0.0f), r);
}

// One level's bilinear footprint for every lane (sample_bilinear's coordinates): `ok` when
// every active lane's four texels are inside the level.
struct BilinearLanes {
  WFloat fx, fy;
  int index[kWideLanes];  // of each lane's first texel; 0 for inactive lanes
  bool ok = false;
};

inline BilinearLanes bilinear_lanes(const MipLevel& level, const WVec2& uv, const SamplerState& s, const WMask& active) {
  BilinearLanes b;
  const WFloat x = reduce(uv.x, s.wrap_u) * float(level.width) - 0.5f;
  const WFloat y = reduce(uv.y, s.wrap_v) * float(level.height) - 0.5f;
  const WFloat x0 = stdx::floor(x), y0 = stdx::floor(y);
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

// sample_bilinear's filter on the footprint `b` found: (t0 (1 - fx) + t1 fx)(1 - fy) + (t2 (1 - fx) + t3 fx) fy.
inline WVec4 filter_bilinear(const MipLevel& level, const BilinearLanes& b, const WMask& active) {
  counters().texels_fetched += 4 * std::uint64_t(stdx::popcount(active));
  const vec4* texels = level.texels.data();
  const std::size_t w = std::size_t(level.width);
  WVec4 out;
  WFloat* channels[4] = {&out.x, &out.y, &out.z, &out.w};
  for (int c = 0; c < 4; ++c) {
    const WFloat t0([&](auto l) { return texels[std::size_t(b.index[l])][c]; });
    const WFloat t1([&](auto l) { return texels[std::size_t(b.index[l]) + 1][c]; });
    const WFloat t2([&](auto l) { return texels[std::size_t(b.index[l]) + w][c]; });
    const WFloat t3([&](auto l) { return texels[std::size_t(b.index[l]) + w + 1][c]; });
    const WFloat bottom = t0 * (1.0f - b.fx) + t1 * b.fx;
    const WFloat top = t2 * (1.0f - b.fx) + t3 * b.fx;
    *channels[c] = bottom * (1.0f - b.fy) + top * b.fy;
  }
  return out;
}

// sample_at_lod (sampler_inline.hpp) in lanes where the filters allow (the header says which);
// false, having read and counted nothing, where a lane needs the scalar path.
inline bool sample_at_lod_lanes(const Sampler2D& sampler, const WVec2& uv, const WFloat& lod, const WMask& active,
                                WVec4& out) {
  const SamplerState& s = sampler.state;
  const Texture& t = *sampler.texture;
  if (!(s.min_lod <= s.max_lod) || !std::isfinite(s.lod_bias) || none_of(active)) return false;
  // clamp_lod: NaN as +inf, then std::clamp(λ + bias, min, max).
  const WFloat lambda = clamp(select(stdx::isnan(lod), WFloat(std::numeric_limits<float>::infinity()), lod) + s.lod_bias,
                              WFloat(s.min_lod), WFloat(s.max_lod));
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
  const WFloat floor_lambda = stdx::floor(lambda);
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
  out = WVec4(a.x * (1.0f - f) + c.x * f, a.y * (1.0f - f) + c.y * f, a.z * (1.0f - f) + c.z * f,
              a.w * (1.0f - f) + c.w * f);
  return true;
}

// Calls read(lane) for each lane in `active` and puts the vec4 it returns in that lane.
template <class Read>
inline WVec4 per_active_lane(const WMask& active, Read&& read) {
  WVec4 out(WFloat(0.0f), WFloat(0.0f), WFloat(0.0f), WFloat(0.0f));
  for (int i = 0; i < kWideLanes; ++i)
    if (active[std::size_t(i)]) out.set_lane(i, read(i));
  return out;
}

}  // namespace detail

// texture(sampler, uv): level 0's filter (texture_lod at 0), in the active lanes.
inline WVec4 texture(const Sampler2D& sampler, const WVec2& uv, const WMask& active) {
  counters().texture_samples += std::uint64_t(stdx::popcount(active));
  WVec4 out;
  if (detail::sample_at_lod_lanes(sampler, uv, WFloat(0.0f), active, out)) return out;
  return detail::per_active_lane(active, [&](int i) { return detail::sample_at_lod(sampler, uv.lane(i), 0.0f); });
}
inline WVec4 texture2D(const Sampler2D& sampler, const WVec2& uv, const WMask& active) {
  return texture(sampler, uv, active);
}

// texture_grad(sampler, uv, dFdx(uv), dFdy(uv)) in the active lanes.
inline WVec4 texture_grad(const Sampler2D& sampler, const WVec2& uv, const WVec2& duv_dx, const WVec2& duv_dy,
                          const WMask& active) {
  counters().texture_samples += std::uint64_t(stdx::popcount(active));
  const Texture& t = *sampler.texture;
  const SamplerState& s = sampler.state;
  const WFloat px = detail::length_in_texels(t, duv_dx), py = detail::length_in_texels(t, duv_dy);
  if (std::clamp(s.max_anisotropy, 1, 16) == 1 || s.mip_filter == MipFilter::none) {
    const WFloat lod = glass::log2(max(px, py));
    WVec4 out;
    if (detail::sample_at_lod_lanes(sampler, uv, lod, active, out)) return out;
    return detail::per_active_lane(active, [&](int i) { return detail::sample_at_lod(sampler, uv.lane(i), lod[std::size_t(i)]); });
  }
  return detail::per_active_lane(active, [&](int i) {
    return detail::texture_grad_anisotropic(sampler, uv.lane(i), duv_dx.lane(i), duv_dy.lane(i), px[std::size_t(i)],
                                            py[std::size_t(i)]);
  });
}

}  // namespace glass
