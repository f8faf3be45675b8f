// Samplers: how a texture is read between and beyond its texels (GL's sampler objects).
//
// Addressing and filtering follow the GL 4.6 specification, section 8.14: u is scaled to
// texel space (u·width, minus 0.5 for linear filtering) and wrapped per axis; the level of
// detail comes from the screen-space derivatives of (u, v) (equation 8.7's ρ, with the
// lengths of the two axes' footprints); minification reads the mipmap level(s) it selects.
//
// texture(sampler, uv) is GLSL's texture2D(uSampler, vTextureCoord) without derivatives:
// level 0, the magnification filter. texture_grad(sampler, uv, duv_dx, duv_dy) is GLSL's
// textureGrad: pass f.dFdx().uv and f.dFdy().uv from the fragment (exact, analytic), or the
// 2x2-quad differences f.dFdx_quad().uv and f.dFdy_quad().uv, as a GPU would.
#pragma once

#include "texture.hpp"

namespace glass {

enum class Wrap { repeat, mirrored_repeat, clamp_to_edge, clamp_to_border };
enum class Filter { nearest, linear };
enum class MipFilter { none, nearest, linear };  // none: level 0 only; linear between levels: trilinear

struct SamplerState {
  Filter mag_filter = Filter::linear;
  Filter min_filter = Filter::linear;
  MipFilter mip_filter = MipFilter::none;
  Wrap wrap_u = Wrap::repeat;
  Wrap wrap_v = Wrap::repeat;
  vec4 border_color{0, 0, 0, 0};  // clamp_to_border, in linear colour
  float lod_bias = 0.0f;
  float min_lod = -1000.0f, max_lod = 1000.0f;  // GL's defaults
  int max_anisotropy = 1;                       // 1 (off) to 16
};

// A texture bound to sampler state: the uniform a shader holds.
struct Sampler2D {
  const Texture* texture = nullptr;
  SamplerState state;
};

// GL's ρ (equation 8.7 with vector lengths): the larger of the two axes' footprints in
// level-0 texels. Zero derivatives give 0; infinite or NaN ones give +infinity.
float footprint_texels(const Texture& t, vec2 duv_dx, vec2 duv_dy);

// λ = log2(ρ) + bias, clamped to [min_lod, max_lod] (GL equation 8.6). Never NaN: a
// non-finite footprint selects the coarsest level, a zero one the base level.
float texture_lod(const Texture& t, const SamplerState& s, vec2 duv_dx, vec2 duv_dy);

// texture(sampler, uv), texture2D, texture_lod(sampler, uv, lod) (GLSL's textureLod) and
// texture_grad(sampler, uv, duv_dx, duv_dy) are defined in sampler_inline.hpp, once for a
// glm::vec2 uv and for 8 lanes of them (a WVec2 and the mask of lanes to read).

// The pieces, for tests and for students.
// Wraps integer texel index i into [0, size), or −1 for "outside" under clamp_to_border.
int wrap_index(int i, int size, Wrap wrap);
vec4 sample_nearest(const MipLevel& level, vec2 uv, const SamplerState& s);
inline vec4 sample_bilinear(const MipLevel& level, vec2 uv, const SamplerState& s);
vec4 sample_nearest(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v);
vec4 sample_bilinear(const Texture& t, vec2 uv, Wrap wrap_u, Wrap wrap_v);

}  // namespace glass

// The definitions of the functions above that a shader calls per fragment are in
// sampler_inline.hpp, so that their common path (bilinear or trilinear, a footprint inside the
// level) inlines into the shader; what is rare (wrapping at an edge, anisotropy, traces) is
// in sampler.cpp.
#include "sampler_inline.hpp"
