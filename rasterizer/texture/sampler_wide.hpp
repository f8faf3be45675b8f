// The sampler over 8 lanes, for the shaders' wide fragment(): the level of detail is
// computed in lanes (length_in_texels in double, glass::log2, as the scalar texture_grad),
// then each active lane's filtered read goes through the scalar sample_at_lod (or the
// anisotropic probes), so every lane reads the texels the scalar path reads, with the same
// weights, and counts what it counts (texture samples, texels fetched). The texel reads
// themselves are the next thing to widen (a gather per tap).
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
    return detail::per_active_lane(active, [&](int i) { return detail::sample_at_lod(sampler, uv.lane(i), lod[std::size_t(i)]); });
  }
  return detail::per_active_lane(active, [&](int i) {
    return detail::texture_grad_anisotropic(sampler, uv.lane(i), duv_dx.lane(i), duv_dy.lane(i), px[std::size_t(i)],
                                            py[std::size_t(i)]);
  });
}

}  // namespace glass
