// The fill rule (rasterizer/pipeline/rasterize_halfspace.hpp with setup.hpp's edges): a
// pixel centre is covered when it is inside all three edges, and a centre on an edge
// goes to the triangle for which that edge is a top or left edge. So triangles that tile
// a region cover each pixel centre inside it exactly once: no cracks, no double hits.
//
// Vertices are given in window pixels on the 1/256 grid, so the test knows exactly where
// setup puts them; on a 256×256 viewport the conversion to NDC and back is exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "glass.hpp"
#include "pipeline/rasterize_halfspace.hpp"

namespace {

using glass::Cull;
using glass::Rect;
using glass::SetupResult;
using glass::Triangle;
using glm::dvec2;

constexpr int kSize = 256;
constexpr double kSubpixel = 1.0 / glass::kSubpixelScale;
const Rect kTarget{0, 0, kSize, kSize};

dvec2 snap(dvec2 p) { return glm::round(p * double(glass::kSubpixelScale)) * kSubpixel; }

glass::vec4 to_clip(dvec2 p) { return {float(2 * p.x / kSize - 1), float(1 - 2 * p.y / kSize), 0.5f, 1}; }

std::string str(dvec2 p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

// Sets up triangle (a, b, c), given on the 1/256 grid in window pixels, with Cull::none.
SetupResult make_triangle(dvec2 a, dvec2 b, dvec2 c, Triangle<0>& t) {
  const SetupResult r = glass::setup_triangle<0>({to_clip(a), {}}, {to_clip(b), {}}, {to_clip(c), {}}, {}, kTarget,
                                                 Cull::none, t);
  // The premise of every test here: setup snapped the vertices where we put them.
  for (const dvec2& p : {a, b, c}) {
    const std::array<std::int64_t, 2> w{std::int64_t(p.x * glass::kSubpixelScale), std::int64_t(p.y * glass::kSubpixelScale)};
    if (snap(p) != p || std::find(t.window.begin(), t.window.end(), w) == t.window.end())
      ADD_FAILURE() << "vertex " << str(p) << " is not where setup put it";
  }
  return r;
}

// How many times each pixel was covered.
struct Coverage {
  std::vector<int> hits = std::vector<int>(kSize * kSize, 0);
  int& at(int x, int y) { return hits[std::size_t(y * kSize + x)]; }
  int at(int x, int y) const { return hits[std::size_t(y * kSize + x)]; }

  // Adds triangle (a, b, c); false when setup rejected it.
  bool add(dvec2 a, dvec2 b, dvec2 c) {
    Triangle<0> t;
    if (make_triangle(a, b, c, t) != SetupResult::ok) return false;
    glass::rasterize_halfspace(t, kTarget, [&](int x, int y, const glass::EdgeValues&) { ++at(x, y); });
    return true;
  }
};

double cross(dvec2 a, dvec2 b) { return a.x * b.y - a.y * b.x; }

// The signed distance of p inside convex polygon `poly` (either winding): positive
// inside, negative outside. Exact in sign for coordinates on the 1/256 grid.
double inside_distance(const std::vector<dvec2>& poly, dvec2 p) {
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) area += cross(poly[i], poly[(i + 1) % poly.size()]);
  double d = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    d = std::min(d, (area > 0 ? 1 : -1) * cross(b - a, p - a) / glm::length(b - a));
  }
  return d;
}

// Checks the tiling property for the convex region `poly`: no pixel covered twice, and
// every pixel whose centre is inside by more than `margin` covered exactly once; those
// outside by more than `margin` not at all. Reports the first few offenders.
void expect_tiled(const Coverage& c, const std::vector<dvec2>& poly, double margin) {
  // Beyond the polygon's bounding box (plus a pixel) nothing may be covered; inside it,
  // each pixel centre is classified.
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (const dvec2& p : poly) lo_x = std::min(lo_x, p.x), lo_y = std::min(lo_y, p.y), hi_x = std::max(hi_x, p.x), hi_y = std::max(hi_y, p.y);
  const Rect box{int(lo_x) - 1, int(lo_y) - 1, int(hi_x) + 2, int(hi_y) + 2};
  int reported = 0, inside = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const int n = c.at(x, y);
      if (!box.contains(x, y)) {
        if (n != 0 && reported++ < 5) ADD_FAILURE() << "pixel (" << x << ", " << y << ") far outside, covered " << n << " times";
        continue;
      }
      const double d = inside_distance(poly, {x + 0.5, y + 0.5});
      const bool ok = n <= 1 && (d <= margin || n == 1) && (d >= -margin || n == 0);
      if (d > margin) ++inside;
      if (!ok && reported++ < 5)
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") covered " << n << " times, its centre "
                      << (d > 0 ? "inside" : "outside") << " the region by " << std::abs(d) << " px";
    }
  EXPECT_GT(inside, 0) << "the region holds no pixel centre: the test checks nothing";
}

// --- Two triangles sharing an edge through pixel centres ----------------------------

struct SharedEdgeCase {
  const char* name;
  dvec2 v[4];  // a convex quad, split along its diagonal v0–v2
};

const SharedEdgeCase kSharedEdges[] = {
    {"horizontal at y = 10.5", {{2, 10.5}, {15, 3}, {28.5, 10.5}, {14, 19.25}}},
    {"vertical at x = 10.5", {{10.5, 2}, {20, 12}, {10.5, 28.75}, {1, 15}}},
    {"diagonal, slope 2/3", {{2.5, 2.5}, {30, 4}, {32.5, 22.5}, {5, 25}}},
    {"diagonal, slope -1", {{40.5, 5.5}, {40, 36}, {10.5, 35.5}, {12, 4}}},
    {"shallow, slope 1/7", {{3.5, 50.5}, {40, 45}, {73.5, 60.5}, {30, 70.125}}},
    {"steep, slope -5", {{100.5, 10.5}, {110, 40}, {92.5, 50.5}, {90.25, 20}}},
};

TEST(RasterizeHalfspace, SharedEdgeThroughPixelCentresIsCoveredOnce) {
  for (const SharedEdgeCase& q : kSharedEdges) {
    // On the edge v0–v2, pixel centres strictly between its ends: the test needs some.
    int on_edge = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const dvec2 p{x + 0.5, y + 0.5};
        if (cross(q.v[2] - q.v[0], p - q.v[0]) == 0 && glm::dot(p - q.v[0], q.v[2] - q.v[0]) > 0 &&
            glm::dot(p - q.v[2], q.v[0] - q.v[2]) > 0)
          ++on_edge;
      }
    ASSERT_GE(on_edge, 5) << q.name;
    // The two triangles' vertex orders: both windings, mixed, rotated, the other draw order.
    const int orders[][2][3] = {{{0, 1, 2}, {0, 2, 3}}, {{2, 1, 0}, {3, 2, 0}}, {{0, 1, 2}, {3, 2, 0}},
                                {{1, 2, 0}, {2, 3, 0}}, {{0, 2, 3}, {0, 1, 2}}, {{2, 0, 1}, {3, 0, 2}}};
    for (const auto& order : orders) {
      SCOPED_TRACE(std::string(q.name) + ", order " + std::to_string(&order - orders));
      const dvec2* v = q.v;
      Coverage c;
      for (const auto& t : order) ASSERT_TRUE(c.add(v[t[0]], v[t[1]], v[t[2]]));
      expect_tiled(c, {v[0], v[1], v[2], v[3]}, 0);
    }
  }
}

// --- Top and left edges --------------------------------------------------------------

struct EdgeCase {
  const char* name;
  dvec2 a, b, c;  // the edge a–b passes through the centre of pixel (px, py)
  int px, py;
  bool covered;
};

const EdgeCase kEdges[] = {
    {"top edge (triangle below)", {10.5, 5.5}, {20.5, 5.5}, {15.5, 12}, 12, 5, true},
    {"bottom edge (triangle above)", {10.5, 5.5}, {20.5, 5.5}, {15.5, 0.5}, 12, 5, false},
    {"left edge (triangle to the right)", {10.5, 2.5}, {10.5, 20.5}, {18, 11}, 10, 11, true},
    {"right edge (triangle to the left)", {10.5, 2.5}, {10.5, 20.5}, {3, 11}, 10, 11, false},
    {"slanted left edge", {10.5, 2.5}, {16.5, 20.5}, {30, 5}, 12, 8, true},
    {"slanted right edge", {10.5, 2.5}, {16.5, 20.5}, {2, 18}, 12, 8, false},
    {"slanted left edge, leaning left", {20.5, 2.5}, {14.5, 20.5}, {30, 18}, 18, 8, true},
    {"slanted right edge, leaning left", {20.5, 2.5}, {14.5, 20.5}, {4, 5}, 18, 8, false},
};

TEST(RasterizeHalfspace, CentreOnTopOrLeftEdgeIsCoveredOnBottomOrRightIsNot) {
  for (const EdgeCase& e : kEdges) {
    for (const bool reversed : {false, true}) {  // the rule does not depend on the vertex order
      SCOPED_TRACE(std::string(e.name) + (reversed ? ", reversed" : ""));
      Coverage c;
      ASSERT_TRUE(reversed ? c.add(e.c, e.b, e.a) : c.add(e.a, e.b, e.c));
      EXPECT_EQ(c.at(e.px, e.py), e.covered ? 1 : 0);
    }
  }
}

TEST(RasterizeHalfspace, VertexOnAPixelCentre) {
  // A pixel centre at a vertex is covered when both edges meeting there claim it: at the
  // top-left corner of an upright right triangle (a top and a left edge), not at its
  // bottom-right one.
  Coverage c;
  ASSERT_TRUE(c.add({10.5, 10.5}, {20.5, 10.5}, {10.5, 20.5}));
  EXPECT_EQ(c.at(10, 10), 1);
  Coverage d;
  ASSERT_TRUE(d.add({20.5, 20.5}, {10.5, 20.5}, {20.5, 10.5}));
  EXPECT_EQ(d.at(20, 20), 0);
}

// --- A fan around a vertex at a pixel centre -----------------------------------------

TEST(RasterizeHalfspace, FanAroundAPixelCentre) {
  const dvec2 centre{100.5, 100.5};
  const unsigned seed = 99;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi);
  std::bernoulli_distribution flip(0.5);
  for (int n = 3; n <= 16; ++n) {
    for (int pass = 0; pass < 3; ++pass) {  // spokes along the axes, then two random turns
      const double offset = pass == 0 ? 0 : angle(rng);
      const double radius = pass == 2 ? 7.3 : 60;
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(n) + " triangles, offset " +
                   std::to_string(offset) + ", radius " + std::to_string(radius));
      std::vector<dvec2> outer;
      for (int k = 0; k < n; ++k) {
        const double a = offset + 2 * std::numbers::pi * k / n;
        outer.push_back(snap(centre + radius * dvec2(std::cos(a), std::sin(a))));
      }
      Coverage c;
      for (int k = 0; k < n; ++k) {
        const dvec2 a = outer[std::size_t(k)], b = outer[std::size_t((k + 1) % n)];
        ASSERT_TRUE(flip(rng) ? c.add(centre, a, b) : c.add(b, a, centre));
      }
      EXPECT_EQ(c.at(100, 100), 1) << "the shared vertex's pixel";
      expect_tiled(c, outer, 0);
    }
  }
}

// --- Random meshes tiling a rectangle ------------------------------------------------

struct Mesh {
  std::vector<dvec2> vertices;
  std::vector<std::array<std::size_t, 3>> triangles;
};

// A grid of nx × ny cells over [x0, x1] × [y0, y1]: interior vertices jittered in both
// directions, boundary vertices along their side only, corners fixed. Each cell is split
// along a random diagonal; each triangle gets a random winding. `transform` maps the
// unsnapped vertices (identity, or a rotation) before they are snapped.
template <class Transform>
Mesh jittered_grid(std::mt19937& rng, double x0, double y0, double x1, double y1, int nx, int ny, double jitter,
                   Transform transform) {
  std::uniform_real_distribution<double> j(-jitter, jitter);
  std::bernoulli_distribution coin(0.5);
  Mesh m;
  for (int iy = 0; iy <= ny; ++iy)
    for (int ix = 0; ix <= nx; ++ix) {
      dvec2 p{x0 + (x1 - x0) * ix / nx, y0 + (y1 - y0) * iy / ny};
      if (ix > 0 && ix < nx) p.x += j(rng);
      if (iy > 0 && iy < ny) p.y += j(rng);
      m.vertices.push_back(snap(transform(p)));
    }
  const auto index = [&](int ix, int iy) { return std::size_t(iy * (nx + 1) + ix); };
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const std::size_t a = index(ix, iy), b = index(ix + 1, iy), c = index(ix + 1, iy + 1), d = index(ix, iy + 1);
      std::array<std::size_t, 3> t0{a, b, c}, t1{a, c, d};
      if (coin(rng)) t0 = {a, b, d}, t1 = {b, c, d};
      if (coin(rng)) std::swap(t0[1], t0[2]);
      if (coin(rng)) std::swap(t1[1], t1[2]);
      m.triangles.push_back(t0);
      m.triangles.push_back(t1);
    }
  return m;
}

// A grid whose triangles all keep their orientation (no fold-over), before the random
// windings: the premise that the mesh tiles the rectangle.
bool is_valid(const Mesh& m, int nx, int ny) {
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const dvec2 a = m.vertices[std::size_t(iy * (nx + 1) + ix)], b = m.vertices[std::size_t(iy * (nx + 1) + ix + 1)];
      const dvec2 c = m.vertices[std::size_t((iy + 1) * (nx + 1) + ix + 1)], d = m.vertices[std::size_t((iy + 1) * (nx + 1) + ix)];
      // Both diagonals' triangles positive: the cell is a strictly convex quad.
      if (!(cross(b - a, c - a) > 0 && cross(c - a, d - a) > 0 && cross(b - a, d - a) > 0 && cross(c - b, d - b) > 0))
        return false;
    }
  return true;
}

// A coordinate on the 1/256 grid that is not a half-integer, so no pixel centre lies on it.
double off_centre(std::mt19937& rng, int lo, int hi) {
  std::uniform_int_distribution<int> pixel(lo, hi), sub(0, glass::kSubpixelScale - 1);
  int s = sub(rng);
  if (s == glass::kSubpixelScale / 2) ++s;
  return pixel(rng) + s * kSubpixel;
}

struct GridParams {
  double x0, y0, x1, y1, jitter;
  int nx, ny;
  std::string describe() const {
    std::ostringstream out;
    out << nx << "x" << ny << " cells over [" << x0 << ", " << x1 << "] x [" << y0 << ", " << y1 << "], jitter " << jitter;
    return out.str();
  }
};

// Random grid parameters: cells from about 0.6 to 12 pixels, jitter sub-pixel or nearly a
// quarter of a cell (several pixels for large cells); the rectangle at most about
// `extent` pixels a side.
GridParams random_grid(std::mt19937& rng, int origin_lo, int origin_hi, double extent) {
  const double cells[] = {0.6, 1.3, 2.7, 5, 8.5, 12};
  std::uniform_int_distribution<int> pick(0, 5), count(3, 24);
  std::bernoulli_distribution sub_pixel(0.5);
  GridParams g;
  const double cell = cells[pick(rng)];
  g.nx = std::min(count(rng), int(extent / cell));
  g.ny = std::min(count(rng), int(extent / cell));
  g.x0 = off_centre(rng, origin_lo, origin_hi);
  g.y0 = off_centre(rng, origin_lo, origin_hi);
  g.x1 = off_centre(rng, int(g.x0 + g.nx * cell), int(g.x0 + g.nx * cell));
  g.y1 = off_centre(rng, int(g.y0 + g.ny * cell), int(g.y0 + g.ny * cell));
  // Under a quarter of the actual cell, so that no cell folds over.
  const double actual = std::min((g.x1 - g.x0) / g.nx, (g.y1 - g.y0) / g.ny);
  g.jitter = std::min(sub_pixel(rng) ? 0.45 : 0.24 * actual, 0.24 * actual);
  return g;
}

TEST(RasterizeHalfspace, JitteredGridsTileTheirRectangle) {
  const unsigned seed = 31337;
  std::mt19937 rng(seed);
  int triangles = 0;
  for (int grid = 0; grid < 40; ++grid) {
    const GridParams g = random_grid(rng, 2, 100, 150);
    SCOPED_TRACE("seed " + std::to_string(seed) + ", grid " + std::to_string(grid) + ": " + g.describe());
    const Mesh m = jittered_grid(rng, g.x0, g.y0, g.x1, g.y1, g.nx, g.ny, g.jitter, [](dvec2 p) { return p; });
    ASSERT_TRUE(is_valid(m, g.nx, g.ny)) << "the generator made a fold-over";
    Coverage c;
    for (const auto& t : m.triangles)
      ASSERT_TRUE(c.add(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
    triangles += int(m.triangles.size());
    // The sides are off the half-integers, so every pixel is strictly inside or outside.
    expect_tiled(c, {{g.x0, g.y0}, {g.x1, g.y0}, {g.x1, g.y1}, {g.x0, g.y1}}, 0);
    if (testing::Test::HasFailure()) return;
  }
  EXPECT_GE(triangles, 5000);
}

TEST(RasterizeHalfspace, RotatedJitteredGridsTileTheirRectangle) {
  const unsigned seed = 4242;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), shift(-10, 10);
  int triangles = 0, rejected = 0;
  for (int grid = 0; grid < 40;) {
    const GridParams g = random_grid(rng, 70, 80, 110);
    const double turn = angle(rng);
    // Drawn one call at a time, last first (GCC's order), so a seed names the same grids under GCC and clang.
    const double dy = shift(rng), dx = shift(rng);
    const dvec2 pivot = dvec2((g.x0 + g.x1) / 2 + dx, (g.y0 + g.y1) / 2 + dy);
    const auto rotate = [&](dvec2 p) {
      const dvec2 d = p - pivot;
      return pivot + dvec2(std::cos(turn) * d.x - std::sin(turn) * d.y, std::sin(turn) * d.x + std::cos(turn) * d.y);
    };
    std::ostringstream trace;
    trace << "seed " << seed << ", grid " << grid << ": " << g.describe() << ", rotated by " << turn << " about "
          << str(pivot);
    SCOPED_TRACE(trace.str());
    const Mesh m = jittered_grid(rng, g.x0, g.y0, g.x1, g.y1, g.nx, g.ny, g.jitter, rotate);
    // Snapping after the rotation can flatten the thinnest triangles of the smallest
    // cells; such a grid does not tile and is not the test's business.
    if (!is_valid(m, g.nx, g.ny)) {  // (a rotation keeps the orientation is_valid checks)
      ASSERT_LE(++rejected, 4) << "too many grids fold over when snapped";
      continue;
    }
    ++grid;
    Coverage c;
    for (const auto& t : m.triangles)
      ASSERT_TRUE(c.add(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
    triangles += int(m.triangles.size());
    // The boundary vertices moved up to √2/512 px when snapped: only centres more than
    // 1/256 px inside (or outside) the exact rotated rectangle are decided.
    const std::vector<dvec2> rect{rotate({g.x0, g.y0}), rotate({g.x1, g.y0}), rotate({g.x1, g.y1}), rotate({g.x0, g.y1})};
    for (const dvec2& p : rect) ASSERT_TRUE(p.x > 0 && p.y > 0 && p.x < kSize && p.y < kSize) << str(p);
    expect_tiled(c, rect, kSubpixel);
    if (testing::Test::HasFailure()) return;
  }
  EXPECT_GE(triangles, 5000);
}

// --- The rectangle the caller passes ----------------------------------------------------

TEST(RasterizeHalfspace, TilesTogetherEmitWhatOneCallEmits) {
  // Rasterizing rectangle by rectangle (as tiles would) emits the same pixels with the
  // same edge values as one call over the target, each pixel inside its own tile, in the
  // documented order: 8x8 blocks row by row, in a block rows top to bottom, left to right.
  const unsigned seed = 5;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-20, kSize + 20);
  // Per pixel, the edge values emitted there (none: not emitted).
  std::vector<std::optional<glass::EdgeValues>> whole(kSize * kSize), tiled(kSize * kSize);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    Triangle<0> t;
    const dvec2 a = snap({coord(rng), coord(rng)}), b = snap({coord(rng), coord(rng)}), c = snap({coord(rng), coord(rng)});
    if (glass::setup_triangle<0>({to_clip(a), {}}, {to_clip(b), {}}, {to_clip(c), {}}, {}, kTarget, Cull::none, t) !=
        SetupResult::ok)
      continue;
    std::fill(whole.begin(), whole.end(), std::nullopt);
    std::fill(tiled.begin(), tiled.end(), std::nullopt);
    glass::rasterize_halfspace(t, kTarget, [&](int x, int y, const glass::EdgeValues& e) {
      const std::int64_t cx = x * glass::kSubpixelScale + glass::kSubpixelScale / 2,
                         cy = y * glass::kSubpixelScale + glass::kSubpixelScale / 2;
      for (int i = 0; i < 3; ++i) ASSERT_EQ(e[std::size_t(i)], t.edges[std::size_t(i)].at(cx, cy));
      ASSERT_FALSE(whole[std::size_t(y * kSize + x)]) << "pixel emitted twice";
      whole[std::size_t(y * kSize + x)] = e;
    });
    for (int ty = 0; ty < kSize; ty += 23)
      for (int tx = 0; tx < kSize; tx += 37) {
        const Rect tile{tx, ty, std::min(tx + 37, kSize), std::min(ty + 23, kSize)};
        std::array<int, 4> last{-1, -1, -1, -1};  // (block row, block column, y, x) of the last pixel
        glass::rasterize_halfspace(t, tile, [&](int x, int y, const glass::EdgeValues& e) {
          ASSERT_TRUE(tile.contains(x, y));
          const std::array<int, 4> key{y / glass::kCoverageBlock, x / glass::kCoverageBlock, y, x};
          ASSERT_LT(last, key) << "order";
          last = key;
          ASSERT_FALSE(tiled[std::size_t(y * kSize + x)]) << "pixel emitted twice";
          tiled[std::size_t(y * kSize + x)] = e;
        });
      }
    ASSERT_TRUE(tiled == whole) << "the tiles emitted other pixels or edge values than one call";
  }
}

TEST(RasterizeHalfspace, BlocksEmitExactlyWhatTestingEveryPixelEmits) {
  // The 8x8 block skipping and accepting is an optimisation only: against the definition
  // (every pixel of rect ∩ bounds tested on its own), for big triangles (many blocks fully in
  // or out), small ones and slivers, in rectangles that are not block-aligned.
  const unsigned seed = 11;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-60, kSize + 60), jitter(-3, 3);
  std::uniform_int_distribution<int> edge(0, kSize);
  const auto jitter2 = [&] {  // drawn one call at a time, last first (GCC's order), so a seed names the same
    const double y = jitter(rng), x = jitter(rng);  // triangles under GCC and clang (braces are in order already)
    return dvec2(x, y);
  };
  int triangles = 0;
  std::size_t pixels = 0;
  for (int trial = 0; trial < 600; ++trial) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    const dvec2 a = snap({coord(rng), coord(rng)});
    const dvec2 b = trial % 3 == 0 ? snap(a + jitter2()) : snap({coord(rng), coord(rng)});
    const dvec2 c = trial % 5 == 0 ? snap(b + (b - a) * 0.5 + jitter2() * 0.01) : snap({coord(rng), coord(rng)});
    Triangle<0> t;
    if (glass::setup_triangle<0>({to_clip(a), {}}, {to_clip(b), {}}, {to_clip(c), {}}, {}, kTarget, Cull::none, t) !=
        SetupResult::ok)
      continue;
    ++triangles;
    int x0 = edge(rng), x1 = edge(rng), y0 = edge(rng), y1 = edge(rng);
    if (trial % 4 == 0) x0 = 0, y0 = 0, x1 = kSize, y1 = kSize;
    const Rect rect{std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1)};
    std::vector<std::array<std::int64_t, 5>> expected, got;
    const Rect r = glass::intersect(t.bounds, rect);
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        const std::int64_t cx = x * glass::kSubpixelScale + glass::kSubpixelScale / 2,
                           cy = y * glass::kSubpixelScale + glass::kSubpixelScale / 2;
        std::array<std::int64_t, 3> e;
        bool in = true;
        for (int i = 0; i < 3; ++i) {
          e[std::size_t(i)] = t.edges[std::size_t(i)].at(cx, cy);
          in = in && e[std::size_t(i)] >= t.edges[std::size_t(i)].min_inside;
        }
        if (in) expected.push_back({y, x, e[0], e[1], e[2]});
      }
    glass::rasterize_halfspace(t, rect, [&](int x, int y, const glass::EdgeValues& e) {
      got.push_back({y, x, e[0], e[1], e[2]});
    });
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, expected);
    pixels += expected.size();
  }
  EXPECT_GE(triangles, 500);
  EXPECT_GT(pixels, std::size_t(64 * 1000));  // big triangles: whole blocks inside, the accept path exercised
}

}  // namespace
