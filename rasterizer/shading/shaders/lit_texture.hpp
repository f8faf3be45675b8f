// The lecture's textured-and-lit shader, reproduced operation for operation so that a
// student can compare it with their WebGL version:
//
//   vLightWeighting = uUseLighting
//       ? uAmbientColor + uPointLightingColor * max(dot(normalize(vTransformedNormal.xyz),
//                                                       normalize(uPointLightingLocation - vPosition.xyz)), 0.0)
//       : vec3(1.0);
//   fragmentColor = uUseTextures ? texture2D(uSampler, vec2(vTextureCoord.s, vTextureCoord.t))
//                                : vec4(1.0);
//   gl_FragColor = vec4(fragmentColor.rgb * vLightWeighting, fragmentColor.a);
//
// (per fragment, in world space here). The two switches are uniforms, as in the lecture;
// Glass's scene layer (a later lesson) chooses a variant at compile time instead.
#pragma once

#include <optional>

#include "../../geometry/mesh.hpp"
#include "../../pipeline/counters.hpp"
#include "../../pipeline/shader.hpp"
#include "../../texture/sampler.hpp"
#include "../../pipeline/wide_fragment.hpp"
#include "../../texture/sampler_wide.hpp"

namespace glass {

struct LitTextureShader {
  struct Varyings {
    vec2 texture_coord;
    vec3 transformed_normal;
    vec3 position;
  };
  mat4 model{1}, view_projection{1};
  mat3 normals{1};  // normal_matrix(model)
  bool use_lighting = true, use_textures = true;
  vec3 ambient_color{0.2f, 0.2f, 0.2f};
  vec3 point_lighting_location{0, 0, 0};
  vec3 point_lighting_color{0.8f, 0.8f, 0.8f};
  Sampler2D sampler;

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 position = model * vec4(in.position, 1.0f);
    return {view_projection * position, {in.uv, normals * in.normal, vec3(position)}};
  }
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    vec3 light_weighting(1.0f);
    if (use_lighting) {
      ++counters().lighting_evaluations;
      // GLSL leaves normalize(0) undefined (here it is NaN): a zero normal, or a light at the
      // shaded point, has no direction and adds no diffuse light. Otherwise the lecture's formula.
      const vec3 normal = f.varyings.transformed_normal, to_light = point_lighting_location - f.varyings.position;
      float diffuse = 0.0f;
      if (glm::dot(normal, normal) > 0 && glm::dot(to_light, to_light) > 0) {
        const vec3 n = glm::normalize(normal);
        const vec3 l = glm::normalize(to_light);
        diffuse = std::max(glm::dot(n, l), 0.0f);
      }
      light_weighting = ambient_color + point_lighting_color * diffuse;
    }
    const vec4 fragment_color = use_textures ? texture2D(sampler, f.varyings.texture_coord) : vec4(1.0f);
    return vec4(vec3(fragment_color) * light_weighting, fragment_color.a);
  }

  // The same, 8 pixels at a time (pipeline/wide_fragment.hpp): bit for bit the scalar colour.
  struct WideVaryings {
    WVec2 texture_coord;
    WVec3 transformed_normal;
    WVec3 position;
  };
  WideColor fragment(const WideFragment<Varyings, WideVaryings>& f) const {
    WVec3 light_weighting(vec3(1.0f));
    if (use_lighting) {
      counters().lighting_evaluations += std::uint64_t(stdx::popcount(f.active));
      const WVec3 normal = f.varyings.transformed_normal, to_light = point_lighting_location - f.varyings.position;
      const WMask lit = dot(normal, normal) > 0.0f && dot(to_light, to_light) > 0.0f;
      // glm::normalize(v) is v * inversesqrt(dot(v, v)), and inversesqrt(x) is 1 / sqrt(x).
      const WVec3 n = normal * (1.0f / stdx::sqrt(dot(normal, normal)));
      const WVec3 l = to_light * (1.0f / stdx::sqrt(dot(to_light, to_light)));
      const WFloat diffuse = select(lit, max(dot(n, l), WFloat(0.0f)), WFloat(0.0f));
      light_weighting = ambient_color + point_lighting_color * diffuse;
    }
    const WVec4 fragment_color =
        use_textures ? texture2D(sampler, f.varyings.texture_coord, f.active) : WVec4(vec4(1.0f));
    return {WVec4(fragment_color.xyz() * light_weighting, fragment_color.w)};
  }
};

}  // namespace glass
