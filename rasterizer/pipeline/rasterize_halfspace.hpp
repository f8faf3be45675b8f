// Half-space rasterization (Pineda, "A parallel algorithm for polygon rasterization",
// 1988): a pixel is covered when its centre is inside all three edges. Each edge
// function is stepped across the rectangle by integer additions, so every value is
// exact and shared edges obey the top-left rule bit for bit.
//
// A function of (triangle, rectangle of pixels): the caller chooses the rectangle
// (the whole target, a tile), and the order of pixels within it is rows top to bottom,
// each left to right.
#pragma once

#include <array>
#include <cstdint>

#include "rect.hpp"
#include "setup.hpp"

namespace glass {

using EdgeValues = std::array<std::int64_t, 3>;  // E_0, E_1, E_2 at a pixel centre

// Calls emit(x, y, edge_values) for each pixel in `rect` whose centre the triangle covers.
template <int N, class Emit>
void rasterize_halfspace(const Triangle<N>& t, const Rect& rect, Emit&& emit) {
  const Rect r = intersect(t.bounds, rect);
  if (r.empty()) return;
  const std::int64_t cx = r.x0 * kSubpixelScale + kSubpixelScale / 2;
  const std::int64_t cy = r.y0 * kSubpixelScale + kSubpixelScale / 2;
  EdgeValues row, step_x, step_y;
  for (int i = 0; i < 3; ++i) {
    row[i] = t.edges[i].at(cx, cy);
    step_x[i] = t.edges[i].a * kSubpixelScale;
    step_y[i] = t.edges[i].b * kSubpixelScale;
  }
  const std::int64_t m0 = t.edges[0].min_inside, m1 = t.edges[1].min_inside, m2 = t.edges[2].min_inside;
  for (int y = r.y0; y < r.y1; ++y) {
    EdgeValues e = row;
    for (int x = r.x0; x < r.x1; ++x) {
      if (e[0] >= m0 && e[1] >= m1 && e[2] >= m2) emit(x, y, e);
      e[0] += step_x[0], e[1] += step_x[1], e[2] += step_x[2];
    }
    row[0] += step_y[0], row[1] += step_y[1], row[2] += step_y[2];
  }
}

}  // namespace glass
