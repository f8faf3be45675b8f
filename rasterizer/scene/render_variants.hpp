// render()'s compile-time dispatch: a material's runtime Features to the one SceneShader<F>
// instantiation that has exactly them. One translation unit per shading model
// (render_variants_<model>.cpp) instantiates that model's variants, so the 34 variants (and pbr's 16)
// compile in parallel rather than in one long file.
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

// next(std::true_type{}) or next(std::false_type{}): a runtime bool to a compile-time one.
template <class Next>
void branch(bool v, Next&& next) {
  if (v) next(std::true_type{});
  else next(std::false_type{});
}

// fn(std::integral_constant<Features, F>{}) for the F equal to `f`, with f.model == M. Unlit
// variants have no specular term and no lights, so those combinations are not compiled.
template <ShadingModel M, class Fn>
void with_variant(const Features& f, Fn&& fn) {
  branch(f.textured, [&](auto textured) {
    branch(f.specular, [&](auto specular) {
      branch(f.point_lights, [&](auto points) {
        branch(f.directional_lights, [&](auto directionals) {
          constexpr Features F{M, decltype(textured)::value, decltype(specular)::value, decltype(points)::value,
                               decltype(directionals)::value, false};
          if constexpr (M != ShadingModel::unlit || (!F.specular && !F.point_lights && !F.directional_lights))
            fn(std::integral_constant<Features, F>{});
        });
      });
    });
  });
}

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
