// glTF 2.0's metallic-roughness material: the BRDF of the specification's Appendix B, one
// function a term, lit by Glass's point and directional lights. No image-based lighting: the
// ambient light (Lights::ambient) times the base colour and the occlusion stands in for it.
//
//   α = roughness²                                               (B.2.2)
//   D = α² χ⁺(N·H) / (π ((N·H)² (α² − 1) + 1)²)                  Trowbridge-Reitz / GGX (B.3.2)
//   V = G / (4 |N·L| |N·V|)                                      Smith joint masking-shadowing,
//     = 1 / ((|N·L| + √(α² + (1 − α²)(N·L)²)) (|N·V| + √(α² + (1 − α²)(N·V)²)))   separable form (B.3.3)
//   F = F0 + (1 − F0)(1 − |V·H|)⁵                                Schlick (B.3.4)
//   c_diff = mix(base, black, metallic),  F0 = mix(0.04, base, metallic)
//   f = (1 − F) c_diff / π + F D V                               the metal/dielectric mix (B.3.5)
//
// and a light of colour E (its irradiance on a surface facing it; attenuated as Glass's point
// lights are) adds E · f · max(N·L, 0). Glass's Blinn-Phong reads the same light as
// diffuse · E · N·L, without the 1/π: a white Lambertian pbr surface is π times darker than a
// Blinn-Phong one of diffuse 1 under the same light, as in every glTF viewer.
//
// Appendix B's fresnel_mix weights the diffuse lobe by 1 − F(v·h), each v with its own half vector,
// not by what the highlight took from the light: under grazing light a white dielectric reflects
// more than it receives (1.026 at 60° from the normal, 1.85 at 89°; tests/pbr_test.cpp measures it
// and holds each lobe, and every metal, to the bound). Glass implements the model as written.
//
// At roughness 0 the distribution is a delta: a point light is mirrored in one direction only,
// which no pixel centre sees, so D is 0 (never NaN) and only the diffuse part remains.
#pragma once

#include <algorithm>
#include <cmath>

#include "../math.hpp"
#include "../pipeline/counters.hpp"
#include "lights.hpp"
#include "reflectance.hpp"

namespace glass {

inline constexpr float kPbrPi = 3.14159265358979323846f;
inline constexpr float kDielectricF0 = 0.04f;  // glTF's dielectric reflectance at normal incidence (4 %)

// A glTF metallic-roughness material, its factors already multiplied by its textures' texels.
struct PbrMaterial {
  vec3 base_color{1, 1, 1};  // linear
  float metallic = 1.0f;     // glTF's defaults: a rough metal
  float roughness = 1.0f;
  float occlusion = 1.0f;  // scales the ambient term only (glTF's occlusion texture, R)
  vec3 emissive{0, 0, 0};  // added as it is
};

// D, for n·h the cosine between the normal and the half vector, α the squared roughness.
inline float ggx_distribution(float n_dot_h, float alpha) {
  const float a2 = alpha * alpha;
  if (!(n_dot_h > 0) || !(a2 > 0)) return 0.0f;  // χ⁺, and the delta of a perfect mirror
  const float d = n_dot_h * n_dot_h * (a2 - 1.0f) + 1.0f;
  return a2 / (kPbrPi * d * d);
}

// V = G / (4 |n·l| |n·v|), the separable Smith form. Finite wherever α > 0 or the cosines are.
inline float smith_visibility(float n_dot_l, float n_dot_v, float alpha) {
  const float a2 = alpha * alpha, nl = std::abs(n_dot_l), nv = std::abs(n_dot_v);
  const float masking = nl + std::sqrt(a2 + (1.0f - a2) * nl * nl);
  const float shadowing = nv + std::sqrt(a2 + (1.0f - a2) * nv * nv);
  return 1.0f / (masking * shadowing);
}

// F, for v·h the cosine between the view and the half vector: (1 − |v·h|)⁵ by multiplication.
inline vec3 schlick_fresnel(vec3 f0, float v_dot_h) {
  const float g = 1.0f - std::min(std::abs(v_dot_h), 1.0f);
  const float w = g * g * g * g * g;
  return f0 + (vec3(1.0f) - f0) * w;
}

// The material with its factors brought into glTF's ranges: metallic and roughness in [0, 1]
// (NaN as the default, 1), base colour at least 0.
inline PbrMaterial clamped(PbrMaterial m) {
  const auto unit = [](float x) { return std::isnan(x) ? 1.0f : std::clamp(x, 0.0f, 1.0f); };
  m.metallic = unit(m.metallic), m.roughness = unit(m.roughness), m.occlusion = unit(m.occlusion);
  m.base_color = glm::max(m.base_color, vec3(0.0f));
  return m;
}

namespace detail {
// pbr_brdf for a material already clamped (clamped() is idempotent: the same bits either way).
inline vec3 pbr_brdf_of_clamped(const PbrMaterial& m, vec3 n, vec3 l, vec3 v) {
  ++counters().lighting_evaluations;
  const float n_dot_l = glm::dot(n, l);
  if (!(n_dot_l > 0)) return vec3(0.0f);
  const float n_dot_v = glm::dot(n, v);
  const vec3 h = safe_normalize(l + v, n);  // l = −v: no half vector; take the normal
  const float alpha = m.roughness * m.roughness;
  const vec3 c_diff = m.base_color * (1.0f - m.metallic);
  const vec3 f0 = vec3(kDielectricF0) * (1.0f - m.metallic) + m.base_color * m.metallic;
  const vec3 fresnel = schlick_fresnel(f0, glm::dot(v, h));
  const vec3 diffuse = (vec3(1.0f) - fresnel) * c_diff * (1.0f / kPbrPi);
  const float d = ggx_distribution(glm::dot(n, h), alpha);
  if (d == 0) return diffuse;
  return diffuse + fresnel * (d * smith_visibility(n_dot_l, n_dot_v, alpha));
}
}  // namespace detail

// f(l, v) for unit n, l, v pointing away from the surface: zero where the light is behind it
// (n·l <= 0). Counted as one lighting evaluation (counters.hpp).
inline vec3 pbr_brdf(const PbrMaterial& material, vec3 n, vec3 l, vec3 v) {
  return detail::pbr_brdf_of_clamped(clamped(material), n, l, v);
}

// The colour leaving surface point p with unit normal n towards `eye`:
// emissive + ambient · base · occlusion + Σ lights E · f(l, v) · (n·l), the lights as shade()'s
// (for_each_light, reflectance.hpp).
inline vec3 pbr_shade(const Lights& lights, const PbrMaterial& material, vec3 p, vec3 n, vec3 eye) {
  const vec3 v = safe_normalize(eye - p, n);
  const PbrMaterial m = clamped(material);
  vec3 c = m.emissive + lights.ambient * m.base_color * m.occlusion;
  for_each_light(lights, p, true, [&](vec3 l, vec3 irradiance, bool) {
    c += irradiance * detail::pbr_brdf_of_clamped(m, n, l, v) * std::max(glm::dot(n, l), 0.0f);
  });
  return c;
}

}  // namespace glass
