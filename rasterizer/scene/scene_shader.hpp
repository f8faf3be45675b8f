// The shader render() draws a scene's materials with: one template, specialised at compile
// time on the features a material uses. The lecture switches effects with uniforms
// (uUseLighting, uUseTextures) tested for every fragment; here a feature that changes the
// varyings or the per-fragment work is a compile-time axis, so a material that does not use it
// has no varying for it and no texture read; the lights are loops over the scene's lights,
// which cost nothing when there are none of a kind. The variant space is one table, in
// render_variants.hpp.
//
//   Features             what it changes
//   model                unlit, flat, gouraud, phong or normal_mapped (scene.hpp's ShadingModel)
//   textured             the base-colour texture: uv varyings, one texture_grad per fragment
//   specular             the specular lobe (a material with specular 0 or Specular::none has none)
//   normal_map           pbr only: tangents interpolated, the normal read from the normal map
//   vertex_color         unlit, phong and pbr: the mesh's colours (MeshVertex::color, glTF's COLOR_0)
//                        interpolated and multiplied into the base colour (rgb; pbr's alpha too)
//   point_lights,        what the scene has, reported in the variant's name; not compile-time
//   directional_lights   (the light loops run over the scene's vectors)
//
// The pbr model's variants are PbrSceneShader<F> (scene/pbr_scene_shader.hpp); the others are
// SceneShader<F> below, whose varyings and fragment() are written once over the lane type
// (pipeline/shader.hpp), so the scalar and the wide path are one source.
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

#include "../mesh.hpp"
#include "../geometry/tangents.hpp"
#include "../pipeline/shader.hpp"
#include "../pipeline/trace.hpp"
#include "../pipeline/wide_fragment.hpp"
#include "../shading/lights.hpp"
#include "../shading/normal_map.hpp"
#include "../shading/reflectance.hpp"
#include "../shading/shaders/normal_mapped.hpp"
#include "../texture/sampler.hpp"
#include "scene.hpp"

namespace glass {

struct Features {
  ShadingModel model = ShadingModel::phong;
  bool textured = false;
  bool specular = false;
  bool point_lights = false;        // run time: the name only
  bool directional_lights = false;  // run time: the name only
  bool normal_map = false;  // pbr only (scene/pbr_scene_shader.hpp): the tangent frame and the normal map
  bool vertex_color = false;  // unlit, phong, pbr: MeshVertex::color multiplies the base colour
  friend constexpr bool operator==(const Features&, const Features&) = default;
};

// The compile-time part of a material's features: the variant that draws it.
constexpr Features variant_of(Features f) {
  f.point_lights = f.directional_lights = false;
  return f;
}

// "phong+texture+specular+point+directional": the variant's name and the scene's lights, as
// render() reports them.
std::string variant_name(const Features& f);

// The varyings of each variant: only what its features need, over the lane type F.
namespace scene_varyings {
template <class F>
struct None {};
template <class F>
struct Uv {
  Vec2<F> uv;
  static constexpr const char* names[] = {"uv"};
};
template <class F>
struct Color {
  Vec3<F> color;
  static constexpr const char* names[] = {"color"};
};
template <class F>
struct Light {  // Gouraud with a texture: the light's two parts, the texture applied per fragment
  Vec3<F> diffuse_light;
  Vec3<F> specular_light;
  Vec2<F> uv;
  static constexpr const char* names[] = {"diffuse_light", "specular_light", "uv"};
};
template <class F>
struct DiffuseLight {
  Vec3<F> diffuse_light;
  Vec2<F> uv;
  static constexpr const char* names[] = {"diffuse_light", "uv"};
};
template <class F>
struct Surface {
  Vec3<F> world_position;
  Vec3<F> normal;
  static constexpr const char* names[] = {"world_position", "normal"};
};
template <class F>
struct TexturedSurface {
  Vec3<F> world_position;
  Vec3<F> normal;
  Vec2<F> uv;
  static constexpr const char* names[] = {"world_position", "normal", "uv"};
};
template <class F>
struct MappedSurface {  // as WorldSpaceNormalMapShader's
  Vec2<F> uv;
  Vec3<F> world_position;
  Vec3<F> normal;
  Vec4<F> tangent;
  static constexpr const char* names[] = {"uv", "world_position", "normal", "tangent"};
};

// With vertex colours (Features::vertex_color): the same members and the colour last. Unlit and
// Phong use its rgb (they have no alpha); pbr's own, in pbr_scene_shader.hpp, take rgba.
template <class F>
struct VertexColor {
  Vec3<F> vertex_color;
  static constexpr const char* names[] = {"vertex_color"};
};
template <class F>
struct UvVertexColor {
  Vec2<F> uv;
  Vec3<F> vertex_color;
  static constexpr const char* names[] = {"uv", "vertex_color"};
};
template <class F>
struct SurfaceVertexColor {
  Vec3<F> world_position;
  Vec3<F> normal;
  Vec3<F> vertex_color;
  static constexpr const char* names[] = {"world_position", "normal", "vertex_color"};
};
template <class F>
struct TexturedSurfaceVertexColor {
  Vec3<F> world_position;
  Vec3<F> normal;
  Vec2<F> uv;
  Vec3<F> vertex_color;
  static constexpr const char* names[] = {"world_position", "normal", "uv", "vertex_color"};
};

template <Features Has, class F>
constexpr auto pick() {
  if constexpr (Has.model == ShadingModel::unlit && Has.vertex_color) {
    if constexpr (Has.textured) return UvVertexColor<F>{};
    else return VertexColor<F>{};
  } else if constexpr (Has.model == ShadingModel::unlit) {
    if constexpr (Has.textured) return Uv<F>{};
    else return None<F>{};
  } else if constexpr (Has.model == ShadingModel::gouraud || Has.model == ShadingModel::flat) {
    if constexpr (!Has.textured) return Color<F>{};
    else if constexpr (Has.specular) return Light<F>{};
    else return DiffuseLight<F>{};
  } else if constexpr (Has.model == ShadingModel::normal_mapped) {
    return MappedSurface<F>{};
  } else if constexpr (Has.vertex_color) {
    if constexpr (Has.textured) return TexturedSurfaceVertexColor<F>{};
    else return SurfaceVertexColor<F>{};
  } else {
    if constexpr (Has.textured) return TexturedSurface<F>{};
    else return Surface<F>{};
  }
}
}  // namespace scene_varyings

template <Features Has>
struct SceneShader {
  static_assert(Has == variant_of(Has), "a variant has no light-kind flags: the light loops run at run time");
  template <class F>
  using VaryingsOf = decltype(scene_varyings::pick<Has, F>());
  using Varyings = VaryingsOf<float>;
  static constexpr bool lit = Has.model != ShadingModel::unlit;
  static constexpr bool flat = Has.model == ShadingModel::flat;

  mat4 model{1}, view_projection{1};
  mat3 normals{1};  // normal_matrix(model)
  float mirror = 1;  // sign(det mat3(model)): B keeps pointing along +v under a mirroring model matrix
  const Lights* lights = nullptr;
  Material material;
  vec3 eye{0, 0, 3};
  Sampler2D base_color;  // used when Has.textured
  Sampler2D normal_map;  // used when Has.model is normal_mapped
  NormalMapConvention convention = NormalMapConvention::opengl;

  // shade() (reflectance.hpp) with only this variant's terms: the same sum in the same order
  // (for_each_light, which shade() lights through too). `diffuse` is m.diffuse, or a textured
  // material's diffuse × texel. `tbn`, for a traced fragment: the frame, to trace in tangent space too.
  template <class V>
  V light(V diffuse, V p, V n, mask_t<V> active, const mat3* tbn = nullptr) const {
    constexpr bool one_fragment = !is_wide<lane_t<V>>;  // (a traced draw is never wide)
    const V v = safe_normalize(eye - p, n, active);
    V c = lights->ambient * diffuse;
    if (one_fragment && tracing()) [[unlikely]]
      trace_vector("v (to the eye)", v, tbn);
    for_each_light(*lights, p, active, [&](V l, V radiance, mask_t<V> reached) {
      if (one_fragment && tracing()) [[unlikely]]
        trace_light(n, l, v, radiance, tbn);
      c = select(reached, c + radiance * term(diffuse, n, l, v, reached), c);
    });
    trace("lit colour", c);
    return c;
  }
  // reflected() (reflectance.hpp), with the specular lobe only in variants that have one.
  template <class V>
  V term(V diffuse, V n, V l, V v, mask_t<V> lanes) const {
    if constexpr (Has.specular) {
      return reflected(material, diffuse, n, l, v, lanes, lanes);
    } else {
      counters().lighting_evaluations += std::uint64_t(count_lanes(lanes));
      return diffuse * lambert(n, l);
    }
  }

  // For a traced fragment only: a vector in world space, and in tangent space when there is a frame.
  template <class V>
  static void trace_vector(const char* name, V w, const mat3* tbn) {
    trace(name, w);
    if (tbn) trace((std::string(name) + " in tangent space").c_str(), glm::transpose(*tbn) * w);
  }
  // One light's inputs and terms, recomputed for the trace (the lit colour is computed as untraced).
  template <class V>
  void trace_light(V n, V l, V v, V radiance, const mat3* tbn) const {
    trace_vector("l (to the light)", l, tbn);
    trace("radiance", radiance);
    trace("diffuse term n.l", lambert(n, l));
    if constexpr (Has.specular)
      trace("specular term", material.specular_model == Specular::phong
                                 ? phong_specular(n, l, v, material.shininess)
                                 : blinn_phong_specular(n, l, v, material.shininess));
  }

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    const vec4 clip = view_projection * world;
    if constexpr (Has.model == ShadingModel::unlit && Has.vertex_color) {
      if constexpr (Has.textured) return {clip, {in.uv, vec3(in.color)}};
      else return {clip, {vec3(in.color)}};
    } else if constexpr (Has.model == ShadingModel::unlit) {
      if constexpr (Has.textured) return {clip, {in.uv}};
      else return {clip, {}};
    } else if constexpr (Has.model == ShadingModel::gouraud || flat) {
      // Flat is lit here too, once per vertex; its fragments take the provoking vertex's light.
      const vec3 n = safe_normalize(normals * in.normal);
      if constexpr (!Has.textured) {
        return {clip, {light(material.diffuse, vec3(world), n, true)}};
      } else {
        const SplitLight split = split_light(vec3(world), n);
        if constexpr (Has.specular) return {clip, {split.diffuse, split.specular, in.uv}};
        else return {clip, {split.diffuse, in.uv}};
      }
    } else if constexpr (Has.model == ShadingModel::normal_mapped) {
      const vec3 t = safe_normalize(mat3(model) * vec3(in.tangent), vec3(0));
      return {clip, {in.uv, vec3(world), normals * in.normal, vec4(t, in.tangent.w * mirror)}};
    } else if constexpr (Has.vertex_color) {
      if constexpr (Has.textured) return {clip, {vec3(world), normals * in.normal, in.uv, vec3(in.color)}};
      else return {clip, {vec3(world), normals * in.normal, vec3(in.color)}};
    } else {
      if constexpr (Has.textured) return {clip, {vec3(world), normals * in.normal, in.uv}};
      else return {clip, {vec3(world), normals * in.normal}};
    }
  }

  // The base colour times the interpolated vertex colour, in variants that have one (glTF:
  // base colour = factor × texture × COLOR_0).
  template <class V, class In>
  static V with_vertex_color(V base, const In& in) {
    if constexpr (Has.vertex_color) {
      trace("vertex_color", in.vertex_color);
      return base * in.vertex_color;
    } else {
      return base;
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
    for_each_light(*lights, p, true, [&](vec3 l, vec3 radiance, bool) {
      ++counters().lighting_evaluations;
      s.diffuse += radiance * lambert(n, l);
      if constexpr (Has.specular) {
        const float lobe = material.specular_model == Specular::phong ? phong_specular(n, l, v, material.shininess)
                                                                      : blinn_phong_specular(n, l, v, material.shininess);
        s.specular += radiance * material.specular * lobe;
      }
    });
    return s;
  }

  // One body for one fragment (F = float, the code to step through) and for 8 (F = WFloat).
  template <class Frag>
  FragmentColor<Frag> fragment(const Frag& f) const {
    using F = typename Frag::Lane;
    using V = Vec3<F>;
    const auto& in = f.varyings;
    const auto& active = f.active;
    (void)in, (void)active;  // (the untextured unlit variant reads neither)
    if constexpr (Has.model == ShadingModel::unlit) {
      if constexpr (Has.textured) {
        const Vec4<F> texel = texture_grad(base_color, in.uv, f.dFdx().uv, f.dFdy().uv, active);
        trace("base_color", texel);
        return {Vec4<F>(with_vertex_color(material.diffuse * xyz(texel), in), F(1.0f))};
      } else {
        return {Vec4<F>(with_vertex_color(V(material.diffuse), in), F(1.0f))};
      }
    } else if constexpr (Has.model == ShadingModel::gouraud || flat) {
      // Flat: the light of the provoking vertex (GLSL `flat`), lit once in the vertex stage; the
      // uv interpolated. Gouraud: the light interpolated.
      if constexpr (!Has.textured) {
        if constexpr (flat) {
          const vec3 lit_colour = f.flat().color;
          trace("lit colour (the provoking vertex's)", lit_colour);
          return {Vec4<F>(V(lit_colour), F(1.0f))};
        } else {
          return {Vec4<F>(in.color, F(1.0f))};
        }
      } else {
        const Vec4<F> texel = texture_grad(base_color, in.uv, f.dFdx().uv, f.dFdy().uv, active);
        trace("base_color", texel);
        const auto lit_varyings = [&] {  // the provoking vertex's light (flat), or the interpolated one
          if constexpr (flat) {
            const Varyings p = f.flat();
            if constexpr (Has.specular) return scene_varyings::Light<F>{V(p.diffuse_light), V(p.specular_light), {}};
            else return scene_varyings::DiffuseLight<F>{V(p.diffuse_light), {}};
          } else {
            return in;
          }
        }();
        V c = material.diffuse * xyz(texel) * lit_varyings.diffuse_light;
        if constexpr (Has.specular) c += lit_varyings.specular_light;
        return {Vec4<F>(c, F(1.0f))};
      }
    } else if constexpr (Has.model == ShadingModel::normal_mapped) {
      const Vec2<F> duv_dx = f.dFdx().uv, duv_dy = f.dFdy().uv;
      const V mapped =
          decode_normal(texture_grad(normal_map, in.uv, duv_dx, duv_dy, active), convention, V(vec3(0, 0, 1)));
      const V n = detail::tangent_to_world(in.normal, in.tangent, mapped, active);
      mat3 tbn(1);
      if (!is_wide<F> && tracing()) [[unlikely]] {  // the frame, for a traced fragment's record
        const vec4 t = lane(in.tangent, 0);
        tbn = tangent_frame(lane(in.normal, 0), vec3(t), t.w);
        trace("T", tbn[0]), trace("B", tbn[1]), trace("N", tbn[2]);
      }
      trace("normal_map.normal", mapped);
      trace("n", n);
      V diffuse(material.diffuse);
      if constexpr (Has.textured) {
        const Vec4<F> texel = texture_grad(base_color, in.uv, duv_dx, duv_dy, active);
        trace("base_color", texel);
        diffuse = material.diffuse * xyz(texel);
      }
      return {Vec4<F>(light(diffuse, in.world_position, n, active, &tbn), F(1.0f))};
    } else {
      const V n = safe_normalize(in.normal, V(vec3(0, 0, 1)), active);
      trace("n", n);
      V diffuse(material.diffuse);
      if constexpr (Has.textured) {
        const Vec4<F> texel = texture_grad(base_color, in.uv, f.dFdx().uv, f.dFdy().uv, active);
        trace("base_color", texel);
        diffuse = material.diffuse * xyz(texel);
      }
      diffuse = with_vertex_color(diffuse, in);
      return {Vec4<F>(light(diffuse, in.world_position, n, active), F(1.0f))};
    }
  }
};

}  // namespace glass
