// rasterizer/pipeline/draw: the stages together. Triangles through the eye plane, the
// viewport and the scissor rectangle.
#include <random>

#include "test_util.hpp"

namespace {

using glass::vec2;
using glass::vec3;
using glass::vec4;

// Positions in world space; the fragment writes the triangle's colour.
struct SolidShader {
  struct Varyings {};
  glm::mat4 view_projection;
  vec4 color{1, 1, 1, 1};
  glass::VertexOut<Varyings> vertex(const vec3& p) const { return {view_projection * vec4(p, 1.0f), {}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>&) const { return color; }
};

// Clip-space positions given directly.
struct ClipShader {
  struct Varyings {};
  glass::VertexOut<Varyings> vertex(const vec4& p) const { return {p, {}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>&) const { return vec4(1, 1, 1, 1); }
};

bool covered(const glass::RenderTarget& t, int x, int y) { return t.color(x, y).r > 0.5f; }

// Where the ray through pixel centre (x + 0.5, y + 0.5) meets triangle abc, if it does,
// in front of the eye, between the near and far planes (Möller and Trumbore, 1997).
std::optional<float> ray_hits(const glm::mat4& inverse_vp, int w, int h, double x, double y, const vec3& a,
                              const vec3& b, const vec3& c) {
  const float nx = float(2 * x / w - 1), ny = float(1 - 2 * y / h);
  const vec4 near4 = inverse_vp * vec4(nx, ny, 0, 1), far4 = inverse_vp * vec4(nx, ny, 1, 1);
  const glm::dvec3 o = glm::dvec3(vec3(near4) / near4.w), f = glm::dvec3(vec3(far4) / far4.w);
  const glm::dvec3 d = f - o, e1 = glm::dvec3(b) - glm::dvec3(a), e2 = glm::dvec3(c) - glm::dvec3(a);
  const glm::dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-12) return std::nullopt;
  const glm::dvec3 s = o - glm::dvec3(a);
  const double u = glm::dot(s, p) / det;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
  if (u < 0 || v < 0 || u + v > 1 || t < 0 || t > 1) return std::nullopt;  // t in [0, 1]: near to far
  return float(t);
}

// A triangle with a vertex behind the eye covers exactly the pixels whose rays hit it:
// no inverted or exploded shape. Pixels whose centres lie within a hair of an edge (where
// snapping may decide either way) are not judged.
TEST(Draw, ATriangleWithAVertexBehindTheEyeCoversWhatTheEyeSees) {
  const int w = 160, h = 120;
  const glm::mat4 projection = glm::perspective(glm::radians(60.0f), float(w) / float(h), 0.1f, 50.0f);
  const glm::mat4 view = glm::lookAt(vec3(0, 1, 0), vec3(0, 0.6f, -3), vec3(0, 1, 0));
  const glm::mat4 vp = projection * view, inverse_vp = glm::inverse(vp);
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<float> coord(-6.0f, 6.0f);
  for (int trial = 0; trial < 20; ++trial) {
    // The ground plane y = 0; one vertex behind the eye (z > 0), two in front.
    // Drawn one call at a time, last first (GCC's order), so a seed names the same scenes under GCC and clang.
    const float az = std::abs(coord(rng)) + 0.5f, ax = coord(rng);
    const float bz = -std::abs(coord(rng)) - 1, bx = coord(rng) - 6;
    const float cz = -std::abs(coord(rng)) - 1, cx = coord(rng) + 6;
    const vec3 a(ax, 0, az), b(bx, 0, bz), c(cx, 0, cz);
    SCOPED_TRACE("trial " + std::to_string(trial));
    const std::vector<vec3> vertices{a, b, c};
    const std::vector<std::uint32_t> indices{0, 1, 2};
    glass::RenderTarget target(w, h);
    target.clear(vec4(0, 0, 0, 1));
    const glass::DrawStats stats = glass::draw(target, vertices, indices, SolidShader{vp});
    EXPECT_EQ(stats.triangles_clipped, 1u);
    int judged = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const bool hit = ray_hits(inverse_vp, w, h, x + 0.5, y + 0.5, a, b, c).has_value();
        bool ambiguous = false;  // does the answer change within 1/64 pixel?
        for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
          ambiguous |= ray_hits(inverse_vp, w, h, x + 0.5 + dx / 64.0, y + 0.5 + dy / 64.0, a, b, c).has_value() != hit;
        if (ambiguous) continue;
        ++judged;
        ASSERT_EQ(covered(target, x, y), hit) << "pixel " << x << "," << y;
      }
    EXPECT_GT(judged, w * h * 9 / 10);
  }
}

// A triangle spanning the eye plane, seen from the side: nothing behind the eye is drawn.
TEST(Draw, GeometryWhollyBehindTheEyeDrawsNothing) {
  const glm::mat4 vp = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 50.0f);
  const std::vector<vec3> vertices{{-1, -1, 1}, {1, -1, 1}, {0, 1, 2}};
  const std::vector<std::uint32_t> indices{0, 1, 2};
  glass::RenderTarget target(32, 32);
  const glass::DrawStats stats = glass::draw(target, vertices, indices, SolidShader{vp});
  EXPECT_EQ(stats.triangles_outside, 1u);
  EXPECT_EQ(stats.fragments_generated, 0u);
}

TEST(Draw, TheViewportPlacesNdcInItsRectangle) {
  glass::RenderTarget target(16, 16);
  target.clear(vec4(0, 0, 0, 1));
  // A full-NDC quad into the viewport [4, 12) x [2, 6).
  const std::vector<vec4> quad{{-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}, {-1, 1, 0.5f, 1}};
  const std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
  const glass::DrawStats stats = glass::draw(target, quad, indices, ClipShader{}, {.viewport = glass::Rect{4, 2, 12, 6}});
  EXPECT_EQ(stats.fragments_generated, 8u * 4u);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_EQ(covered(target, x, y), x >= 4 && x < 12 && y >= 2 && y < 6) << x << "," << y;
}

TEST(Draw, NothingOutsideTheViewportIsWrittenEvenInsideTheGuardBand) {
  glass::RenderTarget target(16, 16);
  target.clear(vec4(0, 0, 0, 1));
  // Twice as large as NDC: it extends past the viewport into the guard band.
  const std::vector<vec4> quad{{-2, -2, 0.5f, 1}, {2, -2, 0.5f, 1}, {2, 2, 0.5f, 1}, {-2, 2, 0.5f, 1}};
  const std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
  glass::draw(target, quad, indices, ClipShader{}, {.viewport = glass::Rect{4, 4, 8, 8}});
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_EQ(covered(target, x, y), x >= 4 && x < 8 && y >= 4 && y < 8) << x << "," << y;
}

TEST(Draw, TheScissorRectangleLimitsWrites) {
  glass::RenderTarget target(16, 16);
  target.clear(vec4(0, 0, 0, 1));
  const std::vector<vec4> quad{{-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}, {-1, 1, 0.5f, 1}};
  const std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
  const glass::DrawStats stats = glass::draw(target, quad, indices, ClipShader{}, {.scissor = glass::Rect{3, 5, 7, 20}});
  EXPECT_EQ(stats.fragments_generated, 4u * 11u);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_EQ(covered(target, x, y), x >= 3 && x < 7 && y >= 5) << x << "," << y;
}

TEST(Draw, AnAbsurdViewportIsAnErrorNamingIt) {
  glass::RenderTarget target(16, 16);
  const std::vector<vec4> quad{{-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}};
  const std::vector<std::uint32_t> indices{0, 1, 2};
  try {
    glass::draw(target, quad, indices, ClipShader{}, {.viewport = glass::Rect{0, 0, 100000, 16}});
    FAIL() << "accepted";
  } catch (const glass::Error& e) {
    EXPECT_NE(std::string(e.what()).find("100000"), std::string::npos) << e.what();
  }
}

}  // namespace
