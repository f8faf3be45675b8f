// A student's hand-in: Phong shading (Phong 1975), written against Glass's shader contract
// (rasterizer/pipeline/shader.hpp) as the assignment asks:
//
//   c = ambient·k_d + Σ_lights radiance · (k_d·max(n·l, 0) + k_s·max(r·v, 0)^s),
//   r = 2(n·l)n − l, the specular term zero where n·l <= 0 (Glass's reflectance.hpp)
//
// with the position and normal interpolated and the normal renormalised per fragment.
// Unit vectors are v / |v|, as the reference's safe_normalize() computes them: glm::normalize
// multiplies by inversesqrt(v·v) instead, which can differ in the last bit, and the
// autograder compares pixels exactly. For the same reason the power is glass::pow, the one
// Glass's shaders use (glass_math.hpp): the C library's powf can differ from it in the last bit
// (and differs between its own FMA and SSE2 builds), which the autograder would see.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include <glass.hpp>

namespace student {

struct PhongShader {
  struct Varyings {
    glm::vec3 world_position;
    glm::vec3 normal;
  };
  glm::mat4 model{1}, view_projection{1};
  glm::mat3 normals{1};  // the normal matrix, inverse transpose of model's upper 3x3
  const glass::Lights* lights = nullptr;
  glass::Material material;
  glm::vec3 eye{0, 0, 3};

  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    const glm::vec4 world = model * glm::vec4(in.position, 1.0f);
    return {view_projection * world, {glm::vec3(world), normals * in.normal}};
  }

  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    const glm::vec3 n = f.varyings.normal / glm::length(f.varyings.normal);  // interpolation shortens it
    return glm::vec4(lit(f.varyings.world_position, n), 1.0f);
  }

  // The colour at point p with unit normal n.
  glm::vec3 lit(glm::vec3 p, glm::vec3 n) const {
    const glm::vec3 v = (eye - p) / glm::length(eye - p);
    glm::vec3 color = lights->ambient * material.diffuse;
    for (const glass::PointLight& light : lights->points) {
      const glm::vec3 to_light = light.position - p;
      const float d = glm::length(to_light);
      const float falloff = 1.0f / (light.constant + light.linear * d + light.quadratic * d * d);
      color += light.color * falloff * reflected(n, to_light / d, v);
    }
    for (const glass::DirectionalLight& light : lights->directionals)
      color += light.color * reflected(n, -light.direction / glm::length(light.direction), v);
    return color;
  }

  // k_d·max(n·l, 0) + k_s·max(r·v, 0)^s: one light's share before its colour.
  glm::vec3 reflected(glm::vec3 n, glm::vec3 l, glm::vec3 v) const {
    const float n_dot_l = glm::dot(n, l);
    float specular = 0.0f;
    if (n_dot_l > 0) {
      const glm::vec3 r = 2.0f * n_dot_l * n - l;
      specular = glass::pow(std::max(glm::dot(r, v), 0.0f), material.shininess);
    }
    return material.diffuse * std::max(n_dot_l, 0.0f) + material.specular * specular;
  }
};

// What render_with() calls once per object: the shader with that object's uniforms.
inline PhongShader make_phong_shader(const glass::ObjectContext& object) {
  return {object.model, object.view_projection, object.normals, &object.lights, object.material, object.eye};
}

}  // namespace student
