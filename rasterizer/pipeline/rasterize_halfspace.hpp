// Half-space rasterization (Pineda, "A parallel algorithm for polygon rasterization",
// 1988): a pixel is covered when its centre is inside all three edges. Each edge
// function is stepped across the rectangle by integer additions, so every value is
// exact and shared edges obey the top-left rule bit for bit.
//
// A function of (triangle, rectangle of pixels): the caller chooses the rectangle (the
// whole target, a tile). The rectangle is walked in 8x8 blocks aligned to the pixel grid
// (Greene, "Hierarchical polygon tiling with coverage masks", 1996, in its simplest form):
// an edge function is linear, so its extremes over a block are at the block's corners. A
// block some edge excludes at all four corners is skipped without visiting a pixel; a block
// all three edges include at all four corners is emitted without testing a pixel; only the
// blocks an edge crosses are tested pixel by pixel. The emitted pixels and their values are
// exactly those of testing every pixel. Order: blocks row by row, each block's pixels rows
// top to bottom, each row left to right.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

#include "rect.hpp"
#include "setup.hpp"

namespace glass {

using EdgeValues = std::array<std::int64_t, 3>;  // E_0, E_1, E_2 at a pixel centre

inline constexpr int kCoverageBlock = 8;  // pixels a side of the blocks tested whole

// Calls emit(x, y, edge_values) for each pixel in `rect` whose centre the triangle covers.
template <int N, class Emit>
void rasterize_halfspace(const Triangle<N>& t, const Rect& rect, Emit&& emit) {
  const Rect r = intersect(t.bounds, rect);
  if (r.empty()) return;
  const std::int64_t cx = r.x0 * kSubpixelScale + kSubpixelScale / 2;
  const std::int64_t cy = r.y0 * kSubpixelScale + kSubpixelScale / 2;
  EdgeValues origin, step_x, step_y, min_inside;  // E at r's first pixel; per pixel right, per row down
  for (int i = 0; i < 3; ++i) {
    origin[i] = t.edges[i].at(cx, cy);
    step_x[i] = t.edges[i].a * kSubpixelScale;
    step_y[i] = t.edges[i].b * kSubpixelScale;
    min_inside[i] = t.edges[i].min_inside;
  }
  const auto block_start = [](int v) { return v - (v % kCoverageBlock + kCoverageBlock) % kCoverageBlock; };
  for (int by = block_start(r.y0); by < r.y1; by += kCoverageBlock) {
    const int y0 = std::max(by, r.y0), y1 = std::min(by + kCoverageBlock, r.y1);
    for (int bx = block_start(r.x0); bx < r.x1; bx += kCoverageBlock) {
      const int x0 = std::max(bx, r.x0), x1 = std::min(bx + kCoverageBlock, r.x1);
      EdgeValues row;  // E at the block's first pixel
      bool outside = false, inside = true;
      for (int i = 0; i < 3; ++i) {
        row[i] = origin[i] + (x0 - r.x0) * step_x[i] + (y0 - r.y0) * step_y[i];
        const std::int64_t dx = (x1 - 1 - x0) * step_x[i], dy = (y1 - 1 - y0) * step_y[i];
        const std::int64_t lowest = row[i] + std::min<std::int64_t>(dx, 0) + std::min<std::int64_t>(dy, 0);
        const std::int64_t highest = row[i] + std::max<std::int64_t>(dx, 0) + std::max<std::int64_t>(dy, 0);
        outside = outside || highest < min_inside[i];
        inside = inside && lowest >= min_inside[i];
      }
      if (outside) continue;
      for (int y = y0; y < y1; ++y) {
        EdgeValues e = row;
        for (int x = x0; x < x1; ++x) {
          if (inside || (e[0] >= min_inside[0] && e[1] >= min_inside[1] && e[2] >= min_inside[2])) emit(x, y, e);
          e[0] += step_x[0], e[1] += step_x[1], e[2] += step_x[2];
        }
        row[0] += step_y[0], row[1] += step_y[1], row[2] += step_y[2];
      }
    }
  }
}

}  // namespace glass
