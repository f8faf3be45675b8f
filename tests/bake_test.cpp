// rasterizer/geometry/bake: the normal-map baker against surfaces whose normals are known.
// A flat low-poly quad (the y = 0 plane, uv u along +x, v along −z, so T = +x, B = −z, N = +y)
// over high-poly surfaces: an analytic bump, the quad itself, two layers, surfaces that are
// missed; then the uv-space details (rows, padding), the conventions, determinism and errors.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "test_util.hpp"

namespace {

using glass::Image;
using glass::Mesh;
using glass::vec3;
using glass::vec4;

// The low-poly quad over [−1, 1]², two triangles, with tangents.
Mesh low_quad() {
  Mesh m = glass::make_plane(1, 1, 1.0f);
  glass::generate_tangents(m);
  return m;
}

// A bump h(x, z) = A·exp(−((x − cx)² + (z − cz)²)/s²), off-centre so that a flipped row or
// column order would show.
struct Bump {
  float a = 0.15f, s = 0.3f, cx = 0.3f, cz = -0.4f;
  float h(float x, float z) const { return a * std::exp(-((x - cx) * (x - cx) + (z - cz) * (z - cz)) / (s * s)); }
  // The surface y = h(x, z) has normal (−∂h/∂x, 1, −∂h/∂z), normalised.
  vec3 normal(float x, float z) const {
    const float v = h(x, z), hx = v * -2 * (x - cx) / (s * s), hz = v * -2 * (z - cz) / (s * s);
    return glm::normalize(vec3(-hx, 1, -hz));
  }
};

// make_plane's grid lifted onto the bump, with the analytic normals.
Mesh bumpy(int n, Bump b) {
  Mesh m = glass::make_plane(n, n, 1.0f);
  for (glass::MeshVertex& v : m.vertices) {
    v.position.y = b.h(v.position.x, v.position.z);
    v.normal = b.normal(v.position.x, v.position.z);
  }
  return m;
}

// A plane of `cells` per side over [−half, half]², at height y, every normal `normal`.
Mesh layer(float half, float y, vec3 normal, int cells = 8) {
  Mesh m = glass::make_plane(cells, cells, half);
  for (glass::MeshVertex& v : m.vertices) {
    v.position.y = y;
    v.normal = normal;
  }
  return m;
}

// The uv of texel (x, y)'s centre, and the point of the quad there.
glm::vec2 texel_uv(int x, int y, int size) { return {(x + 0.5f) / size, 1 - (y + 0.5f) / size}; }
vec3 quad_point(glm::vec2 uv) { return {2 * uv.x - 1, 0, 1 - 2 * uv.y}; }

float degrees_between(vec3 a, vec3 b) {
  return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

TEST(Bake, AnalyticBumpBakesItsNormalsInTangentSpace) {
  const Bump bump;
  const int size = 128;
  glass::BakeReport report;
  const Image map = glass::bake_normal_map(bumpy(256, bump), low_quad(), size, {.max_distance = 0.2f}, &report);
  ASSERT_EQ(map.width, size);
  ASSERT_EQ(map.height, size);
  EXPECT_EQ(report.texels_covered, std::size_t(size * size));
  EXPECT_EQ(report.hits, report.texels_covered);
  EXPECT_EQ(report.misses, 0u);
  EXPECT_NEAR(report.max_hit_distance, bump.a, 0.002f) << "the bump's top is the farthest hit";
  EXPECT_EQ(report.max_distance, 0.2f);
  float worst = 0, steepest = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const vec3 p = quad_point(texel_uv(x, y, size));
      const vec3 n = bump.normal(p.x, p.z);
      // Tangent space of the quad: T = +x, B = −z (towards +v), N = +y.
      const vec3 expected(n.x, -n.z, n.y);
      const vec3 baked = glass::decode_normal(map.at(x, y));
      worst = std::max(worst, degrees_between(baked, expected));
      steepest = std::max(steepest, degrees_between(expected, vec3(0, 0, 1)));
    }
  EXPECT_GT(steepest, 20.0f) << "the bump tilts normals far enough to matter";
  // The ray from the quad point hits the 256² grid where its interpolated normal is the
  // analytic one to within the grid's linear interpolation error.
  EXPECT_LT(worst, 0.1f) << "degrees, worst texel (measured 0.03)";
}

TEST(Bake, TheLowPolySurfaceItselfBakesFlat) {
  const int size = 64;
  glass::BakeReport report;
  const Image map = glass::bake_normal_map(layer(1.0f, 0.0f, vec3(0, 1, 0), 16), low_quad(), size, {}, &report);
  EXPECT_EQ(report.hits, std::size_t(size * size));
  EXPECT_EQ(report.max_hit_distance, 0.0f);
  for (const vec4& t : map.pixels) {
    EXPECT_NEAR(t.r, 0.5f, 1.0f / 255);
    EXPECT_NEAR(t.g, 0.5f, 1.0f / 255);
    EXPECT_NEAR(t.b, 1.0f, 1.0f / 255);
    EXPECT_EQ(t.a, 1.0f);
  }
}

TEST(Bake, MissesAreCountedAndFlat) {
  const int size = 64;
  // The high-poly surface covers only |x|, |z| < 0.5 (no texel centre lies on its border:
  // x = (2i − 63)/64 is never ±0.5), tilted so that hits are told from misses.
  const vec3 tilted = glm::normalize(vec3(0.3f, 1, 0.2f));
  glass::BakeReport report;
  const Image map = glass::bake_normal_map(layer(0.5f, 0.02f, tilted), low_quad(), size, {.max_distance = 0.1f}, &report);
  EXPECT_EQ(report.texels_covered, 4096u);
  EXPECT_EQ(report.hits, 32u * 32u);
  EXPECT_EQ(report.misses, 4096u - 32u * 32u);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const vec3 p = quad_point(texel_uv(x, y, size));
      const bool inside = std::abs(p.x) < 0.5f && std::abs(p.z) < 0.5f;
      const vec3 n = glass::decode_normal(map.at(x, y));
      if (inside)
        EXPECT_LT(degrees_between(n, vec3(tilted.x, -tilted.z, tilted.y)), 0.01f) << x << "," << y;
      else
        EXPECT_EQ(map.at(x, y), vec4(0.5f, 0.5f, 1.0f, 1.0f)) << x << "," << y;
    }
  // A surface beyond max_distance is not seen at all.
  glass::bake_normal_map(layer(1.0f, 0.15f, tilted), low_quad(), size, {.max_distance = 0.1f}, &report);
  EXPECT_EQ(report.hits, 0u);
  EXPECT_EQ(report.misses, 4096u);
}

TEST(Bake, TakesTheHitNearestToTheLowPolySurfaceOnEitherSide) {
  // Two layers: 0.05 above the quad (normal tilted towards +x) and 0.02 below (towards −z).
  const vec3 above = glm::normalize(vec3(0.5f, 1, 0)), below = glm::normalize(vec3(0, 1, -0.5f));
  Mesh high = layer(1.0f, 0.05f, above);
  const Mesh second = layer(1.0f, -0.02f, below);
  const auto offset = std::uint32_t(high.vertices.size());
  high.vertices.insert(high.vertices.end(), second.vertices.begin(), second.vertices.end());
  for (std::uint32_t i : second.indices) high.indices.push_back(offset + i);
  glass::BakeReport report;
  const Image map = glass::bake_normal_map(high, low_quad(), 32, {.max_distance = 0.1f}, &report);
  EXPECT_NEAR(report.max_hit_distance, 0.02f, 1e-6f);
  for (const vec4& t : map.pixels) EXPECT_LT(degrees_between(glass::decode_normal(t), vec3(0, 0.5f, 1)), 0.01f);
  // Within 0.03 only the one below is in reach; within 0.01 neither.
  glass::bake_normal_map(high, low_quad(), 32, {.max_distance = 0.01f}, &report);
  EXPECT_EQ(report.hits, 0u);
}

TEST(Bake, PadsAroundIslandsAndLeavesTheRestFlat) {
  // The quad's uvs squeezed into [0.25, 0.75]²: at 64², texels 16..47 in each direction.
  Mesh low = low_quad();
  for (glass::MeshVertex& v : low.vertices) v.uv = glm::vec2(0.25f) + v.uv * 0.5f;
  const vec3 tilted = glm::normalize(vec3(-0.4f, 1, 0.3f));
  const vec4 island = glass::encode_normal(vec3(tilted.x, -tilted.z, tilted.y));
  for (int padding : {0, 1, 4}) {
    glass::BakeReport report;
    const Image map = glass::bake_normal_map(layer(1.0f, 0.0f, tilted), low, 64, {.padding = padding}, &report);
    EXPECT_EQ(report.texels_covered, 32u * 32u);
    const int side = 32 + 2 * padding;
    EXPECT_EQ(report.texels_padded, std::size_t(side * side - 32 * 32)) << "padding " << padding;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const bool filled = x >= 16 - padding && x < 48 + padding && y >= 16 - padding && y < 48 + padding;
        const vec4 expected = filled ? island : vec4(0.5f, 0.5f, 1, 1);
        for (int c = 0; c < 4; ++c)
          ASSERT_NEAR(map.at(x, y)[c], expected[c], 1e-5f) << x << "," << y << " padding " << padding;
      }
  }
}

TEST(Bake, RowZeroIsTheTopOfTheTexture) {
  // A low quad whose upper half in v (v > 0.5, rows 0..31) lies over a tilted layer and whose
  // lower half does not: the top rows of the image get the tilt.
  const vec3 tilted = glm::normalize(vec3(0.3f, 1, 0));
  Mesh high = layer(1.0f, 0.0f, tilted);
  for (glass::MeshVertex& v : high.vertices) v.position.z = v.position.z * 0.5f - 0.5f;  // z in [−1, 0]: v >= 0.5
  glass::BakeReport report;
  const Image map = glass::bake_normal_map(high, low_quad(), 64, {.max_distance = 0.05f, .padding = 0}, &report);
  EXPECT_GT(map.at(10, 5).r, 0.6f) << "row 5 is near v = 1";
  EXPECT_EQ(map.at(10, 58), vec4(0.5f, 0.5f, 1, 1)) << "row 58 is near v = 0";
}

TEST(Bake, DirectXConventionFlipsGreenOnly) {
  const Mesh high = bumpy(64, Bump{});
  const Image gl = glass::bake_normal_map(high, low_quad(), 32, {.max_distance = 0.2f});
  const Image dx = glass::bake_normal_map(
      high, low_quad(), 32, {.max_distance = 0.2f, .convention = glass::NormalMapConvention::directx});
  for (std::size_t i = 0; i < gl.pixels.size(); ++i) {
    EXPECT_EQ(gl.pixels[i].r, dx.pixels[i].r);
    EXPECT_NEAR(gl.pixels[i].g, 1 - dx.pixels[i].g, 1e-6f);
    EXPECT_EQ(gl.pixels[i].b, dx.pixels[i].b);
  }
}

TEST(Bake, IsDeterministic) {
  const Mesh high = bumpy(128, Bump{});
  const Image a = glass::bake_normal_map(high, low_quad(), 64, {.max_distance = 0.2f});
  const Image b = glass::bake_normal_map(high, low_quad(), 64, {.max_distance = 0.2f});
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(vec4)), 0);
}

using glass::testing::error_of;

TEST(Bake, RefusesBadInputWithTheValues) {
  const Mesh high = layer(1.0f, 0.0f, vec3(0, 1, 0)), low = low_quad();
  EXPECT_NE(error_of([&] { glass::bake_normal_map(high, low, 0); }).find("got 0"), std::string::npos);
  EXPECT_NE(error_of([&] { glass::bake_normal_map(high, low, 40000); }).find("got 40000"), std::string::npos);
  EXPECT_NE(error_of([&] { glass::bake_normal_map(high, low, 8, {.max_distance = 0}); }).find("got 0"), std::string::npos);
  EXPECT_NE(error_of([&] { glass::bake_normal_map(high, low, 8, {.max_distance = NAN}); }).find("nan"), std::string::npos);
  EXPECT_NE(error_of([&] { glass::bake_normal_map(high, low, 8, {.padding = -2}); }).find("got -2"), std::string::npos);
  EXPECT_NE(error_of([&] { glass::bake_normal_map(high, glass::make_plane(), 8); }).find("generate_tangents"),
            std::string::npos);
  Mesh broken = high;
  broken.indices.push_back(0);
  EXPECT_NE(error_of([&] { glass::bake_normal_map(broken, low, 8); }).find("high-poly mesh's indices must come in threes"),
            std::string::npos);
  broken = low;
  broken.indices[2] = 7;
  EXPECT_NE(error_of([&] { glass::bake_normal_map(high, broken, 8); }).find("low-poly mesh's index 2 is 7"),
            std::string::npos);
}

}  // namespace
