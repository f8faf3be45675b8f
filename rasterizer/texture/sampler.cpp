#include "sampler.hpp"

#include <algorithm>
#include <cmath>

namespace glass {

namespace {

// Repeat keeps only the fraction of the coordinate before scaling, so u = 1e6 + 0.25
// reads the same texel as u = 0.25 (to float precision) and never overflows an int.
float wrap_coordinate(float u, Wrap wrap) {
  if (!std::isfinite(u)) return 0.0f;
  if (wrap == Wrap::repeat) return u - std::floor(u);
  return std::clamp(u, 0.0f, 1.0f);  // clamp-to-edge; the index is clamped again below
}

}  // namespace

int wrap_index(int i, int size, Wrap wrap) {
  if (wrap == Wrap::repeat) return ((i % size) + size) % size;
  return std::clamp(i, 0, size - 1);
}

vec4 sample_nearest(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v) {
  const float u = wrap_coordinate(uv.x, wrap_u), v = wrap_coordinate(uv.y, wrap_v);
  const int i = wrap_index(int(std::floor(u * float(t.width()))), t.width(), wrap_u);
  const int j = wrap_index(int(std::floor(v * float(t.height()))), t.height(), wrap_v);
  return t.texel(i, j);
}

vec4 sample_bilinear(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v) {
  const float x = wrap_coordinate(uv.x, wrap_u) * float(t.width()) - 0.5f;
  const float y = wrap_coordinate(uv.y, wrap_v) * float(t.height()) - 0.5f;
  const float x0f = std::floor(x), y0f = std::floor(y);
  const float fx = x - x0f, fy = y - y0f;
  const int x0 = int(x0f), y0 = int(y0f);
  const int i0 = wrap_index(x0, t.width(), wrap_u), i1 = wrap_index(x0 + 1, t.width(), wrap_u);
  const int j0 = wrap_index(y0, t.height(), wrap_v), j1 = wrap_index(y0 + 1, t.height(), wrap_v);
  const vec4 bottom = t.texel(i0, j0) * (1 - fx) + t.texel(i1, j0) * fx;
  const vec4 top = t.texel(i0, j1) * (1 - fx) + t.texel(i1, j1) * fx;
  return bottom * (1 - fy) + top * fy;
}

vec4 texture(const Sampler2D& s, vec2 uv) {
  return s.state.mag_filter == Filter::nearest ? sample_nearest(*s.texture, uv, s.state.wrap_u, s.state.wrap_v)
                                               : sample_bilinear(*s.texture, uv, s.state.wrap_u, s.state.wrap_v);
}

}  // namespace glass
