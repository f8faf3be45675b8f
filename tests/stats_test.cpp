// DrawStats (rasterizer/pipeline/stats.hpp), counted by glass::draw: exact counts for small
// hand-built cases, one per way a triangle or a fragment can leave the pipeline; and the
// errors draw() throws for a bad index list, before touching the target.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "glass.hpp"

namespace {

using glass::DrawStats;
using glass::vec4;

// Vertices are clip positions. Fragments are white, or discarded where pixel.x is even.
struct WhiteShader {
  struct Varyings {};
  bool discard_even_columns = false;
  glass::VertexOut<Varyings> vertex(const vec4& clip) const { return {clip, {}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
    if (discard_even_columns && f.pixel.x % 2 == 0) return std::nullopt;
    return vec4(1);
  }
};

constexpr int kSize = 16;
const vec4 kClear(0, 0, 0, 1);

glass::RenderTarget blank() {
  glass::RenderTarget t(kSize, kSize);
  t.clear(kClear);
  return t;
}

// The square [4, 12) × [4, 12) in window pixels (NDC ±0.5 on a 16×16 target): 64 pixel
// centres, none on an edge. Counter-clockwise.
const std::vector<vec4> kSquare{{-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0.5f, 0.5f, 0.5f, 1}, {-0.5f, 0.5f, 0.5f, 1}};
const std::vector<std::uint32_t> kSquareIndices{0, 1, 2, 0, 2, 3};

bool untouched(const glass::RenderTarget& t) {
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if (t.color(x, y) != kClear || t.depth(x, y) != 1.0f) return false;
  return true;
}

TEST(Stats, SquareOfSixtyFourPixels) {
  glass::RenderTarget t = blank();
  const DrawStats s = glass::draw(t, kSquare, kSquareIndices, WhiteShader{});
  DrawStats expected;
  expected.vertices_shaded = 4;
  expected.triangles_in = 2;
  expected.triangles_rasterized = 2;
  expected.fragments_generated = 64;
  expected.fragments_depth_passed = 64;
  expected.fragments_shaded = 64;
  EXPECT_EQ(s, expected);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const bool inside = x >= 4 && x < 12 && y >= 4 && y < 12;
      ASSERT_EQ(t.color(x, y), inside ? vec4(1) : kClear) << "pixel (" << x << ", " << y << ")";
    }
}

TEST(Stats, BackFacingTriangleIsCulled) {
  glass::RenderTarget t = blank();
  const DrawStats s = glass::draw(t, kSquare, {0, 2, 1}, WhiteShader{}, {.cull = glass::Cull::back});
  DrawStats expected;
  expected.vertices_shaded = 4;
  expected.triangles_in = 1;
  expected.triangles_culled = 1;
  EXPECT_EQ(s, expected);
  EXPECT_TRUE(untouched(t));
}

TEST(Stats, FrontFacingTriangleIsNotCulled) {
  glass::RenderTarget t = blank();
  const DrawStats s = glass::draw(t, kSquare, {0, 1, 2}, WhiteShader{}, {.cull = glass::Cull::back});
  EXPECT_EQ(s.triangles_culled, 0u);
  EXPECT_EQ(s.triangles_rasterized, 1u);
}

TEST(Stats, NearPlaneCutMakesAQuadOfTwoTriangles) {
  // A is in front of the near plane (z = -0.5), B and C behind it (z = 0.5): the cut
  // points are the midpoints of AB and CA (t = 1/2, exact), and the clipper's fan
  // [AB, B, C], [AB, C, CA] covers exactly what the same quad drawn as a mesh covers.
  const std::vector<vec4> triangle{{-0.5f, -0.5f, -0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {-0.5f, 0.5f, 0.5f, 1}};
  glass::RenderTarget clipped = blank();
  const DrawStats s = glass::draw(clipped, triangle, {0, 1, 2}, WhiteShader{});
  const std::vector<vec4> quad{{0, -0.5f, 0, 1}, {0.5f, -0.5f, 0.5f, 1}, {-0.5f, 0.5f, 0.5f, 1}, {-0.5f, 0, 0, 1}};
  glass::RenderTarget reference = blank();
  const DrawStats r = glass::draw(reference, quad, {0, 1, 2, 0, 2, 3}, WhiteShader{});
  ASSERT_GT(r.fragments_generated, 20u);

  DrawStats expected;
  expected.vertices_shaded = 3;
  expected.triangles_in = 1;
  expected.triangles_clipped = 1;
  expected.triangles_rasterized = 2;
  expected.fragments_generated = expected.fragments_depth_passed = expected.fragments_shaded = r.fragments_generated;
  EXPECT_EQ(s, expected);
  EXPECT_EQ(clipped.image().pixels, reference.image().pixels);
}

TEST(Stats, TriangleBehindTheNearPlaneIsOutside) {
  glass::RenderTarget t = blank();
  const std::vector<vec4> behind{{-0.5f, -0.5f, -0.5f, 1}, {0.5f, -0.5f, -0.1f, 1}, {0, 0.5f, -2, 1}};
  const DrawStats s = glass::draw(t, behind, {0, 1, 2}, WhiteShader{});
  DrawStats expected;
  expected.vertices_shaded = 3;
  expected.triangles_in = 1;
  expected.triangles_outside = 1;
  EXPECT_EQ(s, expected);
  EXPECT_TRUE(untouched(t));
}

TEST(Stats, NonFiniteVertexDropsTheTriangle) {
  for (const float bad : {NAN, INFINITY, -INFINITY}) {
    for (int component = 0; component < 4; ++component) {
      SCOPED_TRACE("value " + std::to_string(bad) + " in component " + std::to_string(component));
      std::vector<vec4> vertices = kSquare;
      vertices[2][component] = bad;  // vertex 2 is in both triangles of the square
      glass::RenderTarget t = blank();
      const DrawStats s = glass::draw(t, vertices, kSquareIndices, WhiteShader{});
      DrawStats expected;
      expected.vertices_shaded = 4;
      expected.triangles_in = 2;
      expected.triangles_nonfinite = 2;
      EXPECT_EQ(s, expected);
      EXPECT_TRUE(untouched(t));
    }
  }
}

TEST(Stats, ZeroAreaTriangleIsDropped) {
  glass::RenderTarget t = blank();
  const std::vector<vec4> line{{-0.5f, -0.5f, 0.5f, 1}, {0, 0, 0.5f, 1}, {0.5f, 0.5f, 0.5f, 1}};
  const DrawStats s = glass::draw(t, line, {0, 1, 2}, WhiteShader{});
  DrawStats expected;
  expected.vertices_shaded = 3;
  expected.triangles_in = 1;
  expected.triangles_zero_area = 1;
  EXPECT_EQ(s, expected);
  EXPECT_TRUE(untouched(t));
}

TEST(Stats, DiscardedFragmentsLeaveColourAndDepthAlone) {
  glass::RenderTarget t = blank();
  const DrawStats s = glass::draw(t, kSquare, kSquareIndices, WhiteShader{.discard_even_columns = true});
  DrawStats expected;
  expected.vertices_shaded = 4;
  expected.triangles_in = 2;
  expected.triangles_rasterized = 2;
  expected.fragments_generated = 64;
  expected.fragments_depth_passed = 64;
  expected.fragments_shaded = 64;
  expected.fragments_discarded = 32;  // columns 4, 6, 8, 10 of 8 rows
  EXPECT_EQ(s, expected);
  for (int y = 4; y < 12; ++y)
    for (int x = 4; x < 12; ++x) {
      SCOPED_TRACE("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")");
      if (x % 2 == 0) {
        EXPECT_EQ(t.color(x, y), kClear);
        EXPECT_EQ(t.depth(x, y), 1.0f);
      } else {
        EXPECT_EQ(t.color(x, y), vec4(1));
        EXPECT_FLOAT_EQ(t.depth(x, y), 0.5f);
      }
    }
}

TEST(Stats, SecondIdenticalDrawFailsTheDepthTest) {
  glass::RenderTarget t = blank();
  glass::draw(t, kSquare, kSquareIndices, WhiteShader{});
  const DrawStats s = glass::draw(t, kSquare, kSquareIndices, WhiteShader{}, {.depth_compare = glass::CompareOp::less});
  DrawStats expected;
  expected.vertices_shaded = 4;
  expected.triangles_in = 2;
  expected.triangles_rasterized = 2;
  expected.fragments_generated = 64;  // covered, then rejected before shading
  EXPECT_EQ(s, expected);
}

TEST(Stats, SumIsFieldByField) {
  glass::RenderTarget t = blank();
  DrawStats total = glass::draw(t, kSquare, kSquareIndices, WhiteShader{.discard_even_columns = true});
  total += glass::draw(t, kSquare, {0, 2, 1}, WhiteShader{}, {.cull = glass::Cull::back});
  DrawStats expected;
  expected.vertices_shaded = 8;
  expected.triangles_in = 3;
  expected.triangles_culled = 1;
  expected.triangles_rasterized = 2;
  expected.fragments_generated = 64;
  expected.fragments_depth_passed = 64;
  expected.fragments_shaded = 64;
  expected.fragments_discarded = 32;
  EXPECT_EQ(total, expected);
}

// draw() throws glass::Error, leaving `t` as it was; returns the message.
std::string draw_error(glass::RenderTarget& t, const std::vector<std::uint32_t>& indices) {
  try {
    glass::draw(t, kSquare, indices, WhiteShader{});
  } catch (const glass::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "draw did not throw";
  return "";
}

TEST(Stats, IndexOutOfRangeThrowsNamingTheIndex) {
  // 4 is one past the last vertex. The first triangle is fine; nothing is drawn all the same.
  for (const std::uint32_t bad : {4u, 7u, 0xFFFFFFFFu}) {
    SCOPED_TRACE("index " + std::to_string(bad));
    glass::RenderTarget t = blank();
    const std::string message = draw_error(t, {0, 1, 2, 0, 2, bad});
    EXPECT_NE(message.find("index " + std::to_string(bad)), std::string::npos) << message;
    EXPECT_NE(message.find("position 5"), std::string::npos) << message;
    EXPECT_NE(message.find("4 vertices"), std::string::npos) << message;
    EXPECT_TRUE(untouched(t));
  }
}

TEST(Stats, IndexCountNotAMultipleOfThreeThrows) {
  glass::RenderTarget t = blank();
  const std::string message = draw_error(t, {0, 1, 2, 3});
  EXPECT_NE(message.find("4 indices"), std::string::npos) << message;
  EXPECT_TRUE(untouched(t));
}

}  // namespace
