// The stability suite, geometry and rasterization (issue 6): hard triangles through
// glass::draw, end to end. Each TEST is one case; the comment above it says what must hold.
//
// Most cases compare the pipeline with a ground truth computed in double from the clip-space
// triangle itself (ray_cast below): a pixel is covered when the ray through its centre meets
// the triangle in front of the eye and between the near and far planes. That truth needs no
// divide by w, so it holds for vertices behind the eye, at w = 0, or 1e30 pixels away.
// Pixels whose answer changes within 1/64 pixel of their centre are not judged (snapping to
// 1/256 pixel may decide them either way).
//
// Random numbers: std::mt19937 (its output is standardised) mapped by hand to [lo, hi),
// since the std distributions differ between standard libraries. Failures print the seed.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::vec2;
using glass::vec4;
using glm::dvec2;

constexpr int kWidth = 80, kHeight = 60;

double uniform(std::mt19937& rng, double lo, double hi) { return lo + (hi - lo) * (double(rng()) / 4294967296.0); }

struct Vertex {
  vec4 clip;
  float value = 0;  // one varying, so interpolation is exercised too
};

// Counts how many times each pixel is shaded (in the buffer `counts` points to) and writes
// the interpolated varying and the fragment's depth as its colour.
struct CountingShader {
  struct Varyings {
    float value;
  };
  int* counts = nullptr;
  int width = 0;
  glass::VertexOut<Varyings> vertex(const Vertex& v) const { return {v.clip, {v.value}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
    ++counts[std::size_t(f.pixel.y) * std::size_t(width) + std::size_t(f.pixel.x)];
    return vec4(f.varyings.value, f.depth, 0, 1);
  }
};

struct Render {
  glass::RenderTarget target;
  std::vector<int> counts;
  glass::DrawStats stats;
  int count(int x, int y) const { return counts[std::size_t(y) * std::size_t(target.width()) + std::size_t(x)]; }
};

// Draws with the depth test off, so that every covered pixel is counted.
Render render(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices,
              glass::Interpolation interpolation = glass::Interpolation::perspective, int width = kWidth,
              int height = kHeight) {
  Render r{glass::RenderTarget(width, height), std::vector<int>(std::size_t(width) * std::size_t(height), 0), {}};
  r.target.clear(vec4(0, 0, 0, 1));
  r.stats = glass::draw(r.target, vertices, indices, CountingShader{r.counts.data(), width},
                        {.depth_test = false, .interpolation = interpolation});
  return r;
}

Render render_triangle(const std::array<vec4, 3>& t, int width = kWidth, int height = kHeight) {
  return render({{t[0], 0}, {t[1], 0.5f}, {t[2], 1}}, {0, 1, 2}, glass::Interpolation::perspective, width, height);
}

std::string str(const vec4& p) {
  std::ostringstream out;
  out.precision(9);
  out << "(" << p.x << ", " << p.y << ", " << p.z << ", " << p.w << ")";
  return out.str();
}

std::string str(const std::array<vec4, 3>& t) { return str(t[0]) + " " + str(t[1]) + " " + str(t[2]); }

// Where the ray through window point (px, py) of a width × height viewport meets clip-space
// triangle t, in front of the eye (w > 0) and between the near and far planes (0 <= z <= w):
// the window depth z/w there. The point α a + β b + γ c lies on the ray when its x and y are
// n_x w and n_y w; with α + β + γ = 1 that is a 3×3 linear system (Cramer's rule, in double).
std::optional<double> ray_cast(const std::array<vec4, 3>& t, double px, double py, int width, int height) {
  const double nx = 2 * px / width - 1, ny = 1 - 2 * py / height;
  double m[2][3];
  for (int i = 0; i < 3; ++i) {
    m[0][i] = double(t[std::size_t(i)].x) - nx * double(t[std::size_t(i)].w);
    m[1][i] = double(t[std::size_t(i)].y) - ny * double(t[std::size_t(i)].w);
  }
  // Rows m0, m1, (1, 1, 1); right-hand side (0, 0, 1): b_i is the cofactor of column i.
  const double b0 = m[0][1] * m[1][2] - m[0][2] * m[1][1];
  const double b1 = m[0][2] * m[1][0] - m[0][0] * m[1][2];
  const double b2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  const double det = b0 + b1 + b2;
  if (det == 0) return std::nullopt;
  const double b[3] = {b0 / det, b1 / det, b2 / det};
  if (b[0] < 0 || b[1] < 0 || b[2] < 0) return std::nullopt;
  double w = 0, z = 0;
  for (int i = 0; i < 3; ++i) w += b[i] * double(t[std::size_t(i)].w), z += b[i] * double(t[std::size_t(i)].z);
  if (!(w > 0) || z < 0 || z > w) return std::nullopt;
  return z / w;
}

// Does the ray-cast answer change within 1/64 pixel of the centre of pixel (x, y)?
bool ambiguous(const std::array<vec4, 3>& t, int x, int y, int width, int height) {
  const bool hit = ray_cast(t, x + 0.5, y + 0.5, width, height).has_value();
  for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}})
    if (ray_cast(t, x + 0.5 + dx / 64.0, y + 0.5 + dy / 64.0, width, height).has_value() != hit) return true;
  return false;
}

// The triangle, drawn alone, covers exactly the pixels its rays hit (each at most once),
// with the depth found there (to 1e-5) and finite colour and depth everywhere. Returns the render.
Render expect_matches_ray_cast(const std::array<vec4, 3>& t) {
  SCOPED_TRACE("triangle " + str(t));
  Render r = render_triangle(t);
  EXPECT_TRUE(glass::testing::all_finite(r.target));
  EXPECT_EQ(r.stats.triangles_nonfinite, 0u);
  int judged = 0, hits = 0, reported = 0;
  double worst_error = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const int n = r.count(x, y);
      if (n > 1 && reported++ < 5) ADD_FAILURE() << "pixel " << x << "," << y << " covered " << n << " times";
      const vec4 c = r.target.color(x, y);
      if (n == 1 && !(c.r >= -1e-6f && c.r <= 1 + 1e-6f && c.g >= 0 && c.g <= 1) && reported++ < 5)
        ADD_FAILURE() << "pixel " << x << "," << y << ": varying " << c.r << ", depth " << c.g << " out of range";
      if (ambiguous(t, x, y, kWidth, kHeight)) continue;
      ++judged;
      const std::optional<double> depth = ray_cast(t, x + 0.5, y + 0.5, kWidth, kHeight);
      hits += depth.has_value();
      if ((n == 1) != depth.has_value() && reported++ < 5)
        ADD_FAILURE() << "pixel " << x << "," << y << (n ? " covered, its ray misses" : " not covered, its ray hits");
      if (n == 1 && depth) {
        // Snapping moves the vertices by up to 1/512 pixel (and a vertex clipped at the guard
        // band, 2^18 pixels away, by float rounding): the depth is that of a plane moved by at
        // most 0.01 pixel, so the tolerance is the depth gradient times 0.01 pixel.
        double gradient = 0;  // per pixel, from the (hitting) neighbours 1/64 pixel away
        for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const auto next = ray_cast(t, x + 0.5 + dx / 64.0, y + 0.5 + dy / 64.0, kWidth, kHeight);
          if (next) gradient = std::max(gradient, 64 * std::abs(*next - *depth));
        }
        worst_error = std::max(worst_error, std::abs(double(c.g) - *depth) / std::max(gradient, 1e-30));
        if (std::abs(double(c.g) - *depth) > 1e-6 + 0.01 * gradient && reported++ < 5)
          ADD_FAILURE() << "pixel " << x << "," << y << ": depth " << c.g << ", the ray meets the triangle at " << *depth
                        << " (depth gradient " << gradient << " per pixel)";
      }
    }
  EXPECT_GT(judged, kWidth * kHeight * 8 / 10);
  if (std::getenv("GLASS_STABILITY_VERBOSE")) std::printf("worst depth error: %g pixel of depth gradient\n", worst_error);
  return r;
}

bool same_image(const Render& a, const Render& b) { return a.counts == b.counts && a.target.image().pixels == b.target.image().pixels; }

// The largest difference in colour (varying and depth) between two renders.
float max_color_difference(const Render& a, const Render& b) {
  float d = 0;
  for (int y = 0; y < a.target.height(); ++y)
    for (int x = 0; x < a.target.width(); ++x) {
      const vec4 u = a.target.color(x, y), v = b.target.color(x, y);
      d = std::max({d, std::abs(u.r - v.r), std::abs(u.g - v.g)});
    }
  return d;
}

// Clip position of window point (px, py) of the kWidth × kHeight viewport at depth z, scaled by w.
vec4 clip_at(double px, double py, double z, double w = 1) {
  return vec4(float((2 * px / kWidth - 1) * w), float((1 - 2 * py / kHeight) * w), float(z * w), float(w));
}

// --- Slivers, degenerate and tiny triangles ---------------------------------------------

// 600 slivers, each with an angle of 0.008° at a shared apex, fanned over 4.8°, with random w
// per vertex: no pixel is covered twice, every pixel centre more than 0.01 px inside the fan
// is covered once (none outside it), and every interpolated varying lies within the vertices'
// range [0, 1]: a sliver neither cracks, overlaps nor extrapolates.
TEST(StabilityGeometry, SliverTriangleBelowOneHundredthOfADegree) {
  const unsigned seed = 60001;
  std::mt19937 rng(seed);
  const int n = 600;
  const double step = 0.008 * std::numbers::pi / 180, start = 0.35, radius = 95;
  const dvec2 apex{2.3, 3.7};
  std::vector<Vertex> vertices{{clip_at(apex.x, apex.y, 0.5, uniform(rng, 0.5, 4)), 0}};
  std::vector<dvec2> fan{apex};
  for (int k = 0; k <= n; ++k) {
    const dvec2 p = apex + radius * dvec2(std::cos(start + k * step), std::sin(start + k * step));
    fan.push_back(p);
    // Drawn one call at a time, clip_at's arguments last first (GCC's order), so a seed names the
    // same fan under GCC and clang (a braced list's elements are in order already).
    const double w = uniform(rng, 0.5, 4), z = uniform(rng, 0, 1);
    vertices.push_back({clip_at(p.x, p.y, z, w), float(uniform(rng, 0, 1))});
  }
  std::vector<std::uint32_t> indices;
  for (std::uint32_t k = 1; k <= std::uint32_t(n); ++k) {
    if (rng() & 1) indices.insert(indices.end(), {0, k, k + 1});
    else indices.insert(indices.end(), {k + 1, k, 0});
  }
  SCOPED_TRACE("seed " + std::to_string(seed));
  const Render r = render(vertices, indices);
  EXPECT_TRUE(glass::testing::all_finite(r.target));
  // Signed distance inside the convex fan polygon (counter-clockwise in window coordinates).
  const auto inside = [&](dvec2 p) {
    double d = INFINITY;
    for (std::size_t i = 0; i < fan.size(); ++i) {
      const dvec2 a = fan[i], b = fan[(i + 1) % fan.size()], e = b - a;
      d = std::min(d, (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / glm::length(e));
    }
    return d;
  };
  int inside_pixels = 0, reported = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const int c = r.count(x, y);
      const double d = inside({x + 0.5, y + 0.5});
      inside_pixels += d > 0.01;
      const bool ok = c <= 1 && (d <= 0.01 || c == 1) && (d >= -0.01 || c == 0);
      if (!ok && reported++ < 5) ADD_FAILURE() << "pixel " << x << "," << y << " covered " << c << ", " << d << " px inside";
      const float v = r.target.color(x, y).r;
      if (c == 1 && !(v >= -1e-6f && v <= 1 + 1e-6f) && reported++ < 5)
        ADD_FAILURE() << "pixel " << x << "," << y << ": varying " << v << " outside [0, 1]";
    }
  EXPECT_GT(inside_pixels, 100);
  EXPECT_EQ(r.stats.triangles_in, std::uint64_t(n));
}

// Two needles sharing their long edge (angles 0.005°, 0.005°, 179.99°; vertices on the
// 1/256 grid, so the truth is exact): no pixel twice, and exactly the pixel centres strictly
// inside either needle, plus those on the shared edge (each given to one needle), are covered.
TEST(StabilityGeometry, NeedlesSharingTheirLongEdgeNeitherCrackNorOverlap) {
  // Window coordinates in 1/256 pixel; NDC on an 80 × 60 viewport is exact for them.
  const std::int64_t ax = 3 * 256 + 128, ay = 10 * 256 + 128, bx = 75 * 256 + 128, by = 50 * 256 + 128;
  // Apexes near the midpoint, 1 and 2 subpixels off the edge on either side.
  const std::int64_t mx = (ax + bx) / 2, my = (ay + by) / 2;
  const std::int64_t cx = mx + 1, cy = my - 2, dx = mx - 1, dy = my + 1;
  const auto clip = [](std::int64_t x, std::int64_t y) { return clip_at(double(x) / 256, double(y) / 256, 0.5); };
  const Render r = render({{clip(ax, ay)}, {clip(bx, by)}, {clip(cx, cy)}, {clip(dx, dy)}}, {0, 1, 2, 1, 0, 3});
  // Exact sides, in integers: cross((q - p), (s - p)).
  const auto side = [](std::int64_t px, std::int64_t py, std::int64_t qx, std::int64_t qy, std::int64_t sx, std::int64_t sy) {
    const std::int64_t v = (qx - px) * (sy - py) - (qy - py) * (sx - px);
    return (v > 0) - (v < 0);
  };
  // Strictly inside needle (a, b, apex).
  const auto strictly_inside = [&](std::int64_t tx, std::int64_t ty, std::int64_t x, std::int64_t y) {
    const int s0 = side(ax, ay, bx, by, x, y), s1 = side(bx, by, tx, ty, x, y), s2 = side(tx, ty, ax, ay, x, y);
    return s0 != 0 && s0 == s1 && s1 == s2;
  };
  int expected = 0, on_edge = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::int64_t px = x * 256 + 128, py = y * 256 + 128;
      const bool in = strictly_inside(cx, cy, px, py) || strictly_inside(dx, dy, px, py);
      const bool edge = side(ax, ay, bx, by, px, py) == 0 && std::min(ax, bx) < px && px < std::max(ax, bx);
      on_edge += edge;
      const int want = in || edge ? 1 : 0;
      expected += want;
      ASSERT_EQ(r.count(x, y), want) << "pixel " << x << "," << y;
    }
  EXPECT_GT(on_edge, 3) << "the shared edge passes through pixel centres";
  EXPECT_EQ(r.stats.fragments_generated, std::uint64_t(expected));
}

// Zero-area triangles (two or three equal vertices, three distinct collinear vertices, with
// various w, and collinear along a row of pixel centres): each is counted as zero-area and
// nothing is drawn.
TEST(StabilityGeometry, ZeroAreaAndCollinearTrianglesDrawNothing) {
  const std::array<vec4, 3> cases[] = {
      {vec4(0.1f, 0.2f, 0.5f, 1), vec4(0.1f, 0.2f, 0.5f, 1), vec4(0.7f, -0.3f, 0.5f, 1)},
      {vec4(0.1f, 0.2f, 0.5f, 1), vec4(0.1f, 0.2f, 0.5f, 1), vec4(0.1f, 0.2f, 0.5f, 1)},
      {vec4(0.1f, 0.2f, 0.5f, 1), vec4(0.2f, 0.4f, 1.0f, 2), vec4(-0.5f, -0.5f, 0.5f, 1)},  // the same point, w = 1 and 2
      {vec4(-0.5f, -0.5f, 0.5f, 1), vec4(0, 0, 0.5f, 1), vec4(0.5f, 0.5f, 0.5f, 1)},
      {vec4(-1, -1, 1, 2), vec4(0, 0, 0.5f, 1), vec4(2, 2, 2, 4)},  // collinear after the divide
      {clip_at(2.5, 10.5, 0.5), clip_at(40.5, 10.5, 0.5), clip_at(77.5, 10.5, 0.5)},  // along pixel centres
      {clip_at(10.5, 2.5, 0.5), clip_at(10.5, 57.5, 0.5), clip_at(10.5, 30.5, 0.5)},
  };
  for (const auto& t : cases) {
    SCOPED_TRACE("triangle " + str(t));
    const Render r = render_triangle(t);
    EXPECT_EQ(r.stats.triangles_zero_area, 1u);
    EXPECT_EQ(r.stats.fragments_generated, 0u);
  }
}

// Random triangles smaller than a pixel (vertices on the 1/256 grid, none with a pixel centre
// exactly on an edge): each covers exactly the pixel centres strictly inside it (at most one).
TEST(StabilityGeometry, TrianglesSmallerThanAPixelCoverExactlyTheCentresInside) {
  const unsigned seed = 60002;
  std::mt19937 rng(seed);
  int covering = 0, tested = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::array<std::int64_t, 2> v[3];
    const std::int64_t ox = 256 * 5 + std::int64_t(rng() % (256 * 60)), oy = 256 * 5 + std::int64_t(rng() % (256 * 45));
    for (auto& p : v) p = {ox + std::int64_t(rng() % 250), oy + std::int64_t(rng() % 250)};
    const auto cross = [&](int i, std::int64_t x, std::int64_t y) {
      const auto& a = v[i];
      const auto& b = v[(i + 1) % 3];
      return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    };
    const std::int64_t area = cross(0, v[2][0], v[2][1]);
    if (area == 0) continue;
    int inside = 0;
    bool on_edge = false;
    for (std::int64_t py = oy / 256 - 1; py <= oy / 256 + 2; ++py)
      for (std::int64_t px = ox / 256 - 1; px <= ox / 256 + 2; ++px) {
        const std::int64_t cx = px * 256 + 128, cy = py * 256 + 128;
        const std::int64_t e[3] = {cross(0, cx, cy), cross(1, cx, cy), cross(2, cx, cy)};
        if (e[0] == 0 || e[1] == 0 || e[2] == 0) on_edge = true;
        if ((e[0] > 0 && e[1] > 0 && e[2] > 0) || (e[0] < 0 && e[1] < 0 && e[2] < 0)) ++inside;
      }
    if (on_edge) continue;
    ++tested;
    covering += inside;
    std::array<vec4, 3> t;
    for (int i = 0; i < 3; ++i) t[std::size_t(i)] = clip_at(double(v[i][0]) / 256, double(v[i][1]) / 256, 0.5);
    const Render r = render_triangle(t);
    ASSERT_LE(inside, 1);
    ASSERT_EQ(r.stats.fragments_generated, std::uint64_t(inside)) << "seed " << seed << ", trial " << trial << ": " << str(t);
  }
  EXPECT_GT(tested, 2000);
  EXPECT_GT(covering, 100) << "some of the tiny triangles do contain a pixel centre";
}

// A quad made of two triangles 10³ to 10⁹ times the viewport's size (vertices past the guard
// band are clipped to it), with a random w: every pixel is covered exactly once, and the varying
// u = NDC x, ±s at the vertices, interpolates to the pixel centre's NDC x within 1e-6 s (about
// 8 float ulps of the vertices' values: the precision the varying had to begin with).
TEST(StabilityGeometry, TrianglesThousandsOfTimesLargerThanTheViewport) {
  const unsigned seed = 60003;
  std::mt19937 rng(seed);
  for (const float s : {1e3f, 1e4f, 1e6f, 1e9f}) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", half-size " + std::to_string(s) + " NDC");
    std::vector<Vertex> vertices;
    const float w = float(uniform(rng, 0.5, 4));  // the same w throughout: u is then affine on screen, clipped or not
    for (const vec2 corner : {vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, 1)}) {
      vertices.push_back({vec4(corner.x * s * w, corner.y * s * w, 0.5f * w, w), corner.x * s});
    }
    const Render r = render(vertices, {0, 1, 2, 0, 2, 3}, glass::Interpolation::perspective);
    EXPECT_TRUE(glass::testing::all_finite(r.target));
    const double tolerance = 1e-6 * double(s);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        ASSERT_EQ(r.count(x, y), 1) << "pixel " << x << "," << y;
        const double ndc_x = 2 * (x + 0.5) / kWidth - 1;
        ASSERT_NEAR(r.target.color(x, y).r, ndc_x, tolerance) << "pixel " << x << "," << y;
      }
  }
}

// --- Near and behind the eye --------------------------------------------------------------

// Two vertices in front; the third, P = (0.5, 0.3, w/2, w), at a given w.
std::array<vec4, 3> eye_triangle(float w) {
  return {vec4(-0.6f, -0.5f, 0.3f, 1), vec4(0.2f, -0.8f, 0.6f, 1), vec4(0.5f, 0.3f, 0.5f * w, w)};
}

// As w → 0+ the third vertex runs off to infinity along (0.5, 0.3): for w from 1e-6 down to
// the smallest denormal the triangle covers exactly what its rays hit, and the image no
// longer changes: every one of them is the w = 1e-6 image, bit for bit.
TEST(StabilityGeometry, VertexApproachingTheEyePlaneConvergesToTheLimitImage) {
  const Render limit = expect_matches_ray_cast(eye_triangle(1e-6f));
  for (const float w : {1e-9f, 1e-12f, 1e-20f, 1e-25f, 1e-30f, 1e-38f, 1e-42f, std::numeric_limits<float>::denorm_min()}) {
    SCOPED_TRACE("w = " + std::to_string(double(w)));
    const Render r = expect_matches_ray_cast(eye_triangle(w));
    EXPECT_EQ(r.counts, limit.counts);
    EXPECT_LE(max_color_difference(r, limit), 1e-5f);
  }
}

// w exactly +0 or -0: P is the point at infinity in direction (0.5, 0.3), which is what the
// rays see; the image is the limit image of the case above, bit for bit.
TEST(StabilityGeometry, VertexWithWExactlyZeroIsThePointAtInfinity) {
  const Render limit = render_triangle(eye_triangle(1e-6f));
  for (const float w : {0.0f, -0.0f}) {
    SCOPED_TRACE(std::signbit(w) ? "w = -0" : "w = +0");
    const Render r = expect_matches_ray_cast(eye_triangle(w));
    EXPECT_EQ(r.counts, limit.counts);
    EXPECT_LE(max_color_difference(r, limit), 1e-5f);
  }
}

// w slightly negative (P just behind the eye): the visible part of the triangle still ends at
// infinity along (0.5, 0.3), so the image is again the limit image: the projection is
// continuous through w = 0, and w < 0 never flips or explodes the triangle.
TEST(StabilityGeometry, VertexJustBehindTheEyeGivesTheSameLimitImage) {
  const Render limit = render_triangle(eye_triangle(1e-6f));
  for (const float w : {-1e-6f, -1e-12f, -1e-30f, -std::numeric_limits<float>::denorm_min()}) {
    SCOPED_TRACE("w = " + std::to_string(double(w)));
    const Render r = expect_matches_ray_cast(eye_triangle(w));
    EXPECT_EQ(r.counts, limit.counts);
    EXPECT_LE(max_color_difference(r, limit), 1e-5f);
  }
}

// Random triangles spanning the eye plane (w from -2 to 2, at least one vertex on each side,
// depth anywhere from in front of the near plane to beyond the far one): each covers exactly
// what its rays hit in front of the eye, with the depth found there.
TEST(StabilityGeometry, TriangleSpanningTheEyePlaneCoversWhatTheEyeSees) {
  const unsigned seed = 60004;
  std::mt19937 rng(seed);
  int spanning = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::array<vec4, 3> t;
    for (vec4& p : t) {
      const double w = uniform(rng, -2, 2);
      const float z = float(uniform(rng, -0.2, 1.2) * w), y = float(uniform(rng, -1.5, 1.5) * std::abs(w)),
                  x = float(uniform(rng, -1.5, 1.5) * std::abs(w));  // last first (GCC's order), as above
      p = vec4(x, y, z, float(w));
    }
    const bool front = t[0].w > 0 || t[1].w > 0 || t[2].w > 0, behind = t[0].w < 0 || t[1].w < 0 || t[2].w < 0;
    if (!front || !behind) continue;
    ++spanning;
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    expect_matches_ray_cast(t);
    if (testing::Test::HasFailure()) return;
  }
  EXPECT_GT(spanning, 30);
}

// One vertex in front of the near plane, one between, one beyond the far plane: the pixels
// drawn are exactly those whose rays meet the triangle between the planes, each with the
// depth found there, in [0, 1].
TEST(StabilityGeometry, TriangleCrossingBothNearAndFarPlanes) {
  expect_matches_ray_cast({vec4(-0.8f, -0.7f, -0.6f, 1), vec4(0.9f, -0.2f, 0.5f, 1), vec4(-0.1f, 0.9f, 1.7f, 1)});
  expect_matches_ray_cast({vec4(-1.6f, -1.4f, -1.2f, 2), vec4(0.45f, -0.1f, 0.25f, 0.5f), vec4(-0.4f, 3.6f, 6.8f, 4)});
}

// --- Extreme coordinates -------------------------------------------------------------------

// Vertices 10⁷ to 10³⁸ times outside the guard band, in triangles that still cross the
// viewport (a band across it, a wedge through it): each covers exactly what its rays hit.
TEST(StabilityGeometry, CoordinatesFarOutsideTheGuardBand) {
  for (const float s : {1e7f, 1e10f, 1e15f, 1e30f, 3e38f}) {
    SCOPED_TRACE("magnitude " + std::to_string(double(s)));
    expect_matches_ray_cast({vec4(-s, -0.2f, 0.5f, 1), vec4(s, -0.25f, 0.5f, 1), vec4(0.1f, 0.6f, 0.5f, 1)});
    expect_matches_ray_cast({vec4(-0.3f, -s, 0.2f, 1), vec4(0.4f, s, 0.9f, 1), vec4(0.5f, -0.4f, 0.5f, 1)});
  }
}

// A triangle covering the viewport with all three vertices far outside the guard band, up to
// 10^10 NDC: it covers exactly what its rays hit (every pixel, once).
TEST(StabilityGeometry, TriangleAroundTheViewportWithAllVerticesFarOutside) {
  for (const float s : {1e4f, 1e7f, 1e10f}) {
    SCOPED_TRACE("magnitude " + std::to_string(double(s)));
    expect_matches_ray_cast({vec4(-s, -s, 0.5f, 1), vec4(s, -s, 0.5f, 1), vec4(0, s, 0.5f, 1)});
  }
}

// Beyond about 5e10 NDC float's spacing exceeds the guard band itself: the float distances
// x + g·w lose g, and the float cut points landed up to g away from the true ones, missing
// pixels inside the triangle (at 1e15: pixels 0..4 of row 30 on this 80 × 60 viewport). Such
// edges are cut exactly (clip.hpp, "Exact cuts"), up to float's largest value.
TEST(StabilityGeometry, TriangleAroundTheViewportWithAllVerticesBeyondFloatResolutionOfTheGuardBand) {
  for (const float s : {1e11f, 1e12f, 1e15f, 1e20f, 1e30f, 3e38f, std::numeric_limits<float>::max()}) {
    SCOPED_TRACE("magnitude " + std::to_string(double(s)));
    expect_matches_ray_cast({vec4(-s, -s, 0.5f, 1), vec4(s, -s, 0.5f, 1), vec4(0, s, 0.5f, 1)});
  }
}

// Homogeneous coordinates scaled by any positive factor are the same point: a triangle whose
// clip coordinates are all multiplied by 2^-100 (about 8e-31) or 2^100 (about 1.3e30) draws
// exactly the image of the unscaled one (powers of two scale floats exactly).
TEST(StabilityGeometry, TinyAndHugeMagnitudesDrawTheSameImage) {
  const std::array<vec4, 3> t{vec4(-0.7f, -0.6f, 0.2f, 1), vec4(1.5f, -0.3f, 1.2f, 2), vec4(-0.1f, 0.45f, 0.35f, 0.5f)};
  const Render reference = expect_matches_ray_cast(t);
  for (const int e : {-100, -60, 60, 100}) {
    SCOPED_TRACE("scale 2^" + std::to_string(e));
    std::array<vec4, 3> scaled;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 4; ++k) scaled[std::size_t(i)][k] = std::ldexp(t[std::size_t(i)][k], e);
    EXPECT_TRUE(same_image(render_triangle(scaled), reference));
  }
}

// -0.0 for +0.0 in any coordinate changes nothing: the same pixels, colours and depths.
TEST(StabilityGeometry, NegativeZeroCoordinatesDrawLikePositiveZero) {
  const std::array<vec4, 3> positive{vec4(0, 0, 0, 1), vec4(0.8f, 0, 0.5f, 1), vec4(0, 0.7f, 0, 1)};
  const Render reference = render_triangle(positive);
  ASSERT_GT(reference.stats.fragments_generated, 100u);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      if (positive[std::size_t(i)][k] != 0) continue;
      std::array<vec4, 3> t = positive;
      t[std::size_t(i)][k] = -0.0f;
      SCOPED_TRACE("vertex " + std::to_string(i) + ", component " + std::to_string(k) + " = -0");
      const Render r = render_triangle(t);
      EXPECT_EQ(r.counts, reference.counts);
      for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) ASSERT_EQ(r.target.color(x, y), reference.target.color(x, y)) << x << "," << y;
    }
}

// A NaN or an infinity in any coordinate of any vertex drops that triangle, counted in
// DrawStats::triangles_nonfinite; the rest of the draw is exactly as without it.
TEST(StabilityGeometry, NonFiniteVerticesDropTheTriangleAndCountIt) {
  const std::vector<Vertex> good{{vec4(-0.9f, -0.9f, 0.3f, 1), 0}, {vec4(0.1f, -0.9f, 0.3f, 1), 0.5f},
                                 {vec4(-0.9f, 0.5f, 0.3f, 1), 1},  {vec4(0.2f, -0.2f, 0.6f, 1), 0},
                                 {vec4(0.9f, -0.1f, 0.6f, 1), 0.5f}, {vec4(0.5f, 0.9f, 0.6f, 1), 1}};
  const std::vector<std::uint32_t> indices{0, 1, 2, 3, 4, 5};
  const Render second_alone = render(good, {3, 4, 5});
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity()};
  for (const float b : bad)
    for (int vertex = 0; vertex < 3; ++vertex)
      for (int k = 0; k < 4; ++k) {
        SCOPED_TRACE("vertex " + std::to_string(vertex) + " component " + std::to_string(k) + " = " + std::to_string(b));
        std::vector<Vertex> v = good;
        v[std::size_t(vertex)].clip[k] = b;
        const Render r = render(v, indices);
        EXPECT_EQ(r.stats.triangles_in, 2u);
        EXPECT_EQ(r.stats.triangles_nonfinite, 1u);
        EXPECT_EQ(r.stats.triangles_rasterized, 1u);
        EXPECT_TRUE(glass::testing::all_finite(r.target));
        EXPECT_TRUE(same_image(r, second_alone));
      }
}

// --- Watertightness ---------------------------------------------------------------------------

// A grid of cells of side `cell` pixels, larger than the viewport whatever its rotation,
// rotated by a random angle about the viewport's centre and moved by a random sub-pixel
// amount; interior vertices jittered by up to 0.2 of a cell (no cell folds over), random
// diagonals and windings, a random w per vertex (the same window position after the divide).
// With `depth_slope`, window depth changes by 3 across the viewport's height, so the
// near and far planes cut the mesh along two lines.
struct Grid {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  glm::dvec3 depth_plane{0, 0, 0.5};  // depth = a x + b y + c at window point (x, y)
};

Grid random_grid(std::mt19937& rng, double cell, bool depth_slope) {
  const double half = std::hypot(kWidth, kHeight) / 2 + 2;
  const int n = int(std::ceil(2 * half / cell));
  const double theta = uniform(rng, 0, 2 * std::numbers::pi);
  const dvec2 centre{kWidth / 2.0 + uniform(rng, 0, 1), kHeight / 2.0 + uniform(rng, 0, 1)};
  Grid g;
  if (depth_slope) {
    const double phi = uniform(rng, 0, 2 * std::numbers::pi), slope = 3.0 / kHeight;
    g.depth_plane = {slope * std::cos(phi), slope * std::sin(phi), 0.5 - slope * (std::cos(phi) * kWidth + std::sin(phi) * kHeight) / 2};
  }
  const double c = std::cos(theta), s = std::sin(theta);
  for (int iy = 0; iy <= n; ++iy)
    for (int ix = 0; ix <= n; ++ix) {
      dvec2 local{ix * cell - half, iy * cell - half};
      if (ix > 0 && ix < n) local.x += uniform(rng, -0.2, 0.2) * cell;
      if (iy > 0 && iy < n) local.y += uniform(rng, -0.2, 0.2) * cell;
      const dvec2 p = centre + dvec2(c * local.x - s * local.y, s * local.x + c * local.y);
      const double depth = g.depth_plane.x * p.x + g.depth_plane.y * p.y + g.depth_plane.z;
      g.vertices.push_back({clip_at(p.x, p.y, depth, uniform(rng, 0.5, 4)), 0.5f});
    }
  const auto index = [&](int ix, int iy) { return std::uint32_t(iy * (n + 1) + ix); };
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const std::uint32_t a = index(ix, iy), b = index(ix + 1, iy), cc = index(ix + 1, iy + 1), d = index(ix, iy + 1);
      std::array<std::uint32_t, 3> t0{a, b, cc}, t1{a, cc, d};
      if (rng() & 1) t0 = {a, b, d}, t1 = {b, cc, d};
      if (rng() & 1) std::swap(t0[1], t0[2]);
      if (rng() & 1) std::swap(t1[1], t1[2]);
      g.indices.insert(g.indices.end(), t0.begin(), t0.end());
      g.indices.insert(g.indices.end(), t1.begin(), t1.end());
    }
  return g;
}

// Over 300,000 triangles in rotated, sub-pixel-shifted, jittered grids with cells from 0.37
// to 12.5 pixels, with perspective w: every pixel of the viewport is covered exactly once:
// no shared edge leaves a crack or covers a pixel twice.
TEST(StabilityGeometry, SharedEdgesAreWatertightUnderRandomRotationsAndSubpixelShifts) {
  const unsigned seed = 60005;
  std::mt19937 rng(seed);
  std::uint64_t triangles = 0;
  for (int round = 0; round < 2; ++round)
    for (const double cell : {0.37, 0.8, 1.5, 3.1, 6.3, 12.5}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", round " + std::to_string(round) + ", cell " + std::to_string(cell));
      const Grid g = random_grid(rng, cell, false);
      const Render r = render(g.vertices, g.indices);
      triangles += r.stats.triangles_in;
      for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) ASSERT_EQ(r.count(x, y), 1) << "pixel " << x << "," << y;
    }
  EXPECT_GE(triangles, 100000u);
}

// The same grids with depth running from in front of the near plane to beyond the far one:
// the near and far planes cut shared edges identically in both triangles, so every pixel
// whose depth is inside [0, 1] (by more than 0.02 px) is covered exactly once, the others
// (by more than 0.02 px) not at all.
TEST(StabilityGeometry, SharedEdgesStayWatertightWhereTheNearAndFarPlanesCutThem) {
  const unsigned seed = 60006;
  std::mt19937 rng(seed);
  for (int round = 0; round < 2; ++round)
    for (const double cell : {0.8, 1.5, 3.1, 6.3, 12.5}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", round " + std::to_string(round) + ", cell " + std::to_string(cell));
      const Grid g = random_grid(rng, cell, true);
      const Render r = render(g.vertices, g.indices);
      EXPECT_GT(r.stats.triangles_clipped, 0u);
      const double per_pixel = std::hypot(g.depth_plane.x, g.depth_plane.y), margin = 0.02 * per_pixel;
      int inside = 0, outside = 0;
      for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
          const double depth = g.depth_plane.x * (x + 0.5) + g.depth_plane.y * (y + 0.5) + g.depth_plane.z;
          ASSERT_LE(r.count(x, y), 1) << "pixel " << x << "," << y;
          if (depth > margin && depth < 1 - margin) {
            ++inside;
            ASSERT_EQ(r.count(x, y), 1) << "pixel " << x << "," << y << " at depth " << depth;
          } else if (depth < -margin || depth > 1 + margin) {
            ++outside;
            ASSERT_EQ(r.count(x, y), 0) << "pixel " << x << "," << y << " at depth " << depth;
          }
        }
      EXPECT_GT(inside, 100);
      EXPECT_GT(outside, 100);
    }
}

}  // namespace
