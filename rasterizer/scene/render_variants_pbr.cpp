// The pbr variants: PbrSceneShader (scene/pbr_scene_shader.hpp), one for each combination of
// textured and normal_map (render_variants.hpp's table).
#include "pbr_scene_shader.hpp"
#include "render_variants.hpp"

namespace glass::detail {

template <>
void draw_variant<ShadingModel::pbr>(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features) {
  const ObjectContext c = object_context(job, object, mesh);
  with_variant<ShadingModel::pbr>(features, [&](auto variant) {
    constexpr Features F = decltype(variant)::value;
    const PbrSceneShader<F> shader{pbr_shader(c)};
    draw_done(job, draw(*job.target, c.mesh, shader, object_draw_options(job, object)));
  });
}

}  // namespace glass::detail
