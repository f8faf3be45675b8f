// The pbr variants: PbrSceneShader (scene/pbr_scene_shader.hpp), one for each combination of
// textured, normal_map, point_lights and directional_lights.
#include "pbr_scene_shader.hpp"
#include "render_variants.hpp"

namespace glass::detail {

template <>
void draw_variant<ShadingModel::pbr>(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features) {
  const ObjectContext c = object_context(job, object, mesh);
  branch(features.textured, [&](auto textured) {
    branch(features.normal_map, [&](auto mapped) {
      branch(features.point_lights, [&](auto points) {
        branch(features.directional_lights, [&](auto directionals) {
          constexpr Features F{ShadingModel::pbr, decltype(textured)::value, false, decltype(points)::value,
                               decltype(directionals)::value, decltype(mapped)::value};
          const PbrSceneShader<F> shader{pbr_shader(c)};
          draw_done(job, draw(*job.target, c.mesh, shader, object_draw_options(job, object)));
        });
      });
    });
  });
}

}  // namespace glass::detail
