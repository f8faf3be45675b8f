// Phong shading (1975): position and normal interpolated, lighting per fragment, the
// interpolated normal renormalised (interpolation shortens it).
#pragma once

#include <optional>

#include "../../pipeline/shader.hpp"
#include "../../geometry/mesh.hpp"
#include "../camera.hpp"
#include "../reflectance.hpp"
#include "../reflectance_wide.hpp"
#include "../../pipeline/wide_fragment.hpp"

namespace glass {

struct PhongShader {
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
  // The same, 8 pixels at a time (pipeline/wide_fragment.hpp): bit for bit the scalar colour.
  struct WideVaryings {
    WVec3 world_position;
    WVec3 normal;
  };
  WideColor fragment(const WideFragment<Varyings, WideVaryings>& f) const {
    const WVec3 n = safe_normalize(f.varyings.normal, f.active);
    return {WVec4(shade(*lights, material, f.varyings.world_position, n, eye, f.active), WFloat(1.0f))};
  }
};

}  // namespace glass
