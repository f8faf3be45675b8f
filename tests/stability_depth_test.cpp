// The stability suite, depth (issue 6): ties and near-ties in the depth test, through
// glass::draw. Each TEST is one case; the comment above it says what must hold.
//
// Random numbers: std::mt19937 (its output is standardised) mapped by hand to [lo, hi),
// since the std distributions differ between standard libraries. Failures print the seed.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::vec3;
using glass::vec4;

constexpr int kSize = 64;
const vec4 kRed(1, 0, 0, 1), kGreen(0, 1, 0, 1), kBlack(0, 0, 0, 1);

double uniform(std::mt19937& rng, double lo, double hi) { return lo + (hi - lo) * (double(rng()) / 4294967296.0); }

// World-space positions through a view-projection matrix; one colour per draw.
struct SolidShader {
  struct Varyings {};
  glm::mat4 view_projection{1};
  vec4 color{1, 1, 1, 1};
  glass::VertexOut<Varyings> vertex(const vec3& p) const { return {view_projection * vec4(p, 1.0f), {}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>&) const { return color; }
};

const glm::mat4 kProjection = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);

glass::RenderTarget blank() {
  glass::RenderTarget t(kSize, kSize);
  t.clear(kBlack);
  return t;
}

glass::DrawStats draw(glass::RenderTarget& t, const std::vector<vec3>& v, const std::vector<std::uint32_t>& indices,
                      vec4 color, glass::CompareOp op = glass::CompareOp::less, const glm::mat4& vp = kProjection) {
  return glass::draw(t, v, indices, SolidShader{vp, color}, {.depth_compare = op});
}

// A random triangle in front of the camera, 2 to 30 units away, in any orientation.
std::vector<vec3> random_triangle(std::mt19937& rng) {
  const double d = uniform(rng, 2, 30);
  std::vector<vec3> v;
  for (int k = 0; k < 3; ++k) {
    // Drawn one call at a time, last first (GCC's order), so a seed names the same scenes under GCC and clang.
    const float z = float(-d + uniform(rng, -0.5, 0.5) * d), y = float(uniform(rng, -0.6, 0.6) * d),
                x = float(uniform(rng, -0.6, 0.6) * d);
    v.push_back(vec3(x, y, z));
  }
  return v;
}

std::vector<float> depths(const glass::RenderTarget& t) {
  std::vector<float> d;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) d.push_back(t.depth(x, y));
  return d;
}

// The same triangle drawn twice, the second time with less: it replaces nothing (no fragment
// passes, colour and depth unchanged), because the same input gives the same depth, bit for bit.
TEST(StabilityDepth, CoplanarTriangleDrawnTwiceWithLessReplacesNothing) {
  const unsigned seed = 60101;
  std::mt19937 rng(seed);
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    const std::vector<vec3> v = random_triangle(rng);
    glass::RenderTarget t = blank();
    const glass::DrawStats first = draw(t, v, {0, 1, 2}, kRed);
    if (first.fragments_generated == 0) continue;
    ++tested;
    const std::vector<float> depth_before = depths(t);
    const glass::DrawStats second = draw(t, v, {0, 1, 2}, kGreen);
    EXPECT_EQ(second.fragments_generated, first.fragments_generated);
    EXPECT_EQ(second.fragments_depth_passed, 0u);
    EXPECT_EQ(depths(t), depth_before);
    if (testing::Test::HasFailure()) return;
  }
  EXPECT_GT(tested, 100);
}

// ...and with less-equal it replaces exactly the same pixels: every pixel of the first draw,
// no other, with the depth unchanged bit for bit.
TEST(StabilityDepth, CoplanarTriangleDrawnTwiceWithLessEqualReplacesExactlyTheSamePixels) {
  const unsigned seed = 60102;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    const std::vector<vec3> v = random_triangle(rng);
    glass::RenderTarget t = blank();
    const glass::DrawStats first = draw(t, v, {0, 1, 2}, kRed);
    const std::vector<float> depth_before = depths(t);
    std::vector<bool> red;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) red.push_back(t.color(x, y) == kRed);
    const glass::DrawStats second = draw(t, v, {0, 1, 2}, kGreen, glass::CompareOp::less_equal);
    EXPECT_EQ(second.fragments_depth_passed, first.fragments_generated);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        ASSERT_EQ(t.color(x, y), red[std::size_t(y * kSize + x)] ? kGreen : kBlack) << "pixel " << x << "," << y;
    EXPECT_EQ(depths(t), depth_before);
    if (testing::Test::HasFailure()) return;
  }
}

// Drawing the same triangle with its vertex list rotated ((b, c, a) for (a, b, c)) is the same
// surface, but the depth is interpolated from another vertex: the depths agree to within
// one float ulp (measured: about a third of the pixels differ by one), not bit for bit. So a re-submitted triangle is
// tie-safe under less / less-equal only when its vertices come in the same order.
TEST(StabilityDepth, SameTriangleWithItsVerticesRotatedAgreesToOneUlp) {
  const unsigned seed = 60103;
  std::mt19937 rng(seed);
  int worst = 0, differing = 0, pixels = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    const std::vector<vec3> v = random_triangle(rng);
    glass::RenderTarget a = blank(), b = blank();
    draw(a, v, {0, 1, 2}, kRed);
    draw(b, v, {1, 2, 0}, kRed);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        ASSERT_EQ(a.color(x, y), b.color(x, y)) << "the same pixels are covered, pixel " << x << "," << y;
        if (a.color(x, y) != kRed) continue;
        ++pixels;
        const float da = a.depth(x, y), db = b.depth(x, y);
        int ulps = 0;
        for (float f = std::min(da, db); f < std::max(da, db); f = std::nextafter(f, 2.0f)) ++ulps;
        worst = std::max(worst, ulps);
        differing += ulps > 0;
        ASSERT_LE(ulps, 1) << "pixel " << x << "," << y << ": " << da << " vs " << db;
      }
  }
  EXPECT_GT(pixels, 10000);
  if (std::getenv("GLASS_STABILITY_VERBOSE"))
    std::printf("rotated vertex order: %d of %d pixels differ, by at most %d ulps\n", differing, pixels, worst);
}

// A planar quad 2 to 30 units in front of the eye: a centre, and two spanning vectors whose z
// reaches ±z_spread times the distance. Drawn one value at a time, last first (GCC's order), so a
// seed names the same quads under GCC and clang.
std::vector<vec3> random_planar_quad(std::mt19937& rng, double z_spread) {
  const double d = uniform(rng, 2, 30);
  const float cy = float(uniform(rng, -0.3, 0.3) * d), cx = float(uniform(rng, -0.3, 0.3) * d);
  const auto spanning = [&] {
    const float z = float(uniform(rng, -z_spread, z_spread) * d), y = float(uniform(rng, -0.5, 0.5) * d),
                x = float(uniform(rng, -0.5, 0.5) * d);
    return vec3(x, y, z);
  };
  const vec3 c(cx, cy, float(-d)), u = spanning(), w = spanning();
  return {c - u - w, c + u - w, c + u + w, c - u + w};
}

// A quad split into two triangles along a shared edge, drawn with less into a cleared depth
// buffer: every fragment passes (fragments_depth_passed == fragments_generated): a pixel on the
// shared edge belongs to one triangle only, so no depth tie between the two is ever tested.
TEST(StabilityDepth, TrianglesSharingAnEdgeNeverTieOnIt) {
  const unsigned seed = 60104;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    // A planar quad: centre, two spanning vectors, seen from any angle.
    const std::vector<vec3> quad = random_planar_quad(rng, 0.5);
    glass::RenderTarget t = blank();
    const glass::DrawStats s = draw(t, quad, {0, 1, 2, 0, 2, 3}, kRed);
    EXPECT_EQ(s.fragments_depth_passed, s.fragments_generated);
    int covered = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) covered += t.color(x, y) == kRed;
    EXPECT_EQ(std::uint64_t(covered), s.fragments_generated) << "no pixel generated twice";
    if (testing::Test::HasFailure()) return;
  }
}

// The same planar quad triangulated along either diagonal: the four corners snap to 1/256
// pixel independently (and are rounded to float on the way), so the two triangulations are
// two slightly different surfaces, and each interpolates depth from its own vertices with
// float barycentrics. Each pixel's depths agree to within 8 float ulps, plus 2^-22 of the
// depth range its corners span (the barycentrics' rounding), plus the depth gradient times
// 1/128 pixel (a snapped corner moves at most 1/362 pixel). Measured: up to 46 ulps on steep quads.
TEST(StabilityDepth, OnePlaneTriangulatedTwoWaysAgreesToWithinTheSnapping) {
  const unsigned seed = 60105;
  std::mt19937 rng(seed);
  int pixels = 0, worst_ulps = 0;
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    const std::vector<vec3> q = random_planar_quad(rng, 0.2);
    glass::RenderTarget a = blank(), b = blank();
    draw(a, q, {0, 1, 2, 0, 2, 3}, kRed);
    draw(b, q, {0, 1, 3, 1, 2, 3}, kRed);
    const auto red = [&](int x, int y) { return x >= 0 && y >= 0 && x < kSize && y < kSize && a.color(x, y) == kRed; };
    double lo = 1, hi = 0;  // the corners' window depths (the quad is in front of the near plane)
    for (const vec3& p : q) {
      const vec4 clip = kProjection * vec4(p, 1.0f);
      lo = std::min(lo, double(clip.z) / clip.w), hi = std::max(hi, double(clip.z) / clip.w);
    }
    const double range = std::max(0.0, hi - lo);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (!red(x, y) || b.color(x, y) != kRed) continue;
        const float da = a.depth(x, y), db = b.depth(x, y);
        // The gradient from the neighbours; pixels without a covered neighbour along both axes
        // (a quad seen edge-on) have no gradient to judge by and are skipped.
        if (!(red(x - 1, y) || red(x + 1, y)) || !(red(x, y - 1) || red(x, y + 1))) continue;
        double gradient = 0;
        for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
          if (red(x + dx, y + dy)) gradient = std::max(gradient, std::abs(double(a.depth(x + dx, y + dy)) - da));
        ++pixels;
        const double ulp = std::nextafter(std::max(da, db), 2.0f) - std::max(da, db);
        worst_ulps = std::max(worst_ulps, int(std::abs(double(da) - db) / ulp));
        ASSERT_LE(std::abs(double(da) - db), 8 * ulp + std::ldexp(range, -22) + gradient / 128) << "pixel " << x << "," << y << ": " << da << " vs " << db;
      }
  }
  EXPECT_GT(pixels, 10000);
  if (std::getenv("GLASS_STABILITY_VERBOSE")) std::printf("two triangulations: at most %d ulps apart\n", worst_ulps);
}

// Far-away near-coplanar surfaces: two parallel planes tilted 40° from the view, at distance
// d (5, 50, 500 units; near 0.1, far 1000) and d + s. At each pixel the window depths of the
// two planes (in exact arithmetic) are z1 < z2; wherever z2 - z1 exceeds 8 float ulps of z1,
// the nearer plane wins, whichever is drawn first. Where it does not, the result is still
// deterministic: the same scene drawn again gives the same bits. Separations are chosen
// around the depth buffer's resolution at d, ulp(z)/z'(d) with z'(d) = f n / ((f - n) d²).
TEST(StabilityDepth, FarAwayNearCoplanarSurfacesNearerWinsBeyondEightUlps) {
  const float n = 0.1f, f = 1000.0f;
  const glm::mat4 projection = glm::perspective(glm::radians(60.0f), 1.0f, n, f);
  const double tan_half = std::tan(glm::radians(30.0));
  const vec3 normal(0, std::sin(glm::radians(40.0f)), std::cos(glm::radians(40.0f)));  // towards the eye
  const vec3 across(1, 0, 0), along = glm::cross(normal, across);
  const auto z_of = [&](double d) { return double(f) / (f - n) * (1 - n / d); };  // window depth at eye distance d
  int judged_total = 0;
  for (const double d : {5.0, 50.0, 500.0}) {
    const double resolution = (std::nextafter(float(z_of(d)), 2.0f) - float(z_of(d))) / (f * n / ((f - n) * d * d));
    for (const double factor : {0.25, 1.0, 4.0, 16.0, 64.0}) {
      const double s = factor * resolution;
      SCOPED_TRACE("distance " + std::to_string(d) + ", separation " + std::to_string(s) + " (" + std::to_string(factor) +
                   " x the resolution)");
      const auto plane = [&](double offset) {
        const vec3 c = vec3(0, 0, float(-d)) + float(offset) * normal;
        const float h = float(1.2 * d);
        return std::vector<vec3>{c - h * across - h * along, c + h * across - h * along, c + h * across + h * along,
                                 c - h * across + h * along};
      };
      const std::vector<vec3> near_plane = plane(0), far_plane = plane(-s);
      const std::vector<std::uint32_t> quad{0, 1, 2, 0, 2, 3};
      glass::RenderTarget near_first = blank(), far_first = blank(), again = blank();
      draw(near_first, near_plane, quad, kRed, glass::CompareOp::less, projection);
      draw(near_first, far_plane, quad, kGreen, glass::CompareOp::less, projection);
      draw(far_first, far_plane, quad, kGreen, glass::CompareOp::less, projection);
      draw(far_first, near_plane, quad, kRed, glass::CompareOp::less, projection);
      draw(again, near_plane, quad, kRed, glass::CompareOp::less, projection);
      draw(again, far_plane, quad, kGreen, glass::CompareOp::less, projection);
      EXPECT_TRUE(near_first.image().pixels == again.image().pixels) << "deterministic";
      EXPECT_EQ(depths(near_first), depths(again));
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          // The ray through the pixel centre, in eye space, and where it meets each plane.
          const double nx = 2 * (x + 0.5) / kSize - 1, ny = 1 - 2 * (y + 0.5) / kSize;
          const glm::dvec3 ray(nx * tan_half, ny * tan_half, -1), nn(normal);
          const double t1 = glm::dot(glm::dvec3(0, 0, -d), nn) / glm::dot(ray, nn);
          const double t2 = glm::dot(glm::dvec3(0, 0, -d) - s * nn, nn) / glm::dot(ray, nn);
          if (!(t1 > n && t2 < f)) continue;
          // Judged only well inside both quads (in-plane coordinates within 0.95 of the half-size).
          const glm::dvec3 hit = t1 * ray - glm::dvec3(0, 0, -d);
          if (std::abs(glm::dot(hit, glm::dvec3(across))) > 0.95 * 1.2 * d ||
              std::abs(glm::dot(hit, glm::dvec3(along))) > 0.95 * 1.2 * d)
            continue;
          const double z1 = z_of(t1), z2 = z_of(t2);
          const float ulp = std::nextafter(float(z1), 2.0f) - float(z1);
          if (z2 - z1 <= 8 * double(ulp)) continue;
          ++judged_total;
          ASSERT_EQ(near_first.color(x, y), kRed) << "pixel " << x << "," << y << ": z " << z1 << " vs " << z2;
          ASSERT_EQ(far_first.color(x, y), kRed) << "pixel " << x << "," << y << ": z " << z1 << " vs " << z2;
        }
      EXPECT_TRUE(glass::testing::all_finite(near_first));
    }
  }
  EXPECT_GT(judged_total, 20000);
}

}  // namespace
