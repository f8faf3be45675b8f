// The scene layer's pbr variants: PbrShader (shading/shaders/pbr.hpp) with only what a material
// uses compiled in.
//
//   Features             what is compiled in
//   textured             any of the base-colour, metallic-roughness, occlusion and emissive textures:
//                        uv varyings and pbr_material_at (each texture read only if it is bound)
//   normal_map           tangent varyings and the normal map through the tangent frame (uv too)
//   vertex_color         the mesh's RGBA colours (glTF's COLOR_0) interpolated; they multiply the base
//                        colour and its alpha after pbr_material_at (base = factor × texture × COLOR_0)
//
// 8 variants (render_variants.hpp's table); the lights are run-time loops. Each computes what
// PbrShader computes, through the same functions (pbr_material_at, pbr_normal, pbr_shade), so
// their images are the same bit for bit (tests/file_materials_test.cpp). Like PbrShader, its
// varyings and fragment() are written once over the lane type (pipeline/shader.hpp).
#pragma once

#include <optional>

#include "../pipeline/shader.hpp"
#include "../shading/shaders/pbr.hpp"
#include "scene_shader.hpp"

namespace glass {

namespace pbr_varyings {
// SceneShader's own varyings (scene_shader.hpp): each is interpolated alone, so their order is
// PbrShader's values either way.
// With vertex colours: the same members and the colour last, as RGBA (its alpha multiplies the opacity).
template <class F>
struct SurfaceColor {
  Vec3<F> world_position;
  Vec3<F> normal;
  Vec4<F> vertex_color;
  static constexpr const char* names[] = {"world_position", "normal", "vertex_color"};
};
template <class F>
struct TexturedSurfaceColor {
  Vec3<F> world_position;
  Vec3<F> normal;
  Vec2<F> uv;
  Vec4<F> vertex_color;
  static constexpr const char* names[] = {"world_position", "normal", "uv", "vertex_color"};
};
template <class F>
struct MappedSurfaceColor {
  Vec2<F> uv;
  Vec3<F> world_position;
  Vec3<F> normal;
  Vec4<F> tangent;
  Vec4<F> vertex_color;
  static constexpr const char* names[] = {"uv", "world_position", "normal", "tangent", "vertex_color"};
};

template <Features Has, class F>
constexpr auto pick() {
  if constexpr (Has.vertex_color) {
    if constexpr (Has.normal_map) return MappedSurfaceColor<F>{};
    else if constexpr (Has.textured) return TexturedSurfaceColor<F>{};
    else return SurfaceColor<F>{};
  } else if constexpr (Has.normal_map) return scene_varyings::MappedSurface<F>{};
  else if constexpr (Has.textured) return scene_varyings::TexturedSurface<F>{};
  else return scene_varyings::Surface<F>{};
}
}  // namespace pbr_varyings

template <Features F>
struct PbrSceneShader {
  static_assert(F.model == ShadingModel::pbr && F == variant_of(F));
  template <class Lane>
  using VaryingsOf = decltype(pbr_varyings::pick<F, Lane>());
  using Varyings = VaryingsOf<float>;

  PbrShader uniforms;  // the reference's uniforms, as pbr_shader(ObjectContext) sets them (render.hpp)

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const PbrShader& u = uniforms;
    const vec4 world = u.model * vec4(in.position, 1.0f);
    const vec4 clip = u.view_projection * world;
    if constexpr (F.normal_map && F.vertex_color) {
      const vec3 t = safe_normalize(mat3(u.model) * vec3(in.tangent), vec3(0));
      return {clip, {in.uv, vec3(world), u.normals * in.normal, vec4(t, in.tangent.w * u.mirror), in.color}};
    } else if constexpr (F.textured && F.vertex_color) {
      return {clip, {vec3(world), u.normals * in.normal, in.uv, in.color}};
    } else if constexpr (F.vertex_color) {
      return {clip, {vec3(world), u.normals * in.normal, in.color}};
    } else if constexpr (F.normal_map) {
      const vec3 t = safe_normalize(mat3(u.model) * vec3(in.tangent), vec3(0));
      return {clip, {in.uv, vec3(world), u.normals * in.normal, vec4(t, in.tangent.w * u.mirror)}};
    } else if constexpr (F.textured) {
      return {clip, {vec3(world), u.normals * in.normal, in.uv}};
    } else {
      return {clip, {vec3(world), u.normals * in.normal}};
    }
  }

  template <class Frag>
  FragmentColor<Frag> fragment(const Frag& f) const {
    using Lane = typename Frag::Lane;
    const PbrShader& u = uniforms;
    const PbrMaps& maps = u.maps;
    const auto& in = f.varyings;
    const Vec2<Lane> zero{Lane(0.0f), Lane(0.0f)};
    Vec2<Lane> dx = zero, dy = zero;
    if constexpr (F.textured || F.normal_map) dx = f.dFdx().uv, dy = f.dFdy().uv;
    PbrMaterialOf<Lane> m = material_lanes<Lane>(u.material);
    Lane alpha(u.opacity);
    if constexpr (F.textured) m = pbr_material_at(u.material, u.opacity, maps, in.uv, dx, dy, alpha, f.active);
    if constexpr (F.vertex_color) {  // glTF: base colour = factor × texture × COLOR_0
      trace("vertex_color", in.vertex_color);
      m.base_color *= xyz(in.vertex_color);
      alpha *= in.vertex_color.w;
    }
    const Mask<Lane> discarded = alpha_masked(alpha, u.alpha_cutoff);
    const Mask<Lane> shaded = f.active && !discarded;
    if (none_of(shaded)) return discard_where(discarded, Vec4<Lane>(vec4(0.0f)));
    const bool flip = u.two_sided && !f.front_facing;
    Vec3<Lane> n;
    if constexpr (F.normal_map) n = pbr_normal(in.normal, in.tangent, maps, in.uv, dx, dy, flip, shaded);
    else n = pbr_normal(in.normal, Vec4<Lane>(vec4(0)), maps, zero, dx, dy, flip, shaded);  // maps.normal unbound: not read
    return discard_where(discarded, Vec4<Lane>(pbr_shade(*u.lights, m, in.world_position, n, u.eye, shaded), Lane(1.0f)));
  }
};

}  // namespace glass
