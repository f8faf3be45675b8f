// rasterizer/geometry/simplify: meshoptimizer's simplifier behind Glass's wrapper. It reaches
// the target, keeps indices valid, keeps the input's vertices (positions and uvs, bit for bit),
// keeps uv seams closed, recomputes smooth normals, and refuses bad input with the values.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::Mesh;
using glass::MeshVertex;
using glass::vec3;

// A 256 × 128 torus: 65,536 triangles, with a uv seam in u and one in v.
Mesh torus() { return glass::make_torus(1.0f, 0.35f, 256, 128); }

bool same_bits(const MeshVertex& a, const MeshVertex& b) {
  return std::memcmp(&a.position, &b.position, sizeof(vec3)) == 0 && std::memcmp(&a.uv, &b.uv, sizeof(glm::vec2)) == 0;
}

std::tuple<float, float, float> key(vec3 p) { return {p.x, p.y, p.z}; }

// Edges taken by position: `open` counts directed edges whose reverse no triangle has (a hole:
// a seam that came apart), `non_manifold` edges with more than one triangle on a side (a fold,
// meshoptimizer 0.18's known flips, zeux/meshoptimizer#346), `degenerate` triangles with two
// corners at one position.
struct EdgeCounts {
  std::size_t edges = 0, open = 0, non_manifold = 0, degenerate = 0;
};
EdgeCounts edge_counts(const Mesh& m) {
  std::map<std::tuple<float, float, float>, int> id;
  const auto at = [&](std::uint32_t v) { return id.emplace(key(m.vertices[v].position), int(id.size())).first->second; };
  std::map<std::pair<int, int>, int> directed;
  EdgeCounts c;
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const int a = at(m.indices[t + std::size_t(k)]), b = at(m.indices[t + std::size_t(k + 1) % 3]);
      if (a == b) ++c.degenerate;
      ++directed[{a, b}];
    }
  c.edges = directed.size();
  for (const auto& [edge, count] : directed) {
    if (directed.find({edge.second, edge.first}) == directed.end()) ++c.open;
    if (count > 1) ++c.non_manifold;
  }
  return c;
}

// make_torus's seam copies come from angles 0 and 2π, whose sines and cosines differ in the last
// bits: copy the first column's and row's positions and normals onto the last, so they are seams.
Mesh welded_torus() {
  Mesh m = torus();
  const int segments = 256, sides = 128;
  const auto at = [&](int i, int j) { return std::size_t(j * (segments + 1) + i); };
  for (int j = 0; j <= sides; ++j) {
    m.vertices[at(segments, j)].position = m.vertices[at(0, j)].position;
    m.vertices[at(segments, j)].normal = m.vertices[at(0, j)].normal;
  }
  for (int i = 0; i <= segments; ++i) {
    m.vertices[at(i, sides)].position = m.vertices[at(i, 0)].position;
    m.vertices[at(i, sides)].normal = m.vertices[at(i, 0)].normal;
  }
  return m;
}

TEST(Simplify, ReachesTheTargetWithValidIndices) {
  const Mesh in = welded_torus();
  const EdgeCounts before = edge_counts(in);
  ASSERT_EQ(before.open + before.non_manifold + before.degenerate, 0u) << "the welded torus is closed";
  for (std::size_t target : {20000u, 2000u, 500u}) {
    const glass::SimplifyResult r = glass::simplify(in, target);
    EXPECT_EQ(r.report.triangles_before, 65536u);
    EXPECT_EQ(r.report.vertices_before, in.vertices.size());
    EXPECT_EQ(r.report.triangles_after, r.mesh.indices.size() / 3);
    EXPECT_EQ(r.report.vertices_after, r.mesh.vertices.size());
    // meshoptimizer stops at the target or a little under it (it collapses edges in batches).
    EXPECT_LE(r.report.triangles_after, target);
    EXPECT_GE(r.report.triangles_after, target * 9 / 10) << "target " << target;
    ASSERT_EQ(r.mesh.indices.size() % 3, 0u);
    std::vector<bool> used(r.mesh.vertices.size(), false);
    for (std::uint32_t i : r.mesh.indices) {
      ASSERT_LT(i, r.mesh.vertices.size());
      used[i] = true;
    }
    EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](bool u) { return u; })) << "unused vertices were kept";
    EXPECT_GT(r.report.relative_error, 0.0f);
    EXPECT_LT(r.report.relative_error, 0.05f) << "a torus of 500 triangles is within 5% of its extent";
    // meshopt_simplifyScale is the largest side of the bounding box: 2·1.35 for this torus.
    EXPECT_NEAR(r.report.absolute_error, r.report.relative_error * 2.7f, 1e-4f);
    const EdgeCounts after = edge_counts(r.mesh);
    EXPECT_EQ(after.open, 0u) << "target " << target << ": a seam opened";
    EXPECT_EQ(after.degenerate, 0u) << "target " << target;
    EXPECT_LE(after.non_manifold * 100, after.edges) << "target " << target << ": folds in more than 1% of edges";
  }
}

TEST(Simplify, KeepsTheInputsVerticesBitForBit) {
  const Mesh in = welded_torus();
  const glass::SimplifyResult r = glass::simplify(in, 1000, {.normals = glass::SimplifyNormals::keep});
  // Each output vertex is an input vertex: position, uv, normal and tangent unchanged.
  for (std::size_t v = 0; v < r.mesh.vertices.size(); ++v) {
    const MeshVertex& out = r.mesh.vertices[v];
    const auto match = std::find_if(in.vertices.begin(), in.vertices.end(),
                                    [&](const MeshVertex& x) { return std::memcmp(&x, &out, sizeof x) == 0; });
    ASSERT_NE(match, in.vertices.end()) << "vertex " << v << " is not an input vertex";
  }
  // And with the normals recomputed, position and uv still are.
  const glass::SimplifyResult s = glass::simplify(in, 1000);
  for (const MeshVertex& out : s.mesh.vertices)
    ASSERT_TRUE(std::any_of(in.vertices.begin(), in.vertices.end(), [&](const MeshVertex& x) { return same_bits(x, out); }));
}

TEST(Simplify, RecomputedNormalsAreSmoothAndAgreeAcrossSeams) {
  const glass::SimplifyResult r = glass::simplify(welded_torus(), 2000);
  std::map<std::tuple<float, float, float>, vec3> normal_at;
  std::vector<float> angles;
  for (const MeshVertex& v : r.mesh.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
    // Seam copies share one normal, exactly.
    const auto [it, fresh] = normal_at.emplace(key(v.position), v.normal);
    if (!fresh) {
      EXPECT_EQ(it->second, v.normal) << "seam copies disagree";
    }
    // Close to the torus's analytic normal (the vertex is on the torus: it is an input vertex).
    const glm::vec3 ring = glm::normalize(glm::vec3(v.position.x, 0, v.position.z));
    const vec3 analytic = glm::normalize(v.position - ring);
    angles.push_back(glm::degrees(std::acos(std::min(1.0f, glm::dot(analytic, v.normal)))));
  }
  std::sort(angles.begin(), angles.end());
  // Most vertices within a few degrees; a few beside 0.18's folds (see simplify.hpp) are off.
  EXPECT_LT(angles[angles.size() / 2], 2.0f) << "median, degrees";
  EXPECT_LT(angles[angles.size() * 95 / 100], 6.0f) << "95th percentile, degrees";
}

TEST(Simplify, AMeshUnderTheTargetKeepsItsTriangles) {
  Mesh cube = glass::make_cube();
  cube.vertices.push_back(cube.vertices[0]);  // unused: dropped
  const glass::SimplifyResult r = glass::simplify(cube, 100, {.normals = glass::SimplifyNormals::keep});
  EXPECT_EQ(r.mesh.indices.size(), 36u);
  EXPECT_EQ(r.mesh.vertices.size(), 24u);
  EXPECT_EQ(r.report.relative_error, 0.0f);
  const glass::SimplifyResult empty = glass::simplify(Mesh{}, 10);
  EXPECT_TRUE(empty.mesh.indices.empty() && empty.mesh.vertices.empty());
}

TEST(Simplify, MendsAFlippedTriangleByAnEdgeSwap) {
  // A unit square in the y = 0 plane, facing +y, split along p0–p2; p3 pulled across that
  // diagonal, so (p0, p2, p3) faces down. Seen from above, (x, −z) is counter-clockwise.
  const auto at = [](float x, float w) { return MeshVertex{vec3(x, 0, -w), vec3(0, 1, 0), glm::vec2(x, w), glm::vec4(0)}; };
  Mesh m;
  m.vertices = {at(0, 0), at(1, 0), at(1, 1), at(0.8f, 0.2f)};
  m.indices = {0, 1, 2, 0, 2, 3};
  // Under the target, meshoptimizer changes nothing; the repair swaps the diagonal to p1–p3.
  const glass::SimplifyResult r = glass::simplify(m, 10, {.normals = glass::SimplifyNormals::keep});
  EXPECT_EQ(r.report.flipped_before_repair, 1u);
  EXPECT_EQ(r.report.flips_repaired, 1u);
  EXPECT_EQ(r.report.flipped_after, 0u);
  ASSERT_EQ(r.mesh.indices.size(), 6u);
  for (std::size_t t = 0; t < 6; t += 3) {
    const vec3 a = r.mesh.vertices[r.mesh.indices[t]].position, b = r.mesh.vertices[r.mesh.indices[t + 1]].position,
               c = r.mesh.vertices[r.mesh.indices[t + 2]].position;
    EXPECT_GT(glm::cross(b - a, c - a).y, 0.0f) << "triangle " << t / 3 << " faces up";
  }
  // Without the repair the flip stays, and is counted.
  const glass::SimplifyResult kept = glass::simplify(m, 10, {.repair_flips = false});
  EXPECT_EQ(kept.report.flipped_after, 1u);
  EXPECT_EQ(kept.report.flips_repaired, 0u);
  EXPECT_EQ(kept.mesh.indices, m.indices);
}

TEST(Simplify, IsDeterministic) {
  const Mesh in = welded_torus();
  const glass::SimplifyResult a = glass::simplify(in, 700), b = glass::simplify(in, 700);
  ASSERT_EQ(a.mesh.indices, b.mesh.indices);
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  EXPECT_EQ(std::memcmp(a.mesh.vertices.data(), b.mesh.vertices.data(), a.mesh.vertices.size() * sizeof(MeshVertex)), 0);
}

TEST(RecomputeNormals, MatchesTheSphereAndSharesSeamNormals) {
  Mesh sphere = glass::make_uv_sphere(64, 32);
  const Mesh analytic = sphere;
  glass::recompute_normals(sphere);
  for (std::size_t v = 0; v < sphere.vertices.size(); ++v) {
    const float angle = glm::degrees(std::acos(std::min(1.0f, glm::dot(sphere.vertices[v].normal, analytic.vertices[v].normal))));
    EXPECT_LT(angle, 0.5f) << "vertex " << v;
  }
  // The seam column (i = 64) has column 0's positions: the same normal, bit for bit.
  for (int j = 0; j <= 32; ++j)
    EXPECT_EQ(sphere.vertices[std::size_t(j * 65 + 64)].normal, sphere.vertices[std::size_t(j * 65)].normal);
  // A vertex no face uses gets (0, 0, 1), never NaN.
  Mesh lonely = glass::make_quad();
  lonely.vertices.push_back({vec3(5), vec3(1, 0, 0), glm::vec2(0), glm::vec4(0)});
  glass::recompute_normals(lonely);
  EXPECT_EQ(lonely.vertices.back().normal, vec3(0, 0, 1));
  EXPECT_EQ(lonely.vertices[0].normal, vec3(0, 0, 1));  // the quad faces +z
}

using glass::testing::error_of;

TEST(Simplify, RefusesBadInputWithTheValues) {
  Mesh m = glass::make_quad();
  EXPECT_NE(error_of([&] { glass::simplify(m, 0); }).find("got 0"), std::string::npos);
  EXPECT_NE(error_of([&] { glass::simplify(m, 1, {.target_error = -1.0f}); }).find("-1"), std::string::npos);
  EXPECT_NE(error_of([&] { glass::simplify(m, 1, {.target_error = NAN}); }).find("nan"), std::string::npos);
  m.indices.push_back(0);
  EXPECT_NE(error_of([&] { glass::simplify(m, 1); }).find("threes, got 7"), std::string::npos);
  m.indices.push_back(1);
  m.indices.push_back(9);
  EXPECT_NE(error_of([&] { glass::simplify(m, 1); }).find("index 8 is 9, but there are 4 vertices"), std::string::npos);
  EXPECT_NE(error_of([&] { glass::recompute_normals(m); }).find("index 8 is 9"), std::string::npos);
}

}  // namespace
