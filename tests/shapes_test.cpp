// rasterizer/geometry/shapes: the procedural meshes' promises (shapes.hpp), shape by shape.
#include <cmath>
#include <string>

#include "test_util.hpp"

namespace {

using glass::Mesh;
using glass::vec2;
using glass::vec3;

// What every shape promises: indices in range and in threes, finite unit normals, uvs in
// [0, 1]², no degenerate triangle, and each triangle counter-clockwise seen from outside
// (its geometric normal on the same side as all three vertex normals).
::testing::AssertionResult well_formed(const Mesh& m, bool check_uv_range = true) {
  if (m.indices.empty() || m.indices.size() % 3) return ::testing::AssertionFailure() << m.indices.size() << " indices";
  for (std::size_t i = 0; i < m.indices.size(); ++i)
    if (m.indices[i] >= m.vertices.size())
      return ::testing::AssertionFailure() << "index " << i << " = " << m.indices[i] << " >= " << m.vertices.size();
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const glass::MeshVertex& v = m.vertices[i];
    for (float x : {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.uv.x, v.uv.y})
      if (!std::isfinite(x)) return ::testing::AssertionFailure() << "vertex " << i << " not finite";
    if (std::abs(glm::length(v.normal) - 1.0f) > 1e-6f)
      return ::testing::AssertionFailure() << "vertex " << i << " normal length " << glm::length(v.normal);
    if (check_uv_range && (v.uv.x < 0 || v.uv.x > 1 || v.uv.y < 0 || v.uv.y > 1))
      return ::testing::AssertionFailure() << "vertex " << i << " uv " << v.uv.x << ", " << v.uv.y;
  }
  for (std::size_t t = 0; t < m.indices.size() / 3; ++t) {
    const glass::MeshVertex* v[3] = {&m.vertices[m.indices[3 * t]], &m.vertices[m.indices[3 * t + 1]],
                                     &m.vertices[m.indices[3 * t + 2]]};
    const vec3 c = glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
    const float scale = glm::length(v[1]->position - v[0]->position) * glm::length(v[2]->position - v[0]->position);
    if (!(glm::length(c) > 1e-6f * scale)) return ::testing::AssertionFailure() << "triangle " << t << " degenerate";
    for (int k = 0; k < 3; ++k)
      if (!(glm::dot(c, v[k]->normal) > 0))
        return ::testing::AssertionFailure() << "triangle " << t << " wound clockwise against vertex " << k;
  }
  return ::testing::AssertionSuccess();
}

std::string error_of(void (*make)()) {
  try {
    make();
  } catch (const glass::Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Shapes, CubeHas24VerticesAnd12OutwardTriangles) {
  for (float h : {1.0f, 0.25f}) {
    const Mesh m = glass::make_cube(h);
    EXPECT_EQ(m.vertices.size(), 24u);
    EXPECT_EQ(m.indices.size(), 36u);
    EXPECT_TRUE(well_formed(m));
    for (const glass::MeshVertex& v : m.vertices) {
      EXPECT_EQ(std::max({std::abs(v.position.x), std::abs(v.position.y), std::abs(v.position.z)}), h);
      EXPECT_EQ(glm::dot(v.position, v.normal), h);  // on the face its normal says
    }
  }
}

TEST(Shapes, QuadFacesPlusZ) {
  const Mesh m = glass::make_quad();
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.indices.size(), 6u);
  EXPECT_TRUE(well_formed(m));
  for (const glass::MeshVertex& v : m.vertices) {
    EXPECT_EQ(v.normal, vec3(0, 0, 1));
    EXPECT_EQ(v.position.z, 0.0f);
    EXPECT_EQ(vec2(v.position) * 0.5f + 0.5f, v.uv);  // uv [0, 1]² over [-1, 1]²
  }
}

TEST(Shapes, UvSphereAtSeveralResolutions) {
  for (const auto& [segments, rings, radius] : {std::tuple{3, 2, 1.0f}, {4, 3, 2.5f}, {32, 16, 1.0f}, {7, 5, 0.1f}}) {
    SCOPED_TRACE(std::to_string(segments) + " x " + std::to_string(rings));
    const Mesh m = glass::make_uv_sphere(segments, rings, radius);
    EXPECT_EQ(m.vertices.size(), std::size_t((segments + 1) * (rings + 1)));
    EXPECT_EQ(m.indices.size(), std::size_t(3 * 2 * segments * (rings - 1)));  // caps: one triangle a segment
    EXPECT_TRUE(well_formed(m, false));  // uv range: its own test below
    for (const glass::MeshVertex& v : m.vertices) {
      EXPECT_NEAR(glm::length(v.position), radius, 1e-6f * radius);
      EXPECT_NEAR(glm::length(v.normal - v.position / radius), 0.0f, 1e-6f);
    }
    const int columns = segments + 1;  // clang 14 cannot capture a structured binding
    const auto at = [&](int i, int j) { return m.vertices[std::size_t(j * columns + i)]; };
    for (int j = 0; j <= rings; ++j) {  // the seam: u = 0 and u = 1 columns at the same places, exactly
      EXPECT_EQ(at(0, j).position, at(segments, j).position) << j;  // bit for bit: same angle
      if (j > 0 && j < rings) {
        EXPECT_EQ(at(0, j).uv.x, 0.0f);
        EXPECT_EQ(at(segments, j).uv.x, 1.0f);
      }
    }
    for (int i = 0; i <= segments; ++i) {  // the poles: normals exactly along ±y
      EXPECT_EQ(at(i, 0).normal, vec3(0, -1, 0));
      EXPECT_EQ(at(i, rings).normal, vec3(0, 1, 0));
      EXPECT_EQ(at(i, 0).uv.y, 0.0f);
      EXPECT_EQ(at(i, rings).uv.y, 1.0f);
    }
  }
}

// Each pole row has segments + 1 vertices like every row, but only the first `segments` are
// used; the last one's u, (segments + 0.5) / segments, lies outside [0, 1].
TEST(Shapes, UvSphereUvsAreInTheUnitSquare) {
  for (const auto& [segments, rings] : {std::pair{3, 2}, {32, 16}}) {
    SCOPED_TRACE(std::to_string(segments) + " x " + std::to_string(rings));
    EXPECT_TRUE(well_formed(glass::make_uv_sphere(segments, rings)));
  }
}

TEST(Shapes, PlaneGridFacesPlusY) {
  for (const auto& [nx, nz] : {std::pair{1, 1}, {3, 2}, {8, 8}}) {
    const Mesh m = glass::make_plane(nx, nz, 2.0f);
    EXPECT_EQ(m.vertices.size(), std::size_t((nx + 1) * (nz + 1)));
    EXPECT_EQ(m.indices.size(), std::size_t(6 * nx * nz));
    EXPECT_TRUE(well_formed(m));
    for (const glass::MeshVertex& v : m.vertices) {
      EXPECT_EQ(v.normal, vec3(0, 1, 0));
      EXPECT_EQ(v.position.y, 0.0f);
      EXPECT_LE(std::max(std::abs(v.position.x), std::abs(v.position.z)), 2.0f);
    }
  }
}

TEST(Shapes, TorusNormalsPointAwayFromTheTubeCentre) {
  for (const auto& [segments, sides] : {std::pair{3, 3}, {48, 24}, {5, 7}}) {
    const float major = 1.0f, minor = 0.35f;
    const Mesh m = glass::make_torus(major, minor, segments, sides);
    EXPECT_EQ(m.vertices.size(), std::size_t((segments + 1) * (sides + 1)));
    EXPECT_EQ(m.indices.size(), std::size_t(6 * segments * sides));
    EXPECT_TRUE(well_formed(m));
    for (const glass::MeshVertex& v : m.vertices) {
      const vec3 centre = glm::normalize(vec3(v.position.x, 0, v.position.z)) * major;  // on the centre circle
      EXPECT_NEAR(glm::length(v.position - centre), minor, 1e-6f);
      EXPECT_NEAR(glm::length(v.normal - (v.position - centre) / minor), 0.0f, 1e-5f);
    }
  }
}

TEST(ShapesErrors, BadParametersThrowNamingTheValues) {
  EXPECT_NE(error_of([] { glass::make_uv_sphere(2, 5, 1.0f); }).find("got 2, 5"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_uv_sphere(3, 1, 1.0f); }).find("got 3, 1"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_uv_sphere(3, 2, 0.0f); }).find("0.000000"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_uv_sphere(3, 2, -1.0f); }).find("-1.000000"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_plane(0, 4, 1.0f); }).find("got 0 x 4"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_torus(1.0f, 0.35f, 2, 24); }).find("segments 2, sides 24"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_torus(1.0f, 0.35f, 48, 1); }).find("segments 48, sides 1"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_torus(0.0f, 0.35f); }).find("major 0.000000"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_torus(1.0f, -0.1f); }).find("minor -0.100000"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_plane(1, 1, 0.0f); }).find("half_extent 0.000000"), std::string::npos);
  EXPECT_NE(error_of([] { glass::make_cube(-2.0f); }).find("-2.000000"), std::string::npos);
}

}  // namespace
