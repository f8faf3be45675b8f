// Triangle setup (rasterizer/pipeline/setup.hpp): the viewport transform and the snap to
// 1/256 pixel, the y flip, facing and culling, zero-area rejection, the edge equations,
// the candidate-pixel bounds, and the small integer helpers they rest on.
#include <cmath>
#include <limits>
#include <bit>
#include <cstring>
#include <span>
#include <vector>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "glass.hpp"
#include "pipeline/setup.hpp"

namespace {

using glass::Cull;
using glass::Rect;
using glass::SetupResult;
using glass::Triangle;
using glass::vec4;

constexpr std::int64_t kScale = glass::kSubpixelScale;
const Rect kViewport{0, 0, 64, 64};

SetupResult setup(vec4 a, vec4 b, vec4 c, Triangle<0>& t, Cull cull = Cull::none, Rect viewport = kViewport) {
  return glass::setup_triangle<0>({a, {}}, {b, {}}, {c, {}}, {}, viewport, cull, t);
}

// A counter-clockwise triangle in NDC (y up), and the same triangle clockwise.
const vec4 kA{-0.5f, -0.5f, 0.5f, 1}, kB{0.5f, -0.5f, 0.5f, 1}, kC{0, 0.5f, 0.5f, 1};

TEST(Setup, SnapsTheViewportCentreToAPixelCorner) {
  Triangle<0> t;
  ASSERT_EQ(setup({0, 0, 0.5f, 1}, {0.5f, 0, 0.5f, 1}, {0, 0.5f, 0.5f, 1}, t), SetupResult::ok);
  // NDC (0, 0) is the centre of the 64×64 viewport: window (32, 32), in 1/256 pixel.
  const std::array<std::int64_t, 2> centre{32 * kScale, 32 * kScale};
  EXPECT_TRUE(std::find(t.window.begin(), t.window.end(), centre) != t.window.end());
}

TEST(Setup, MapsTheViewportCornersAndFlipsY) {
  // NDC (-1, +1) is the top-left corner, window (0, 0); NDC (+1, -1) the bottom right, (64, 64).
  Triangle<0> t;
  ASSERT_EQ(setup({-1, 1, 0, 1}, {1, -1, 0, 1}, {-1, -1, 0, 1}, t), SetupResult::ok);
  std::array<std::array<std::int64_t, 2>, 3> w = t.window;
  std::sort(w.begin(), w.end());
  EXPECT_EQ(w[0], (std::array<std::int64_t, 2>{0, 0}));
  EXPECT_EQ(w[1], (std::array<std::int64_t, 2>{0, 64 * kScale}));
  EXPECT_EQ(w[2], (std::array<std::int64_t, 2>{64 * kScale, 64 * kScale}));
}

TEST(Setup, ViewportOffsetAndDivideByW) {
  // The viewport [10, 74) × [20, 84); clip (x, y, z, w) = (w/2, w/2, w/4, w) is NDC (0.5, 0.5),
  // window (10 + 48, 20 + 16), depth 1/4, whatever w is.
  Triangle<0> t;
  ASSERT_EQ(setup({1, 1, 0.5f, 2}, {-2, 1, 1, 4}, {-1, -1, 1, 4}, t, Cull::none, {10, 20, 74, 84}), SetupResult::ok);
  const std::array<std::int64_t, 2> expected{58 * kScale, 36 * kScale};
  const auto it = std::find(t.window.begin(), t.window.end(), expected);
  ASSERT_TRUE(it != t.window.end());
  const std::size_t i = std::size_t(it - t.window.begin());
  EXPECT_EQ(t.z[i], 0.25f);
  EXPECT_EQ(t.q[i], 0.5f);
}

TEST(Setup, SnapsToTheNearestSubpixel) {
  // Window x = 32 + 64·ndc/2 pixels. Offsets of 0.3 and 0.7 of a subpixel round down and up.
  for (const double fraction : {0.3, 0.7}) {
    SCOPED_TRACE("fraction " + std::to_string(fraction));
    const double subpixels = 100 * kScale + 37 + fraction;  // window x·256
    const float ndc_x = float(subpixels / kScale / 32.0 - 1.0);
    Triangle<0> t;
    ASSERT_EQ(setup({ndc_x, 0, 0, 1}, {0.9f, 0.9f, 0, 1}, {0.9f, -0.9f, 0, 1}, t), SetupResult::ok);
    const std::int64_t expected = 100 * kScale + 37 + (fraction > 0.5 ? 1 : 0);
    EXPECT_TRUE(t.window[0][0] == expected || t.window[1][0] == expected || t.window[2][0] == expected)
        << t.window[0][0] << " " << t.window[1][0] << " " << t.window[2][0] << ", expected " << expected;
  }
}

// The snap's inline rounding is std::nearbyint's, bit for bit: ties at every half-integer (to
// even), signed zeros, both sides of 2^52, the guard band's range and beyond, NaN.
TEST(Setup, RoundToNearestEvenIsNearbyint) {
  const auto same = [](double v) {
    const double a = glass::round_to_nearest_even(v), b = std::nearbyint(v);
    return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
  };
  for (double v : {0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, 0.49999999999999994, 4503599627370495.5,
                   4503599627370496.0, -4503599627370497.0, 1e300, -1e300, std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::denorm_min()})
    EXPECT_TRUE(same(v)) << v;
  for (std::int64_t k = -4096; k <= 4096; ++k) ASSERT_TRUE(same(double(k) * 0.5)) << k;  // every tie near 0
  std::mt19937 random(15);
  std::uniform_real_distribution<double> x(-double(1 << 28), double(1 << 28));  // window coordinates · 256
  for (int i = 0; i < 100000; ++i) {
    const double v = x(random);
    ASSERT_TRUE(same(v)) << v;
    ASSERT_TRUE(same(std::floor(v) + 0.5)) << v;  // a tie
  }
}

// DrawOptions::subpixel_bits: b fractional bits snap to multiples of 256 / 2^b in 1/256 units,
// to the nearest one (ties to even, as nearbyint rounds); 8 is the default snap exactly.
TEST(Setup, FewerSubpixelBitsSnapToACoarserGrid) {
  EXPECT_EQ(glass::snap_to_subpixels(10.3, 0), 10 * kScale);
  EXPECT_EQ(glass::snap_to_subpixels(10.6, 0), 11 * kScale);
  EXPECT_EQ(glass::snap_to_subpixels(-10.6, 0), -11 * kScale);
  EXPECT_EQ(glass::snap_to_subpixels(10.3, 4), 10 * kScale + 5 * 16);  // 10.3·16 = 164.8 → 165 sixteenths
  EXPECT_EQ(glass::snap_to_subpixels(-0.03, 4), 0);
  std::mt19937 random(9);
  std::uniform_real_distribution<double> x(-5000, 5000);
  for (int i = 0; i < 10000; ++i) {
    const double v = x(random);
    ASSERT_EQ(glass::snap_to_subpixels(v, 8), std::int64_t(std::nearbyint(v * kScale))) << v;
    for (int bits = 0; bits < 8; ++bits) {
      const std::int64_t step = std::int64_t{1} << (8 - bits), s = glass::snap_to_subpixels(v, bits);
      ASSERT_EQ(s % step, 0) << v << " at " << bits << " bits";
      ASSERT_LE(std::abs(double(s) - v * kScale), double(step) / 2) << v << " at " << bits << " bits";
    }
  }
  // Through setup: with 0 bits a vertex at window x 32.4 lands on the pixel corner 32.
  Triangle<0> t;
  const float ndc = float(32.4 / 32.0 - 1.0);
  ASSERT_EQ(glass::setup_triangle<0>({{ndc, 0, 0, 1}, {}}, {{0.9f, 0.9f, 0, 1}, {}}, {{0.9f, -0.9f, 0, 1}, {}}, {},
                                     kViewport, Cull::none, t, 0),
            SetupResult::ok);
  for (const auto& w : t.window) EXPECT_EQ(w[0] % kScale, 0) << w[0];
  EXPECT_TRUE(std::any_of(t.window.begin(), t.window.end(), [](const auto& w) { return w[0] == 32 * kScale; }));
}

TEST(Setup, SubpixelBitsOutOfRangeAreAnErrorNamingThem) {
  glass::RenderTarget target(8, 8);
  const glass::Mesh quad = glass::make_quad();
  struct Flat {
    struct Varyings {};
    glass::VertexOut<Varyings> vertex(const glass::MeshVertex& v) const { return {vec4(v.position, 1), {}}; }
    std::optional<vec4> fragment(const glass::Fragment<Varyings>&) const { return vec4(1); }
  };
  for (const int bits : {-1, 9})
    try {
      glass::draw(target, quad, Flat{}, {.subpixel_bits = bits});
      ADD_FAILURE() << bits << " accepted";
    } catch (const glass::Error& e) {
      EXPECT_NE(std::string(e.what()).find("subpixel_bits " + std::to_string(bits)), std::string::npos) << e.what();
    }
  for (const int bits : {0, 4, 8}) EXPECT_NO_THROW(glass::draw(target, quad, Flat{}, {.subpixel_bits = bits}));
}

TEST(Setup, CounterClockwiseInNdcIsFrontFacing) {
  Triangle<0> t;
  ASSERT_EQ(setup(kA, kB, kC, t), SetupResult::ok);
  EXPECT_TRUE(t.front_facing);
  ASSERT_EQ(setup(kB, kC, kA, t), SetupResult::ok);  // the same winding, rotated
  EXPECT_TRUE(t.front_facing);
  ASSERT_EQ(setup(kA, kC, kB, t), SetupResult::ok);
  EXPECT_FALSE(t.front_facing);
}

TEST(Setup, CullBackDropsClockwiseKeepsCounterClockwise) {
  Triangle<0> t;
  EXPECT_EQ(setup(kA, kC, kB, t, Cull::back), SetupResult::culled);
  EXPECT_EQ(setup(kA, kB, kC, t, Cull::back), SetupResult::ok);
}

TEST(Setup, CullFrontDropsCounterClockwiseKeepsClockwise) {
  Triangle<0> t;
  EXPECT_EQ(setup(kA, kB, kC, t, Cull::front), SetupResult::culled);
  EXPECT_EQ(setup(kA, kC, kB, t, Cull::front), SetupResult::ok);
}

TEST(Setup, CullNoneKeepsBoth) {
  Triangle<0> t;
  EXPECT_EQ(setup(kA, kB, kC, t, Cull::none), SetupResult::ok);
  EXPECT_EQ(setup(kA, kC, kB, t, Cull::none), SetupResult::ok);
}

TEST(Setup, CollinearIsZeroArea) {
  Triangle<0> t;
  EXPECT_EQ(setup({-0.5f, -0.5f, 0, 1}, {0, 0, 0, 1}, {0.5f, 0.5f, 0, 1}, t, Cull::none), SetupResult::zero_area);
  EXPECT_EQ(setup({-0.5f, 0.25f, 0, 1}, {0.75f, 0.25f, 0, 1}, {0.1f, 0.25f, 0, 1}, t, Cull::back),
            SetupResult::zero_area)
      << "zero area is reported before culling: a degenerate triangle has no facing";
}

TEST(Setup, VerticesSnappingTogetherIsZeroArea) {
  // On a 64-pixel viewport one subpixel is 2/(64·256) = 1/8192 in NDC; 1e-5 is 0.08 of one,
  // so B and C snap to the same point.
  Triangle<0> t;
  EXPECT_EQ(setup({-0.5f, -0.5f, 0, 1}, {0.25f, 0.25f, 0, 1}, {0.25f + 1e-5f, 0.25f, 0, 1}, t),
            SetupResult::zero_area);
  // Three distinct points that snap onto one line (the third is 0.1 subpixel off it).
  EXPECT_EQ(setup({-0.5f, -0.5f, 0, 1}, {0.5f, 0.5f, 0, 1}, {0, 1.0f / 81920, 0, 1}, t), SetupResult::zero_area);
  // ...but one whole subpixel off the line is a triangle.
  EXPECT_EQ(setup({-0.5f, -0.5f, 0, 1}, {0.5f, 0.5f, 0, 1}, {0, 1.0f / 8192, 0, 1}, t), SetupResult::ok);
}

TEST(Setup, AreaIsPositiveAndEdgeIIsOppositeVertexI) {
  for (const bool clockwise : {false, true}) {
    SCOPED_TRACE(clockwise ? "clockwise" : "counter-clockwise");
    Triangle<0> t;
    ASSERT_EQ(clockwise ? setup(kA, kC, kB, t) : setup(kA, kB, kC, t), SetupResult::ok);
    EXPECT_GT(t.area2, 0);
    // Triangle (-0.5, -0.5), (0.5, -0.5), (0, 0.5) in NDC is 32 × 32 pixels: 2·area = 1024 px².
    EXPECT_EQ(t.area2, 1024 * kScale * kScale);
    for (int i = 0; i < 3; ++i) {
      SCOPED_TRACE("edge " + std::to_string(i));
      const auto at = [&](int v) { return t.edges[std::size_t(i)].at(t.window[std::size_t(v)][0], t.window[std::size_t(v)][1]); };
      EXPECT_EQ(at(i), t.area2);
      EXPECT_EQ(at((i + 1) % 3), 0);
      EXPECT_EQ(at((i + 2) % 3), 0);
    }
  }
}

TEST(Setup, BoundsForCentresOnTheBoundingBox) {
  // Window x from 2.5 to 5.5 and y from 3.5 to 9.5: the extreme pixel centres lie on the box.
  const auto ndc = [](double px, double py) { return vec4(float(px / 32 - 1), float(1 - py / 32), 0, 1); };
  Triangle<0> t;
  ASSERT_EQ(setup(ndc(2.5, 3.5), ndc(5.5, 3.5), ndc(2.5, 9.5), t), SetupResult::ok);
  EXPECT_EQ(t.bounds, (Rect{2, 3, 6, 10}));
  // Shrunk by 1/256 pixel on each side, the extreme centres fall outside.
  const double e = 1.0 / 256;
  ASSERT_EQ(setup(ndc(2.5 + e, 3.5 + e), ndc(5.5 - e, 3.5 + e), ndc(2.5 + e, 9.5 - e), t), SetupResult::ok);
  EXPECT_EQ(t.bounds, (Rect{3, 4, 5, 9}));
}

TEST(Setup, BoundsAreExactlyTheCandidatePixels) {
  // Pixel (x, y) is a candidate when its centre (x·256 + 128, y·256 + 128) lies in the
  // snapped triangle's bounding box (closed). Random triangles, some partly off the
  // viewport so that window coordinates are negative (floor_div's business).
  const unsigned seed = 1234;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-1.3f, 1.3f);
  int tested = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    Triangle<0> t;
    // Mostly long thin triangles, some tiny: a, a + d, c with d small.
    const vec4 a{coord(rng), coord(rng), 0, 1}, d{coord(rng) * 0.05f, coord(rng) * 0.05f, 0, 0};
    const vec4 c{coord(rng), coord(rng), 0, 1};
    if (setup(a, a + d, c, t) != SetupResult::ok) continue;
    ++tested;
    // The bounds are a product of two ranges: check each axis over a span wider than the viewport.
    for (int k = 0; k < 2; ++k) {
      const std::int64_t lo = std::min({t.window[0][std::size_t(k)], t.window[1][std::size_t(k)], t.window[2][std::size_t(k)]});
      const std::int64_t hi = std::max({t.window[0][std::size_t(k)], t.window[1][std::size_t(k)], t.window[2][std::size_t(k)]});
      const int begin = k == 0 ? t.bounds.x0 : t.bounds.y0, end = k == 0 ? t.bounds.x1 : t.bounds.y1;
      for (int p = -60; p < 124; ++p) {
        const std::int64_t centre = p * kScale + kScale / 2;
        ASSERT_EQ(p >= begin && p < end, centre >= lo && centre <= hi)
            << (k == 0 ? "column " : "row ") << p << ", snapped range [" << lo << ", " << hi << "]";
      }
    }
  }
  EXPECT_GT(tested, 1900);
}

TEST(Setup, TopLeftRule) {
  // With y down and the area positive (clockwise on screen), a top edge runs right along
  // a row and a left edge runs up the screen.
  EXPECT_TRUE(glass::is_top_left(5, 0));    // top
  EXPECT_FALSE(glass::is_top_left(-5, 0));  // bottom
  EXPECT_TRUE(glass::is_top_left(0, -5));   // left, vertical
  EXPECT_TRUE(glass::is_top_left(3, -5));   // left, slanted
  EXPECT_TRUE(glass::is_top_left(-3, -5));
  EXPECT_FALSE(glass::is_top_left(0, 5));  // right
  EXPECT_FALSE(glass::is_top_left(3, 5));
  EXPECT_FALSE(glass::is_top_left(-3, 5));
}

TEST(Setup, FloorDivRoundsTowardsMinusInfinity) {
  EXPECT_EQ(glass::floor_div(7, 2), 3);
  EXPECT_EQ(glass::floor_div(-7, 2), -4);
  EXPECT_EQ(glass::floor_div(-8, 2), -4);
  EXPECT_EQ(glass::floor_div(7, -2), -4);
  EXPECT_EQ(glass::floor_div(-7, -2), 3);
  EXPECT_EQ(glass::floor_div(0, 256), 0);
  EXPECT_EQ(glass::floor_div(255, 256), 0);
  EXPECT_EQ(glass::floor_div(256, 256), 1);
  EXPECT_EQ(glass::floor_div(-1, 256), -1);
  EXPECT_EQ(glass::floor_div(-256, 256), -1);
  EXPECT_EQ(glass::floor_div(-257, 256), -2);
}

// A bow tie a(0,0) b(10,10) c(10,0) d(0,10), in pixels, as a fan from a: (a, b, c) and (a, c, d)
// have opposite windings and overlap in the triangle (0,0) (10,0) (5,5), where the winding
// number is 0. FanWinding keeps each lobe's pixels by the one triangle whose sign the winding
// has there, and the overlap's by none.
TEST(Setup, FanWindingCoversABowTieByItsWindingNumber) {
  const auto p = [](int x, int y) { return std::array<std::int64_t, 2>{x * kScale, y * kScale}; };
  glass::FanWinding winding;
  winding.add(p(0, 0), p(10, 10), p(10, 0));
  winding.add(p(0, 0), p(10, 0), p(0, 10));
  ASSERT_EQ(winding.count, 2);
  EXPECT_EQ(winding.sign[0], -winding.sign[1]);
  int kept[2] = {0, 0}, overlap = 0;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) {
      const bool in_overlap = y < x && x + y < 9, in_first = y < x && x + y >= 10, in_second = y > x && x + y < 9;
      for (int fan = 0; fan < 2; ++fan) {
        const bool keeps = winding.keeps(fan, x, y);
        kept[fan] += keeps;
        if (in_overlap || (fan == 0 && in_second) || (fan == 1 && in_first)) {
          EXPECT_FALSE(keeps) << x << "," << y;
        }
        if ((fan == 0 && in_first) || (fan == 1 && in_second)) {
          EXPECT_TRUE(keeps) << x << "," << y;
        }
      }
      EXPECT_LE(int(winding.keeps(0, x, y)) + int(winding.keeps(1, x, y)), 1) << x << "," << y;
      overlap += in_overlap;
    }
  EXPECT_GT(overlap, 10);
  EXPECT_GT(kept[0], 10);
  EXPECT_GT(kept[1], 10);
}

// draw() sets up a triangle of three vertices inside the clip volume from their snap_vertex
// (window position, depth and 1/w computed once per vertex) and reads its varyings only after
// culling; every other triangle goes through assembly, rescaling and clipping. The same input
// triangles through set_up_primitive with every vertex marked not simple (the whole path) must
// emit the same triangles, field for field and bit for bit, and count the same statistics.
struct ThreeVaryings {
  float u = 0, v = 0, w = 0;
};

template <int N>
void expect_same_triangle(const Triangle<N>& a, const Triangle<N>& b, std::size_t i) {
  EXPECT_EQ(a.window, b.window) << "triangle " << i;
  for (int e = 0; e < 3; ++e) {
    const auto &x = a.edges[std::size_t(e)], &y = b.edges[std::size_t(e)];
    EXPECT_TRUE(x.a == y.a && x.b == y.b && x.c == y.c && x.min_inside == y.min_inside) << "triangle " << i;
  }
  EXPECT_EQ(a.area2, b.area2) << "triangle " << i;
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.inv_area2), std::bit_cast<std::uint32_t>(b.inv_area2)) << "triangle " << i;
  EXPECT_EQ(0, std::memcmp(a.z.data(), b.z.data(), sizeof a.z)) << "triangle " << i;
  EXPECT_EQ(0, std::memcmp(a.q.data(), b.q.data(), sizeof a.q)) << "triangle " << i;
  EXPECT_EQ(0, std::memcmp(&a.varyings, &b.varyings, sizeof a.varyings)) << "triangle " << i;
  EXPECT_EQ(0, std::memcmp(&a.varying_deltas, &b.varying_deltas, sizeof a.varying_deltas)) << "triangle " << i;
  EXPECT_EQ(0, std::memcmp(a.z_deltas.data(), b.z_deltas.data(), sizeof a.z_deltas)) << "triangle " << i;
  EXPECT_EQ(0, std::memcmp(&a.provoking, &b.provoking, sizeof a.provoking)) << "triangle " << i;
  EXPECT_EQ(a.front_facing, b.front_facing) << "triangle " << i;
  EXPECT_EQ(a.bounds, b.bounds) << "triangle " << i;
}

TEST(SetUpPrimitive, SnappedVerticesGiveTheWholePathsTriangles) {
  constexpr int N = 3;
  std::mt19937 rng(20261224);
  const Rect viewport{0, 0, 97, 61};
  const glass::ClipPlanes planes = glass::make_clip_planes(glass::guard_band(viewport.width()), glass::guard_band(viewport.height()));
  // Vertices mostly in view, some tiny (a triangle of sub-pixel size), some beyond the guard band,
  // behind the eye, with w below 2^-32, or not finite: both paths and the line between them.
  std::uniform_real_distribution<float> unit(-1.2f, 1.2f), small(-0.02f, 0.02f), depth(-0.1f, 1.1f);
  std::uniform_int_distribution<int> kind(0, 19);
  std::vector<glass::VertexOut<ThreeVaryings>> shaded;
  for (int i = 0; i < 3000; ++i) {
    vec4 p{unit(rng), unit(rng), depth(rng), 1 + 0.5f * unit(rng)};
    switch (kind(rng)) {
      case 0: p.x *= 1e6f; break;                           // far beyond the guard band
      case 1: p.w = -p.w; break;                            // behind the eye
      case 2: p.w = 0x1p-40f, p.x *= 0x1p-40f, p.y *= 0x1p-40f, p.z = 0x1p-41f; break;  // rescaled
      case 3: p.y = std::numeric_limits<float>::quiet_NaN(); break;
      case 4: p.w = std::numeric_limits<float>::infinity(); break;
      default: break;
    }
    shaded.push_back({p, {unit(rng), unit(rng), unit(rng)}});
  }
  std::vector<std::uint32_t> indices;
  std::uniform_int_distribution<std::uint32_t> any(0, std::uint32_t(shaded.size() - 1));
  for (int t = 0; t < 6000; ++t) {
    const std::uint32_t a = any(rng);
    indices.push_back(a);
    if (t % 3 == 0) {  // a small triangle near vertex a: sub-pixel to a few pixels
      for (int k = 0; k < 2; ++k) {
        glass::VertexOut<ThreeVaryings> near = shaded[a];
        near.clip_position.x += small(rng) * near.clip_position.w;
        near.clip_position.y += small(rng) * near.clip_position.w;
        indices.push_back(std::uint32_t(shaded.size()));
        shaded.push_back(near);
      }
    } else {
      indices.push_back(any(rng));
      indices.push_back(any(rng));
    }
  }
  std::vector<glass::SnappedVertex> snapped, whole(shaded.size());  // whole: every vertex not simple
  for (const auto& v : shaded) snapped.push_back(glass::snap_vertex(v.clip_position, planes, viewport, glass::kSubpixelBits));
  std::size_t simple_triangles = 0;
  for (std::size_t t = 0; t < indices.size() / 3; ++t)
    simple_triangles += snapped[indices[3 * t]].simple && snapped[indices[3 * t + 1]].simple && snapped[indices[3 * t + 2]].simple;
  EXPECT_GT(simple_triangles, indices.size() / 3 / 4);  // both paths are tried
  EXPECT_LT(simple_triangles, indices.size() / 3);
  for (const Cull cull : {Cull::none, Cull::back, Cull::front}) {
    struct Emitted {
      Triangle<N> t;
      int fan;
      bool clipped, winding;
    };
    const auto run = [&](const std::vector<glass::SnappedVertex>& s, std::vector<std::vector<Emitted>>& out) {
      glass::DrawStats stats;
      out.assign(indices.size() / 3, {});
      for (std::size_t t = 0; t < out.size(); ++t)
        glass::set_up_primitive(shaded, std::span<const glass::SnappedVertex>(s), indices, t, planes, viewport, cull,
                                glass::kSubpixelBits, stats,
                                [&](const Triangle<N>& tri, int fan, bool clipped, const glass::FanWinding* w) {
                                  out[t].push_back({tri, fan, clipped, w != nullptr});
                                });
      return stats;
    };
    std::vector<std::vector<Emitted>> fast, slow;
    const glass::DrawStats fast_stats = run(snapped, fast), slow_stats = run(whole, slow);
    EXPECT_EQ(fast_stats, slow_stats);
    EXPECT_GT(fast_stats.triangles_rasterized, 100u);
    std::size_t emitted = 0;
    for (std::size_t t = 0; t < fast.size(); ++t) {
      ASSERT_EQ(fast[t].size(), slow[t].size()) << "triangle " << t;
      for (std::size_t k = 0; k < fast[t].size(); ++k, ++emitted) {
        expect_same_triangle(fast[t][k].t, slow[t][k].t, t);
        EXPECT_EQ(fast[t][k].fan, slow[t][k].fan);
        EXPECT_EQ(fast[t][k].clipped, slow[t][k].clipped);
        EXPECT_EQ(fast[t][k].winding, slow[t][k].winding);
      }
    }
    EXPECT_GT(emitted, 100u);
    EXPECT_LT(emitted, fast_stats.triangles_rasterized);  // some fell between pixel centres, not emitted
  }
}

}  // namespace
