// rasterizer/shading/reflectance_wide.hpp: each wide function gives, lane for lane, the bits
// of its scalar namesake in reflectance.hpp, on ordinary inputs and on the ones that take the
// scalar functions' rare branches (zero, denormal, huge, infinite and NaN vectors, the dark
// side, exponent 0, a light at the surface point).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "glass.hpp"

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
      const WVec3 pw = gather(points, at), nw = glass::safe_normalize(gather(n, at), WMask(true));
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
