// The scanline rasterizer (rasterizer/pipeline/rasterize_scanline.hpp) against the
// half-space one, the reference definition: on the same set-up triangle and rectangle
// both emit exactly the same pixels with exactly the same edge values. Random triangles
// in six kinds (ordinary, slivers, tiny, huge, axis-aligned edges, vertices on pixel
// centres and half pixels), every one through glass::setup_triangle, so the snapping,
// the winding swap and the top-left rule are the real ones. Then the fill rule seen
// through the scanline rasterizer alone (meshes that tile a rectangle cover each pixel
// once) and its order (rows top to bottom, each left to right).
//
// Vertices are given on the 1/256 grid in window pixels; on a 256×256 viewport the
// conversion to NDC and back is exact for the moderate kinds (the test checks it), and
// merely close for the huge ones, which is all they need.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "glass.hpp"
#include "pipeline/rasterize_halfspace.hpp"
#include "pipeline/rasterize_scanline.hpp"

namespace {

using glass::Cull;
using glass::EdgeValues;
using glass::Rect;
using glass::SetupResult;
using glass::Triangle;

constexpr int kSize = 256;
constexpr std::int64_t kS = glass::kSubpixelScale;  // 1/256 pixel units per pixel
const Rect kTarget{0, 0, kSize, kSize};

using Point = std::array<std::int64_t, 2>;  // window position in 1/256 pixel
using Vertices = std::array<Point, 3>;

glass::vec4 to_clip(const Point& p) {
  return {float(2.0 * (double(p[0]) / kS) / kSize - 1), float(1 - 2.0 * (double(p[1]) / kS) / kSize), 0.5f, 1};
}

std::string str(const Point& p) {
  std::ostringstream out;
  out << "(" << double(p[0]) / kS << ", " << double(p[1]) / kS << ")";
  return out.str();
}

std::string str(const Rect& r) {
  std::ostringstream out;
  out << "[" << r.x0 << ", " << r.x1 << ") x [" << r.y0 << ", " << r.y1 << ")";
  return out.str();
}

std::string str(const Triangle<0>& t) {
  std::ostringstream out;
  out << "window " << str(t.window[0]) << " " << str(t.window[1]) << " " << str(t.window[2]) << " px (1/256 px: ";
  for (const Point& p : t.window) out << "{" << p[0] << ", " << p[1] << "}";
  out << "), bounds " << str(t.bounds);
  return out.str();
}

// Sets up triangle v with Cull::none. `exact`: check that setup snapped each vertex where
// it was given (true for coordinates of a few hundred pixels).
SetupResult make_triangle(const Vertices& v, bool exact, Triangle<0>& t) {
  const SetupResult r = glass::setup_triangle<0>({to_clip(v[0]), {}}, {to_clip(v[1]), {}}, {to_clip(v[2]), {}}, {},
                                                 kTarget, Cull::none, t);
  if (exact && r == SetupResult::ok)
    for (const Point& p : v)
      if (std::find(t.window.begin(), t.window.end(), p) == t.window.end())
        ADD_FAILURE() << "vertex " << str(p) << " is not where setup put it: " << str(t);
  return r;
}

struct Fragment {
  int x = 0, y = 0;
  EdgeValues e{};
  friend auto operator<=>(const Fragment&, const Fragment&) = default;
};

std::vector<Fragment> halfspace(const Triangle<0>& t, const Rect& rect) {
  std::vector<Fragment> out;
  glass::rasterize_halfspace(t, rect, [&](int x, int y, const EdgeValues& e) { out.push_back({x, y, e}); });
  return out;
}

std::vector<Fragment> scanline(const Triangle<0>& t, const Rect& rect) {
  std::vector<Fragment> out;
  glass::rasterize_scanline(t, rect, [&](int x, int y, const EdgeValues& e) { out.push_back({x, y, e}); });
  return out;
}

// The contract itself, pixel by pixel, in row order: only to say which of the two is
// wrong when they disagree.
std::vector<Fragment> by_definition(const Triangle<0>& t, const Rect& rect) {
  std::vector<Fragment> out;
  const Rect r = glass::intersect(t.bounds, rect);
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      EdgeValues e;
      bool inside = true;
      for (std::size_t i = 0; i < 3; ++i) {
        e[i] = t.edges[i].at(x * kS + kS / 2, y * kS + kS / 2);
        inside = inside && e[i] >= t.edges[i].min_inside;
      }
      if (inside) out.push_back({x, y, e});
    }
  return out;
}

std::string str(const std::vector<Fragment>& v) {
  std::ostringstream out;
  out << v.size() << " pixels";
  for (std::size_t i = 0; i < std::min<std::size_t>(v.size(), 6); ++i) out << (i ? ", " : ": ") << "(" << v[i].x << ", " << v[i].y << ")";
  if (v.size() > 6) out << ", ...";
  return out.str();
}

// Both rasterizers on t over rect, the emitted (x, y, e) compared as sets; on failure the
// message names the triangle, the rectangle, and which side the definition agrees with.
template <class Where>
bool same_as_halfspace(const Triangle<0>& t, const Rect& rect, Where where) {
  std::vector<Fragment> h = halfspace(t, rect), s = scanline(t, rect);
  std::sort(h.begin(), h.end());
  std::sort(s.begin(), s.end());
  if (h == s) return true;
  std::vector<Fragment> d = by_definition(t, rect);
  std::sort(d.begin(), d.end());
  std::vector<Fragment> only_h, only_s;
  std::set_difference(h.begin(), h.end(), s.begin(), s.end(), std::back_inserter(only_h));
  std::set_difference(s.begin(), s.end(), h.begin(), h.end(), std::back_inserter(only_s));
  ADD_FAILURE() << where() << ", rect " << str(rect) << ", " << str(t) << ":\n  half-space " << str(h) << " ("
                << (h == d ? "as" : "NOT as") << " the contract says)\n  scanline   " << str(s) << " ("
                << (s == d ? "as" : "NOT as") << " the contract says)\n  only half-space: " << str(only_h)
                << "\n  only scanline: " << str(only_s);
  return false;
}

// --- Random triangles -------------------------------------------------------------------

std::int64_t uniform(std::mt19937& rng, std::int64_t lo, std::int64_t hi) {
  return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
}

// A 1×1 rectangle at a random pixel of the triangle's bounds (often not covered).
Rect random_pixel(std::mt19937& rng, const Rect& b) {
  const int x = int(uniform(rng, b.x0, b.x1 - 1)), y = int(uniform(rng, b.y0, b.y1 - 1));
  return {x, y, x + 1, y + 1};
}

// Any vertex order: a random rotation, and half the time the other winding.
Vertices shuffled(std::mt19937& rng, Vertices v) {
  std::rotate(v.begin(), v.begin() + uniform(rng, 0, 2), v.end());
  if (uniform(rng, 0, 1)) std::swap(v[1], v[2]);
  return v;
}

struct Kind {
  const char* name;
  unsigned seed;
  int count;   // triangles that set up, each compared over every rectangle
  bool exact;  // vertices within a few hundred pixels: setup must put them where given
  Vertices (*make)(std::mt19937&);
  // The rectangles to compare over, beyond a 1×1 one in the bounds.
  std::vector<Rect> (*rects)(std::mt19937&, const Triangle<0>&);
};

// The whole target and a tile in its middle.
std::vector<Rect> target_and_tile(std::mt19937&, const Triangle<0>&) { return {kTarget, {96, 80, 160, 128}}; }

// A coordinate in pixels on the 1/256 grid: a random one, or (when `lattice`) on pixel
// centres, pixel corners or quarter pixels, where edges run through many centres.
std::int64_t coordinate(std::mt19937& rng, std::int64_t lo, std::int64_t hi, bool lattice) {
  const std::int64_t v = uniform(rng, lo * kS, hi * kS);
  if (!lattice) return v;
  switch (uniform(rng, 0, 2)) {
    case 0: return glass::floor_div(v, kS) * kS + kS / 2;  // a pixel centre
    case 1: return glass::floor_div(v, kS / 2) * (kS / 2);  // a centre or a corner (half pixels)
    default: return glass::floor_div(v, kS / 4) * (kS / 4);
  }
}

Point around(std::mt19937& rng, const Point& c, std::int64_t radius) {
  return {c[0] + uniform(rng, -radius, radius), c[1] + uniform(rng, -radius, radius)};
}

Vertices ordinary(std::mt19937& rng) {
  const std::int64_t radii[] = {2 * kS, 8 * kS, 24 * kS, 64 * kS};
  const std::int64_t radius = radii[uniform(rng, 0, 3)];
  const Point c{uniform(rng, -10 * kS, (kSize + 10) * kS), uniform(rng, -10 * kS, (kSize + 10) * kS)};
  return {around(rng, c, radius), around(rng, c, radius), around(rng, c, radius)};
}

// Nearly collinear: the third vertex 1/256 px to half a pixel off the line through the
// other two (or a point of it), anywhere along it or past its ends; up to 300 px long,
// half of them between pixel centres, corners or quarter pixels.
Vertices sliver(std::mt19937& rng) {
  const bool lattice = uniform(rng, 0, 1);
  const Point a{coordinate(rng, -20, kSize + 20, lattice), coordinate(rng, -20, kSize + 20, lattice)};
  const std::int64_t len = uniform(rng, 0, 1) ? 300 : 20;
  const Point b{coordinate(rng, a[0] / kS - len, a[0] / kS + len, lattice), coordinate(rng, a[1] / kS - len, a[1] / kS + len, lattice)};
  const std::int64_t q = 64, p = uniform(rng, -16, q + 16);
  const std::int64_t offsets[] = {1, 4, 32, kS / 2};
  const Point on{a[0] + glass::floor_div((b[0] - a[0]) * p, q), a[1] + glass::floor_div((b[1] - a[1]) * p, q)};
  return {a, b, around(rng, on, offsets[uniform(rng, 0, 3)])};
}

// Sub-pixel to a couple of pixels: most cover no pixel centre or one.
Vertices tiny(std::mt19937& rng) {
  const Point c{uniform(rng, 0, kSize * kS), uniform(rng, 0, kSize * kS)};
  const std::int64_t radius = uniform(rng, 0, 1) ? kS / 2 : 3 * kS / 2;
  return {around(rng, c, radius), around(rng, c, radius), around(rng, c, radius)};
}

// Horizontal and vertical edges (flat tops and bottoms, right angles), vertices at random
// positions or on the centre/half-pixel lattice.
Vertices axis_aligned(std::mt19937& rng) {
  const bool lattice = uniform(rng, 0, 1);
  const std::int64_t r = uniform(rng, 0, 1) ? 6 : 40;
  const std::int64_t x0 = coordinate(rng, 0, kSize, lattice), y0 = coordinate(rng, 0, kSize, lattice);
  const std::int64_t x1 = coordinate(rng, x0 / kS - r, x0 / kS + r, lattice), y1 = coordinate(rng, y0 / kS - r, y0 / kS + r, lattice);
  const Point free{coordinate(rng, x0 / kS - r, x0 / kS + r, lattice), coordinate(rng, y0 / kS - r, y0 / kS + r, lattice)};
  switch (uniform(rng, 0, 2)) {
    case 0: return {Point{x0, y0}, Point{x1, y0}, Point{x0, y1}};  // a right angle: both
    case 1: return {Point{x0, y0}, Point{x1, y0}, free};            // a flat top or bottom
    default: return {Point{x0, y0}, Point{x0, y1}, free};           // a vertical edge
  }
}

// All three vertices on pixel centres, corners or quarter pixels: centres on edges and
// at vertices everywhere.
Vertices on_lattice(std::mt19937& rng) {
  const std::int64_t r = uniform(rng, 0, 1) ? 3 : 30;
  const std::int64_t cx = uniform(rng, 0, kSize), cy = uniform(rng, 0, kSize);
  Vertices v;
  for (Point& p : v) p = {coordinate(rng, cx - r, cx + r, true), coordinate(rng, cy - r, cy + r, true)};
  return v;
}

// Much larger than any rectangle, vertices up to the guard band (±2^19 px): around the
// target, or one vertex near it and two far away, or a long sliver through it. Compared
// over small rectangles placed where the triangle's edges are.
constexpr std::int64_t kFar = (std::int64_t{1} << 19) - 16;
Vertices huge(std::mt19937& rng) {
  const auto far = [&] { return Point{uniform(rng, -kFar * kS, kFar * kS), uniform(rng, -kFar * kS, kFar * kS)}; };
  const Point near{uniform(rng, -50 * kS, 300 * kS), uniform(rng, -50 * kS, 300 * kS)};
  switch (uniform(rng, 0, 2)) {
    case 0: return {far(), far(), far()};
    case 1: return {near, far(), far()};
    default: {
      const Point a = far();
      const Point b{2 * near[0] - a[0], 2 * near[1] - a[1]};  // through `near`
      return {a, b, around(rng, near, uniform(rng, 0, 1) ? 2 : 3000)};
    }
  }
}

// Rectangles where the huge triangle's boundary is: around a vertex, around a point of an
// edge, around a random point of the bounds, and tall and wide strips through the last
// (many rows and long spans from far-away vertices).
std::vector<Rect> near_the_edges(std::mt19937& rng, const Triangle<0>& t) {
  const auto at = [](const Point& p, int w, int h) {
    const int x = int(glass::floor_div(p[0], kS)), y = int(glass::floor_div(p[1], kS));
    return Rect{x - w / 2, y - h / 2, x + (w + 1) / 2, y + (h + 1) / 2};
  };
  const Point& v = t.window[std::size_t(uniform(rng, 0, 2))];
  const Point& u = t.window[std::size_t(uniform(rng, 0, 2))];
  const std::int64_t k = uniform(rng, 0, 1024);
  const Point on_edge{v[0] + (u[0] - v[0]) / 1024 * k, v[1] + (u[1] - v[1]) / 1024 * k};
  const Rect b = t.bounds;
  const Point inside{uniform(rng, b.x0, b.x1 - 1) * kS, uniform(rng, b.y0, b.y1 - 1) * kS};
  return {at(v, 24, 24), at(on_edge, 32, 32), at(inside, 32, 32), at(on_edge, 2, 700), at(inside, 700, 2), kTarget};
}

std::vector<Rect> small_only(std::mt19937& rng, const Triangle<0>& t) {
  std::vector<Rect> r = near_the_edges(rng, t);
  r.pop_back();  // the target is 65536 pixels: too many for thousands of huge triangles
  return r;
}

// Compares k.count triangles of kind k over their rectangles, and says how much of it
// covered anything: a kind whose triangles all miss would prove nothing.
void compare_kind(const Kind& k) {
  std::mt19937 rng(k.seed);
  int done = 0, rejected = 0, failures = 0;
  int covering[3] = {0, 0, 0};  // triangles covering 0, 1, more pixels of their first rectangle
  for (int index = 0; done < k.count; ++index) {
    const Vertices v = shuffled(rng, k.make(rng));
    Triangle<0> t;
    if (make_triangle(v, k.exact, t) != SetupResult::ok) {
      ASSERT_LE(++rejected, k.count) << k.name << ": most triangles have zero area";
      continue;
    }
    ++done;
    std::vector<Rect> rects = k.rects(rng, t);
    rects.push_back(random_pixel(rng, t.bounds));
    for (const Rect& r : rects) {
      const auto where = [&] {
        return std::string(k.name) + ", seed " + std::to_string(k.seed) + ", triangle " + std::to_string(index) +
               " given as " + str(v[0]) + " " + str(v[1]) + " " + str(v[2]);
      };
      if (!same_as_halfspace(t, r, where)) {
        ASSERT_LT(++failures, 5) << "stopping after 5 failures";
      }
    }
    ++covering[std::min<std::size_t>(scanline(t, rects[0]).size(), 2)];
  }
  std::printf("%-34s seed %4u: %5d triangles (%4d rejected by setup); covering 0 / 1 / more pixels of the first rectangle: %d / %d / %d\n",
              k.name, k.seed, done, rejected, covering[0], covering[1], covering[2]);
  EXPECT_GE(covering[1] + covering[2], k.count / 4) << k.name << ": too few triangles cover anything";
}

const Kind kKinds[] = {
    {"ordinary", 1001, 30000, true, ordinary, target_and_tile},
    {"sliver", 2002, 20000, true, sliver, target_and_tile},
    {"tiny", 3003, 20000, true, tiny, target_and_tile},
    {"axis-aligned", 4004, 10000, true, axis_aligned, target_and_tile},
    {"on pixel centres and half pixels", 5005, 10000, true, on_lattice, target_and_tile},
    {"huge", 6006, 9950, false, huge, small_only},
    {"huge, over the whole target too", 7007, 50, false, huge, near_the_edges},
};

TEST(RasterizeScanline, SameAsHalfspaceOrdinary) { compare_kind(kKinds[0]); }
TEST(RasterizeScanline, SameAsHalfspaceSlivers) { compare_kind(kKinds[1]); }
TEST(RasterizeScanline, SameAsHalfspaceTiny) { compare_kind(kKinds[2]); }
TEST(RasterizeScanline, SameAsHalfspaceAxisAlignedEdges) { compare_kind(kKinds[3]); }
TEST(RasterizeScanline, SameAsHalfspaceVerticesOnPixelCentresAndHalfPixels) { compare_kind(kKinds[4]); }
TEST(RasterizeScanline, SameAsHalfspaceHuge) {
  compare_kind(kKinds[5]);
  compare_kind(kKinds[6]);
}

TEST(RasterizeScanline, AtLeast100000Triangles) {
  int total = 0;
  for (const Kind& k : kKinds) total += k.count;
  EXPECT_GE(total, 100000);
}

// --- The edge walk -------------------------------------------------------------------------

TEST(RasterizeScanline, EdgeWalkIsTheExactBoundOnEveryRow) {
  // The DDA against the definition of the bound, row after row for thousands of rows: a
  // left edge's x is the first pixel whose centre passes E >= min_inside, a right edge's
  // the last. Edges of every slope, many nearly horizontal (|a| of a few units, so d is
  // small and the remainder hits every value, 0 and d − 1 included, over and over).
  const unsigned seed = 2718;
  std::mt19937 rng(seed);
  std::int64_t rows = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Point p{uniform(rng, -4096 * kS, 4096 * kS), uniform(rng, -4096 * kS, 4096 * kS)};
    const std::int64_t dy = trial % 2 ? uniform(rng, -8, 8) : uniform(rng, -512 * kS, 512 * kS);
    const Point q{p[0] + uniform(rng, -512 * kS, 512 * kS), p[1] + dy};
    const glass::EdgeEquation e = glass::make_edge(p, q);
    if (e.a == 0) continue;
    const int y0 = int(uniform(rng, -4096, 4096));
    glass::scanline::EdgeWalk w = glass::scanline::walk(e, y0);
    for (int y = y0; y < y0 + 2000; ++y, w.step(), ++rows) {
      const std::int64_t cy = y * kS + kS / 2;
      const auto in = [&](std::int64_t x) { return e.at(x * kS + kS / 2, cy) >= e.min_inside; };
      const bool exact = e.a > 0 ? in(w.x) && !in(w.x - 1) : in(w.x) && !in(w.x + 1);
      ASSERT_TRUE(exact && w.r >= 0 && w.r < w.d) << "seed " << seed << ", trial " << trial << ", edge " << str(p) << " - "
                                                  << str(q) << ", row " << y << ": x " << w.x << ", remainder " << w.r
                                                  << " of " << w.d;
    }
  }
  EXPECT_GT(rows, 3000000);
}

// --- The fill rule, through the scanline rasterizer alone ------------------------------

// How many times the scanline rasterizer covered each pixel of the target.
struct Coverage {
  std::vector<int> hits = std::vector<int>(kSize * kSize, 0);
  int at(int x, int y) const { return hits[std::size_t(y * kSize + x)]; }
  void add(const Vertices& v) {
    Triangle<0> t;
    ASSERT_EQ(make_triangle(v, true, t), SetupResult::ok) << str(v[0]) << " " << str(v[1]) << " " << str(v[2]);
    glass::rasterize_scanline(t, kTarget, [&](int x, int y, const EdgeValues&) { ++hits[std::size_t(y * kSize + x)]; });
  }
};

// Every pixel whose centre is inside the axis-aligned rectangle lo–hi (1/256 px; its sides
// off the pixel centres) covered exactly once, every other pixel not at all.
void expect_covers_once(const Coverage& c, const Point& lo, const Point& hi) {
  int reported = 0, inside = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::int64_t cx = x * kS + kS / 2, cy = y * kS + kS / 2;
      const bool in = cx > lo[0] && cx < hi[0] && cy > lo[1] && cy < hi[1];
      inside += in;
      if (c.at(x, y) != (in ? 1 : 0) && reported++ < 5)
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") covered " << c.at(x, y) << " times, its centre "
                      << (in ? "inside" : "outside") << " the region " << str(lo) << " - " << str(hi);
    }
  EXPECT_GT(inside, 0) << "the region holds no pixel centre: the test checks nothing";
}

// A side coordinate on the 1/256 grid that is not a pixel centre.
std::int64_t off_centre(std::mt19937& rng, std::int64_t lo_px, std::int64_t hi_px) {
  std::int64_t v = uniform(rng, lo_px * kS, hi_px * kS);
  if (glass::floor_div(v - kS / 2, kS) * kS + kS / 2 == v) ++v;
  return v;
}

TEST(RasterizeScanline, FanAroundAPixelCentreCoversEachPixelOnce) {
  // A fan from a hub on a pixel centre to points on an axis-aligned rectangle's sides:
  // its corners, random points, and where the rows, columns and diagonals through the
  // hub meet the sides, so that spokes run through pixel centres.
  const unsigned seed = 77;
  std::mt19937 rng(seed);
  for (int fan = 0; fan < 200; ++fan) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", fan " + std::to_string(fan));
    const Point lo{off_centre(rng, 1, 100), off_centre(rng, 1, 100)};
    const Point hi{off_centre(rng, lo[0] / kS + 4, 250), off_centre(rng, lo[1] / kS + 4, 250)};
    const Point hub{uniform(rng, lo[0] / kS + 1, hi[0] / kS - 1) * kS + kS / 2, uniform(rng, lo[1] / kS + 1, hi[1] / kS - 1) * kS + kS / 2};
    if (!(hub[0] > lo[0] && hub[0] < hi[0] && hub[1] > lo[1] && hub[1] < hi[1])) continue;
    std::vector<Point> outer{lo, {hi[0], lo[1]}, hi, {lo[0], hi[1]}};
    for (int k = int(uniform(rng, 0, 12)); k > 0; --k) {
      const std::int64_t x = uniform(rng, lo[0], hi[0]), y = uniform(rng, lo[1], hi[1]);
      outer.push_back(uniform(rng, 0, 1) ? Point{x, uniform(rng, 0, 1) ? lo[1] : hi[1]} : Point{uniform(rng, 0, 1) ? lo[0] : hi[0], y});
    }
    outer.push_back({hub[0], lo[1]}), outer.push_back({hub[0], hi[1]});
    outer.push_back({lo[0], hub[1]}), outer.push_back({hi[0], hub[1]});
    for (const int sx : {-1, 1})
      for (const int sy : {-1, 1}) {  // the diagonal from the hub to whichever side it meets first
        const std::int64_t reach = std::min(sx > 0 ? hi[0] - hub[0] : hub[0] - lo[0], sy > 0 ? hi[1] - hub[1] : hub[1] - lo[1]);
        outer.push_back({hub[0] + sx * reach, hub[1] + sy * reach});
      }
    // Around the hub by angle (exact: the half-plane, then the cross product's sign).
    const auto half = [&](const Point& p) { return p[1] < hub[1] || (p[1] == hub[1] && p[0] > hub[0]) ? 0 : 1; };
    std::sort(outer.begin(), outer.end(), [&](const Point& a, const Point& b) {
      if (half(a) != half(b)) return half(a) < half(b);
      return (a[0] - hub[0]) * (b[1] - hub[1]) - (a[1] - hub[1]) * (b[0] - hub[0]) < 0;
    });
    outer.erase(std::unique(outer.begin(), outer.end()), outer.end());
    Coverage c;
    for (std::size_t k = 0; k < outer.size(); ++k) {
      const Point& a = outer[k];
      const Point& b = outer[(k + 1) % outer.size()];
      c.add(shuffled(rng, {hub, a, b}));
    }
    EXPECT_EQ(c.at(int(hub[0] / kS), int(hub[1] / kS)), 1) << "the hub's pixel";
    expect_covers_once(c, lo, hi);
    if (testing::Test::HasFailure()) return;
  }
}

TEST(RasterizeScanline, GridsOnHalfPixelsCoverEachPixelOnce) {
  // A grid of cells over an axis-aligned rectangle (sides off the pixel centres), its
  // vertices on the half-pixel lattice and jittered by half pixels, each cell split along
  // a random diagonal, each triangle in a random winding: shared edges through pixel
  // centres everywhere, and each pixel inside covered once.
  const unsigned seed = 8080;
  std::mt19937 rng(seed);
  int triangles = 0;
  for (int grid = 0; grid < 60; ++grid) {
    const int nx = int(uniform(rng, 2, 20)), ny = int(uniform(rng, 2, 20));
    const std::int64_t cell = uniform(rng, 3, 10) * kS, jitter = cell >= 5 * kS ? 2 : 1;  // in half pixels
    const Point lo{off_centre(rng, 2, 20), off_centre(rng, 2, 20)};
    const Point hi{lo[0] + nx * cell + uniform(rng, 1, kS - 1), lo[1] + ny * cell + uniform(rng, 1, kS - 1)};
    SCOPED_TRACE("seed " + std::to_string(seed) + ", grid " + std::to_string(grid) + ": " + std::to_string(nx) + "x" +
                 std::to_string(ny) + " cells of " + std::to_string(cell / kS) + " px over " + str(lo) + " - " + str(hi));
    std::vector<Point> v;
    for (int iy = 0; iy <= ny; ++iy)
      for (int ix = 0; ix <= nx; ++ix) {
        // Interior lines on the half-pixel lattice, jittered; the sides stay straight.
        const auto line = [&](int i, int n, std::int64_t a, std::int64_t b) {
          if (i == 0) return a;
          if (i == n) return b;
          return glass::floor_div(a + i * cell, kS / 2) * (kS / 2) + uniform(rng, -jitter, jitter) * (kS / 2);
        };
        v.push_back({line(ix, nx, lo[0], hi[0]), line(iy, ny, lo[1], hi[1])});
      }
    const auto index = [&](int ix, int iy) { return std::size_t(iy * (nx + 1) + ix); };
    const auto cross = [](const Point& o, const Point& a, const Point& b) {
      return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    };
    Coverage c;
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix) {
        const Point &a = v[index(ix, iy)], &b = v[index(ix + 1, iy)], &d = v[index(ix + 1, iy + 1)], &e = v[index(ix, iy + 1)];
        // The premise: a strictly convex cell (both diagonals split it into positive halves).
        ASSERT_TRUE(cross(a, b, d) > 0 && cross(a, d, e) > 0 && cross(a, b, e) > 0 && cross(b, d, e) > 0) << "a fold-over";
        if (uniform(rng, 0, 1))
          c.add(shuffled(rng, {a, b, d})), c.add(shuffled(rng, {a, d, e}));
        else
          c.add(shuffled(rng, {a, b, e})), c.add(shuffled(rng, {b, d, e}));
        triangles += 2;
      }
    expect_covers_once(c, lo, hi);
    if (testing::Test::HasFailure()) return;
  }
  EXPECT_GE(triangles, 5000);
}

// --- Order and contract ------------------------------------------------------------------

TEST(RasterizeScanline, EmitsRowsTopToBottomEachLeftToRightWithExactEdgeValues) {
  // Independently of the half-space rasterizer: each emitted pixel is in the rectangle and
  // the bounds, its edge values are E_i at its centre exactly and pass the top-left rule,
  // and the pixels come in row order, each row left to right.
  const unsigned seed = 12;
  std::mt19937 rng(seed);
  int emitted = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vertices v = shuffled(rng, trial % 3 == 2 ? huge(rng) : trial % 3 ? sliver(rng) : ordinary(rng));
    Triangle<0> t;
    if (make_triangle(v, trial % 3 != 2, t) != SetupResult::ok) continue;
    const Rect b = t.bounds;
    const int x0 = int(uniform(rng, b.x0 - 5, b.x1)), y0 = int(uniform(rng, b.y0 - 5, b.y1));
    for (const Rect& r : {Rect{x0, y0, x0 + int(uniform(rng, 1, 300)), y0 + int(uniform(rng, 1, 300))}, kTarget}) {
      if (trial % 3 == 2 && r == kTarget) continue;
      SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial) + ", rect " + str(r) + ", " + str(t));
      int last_x = 0, last_y = std::numeric_limits<int>::min();
      glass::rasterize_scanline(t, r, [&](int x, int y, const EdgeValues& e) {
        ++emitted;
        ASSERT_TRUE(r.contains(x, y) && b.contains(x, y)) << "(" << x << ", " << y << ") outside";
        ASSERT_TRUE(y > last_y || (y == last_y && x > last_x)) << "(" << x << ", " << y << ") after (" << last_x << ", " << last_y << ")";
        last_x = x, last_y = y;
        for (std::size_t i = 0; i < 3; ++i) {
          ASSERT_EQ(e[i], t.edges[i].at(x * kS + kS / 2, y * kS + kS / 2)) << "E_" << i << " at (" << x << ", " << y << ")";
          ASSERT_GE(e[i], t.edges[i].min_inside) << "E_" << i << " at (" << x << ", " << y << ")";
        }
      });
      if (testing::Test::HasFatalFailure()) return;
    }
  }
  EXPECT_GT(emitted, 100000);
}

}  // namespace
