// Flat shading: the whole triangle lit as at its first vertex, with that vertex's normal.
// Draw it with DrawOptions{.interpolation = Interpolation::flat}: the pipeline then hands
// every fragment the provoking (first) vertex's varyings.
#pragma once

#include <optional>

#include "../../pipeline/shader.hpp"
#include "../../geometry/mesh.hpp"
#include "../camera.hpp"
#include "../reflectance.hpp"

namespace glass {

struct FlatShader {
  struct Varyings {
    vec3 world_position;
    vec3 normal;
  };
  mat4 model{1}, view_projection{1};
  mat3 normals{1};  // normal_matrix(model)
  const Lights* lights = nullptr;
  Material material;
  vec3 eye{0, 0, 3};

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    return {view_projection * world, {vec3(world), normals * in.normal}};
  }
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    const vec3 n = safe_normalize(f.varyings.normal);
    return vec4(shade(*lights, material, f.varyings.world_position, n, eye), 1.0f);
  }
};

}  // namespace glass
