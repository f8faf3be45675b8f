// Samplers: how a texture is read between and beyond its texels (GL's sampler objects).
//
// texture(sampler, uv) is GLSL's texture2D(uSampler, vTextureCoord). Addressing follows
// the GL specification (4.6, section 8.14.2): u is scaled to texel space, u·width − 0.5
// for linear filtering, and wrapped per axis.
#pragma once

#include "texture.hpp"

namespace glass {

enum class Wrap { repeat, clamp_to_edge };
enum class Filter { nearest, linear };

struct SamplerState {
  Filter mag_filter = Filter::linear;
  Filter min_filter = Filter::linear;  // used once level-of-detail selection lands (mipmaps)
  Wrap wrap_u = Wrap::repeat;
  Wrap wrap_v = Wrap::repeat;
};

// A texture bound to sampler state: the uniform a shader holds.
struct Sampler2D {
  const Texture* texture = nullptr;
  SamplerState state;
};

// The texel index along one axis for a (wrapped) integer coordinate.
int wrap_index(int i, int size, Wrap wrap);

// Samples level 0 with the magnification filter. A non-finite coordinate samples as 0.
vec4 texture(const Sampler2D& sampler, vec2 uv);
inline vec4 texture2D(const Sampler2D& sampler, vec2 uv) { return texture(sampler, uv); }

// The two filters, on their own.
vec4 sample_nearest(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v);
vec4 sample_bilinear(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v);

}  // namespace glass
