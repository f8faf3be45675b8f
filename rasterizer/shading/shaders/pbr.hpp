// glTF's metallic-roughness shading model (shading/pbr.hpp's BRDF) as a shader: position,
// normal and uv interpolated, the normal renormalised, every light evaluated per fragment.
// The base colour texture (sRGB, loaded as linear) multiplies the base colour factor; the
// metallic-roughness texture's B and G channels multiply the metallic and roughness factors
// (glTF 2.0, 3.9.2). Either texture may be absent (a null texture), which reads as 1.
// Scalar only: it takes draw()'s scalar path, the one a student steps through.
#pragma once

#include <optional>

#include "../../geometry/mesh.hpp"
#include "../../pipeline/shader.hpp"
#include "../../texture/sampler.hpp"
#include "../pbr.hpp"

namespace glass {

struct PbrShader {
  struct Varyings {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
  };
  mat4 model{1}, view_projection{1};
  mat3 normals{1};  // normal_matrix(model)
  const Lights* lights = nullptr;
  PbrMaterial material;
  Sampler2D base_color_texture{}, metallic_roughness_texture{};  // .texture null: none
  vec3 eye{0, 0, 3};

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    return {view_projection * world, {vec3(world), normals * in.normal, in.uv}};
  }
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    PbrMaterial m = material;
    if (base_color_texture.texture) m.base_color *= vec3(texture(base_color_texture, f.varyings.uv));
    if (metallic_roughness_texture.texture) {
      const vec4 t = texture(metallic_roughness_texture, f.varyings.uv);
      m.roughness *= t.g, m.metallic *= t.b;
    }
    const vec3 n = safe_normalize(f.varyings.normal);
    return vec4(pbr_shade(*lights, m, f.varyings.world_position, n, eye), 1.0f);
  }
};

}  // namespace glass
