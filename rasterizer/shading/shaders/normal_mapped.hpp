// Normal mapping: the shading normal read from a texture, in the surface's tangent frame.
//
// Two shaders compute the same thing in different spaces:
//   - TangentSpaceNormalMapShader (the lecture's way): per vertex, the vectors to the eye and
//     to each light are taken into tangent space with TBNᵀ and interpolated; per fragment the
//     decoded map normal is used as it is, and lit with the formulas of shade().
//   - WorldSpaceNormalMapShader (the alternative, what most engines do): the frame itself is
//     interpolated; per fragment it is re-orthonormalised, the map normal goes to world space,
//     n = TBN · n_t, and glass::shade() lights it exactly as PhongShader does.
// On a mesh whose frame varies slowly across each triangle they agree; where it turns a lot
// across one triangle (a coarse mesh), interpolating vectors expressed in per-vertex frames is
// not the same as expressing an interpolated vector in the per-pixel frame, and they differ
// (tests/normal_mapping_test.cpp measures both).
//
// The frame, at a vertex (tangent_frame, geometry/tangents.hpp), from a MeshVertex with generated tangents
// (geometry/tangents.hpp):
//   N = normalize(normals · normal)                          the normal matrix, as PhongShader
//   T = mat3(model) · tangent.xyz, Gram-Schmidt against N:   T ← normalize(T − N(N·T))
//   B = cross(N, T) · tangent.w · sign(det mat3(model))
// T is a surface direction, so it transforms by the model matrix; re-orthogonalising it against N
// makes TBN orthonormal even under a non-uniform scale, so TBNᵀ is its inverse. The determinant's
// sign keeps B along +v under a mirroring model matrix (cross(M·N, M·T) flips there); without
// one it is +1 and B = cross(N, T) · w, tangents.hpp's bitangent(). A tangent with no part
// orthogonal to N (or none generated: zero) gets Duff et al.'s frame from N alone.
//
// Uniforms, both shaders:
//   normal_map  a data texture (ColorRole::data), decoded by decode_normal with `convention`;
//               no texture (nullptr): the flat map, n_t = (0, 0, 1). A texel decoding to no
//               direction falls back to (0, 0, 1), the geometric normal.
//   base_color  no texture (nullptr): the material's diffuse alone; otherwise diffuse × texel rgb.
// Both maps are sampled with texture_grad and the exact derivatives of uv (f.dFdx().uv), so
// their mipmaps filter as the sampler state asks.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

#include "../../error.hpp"
#include "../../geometry/mesh.hpp"
#include "../../geometry/tangents.hpp"
#include "../../pipeline/shader.hpp"
#include "../../texture/sampler.hpp"
#include "../../texture/sampler_wide.hpp"
#include "../../pipeline/wide_fragment.hpp"
#include "../reflectance_wide.hpp"
#include "../camera.hpp"
#include "../normal_map.hpp"
#include "../reflectance.hpp"

namespace glass {

namespace detail {

// The material with its diffuse colour multiplied by the base-colour texel, when there is a texture.
inline Material textured(Material m, const Sampler2D& base_color, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  if (base_color.texture) m.diffuse *= vec3(texture_grad(base_color, uv, duv_dx, duv_dy));
  return m;
}

// The tangent-space normal at uv: decode_normal of the filtered texel, or (0, 0, 1) without a map.
inline vec3 map_normal(const Sampler2D& map, NormalMapConvention convention, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  if (!map.texture) return vec3(0, 0, 1);
  return decode_normal(texture_grad(map, uv, duv_dx, duv_dy), convention, vec3(0, 0, 1));
}

// +1, or −1 when the model matrix mirrors (see the frame above).
inline float mirror_sign(const mat4& model) { return glm::determinant(mat3(model)) < 0 ? -1.0f : 1.0f; }

}  // namespace detail

// The lecture's shader. Varyings hold at most 12 members, so it lights the ambient term and up
// to kMaxPoints point lights and kMaxDirectionals directional lights; vertex() throws
// glass::Error (with the counts) for more. Attenuation uses the world distance from the
// interpolated world position, as shade() does (a tangent-space vector interpolated between
// vertex frames does not keep the world length).
struct TangentSpaceNormalMapShader {
  static constexpr std::size_t kMaxPoints = 4, kMaxDirectionals = 4;
  struct Varyings {
    vec2 uv;
    vec3 world_position;
    vec3 to_eye;  // tangent space, unnormalised: TBNᵀ(eye − p)
    vec3 to_point0, to_point1, to_point2, to_point3;  // TBNᵀ(light.position − p)
    vec3 to_sun0, to_sun1, to_sun2, to_sun3;          // TBNᵀ · normalize(−light.direction)
  };
  // The light slots, by index (varyings cannot be arrays).
  static constexpr vec3 Varyings::*kPointSlots[kMaxPoints] = {&Varyings::to_point0, &Varyings::to_point1,
                                                              &Varyings::to_point2, &Varyings::to_point3};
  static constexpr vec3 Varyings::*kSunSlots[kMaxDirectionals] = {&Varyings::to_sun0, &Varyings::to_sun1,
                                                                  &Varyings::to_sun2, &Varyings::to_sun3};

  mat4 model{1}, view_projection{1};
  mat3 normals{1};  // normal_matrix(model)
  const Lights* lights = nullptr;
  Material material;
  vec3 eye{0, 0, 3};
  Sampler2D normal_map;
  NormalMapConvention convention = NormalMapConvention::opengl;
  Sampler2D base_color;

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    if (lights->points.size() > kMaxPoints || lights->directionals.size() > kMaxDirectionals)
      throw Error("TangentSpaceNormalMapShader: at most " + std::to_string(kMaxPoints) + " point and " +
                  std::to_string(kMaxDirectionals) + " directional lights, got " +
                  std::to_string(lights->points.size()) + " and " + std::to_string(lights->directionals.size()));
    const vec4 world = model * vec4(in.position, 1.0f);
    const vec3 p(world);
    const mat3 to_tangent = glm::transpose(
        tangent_frame(normals * in.normal, mat3(model) * vec3(in.tangent), in.tangent.w * detail::mirror_sign(model)));
    Varyings out{};
    out.uv = in.uv;
    out.world_position = p;
    out.to_eye = to_tangent * (eye - p);
    for (std::size_t i = 0; i < lights->points.size(); ++i)
      out.*kPointSlots[i] = to_tangent * (lights->points[i].position - p);
    for (std::size_t i = 0; i < lights->directionals.size(); ++i)
      out.*kSunSlots[i] = to_tangent * safe_normalize(-lights->directionals[i].direction);
    return {view_projection * world, out};
  }

  // shade()'s sum, term for term, with every vector in tangent space.
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    const Varyings& in = f.varyings;
    const vec2 duv_dx = f.dFdx().uv, duv_dy = f.dFdy().uv;
    const vec3 n = detail::map_normal(normal_map, convention, in.uv, duv_dx, duv_dy);
    const Material m = detail::textured(material, base_color, in.uv, duv_dx, duv_dy);
    const vec3 v = safe_normalize(in.to_eye, n);
    vec3 c = lights->ambient * m.diffuse;
    for (std::size_t i = 0; i < lights->points.size(); ++i) {
      const PointLight& light = lights->points[i];
      const float d = glm::length(light.position - in.world_position);
      if (!(d > 0)) continue;  // a light at the surface point has no direction (as in shade())
      c += light.color * attenuation(light, d) * reflected(m, n, safe_normalize(in.*kPointSlots[i], n), v);
    }
    for (std::size_t i = 0; i < lights->directionals.size(); ++i)
      c += lights->directionals[i].color * reflected(m, n, safe_normalize(in.*kSunSlots[i], n), v);
    return vec4(c, 1.0f);
  }

  // The same, 8 pixels at a time (pipeline/wide_fragment.hpp): each lane's decoded normal by the
  // scalar decode_normal, the texture reads' level of detail and the lighting in lanes.
  struct WideVaryings {
    WVec2 uv;
    WVec3 world_position;
    WVec3 to_eye;
    WVec3 to_point0, to_point1, to_point2, to_point3;
    WVec3 to_sun0, to_sun1, to_sun2, to_sun3;
  };
  static constexpr WVec3 WideVaryings::*kWidePointSlots[kMaxPoints] = {
      &WideVaryings::to_point0, &WideVaryings::to_point1, &WideVaryings::to_point2, &WideVaryings::to_point3};
  static constexpr WVec3 WideVaryings::*kWideSunSlots[kMaxDirectionals] = {
      &WideVaryings::to_sun0, &WideVaryings::to_sun1, &WideVaryings::to_sun2, &WideVaryings::to_sun3};

  WideColor fragment(const WideFragment<Varyings, WideVaryings>& f) const {
    const WideVaryings& in = f.varyings;
    const WMask& active = f.active;
    const WVec2 duv_dx = f.dFdx().uv, duv_dy = f.dFdy().uv;
    WVec3 n(vec3(0, 0, 1));
    if (normal_map.texture) {
      const WVec4 map = texture_grad(normal_map, in.uv, duv_dx, duv_dy, active);
      for (int i = 0; i < kWideLanes; ++i)
        if (active[std::size_t(i)]) n.set_lane(i, decode_normal(map.lane(i), convention, vec3(0, 0, 1)));
    }
    WVec3 diffuse(material.diffuse);
    if (base_color.texture) diffuse = material.diffuse * texture_grad(base_color, in.uv, duv_dx, duv_dy, active).xyz();
    const WVec3 v = safe_normalize(in.to_eye, n, active);
    WVec3 c = lights->ambient * diffuse;
    for (std::size_t i = 0; i < lights->points.size(); ++i) {
      const PointLight& light = lights->points[i];
      const WFloat d = length(light.position - in.world_position);
      const WMask lit = d > 0.0f;  // the scalar `continue` for a light at the surface point
      const WVec3 l = safe_normalize(in.*kWidePointSlots[i], n, active && lit);
      c = select(lit, c + light.color * attenuation(light, d) * reflected(material, diffuse, n, l, v, active, active && lit),
                 c);
    }
    for (std::size_t i = 0; i < lights->directionals.size(); ++i)
      c += lights->directionals[i].color *
           reflected(material, diffuse, n, safe_normalize(in.*kWideSunSlots[i], n, active), v, active, active);
    return {WVec4(c, WFloat(1.0f))};
  }
};

// The alternative: the frame interpolated, the map normal taken to world space per fragment,
// then shade() as PhongShader calls it. Any number of lights.
struct WorldSpaceNormalMapShader {
  struct Varyings {
    vec2 uv;
    vec3 world_position;
    vec3 normal;   // normals · normal
    vec4 tangent;  // xyz: mat3(model) · tangent.xyz, normalised; w: tangent.w · sign(det mat3(model))
  };
  mat4 model{1}, view_projection{1};
  mat3 normals{1};  // normal_matrix(model)
  const Lights* lights = nullptr;
  Material material;
  vec3 eye{0, 0, 3};
  Sampler2D normal_map;
  NormalMapConvention convention = NormalMapConvention::opengl;
  Sampler2D base_color;

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    const vec3 t = safe_normalize(mat3(model) * vec3(in.tangent), vec3(0));  // zero stays zero: tangent_frame falls back
    return {view_projection * world,
            {in.uv, vec3(world), normals * in.normal, vec4(t, in.tangent.w * detail::mirror_sign(model))}};
  }
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    const Varyings& in = f.varyings;
    const vec2 duv_dx = f.dFdx().uv, duv_dy = f.dFdy().uv;
    const mat3 tbn = tangent_frame(in.normal, vec3(in.tangent), in.tangent.w);  // re-orthonormalised per fragment
    const vec3 n = tbn * detail::map_normal(normal_map, convention, in.uv, duv_dx, duv_dy);
    const Material m = detail::textured(material, base_color, in.uv, duv_dx, duv_dy);
    return vec4(shade(*lights, m, in.world_position, n, eye), 1.0f);
  }

  // The same, 8 pixels at a time (pipeline/wide_fragment.hpp): each lane's frame and decoded
  // normal by the scalar functions, the texture reads' level of detail and the lighting in lanes.
  struct WideVaryings {
    WVec2 uv;
    WVec3 world_position;
    WVec3 normal;
    WVec4 tangent;
  };
  WideColor fragment(const WideFragment<Varyings, WideVaryings>& f) const {
    const WideVaryings& in = f.varyings;
    const WVec2 duv_dx = f.dFdx().uv, duv_dy = f.dFdy().uv;
    const WVec4 map = normal_map.texture ? texture_grad(normal_map, in.uv, duv_dx, duv_dy, f.active) : WVec4(vec4(0));
    WVec3 n = in.normal;
    for (int i = 0; i < kWideLanes; ++i) {
      if (!f.active[std::size_t(i)]) continue;
      const vec4 t = in.tangent.lane(i);
      const mat3 tbn = tangent_frame(in.normal.lane(i), vec3(t), t.w);
      n.set_lane(i, tbn * (normal_map.texture ? decode_normal(map.lane(i), convention, vec3(0, 0, 1)) : vec3(0, 0, 1)));
    }
    WVec3 diffuse(material.diffuse);
    if (base_color.texture) diffuse = material.diffuse * texture_grad(base_color, in.uv, duv_dx, duv_dy, f.active).xyz();
    return {WVec4(shade(*lights, material, diffuse, in.world_position, n, eye, f.active), WFloat(1.0f))};
  }
};

}  // namespace glass
