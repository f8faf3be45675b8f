// Reflectance: the formulas every shader shares, one function each, with its source.
// All take unit vectors pointing away from the surface (n normal, l to the light, v to the
// eye) and are defined everywhere: no NaN for zero vectors, exponent 0, or a light at the
// surface point.
#pragma once

#include <algorithm>
#include <cmath>

#include "../glass_math.hpp"
#include "../math.hpp"
#include "../pipeline/counters.hpp"
#include "lights.hpp"

namespace glass {

// normalize(v), or `fallback` when v has no direction: zero, denormal (every component under
// 1e-30), or not finite. |v|² under- or overflows float when |v| is outside about [1e-19, 1e19];
// there v is first scaled by its largest component (as normal_map.hpp's normalize_or does), so
// a tiny or huge finite vector still gives its direction at unit length. In between it is
// v / |v|, the plain formula.
inline vec3 safe_normalize(vec3 v, vec3 fallback = vec3(0, 0, 1)) {
  const float len = glm::length(v);
  if (len >= 1e-18f && len <= 1e18f) return v / len;  // |v|² a normal float (false for NaN)
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return fallback;
  const float m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(m >= 1e-30f)) return fallback;
  const vec3 s = v / m;  // largest component ±1: |s| in [1, √3]
  return s / glm::length(s);
}

// Lambert: max(n·l, 0).
inline float lambert(vec3 n, vec3 l) { return std::max(glm::dot(n, l), 0.0f); }

// Phong (1975): (r·v)^s with r = reflect(−l, n) = 2(n·l)n − l; zero on the dark side
// (n·l <= 0). pow(0, 0) is taken as 1, so s = 0 is a constant lobe on the lit side.
inline float phong_specular(vec3 n, vec3 l, vec3 v, float s) {
  if (glm::dot(n, l) <= 0) return 0;
  const vec3 r = 2.0f * glm::dot(n, l) * n - l;
  const float rv = std::max(glm::dot(r, v), 0.0f);
  return s == 0 ? 1.0f : glass::pow(rv, s);
}

// Blinn-Phong (Blinn 1977): (n·h)^s with h = normalize(l + v); zero on the dark side.
inline float blinn_phong_specular(vec3 n, vec3 l, vec3 v, float s) {
  if (glm::dot(n, l) <= 0) return 0;
  const vec3 h = safe_normalize(l + v, n);  // l = −v: no half vector; take the normal
  const float nh = std::max(glm::dot(n, h), 0.0f);
  return s == 0 ? 1.0f : glass::pow(nh, s);
}

enum class Specular { none, phong, blinn_phong };

struct Material {
  vec3 diffuse{0.8f, 0.8f, 0.8f};
  vec3 specular{0, 0, 0};
  float shininess = 32.0f;
  Specular specular_model = Specular::blinn_phong;
};

// 1 / (c + l·d + q·d²) for a point light at distance d, at most kMaxAttenuation (a surface at
// the light, d → 0 with c = 0, would otherwise be lit infinitely: settings.hpp); 1 without attenuation.
inline constexpr float kMaxAttenuation = 1e12f;
inline float attenuation(const PointLight& light, float d) {
  const float k = light.constant + light.linear * d + light.quadratic * d * d;
  return k > 0 ? std::min(1.0f / k, kMaxAttenuation) : 1.0f;
}

// One light's term, before its radiance: diffuse·lambert + specular·lobe, for unit n, l, v
// in any one space (world space in shade(), tangent space in the normal-mapping shader).
// Counted as one lighting evaluation (counters.hpp).
inline vec3 reflected(const Material& m, vec3 n, vec3 l, vec3 v) {
  ++counters().lighting_evaluations;
  float spec = 0;
  if (m.specular_model == Specular::phong) spec = phong_specular(n, l, v, m.shininess);
  if (m.specular_model == Specular::blinn_phong) spec = blinn_phong_specular(n, l, v, m.shininess);
  return m.diffuse * lambert(n, l) + m.specular * spec;
}

// fn(l, radiance) for each light as it reaches surface point p: every point light (l the unit
// direction towards it, radiance its colour times its attenuation; a point light at p itself has no
// direction and contributes nothing), then every directional one (l towards where it comes from).
// Points / Directionals false leave that loop out (the scene layer's variants). shade(), pbr_shade()
// and the scene shaders all light through it, so they sum the same terms in the same order.
template <bool Points = true, bool Directionals = true, class Fn>
inline void for_each_light(const Lights& lights, vec3 p, Fn&& fn) {
  if constexpr (Points) {
    for (const PointLight& light : lights.points) {
      const vec3 to_light = light.position - p;
      const float d = glm::length(to_light);
      if (!(d > 0)) continue;
      fn(safe_normalize(to_light), light.color * attenuation(light, d));  // to_light / d, also when d under- or overflows
    }
  }
  if constexpr (Directionals) {
    for (const DirectionalLight& light : lights.directionals) fn(safe_normalize(-light.direction), light.color);
  }
}

// The colour reflected at a surface point p with normal n seen from `eye`:
// ambient·diffuse + Σ lights reflected(m, n, l, v)·colour·attenuation.
inline vec3 shade(const Lights& lights, const Material& m, vec3 p, vec3 n, vec3 eye) {
  const vec3 v = safe_normalize(eye - p, n);
  vec3 c = lights.ambient * m.diffuse;
  for_each_light(lights, p, [&](vec3 l, vec3 radiance) { c += radiance * reflected(m, n, l, v); });
  return c;
}

}  // namespace glass
