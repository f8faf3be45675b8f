// Homogeneous clipping (rasterizer/pipeline/clip.hpp): exact polygons for hand-computed
// cuts, the winding kept, triangles behind the eye dropped, w near zero handled, and a
// shared edge cut at the same point, bit for bit, by both triangles that share it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "glass.hpp"
#include "pipeline/clip.hpp"

namespace {

using glass::ClipPolygon;
using glass::ClipResult;
using glass::ClipVertex;
using glass::vec4;

constexpr float kGuard = 4;
const glass::ClipPlanes kPlanes = glass::make_clip_planes(kGuard, kGuard);

template <int N>
std::string describe(const ClipPolygon<N>& p) {
  std::ostringstream out;
  out << p.count << " vertices:";
  for (int i = 0; i < p.count; ++i) {
    const vec4& v = p.vertices[std::size_t(i)].position;
    out << " (" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << ")";
  }
  return out.str();
}

// Twice the signed area of the polygon after the divide by w (x/w, y/w), as on screen
// with y up: positive when counter-clockwise.
template <int N>
double signed_area2(const ClipPolygon<N>& p) {
  double a = 0;
  for (int i = 0; i < p.count; ++i) {
    const vec4& u = p.vertices[std::size_t(i)].position;
    const vec4& v = p.vertices[std::size_t((i + 1) % p.count)].position;
    a += double(u.x) / u.w * (double(v.y) / v.w) - double(v.x) / v.w * (double(u.y) / u.w);
  }
  return a;
}

TEST(Clip, TriangleInsideIsReturnedUnchanged) {
  const ClipVertex<1> a{{0, 0, 0.5f, 1}, {10}}, b{{0.5f, 0, 0.25f, 1}, {20}}, c{{0, 0.5f, 0.75f, 2}, {30}};
  ClipPolygon<1> p;
  EXPECT_EQ(glass::clip_triangle(a, b, c, kPlanes, p), ClipResult::inside);
  ASSERT_EQ(p.count, 3);
  EXPECT_EQ(p.vertices[0].position, a.position);
  EXPECT_EQ(p.vertices[1].position, b.position);
  EXPECT_EQ(p.vertices[2].position, c.position);
  EXPECT_EQ(p.vertices[0].varyings[0], 10);
  EXPECT_EQ(p.vertices[1].varyings[0], 20);
  EXPECT_EQ(p.vertices[2].varyings[0], 30);
}

TEST(Clip, TriangleOnTheBoundaryIsInside) {
  // z = 0 and z = w are inside (the planes are closed), as is x = g w.
  const ClipVertex<0> a{{0, 0, 0, 1}, {}}, b{{kGuard, 0, 1, 1}, {}}, c{{0, -kGuard, 0.5f, 1}, {}};
  ClipPolygon<0> p;
  EXPECT_EQ(glass::clip_triangle(a, b, c, kPlanes, p), ClipResult::inside);
  EXPECT_EQ(p.count, 3);
}

TEST(Clip, NearPlaneCutIsExact) {
  // A is behind the near plane (z = -1), B and C in front (z = 1, on the far plane).
  // Both cut edges are halved (t = d_in / (d_in - d_out) = 1 / 2), so every value is exact:
  //   edge A→B, cut from B: B + (A - B)/2 = (0.5, 0, 0, 1), varying (1 + 0)/2 = 0.5
  //   edge C→A, cut from C: C + (A - C)/2 = (0, 0.5, 0, 1), varying (2 + 0)/2 = 1
  // Sutherland-Hodgman walks A→B→C→A: [cut AB, B, C, cut CA], counter-clockwise like ABC.
  const ClipVertex<1> a{{0, 0, -1, 1}, {0}}, b{{1, 0, 1, 1}, {1}}, c{{0, 1, 1, 1}, {2}};
  ClipPolygon<1> p;
  ASSERT_EQ(glass::clip_triangle(a, b, c, kPlanes, p), ClipResult::clipped);
  ASSERT_EQ(p.count, 4) << describe(p);
  const vec4 positions[4] = {{0.5f, 0, 0, 1}, {1, 0, 1, 1}, {0, 1, 1, 1}, {0, 0.5f, 0, 1}};
  const float varyings[4] = {0.5f, 1, 2, 1};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE("vertex " + std::to_string(i));
    EXPECT_EQ(p.vertices[std::size_t(i)].position, positions[i]);
    EXPECT_EQ(p.vertices[std::size_t(i)].varyings[0], varyings[i]);
  }
  EXPECT_GT(signed_area2(p), 0) << "the polygon keeps the triangle's counter-clockwise winding";
}

TEST(Clip, ClockwiseTriangleStaysClockwise) {
  // The triangle of NearPlaneCutIsExact with B and C swapped.
  const ClipVertex<1> a{{0, 0, -1, 1}, {0}}, b{{1, 0, 1, 1}, {1}}, c{{0, 1, 1, 1}, {2}};
  ClipPolygon<1> p;
  ASSERT_EQ(glass::clip_triangle(a, c, b, kPlanes, p), ClipResult::clipped);
  ASSERT_EQ(p.count, 4) << describe(p);
  EXPECT_LT(signed_area2(p), 0);
}

TEST(Clip, TriangleBehindTheEyeIsOutside) {
  const ClipVertex<1> a{{0, 0, -1, -1}, {0}}, b{{1, 0, -2, -1}, {1}}, c{{0, 1, -1, -2}, {2}};
  ClipPolygon<1> p;
  EXPECT_EQ(glass::clip_triangle(a, b, c, kPlanes, p), ClipResult::outside);
  EXPECT_EQ(p.count, 0);
}

TEST(Clip, TriangleBeyondOnePlaneIsOutside) {
  // Each vertex inside all planes but one, the same one: beyond the far plane, past the guard band.
  ClipPolygon<0> p;
  EXPECT_EQ(glass::clip_triangle<0>({{0, 0, 2, 1}, {}}, {{1, 0, 3, 1}, {}}, {{0, 1, 1.5f, 1}, {}}, kPlanes, p),
            ClipResult::outside);
  EXPECT_EQ(p.count, 0);
  EXPECT_EQ(glass::clip_triangle<0>({{5, 0, 0.5f, 1}, {}}, {{9, 0, 0.5f, 1}, {}}, {{5, 1, 0.5f, 1}, {}}, kPlanes, p),
            ClipResult::outside);
  EXPECT_EQ(p.count, 0);
}

TEST(Clip, TriangleOutsideByCornerIsOutsideAfterClipping) {
  // No single plane has all three vertices outside (so the trivial reject cannot tell),
  // yet the triangle misses the volume: it straddles the corner x > g w, y > g w.
  const ClipVertex<0> a{{10, 3, 0.5f, 1}, {}}, b{{3, 10, 0.5f, 1}, {}}, c{{10, 10, 0.5f, 1}, {}};
  ClipPolygon<0> p;
  EXPECT_EQ(glass::clip_triangle(a, b, c, kPlanes, p), ClipResult::outside);
  EXPECT_EQ(p.count, 0);
}

TEST(Clip, TriangleCrossingNearAndFar) {
  // A in front of the near plane (z = -1), B between the planes, C beyond the far plane (z = 3 > w = 1).
  // Near pass on [A, B, C] (d = z):
  //   A→B cut from B, t = 0.5/1.5 = 1/3: P = (2/3, 0, 0, 1), varying 1 - 1/3 = 2/3
  //   C→A cut from C, t = 3/4:           Q = (0, 1/4, 0, 1), varying 2 - 3/2 = 1/2
  //   giving [P, B, C, Q]
  // Far pass (d = w - z): P 1, B 0.5, C -2, Q 1
  //   B→C cut from B, t = 0.5/2.5 = 1/5: R = (4/5, 1/5, 1, 1), varying 1 + 1/5 = 6/5
  //   C→Q cut from Q, t = 1/3:           S = (0, 1/2, 1, 1), varying 1/2 + 1/2 = 1
  //   giving [P, B, R, S, Q]
  const ClipVertex<1> a{{0, 0, -1, 1}, {0}}, b{{1, 0, 0.5f, 1}, {1}}, c{{0, 1, 3, 1}, {2}};
  ClipPolygon<1> p;
  ASSERT_EQ(glass::clip_triangle(a, b, c, kPlanes, p), ClipResult::clipped);
  ASSERT_EQ(p.count, 5) << describe(p);
  const vec4 positions[5] = {{2.0 / 3, 0, 0, 1}, {1, 0, 0.5, 1}, {0.8, 0.2, 1, 1}, {0, 0.5, 1, 1}, {0, 0.25, 0, 1}};
  const float varyings[5] = {2.0f / 3, 1, 1.2f, 1, 0.5f};
  constexpr float kTolerance = 1e-6f;  // a few float roundings of values near 1
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE("vertex " + std::to_string(i) + ", " + describe(p));
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(p.vertices[std::size_t(i)].position[k], positions[i][k], kTolerance);
    EXPECT_NEAR(p.vertices[std::size_t(i)].varyings[0], varyings[i], kTolerance);
  }
  EXPECT_GT(signed_area2(p), 0);
}

// Every vertex of a clipped polygon is within the clip volume: w >= kMinW, 0 <= z <= w,
// |x|, |y| <= g w, up to a relative tolerance of 1e-6 (the cut points are rounded to
// float), and finite.
template <int N>
void expect_within_volume(const ClipPolygon<N>& p) {
  constexpr double kRelative = 1e-6;
  for (int i = 0; i < p.count; ++i) {
    SCOPED_TRACE("vertex " + std::to_string(i) + " of " + describe(p));
    const vec4& v = p.vertices[std::size_t(i)].position;
    ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w));
    for (float f : p.vertices[std::size_t(i)].varyings) ASSERT_TRUE(std::isfinite(f));
    const double w = v.w;
    EXPECT_GE(w, double(glass::kMinW));
    EXPECT_GE(double(v.z), -kRelative * w);
    EXPECT_LE(double(v.z), w * (1 + kRelative));
    EXPECT_LE(std::abs(double(v.x)), kGuard * w * (1 + kRelative));
    EXPECT_LE(std::abs(double(v.y)), kGuard * w * (1 + kRelative));
  }
}

TEST(Clip, WNearZeroAndNegative) {
  // Two vertices well inside, the third near or behind the eye (w = 1e-7, 0, negative).
  const ClipVertex<1> b{{0.5f, -0.25f, 0.5f, 1}, {1}}, c{{-0.25f, 0.5f, 0.25f, 1}, {2}};
  const vec4 thirds[] = {
      {0.5f, 0.25f, 0.1f, 1e-7f}, {0, 0, 0, 1e-7f},   {0, 0, 5e-8f, 1e-7f}, {0.3f, -0.2f, 0, 0},
      {0, 0, 0, 0},               {0, 0, 0, -0.0f},   {0, 0, 0, -1e-7f},    {1, 1, -0.5f, -1},
      {0, 0, 0, -1},              {0, 0, -1e-7f, 0},  {1e-30f, 0, 0, 1e-30f}, {0, 0, 1e-20f, 1e-20f},
  };
  for (const vec4& third : thirds) {
    for (int rotation = 0; rotation < 3; ++rotation) {  // the odd vertex first, second, third
      std::ostringstream trace;
      trace << "third vertex (" << third.x << ", " << third.y << ", " << third.z << ", " << third.w << "), rotation "
            << rotation;
      SCOPED_TRACE(trace.str());
      ClipVertex<1> v[3] = {{third, {0}}, b, c};
      std::rotate(v, v + rotation, v + 3);
      ClipPolygon<1> p;
      const ClipResult r = glass::clip_triangle(v[0], v[1], v[2], kPlanes, p);
      if (r == ClipResult::outside) {
        EXPECT_EQ(p.count, 0);
      }
      expect_within_volume(p);
    }
  }
}

TEST(Clip, RandomTrianglesNearTheEye) {
  // Vertices anywhere around the eye, with w drawn from the awkward values as often as not.
  const unsigned seed = 20240611;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-3, 3);
  std::uniform_int_distribution<int> pick(0, 7);
  const float awkward_w[] = {0, -0.0f, 1e-7f, -1e-7f, 1e-20f, 1e-30f};
  int clipped = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    ClipVertex<1> v[3];
    for (int k = 0; k < 3; ++k) {
      const int choice = pick(rng);
      const float w = choice < 6 ? awkward_w[choice] : coord(rng);
      v[k] = {{coord(rng) * (choice < 6 ? 1e-7f : 1.0f), coord(rng), coord(rng), w}, {float(k)}};
    }
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    ClipPolygon<1> p;
    if (glass::clip_triangle(v[0], v[1], v[2], kPlanes, p) == ClipResult::clipped) ++clipped;
    expect_within_volume(p);
    if (testing::Test::HasFailure()) return;  // one trace is enough
  }
  EXPECT_GT(clipped, 1000);  // the trials did exercise the clipper
}

// The cut point of edge (p, q) in a clipped polygon: the vertex whose varyings give
// weight only to p and q (varyings are one-hot per original vertex), and which is
// neither p nor q.
template <int N>
const ClipVertex<N>* find_cut(const ClipPolygon<N>& poly, int p, int q) {
  for (int i = 0; i < poly.count; ++i) {
    const ClipVertex<N>& v = poly.vertices[std::size_t(i)];
    bool on_edge = true;
    for (int k = 0; k < N; ++k)
      if (k != p && k != q && v.varyings[std::size_t(k)] != 0) on_edge = false;
    if (on_edge && v.varyings[std::size_t(p)] != 1 && v.varyings[std::size_t(q)] != 1) return &v;
  }
  return nullptr;
}

TEST(Clip, SharedEdgeIsCutIdenticallyInBothTriangles) {
  // Triangles (P, Q, R) and (Q, P, S) share edge PQ, which crosses the near plane (P behind,
  // Q in front). Each triangle walks the edge in the opposite direction; both must produce
  // the same cut point, bit for bit, or the two would leave a crack or overlap between them.
  const unsigned seed = 7;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-1, 1), z_in(0.05f, 0.95f), z_out(-2, -0.01f), w(0.3f, 3);
  int naive_differs = 0;  // cut points that depend on the direction, had they been computed naively
  for (int trial = 0; trial < 2000; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    const auto inside = [&] {  // Drawn one call at a time, last first (GCC's order), so a seed
      // names the same scenes under GCC and clang.
      const float wi = w(rng), z = z_in(rng) * wi, y = xy(rng) * wi, x = xy(rng) * wi;
      return vec4(x, y, z, wi);
    };
    const float wp = w(rng);
    const ClipVertex<4> p{{xy(rng) * wp, xy(rng) * wp, z_out(rng) * wp, wp}, {1, 0, 0, 0}};
    const ClipVertex<4> q{inside(), {0, 1, 0, 0}}, r{inside(), {0, 0, 1, 0}}, s{inside(), {0, 0, 0, 1}};
    ClipPolygon<4> first, second;
    ASSERT_EQ(glass::clip_triangle(p, q, r, kPlanes, first), ClipResult::clipped);
    ASSERT_EQ(glass::clip_triangle(q, p, s, kPlanes, second), ClipResult::clipped);
    const ClipVertex<4>* a = find_cut(first, 0, 1);
    const ClipVertex<4>* b = find_cut(second, 0, 1);
    ASSERT_NE(a, nullptr) << describe(first);
    ASSERT_NE(b, nullptr) << describe(second);
    EXPECT_EQ(std::memcmp(&a->position, &b->position, sizeof(vec4)), 0)
        << "(" << a->position.x << ", " << a->position.y << ", " << a->position.z << ", " << a->position.w << ") vs ("
        << b->position.x << ", " << b->position.y << ", " << b->position.z << ", " << b->position.w << ")";
    EXPECT_EQ(std::memcmp(a->varyings.data(), b->varyings.data(), sizeof(a->varyings)), 0);

    const float dp = p.position.z, dq = q.position.z;  // the near plane's distances
    const ClipVertex<4> from_q = glass::intersect_edge(q, p, dq, dp), from_p = glass::intersect_edge(p, q, dp, dq);
    if (std::memcmp(&from_q.position, &from_p.position, sizeof(vec4)) != 0) ++naive_differs;
    if (testing::Test::HasFailure()) return;
  }
  EXPECT_GT(naive_differs, 100) << "the test would not catch a clipper that cut edges from either end";
}

// The exact cut (clip.hpp, "Exact cuts"): an edge from x = s to x = −s at w = 1, cut at the
// guard band x >= −g·w, lands on x = −g exactly and keeps y, z and w, for every s up to float's
// largest; the float cut computed x + g·w as x beyond about 5e10 and cut at x = 0. The varying
// runs 0 → 1 along the edge, so at the cut it is (s + g) / 2s, rounded.
TEST(Clip, ExactCutLandsOnTheGuardBandAtAnyMagnitude) {
  const glass::ClipPlane& left = kPlanes[3];  // x >= −g·w
  for (const float s : {1e12f, 1e20f, 1e30f, 3e38f, std::numeric_limits<float>::max()}) {
    SCOPED_TRACE("s = " + std::to_string(double(s)));
    const ClipVertex<1> in{vec4(s, -s, 0.5f, 1), {0.0f}}, out{vec4(-s, -s, 0.5f, 1), {1.0f}};
    ASSERT_TRUE(glass::needs_exact_cut(3, in.position, out.position));
    const ClipVertex<1> v = glass::intersect_edge_exact(in, out, left);
    EXPECT_EQ(v.position, vec4(-kGuard, -s, 0.5f, 1));
    EXPECT_EQ(v.varyings[0], float((double(s) + kGuard) / (2.0 * double(s))));
  }
}

// ExactSum adds exactly: 1e30 + 1 − 1e30 is 1, and the sum of a float product's rounded value
// and its error is the product to the last bit.
TEST(Clip, ExactSumKeepsEveryBit) {
  glass::ExactSum sum;
  sum.add(1e30);
  sum.add(1);
  sum.add(-1e30);
  EXPECT_EQ(sum.value(), 1.0);
  glass::ExactSum product;
  product.add_product(1.0 + 0x1p-52, 1.0 + 0x1p-52);  // 1 + 2^-51 + 2^-104: not a double
  product.add(-1.0);
  product.add(-0x1p-51);
  EXPECT_EQ(product.value(), 0x1p-104);
}

}  // namespace
