// glTF's metallic-roughness BRDF (rasterizer/shading/pbr.hpp) checked analytically:
//   - the GGX distribution integrates to 1 over the hemisphere (∫ D (n·h) dω_h = 1, the
//     normalisation of a microfacet distribution), for roughness from 0.15 to 1;
//   - white furnace, ∫ f(l, v) (n·v) dω_v <= 1, white base colour, roughness in [0, 1]: for each
//     lobe alone and for a metal at every light direction, and for any metallic with the light
//     within 45° of the normal (beyond, Appendix B's fresnel_mix itself exceeds 1 for a dielectric:
//     measured and printed);
//   - the limits the formulas are built for: F = F0 at normal incidence and 1 at grazing, a metal
//     has no diffuse part, a dielectric reflects 4 % at normal incidence, roughness 0 has no
//     highlight and no NaN;
// and the PbrShader drawn through glass::draw (rasterizer/shading/shaders/pbr.hpp), and lesson 9's
// picture (examples/09_pbr) against its golden image.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <glass.hpp>
#include <shading/pbr.hpp>
#include <shading/shaders/pbr.hpp>

#include "09_pbr/pbr_spheres.hpp"
#include "test_util.hpp"

namespace {

using glass::PbrMaterial;
using glm::vec3;

constexpr double kPi = 3.14159265358979323846;

// ∫_H² D(h) (n·h) dω_h. With u = cos²θ_h, dω = 2π sinθ dθ and d(cos²θ) = −2 cosθ sinθ dθ, it is
// ∫_0^1 π D(√u) du: a one-dimensional integral, here by the midpoint rule in double.
double distribution_integral(float alpha, int steps) {
  double sum = 0;
  for (int i = 0; i < steps; ++i) {
    const double u = (i + 0.5) / steps;
    sum += kPi * double(glass::ggx_distribution(float(std::sqrt(u)), alpha));
  }
  return sum / steps;
}

TEST(Pbr, TheGgxDistributionIntegratesToOneOverTheHemisphere) {
  for (const float roughness : {0.15f, 0.2f, 0.3f, 0.5f, 0.7f, 0.9f, 1.0f}) {
    const float alpha = roughness * roughness;
    const double integral = distribution_integral(alpha, 1 << 22);
    std::printf("roughness %.2f: the integral of D (n.h) over the hemisphere is %.7f\n", double(roughness), integral);
    EXPECT_NEAR(integral, 1.0, 1e-4) << "roughness " << roughness;
  }
}

// The directional albedo ρ(l) = ∫ f(l, v) (n·v) dω_v, in two parts, each sampled where it is large
// so that a narrow highlight is not missed: the diffuse part over a cosine-distributed grid of v
// (pdf (n·v)/π), the specular part over a grid of half vectors distributed as D(h)(n·h) (GGX's
// inverse CDF, cos²θ_h = (1 − ξ) / (1 + (α² − 1) ξ)), each h giving v = reflect(−l, h) with
// pdf D(h)(n·h) / (4 |v·h|). Stratified, deterministic: an n × n grid of cell centres. 256 × 256
// here: within 7e-4 of 1024 × 1024's with the light up to 45° from the normal, 4e-3 up to 80°,
// 9e-3 at 89° (measured 2026-12-18); a smooth metal's 1.0000 at 80° is the bound met, not crossed.
struct Albedo {
  double diffuse = 0, specular = 0;
};

Albedo albedo(const PbrMaterial& m, vec3 l, int n) {
  const vec3 normal(0, 0, 1);
  const PbrMaterial c = glass::clamped(m);
  const float alpha = c.roughness * c.roughness;
  const vec3 f0 = vec3(glass::kDielectricF0) * (1.0f - c.metallic) + c.base_color * c.metallic;
  const vec3 c_diff = c.base_color * (1.0f - c.metallic);
  Albedo a;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double xi1 = (i + 0.5) / n, xi2 = (j + 0.5) / n, phi = 2 * kPi * xi2;
      {  // diffuse: v cosine-distributed, the estimator f_diffuse · π
        const double r = std::sqrt(xi1);
        const vec3 v(float(r * std::cos(phi)), float(r * std::sin(phi)), float(std::sqrt(1 - xi1)));
        const vec3 h = glass::safe_normalize(l + v, normal);
        const vec3 f = (vec3(1.0f) - glass::schlick_fresnel(f0, glm::dot(v, h))) * c_diff * float(1 / kPi);
        a.diffuse += double(f.g) * kPi;
      }
      if (alpha > 0) {  // specular: h distributed as D (n·h)
        const double cos2 = (1 - xi1) / (1 + (double(alpha) * alpha - 1) * xi1);
        const double ct = std::sqrt(cos2), st = std::sqrt(std::max(0.0, 1 - cos2));
        const vec3 h(float(st * std::cos(phi)), float(st * std::sin(phi)), float(ct));
        const vec3 v = 2.0f * glm::dot(l, h) * h - l;
        if (v.z <= 0) continue;  // below the horizon: reflects nothing
        const float d = glass::ggx_distribution(h.z, alpha);
        const vec3 f = glass::schlick_fresnel(f0, glm::dot(v, h)) * (d * glass::smith_visibility(l.z, v.z, alpha));
        const double pdf = double(d) * h.z / (4 * std::abs(double(glm::dot(v, h))));
        a.specular += double(f.g) * v.z / pdf;
      }
    }
  a.diffuse /= double(n) * n, a.specular /= double(n) * n;
  return a;
}

// White furnace, a white material under light from head on to grazing. The microfacet lobe alone
// (F = 1) and the (1 − F)-weighted diffuse lobe alone never reflect more than they receive, and
// neither does a metal (no diffuse lobe). Appendix B's fresnel_mix weights the diffuse lobe by
// 1 − F(v·h) with each v's own half vector, not by what the specular lobe took from that light,
// so a dielectric under grazing light reflects more than it receives: with the light within 45°
// of the normal the total stays within 1, beyond it the excess is the specification's (measured
// and printed here; docs/library.md quotes it), not a rounding error.
TEST(Pbr, WhiteFurnaceNoLitPointReflectsMoreThanItReceives) {
  double highest_dielectric = 0;
  for (const float metallic : {0.0f, 0.5f, 1.0f})
    for (const float roughness : {0.0f, 0.02f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f})
      for (const float degrees : {0.0f, 15.0f, 30.0f, 45.0f, 60.0f, 80.0f, 89.0f}) {
        const float t = glm::radians(degrees);
        const vec3 l(std::sin(t), 0, std::cos(t));
        const PbrMaterial m{.base_color = vec3(1), .metallic = metallic, .roughness = roughness};
        const Albedo a = albedo(m, l, 256);
        const Albedo lobe = albedo({.base_color = vec3(1), .metallic = 1, .roughness = roughness}, l, 256);  // F0 = 1: F = 1
        const std::string where = "metallic " + std::to_string(metallic) + ", roughness " + std::to_string(roughness) +
                                  ", light " + std::to_string(int(degrees)) + "° from the normal";
        EXPECT_LE(lobe.specular, 1.0 + 2e-3) << "the microfacet lobe alone, " << where;
        EXPECT_LE(a.diffuse, 1.0 + 2e-3) << "the diffuse lobe alone, " << where;
        // (A perfect mirror's BRDF is a delta, which a point light never meets: a metal at roughness 0
        // reflects nothing from it, by definition, and everything else something.)
        EXPECT_EQ(a.diffuse + a.specular > 0, metallic < 1 || roughness > 0) << where;
        if (metallic == 1 || degrees <= 45) {
          EXPECT_LE(a.diffuse + a.specular, 1.0 + 2e-3) << where << ": diffuse " << a.diffuse << " + specular " << a.specular;
        }
        if (metallic < 1) highest_dielectric = std::max(highest_dielectric, a.diffuse + a.specular);
      }
  std::printf("Appendix B's fresnel_mix under grazing light: a white dielectric reflects up to %.3f of what it receives\n",
              highest_dielectric);
  // A smooth metal loses (almost) nothing at normal incidence: the bound is close, not loose.
  const Albedo mirror = albedo({.base_color = vec3(1), .metallic = 1, .roughness = 0.1f}, vec3(0, 0, 1), 512);
  EXPECT_GT(mirror.specular, 0.97);
}

TEST(Pbr, FresnelIsF0AtNormalIncidenceAndWhiteAtGrazing) {
  const vec3 f0(0.9f, 0.6f, 0.3f);
  EXPECT_EQ(glass::schlick_fresnel(f0, 1.0f), f0);
  EXPECT_EQ(glass::schlick_fresnel(f0, 0.0f), vec3(1.0f));
  EXPECT_EQ(glass::schlick_fresnel(f0, -1.0f), f0) << "|v·h|";
}

TEST(Pbr, AMetalHasNoDiffusePartAndADielectricReflectsFourPercentHeadOn) {
  const vec3 n(0, 0, 1), l = glm::normalize(vec3(0.3f, 0, 1)), v = glm::normalize(vec3(-0.3f, 0, 1));  // h = n
  // Roughness 0: no highlight, so what is left is the diffuse part: none for a metal.
  EXPECT_EQ(glass::pbr_brdf({.base_color = vec3(1, 0.5f, 0.2f), .metallic = 1, .roughness = 0}, n, l, v), vec3(0));
  const vec3 dielectric = glass::pbr_brdf({.base_color = vec3(1), .metallic = 0, .roughness = 0}, n, l, v);
  EXPECT_NEAR(dielectric.r, (1 - 0.04) / kPi, 1e-6) << "(1 − F0) / π for white, with h = n";
  // Head on, a dielectric's specular peak has F = 0.04 exactly.
  const PbrMaterial rough{.base_color = vec3(0), .metallic = 0, .roughness = 0.5f};
  const float alpha = 0.25f;
  const vec3 peak = glass::pbr_brdf(rough, n, n, n);
  EXPECT_FLOAT_EQ(peak.g, 0.04f * glass::ggx_distribution(1, alpha) * glass::smith_visibility(1, 1, alpha));
}

TEST(Pbr, NothingIsLitFromBehindAndNoInputGivesNan) {
  const vec3 n(0, 0, 1);
  EXPECT_EQ(glass::pbr_brdf({}, n, vec3(0, 0, -1), n), vec3(0));
  for (const float roughness : {0.0f, 1e-20f, 1.0f, NAN, -1.0f, 2.0f})
    for (const vec3 v : {n, vec3(0, 0, -1), vec3(1, 0, 0), vec3(0, 0, 0)}) {
      const vec3 f = glass::pbr_brdf({.roughness = roughness}, n, n, v);
      EXPECT_TRUE(std::isfinite(f.r) && std::isfinite(f.g) && std::isfinite(f.b)) << "roughness " << roughness;
    }
}

// A sphere through glass::draw: lit where the light is, ambient where it is not, never NaN; the
// shader is the BRDF per fragment (its centre pixel equals pbr_shade there).
TEST(Pbr, TheShaderDrawsASphereLitByTheBrdf) {
  glass::RenderTarget target(64, 64);
  target.clear(glm::vec4(0, 0, 0, 1));
  const glass::Camera camera{.eye = {0, 0, 3}, .target = vec3(0), .fov_y_degrees = 45};
  glass::Lights lights;
  lights.ambient = vec3(0.05f);
  lights.points.push_back({.position = {0, 0, 3}, .color = vec3(3)});
  const PbrMaterial material{.base_color = vec3(0.8f, 0.3f, 0.2f), .metallic = 0, .roughness = 0.4f};
  const glass::PbrShader shader{.view_projection = camera.view_projection(1), .lights = &lights, .material = material,
                                .eye = camera.eye};
  const glass::DrawStats stats = glass::draw(target, glass::make_uv_sphere(48, 24), shader, {.cull = glass::Cull::back});
  EXPECT_GT(stats.fragments_shaded, 64u * 64 / 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::vec4 c = target.color(x, y);
      ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << x << ", " << y;
    }
  // The centre looks straight at the light: the brightest pixel, red above green above blue.
  const glm::vec4 centre = target.color(32, 32), rim = target.color(32, 12);
  EXPECT_GT(centre.r, rim.r);
  EXPECT_GT(centre.r, centre.g);
  EXPECT_GT(centre.g, centre.b);
}

// Lesson 9: Blinn-Phong beside the dielectric and the gold rows, pixel for pixel its golden image.
TEST(PbrSpheres, TheLessonsPictureIsItsGolden) {
  EXPECT_TRUE(glass::testing::matches_golden(pbr_spheres::render(), "pbr_spheres"));
}

}  // namespace
