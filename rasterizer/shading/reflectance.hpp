// Reflectance: the formulas every shader shares, one function each, with its source.
// All take unit vectors pointing away from the surface (n normal, l to the light, v to the
// eye) and are defined everywhere: no NaN for zero vectors, exponent 0, or a light at the
// surface point.
#pragma once

#include <algorithm>
#include <cmath>

#include "../glass_math.hpp"
#include "../math.hpp"
#include "../normalize.hpp"
#include "../wide.hpp"
#include "../pipeline/counters.hpp"
#include "lights.hpp"

namespace glass {

// Every function below is written once over the lane type (wide.hpp, "One body, two lane
// types"): V is glm::vec3 (one fragment, the code to step through) or WVec3 (8 lanes, the
// same bits per lane; tests/reflectance_test.cpp compares them on every kind of input). A
// mask `active` names the lanes whose results are used; a float caller leaves it at true.
// safe_normalize, which every shader calls, is in normalize.hpp.

// Lambert: max(n·l, 0).
template <class V>
inline lane_t<V> lambert(V n, V l) {
  return max(dot(n, l), lane_t<V>(0.0f));
}

// Phong (1975): (r·v)^s with r = reflect(−l, n) = 2(n·l)n − l; zero on the dark side
// (n·l <= 0). pow(0, 0) is taken as 1, so s = 0 is a constant lobe on the lit side.
template <class V>
inline lane_t<V> phong_specular(V n, V l, V v, float s) {
  using F = lane_t<V>;
  const F nl = dot(n, l);
  const auto lit = !(nl <= 0.0f);
  if (none_of(lit)) return F(0.0f);
  const V r = (2.0f * nl) * n - l;
  const F rv = max(dot(r, v), F(0.0f));
  return select(lit, s == 0 ? F(1.0f) : glass::pow(rv, F(s)), F(0.0f));
}

// Blinn-Phong (Blinn 1977): (n·h)^s with h = normalize(l + v); zero on the dark side.
template <class V>
inline lane_t<V> blinn_phong_specular(V n, V l, V v, float s, mask_t<V> active = mask_t<V>(true)) {
  using F = lane_t<V>;
  const auto lit = !(dot(n, l) <= 0.0f);
  if (none_of(lit)) return F(0.0f);
  const V h = safe_normalize(l + v, n, active && lit);  // l = −v: no half vector; take the normal
  const F nh = max(dot(n, h), F(0.0f));
  return select(lit, s == 0 ? F(1.0f) : glass::pow(nh, F(s)), F(0.0f));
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
template <LaneType F>
inline F attenuation(const PointLight& light, F d) {
  const F k = light.constant + light.linear * d + light.quadratic * d * d;
  return select(k > 0.0f, min(1.0f / k, F(kMaxAttenuation)), F(1.0f));
}
inline float attenuation(const PointLight& light, float d) { return attenuation<float>(light, d); }

// One light's term, before its radiance: diffuse·lambert + specular·lobe, for unit n, l, v
// in any one space (world space in shade(), tangent space in the normal-mapping shader).
// `diffuse` is m.diffuse, or a textured material's diffuse × texel. Counted as one lighting
// evaluation per lane in `counted` (counters.hpp).
template <class V>
inline V reflected(const Material& m, V diffuse, V n, V l, V v, mask_t<V> active = mask_t<V>(true),
                   mask_t<V> counted = mask_t<V>(true)) {
  using F = lane_t<V>;
  counters().lighting_evaluations += std::uint64_t(count_lanes(counted));
  F spec(0.0f);
  if (m.specular_model == Specular::phong) spec = phong_specular(n, l, v, m.shininess);
  if (m.specular_model == Specular::blinn_phong) spec = blinn_phong_specular(n, l, v, m.shininess, active);
  return diffuse * lambert(n, l) + m.specular * spec;
}
inline vec3 reflected(const Material& m, vec3 n, vec3 l, vec3 v) { return reflected(m, m.diffuse, n, l, v); }

// fn(l, radiance, lit) for each light as it reaches surface point p: every point light (l the
// unit direction towards it, radiance its colour times its attenuation), then every directional
// one (l towards where it comes from). `lit` is the lanes of `active` the light reaches: a point
// light at p itself has no direction and reaches none (one fragment: fn is not called). shade(),
// pbr_shade() and the scene shaders all light through it, so they sum the same terms in the same
// order; a scene without lights of a kind runs an empty loop (what it does not use costs nothing).
template <class V, class Fn>
inline void for_each_light(const Lights& lights, V p, mask_t<V> active, Fn&& fn) {
  for (const PointLight& light : lights.points) {
    const V to_light = light.position - p;
    const auto d = length(to_light);
    const auto lit = active && d > 0.0f;
    if (none_of(lit)) continue;
    fn(safe_normalize(to_light, V(vec3(0, 0, 1)), lit), light.color * attenuation(light, d), lit);  // to_light / d, also when d under- or overflows
  }
  for (const DirectionalLight& light : lights.directionals)
    fn(V(safe_normalize(-light.direction)), V(light.color), active);
}

// The colour reflected at a surface point p with normal n seen from `eye`:
// ambient·diffuse + Σ lights reflected(m, n, l, v)·colour·attenuation.
template <class V>
inline V shade(const Lights& lights, const Material& m, V diffuse, V p, V n, vec3 eye, mask_t<V> active = mask_t<V>(true)) {
  const V v = safe_normalize(eye - p, n, active);
  V c = lights.ambient * diffuse;
  for_each_light(lights, p, active, [&](V l, V radiance, mask_t<V> lit) {
    c = select(lit, c + radiance * reflected(m, diffuse, n, l, v, lit, lit), c);
  });
  return c;
}
template <class V>
inline V shade(const Lights& lights, const Material& m, V p, V n, vec3 eye, mask_t<V> active = mask_t<V>(true)) {
  return shade(lights, m, V(m.diffuse), p, n, eye, active);
}

}  // namespace glass
