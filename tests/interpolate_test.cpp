// Interpolation (rasterizer/pipeline/interpolate.hpp) through glass::draw: a textured
// floor receding in steep perspective, each pixel's interpolated uv against the uv
// where the ray through the pixel centre meets the floor; affine (noperspective)
// interpolation visibly wrong there; flat the provoking vertex's value; dFdx/dFdy
// against finite differences of the exact uv.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "glass.hpp"

namespace {

using glass::vec2;
using glass::vec3;
using glass::vec4;
using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

// The shader's own vertex type, not glass::MeshVertex.
struct FloorVertex {
  vec3 position;
  vec2 uv;
};

// Writes the interpolated uv, or with `derivatives` its screen-space derivatives
// (dFdx().uv, dFdy().uv), into the colour.
struct UvShader {
  struct Varyings {
    vec2 uv;
  };
  glass::mat4 view_projection;
  bool derivatives = false;

  glass::VertexOut<Varyings> vertex(const FloorVertex& v) const {
    return {view_projection * vec4(v.position, 1), {v.uv}};
  }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
    if (derivatives) return vec4(f.dFdx().uv, f.dFdy().uv);
    return vec4(f.varyings.uv, 0, 1);
  }
};

constexpr int kWidth = 160, kHeight = 120;
const vec4 kBackground(-1000);  // no uv or derivative here comes near it

// A floor (the plane y = 0) seen from 1 unit above it, looking along it to just below the
// horizon (window row ~57), with uv = ((x + 2)/4, (1 - z)/40) on it (affine in position,
// as a texture mapping is).
//
// The floor's four corners (a quadrilateral, not a rectangle) are where the rays through four chosen window points on the
// 1/256-pixel grid meet the plane, so the snapped triangles are exactly the projected
// ones and the test measures interpolation, not the snap (which would move a vertex by
// up to 1/512 pixel, i.e. uv by ~2e-4 near the horizon, where uv changes ~0.1 a pixel).
// The far edge is ~3 rows below the horizon, ~20 times as far as the near edge.
struct Scene {
  glm::mat4 view = glm::lookAt(vec3(0, 1, 2), vec3(0, 0.6f, -10), vec3(0, 1, 0));
  glm::mat4 projection = glm::perspective(glm::radians(70.0f), float(kWidth) / kHeight, 0.1f, 100.0f);
  std::vector<FloorVertex> vertices;
  std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};

  Scene() {
    const dvec2 corners[4] = {{6.25, 117.75}, {153.5, 116}, {96.75, 60.5}, {58.5, 59.75}};  // window pixels
    for (const dvec2& c : corners) {
      const dvec3 p = floor_point(c.x, c.y);
      const vec3 position(p);
      vertices.push_back({position, vec2(uv_at(dvec3(position)))});
    }
  }

  static dvec2 uv_at(dvec3 p) { return {(p.x + 2) / 4, (1 - p.z) / 40}; }

  // Where the ray through window point (px, py) (y down, in pixels) meets the floor, in double.
  dvec3 floor_point(double px, double py) const {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(projection) * glm::dmat4(view));
    const dvec2 ndc(2 * px / kWidth - 1, 1 - 2 * py / kHeight);
    const dvec4 near = inverse * dvec4(ndc, 0, 1), far = inverse * dvec4(ndc, 1, 1);
    const dvec3 a = dvec3(near) / near.w, b = dvec3(far) / far.w;
    return a + (b - a) * (a.y / (a.y - b.y));
  }

  // The exact uv seen through window point (px, py).
  dvec2 exact_uv(double px, double py) const { return uv_at(floor_point(px, py)); }

  glass::RenderTarget render(bool derivatives, glass::Interpolation interpolation) const {
    glass::RenderTarget target(kWidth, kHeight);
    target.clear(kBackground);
    glass::draw(target, vertices, indices, UvShader{projection * view, derivatives},
                glass::DrawOptions{.interpolation = interpolation});
    return target;
  }
};

bool covered(const glass::RenderTarget& t, int x, int y) { return t.color(x, y) != kBackground; }

// The largest |interpolated - exact| uv over the covered pixels, where, and how many pixels.
struct UvError {
  double max = 0;
  int x = -1, y = -1;
  int pixels = 0;
};

UvError uv_error(const Scene& scene, const glass::RenderTarget& t) {
  UvError e;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!covered(t, x, y)) continue;
      const dvec2 exact = scene.exact_uv(x + 0.5, y + 0.5);
      const vec4 c = t.color(x, y);
      const double error = std::max(std::abs(c.r - exact.x), std::abs(c.g - exact.y));
      if (error > e.max) e.max = error, e.x = x, e.y = y;
      ++e.pixels;
    }
  return e;
}

TEST(Interpolate, PerspectiveCorrectUvMatchesTheRayCast) {
  // Within 1e-5 of the exact uv (float rounding alone gives ~2e-7 here).
  const Scene scene;
  const UvError e = uv_error(scene, scene.render(false, glass::Interpolation::perspective));
  EXPECT_GT(e.pixels, kWidth * kHeight / 4) << "the floor should fill much of the view";
  EXPECT_LT(e.max, 1e-5) << "at pixel (" << e.x << ", " << e.y << ")";
}

TEST(Interpolate, NoperspectiveIsWrongUnderPerspective) {
  const Scene scene;
  const UvError e = uv_error(scene, scene.render(false, glass::Interpolation::noperspective));
  EXPECT_GT(e.pixels, kWidth * kHeight / 4);
  EXPECT_GT(e.max, 1e-2) << "affine interpolation should be far off on a receding floor";
  EXPECT_LT(e.max, 2) << "...but not nonsense";
}

TEST(Interpolate, FlatGivesTheProvokingVertexEverywhere) {
  // Both triangles start at vertex 0; give it a uv no other vertex has.
  Scene scene;
  scene.vertices[0].uv = vec2(0.25f, 0.75f);
  const glass::RenderTarget t = scene.render(false, glass::Interpolation::flat);
  int pixels = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!covered(t, x, y)) continue;
      ASSERT_EQ(t.color(x, y), vec4(0.25f, 0.75f, 0, 1)) << "pixel (" << x << ", " << y << ")";
      ++pixels;
    }
  EXPECT_GT(pixels, kWidth * kHeight / 4);
}

TEST(Interpolate, FlatUsesTheOriginalFirstVertexWhenClipped) {
  // The near plane cuts vertex 0 away (z < 0); the pieces the clipper makes still take
  // the original triangle's first vertex's values (the provoking vertex, as in GL).
  UvShader shader{glass::mat4(1.0f)};  // positions are clip coordinates
  const std::vector<FloorVertex> vertices{
      {{-0.5f, -0.5f, -0.5f}, {0.25f, 0.75f}}, {{0.5f, -0.5f, 0.5f}, {1, 0}}, {{-0.5f, 0.5f, 0.5f}, {0, 1}}};
  glass::RenderTarget t(32, 32);
  t.clear(kBackground);
  const glass::DrawStats stats = glass::draw(t, vertices, std::vector<std::uint32_t>{0, 1, 2}, shader,
                                             glass::DrawOptions{.interpolation = glass::Interpolation::flat});
  ASSERT_EQ(stats.triangles_clipped, 1u);
  ASSERT_EQ(stats.triangles_rasterized, 2u);
  int pixels = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      if (!covered(t, x, y)) continue;
      ASSERT_EQ(t.color(x, y), vec4(0.25f, 0.75f, 0, 1)) << "pixel (" << x << ", " << y << ")";
      ++pixels;
    }
  EXPECT_GT(pixels, 50);
}

// The central difference of the exact uv over ±h pixels along x (axis 0) or y (axis 1, down).
dvec2 central_difference(const Scene& scene, double px, double py, int axis, double h) {
  const dvec2 step = axis == 0 ? dvec2(h, 0) : dvec2(0, h);
  return (scene.exact_uv(px + step.x, py + step.y) - scene.exact_uv(px - step.x, py - step.y)) / (2 * h);
}

TEST(Interpolate, DerivativesMatchFiniteDifferences) {
  // dFdx and dFdy are the exact derivatives of the interpolant; the central difference
  // D(h) over ±h = 0.5 pixel has its own error c·h² + O(h⁴), large near the horizon
  // (uv ~ 1/distance to the horizon line, a few pixels away). That error is estimated as
  // (4/3)·|D(0.5) - D(0.25)|; we allow 1.5 times it, plus 1e-4 of the derivative's size
  // for float rounding.
  const Scene scene;
  const glass::RenderTarget t = scene.render(true, glass::Interpolation::perspective);
  int pixels = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!covered(t, x, y)) continue;
      ++pixels;
      const double cx = x + 0.5, cy = y + 0.5;
      const dvec2 dx = central_difference(scene, cx, cy, 0, 0.5), dy = central_difference(scene, cx, cy, 1, 0.5);
      const dvec2 dx_fine = central_difference(scene, cx, cy, 0, 0.25), dy_fine = central_difference(scene, cx, cy, 1, 0.25);
      const double expected[4] = {dx.x, dx.y, dy.x, dy.y};
      const double fine[4] = {dx_fine.x, dx_fine.y, dy_fine.x, dy_fine.y};
      const double size = std::max({std::abs(dx.x), std::abs(dx.y), std::abs(dy.x), std::abs(dy.y)});
      const char* names[4] = {"du/dx", "dv/dx", "du/dy", "dv/dy"};
      for (int k = 0; k < 4; ++k) {
        const double tolerance = 1e-4 * size + 1.5 * (4.0 / 3.0) * std::abs(expected[k] - fine[k]);
        ASSERT_NEAR(t.color(x, y)[k], expected[k], tolerance) << names[k] << " at pixel (" << x << ", " << y << ")";
      }
    }
  EXPECT_GT(pixels, kWidth * kHeight / 4);
}

TEST(Interpolate, NoperspectiveDerivativesAreConstantPerTriangle) {
  // Affine in screen space, so the same at every pixel of a triangle (bit for bit: they
  // are computed from the triangle's edge coefficients alone). Each triangle is drawn on
  // its own so that every covered pixel is known to be its.
  for (const bool perspective : {false, true}) {
    for (int triangle = 0; triangle < 2; ++triangle) {
      SCOPED_TRACE(std::string(perspective ? "perspective" : "noperspective") + ", triangle " + std::to_string(triangle));
      Scene scene;
      scene.indices = triangle == 0 ? std::vector<std::uint32_t>{0, 1, 2} : std::vector<std::uint32_t>{0, 2, 3};
      const glass::RenderTarget t = scene.render(
          true, perspective ? glass::Interpolation::perspective : glass::Interpolation::noperspective);
      std::optional<vec4> first;
      int pixels = 0, differing = 0;
      for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
          if (!covered(t, x, y)) continue;
          ++pixels;
          if (!first) first = t.color(x, y);
          if (t.color(x, y) != *first) ++differing;
        }
      EXPECT_GT(pixels, 1000);
      if (perspective) {
        EXPECT_GT(differing, pixels / 2) << "perspective-correct derivatives vary across the triangle";
      } else {
        EXPECT_EQ(differing, 0);
      }
    }
  }
}

// A varying with the same value at the three vertices is exactly that value at every
// pixel, under perspective too: what an autograder comparing a flat colour relies on.
struct ConstantShader {
  struct Varyings {
    vec3 color;
  };
  glass::VertexOut<Varyings> vertex(const vec4& clip) const { return {clip, {vec3(0.1f, 0.7f, 1.0f / 3.0f)}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const { return vec4(f.varyings.color, 1); }
};

TEST(Interpolate, AValueTheSameAtEveryVertexIsExactEverywhere) {
  const std::vector<vec4> vertices{{-0.9f, -0.9f, 0.2f, 1}, {1.8f, -1.8f, 0.9f, 2}, {0, 3.6f, 2.0f, 4}};
  const std::vector<std::uint32_t> indices{0, 1, 2};
  for (auto mode : {glass::Interpolation::perspective, glass::Interpolation::noperspective}) {
    glass::RenderTarget t(64, 64);
    t.clear(kBackground);
    const glass::DrawStats stats = glass::draw(t, vertices, indices, ConstantShader{}, {.interpolation = mode});
    ASSERT_GT(stats.fragments_shaded, 500u);
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x)
        if (covered(t, x, y)) {
          ASSERT_EQ(t.color(x, y), vec4(0.1f, 0.7f, 1.0f / 3.0f, 1)) << x << "," << y;
        }
  }
}

TEST(Interpolate, FlatDerivativesAreZero) {
  const Scene scene;
  const glass::RenderTarget t = scene.render(true, glass::Interpolation::flat);
  int pixels = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!covered(t, x, y)) continue;
      ASSERT_EQ(t.color(x, y), vec4(0)) << "pixel (" << x << ", " << y << ")";
      ++pixels;
    }
  EXPECT_GT(pixels, kWidth * kHeight / 4);
}

}  // namespace
