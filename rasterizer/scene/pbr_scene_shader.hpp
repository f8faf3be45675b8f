// The scene layer's pbr variants: PbrShader (shading/shaders/pbr.hpp) with only what a material
// uses compiled in.
//
//   Features             what is compiled in
//   textured             any of the base-colour, metallic-roughness, occlusion and emissive textures:
//                        uv varyings and pbr_material_at (each texture read only if it is bound)
//   normal_map           tangent varyings and the normal map through the tangent frame (uv too)
//
// 4 variants (render_variants.hpp's table); the lights are run-time loops. Each computes what
// PbrShader computes, through the same functions (pbr_material_at, pbr_normal, pbr_shade), so
// their images are the same bit for bit (tests/file_materials_test.cpp). Scalar only, like
// PbrShader: draw() takes its scalar path.
#pragma once

#include <optional>

#include "../pipeline/shader.hpp"
#include "../shading/shaders/pbr.hpp"
#include "scene_shader.hpp"

namespace glass {

namespace pbr_varyings {
// SceneShader's own varyings (scene_shader.hpp): each is interpolated alone, so their order is
// PbrShader's values either way.
template <Features F>
constexpr auto pick() {
  if constexpr (F.normal_map) return scene_varyings::MappedSurface<float>{};
  else if constexpr (F.textured) return scene_varyings::TexturedSurface<float>{};
  else return scene_varyings::Surface<float>{};
}
}  // namespace pbr_varyings

template <Features F>
struct PbrSceneShader {
  static_assert(F.model == ShadingModel::pbr && F == variant_of(F));
  using Varyings = decltype(pbr_varyings::pick<F>());

  PbrShader uniforms;  // the reference's uniforms, as pbr_shader(ObjectContext) sets them (render.hpp)

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const PbrShader& u = uniforms;
    const vec4 world = u.model * vec4(in.position, 1.0f);
    const vec4 clip = u.view_projection * world;
    if constexpr (F.normal_map) {
      const vec3 t = safe_normalize(mat3(u.model) * vec3(in.tangent), vec3(0));
      return {clip, {in.uv, vec3(world), u.normals * in.normal, vec4(t, in.tangent.w * u.mirror)}};
    } else if constexpr (F.textured) {
      return {clip, {vec3(world), u.normals * in.normal, in.uv}};
    } else {
      return {clip, {vec3(world), u.normals * in.normal}};
    }
  }

  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    const PbrShader& u = uniforms;
    const PbrMaterial& material = u.material;
    const PbrMaps& maps = u.maps;
    const float opacity = u.opacity, alpha_cutoff = u.alpha_cutoff;
    const bool two_sided = u.two_sided;
    const Varyings& in = f.varyings;
    PbrMaterial m = material;
    float alpha = opacity;
    vec2 dx{0}, dy{0};
    if constexpr (F.textured || F.normal_map) dx = f.dFdx().uv, dy = f.dFdy().uv;
    if constexpr (F.textured) m = pbr_material_at(material, opacity, maps, in.uv, dx, dy, alpha);
    if (alpha_cutoff >= 0 && alpha < alpha_cutoff) return std::nullopt;
    const bool flip = two_sided && !f.front_facing;
    vec3 n;
    if constexpr (F.normal_map) n = pbr_normal(in.normal, in.tangent, maps, in.uv, dx, dy, flip);
    else n = pbr_normal(in.normal, vec4(0), maps, vec2(0), dx, dy, flip);  // maps.normal unbound: not read
    return vec4(pbr_shade(*u.lights, m, in.world_position, n, u.eye), 1.0f);
  }
};

}  // namespace glass
