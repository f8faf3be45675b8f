// Half-space rasterization in 2x2 quads, as a GPU rasterizes: the wide path's rasterizer.
// The same edge functions, the same top-left rule, the same 8x8 blocks skipped or accepted
// whole as rasterize_halfspace.hpp; what differs is the unit emitted: a block of 8 lanes, two
// 2x2 quads, with a coverage mask, one bit per lane. rasterize_quads emits the 4x2 blocks
// (x a multiple of 4, y of 2), the two quads side by side; QuadPacker then pairs the quads of
// blocks that cover only one, wherever in the triangle they lie, as a GPU packs a triangle's
// quads into a warp, so that a small triangle fills the lanes. Lane i is pixel
// (quad[q].x + i % 2, quad[q].y + i / 4) of quad q = (i / 2) % 2:
//
//     lanes 0 1 | 2 3     quad 0 = lanes 0, 1, 4, 5; quad 1 = lanes 2, 3, 6, 7
//           4 5 | 6 7
//
// A lane whose centre the triangle does not cover (or that lies outside the rectangle, a
// tile's or the scissor's) is a helper: its edge values are given all the same, so the
// wide stage can interpolate it for the differences across its quad. The covered pixels and
// their edge values are exactly rasterize_halfspace's (tests/rasterize_quads_test.cpp); only
// the order differs, which no pixel's result depends on (each pixel sees one fragment per
// triangle).
#pragma once

#include <array>
#include <cstdint>

#include "rasterize_halfspace.hpp"

namespace glass {

inline constexpr int kBlockWidth = 4, kBlockHeight = 2, kBlockLanes = kBlockWidth * kBlockHeight;

struct QuadBlock {
  std::array<ivec2, 2> quad;                 // each quad's top-left pixel (x and y even)
  std::uint32_t covered = 0;                 // bit i: lane i's pixel is covered (and inside the rectangle)
  std::array<std::array<std::int64_t, kBlockLanes>, 3> edge;  // edge[i][lane]: E_i at each lane's centre, helpers too

  int x(int lane) const { return quad[std::size_t((lane >> 1) & 1)].x + (lane & 1); }
  int y(int lane) const { return quad[std::size_t((lane >> 1) & 1)].y + (lane >> 2); }
};

// The lanes of quad 0 and of quad 1.
inline constexpr std::uint32_t kQuadLanes[2] = {0x33u, 0xccu};

// The lanes of the block at (qx, qy) inside [x0, x1) x [y0, y1).
inline std::uint32_t rect_lanes(int qx, int qy, int x0, int x1, int y0, int y1) {
  std::uint32_t row = 0;
  for (int c = 0; c < kBlockWidth; ++c) row |= std::uint32_t(qx + c >= x0 && qx + c < x1) << c;
  return (qy >= y0 && qy < y1 ? row : 0u) | (qy + 1 >= y0 && qy + 1 < y1 ? row << kBlockWidth : 0u);
}

// Calls emit(const QuadBlock&) for each 4x2 block that has a covered pixel in `rect`.
template <int N, class Emit>
void rasterize_quads(const Triangle<N>& t, const Rect& rect, Emit&& emit) {
  const Rect r = intersect(t.bounds, rect);
  if (r.empty()) return;
  const auto align = [](int v, int n) { return v - (v % n + n) % n; };
  const int ox = align(r.x0, kCoverageBlock), oy = align(r.y0, kCoverageBlock);
  const std::int64_t cx = std::int64_t(ox) * kSubpixelScale + kSubpixelScale / 2;
  const std::int64_t cy = std::int64_t(oy) * kSubpixelScale + kSubpixelScale / 2;
  EdgeValues origin, step_x, step_y, min_inside;  // E at pixel (ox, oy); per pixel right, per row down
  for (int i = 0; i < 3; ++i) {
    origin[i] = t.edges[i].at(cx, cy);
    step_x[i] = t.edges[i].a * kSubpixelScale;
    step_y[i] = t.edges[i].b * kSubpixelScale;
    min_inside[i] = t.edges[i].min_inside;
  }
  std::array<std::array<std::int64_t, kBlockLanes>, 3> lane_step;  // E_i at lane minus E_i at lane 0
  for (int i = 0; i < 3; ++i)
    for (int lane = 0; lane < kBlockLanes; ++lane)
      lane_step[i][lane] = (lane % kBlockWidth) * step_x[i] + (lane / kBlockWidth) * step_y[i];
  QuadBlock block;
  for (int by = oy; by < r.y1; by += kCoverageBlock) {
    const int y0 = std::max(by, r.y0), y1 = std::min(by + kCoverageBlock, r.y1);
    for (int bx = ox; bx < r.x1; bx += kCoverageBlock) {
      const int x0 = std::max(bx, r.x0), x1 = std::min(bx + kCoverageBlock, r.x1);
      // The 8x8 block's test, on the part of it inside r (rasterize_halfspace's, term for term).
      bool outside = false, inside = true;
      for (int i = 0; i < 3; ++i) {
        const std::int64_t first = origin[i] + (x0 - ox) * step_x[i] + (y0 - oy) * step_y[i];
        const std::int64_t dx = (x1 - 1 - x0) * step_x[i], dy = (y1 - 1 - y0) * step_y[i];
        const std::int64_t lowest = first + std::min<std::int64_t>(dx, 0) + std::min<std::int64_t>(dy, 0);
        const std::int64_t highest = first + std::max<std::int64_t>(dx, 0) + std::max<std::int64_t>(dy, 0);
        outside = outside || highest < min_inside[i];
        inside = inside && lowest >= min_inside[i];
      }
      if (outside) continue;
      for (int qy = align(y0, kBlockHeight); qy < y1; qy += kBlockHeight) {
        for (int qx = align(x0, kBlockWidth); qx < x1; qx += kBlockWidth) {
          block.quad = {ivec2(qx, qy), ivec2(qx + 2, qy)};
          std::uint32_t covered = inside ? 0xffu : 0u;
          for (int i = 0; i < 3; ++i) {
            const std::int64_t first = origin[i] + (qx - ox) * step_x[i] + (qy - oy) * step_y[i];
            std::uint32_t in = 0;
            for (int lane = 0; lane < kBlockLanes; ++lane) {
              const std::int64_t e = first + lane_step[i][lane];
              block.edge[i][lane] = e;
              in |= std::uint32_t(e >= min_inside[i]) << lane;
            }
            if (i == 0) covered |= in;
            else if (!inside) covered &= in;
          }
          block.covered = covered & rect_lanes(qx, qy, x0, x1, y0, y1);
          if (block.covered) emit(block);
        }
      }
    }
  }
}

// Pairs lone quads: a block with both quads covered goes to shade(block) as it is; one with a
// single covered quad waits for the next such block, and the two quads go as one block. finish()
// sends the last lone quad, if any, on its own. The pixels, their edge values and their count are
// the blocks' (each quad's lanes move with their edge values); only the grouping differs.
template <class Shade>
class QuadPacker {
 public:
  explicit QuadPacker(Shade& shade) : shade_(shade) {}
  void operator()(const QuadBlock& b) {
    const bool first = (b.covered & kQuadLanes[0]) != 0, second = (b.covered & kQuadLanes[1]) != 0;
    if (first && second) {
      shade_(b);
      return;
    }
    move_quad(b, first ? 0 : 1, waiting_ ? 1 : 0);
    if (waiting_) shade_(pending_);
    waiting_ = !waiting_;
  }
  void finish() {
    if (waiting_) {  // shaded alone: its other half holds copies of its lanes, as uncovered helpers
      pending_.quad[1] = pending_.quad[0];
      for (auto& e : pending_.edge)
        for (const int lane : {0, 1, 4, 5}) e[std::size_t(lane + 2)] = e[std::size_t(lane)];
      shade_(pending_);
    }
    waiting_ = false;
  }

 private:
  // Quad `from` of b into pending_'s quad `to`: its origin, coverage and lanes' edge values.
  void move_quad(const QuadBlock& b, int from, int to) {
    const std::uint32_t covered = (b.covered & kQuadLanes[from]) >> (2 * from);  // as quad 0's lanes
    pending_.quad[std::size_t(to)] = b.quad[std::size_t(from)];
    for (int i = 0; i < 3; ++i)
      for (const int lane : {0, 1, 4, 5})
        pending_.edge[std::size_t(i)][std::size_t(lane + 2 * to)] = b.edge[std::size_t(i)][std::size_t(lane + 2 * from)];
    pending_.covered = to == 0 ? covered : pending_.covered | covered << 2;
  }
  Shade& shade_;
  QuadBlock pending_;
  bool waiting_ = false;
};

}  // namespace glass
