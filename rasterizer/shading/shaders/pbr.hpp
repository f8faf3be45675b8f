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
// Scalar only: it takes draw()'s scalar path, the one a student steps through.
#pragma once

#include <optional>

#include "../../mesh.hpp"
#include "../../geometry/tangents.hpp"
#include "../../pipeline/shader.hpp"
#include "../../pipeline/trace.hpp"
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
inline vec4 sample_transformed(const Sampler2D& s, const UvTransform& t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  if (t.identity()) return texture_grad(s, uv, duv_dx, duv_dy);
  return texture_grad(s, t.apply(uv), t.apply_to_derivative(duv_dx), t.apply_to_derivative(duv_dy));
}

// The material at a fragment: the factors times the texels. `alpha` receives opacity × the base
// colour texel's alpha.
inline PbrMaterial pbr_material_at(const PbrMaterial& factors, float opacity, const PbrMaps& maps, vec2 uv,
                                   vec2 duv_dx, vec2 duv_dy, float& alpha) {
  PbrMaterial m = factors;
  alpha = opacity;
  if (maps.base_color.texture) {
    const vec4 t = sample_transformed(maps.base_color, maps.base_color_uv, uv, duv_dx, duv_dy);
    trace("base_color", t);
    m.base_color *= vec3(t);
    alpha *= t.a;
  }
  if (maps.metallic_roughness.texture) {
    const vec4 t = sample_transformed(maps.metallic_roughness, maps.metallic_roughness_uv, uv, duv_dx, duv_dy);
    trace("metallic_roughness", t);
    m.roughness *= t.g, m.metallic *= t.b;
  }
  if (maps.occlusion.texture) {
    const vec4 t = sample_transformed(maps.occlusion, maps.occlusion_uv, uv, duv_dx, duv_dy);
    trace("occlusion", t);
    m.occlusion = 1.0f + maps.occlusion_strength * (t.r - 1.0f);
  }
  if (maps.emissive.texture) {
    const vec4 t = sample_transformed(maps.emissive, maps.emissive_uv, uv, duv_dx, duv_dy);
    trace("emissive", t);
    m.emissive *= vec3(t);
  }
  return m;
}

// The shading normal: the interpolated normal renormalised, or the normal map's through the
// tangent frame of the interpolated normal and tangent; reversed on a back face when `flip`.
inline vec3 pbr_normal(vec3 normal, vec4 tangent, const PbrMaps& maps, vec2 uv, vec2 duv_dx, vec2 duv_dy, bool flip) {
  vec3 n;
  if (maps.normal.texture) {
    const mat3 tbn = tangent_frame(normal, vec3(tangent), tangent.w);
    vec3 mapped =
        decode_normal(sample_transformed(maps.normal, maps.normal_uv, uv, duv_dx, duv_dy), maps.convention, vec3(0, 0, 1));
    if (maps.normal_scale != 1.0f)
      mapped = safe_normalize(vec3(mapped.x * maps.normal_scale, mapped.y * maps.normal_scale, mapped.z), vec3(0, 0, 1));
    trace("normal_map.normal", mapped);
    n = tbn * mapped;
  } else {
    n = safe_normalize(normal);
  }
  if (flip) n = -n;
  trace("n", n);
  return n;
}

struct PbrShader {
  struct Varyings {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
  };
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
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    const Varyings& in = f.varyings;
    const vec2 dx = f.dFdx().uv, dy = f.dFdy().uv;
    float alpha = 1;
    const PbrMaterial m = pbr_material_at(material, opacity, maps, in.uv, dx, dy, alpha);
    if (alpha_cutoff >= 0 && alpha < alpha_cutoff) return std::nullopt;
    const vec3 n = pbr_normal(in.normal, in.tangent, maps, in.uv, dx, dy, two_sided && !f.front_facing);
    return vec4(pbr_shade(*lights, m, in.world_position, n, eye), 1.0f);
  }
};

}  // namespace glass
