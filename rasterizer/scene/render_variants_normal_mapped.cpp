// The normal_mapped variants of SceneShader (see render_variants.hpp).
#include "render_variants.hpp"

namespace glass::detail {

template <>
void draw_variant<ShadingModel::normal_mapped>(RenderJob& job, std::size_t object, std::size_t mesh, const Features& features) {
  draw_variant_impl<ShadingModel::normal_mapped>(job, object, mesh, features);
}

}  // namespace glass::detail
