// The depth test through glass::draw (rasterizer/pipeline/depth.hpp, draw.hpp): the nearer
// surface wins whatever the draw order, the compare ops, depth writes on and off, a
// target without a depth buffer, and the depth values written.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "glass.hpp"

namespace {

using glass::vec4;

// Vertices are clip positions; every fragment is one colour (a uniform), no varyings.
struct SolidShader {
  struct Varyings {};
  vec4 color;
  glass::VertexOut<Varyings> vertex(const vec4& clip) const { return {clip, {}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>&) const { return color; }
};

constexpr int kSize = 32;
const vec4 kRed(1, 0, 0, 1), kGreen(0, 1, 0, 1), kBlack(0, 0, 0, 1);
const std::vector<std::uint32_t> kTriangle{0, 1, 2};

// Two overlapping triangles in NDC with w = 1 at constant depth: A (red) at z = 0.3,
// B (green) at z = 0.6. Each covers pixels the other does not.
std::vector<vec4> triangle_a(float z = 0.3f) { return {{-0.9f, -0.9f, z, 1}, {0.5f, -0.9f, z, 1}, {-0.9f, 0.7f, z, 1}}; }
std::vector<vec4> triangle_b(float z = 0.6f) { return {{-0.5f, -0.6f, z, 1}, {0.9f, -0.3f, z, 1}, {0.2f, 0.9f, z, 1}}; }

glass::RenderTarget blank(glass::TargetOptions options = {}) {
  glass::RenderTarget t(kSize, kSize, options);
  t.clear(kBlack);
  return t;
}

void draw_a(glass::RenderTarget& t, const glass::DrawOptions& o = {}) { glass::draw(t, triangle_a(), kTriangle, SolidShader{kRed}, o); }
void draw_b(glass::RenderTarget& t, const glass::DrawOptions& o = {}) { glass::draw(t, triangle_b(), kTriangle, SolidShader{kGreen}, o); }

// Pixel counts by colour.
struct Census {
  int red = 0, green = 0, black = 0;
};
Census census(const glass::RenderTarget& t) {
  Census c;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const vec4 p = t.color(x, y);
      (p == kRed ? c.red : p == kGreen ? c.green : c.black)++;
    }
  return c;
}

// Pixels A covers, B covers (each drawn alone).
struct Masks {
  std::vector<bool> a, b;
  int overlap = 0;
};
Masks masks() {
  glass::RenderTarget ta = blank(), tb = blank();
  draw_a(ta);
  draw_b(tb);
  Masks m;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      m.a.push_back(ta.color(x, y) == kRed);
      m.b.push_back(tb.color(x, y) == kGreen);
      m.overlap += m.a.back() && m.b.back();
    }
  return m;
}

bool same_colors(const glass::RenderTarget& s, const glass::RenderTarget& t) { return s.image().pixels == t.image().pixels; }

TEST(Depth, NearerWinsWhateverTheOrder) {
  glass::RenderTarget ab = blank(), ba = blank();
  draw_a(ab), draw_b(ab);
  draw_b(ba), draw_a(ba);
  EXPECT_TRUE(same_colors(ab, ba));
  const Masks m = masks();
  ASSERT_GT(m.overlap, 20) << "the triangles should overlap";
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = std::size_t(y * kSize + x);
      const vec4 expected = m.a[i] ? kRed : m.b[i] ? kGreen : kBlack;  // A is nearer
      ASSERT_EQ(ab.color(x, y), expected) << "pixel (" << x << ", " << y << ")";
    }
}

// Vertices with a colour each, for two colours in one draw.
struct ColoredVertex {
  vec4 clip, color;
};
struct ColorShader {
  struct Varyings {
    vec4 color;
  };
  glass::VertexOut<Varyings> vertex(const ColoredVertex& v) const { return {v.clip, {v.color}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const { return f.varyings.color; }
};

TEST(Depth, NearerWinsWithinOneDraw) {
  // Both triangles in one index list, in either order; flat colours, so exact comparisons.
  std::vector<ColoredVertex> vertices;
  for (const vec4& v : triangle_a()) vertices.push_back({v, kRed});
  for (const vec4& v : triangle_b()) vertices.push_back({v, kGreen});
  glass::RenderTarget ab = blank(), ba = blank(), separate = blank();
  const glass::DrawOptions flat{.interpolation = glass::Interpolation::flat};
  glass::draw(ab, vertices, {0, 1, 2, 3, 4, 5}, ColorShader{}, flat);
  glass::draw(ba, vertices, {3, 4, 5, 0, 1, 2}, ColorShader{}, flat);
  draw_b(separate), draw_a(separate);
  EXPECT_TRUE(same_colors(ab, ba));
  EXPECT_TRUE(same_colors(ab, separate));
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) ASSERT_EQ(ab.depth(x, y), ba.depth(x, y)) << "pixel (" << x << ", " << y << ")";
}

TEST(Depth, GreaterLetsTheFartherWin) {
  const glass::DrawOptions greater{.depth_compare = glass::CompareOp::greater};
  glass::RenderTarget ab(kSize, kSize), ba(kSize, kSize);
  ab.clear(kBlack, 0.0f), ba.clear(kBlack, 0.0f);  // with greater, clear depth to the near end
  draw_a(ab, greater), draw_b(ab, greater);
  draw_b(ba, greater), draw_a(ba, greater);
  EXPECT_TRUE(same_colors(ab, ba));
  const Masks m = masks();
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = std::size_t(y * kSize + x);
      const vec4 expected = m.b[i] ? kGreen : m.a[i] ? kRed : kBlack;  // B is farther
      ASSERT_EQ(ab.color(x, y), expected) << "pixel (" << x << ", " << y << ")";
    }
}

TEST(Depth, AlwaysLetsTheLastWin) {
  const glass::DrawOptions always{.depth_compare = glass::CompareOp::always};
  glass::RenderTarget t = blank();
  draw_a(t, always), draw_b(t, always);  // B is farther, drawn last
  const Masks m = masks();
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = std::size_t(y * kSize + x);
      ASSERT_EQ(t.color(x, y), m.b[i] ? kGreen : m.a[i] ? kRed : kBlack) << "pixel (" << x << ", " << y << ")";
      // ...and its depth replaced the nearer one (to float rounding: see ConstantDepthTriangleWritesZOverW).
      ASSERT_FLOAT_EQ(t.depth(x, y), m.b[i] ? 0.6f : m.a[i] ? 0.3f : 1.0f) << "pixel (" << x << ", " << y << ")";
    }
}

TEST(Depth, NeverDrawsNothing) {
  glass::RenderTarget t = blank();
  draw_a(t, {.depth_compare = glass::CompareOp::never});
  EXPECT_EQ(census(t).black, kSize * kSize);
}

TEST(Depth, LessRejectsEqualDepthLessEqualAcceptsIt) {
  // The same triangle again, in another colour, at exactly the same depth.
  glass::RenderTarget less = blank(), less_equal = blank();
  draw_a(less), draw_a(less_equal);
  glass::draw(less, triangle_a(), kTriangle, SolidShader{kGreen});
  glass::draw(less_equal, triangle_a(), kTriangle, SolidShader{kGreen}, {.depth_compare = glass::CompareOp::less_equal});
  EXPECT_EQ(census(less).green, 0);
  EXPECT_GT(census(less_equal).green, 0);
  EXPECT_EQ(census(less_equal).red, 0);
}

TEST(Depth, NoDepthWriteLeavesTheDepthBufferUntouched) {
  glass::RenderTarget t = blank();
  t.clear(kBlack, 0.75f);
  draw_a(t, {.depth_write = false});
  EXPECT_GT(census(t).red, 50) << "the colour is still written";
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) ASSERT_EQ(t.depth(x, y), 0.75f) << "pixel (" << x << ", " << y << ")";
  // So a farther triangle drawn next is still tested against 0.75 and wins over A.
  draw_b(t);
  const Masks m = masks();
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = std::size_t(y * kSize + x);
      ASSERT_EQ(t.color(x, y), m.b[i] ? kGreen : m.a[i] ? kRed : kBlack) << "pixel (" << x << ", " << y << ")";
    }
}

TEST(Depth, DepthTestOffDrawsInOrderAndWritesNoDepth) {
  glass::RenderTarget t = blank();
  draw_a(t, {.depth_test = false}), draw_b(t, {.depth_test = false});
  const Masks m = masks();
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = std::size_t(y * kSize + x);
      ASSERT_EQ(t.color(x, y), m.b[i] ? kGreen : m.a[i] ? kRed : kBlack) << "pixel (" << x << ", " << y << ")";
      ASSERT_EQ(t.depth(x, y), 1.0f) << "as in GL, no depth test means no depth write";
    }
}

TEST(Depth, ColorOnlyTargetDrawsWithoutDepthTest) {
  glass::RenderTarget t = blank({.depth = false});
  ASSERT_FALSE(t.has_depth());
  draw_a(t), draw_b(t);  // the nearer first: without a depth buffer the last wins
  const Masks m = masks();
  ASSERT_GT(m.overlap, 20);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = std::size_t(y * kSize + x);
      ASSERT_EQ(t.color(x, y), m.b[i] ? kGreen : m.a[i] ? kRed : kBlack) << "pixel (" << x << ", " << y << ")";
    }
}

TEST(Depth, ConstantDepthTriangleWritesZOverW) {
  // z/w = 0.375 at every vertex, with w = 1, 2 and 4: every covered pixel gets exactly
  // 0.375 (interpolation is z0 + λ1 (z1 − z0) + λ2 (z2 − z0), exact for a constant).
  const std::vector<vec4> vertices{{-0.9f, -0.9f, 0.375f, 1}, {1.8f, -1.8f, 0.75f, 2}, {0, 3.6f, 1.5f, 4}};
  glass::RenderTarget t = blank();
  glass::draw(t, vertices, kTriangle, SolidShader{kRed});
  int pixels = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (t.color(x, y) != kRed) {
        ASSERT_EQ(t.depth(x, y), 1.0f);
        continue;
      }
      ++pixels;
      ASSERT_EQ(t.depth(x, y), 0.375f) << "pixel (" << x << ", " << y << ")";
    }
  EXPECT_GT(pixels, 100);
}

TEST(Depth, SlopedTriangleWritesThePlanesZOverW) {
  // A plane in perspective: z/w is affine in window coordinates, so the depth at a pixel
  // centre is the screen-space barycentric blend of the vertices' z/w. Vertices at window
  // positions on the 1/256 grid (NDC exact on a 32-pixel target), varied w.
  struct V {
    double px, py, depth, w;
  };
  const V v[3] = {{2.5, 3.25, 0.1, 1}, {30.75, 8.5, 0.9, 3}, {12, 29.5, 0.5, 0.5}};
  std::vector<vec4> vertices;
  for (const V& p : v) {
    const double ndc_x = 2 * p.px / kSize - 1, ndc_y = 1 - 2 * p.py / kSize;
    vertices.push_back(vec4(float(ndc_x * p.w), float(ndc_y * p.w), float(p.depth * p.w), float(p.w)));
  }
  glass::RenderTarget t = blank();
  glass::draw(t, vertices, kTriangle, SolidShader{kRed});
  const double area = (v[1].px - v[0].px) * (v[2].py - v[0].py) - (v[2].px - v[0].px) * (v[1].py - v[0].py);
  int pixels = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (t.color(x, y) != kRed) continue;
      ++pixels;
      const double cx = x + 0.5, cy = y + 0.5;
      const double l1 = ((cx - v[0].px) * (v[2].py - v[0].py) - (v[2].px - v[0].px) * (cy - v[0].py)) / area;
      const double l2 = ((v[1].px - v[0].px) * (cy - v[0].py) - (cx - v[0].px) * (v[1].py - v[0].py)) / area;
      const double expected = (1 - l1 - l2) * v[0].depth + l1 * v[1].depth + l2 * v[2].depth;
      ASSERT_NEAR(t.depth(x, y), expected, 1e-6) << "pixel (" << x << ", " << y << ")";
    }
  EXPECT_GT(pixels, 200);
}

}  // namespace
