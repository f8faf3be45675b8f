// render()'s compile-time dispatch: a material's runtime Features to the one SceneShader<F>
// (or PbrSceneShader<F>) instantiation that has exactly its compile-time part. One translation
// unit per shading model (render_variants_<model>.cpp) instantiates that model's variants, so
// they compile in parallel rather than in one long file.
//
// The variant space, in one table (Filament's Variant.h is the model). An axis is compile-time
// only where it changes the varyings or the per-fragment (or per-vertex) work; everything else is
// a run-time loop or value, which costs nothing when a scene does not use it.
//
//   axis          compile-time for                        what it changes
//   model         all (6)                                 the varyings, vertex() and fragment()
//   textured      all                                     uv varyings, a texture_grad per fragment
//   specular      flat, gouraud, phong, normal_mapped     the lobe per fragment (per vertex for flat and
//                                                         gouraud, whose textured varyings split the light)
//   normal_map    pbr                                     tangent varyings, the normal map read
//   vertex_color  unlit, phong, pbr                       a colour varying (rgb; pbr rgba), one multiply
//   (lights)      none: a loop over each kind's vector    run time; an empty vector is an empty loop
//
//   unlit 4 (textured × vertex_color) + flat, gouraud, normal_mapped 4 each (textured × specular)
//   + phong 8 (textured × specular × vertex_color) + pbr 8 (textured × normal_map × vertex_color)
//   = 32 variants: kVariantCount, counted by the test of this table. The vertex colours are drawn
//   by the models a glTF file's materials (pbr, unlit) and an OBJ's or a Blinn-Phong override
//   (phong) use; under flat, gouraud and normal_mapped render() warns that they are not drawn.
#pragma once

#include <cstddef>
#include <type_traits>

#include "render.hpp"
#include "scene_shader.hpp"

namespace glass::detail {

// Draws mesh `mesh` of object `object` with SceneShader<F> for the F equal to `features`
// (features.model == M). Defined in render_variants_<M>.cpp.
template <ShadingModel M>
void draw_variant(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features);
template <>
void draw_variant<ShadingModel::unlit>(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features);
template <>
void draw_variant<ShadingModel::flat>(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features);
template <>
void draw_variant<ShadingModel::gouraud>(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features);
template <>
void draw_variant<ShadingModel::phong>(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features);
template <>
void draw_variant<ShadingModel::normal_mapped>(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features);
template <>
void draw_variant<ShadingModel::pbr>(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features);

// The models with the vertex_color axis (the table above).
constexpr bool has_vertex_color_variants(ShadingModel m) {
  return m == ShadingModel::unlit || m == ShadingModel::phong || m == ShadingModel::pbr;
}

// next(std::true_type{}) or next(std::false_type{}): a runtime bool to a compile-time one.
template <class Next>
void branch(bool v, Next&& next) {
  if (v) next(std::true_type{});
  else next(std::false_type{});
}

// fn(std::integral_constant<Features, F>{}) for the F equal to variant_of(f), with f.model == M:
// the table above. Unlit variants have no specular term, pbr ones no specular flag (the BRDF has
// its own lobe); only pbr has the normal_map axis (normal_mapped has it by its model).
template <ShadingModel M, class Fn>
void with_variant(const Features& f, Fn&& fn) {
  constexpr bool has_specular_axis = M != ShadingModel::unlit && M != ShadingModel::pbr;
  constexpr bool has_normal_map_axis = M == ShadingModel::pbr;
  constexpr bool has_vertex_color_axis = has_vertex_color_variants(M);
  branch(f.textured, [&](auto textured) {
    branch(has_specular_axis && f.specular, [&](auto specular) {
      branch(has_normal_map_axis && f.normal_map, [&](auto mapped) {
        branch(has_vertex_color_axis && f.vertex_color, [&](auto colored) {
          constexpr Features F{M, decltype(textured)::value, decltype(specular)::value, false, false,
                               decltype(mapped)::value, decltype(colored)::value};
          if constexpr ((has_specular_axis || !F.specular) && (has_normal_map_axis || !F.normal_map) &&
                        (has_vertex_color_axis || !F.vertex_color))
            fn(std::integral_constant<Features, F>{});
        });
      });
    });
  });
}

// How many variants the table compiles: with_variant's, counted at compile time.
template <ShadingModel M>
consteval int variants_of_model() {
  constexpr bool s = M != ShadingModel::unlit && M != ShadingModel::pbr, n = M == ShadingModel::pbr;
  return 2 * (s ? 2 : 1) * (n ? 2 : 1) * (has_vertex_color_variants(M) ? 2 : 1);
}
inline constexpr int kVariantCount = variants_of_model<ShadingModel::unlit>() + variants_of_model<ShadingModel::flat>() +
                                     variants_of_model<ShadingModel::gouraud>() + variants_of_model<ShadingModel::phong>() +
                                     variants_of_model<ShadingModel::normal_mapped>() +
                                     variants_of_model<ShadingModel::pbr>();
static_assert(kVariantCount == 32, "the variant table above says 32: keep the two in agreement");

template <ShadingModel M>
void draw_variant_impl(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features) {
  const ObjectContext c = object_context(job, object, mesh);
  with_variant<M>(features, [&](auto variant) {
    constexpr Features F = decltype(variant)::value;
    SceneShader<F> shader;
    shader.model = c.model;
    shader.view_projection = c.view_projection;
    shader.normals = c.normals;
    shader.mirror = glm::determinant(mat3(c.model)) < 0 ? -1.0f : 1.0f;
    shader.lights = &c.lights;
    shader.material = c.material;
    shader.eye = c.eye;
    if (c.base_color) shader.base_color = *c.base_color;
    if (c.normal_map) shader.normal_map = *c.normal_map;
    shader.convention = c.object.material.normal_map_convention;
    draw_done(job, draw(*job.target, c.mesh, shader, object_draw_options(job, object)));
  });
}

}  // namespace glass::detail
