// rasterizer/pipeline/rasterize_quads.hpp against rasterize_halfspace.hpp, the reference:
// on the same set-up triangle and rectangle the covered lanes of the 4x2 blocks are exactly
// the pixels the half-space rasterizer emits, with exactly its edge values; every lane's
// edge values (helpers too) are the edge functions at that lane's pixel centre; blocks are
// aligned (x a multiple of 4, y of 2), each emitted once, each with a covered lane. The same of
// QuadPacker's pairs, whose quads lie anywhere (x and y even), with at most one quad left alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "glass.hpp"
#include "pipeline/rasterize_quads.hpp"

namespace {

using glass::EdgeValues;
using glass::Rect;
using glass::Triangle;

constexpr std::int64_t kS = glass::kSubpixelScale;
using Pixel = std::tuple<int, int, std::int64_t, std::int64_t, std::int64_t>;

std::vector<Pixel> halfspace(const Triangle<0>& t, const Rect& rect) {
  std::vector<Pixel> out;
  glass::rasterize_halfspace(t, rect, [&](int x, int y, const EdgeValues& e) { out.emplace_back(x, y, e[0], e[1], e[2]); });
  std::sort(out.begin(), out.end());
  return out;
}

// The blocks as rasterize_quads emits them, or (packed) as QuadPacker pairs their quads: the
// covered lanes' pixels with their edge values, every lane's edge values checked at its pixel.
std::vector<Pixel> quads(const Triangle<0>& t, const Rect& rect, int& blocks, bool packed = false) {
  std::vector<Pixel> out;
  std::set<std::pair<int, int>> seen;  // quads with a covered lane
  int lone = 0;                        // blocks with one covered quad
  blocks = 0;
  auto check = [&](const glass::QuadBlock& b) {
    ++blocks;
    EXPECT_NE(b.covered, 0u);
    if (!packed) {
      EXPECT_EQ(b.quad[0].x % 4, 0);
      EXPECT_EQ(b.quad[1], b.quad[0] + glass::ivec2(2, 0));
    }
    for (int q = 0; q < 2; ++q) {
      EXPECT_EQ(((b.quad[std::size_t(q)].x % 2) + 2) % 2, 0);
      EXPECT_EQ(((b.quad[std::size_t(q)].y % 2) + 2) % 2, 0);
      if (b.covered & glass::kQuadLanes[q]) {
        EXPECT_TRUE(seen.insert({b.quad[std::size_t(q)].x, b.quad[std::size_t(q)].y}).second)
            << "quad (" << b.quad[std::size_t(q)].x << ", " << b.quad[std::size_t(q)].y << ") emitted twice";
      }
    }
    if (!(b.covered & glass::kQuadLanes[0]) || !(b.covered & glass::kQuadLanes[1])) ++lone;
    for (int lane = 0; lane < glass::kBlockLanes; ++lane) {
      const int x = b.x(lane), y = b.y(lane);
      for (int i = 0; i < 3; ++i)
        ASSERT_EQ(b.edge[std::size_t(i)][std::size_t(lane)], t.edges[std::size_t(i)].at(x * kS + kS / 2, y * kS + kS / 2))
            << "lane " << lane << " edge " << i;
      if ((b.covered >> lane) & 1u)
        out.emplace_back(x, y, b.edge[0][std::size_t(lane)], b.edge[1][std::size_t(lane)], b.edge[2][std::size_t(lane)]);
    }
  };
  if (packed) {
    glass::QuadPacker<decltype(check)> packer(check);
    glass::rasterize_quads(t, rect, packer);
    packer.finish();
    EXPECT_LE(lone, 1) << "a second lone quad was not paired";
  } else {
    glass::rasterize_quads(t, rect, check);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RasterizeQuads, CoversExactlyTheHalfSpacePixelsWithTheirEdgeValues) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<float> ndc(-1.2f, 1.2f), unit(0, 1), tiny(-0.01f, 0.01f);
  const Rect target{0, 0, 203, 157};
  int triangles = 0, blocks_total = 0, groups_total = 0;
  std::size_t pixels = 0;
  // Drawn one call at a time, last first (GCC's order for a call's arguments and for an overloaded
  // operator's operands), so a seed names the same triangles under GCC and clang.
  const auto xy = [&](std::uniform_real_distribution<float>& d) {
    const float y = d(rng), x = d(rng);
    return glass::vec2(x, y);
  };
  for (int i = 0; i < 4000; ++i) {
    glass::vec4 a(xy(ndc), 0.5f, 1), b(xy(ndc), 0.5f, 1), c(xy(ndc), 0.5f, 1);
    if (i % 3 == 1) b = a + glass::vec4(xy(tiny), 0, 0), c = a + glass::vec4(xy(tiny), 0, 0);
    if (i % 3 == 2) {  // a sliver
      const float dx = tiny(rng) * 0.1f, along = unit(rng);
      c = a + (b - a) * along + glass::vec4(dx, 0, 0, 0);
    }
    Triangle<0> t;
    if (glass::setup_triangle<0>({a, {}}, {b, {}}, {c, {}}, {}, target, glass::Cull::none, t) != glass::SetupResult::ok)
      continue;
    ++triangles;
    // The whole target, odd tiles (as DrawOptions::tile_size allows), a scissor at odd offsets.
    const int x0 = int(unit(rng) * 150), y0 = int(unit(rng) * 120);
    for (const Rect& r : {target, Rect{x0, y0, x0 + 5, y0 + 5}, Rect{x0, y0, x0 + 13, y0 + 7}, Rect{x0 + 1, y0 + 3, 203, 157}}) {
      int blocks = 0, groups = 0;
      const std::vector<Pixel> h = halfspace(t, r), q = quads(t, r, blocks), p = quads(t, r, groups, true);
      ASSERT_EQ(h, q) << "triangle " << i << ", rect [" << r.x0 << ", " << r.x1 << ") x [" << r.y0 << ", " << r.y1 << ")";
      ASSERT_EQ(h, p) << "packed: triangle " << i << ", rect [" << r.x0 << ", " << r.x1 << ") x [" << r.y0 << ", " << r.y1 << ")";
      EXPECT_LE(groups, blocks);
      pixels += h.size(), blocks_total += blocks, groups_total += groups;
    }
  }
  EXPECT_GT(triangles, 3000);
  EXPECT_GT(pixels, 100000u);
  EXPECT_GT(blocks_total, 0);
  EXPECT_LT(groups_total, blocks_total);  // packing paired some lone quads
}

}  // namespace
