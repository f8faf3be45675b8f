// Scanline rasterization, the classic algorithm (Foley, van Dam, Feiner & Hughes,
// "Computer Graphics: Principles and Practice", 2nd ed., §3.6 "Filling polygons";
// Heckbert, "Fundamentals of Texture Mapping and Image Warping", 1989, its scan
// conversion of polygons): sort the vertices by y, walk the left and the right edge down the
// triangle one row of pixel centres at a time, and fill each row's span between them.
//
// It is the alternative to rasterize_halfspace.hpp and keeps its contract bit for bit:
// the same snapped vertices, the same edge equations E_i = a·x + b·y + c and the same
// top-left rule (E_i >= min_inside), so it emits exactly the same pixels with exactly the
// same edge values; only the work differs (no pixel outside the triangle is visited) and
// the order (here rows top to bottom, each left to right; there 8x8 blocks).
// tests/rasterize_scanline_test.cpp compares the two on random triangles.
//
// The span ends are exact. On the row whose centre is cy, pixel x has its centre at
// x·256 + 128, where edge i is E_i(x) = A·x + B(cy) with A = 256·a, B(cy) = E_i(128, cy).
// Inside it means A·x + B >= m (m = min_inside), that is
//   a left edge  (a > 0):  x >= ceil((m − B) / A)  = floor((m − B + A − 1) / A),
//   a right edge (a < 0):  x <= floor((B − m) / −A),
//   a horizontal edge (a = 0): every x or none, as B >= m.
// From one row to the next B grows by 256·b, so each bound is floor(n / d) with n
// stepping by a constant s and d > 0 fixed: an integer DDA (the numerator/denominator
// edge increment of Foley–van Dam §3.6's LeftEdgeScan, Bresenham style) keeps floor(n / d)
// and the remainder n − d·floor(n / d) in [0, d), and steps them by floor(s / d) and its
// remainder, carrying one when the remainder reaches d. One division per edge, none per
// row, no rounding: the walked bound is the divided one on every row.
//
// Why two edges suffice: above the middle vertex's row the triangle is the wedge of the
// long edge and the upper short edge, and the lower short edge cannot cut it. A point of
// that wedge is s0 + α(s1 − s0) + β(s2 − s0) with α, β >= 0 (s0, s1, s2 the vertices top
// to bottom); y < s1.y forces α + β < 1, strictly inside the third edge: E > 0, so
// E >= 1 >= min_inside. Below the middle vertex's row the same holds for the wedge at
// s2. Only the row through the middle vertex, where both short edges meet, takes all
// three. The long edge is never horizontal (the area is positive); a short edge is only
// at a flat top or bottom, and then only that one row needs it.
//
// Magnitudes: window coordinates stay within ±2^19 px = ±2^27 in 1/256 px (setup.hpp), so
// |a|, |b| < 2^28, |E| < 2^58, d = 256·|a| < 2^36 and every n, s, quotient and remainder
// stays below 2^59 (2^61 even at the ±2^20 px setup's check lets through): int64
// throughout, no __int128.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

#include "rasterize_halfspace.hpp"  // EdgeValues
#include "rect.hpp"
#include "setup.hpp"

namespace glass {

namespace scanline {

// A span end no edge has set yet (no edge sets one so far out: |n / d| < 2^59 / 256).
inline constexpr std::int64_t kNoBound = std::numeric_limits<std::int64_t>::max();

// One edge's span bound, row by row: x = floor(n / d), r = n − x·d in [0, d).
struct EdgeWalk {
  std::int64_t x = 0, r = 0;
  std::int64_t dx = 0, dr = 0;  // the per-row step s of n, split the same way: s = dx·d + dr
  std::int64_t d = 1;
  void step() {
    x += dx;
    r += dr;
    if (r >= d) r -= d, ++x;  // (x·d + r) + (dx·d + dr) with r + dr in [0, 2d)
  }
};

inline std::int64_t row_centre(int y) { return std::int64_t(y) * kSubpixelScale + kSubpixelScale / 2; }

// The walk of the bound edge e (a != 0) sets, starting on row y: for a left edge
// (a > 0) the first covered x, for a right edge (a < 0) the last.
inline EdgeWalk walk(const EdgeEquation& e, int y) {
  const std::int64_t big_a = e.a * kSubpixelScale, big_b = e.at(kSubpixelScale / 2, row_centre(y));
  std::int64_t n, s;
  EdgeWalk w;
  if (big_a > 0) {
    w.d = big_a;
    n = e.min_inside - big_b + big_a - 1;
    s = -e.b * kSubpixelScale;
  } else {
    w.d = -big_a;
    n = big_b - e.min_inside;
    s = e.b * kSubpixelScale;
  }
  w.x = floor_div(n, w.d);
  w.r = n - w.x * w.d;
  w.dx = floor_div(s, w.d);
  w.dr = s - w.dx * w.d;
  return w;
}

// Narrows [lo, hi] to what edge e allows on the row whose centre is cy (any a), by one
// exact division: for the one row through the middle vertex.
inline void clip_span(const EdgeEquation& e, std::int64_t cy, std::int64_t& lo, std::int64_t& hi) {
  if (e.a == 0) {
    if (e.at(0, cy) < e.min_inside) lo = kNoBound, hi = -kNoBound;  // and stays empty
    return;
  }
  const std::int64_t big_a = e.a * kSubpixelScale, big_b = e.at(kSubpixelScale / 2, cy);
  if (big_a > 0)
    lo = std::max(lo, floor_div(e.min_inside - big_b + big_a - 1, big_a));
  else
    hi = std::min(hi, floor_div(big_b - e.min_inside, -big_a));
}

}  // namespace scanline

// Calls emit(x, y, edge_values) for each pixel in `rect` whose centre the triangle covers,
// rows top to bottom, each left to right: the pixels and edge values of rasterize_halfspace.
template <int N, class Emit>
void rasterize_scanline(const Triangle<N>& t, const Rect& rect, Emit&& emit) {
  const Rect r = intersect(t.bounds, rect);
  if (r.empty()) return;
  // The vertices top to bottom (ties in any order): s[0] top, s[1] middle, s[2] bottom.
  std::array<int, 3> s{0, 1, 2};
  const auto y_of = [&](int i) { return t.window[std::size_t(i)][1]; };
  if (y_of(s[1]) < y_of(s[0])) std::swap(s[0], s[1]);
  if (y_of(s[2]) < y_of(s[1])) std::swap(s[1], s[2]);
  if (y_of(s[1]) < y_of(s[0])) std::swap(s[0], s[1]);
  // The edge between vertices i and j is the one opposite the third, 3 − i − j.
  const auto edge = [&](int i, int j) -> const EdgeEquation& { return t.edges[std::size_t(3 - i - j)]; };
  const EdgeEquation& long_edge = edge(s[0], s[2]);
  const EdgeEquation& upper = edge(s[0], s[1]);
  const EdgeEquation& lower = edge(s[1], s[2]);
  // The long edge spans every row, so it is the left edge (a > 0) or the right one for
  // the whole triangle, and the short edges are on the other side.
  const bool long_is_left = long_edge.a > 0;
  const std::int64_t y_mid = y_of(s[1]);

  const auto fill = [&](int y, std::int64_t lo, std::int64_t hi) {
    lo = std::max<std::int64_t>(lo, r.x0);
    hi = std::min<std::int64_t>(hi, r.x1 - 1);
    if (lo > hi) return;
    const std::int64_t cx = lo * kSubpixelScale + kSubpixelScale / 2, cy = scanline::row_centre(y);
    EdgeValues e{t.edges[0].at(cx, cy), t.edges[1].at(cx, cy), t.edges[2].at(cx, cy)};
    const std::int64_t s0 = t.edges[0].a * kSubpixelScale, s1 = t.edges[1].a * kSubpixelScale,
                       s2 = t.edges[2].a * kSubpixelScale;
    for (int x = int(lo); x <= int(hi); ++x) {
      emit(x, y, e);
      e[0] += s0, e[1] += s1, e[2] += s2;
    }
  };
  const auto walk_rows = [&](scanline::EdgeWalk& along_long, const EdgeEquation& short_edge, int& y, int y_end) {
    if (y >= y_end) return;
    scanline::EdgeWalk along_short = scanline::walk(short_edge, y);
    for (; y < y_end; ++y, along_long.step(), along_short.step())
      long_is_left ? fill(y, along_long.x, along_short.x) : fill(y, along_short.x, along_long.x);
  };

  // The first row whose centre is at or below the middle vertex.
  const int mid_row = int(std::clamp<std::int64_t>(
      floor_div(y_mid - kSubpixelScale / 2 + kSubpixelScale - 1, kSubpixelScale), r.y0, r.y1));
  int y = r.y0;
  scanline::EdgeWalk along_long = scanline::walk(long_edge, y);
  // Above the middle vertex (so the upper edge is not horizontal: top <= cy < middle).
  walk_rows(along_long, upper, y, mid_row);
  // The row through the middle vertex: bounded by the long edge and both short ones. (Two
  // slanted short edges bound it alike, meeting there with the same min_inside, being on
  // the same side; it is a horizontal one, a flat top or bottom, that needs its B >= m.)
  if (y < r.y1 && scanline::row_centre(y) == y_mid) {
    std::int64_t lo = long_is_left ? along_long.x : -scanline::kNoBound;
    std::int64_t hi = long_is_left ? scanline::kNoBound : along_long.x;
    scanline::clip_span(upper, y_mid, lo, hi);
    scanline::clip_span(lower, y_mid, lo, hi);
    fill(y, lo, hi);
    ++y, along_long.step();
  }
  // Below it (so the lower edge is not horizontal: middle < cy <= bottom).
  walk_rows(along_long, lower, y, r.y1);
}

}  // namespace glass
