// Lesson 7 end to end, at a small size (the example's 4M triangles take seconds; 62,208 here):
// the high-poly mesh is what it says, the lesson's claim holds (the normal map brings the
// low-poly render much closer to the high-poly one), and the golden sheet.
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "07_lod_normal_map/lod_normal_map.hpp"
#include "test_util.hpp"

namespace {

lod_normal_map::Options small() {
  return {.resolution = 72, .low_triangles = 500, .map_size = 256, .max_distance = 0.2f, .panel = 200,
          .show_times = false};
}

// Built once for the whole binary.
const lod_normal_map::Assets& assets() {
  static const lod_normal_map::Assets a = lod_normal_map::make_assets(small());
  return a;
}

TEST(LodNormalMap, TheHighPolyMeshIsAClosedDetailedSphere) {
  const int n = 24;
  const glass::Mesh m = lod_normal_map::make_detailed_sphere(n);
  EXPECT_EQ(m.indices.size() / 3, std::size_t(12 * n * n));
  EXPECT_EQ(m.vertices.size(), std::size_t(6 * (n + 1) * (n + 1)));
  // Closed: every edge, taken by position, has exactly one triangle on each side (so the cube's
  // edges are true seams, their duplicate vertices bit-identical), and consistently wound.
  std::map<std::tuple<float, float, float>, int> id;
  const auto at = [&](std::uint32_t v) {
    const glm::vec3 p = m.vertices[v].position;
    return id.emplace(std::make_tuple(p.x, p.y, p.z), int(id.size())).first->second;
  };
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    for (std::size_t k = 0; k < 3; ++k) ++directed[{at(m.indices[t + k]), at(m.indices[t + (k + 1) % 3])}];
  EXPECT_EQ(id.size(), std::size_t(6 * n * n + 2)) << "Euler: V = F/2 + 2 for a closed triangle mesh of genus 0";
  for (const auto& [edge, count] : directed) {
    ASSERT_EQ(count, 1);
    ASSERT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
  // Counter-clockwise seen from outside, uvs inside [0, 1], radius within the detail's range.
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.vertices[m.indices[t]].position, b = m.vertices[m.indices[t + 1]].position,
                    c = m.vertices[m.indices[t + 2]].position;
    ASSERT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f) << "triangle " << t / 3;
  }
  for (const glass::MeshVertex& v : m.vertices) {
    ASSERT_TRUE(v.uv.x > 0 && v.uv.x < 1 && v.uv.y > 0 && v.uv.y < 1);
    ASSERT_NEAR(glm::length(v.position), 1.0f, 0.12f);
    ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
  }
  EXPECT_THROW(lod_normal_map::make_detailed_sphere(0), glass::Error);
}

TEST(LodNormalMap, AnalyticNormalsAgreeWithTheFaces) {
  // The analytic normal of the displaced sphere against the angle-weighted normals of its own
  // triangles: they agree where the grid resolves the detail (at n = 128 the smallest craters'
  // rims are not resolved and the 99th percentile is 8 degrees; at 256 it is under 4).
  const glass::Mesh analytic = lod_normal_map::make_detailed_sphere(256);
  glass::Mesh faces = analytic;
  glass::recompute_normals(faces);
  std::vector<float> angles;
  for (std::size_t v = 0; v < faces.vertices.size(); ++v)
    angles.push_back(glm::degrees(
        std::acos(std::min(1.0f, glm::dot(analytic.vertices[v].normal, faces.vertices[v].normal)))));
  std::sort(angles.begin(), angles.end());
  EXPECT_LT(angles[angles.size() / 2], 1.0f) << "median, degrees";
  EXPECT_LT(angles[angles.size() * 99 / 100], 4.0f) << "99th percentile, degrees";
}

// Triangles whose face points into the sphere (against the direction to their centroid): on a
// sphere of bumps no bigger than these, only a flipped triangle does.
std::size_t inward(const glass::Mesh& m) {
  std::size_t n = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.vertices[m.indices[t]].position, b = m.vertices[m.indices[t + 1]].position,
                    c = m.vertices[m.indices[t + 2]].position;
    n += glm::dot(glm::cross(b - a, c - a), a + b + c) < 0 ? 1 : 0;
  }
  return n;
}

TEST(LodNormalMap, FlipsLeftByMeshoptimizerAreMended) {
  // meshoptimizer 0.18 flips a couple of this mesh's triangles (zeux/meshoptimizer#346);
  // simplify's edge swaps turn them back out.
  const glass::Mesh high = lod_normal_map::make_detailed_sphere(72);
  const glass::SimplifyResult raw = glass::simplify(high, 500, {.repair_flips = false});
  EXPECT_GT(inward(raw.mesh), 0u) << "if 0, meshoptimizer no longer flips here: the test no longer shows the repair";
  EXPECT_EQ(inward(assets().low), 0u);
  EXPECT_EQ(assets().simplify_report.flipped_after, 0u);
  EXPECT_GT(assets().simplify_report.flips_repaired, 0u);
}

TEST(LodNormalMap, TheLowPolyMeshAndItsBake) {
  const lod_normal_map::Assets& a = assets();
  EXPECT_EQ(a.simplify_report.triangles_before, 62208u);
  EXPECT_LE(a.simplify_report.triangles_after, 500u);
  EXPECT_GE(a.simplify_report.triangles_after, 450u);
  EXPECT_EQ(a.low.indices.size() / 3, a.simplify_report.triangles_after);
  // The six islands, less their margins, cover about 6 · (1/3 − 2·0.0125) · (1/2 − 2·0.0125)
  // of the map; the cast finds the high-poly surface from (nearly) all of it.
  const double islands = 6 * (1 / 3.0 - 0.025) * (0.5 - 0.025) * 256 * 256;
  EXPECT_NEAR(double(a.bake_report.texels_covered), islands, islands * 0.01);
  EXPECT_LE(a.bake_report.misses * 1000, a.bake_report.texels_covered) << "under 0.1% misses";
  EXPECT_LT(a.bake_report.max_hit_distance, 0.2f);
  EXPECT_GT(a.bake_report.texels_padded, 0u);
}

TEST(LodNormalMap, TheNormalMapBringsTheLowPolyRenderCloseToTheHighPolyOne) {
  const lod_normal_map::Sheet sheet = lod_normal_map::render_sheet(assets(), 200, false);
  const double low = sheet.error[1], mapped = sheet.error[2];
  EXPECT_EQ(sheet.error[0], 0.0);
  EXPECT_GT(low, 0.02) << "500 triangles alone lose the detail";
  EXPECT_LT(mapped, 0.75 * low) << "low " << low << ", low + normal map " << mapped;
  // The silhouette is the low-poly mesh's either way: the two low-poly panels cover the same pixels.
  const glass::RenderTarget a = lod_normal_map::render_panel(assets(), lod_normal_map::Kind::low, 120).image;
  const glass::RenderTarget b = lod_normal_map::render_panel(assets(), lod_normal_map::Kind::low_mapped, 120).image;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) ASSERT_EQ(a.depth(x, y), b.depth(x, y)) << x << "," << y;
}

TEST(LodNormalMap, MatchesGoldenImages) {
  const lod_normal_map::Sheet sheet = lod_normal_map::render_sheet(assets(), 200, false);
  EXPECT_TRUE(glass::testing::matches_golden(sheet.image, "lod_normal_map"));
  EXPECT_TRUE(glass::testing::all_finite(sheet.image));
  // The baked map itself, through a RenderTarget (which saves sRGB-encoded, unlike the
  // example's data file; the comparison is exact either way).
  glass::RenderTarget map(assets().normal_map.width, assets().normal_map.height);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) map.color(x, y) = glm::vec4(glm::vec3(assets().normal_map.at(x, y)), 1.0f);
  EXPECT_TRUE(glass::testing::matches_golden(map, "lod_normal_map_baked"));
}

}  // namespace
