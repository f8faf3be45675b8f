// glTF's metallic-roughness shading model (shading/pbr.hpp's BRDF) as a shader: position,
// normal, uv and tangent interpolated, the normal renormalised, every light evaluated per
// fragment. It is the reference the scene layer's pbr variants (scene/pbr_scene_shader.hpp) are
// held to bit for bit: both read the material with pbr_material_at and the normal with
// pbr_normal below.
//
// The textures (PbrMaps), each optional (a null texture reads as 1, and is not sampled), with
// glTF 2.0's meaning ("Materials"):
//   base_color          sRGB, loaded as linear: multiplies the base colour; its alpha the opacity
//   metallic_roughness  data: G multiplies the roughness, B the metallic factor
//   occlusion           data: R; occlusion = 1 + strength · (R − 1), on the ambient term only
//   emissive            sRGB, loaded as linear: multiplies the emissive factor
//   normal              data, tangent space: n = normalize(TBN · normalize(d.x·s, d.y·s, d.z)), d the
//                       decoded texel (decode_normal), s the normal scale (s = 1: decode_normal's own)
// Each texture may have its own uv transform (PbrMaps::*_uv, glTF's KHR_texture_transform).
// Every texture is sampled with texture_grad at the fragment's uv derivatives (mipmapped, as the
// sampler says). A back face of a double-sided material (`two_sided`) is lit with its normal
// reversed, as glTF says. Alpha: with `alpha_cutoff` ≥ 0 (glTF's MASK) a fragment whose alpha is
// below it is discarded; otherwise alpha is ignored and the colour is opaque.
// Its varyings and fragment() are written once over the lane type (pipeline/shader.hpp), as are
// pbr_material_at and pbr_normal: one fragment on the path a student steps through, 8 lanes on
// the wide path, the same bits (tests/wide_fragment_test.cpp).
#pragma once

#include <optional>

#include "../../mesh.hpp"
#include "../../geometry/tangents.hpp"
#include "../../pipeline/draw.hpp"
#include "../../pipeline/shader.hpp"
#include "../../pipeline/trace.hpp"
#include "../../pipeline/wide_fragment.hpp"
#include "../../texture/sampler.hpp"
#include "../../texture/uv_transform.hpp"
#include "../normal_map.hpp"
#include "../pbr.hpp"

namespace glass {

// A pbr material's textures as a shader holds them: .texture null means none.
struct PbrMaps {
  Sampler2D base_color{}, metallic_roughness{}, occlusion{}, emissive{}, normal{};
  float normal_scale = 1.0f, occlusion_strength = 1.0f;
  NormalMapConvention convention = NormalMapConvention::opengl;
  // Each texture's uv transform (KHR_texture_transform): the identity is skipped, not applied.
  UvTransform base_color_uv{}, metallic_roughness_uv{}, occlusion_uv{}, emissive_uv{}, normal_uv{};
};

// texture_grad at uv through the texture's transform: the uv and its derivatives mapped alike.
// One texture_grad call, not one a branch: in lanes each call site is a copy of the gather.
template <class V2>
inline Vec4<lane_t<V2>> sample_transformed(const Sampler2D& s, const UvTransform& t, V2 uv, V2 duv_dx, V2 duv_dy,
                                           mask_t<V2> active = mask_t<V2>(true)) {
  const bool identity = t.identity();
  return texture_grad(s, identity ? uv : t.apply(uv), identity ? duv_dx : t.apply_to_derivative(duv_dx),
                      identity ? duv_dy : t.apply_to_derivative(duv_dy), active);
}

// The material at a fragment: the factors times the texels. `alpha` receives opacity × the base
// colour texel's alpha. F is float (one fragment) or WFloat (8 lanes). The four textures are
// read in this order by one loop, so that in lanes the read is one copy of the gather in the
// code, not four (they made a pbr variant's file take minutes to compile).
template <class F>
inline PbrMaterialOf<F> pbr_material_at(const PbrMaterial& factors, float opacity, const PbrMaps& maps, Vec2<F> uv,
                                        Vec2<F> duv_dx, Vec2<F> duv_dy, F& alpha, Mask<F> active = Mask<F>(true)) {
  PbrMaterialOf<F> m = material_lanes<F>(factors);
  alpha = F(opacity);
  const struct {
    const Sampler2D& sampler;
    const UvTransform& transform;
    const char* name;
  } textures[] = {{maps.base_color, maps.base_color_uv, "base_color"},
                  {maps.metallic_roughness, maps.metallic_roughness_uv, "metallic_roughness"},
                  {maps.occlusion, maps.occlusion_uv, "occlusion"},
                  {maps.emissive, maps.emissive_uv, "emissive"}};
  for (int k = 0; k < 4; ++k) {
    if (!textures[k].sampler.texture) continue;
    const Vec4<F> t = sample_transformed(textures[k].sampler, textures[k].transform, uv, duv_dx, duv_dy, active);
    trace(textures[k].name, t);
    if (k == 0) {
      m.base_color *= xyz(t);
      alpha *= t.w;
    } else if (k == 1) {
      m.roughness *= t.y, m.metallic *= t.z;  // G, B
    } else if (k == 2) {
      m.occlusion = 1.0f + maps.occlusion_strength * (t.x - 1.0f);  // R
    } else {
      m.emissive *= xyz(t);
    }
  }
  return m;
}

// glTF's MASK: the lanes whose alpha is below a cutoff ≥ 0 (none when the cutoff is negative).
template <LaneType F>
inline Mask<F> alpha_masked(F alpha, float cutoff) {
  return cutoff >= 0.0f ? Mask<F>(alpha < cutoff) : Mask<F>(false);
}

// The shading normal: the interpolated normal renormalised, or the normal map's through the
// tangent frame of the interpolated normal and tangent; reversed on a back face when `flip`.
template <class V>
inline V pbr_normal(V normal, Vec4<lane_t<V>> tangent, const PbrMaps& maps, Vec2<lane_t<V>> uv,
                    Vec2<lane_t<V>> duv_dx, Vec2<lane_t<V>> duv_dy, bool flip, mask_t<V> active = mask_t<V>(true)) {
  const V z(vec3(0, 0, 1));
  V n;
  if (maps.normal.texture) {
    const Frame<V> tbn = tangent_frame_of(normal, xyz(tangent), tangent.w, active);
    V mapped = decode_normal(sample_transformed(maps.normal, maps.normal_uv, uv, duv_dx, duv_dy, active),
                             maps.convention, z);
    if (maps.normal_scale != 1.0f)
      mapped = safe_normalize(V(mapped.x * maps.normal_scale, mapped.y * maps.normal_scale, mapped.z), z, active);
    trace("normal_map.normal", mapped);
    n = tbn * mapped;
  } else {
    n = safe_normalize(normal, z, active);
  }
  if (flip) n = -n;
  trace("n", n);
  return n;
}

struct PbrShader {
  template <class F>
  struct VaryingsOf {
    Vec3<F> world_position;
    Vec3<F> normal;
    Vec2<F> uv;
    Vec4<F> tangent;
  };
  using Varyings = VaryingsOf<float>;
  mat4 model{1}, view_projection{1};
  mat3 normals{1};   // normal_matrix(model)
  float mirror = 1;  // sign(det mat3(model)): the bitangent keeps pointing along +v
  const Lights* lights = nullptr;
  PbrMaterial material;
  PbrMaps maps{};
  float opacity = 1.0f;
  float alpha_cutoff = -1.0f;  // ≥ 0: glTF's MASK, discard below it
  bool two_sided = false;      // glTF's doubleSided: a back face lit with its normal reversed
  vec3 eye{0, 0, 3};

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    const vec3 t = safe_normalize(mat3(model) * vec3(in.tangent), vec3(0));
    return {view_projection * world, {vec3(world), normals * in.normal, in.uv, vec4(t, in.tangent.w * mirror)}};
  }
  template <class Frag>
  FragmentColor<Frag> fragment(const Frag& f) const {
    using F = typename Frag::Lane;
    const auto& in = f.varyings;
    const Vec2<F> dx = f.dFdx().uv, dy = f.dFdy().uv;
    F alpha(1.0f);
    const PbrMaterialOf<F> m = pbr_material_at(material, opacity, maps, in.uv, dx, dy, alpha, f.active);
    const Mask<F> discarded = alpha_masked(alpha, alpha_cutoff);
    const Mask<F> shaded = f.active && !discarded;
    if (none_of(shaded)) return discard_where(discarded, Vec4<F>(vec4(0.0f)));
    const Vec3<F> n = pbr_normal(in.normal, in.tangent, maps, in.uv, dx, dy, two_sided && !f.front_facing, shaded);
    return discard_where(discarded, Vec4<F>(pbr_shade(*lights, m, in.world_position, n, eye, shaded), F(1.0f)));
  }
};

GLASS_DRAW_IN_LIBRARY(PbrShader);  // compiled into the library (pipeline/draw.hpp)

}  // namespace glass
