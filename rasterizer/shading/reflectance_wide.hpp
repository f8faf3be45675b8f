// reflectance.hpp over 8 lanes (wide.hpp), for the shaders' wide fragment(): each function
// mirrors its scalar namesake operation for operation, so a lane computes the scalar bits
// (tests/reflectance_wide_test.cpp compares them on every kind of input). A branch of the
// scalar code becomes a select; a rare case the common formula does not cover (safe_normalize
// of a zero, denormal, huge or non-finite vector) is handed to the scalar function, lane by
// lane, for the lanes that are `active` (the others are never written).
#pragma once

#include <bit>

#include "../glass_math.hpp"
#include "../wide.hpp"
#include "reflectance.hpp"

namespace glass {

inline int active_lanes(const WMask& active) { return stdx::popcount(active); }

inline WVec3 safe_normalize(const WVec3& v, const WVec3& fallback, const WMask& active) {
  const WFloat len = length(v);
  const WMask ok = len >= 1e-18f && len <= 1e18f;
  WVec3 r = v / len;
  const WMask odd = active && !ok;
  if (any_of(odd)) [[unlikely]] {
    for (int i = 0; i < kWideLanes; ++i)
      if (odd[std::size_t(i)]) r.set_lane(i, safe_normalize(v.lane(i), fallback.lane(i)));
  }
  return r;
}
inline WVec3 safe_normalize(const WVec3& v, const WMask& active) {
  return safe_normalize(v, WVec3(vec3(0, 0, 1)), active);
}

inline WFloat lambert(const WVec3& n, const WVec3& l) { return max(dot(n, l), WFloat(0.0f)); }

inline WFloat phong_specular(const WVec3& n, const WVec3& l, const WVec3& v, float s) {
  const WFloat nl = dot(n, l);
  const WVec3 r = (2.0f * nl) * n - l;
  const WFloat rv = max(dot(r, v), WFloat(0.0f));
  return select(nl <= 0.0f, WFloat(0.0f), s == 0 ? WFloat(1.0f) : glass::pow(rv, WFloat(s)));
}

inline WFloat blinn_phong_specular(const WVec3& n, const WVec3& l, const WVec3& v, float s, const WMask& active) {
  const WMask lit = dot(n, l) > 0.0f;  // the scalar returns 0 before normalising on the dark side
  const WVec3 h = safe_normalize(l + v, n, active && lit);
  const WFloat nh = max(dot(n, h), WFloat(0.0f));
  return select(lit, s == 0 ? WFloat(1.0f) : glass::pow(nh, WFloat(s)), WFloat(0.0f));
}

inline WFloat attenuation(const PointLight& light, const WFloat& d) {
  const WFloat k = light.constant + light.linear * d + light.quadratic * d * d;
  return select(k > 0.0f, min(1.0f / k, WFloat(kMaxAttenuation)), WFloat(1.0f));
}

// reflected(): one lighting evaluation per lane in `counted`. `diffuse` is m.diffuse per lane
// (a textured material's diffuse × texel).
inline WVec3 reflected(const Material& m, const WVec3& diffuse, const WVec3& n, const WVec3& l, const WVec3& v,
                       const WMask& active, const WMask& counted) {
  counters().lighting_evaluations += std::uint64_t(active_lanes(counted));
  WFloat spec(0.0f);
  if (m.specular_model == Specular::phong) spec = phong_specular(n, l, v, m.shininess);
  if (m.specular_model == Specular::blinn_phong) spec = blinn_phong_specular(n, l, v, m.shininess, active);
  return diffuse * lambert(n, l) + m.specular * spec;
}

// shade(): the same sum in the same order; a lane whose point light sits at its surface
// point (d = 0) skips that light, as the scalar `continue` does.
inline WVec3 shade(const Lights& lights, const Material& m, const WVec3& diffuse, const WVec3& p, const WVec3& n,
                   const vec3& eye, const WMask& active);
inline WVec3 shade(const Lights& lights, const Material& m, const WVec3& p, const WVec3& n, const vec3& eye,
                   const WMask& active) {
  return shade(lights, m, WVec3(m.diffuse), p, n, eye, active);
}
// The same with m.diffuse per lane (a textured material's diffuse × texel).
inline WVec3 shade(const Lights& lights, const Material& m, const WVec3& diffuse, const WVec3& p, const WVec3& n,
                   const vec3& eye, const WMask& active) {
  const WVec3 v = safe_normalize(eye - p, n, active);
  WVec3 c = lights.ambient * diffuse;
  for (const PointLight& light : lights.points) {
    const WVec3 to_light = light.position - p;
    const WFloat d = length(to_light);
    const WMask lit = d > 0.0f;
    const WVec3 l = safe_normalize(to_light, active && lit);
    const WVec3 radiance = light.color * attenuation(light, d);
    c = select(lit, c + radiance * reflected(m, diffuse, n, l, v, active, active && lit), c);
  }
  for (const DirectionalLight& light : lights.directionals) {
    const WVec3 l(safe_normalize(-light.direction));
    c += WVec3(light.color) * reflected(m, diffuse, n, l, v, active, active);
  }
  return c;
}

}  // namespace glass
