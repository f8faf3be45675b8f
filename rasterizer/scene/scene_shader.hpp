// The shader render() draws a scene's materials with: one template, specialised at compile
// time on the features a material uses. The lecture switches effects with uniforms
// (uUseLighting, uUseTextures) tested for every fragment; here a feature a material does not
// use is not in its variant at all: no varying for it, no texture read, no light loop.
//
//   Features             what is compiled in
//   model                unlit, flat, gouraud, phong or normal_mapped (scene.hpp's ShadingModel)
//   textured             the base-colour texture: uv varyings, one texture_grad per fragment
//   specular             the specular lobe (a material with specular 0 or Specular::none has none)
//   point_lights         the loop over point lights
//   directional_lights   the loop over directional lights
//   normal_map           pbr only: tangents interpolated, the normal read from the normal map
//
// The pbr model's variants are PbrSceneShader<F> (scene/pbr_scene_shader.hpp); the others are
// SceneShader<F> below.
//
// Each variant computes what the matching hand-written shader computes, operation for
// operation, so their images are the same bit for bit (tests/render_test.cpp): Phong as
// PhongShader, flat as FlatShader (lit once per vertex, the provoking vertex's colour for the
// whole triangle), Gouraud as GouraudShader, normal_mapped as WorldSpaceNormalMapShader, each
// lit by shade()'s sum in shade()'s order. Textured flat and Gouraud split the light into the
// diffuse weighting the texel multiplies and the specular light added to it.
#pragma once

#include <optional>
#include <string>

#include "../geometry/mesh.hpp"
#include "../geometry/tangents.hpp"
#include "../pipeline/shader.hpp"
#include "../pipeline/trace.hpp"
#include "../shading/lights.hpp"
#include "../shading/normal_map.hpp"
#include "../shading/reflectance.hpp"
#include "../shading/reflectance_wide.hpp"
#include "../texture/sampler_wide.hpp"
#include "../pipeline/wide_fragment.hpp"
#include "../texture/sampler.hpp"
#include "scene.hpp"

namespace glass {

struct Features {
  ShadingModel model = ShadingModel::phong;
  bool textured = false;
  bool specular = false;
  bool point_lights = false;
  bool directional_lights = false;
  bool normal_map = false;  // pbr only (scene/pbr_scene_shader.hpp): the tangent frame and the normal map
  friend constexpr bool operator==(const Features&, const Features&) = default;
};

// "phong+texture+specular+point+directional": the variant's name, as render() reports it.
std::string variant_name(const Features& f);

// The varyings of each variant: only what its features need.
namespace scene_varyings {
struct None {};
struct Uv {
  vec2 uv;
  static constexpr const char* names[] = {"uv"};
};
struct Color {
  vec3 color;
  static constexpr const char* names[] = {"color"};
};
struct Light {  // Gouraud with a texture: the light's two parts, the texture applied per fragment
  vec3 diffuse_light;
  vec3 specular_light;
  vec2 uv;
  static constexpr const char* names[] = {"diffuse_light", "specular_light", "uv"};
};
struct DiffuseLight {
  vec3 diffuse_light;
  vec2 uv;
  static constexpr const char* names[] = {"diffuse_light", "uv"};
};
struct Surface {
  vec3 world_position;
  vec3 normal;
  static constexpr const char* names[] = {"world_position", "normal"};
};
struct TexturedSurface {
  vec3 world_position;
  vec3 normal;
  vec2 uv;
  static constexpr const char* names[] = {"world_position", "normal", "uv"};
};
struct MappedSurface {  // as WorldSpaceNormalMapShader's
  vec2 uv;
  vec3 world_position;
  vec3 normal;
  vec4 tangent;
  static constexpr const char* names[] = {"uv", "world_position", "normal", "tangent"};
};

template <Features F>
constexpr auto pick() {
  if constexpr (F.model == ShadingModel::unlit) {
    if constexpr (F.textured) return Uv{};
    else return None{};
  } else if constexpr (F.model == ShadingModel::gouraud || F.model == ShadingModel::flat) {
    if constexpr (!F.textured) return Color{};
    else if constexpr (F.specular) return Light{};
    else return DiffuseLight{};
  } else if constexpr (F.model == ShadingModel::normal_mapped) {
    return MappedSurface{};
  } else {
    if constexpr (F.textured) return TexturedSurface{};
    else return Surface{};
  }
}

// Every variant has a wide path (pipeline/wide_fragment.hpp): its varyings over 8 lanes.
template <Features F>
inline constexpr bool wide = true;
struct WideNone {};
struct WideUv {
  WVec2 uv;
};
struct WideColor3 {
  WVec3 color;
};
struct WideLight {
  WVec3 diffuse_light;
  WVec3 specular_light;
  WVec2 uv;
};
struct WideDiffuseLight {
  WVec3 diffuse_light;
  WVec2 uv;
};
struct WideSurface {
  WVec3 world_position;
  WVec3 normal;
};
struct WideTexturedSurface {
  WVec3 world_position;
  WVec3 normal;
  WVec2 uv;
};
struct WideMappedSurface {
  WVec2 uv;
  WVec3 world_position;
  WVec3 normal;
  WVec4 tangent;
};
template <Features F>
constexpr auto pick_wide() {
  if constexpr (F.model == ShadingModel::unlit) {
    if constexpr (F.textured) return WideUv{};
    else return WideNone{};
  } else if constexpr (F.model == ShadingModel::gouraud || F.model == ShadingModel::flat) {
    if constexpr (!F.textured) return WideColor3{};
    else if constexpr (F.specular) return WideLight{};
    else return WideDiffuseLight{};
  } else if constexpr (F.model == ShadingModel::normal_mapped) {
    return WideMappedSurface{};
  } else {
    if constexpr (F.textured) return WideTexturedSurface{};
    else return WideSurface{};
  }
}
template <Features F, bool = wide<F>>
struct WideOf {
  struct Argument {};  // no wide fragment(): this overload is never viable
};
template <Features F>
struct WideOf<F, true> {
  using WideVaryings = decltype(pick_wide<F>());
  using Argument = WideFragment<decltype(pick<F>()), WideVaryings>;
};
}  // namespace scene_varyings

template <Features F>
struct SceneShader : scene_varyings::WideOf<F> {
  using Varyings = decltype(scene_varyings::pick<F>());
  static constexpr bool lit = F.model != ShadingModel::unlit;

  mat4 model{1}, view_projection{1};
  mat3 normals{1};  // normal_matrix(model)
  float mirror = 1;  // sign(det mat3(model)): B keeps pointing along +v under a mirroring model matrix
  const Lights* lights = nullptr;
  Material material;
  vec3 eye{0, 0, 3};
  Sampler2D base_color;  // used when F.textured
  Sampler2D normal_map;  // used when F.model is normal_mapped
  NormalMapConvention convention = NormalMapConvention::opengl;

  // shade() (reflectance.hpp) with only this variant's terms: the same sum in the same order
  // (for_each_light, which shade() lights through too).
  vec3 light(const Material& m, vec3 p, vec3 n, const mat3* tbn = nullptr) const {
    const vec3 v = safe_normalize(eye - p, n);
    vec3 c = lights->ambient * m.diffuse;
    if (tracing()) [[unlikely]]
      trace_vector("v (to the eye)", v, tbn);
    for_each_light<F.point_lights, F.directional_lights>(*lights, p, [&](vec3 l, vec3 radiance) {
      if (tracing()) [[unlikely]]
        trace_light(m, n, l, v, radiance, tbn);
      c += radiance * term(m, n, l, v);
    });
    if (tracing()) [[unlikely]]
      trace("lit colour", c);
    return c;
  }

  // light() over 8 lanes (reflectance_wide.hpp): the same sum in the same order, a lane skipping
  // a point light at its surface point as the scalar `continue` does.
  // `diffuse` is m.diffuse per lane (a textured material's diffuse × texel).
  WVec3 light(const Material& m, const WVec3& diffuse, const WVec3& p, const WVec3& n, const WMask& active) const {
    const WVec3 v = safe_normalize(eye - p, n, active);
    WVec3 c = lights->ambient * diffuse;
    if constexpr (F.point_lights) {
      for (const PointLight& l : lights->points) {
        const WVec3 to_light = l.position - p;
        const WFloat d = length(to_light);
        const WMask lit_lanes = d > 0.0f;
        const WVec3 to = safe_normalize(to_light, active && lit_lanes);
        c = select(lit_lanes, c + l.color * attenuation(l, d) * term(m, diffuse, n, to, v, active, active && lit_lanes),
                   c);
      }
    }
    if constexpr (F.directional_lights) {
      for (const DirectionalLight& l : lights->directionals)
        c += l.color * term(m, diffuse, n, WVec3(safe_normalize(-l.direction)), v, active, active);
    }
    return c;
  }
  static WVec3 term(const Material& m, const WVec3& diffuse, const WVec3& n, const WVec3& l, const WVec3& v,
                    const WMask& active, const WMask& counted) {
    if constexpr (F.specular) {
      return reflected(m, diffuse, n, l, v, active, counted);
    } else {
      counters().lighting_evaluations += std::uint64_t(active_lanes(counted));
      return diffuse * lambert(n, l);
    }
  }

  // For a traced fragment only: a vector in world space, and in tangent space when there is a frame.
  static void trace_vector(const char* name, vec3 w, const mat3* tbn) {
    trace(name, w);
    if (tbn) trace((std::string(name) + " in tangent space").c_str(), glm::transpose(*tbn) * w);
  }
  // One light's inputs and terms, recomputed for the trace (the lit colour is computed as untraced).
  static void trace_light(const Material& m, vec3 n, vec3 l, vec3 v, vec3 radiance, const mat3* tbn) {
    trace_vector("l (to the light)", l, tbn);
    trace("radiance", radiance);
    trace("diffuse term n.l", lambert(n, l));
    if constexpr (F.specular)
      trace("specular term", m.specular_model == Specular::phong ? phong_specular(n, l, v, m.shininess)
                                                                 : blinn_phong_specular(n, l, v, m.shininess));
  }

  // reflected() (reflectance.hpp), with the specular lobe only in variants that have one.
  static vec3 term(const Material& m, vec3 n, vec3 l, vec3 v) {
    if constexpr (F.specular) {
      return reflected(m, n, l, v);
    } else {
      ++counters().lighting_evaluations;
      return m.diffuse * lambert(n, l);
    }
  }

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    const vec4 clip = view_projection * world;
    if constexpr (F.model == ShadingModel::unlit) {
      if constexpr (F.textured) return {clip, {in.uv}};
      else return {clip, {}};
    } else if constexpr (F.model == ShadingModel::gouraud || F.model == ShadingModel::flat) {
      // Flat is lit here too, once per vertex; its fragments take the provoking vertex's light.
      const vec3 n = safe_normalize(normals * in.normal);
      if constexpr (!F.textured) {
        return {clip, {light(material, vec3(world), n)}};
      } else {
        const SplitLight split = split_light(vec3(world), n);
        if constexpr (F.specular) return {clip, {split.diffuse, split.specular, in.uv}};
        else return {clip, {split.diffuse, in.uv}};
      }
    } else if constexpr (F.model == ShadingModel::normal_mapped) {
      const vec3 t = safe_normalize(mat3(model) * vec3(in.tangent), vec3(0));
      return {clip, {in.uv, vec3(world), normals * in.normal, vec4(t, in.tangent.w * mirror)}};
    } else {
      if constexpr (F.textured) return {clip, {vec3(world), normals * in.normal, in.uv}};
      else return {clip, {vec3(world), normals * in.normal}};
    }
  }

  // Gouraud with a texture: the light at a vertex in two parts, the diffuse weighting
  // (ambient + Σ radiance·lambert, the lecture's vLightWeighting) that the fragment multiplies
  // by diffuse × texel, and the specular light it adds.
  struct SplitLight {
    vec3 diffuse{0, 0, 0}, specular{0, 0, 0};
  };
  SplitLight split_light(vec3 p, vec3 n) const {
    const vec3 v = safe_normalize(eye - p, n);
    SplitLight s{lights->ambient, vec3(0)};
    const auto add = [&](vec3 l, vec3 radiance) {
      ++counters().lighting_evaluations;
      s.diffuse += radiance * lambert(n, l);
      if constexpr (F.specular) {
        const float lobe = material.specular_model == Specular::phong ? phong_specular(n, l, v, material.shininess)
                                                                      : blinn_phong_specular(n, l, v, material.shininess);
        s.specular += radiance * material.specular * lobe;
      }
    };
    for_each_light<F.point_lights, F.directional_lights>(*lights, p, add);
    return s;
  }

  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    const Varyings& in = f.varyings;
    if constexpr (F.model == ShadingModel::unlit) {
      if constexpr (F.textured) {
        const vec4 texel = texture_grad(base_color, in.uv, f.dFdx().uv, f.dFdy().uv);
        trace("base_color", texel);
        return vec4(material.diffuse * vec3(texel), 1.0f);
      } else {
        return vec4(material.diffuse, 1.0f);
      }
    } else if constexpr (F.model == ShadingModel::gouraud || F.model == ShadingModel::flat) {
      // Flat: the light of the provoking vertex (GLSL `flat`), lit once in the vertex stage; the
      // uv interpolated. Gouraud: the light interpolated.
      const Varyings lit = [&] {
        if constexpr (F.model == ShadingModel::flat) return f.flat();
        else return in;
      }();
      if constexpr (!F.textured) {
        if constexpr (F.model == ShadingModel::flat) trace("lit colour (the provoking vertex's)", lit.color);
        return vec4(lit.color, 1.0f);
      } else {
        const vec4 texel = texture_grad(base_color, in.uv, f.dFdx().uv, f.dFdy().uv);
        trace("base_color", texel);
        vec3 c = material.diffuse * vec3(texel) * lit.diffuse_light;
        if constexpr (F.specular) c += lit.specular_light;
        return vec4(c, 1.0f);
      }
    } else if constexpr (F.model == ShadingModel::normal_mapped) {
      const vec2 duv_dx = f.dFdx().uv, duv_dy = f.dFdy().uv;
      const mat3 tbn = tangent_frame(in.normal, vec3(in.tangent), in.tangent.w);
      const vec3 mapped = decode_normal(texture_grad(normal_map, in.uv, duv_dx, duv_dy), convention, vec3(0, 0, 1));
      const vec3 n = tbn * mapped;
      trace("T", tbn[0]), trace("B", tbn[1]), trace("N", tbn[2]);
      trace("normal_map.normal", mapped);
      trace("n", n);
      Material m = material;
      if constexpr (F.textured) {
        const vec4 texel = texture_grad(base_color, in.uv, duv_dx, duv_dy);
        trace("base_color", texel);
        m.diffuse *= vec3(texel);
      }
      return vec4(light(m, in.world_position, n, &tbn), 1.0f);
    } else {
      const vec3 n = safe_normalize(in.normal);
      trace("n", n);
      Material m = material;
      if constexpr (F.textured) {
        const vec4 texel = texture_grad(base_color, in.uv, f.dFdx().uv, f.dFdy().uv);
        trace("base_color", texel);
        m.diffuse *= vec3(texel);
      }
      return vec4(light(m, in.world_position, n), 1.0f);
    }
  }

  // fragment() over 8 lanes, line for line the scalar one above. The normal-mapped variant
  // builds each lane's tangent frame and decoded normal with the scalar functions (per lane)
  // and lights the lanes together.
  WideColor fragment(const typename scene_varyings::WideOf<F>::Argument& f) const
    requires(scene_varyings::wide<F>)
  {
    const auto& in = f.varyings;
    const WMask& active = f.active;
    (void)in, (void)active;  // (the untextured unlit variant reads neither)
    if constexpr (F.model == ShadingModel::unlit) {
      if constexpr (F.textured) {
        const WVec4 texel = texture_grad(base_color, in.uv, f.dFdx().uv, f.dFdy().uv, active);
        return {WVec4(material.diffuse * texel.xyz(), WFloat(1.0f))};
      } else {
        return {WVec4(WVec3(material.diffuse), WFloat(1.0f))};
      }
    } else if constexpr (F.model == ShadingModel::gouraud || F.model == ShadingModel::flat) {
      if constexpr (!F.textured) {
        if constexpr (F.model == ShadingModel::flat) return {WVec4(WVec3(f.flat().color), WFloat(1.0f))};
        else return {WVec4(in.color, WFloat(1.0f))};
      } else {
        const WVec4 texel = texture_grad(base_color, in.uv, f.dFdx().uv, f.dFdy().uv, active);
        const auto lit = [&] {  // the provoking vertex's light (flat), or the interpolated one
          if constexpr (F.model == ShadingModel::flat) {
            const Varyings v = f.flat();
            if constexpr (F.specular) return scene_varyings::WideLight{WVec3(v.diffuse_light), WVec3(v.specular_light), {}};
            else return scene_varyings::WideDiffuseLight{WVec3(v.diffuse_light), {}};
          } else {
            return in;
          }
        }();
        WVec3 c = material.diffuse * texel.xyz() * lit.diffuse_light;
        if constexpr (F.specular) c += lit.specular_light;
        return {WVec4(c, WFloat(1.0f))};
      }
    } else if constexpr (F.model == ShadingModel::normal_mapped) {
      const WVec2 duv_dx = f.dFdx().uv, duv_dy = f.dFdy().uv;
      const WVec4 map = texture_grad(normal_map, in.uv, duv_dx, duv_dy, active);
      WVec3 n = in.normal;
      for (int i = 0; i < kWideLanes; ++i) {
        if (!active[std::size_t(i)]) continue;
        const vec4 t = in.tangent.lane(i);
        const mat3 tbn = tangent_frame(in.normal.lane(i), vec3(t), t.w);
        n.set_lane(i, tbn * decode_normal(map.lane(i), convention, vec3(0, 0, 1)));
      }
      WVec3 diffuse(material.diffuse);
      if constexpr (F.textured) diffuse = material.diffuse * texture_grad(base_color, in.uv, duv_dx, duv_dy, active).xyz();
      return {WVec4(light(material, diffuse, in.world_position, n, active), WFloat(1.0f))};
    } else {
      const WVec3 n = safe_normalize(in.normal, active);
      WVec3 diffuse(material.diffuse);
      if constexpr (F.textured)
        diffuse = material.diffuse * texture_grad(base_color, in.uv, f.dFdx().uv, f.dFdy().uv, active).xyz();
      return {WVec4(light(material, diffuse, in.world_position, n, active), WFloat(1.0f))};
    }
  }
};

}  // namespace glass
