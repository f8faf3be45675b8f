// shading/reflectance.hpp: the formulas on vectors small enough to work out by hand, and their
// 8-lane instantiations against their float ones, bit for bit.
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::vec3;

const float kInvSqrt2 = 1.0f / std::sqrt(2.0f);

bool finite(vec3 c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }

TEST(Lambert, IsTheCosineClampedAtZero) {
  const vec3 n(0, 0, 1);
  EXPECT_FLOAT_EQ(glass::lambert(n, n), 1.0f);
  EXPECT_FLOAT_EQ(glass::lambert(n, vec3(0.6f, 0, 0.8f)), 0.8f);  // 3-4-5: cos = 0.8
  EXPECT_FLOAT_EQ(glass::lambert(n, vec3(kInvSqrt2, 0, kInvSqrt2)), kInvSqrt2);
  EXPECT_EQ(glass::lambert(n, vec3(1, 0, 0)), 0.0f);               // grazing
  EXPECT_EQ(glass::lambert(n, vec3(0.6f, 0, -0.8f)), 0.0f);        // from behind: clamped, not negative
}

TEST(PhongSpecular, IsTheReflectedRayDotTheEyeToTheShininess) {
  const vec3 n(0, 0, 1), l(0.6f, 0, 0.8f);
  // r = 2(n·l)n − l = (−0.6, 0, 0.8): the mirror direction gives 1.
  EXPECT_NEAR(glass::phong_specular(n, l, vec3(-0.6f, 0, 0.8f), 10), 1.0f, 1e-6f);
  // v = n: r·v = 0.8, so 0.8^s.
  EXPECT_NEAR(glass::phong_specular(n, l, n, 1), 0.8f, 1e-6f);
  EXPECT_NEAR(glass::phong_specular(n, l, n, 2), 0.64f, 1e-6f);
  EXPECT_NEAR(glass::phong_specular(n, l, n, 10), std::pow(0.8f, 10.0f), 1e-6f);
  // v = l: r·v = −0.36 + 0.64 = 0.28.
  EXPECT_NEAR(glass::phong_specular(n, l, l, 3), 0.28f * 0.28f * 0.28f, 1e-6f);
  // v beyond 90° from r: r·v < 0 is clamped to 0.
  EXPECT_EQ(glass::phong_specular(n, l, vec3(0.6f, 0, -0.8f), 4), 0.0f);
}

TEST(BlinnPhongSpecular, IsTheNormalDotTheHalfVectorToTheShininess) {
  const vec3 n(0, 0, 1);
  // l = (0.6, 0, 0.8), v = (−0.6, 0, 0.8): h = n, so 1.
  EXPECT_NEAR(glass::blinn_phong_specular(n, vec3(0.6f, 0, 0.8f), vec3(-0.6f, 0, 0.8f), 50), 1.0f, 1e-6f);
  // l = n, v = (1, 0, 0): h = (1, 0, 1)/√2, n·h = 1/√2.
  EXPECT_NEAR(glass::blinn_phong_specular(n, n, vec3(1, 0, 0), 1), kInvSqrt2, 1e-6f);
  EXPECT_NEAR(glass::blinn_phong_specular(n, n, vec3(1, 0, 0), 2), 0.5f, 1e-6f);
  EXPECT_NEAR(glass::blinn_phong_specular(n, n, vec3(1, 0, 0), 8), 1.0f / 16.0f, 1e-6f);
  // l = (0.6, 0, 0.8), v = n: l + v = (0.6, 0, 1.8), |.| = √3.6, n·h = 1.8/√3.6.
  const float nh = 1.8f / std::sqrt(3.6f);
  EXPECT_NEAR(glass::blinn_phong_specular(n, vec3(0.6f, 0, 0.8f), n, 4), std::pow(nh, 4.0f), 1e-6f);
  // l = −v has no half vector: the normal is taken, and nothing is NaN.
  const float s = glass::blinn_phong_specular(n, vec3(0.6f, 0, 0.8f), vec3(-0.6f, 0, -0.8f), 4);
  EXPECT_TRUE(std::isfinite(s));
}

TEST(Specular, IsZeroOnTheDarkSide) {
  const vec3 n(0, 0, 1), behind(0.6f, 0, -0.8f), grazing(1, 0, 0);
  for (float s : {0.0f, 1.0f, 32.0f})
    for (vec3 v : {n, vec3(-0.6f, 0, -0.8f), vec3(0.6f, 0, 0.8f)}) {
      EXPECT_EQ(glass::phong_specular(n, behind, v, s), 0.0f) << "s = " << s;
      EXPECT_EQ(glass::blinn_phong_specular(n, behind, v, s), 0.0f) << "s = " << s;
      EXPECT_EQ(glass::phong_specular(n, grazing, v, s), 0.0f) << "n·l = 0, s = " << s;
      EXPECT_EQ(glass::blinn_phong_specular(n, grazing, v, s), 0.0f) << "n·l = 0, s = " << s;
    }
}

TEST(Specular, ShininessZeroIsOneOnTheLitSide) {
  const vec3 n(0, 0, 1), l(0.6f, 0, 0.8f);
  // Including where the base is 0 (pow(0, 0) taken as 1): v opposite r, or h ⟂ n.
  for (vec3 v : {n, vec3(-0.6f, 0, 0.8f), vec3(0.6f, 0, -0.8f), vec3(-1, 0, 0)}) {
    EXPECT_EQ(glass::phong_specular(n, l, v, 0), 1.0f);
    EXPECT_EQ(glass::blinn_phong_specular(n, l, v, 0), 1.0f);
  }
}

TEST(SafeNormalize, NormalizesAndFallsBackForNoDirection) {
  const vec3 u = glass::safe_normalize(vec3(3, 0, 4));
  EXPECT_FLOAT_EQ(u.x, 0.6f);
  EXPECT_FLOAT_EQ(u.z, 0.8f);
  EXPECT_EQ(glass::safe_normalize(vec3(0)), vec3(0, 0, 1));
  EXPECT_EQ(glass::safe_normalize(vec3(0), vec3(1, 0, 0)), vec3(1, 0, 0));
  EXPECT_EQ(glass::safe_normalize(vec3(1e-39f, 0, 0)), vec3(0, 0, 1));  // denormal
  EXPECT_EQ(glass::safe_normalize(vec3(INFINITY, 0, 0)), vec3(0, 0, 1));
  EXPECT_EQ(glass::safe_normalize(vec3(NAN, 0, 0)), vec3(0, 0, 1));
}

TEST(Shade, ZeroNormalThroughSafeNormalizeGivesNoNaN) {
  // What the shaders do with a zero normal: safe_normalize gives (0,0,1), then shade.
  glass::Lights lights{.ambient = vec3(0.1f), .points = {{.position = vec3(0, 0, 2)}}, .directionals = {{}}};
  const glass::Material m{.specular = vec3(1), .shininess = 8};
  const vec3 n = glass::safe_normalize(vec3(0));
  const vec3 c = glass::shade(lights, m, vec3(0), n, vec3(0, 0, 3));
  EXPECT_TRUE(finite(c));
  // n = +z faces the point light at distance 2, the eye along n too: ambient + diffuse + 1.
  EXPECT_NEAR(c.r, 0.1f * 0.8f + 0.8f + 1.0f, 1e-6f);
}

TEST(Shade, LightAtTheSurfacePointContributesNothing) {
  const glass::Lights lights{.ambient = vec3(0.25f), .points = {{.position = vec3(1, 2, 3)}}, .directionals = {}};
  const glass::Material m{.specular = vec3(1), .shininess = 0};
  for (vec3 n : {vec3(0, 0, 1), vec3(0)}) {
    const vec3 c = glass::shade(lights, m, vec3(1, 2, 3), n, vec3(1, 2, 10));
    ASSERT_TRUE(finite(c));
    EXPECT_EQ(c, vec3(0.25f) * m.diffuse);  // the ambient term alone
  }
  // The eye at the point too: still defined.
  EXPECT_TRUE(finite(glass::shade(lights, m, vec3(1, 2, 3), vec3(0, 1, 0), vec3(1, 2, 3))));
}

TEST(Attenuation, IsOneOverConstantPlusLinearPlusQuadratic) {
  const glass::PointLight none{};
  for (float d : {0.0f, 1.0f, 10.0f, 1000.0f}) EXPECT_EQ(glass::attenuation(none, d), 1.0f);
  const glass::PointLight light{.constant = 1.0f, .linear = 0.5f, .quadratic = 0.25f};
  EXPECT_FLOAT_EQ(glass::attenuation(light, 0), 1.0f);
  EXPECT_FLOAT_EQ(glass::attenuation(light, 1), 1.0f / 1.75f);
  EXPECT_FLOAT_EQ(glass::attenuation(light, 2), 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(glass::attenuation(light, 4), 1.0f / 7.0f);
  const glass::PointLight inverse_square{.constant = 0, .linear = 0, .quadratic = 1};
  EXPECT_FLOAT_EQ(glass::attenuation(inverse_square, 2), 0.25f);
  EXPECT_EQ(glass::attenuation(inverse_square, 0), 1.0f);  // k = 0 would be infinite: taken as none
}

TEST(Shade, PointLightIsAttenuated) {
  const glass::Lights lights{.ambient = vec3(0), .points = {{.position = vec3(0, 0, 2), .color = vec3(1),
                                                               .constant = 1, .linear = 0.5f, .quadratic = 0.25f}},
                             .directionals = {}};
  const glass::Material m{.diffuse = vec3(1), .specular = vec3(0)};
  // d = 2, n·l = 1: 1 / (1 + 1 + 1).
  EXPECT_NEAR(glass::shade(lights, m, vec3(0), vec3(0, 0, 1), vec3(0, 0, 5)).g, 1.0f / 3.0f, 1e-6f);
  // From (1.5, 0, 0): d = 2.5, l = (−0.6, 0, 0.8): 0.8 / (1 + 1.25 + 1.5625).
  EXPECT_NEAR(glass::shade(lights, m, vec3(1.5f, 0, 0), vec3(0, 0, 1), vec3(0, 0, 5)).g, 0.8f / 3.8125f, 1e-6f);
}

TEST(Shade, DirectionalLightIsAmbientPlusDiffusePlusSpecular) {
  // Light travelling along −z·0.8 − x·0.6 arrives from l = (0.6, 0, 0.8); its length is irrelevant.
  const glass::Lights lights{.ambient = vec3(0.2f, 0.1f, 0.0f), .points = {},
                             .directionals = {{.direction = vec3(-3, 0, -4), .color = vec3(1, 0.5f, 2)}}};
  glass::Material m{.diffuse = vec3(0.5f), .specular = vec3(0.25f), .shininess = 2,
                    .specular_model = glass::Specular::phong};
  // The eye straight above (v = n): r·v = 0.8, specular 0.64.
  const vec3 c = glass::shade(lights, m, vec3(0), vec3(0, 0, 1), vec3(0, 0, 10));
  const vec3 expected = vec3(0.2f, 0.1f, 0.0f) * 0.5f + vec3(1, 0.5f, 2) * (0.5f * 0.8f + 0.25f * 0.64f);
  EXPECT_NEAR(c.r, expected.r, 1e-6f);
  EXPECT_NEAR(c.g, expected.g, 1e-6f);
  EXPECT_NEAR(c.b, expected.b, 1e-6f);
  // Blinn-Phong: n·h = 1.8/√3.6.
  m.specular_model = glass::Specular::blinn_phong;
  const float nh = 1.8f / std::sqrt(3.6f);
  EXPECT_NEAR(glass::shade(lights, m, vec3(0), vec3(0, 0, 1), vec3(0, 0, 10)).b,
              2.0f * (0.5f * 0.8f + 0.25f * nh * nh), 1e-6f);
  // No specular model: ambient + diffuse.
  m.specular_model = glass::Specular::none;
  EXPECT_NEAR(glass::shade(lights, m, vec3(0), vec3(0, 0, 1), vec3(0, 0, 10)).r, 0.1f + 0.4f, 1e-6f);
  // From behind: ambient only.
  EXPECT_NEAR(glass::shade(lights, m, vec3(0), vec3(0, 0, -1), vec3(0, 0, -10)).r, 0.1f, 1e-6f);
}

}  // namespace

// The same functions over 8 lanes (wide.hpp's WFloat, WVec3): each gives, lane for lane, the
// bits of its float instantiation, on ordinary inputs and on the ones that take the rare
// branches (zero, denormal, huge, infinite and NaN vectors, the dark side, exponent 0, a light
// at the surface point).
namespace {

using glass::vec3;
using glass::WFloat;
using glass::WMask;
using glass::WVec3;

bool same(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }
bool same(vec3 a, vec3 b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }

// Vectors of every kind: random directions and lengths, and the rare cases.
std::vector<vec3> inputs(unsigned seed, std::size_t count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1), e(-40, 40);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<vec3> v = {vec3(0), vec3(-0.0f), vec3(1e-40f, 0, 0), vec3(1e-20f, -1e-20f, 0), vec3(3e19f, 1, 0),
                         vec3(1e38f, 1e38f, 1e38f), vec3(inf, 0, 0), vec3(nan, 1, 1), vec3(0, 0, 1), vec3(0, 0, -1)};
  while (v.size() < count) {
    const float scale = std::exp2(std::round(e(rng)));
    vec3 r(0);  // drawn one call at a time, last first (GCC's order), so a seed names the same inputs under GCC and clang
    for (int k = 2; k >= 0; --k) r[k] = u(rng);
    v.push_back(r * (v.size() % 3 == 0 ? 1.0f : scale));
  }
  return v;
}

WVec3 gather(const std::vector<vec3>& v, std::size_t at) {
  WVec3 w;
  for (int i = 0; i < glass::kWideLanes; ++i) w.set_lane(i, v[(at + std::size_t(i)) % v.size()]);
  return w;
}

TEST(ReflectanceWide, SafeNormalizeGivesTheScalarBitsForEveryKindOfVector) {
  const std::vector<vec3> v = inputs(1, 4000), fb = inputs(2, 4000);
  int odd_lanes = 0;
  for (std::size_t at = 0; at < v.size(); at += 8) {
    const WVec3 r = glass::safe_normalize(gather(v, at), gather(fb, at), WMask(true));
    for (int i = 0; i < 8; ++i) {
      const vec3 in = v[(at + std::size_t(i)) % v.size()], f = fb[(at + std::size_t(i)) % fb.size()];
      const vec3 expected = glass::safe_normalize(in, f);
      EXPECT_TRUE(same(r.lane(i), expected)) << "input (" << in.x << ", " << in.y << ", " << in.z << ")";
      const float len = glm::length(in);
      odd_lanes += !(len >= 1e-18f && len <= 1e18f);
    }
  }
  EXPECT_GE(odd_lanes, 8);  // the rare branch was taken
}

TEST(ReflectanceWide, TheLobesAndLambertGiveTheScalarBits) {
  const std::vector<vec3> raw = inputs(3, 2400);
  std::vector<vec3> unit;
  for (const vec3& r : raw) unit.push_back(glass::safe_normalize(r));
  int dark = 0;
  for (const float s : {0.0f, 1.0f, 5.5f, 32.0f, 128.0f, 2048.0f})
    for (std::size_t at = 0; at < unit.size(); at += 8) {
      const WVec3 n = gather(unit, at), l = gather(unit, at + 7), v = gather(unit, at + 13);
      const WFloat lam = glass::lambert(n, l), ph = glass::phong_specular(n, l, v, s),
                   bl = glass::blinn_phong_specular(n, l, v, s, WMask(true));
      for (int i = 0; i < 8; ++i) {
        const vec3 ni = n.lane(i), li = l.lane(i), vi = v.lane(i);
        EXPECT_TRUE(same(lam[std::size_t(i)], glass::lambert(ni, li)));
        EXPECT_TRUE(same(ph[std::size_t(i)], glass::phong_specular(ni, li, vi, s))) << "shininess " << s;
        EXPECT_TRUE(same(bl[std::size_t(i)], glass::blinn_phong_specular(ni, li, vi, s))) << "shininess " << s;
        dark += glm::dot(ni, li) <= 0;
      }
    }
  EXPECT_GT(dark, 100);
}

TEST(ReflectanceWide, ShadeGivesTheScalarBitsAndCountsTheSameEvaluations) {
  glass::Lights lights;
  lights.ambient = vec3(0.1f, 0.05f, 0.02f);
  lights.points = {{vec3(1, 2, 3), vec3(1, 0.8f, 0.6f), 1, 0.2f, 0.05f}, {vec3(0.5f, 0.5f, 0.5f), vec3(0.4f)},
                   {vec3(0), vec3(1), 0, 0, 0}};
  lights.directionals = {{vec3(0, -1, 0), vec3(0.3f)}, {vec3(0), vec3(0.2f)}};
  const std::vector<vec3> p = inputs(4, 800), n = inputs(5, 800);
  std::vector<vec3> points = p;
  points[3] = vec3(0.5f, 0.5f, 0.5f);  // at the second light: d = 0
  points[17] = vec3(0);                 // at the third
  for (const glass::Specular model : {glass::Specular::none, glass::Specular::phong, glass::Specular::blinn_phong}) {
    glass::Material m;
    m.specular = vec3(0.5f);
    m.specular_model = model;
    for (std::size_t at = 0; at < points.size(); at += 8) {
      const WVec3 pw = gather(points, at), nw = glass::safe_normalize(gather(n, at), WVec3(vec3(0, 0, 1)), WMask(true));
      const WMask active = glass::lanes_of(0xbfu);  // lane 6 is not counted
      const glass::SimulationCounters before = glass::counters();
      const WVec3 c = glass::shade(lights, m, pw, nw, vec3(0, 0, 3), active);
      const std::uint64_t wide_evaluations = glass::counters().lighting_evaluations - before.lighting_evaluations;
      std::uint64_t scalar_evaluations = 0;
      for (int i = 0; i < 8; ++i) {
        const std::uint64_t b = glass::counters().lighting_evaluations;
        const vec3 expected = glass::shade(lights, m, pw.lane(i), nw.lane(i), vec3(0, 0, 3));
        if (i == 6) continue;
        scalar_evaluations += glass::counters().lighting_evaluations - b;
        EXPECT_TRUE(same(c.lane(i), expected)) << "point " << at + std::size_t(i);
      }
      EXPECT_EQ(wide_evaluations, scalar_evaluations);
    }
  }
}

}  // namespace
