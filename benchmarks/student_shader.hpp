// The "student" scene's shader (issue 15): Blinn-Phong and a bilinear texture, written the way a
// course hands it out, a struct with normalize, max, pow and texture, and nothing of the
// library's shaders (no safe_normalize, no light list, no counters): what a student's own shader
// costs Glass. gl_renderer.cpp's STUDENT branch is the same formulas in GLSL, in the same order.
#pragma once

#include <glass.hpp>

namespace glass::bench {

struct StudentShader {
  struct Varyings {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
  };
  mat4 model{1}, view_projection{1};
  mat3 normals{1};
  vec3 eye{0, 0, 3};
  vec3 light_position{3, 3, 4}, light_color{1, 1, 1}, ambient{0.08f};
  vec3 specular{0.4f};
  float shininess = 48;
  Sampler2D base_color;

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    return {view_projection * world, {vec3(world), normals * in.normal, in.uv}};
  }
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    const vec3 n = glm::normalize(f.varyings.normal);
    const vec3 l = glm::normalize(light_position - f.varyings.world_position);
    const vec3 v = glm::normalize(eye - f.varyings.world_position);
    const vec3 h = glm::normalize(l + v);
    const vec3 albedo = vec3(texture(base_color, f.varyings.uv));
    const float diffuse = glm::max(glm::dot(n, l), 0.0f);
    const float lobe = glm::pow(glm::max(glm::dot(n, h), 0.0f), shininess);
    return vec4(albedo * (ambient + diffuse * light_color) + specular * lobe * light_color, 1.0f);
  }
};

}  // namespace glass::bench
