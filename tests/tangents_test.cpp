// rasterizer/geometry/tangents: the lecture's tangent frames (tangents.hpp), step by step, then
// whole meshes, mirrored uv islands, every degenerate case, and determinism.
#include <geometry/tangents.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "test_util.hpp"

namespace {

using glass::Mesh;
using glass::MeshVertex;
using glass::TangentReport;
using glass::vec2;
using glass::vec3;
using glass::vec4;

bool finite(vec4 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

using glass::testing::well_formed_frames;

// Appends a triangle with its own three vertices.
void add_triangle(Mesh& m, const vec3 (&p)[3], const vec2 (&uv)[3], const vec3 (&n)[3]) {
  for (int k = 0; k < 3; ++k) {
    m.indices.push_back(std::uint32_t(m.vertices.size()));
    m.vertices.push_back({p[k], n[k], uv[k], vec4(0)});
  }
}
void add_triangle(Mesh& m, const vec3 (&p)[3], const vec2 (&uv)[3], vec3 n = vec3(0, 0, 1)) {
  add_triangle(m, p, uv, {n, n, n});
}

void expect_counts(const TangentReport& r, std::size_t degenerate, std::size_t fallback, std::size_t split) {
  EXPECT_EQ(r.degenerate_triangles, degenerate);
  EXPECT_EQ(r.fallback_vertices, fallback);
  EXPECT_EQ(r.split_vertices, split);
}

// --- Step 1 ---------------------------------------------------------------------------------

// p = (0,0,0), (2,0,0), (0,3,0); uv = (0,0), (1,0), (0,1). Δp1 = (2,0,0), Δp2 = (0,3,0),
// Δuv1 = (1,0), Δuv2 = (0,1): det = 1·1 − 0·0 = 1, T = (1·Δp1 − 0·Δp2)/1 = (2,0,0),
// B = (0·Δp1 − 1·Δp2)/−1 = (0,3,0).
TEST(TriangleTangents, RightTriangleByHand) {
  const glass::TriangleTangents r =
      glass::triangle_tangents({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0}, {1, 0}, {0, 1});
  EXPECT_FALSE(r.degenerate);
  EXPECT_EQ(r.tangent, vec3(2, 0, 0));
  EXPECT_EQ(r.bitangent, vec3(0, 3, 0));
}

// The same triangle, uvs (0.5,0.5), (0.5,0.25), (1,0.5) (u and v swapped and halved, and
// offset): Δuv1 = (0,−0.25), Δuv2 = (0.5,0); det = 0·0 − (−0.25)(0.5) = 0.125;
// T = (0·Δp1 + 0.25·Δp2)/0.125 = 2Δp2 = (0,6,0); B = (0.5·Δp1 − 0·Δp2)/−0.125 = −4Δp1 = (−8,0,0).
TEST(TriangleTangents, RotatedUvsByHand) {
  const glass::TriangleTangents r =
      glass::triangle_tangents({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0.5f, 0.5f}, {0.5f, 0.25f}, {1, 0.5f});
  EXPECT_FALSE(r.degenerate);
  EXPECT_EQ(r.tangent, vec3(0, 6, 0));
  EXPECT_EQ(r.bitangent, vec3(-8, 0, 0));
}

// --- Step 3 and the fallback frame ----------------------------------------------------------

TEST(Orthonormalize, RandomInputsGiveOrthonormalFrames) {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<float> x(-1.0f, 1.0f);
  const auto random_vec3 = [&] {  // drawn one call at a time, last first (GCC's order), so a seed names the
    vec3 v(0);                     // same vectors under GCC and clang
    for (int k = 2; k >= 0; --k) v[k] = x(rng);
    return v;
  };
  int frames = 0;
  for (int i = 0; i < 10000; ++i) {
    const vec3 n = random_vec3(), t = random_vec3(), b = random_vec3();
    const std::optional<vec4> f = glass::orthonormalize(n, t, b);
    if (!f) continue;
    ++frames;
    const vec3 un = glm::normalize(n), ut(*f), ub = glass::bitangent(n, *f);
    ASSERT_NEAR(glm::length(ut), 1.0f, 1e-6f) << i;
    ASSERT_NEAR(glm::dot(ut, un), 0.0f, 1e-6f) << i;
    ASSERT_NEAR(glm::dot(ub, un), 0.0f, 1e-6f) << i;
    ASSERT_NEAR(glm::dot(ub, ut), 0.0f, 1e-6f) << i;
    ASSERT_NEAR(glm::length(ub), 1.0f, 1e-6f) << i;
    // w: the rebuilt B is on the side of the given b.
    ASSERT_EQ(f->w, glm::dot(glm::cross(un, ut), b) < 0 ? -1.0f : 1.0f) << i;
    // t keeps its direction within the plane: t' is the normalised projection.
    const vec3 proj = t - un * glm::dot(un, t);
    ASSERT_NEAR(glm::dot(ut, glm::normalize(proj)), 1.0f, 1e-5f) << i;
  }
  EXPECT_GT(frames, 9900);  // nearly all random tangents are usable
}

TEST(Orthonormalize, NearlyAlongTheNormalIsStillOrthogonal) {
  // Just above kTangentEpsilon: usable, and the second pass keeps it orthogonal.
  const vec3 n = glm::normalize(vec3(1, 2, 3));
  const vec3 side = glm::normalize(glm::cross(n, vec3(0, 0, 1)));
  const std::optional<vec4> f = glass::orthonormalize(n, n + 2e-3f * side, glm::cross(n, side));
  ASSERT_TRUE(f);
  EXPECT_NEAR(glm::dot(vec3(*f), n), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(vec3(*f)), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(vec3(*f), side), 1.0f, 1e-5f);
  // Just below: along the normal.
  EXPECT_FALSE(glass::orthonormalize(n, n + 5e-4f * side, side));
  EXPECT_FALSE(glass::orthonormalize(n, n, side));
  EXPECT_FALSE(glass::orthonormalize(n, vec3(0), side));
  EXPECT_FALSE(glass::orthonormalize(vec3(0), vec3(1, 0, 0), vec3(0, 1, 0)));
  EXPECT_FALSE(glass::orthonormalize(n, vec3(NAN, 0, 0), side));
}

TEST(OrthonormalTangentFromNormal, DuffFrameIsOrthonormalAndRightHanded) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> x(-1.0f, 1.0f);
  std::vector<vec3> normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -0.0f},
                               {1e-20f, 0, -1}, {0, 1e-8f, -1}};
  for (int i = 0; i < 10000; ++i) {
    vec3 n(0);
    for (int k = 2; k >= 0; --k) n[k] = x(rng);  // last first (GCC's order), as above
    normals.push_back(n);
  }
  for (const vec3 raw : normals) {
    const vec3 n = glass::unit_normal(raw), t = glass::orthonormal_tangent_from_normal(raw);
    ASSERT_TRUE(finite(vec4(t, 0))) << raw.x << " " << raw.y << " " << raw.z;
    ASSERT_NEAR(glm::length(t), 1.0f, 1e-6f);
    ASSERT_NEAR(glm::dot(t, n), 0.0f, 1e-6f);
  }
  EXPECT_EQ(glass::orthonormal_tangent_from_normal({0, 0, 1}), vec3(1, 0, 0));
  EXPECT_EQ(glass::orthonormal_tangent_from_normal({0, 0, 0}), vec3(1, 0, 0));  // (0, 0, 1) stands in
  EXPECT_EQ(glass::unit_normal({0, 0, 0}), vec3(0, 0, 1));
  EXPECT_EQ(glass::unit_normal({NAN, 0, 0}), vec3(0, 0, 1));
}

// --- Whole meshes ---------------------------------------------------------------------------

TEST(GenerateTangents, PlaneTangentsAlongPlusX) {
  Mesh m = glass::make_plane(3, 2, 2.0f);
  const std::size_t count = m.vertices.size();
  expect_counts(glass::generate_tangents(m), 0, 0, 0);
  EXPECT_EQ(m.vertices.size(), count);
  EXPECT_TRUE(well_formed_frames(m));
  for (const MeshVertex& v : m.vertices) {
    EXPECT_EQ(v.tangent, vec4(1, 0, 0, 1));  // +u is +x; right-handed (B = +v = −z)
    EXPECT_EQ(glass::bitangent(v.normal, v.tangent), vec3(0, 0, -1));
  }
}

TEST(GenerateTangents, CubeFacesTangentsAlongTheirRight) {
  Mesh m = glass::make_cube();
  expect_counts(glass::generate_tangents(m), 0, 0, 0);
  EXPECT_TRUE(well_formed_frames(m));
  // Each face's four vertices: T = dp/du, the face's "right", w = +1 (upright from outside).
  for (std::size_t f = 0; f < 6; ++f) {
    const MeshVertex& a = m.vertices[4 * f];
    const MeshVertex& b = m.vertices[4 * f + 1];  // uv (1, 0): a + 2·right
    const vec3 right = glm::normalize(b.position - a.position);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(m.vertices[4 * f + k].tangent, vec4(right, 1)) << f << " " << k;
  }
}

// u = longitude / 2π grows towards −x from −z, so +u at a vertex is the direction of growing
// longitude, (−cos 2πu, 0, sin 2πu) (pole vertices included: each sits at its segment's middle u).
TEST(GenerateTangents, UvSphereTangentsAlongPlusU) {
  for (const auto& [segments, rings] : {std::pair{32, 16}, {7, 5}, {3, 2}}) {
    SCOPED_TRACE(std::to_string(segments) + " x " + std::to_string(rings));
    Mesh m = glass::make_uv_sphere(segments, rings);
    const std::size_t count = m.vertices.size();
    // The two pole rows' last vertices are used by no triangle: they get the fallback frame.
    expect_counts(glass::generate_tangents(m), 0, 2, 0);
    EXPECT_EQ(m.vertices.size(), count);
    EXPECT_TRUE(well_formed_frames(m));
    // make_uv_sphere's u grows to the right seen from outside: not mirrored, so w = +1 all over.
    const float w = m.vertices[std::size_t(segments + 2)].tangent.w;
    EXPECT_EQ(w, 1.0f);
    for (int j = 0; j <= rings; ++j)
      for (int i = 0; i <= segments; ++i) {
        if ((j == 0 || j == rings) && i == segments) continue;  // unused
        const MeshVertex& v = m.vertices[std::size_t(j * (segments + 1) + i)];
        const double phi = 2 * 3.14159265358979323846 * v.uv.x;
        const vec3 expected(float(-std::cos(phi)), 0, float(std::sin(phi)));
        // Each triangle's T is a chord direction at most half a segment off +u (the seam columns
        // and the poles see one side only; the cells' diagonals unbalance the rest a little).
        const float min_cos = float(std::cos(3.14159265358979323846 / segments)) - 1e-4f;
        EXPECT_GT(glm::dot(vec3(v.tangent), expected), min_cos) << i << ", " << j;
        EXPECT_EQ(v.tangent.w, w) << i << ", " << j;  // one handedness all over
        // B is along +v, northwards (growing y), whatever w says (horizontal at the poles).
        if (j > 0 && j < rings) {
          EXPECT_GT(glass::bitangent(v.normal, v.tangent).y, 0.0f) << i << ", " << j;
        }
      }
  }
}

// Two unit quads in z = 0 sharing the edge x = 1: the left one u = x, the right one u = 2 − x
// (its uv island mirrored), v = y on both; the edge's two vertices (uv (1, 0) and (1, 1)) shared.
//   3 ---- 2 ---- 5      triangles (0 1 2) (0 2 3) left, (1 4 5) (1 5 2) right
//   |      |      |      vertex 1 = (1, 0): 1 left triangle, 2 right: the left corner moves
//   0 ---- 1 ---- 4      vertex 2 = (1, 1): 2 left triangles, 1 right: the right corner moves
Mesh mirrored_quads() {
  Mesh m;
  const vec3 p[6] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  const vec2 uv[6] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {0, 1}};
  for (int i = 0; i < 6; ++i) m.vertices.push_back({p[i], {0, 0, 1}, uv[i], vec4(0)});
  m.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
  return m;
}

TEST(GenerateTangents, MirroredQuadsSplitTheSharedEdge) {
  Mesh m = mirrored_quads();
  expect_counts(glass::generate_tangents(m), 0, 0, 2);
  ASSERT_EQ(m.vertices.size(), 8u);
  EXPECT_TRUE(well_formed_frames(m));
  // The copies come in vertex order: 6 copies vertex 1 (takes its left corner), 7 copies vertex 2
  // (takes its right corner).
  EXPECT_EQ(m.vertices[6].position, vec3(1, 0, 0));
  EXPECT_EQ(m.vertices[7].position, vec3(1, 1, 0));
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 6, 2, 0, 2, 3, 1, 4, 5, 1, 5, 7}));
  // No averaging across the edge: each side's tangents exactly its own +u, opposite w.
  for (std::size_t c = 0; c < m.indices.size(); ++c) {
    const vec4 expected = c < 6 ? vec4(1, 0, 0, 1) : vec4(-1, 0, 0, -1);
    EXPECT_EQ(m.vertices[m.indices[c]].tangent, expected) << "corner " << c;
    // Both sides agree on B (+v = +y): the mirror is in u only.
    EXPECT_EQ(glass::bitangent(m.vertices[m.indices[c]].normal, m.vertices[m.indices[c]].tangent), vec3(0, 1, 0));
  }
}

TEST(GenerateTangents, HandednessTieMovesTheMinusCorners) {
  // Vertex 0 in one right-handed and one mirrored triangle: a tie, so the mirrored one moves.
  Mesh m;
  const vec3 p[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (const vec3 q : p) m.vertices.push_back({q, {0, 0, 1}, vec2(q), vec4(0)});
  m.vertices.push_back({{-1, 0, 0}, {0, 0, 1}, {1, 0}, vec4(0)});  // mirrored: u grows along −x
  m.indices = {0, 1, 2, 0, 2, 3};
  expect_counts(glass::generate_tangents(m), 0, 0, 2);  // vertices 0 and 2 are in both
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 4, 5, 3}));
  EXPECT_EQ(m.vertices[0].tangent, vec4(1, 0, 0, 1));
  EXPECT_EQ(m.vertices[4].tangent, vec4(-1, 0, 0, -1));
  EXPECT_TRUE(well_formed_frames(m));
}

// --- Degenerate cases -----------------------------------------------------------------------

const vec3 right_triangle[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
const vec2 good_uv[3] = {{0, 0}, {1, 0}, {0, 1}};

void expect_fallback(const Mesh& m, std::size_t first, std::size_t count) {
  for (std::size_t i = first; i < first + count; ++i)
    EXPECT_EQ(m.vertices[i].tangent, vec4(glass::orthonormal_tangent_from_normal(m.vertices[i].normal), 1)) << i;
}

TEST(GenerateTangentsDegenerate, ZeroUvArea) {
  Mesh m;
  add_triangle(m, right_triangle, {{0, 0}, {0.5f, 0.5f}, {1, 1}});  // collinear uvs
  EXPECT_TRUE(glass::triangle_tangents(right_triangle[0], right_triangle[1], right_triangle[2], {0, 0}, {0.5f, 0.5f},
                                       {1, 1})
                  .degenerate);
  expect_counts(glass::generate_tangents(m), 1, 3, 0);
  EXPECT_TRUE(well_formed_frames(m));
  expect_fallback(m, 0, 3);
}

TEST(GenerateTangentsDegenerate, CoincidentUvs) {
  Mesh m;
  add_triangle(m, right_triangle, {{0.3f, 0.3f}, {0.3f, 0.3f}, {0.3f, 0.3f}});
  add_triangle(m, right_triangle, {{0.3f, 0.3f}, {0.3f, 0.3f}, {0.9f, 0.1f}});  // two of three
  expect_counts(glass::generate_tangents(m), 2, 6, 0);
  EXPECT_TRUE(well_formed_frames(m));
  expect_fallback(m, 0, 6);
}

TEST(GenerateTangentsDegenerate, Slivers) {
  Mesh m;
  add_triangle(m, right_triangle, {{0, 0}, {1, 0}, {0.5f, 1e-9f}});                    // uv sliver
  add_triangle(m, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, good_uv);                           // collinear positions
  add_triangle(m, {{0, 0, 0}, {1, 0, 0}, {0.5f, 1e-9f, 0}}, good_uv);                    // position sliver
  add_triangle(m, {{0, 0, 0}, {0, 0, 0}, {0, 1, 0}}, good_uv);                           // repeated position
  expect_counts(glass::generate_tangents(m), 4, 12, 0);
  EXPECT_TRUE(well_formed_frames(m));
  expect_fallback(m, 0, 12);
}

// The thresholds are relative: a tiny, well-shaped triangle (uv area 5e-13, an absolute epsilon
// would call it degenerate) is used, and its tangent is exact.
TEST(GenerateTangentsDegenerate, TinyButWellShapedIsNotDegenerate) {
  Mesh m;
  add_triangle(m, {{0, 0, 0}, {1e-6f, 0, 0}, {0, 1e-6f, 0}}, {{0.5f, 0.5f}, {0.5f + 1e-6f, 0.5f}, {0.5f, 0.5f + 1e-6f}});
  expect_counts(glass::generate_tangents(m), 0, 0, 0);
  EXPECT_TRUE(well_formed_frames(m));
  for (const MeshVertex& v : m.vertices) EXPECT_NEAR(glm::length(vec3(v.tangent) - vec3(1, 0, 0)), 0.0f, 1e-3f);
}

TEST(GenerateTangentsDegenerate, TangentAlongTheNormal) {
  Mesh m;
  add_triangle(m, right_triangle, good_uv, vec3(1, 0, 0));  // T = +x, and so are the normals
  expect_counts(glass::generate_tangents(m), 0, 3, 0);
  EXPECT_TRUE(well_formed_frames(m));
  expect_fallback(m, 0, 3);
  for (const MeshVertex& v : m.vertices) EXPECT_NEAR(glm::dot(vec3(v.tangent), vec3(1, 0, 0)), 0.0f, 1e-6f);
}

TEST(GenerateTangentsDegenerate, ZeroNormals) {
  Mesh m;
  add_triangle(m, right_triangle, good_uv, vec3(0));                             // all three zero
  add_triangle(m, right_triangle, good_uv, {vec3(0, 0, 1), vec3(0), vec3(0, 0, 1)});  // one of three
  expect_counts(glass::generate_tangents(m), 0, 4, 0);
  EXPECT_TRUE(well_formed_frames(m));
  for (std::size_t i : {0u, 1u, 2u, 4u}) EXPECT_EQ(m.vertices[i].tangent, vec4(1, 0, 0, 1)) << i;  // from (0, 0, 1)
  for (std::size_t i : {3u, 5u}) EXPECT_EQ(m.vertices[i].tangent, vec4(1, 0, 0, 1)) << i;  // its real T
}

TEST(GenerateTangentsDegenerate, CancellingTangents) {
  // Vertex 0 shared by two right-handed triangles whose +u point opposite ways in the same plane
  // (one rotated 180° in uv): the sums cancel to zero, so vertex 0 falls back.
  Mesh m;
  for (const vec3 q : {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(-1, 0, 0), vec3(0, -1, 0)})
    m.vertices.push_back({q, {0, 0, 1}, vec2(0), vec4(0)});
  m.vertices[1].uv = {1, 0};
  m.vertices[2].uv = {0, 1};
  m.vertices[3].uv = {1, 0};
  m.vertices[4].uv = {0, 1};
  m.indices = {0, 1, 2, 0, 3, 4};  // the second: u along −x, v along −y (rotated, not mirrored)
  expect_counts(glass::generate_tangents(m), 0, 1, 0);
  EXPECT_TRUE(well_formed_frames(m));
  expect_fallback(m, 0, 1);
  EXPECT_EQ(m.vertices[1].tangent, vec4(1, 0, 0, 1));
  EXPECT_EQ(m.vertices[3].tangent, vec4(-1, 0, 0, 1));
}

// Good triangles and every kind of bad one in one mesh, two bad ones sharing the good quad's
// vertices: a degenerate triangle contributes nothing, so the quad's frames are exactly +x.
Mesh mixed_mesh() {
  Mesh m = glass::make_quad();  // vertices 0..3, uv = xy/2 + 1/2: T = (2, 0, 0) per triangle
  add_triangle(m, right_triangle, {{0, 0}, {0.5f, 0.5f}, {1, 1}});        // zero uv area: 4..6
  add_triangle(m, right_triangle, {{0.3f, 0.3f}, {0.3f, 0.3f}, {0.3f, 0.3f}});  // coincident: 7..9
  add_triangle(m, right_triangle, {{0, 0}, {1, 0}, {0.5f, 1e-9f}});       // sliver: 10..12
  add_triangle(m, right_triangle, good_uv, vec3(1, 0, 0));               // T along N: 13..15
  add_triangle(m, right_triangle, good_uv, vec3(0));                     // zero normals: 16..18
  m.vertices.push_back({{5, 5, 0}, {0, 0, 1}, {0.5f, 0}, vec4(0)});      // 19
  for (std::uint32_t i : {0u, 1u, 19u}) m.indices.push_back(i);            // uvs of 0, 1, 19 collinear
  for (std::uint32_t i : {2u, 2u, 3u}) m.indices.push_back(i);             // a repeated vertex
  m.vertices.push_back({{7, 7, 7}, {0, 1, 0}, {0, 0}, vec4(0)});           // 20: no triangle
  return m;
}

TEST(GenerateTangentsDegenerate, MixedWithGoodTriangles) {
  Mesh m = mixed_mesh();
  // Degenerate: zero area, coincident, sliver, the 0-1-19 and 2-2-3 triangles = 5.
  // Fallback: 4..9, 10..12, 13..15, 16..18 (15), 19 (only in a degenerate triangle), 20 (unused) = 17.
  expect_counts(glass::generate_tangents(m), 5, 17, 0);
  EXPECT_EQ(m.vertices.size(), 21u);
  EXPECT_TRUE(well_formed_frames(m));
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(m.vertices[i].tangent, vec4(1, 0, 0, 1)) << i;
  expect_fallback(m, 4, 17);
}

TEST(GenerateTangents, BadIndicesThrowNamingTheValues) {
  Mesh m = glass::make_quad();
  m.indices.push_back(0);
  try {
    glass::generate_tangents(m);
    ADD_FAILURE() << "no error";
  } catch (const glass::Error& e) {
    EXPECT_NE(std::string(e.what()).find("got 7"), std::string::npos) << e.what();
  }
  m.indices.push_back(1);
  m.indices.push_back(4);
  try {
    glass::generate_tangents(m);
    ADD_FAILURE() << "no error";
  } catch (const glass::Error& e) {
    EXPECT_NE(std::string(e.what()).find("index 8 is 4, but the mesh has 4 vertices"), std::string::npos) << e.what();
  }
}

// --- Determinism ----------------------------------------------------------------------------

bool same_bits(const Mesh& a, const Mesh& b) {
  return a.indices == b.indices && a.vertices.size() == b.vertices.size() &&
         std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(MeshVertex)) == 0;
}

TEST(GenerateTangents, DeterministicBitForBit) {
  for (Mesh (*make)() : {+[] { return glass::make_uv_sphere(32, 16); }, +[] { return glass::make_torus(); },
                         +[] { return mixed_mesh(); }, +[] { return mirrored_quads(); }}) {
    Mesh a = make(), b = make();
    const TangentReport ra = glass::generate_tangents(a), rb = glass::generate_tangents(b);
    EXPECT_TRUE(same_bits(a, b));
    EXPECT_EQ(ra.degenerate_triangles, rb.degenerate_triangles);
    EXPECT_EQ(ra.fallback_vertices, rb.fallback_vertices);
    EXPECT_EQ(ra.split_vertices, rb.split_vertices);
    EXPECT_TRUE(well_formed_frames(a));
    // Running it again on its own output changes nothing (the split already happened).
    Mesh again = a;
    const TangentReport r2 = glass::generate_tangents(again);
    EXPECT_EQ(r2.split_vertices, 0u);
    EXPECT_TRUE(same_bits(a, again));
  }
}

}  // namespace
