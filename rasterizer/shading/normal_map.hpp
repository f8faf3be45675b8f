// Normal maps: decoding a tangent-space normal from a texel, and making a normal map from a
// height map (bump mapping, Blinn 1978, as the finite-difference normal map tools compute it).
//
// A normal map is a data texture (ColorRole::data): its texels are numbers, never
// sRGB-decoded at load. Filter and mipmap it like any texture; the filtered texel is no
// longer unit length (averaging shortens it), which is why decode_normal renormalises.
//
// Tangent space: x along +u (the tangent), y along +v (the bitangent), z out of the surface.
// Two conventions store y (the green channel) with opposite signs:
//   - OpenGL (+Y up: Blender, Maya, glTF 2.0's normalTexture): green grows towards +v.
//   - DirectX (−Y: Unreal, 3ds Max, Substance's "DirectX" export): green grows towards −v.
// Both store x and z alike. Glass's Texture puts v = 0 at the bottom (texture.hpp), so the
// OpenGL convention needs no flip.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "../error.hpp"
#include "../math.hpp"
#include "../wide.hpp"
#include "../texture/image.hpp"
#include "../texture/sampler.hpp"

namespace glass {

enum class NormalMapConvention { opengl, directx };

// A decoded normal shorter than this fraction of unit length has no trustworthy direction
// and decodes to the fallback. The threshold is relative to the unit length an encoded
// normal has before filtering: 8-bit storage cannot hold 0.5, so its nearest "zero" texel
// (128, 128, 128) decodes to length √3/255 ≈ 0.0068, well under 1/64; a filtered texel
// this short averages normals that (nearly) cancel, and its direction is noise.
inline constexpr float kNormalMapMinLength = 1.0f / 64.0f;

namespace detail {
// normalize(v) for any finite v, or `fallback` when |v| < min_length or v is not finite.
// Scales by the largest component first, so huge finite vectors do not overflow the length.
// Written once over the lane type (wide.hpp): V is a glm::vec3 or a WVec3.
template <class V>
inline V normalize_or(V v, V fallback, float min_length) {
  using F = lane_t<V>;
  const auto finite = isfinite(v.x) && isfinite(v.y) && isfinite(v.z);  // std::max drops NaN
  const F m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  const V s = v / m;                                   // largest component ±1 exactly
  const F l = length(s);                               // in [1, √3]
  const auto ok = finite && m > 0.0f && m * l >= min_length;
  return select(ok, s / l, fallback);
}
}  // namespace detail

// The lecture's n = rgb × 2 − 1, with green negated for the DirectX convention, then
// renormalised. (0.5, 0.5, 1) decodes exactly to (0, 0, 1). Alpha is ignored. A texel
// decoding shorter than kNormalMapMinLength, or with a NaN or infinite channel, decodes to
// `fallback` (as given: pass the geometric normal in tangent space, (0, 0, 1)). One texel (a
// glm::vec4) or 8 lanes of them (a WVec4).
template <class V4>
inline Vec3<lane_t<V4>> decode_normal(V4 texel, NormalMapConvention convention = NormalMapConvention::opengl,
                                      const Vec3<lane_t<V4>>& fallback = Vec3<lane_t<V4>>(vec3(0, 0, 1))) {
  using V = Vec3<lane_t<V4>>;
  V n = xyz(texel) * 2.0f - V(vec3(1.0f));
  if (convention == NormalMapConvention::directx) n.y = -n.y;
  return detail::normalize_or(n, fallback, kNormalMapMinLength);
}

// The inverse, for a unit normal: rgb = n × 0.5 + 0.5 (green negated first for DirectX), alpha 1.
inline vec4 encode_normal(vec3 n, NormalMapConvention convention = NormalMapConvention::opengl) {
  if (convention == NormalMapConvention::directx) n.y = -n.y;
  return vec4(n * 0.5f + 0.5f, 1.0f);
}

struct HeightToNormalOptions {
  // How the central differences read beyond the border: clamp_to_edge (the default; the
  // edge texel repeats, so the difference there spans one texel, not two, and the slope is
  // halved), repeat (for tiling height maps) or mirrored_repeat (same as clamp here: one
  // texel beyond the edge mirrors to the edge texel). clamp_to_border is refused.
  Wrap wrap = Wrap::clamp_to_edge;
  NormalMapConvention convention = NormalMapConvention::opengl;  // of the encoded output
};

// Bump mapping baked into a normal map. The height is the red channel of `heights` (a data
// image: load it with ColorRole::data), in units of one texel's width. Per texel, central
// differences (heights beyond the border per options.wrap):
//   dh/dx = (h(x+1, y) − h(x−1, y)) / 2                                  x along +u
//   dh/dy = (h(x, y−1) − h(x, y+1)) / 2   row y−1 is one texel towards +v (Image row 0 is
//                                         the top; v = 0 the bottom), so y is along +v
//   n = normalize(−strength·dh/dx, −strength·dh/dy, 1)                   tangent space
// encoded rgb = n × 0.5 + 0.5, alpha 1 (encode_normal). A flat map, or strength 0, gives
// (0.5, 0.5, 1) exactly; a texel whose gradient is not finite gives that too. Rows top to
// bottom, like `heights`: wrap it in a Texture and sample it as a data texture.
// Throws glass::Error for a non-finite strength or Wrap::clamp_to_border. Empty in, empty out.
inline Image height_to_normal_map(const Image& heights, float strength, HeightToNormalOptions options = {}) {
  if (!std::isfinite(strength))
    throw Error("height_to_normal_map: strength must be finite, got " + std::to_string(strength));
  if (options.wrap == Wrap::clamp_to_border)
    throw Error("height_to_normal_map: Wrap::clamp_to_border has no height beyond the border; use clamp_to_edge");
  const int w = heights.width, h = heights.height;
  if (w <= 0 || h <= 0) return Image();  // an empty height map (Image()) has an empty normal map
  Image out(w, h);
  const auto height = [&](int x, int y) {
    return heights.at(wrap_index(x, w, options.wrap), wrap_index(y, h, options.wrap)).r;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float dh_dx = (height(x + 1, y) - height(x - 1, y)) * 0.5f;
      const float dh_dy = (height(x, y - 1) - height(x, y + 1)) * 0.5f;  // towards row 0 is +v
      const vec3 n = detail::normalize_or(vec3(-strength * dh_dx, -strength * dh_dy, 1.0f), vec3(0, 0, 1), 0.0f);
      out.at(x, y) = encode_normal(n, options.convention);
    }
  return out;
}

}  // namespace glass
