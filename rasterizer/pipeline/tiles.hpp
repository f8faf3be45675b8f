// Threads, deterministically: the screen cut into tiles, each tile drawn by one thread.
//
// A draw with more than one thread (DrawOptions::threads) runs in three steps:
//   1. the vertex stage, in parallel over ranges of vertices (vertex_stage.hpp);
//   2. primitive assembly, clipping and setup in parallel over ranges ("chunks") of the
//      index list, each chunk binning its set-up triangles into the screen tiles their
//      bounds overlap, in submission order;
//   3. the tiles in parallel, one thread a tile at a time, each walking the chunks in order
//      and each chunk's bin in order: every tile sees its triangles in submission order.
// A pixel belongs to one tile, so it is written by one thread, its fragments in the order a
// single-threaded draw makes them: the depth test, blending-free writes and a pixel trace
// see the same sequence, and the image is the same bit for bit for any thread count and any
// tile size (tests/tiles_test.cpp). Large draws go through steps 2 and 3 in batches of
// kBatchTriangles input triangles, one batch after the other, so memory stays bounded.
//
// What runs on other threads: the shader's vertex() and fragment(), concurrently, on
// different vertices and pixels (so they must be const in effect: a shader that records
// per pixel is fine, a shared counter needs an atomic). SimulationCounters (counters.hpp)
// that work adds on a helper thread are added to the calling thread's, so counting is the
// same as single-threaded.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "../error.hpp"
#include "rect.hpp"
#include "setup.hpp"
#include "stats.hpp"

namespace glass {

inline constexpr int kMaxThreads = 256;
inline constexpr int kMinTileSize = 4;
inline constexpr std::size_t kBatchTriangles = std::size_t{1} << 16;  // input triangles binned at a time
inline constexpr std::size_t kChunkTriangles = 2048;                  // input triangles one thread sets up at a time

// The threads a draw uses: `requested` if positive; for 0, the GLASS_THREADS environment
// variable if it is set (a whole number 1..256; anything else is an error naming it), else
// the machine's cores. Throws glass::Error for a request outside 0..kMaxThreads.
int resolve_threads(int requested);

// A reference to a callable `void(std::size_t)`, for parallel_for: a pointer to the callable and
// one to a function that calls it. Unlike std::function it never allocates (a lambda capturing
// more than two references would: one allocation per parallel_for, every draw), and it does not
// own the callable, which must outlive it (parallel_for returns before its argument dies).
class IndexBody {
 public:
  template <class F>
    requires(!std::is_same_v<std::remove_cvref_t<F>, IndexBody> && std::is_invocable_v<F&, std::size_t>)
  IndexBody(F&& f)  // NOLINT: converts implicitly, as std::function does
      : object_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
        call_([](void* object, std::size_t i) { (*static_cast<std::remove_reference_t<F>*>(object))(i); }) {}
  void operator()(std::size_t i) const { call_(object_, i); }

 private:
  void* object_;
  void (*call_)(void*, std::size_t);
};

// Runs body(i) for every i in [0, count), on up to `threads` threads, the calling thread one
// of them, and returns when all have run. Which thread runs which i is not fixed, so body's
// effects must not depend on it. Counters the body adds on other threads are added to the
// calling thread's counters(). If a body throws, indices not yet started are skipped and an
// exception thrown is rethrown here. threads <= 1: a plain loop on the calling thread.
// Allocates nothing once the pool has its threads.
void parallel_for(std::size_t count, int threads, IndexBody body);

inline void check_tile_size(int tile_size) {
  if (tile_size < kMinTileSize || tile_size > kMaxViewportSize)
    throw Error("draw: tile_size " + std::to_string(tile_size) + " is out of range [" + std::to_string(kMinTileSize) +
                ", " + std::to_string(kMaxViewportSize) + "]");
}

// At most this many screen tiles a draw: each 2,048-triangle chunk keeps a bin per tile, so
// tile_size 4 on a 16384² target (16M tiles) would ask for gigabytes. 65,536 tiles cost at
// most ~55 MB of bins and statistics; tile_size 4 is allowed up to 1024x1024 pixels, the
// default 128 always (16384² is 16,384 tiles).
inline constexpr std::size_t kMaxTiles = 65536;

// One triangle as setup left it, with what a fragment and its trace need to know of it.
template <int N>
struct SetUpTriangle {
  Triangle<N> triangle;
  std::uint32_t primitive = 0;  // its index in the draw's index list
  int fan = 0;                  // which triangle of the clipped polygon's fan
  bool clipped = false;
  const FanWinding* winding = nullptr;  // a polygon that snapped to one crossing itself: its pixels
};

// The screen tiles: `pixels` (the pixels a draw may write) cut into squares of `size`,
// row by row; the last row and column may be smaller.
struct TileGrid {
  Rect pixels;
  int size = 128;
  int columns = 0, rows = 0;

  // No tiles when `p` is empty (a scissor outside the viewport: x1 < x0 is possible).
  TileGrid(const Rect& p, int tile_size)
      : pixels(p), size(tile_size), columns(p.empty() ? 0 : (p.width() + tile_size - 1) / tile_size),
        rows(p.empty() ? 0 : (p.height() + tile_size - 1) / tile_size) {}
  std::size_t count() const { return std::size_t(columns) * std::size_t(rows); }
  Rect tile(std::size_t index) const {
    const int tx = int(index % std::size_t(columns)), ty = int(index / std::size_t(columns));
    const int x0 = pixels.x0 + tx * size, y0 = pixels.y0 + ty * size;
    return {x0, y0, std::min(x0 + size, pixels.x1), std::min(y0 + size, pixels.y1)};
  }
  // Calls f(tile index) for each tile `bounds` overlaps, in index order.
  template <class F>
  void for_each_overlapped(const Rect& bounds, F&& f) const {
    const Rect r = intersect(bounds, pixels);
    if (r.empty()) return;
    const int tx0 = (r.x0 - pixels.x0) / size, tx1 = (r.x1 - 1 - pixels.x0) / size;
    const int ty0 = (r.y0 - pixels.y0) / size, ty1 = (r.y1 - 1 - pixels.y0) / size;
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx) f(std::size_t(ty) * std::size_t(columns) + std::size_t(tx));
  }
};

// A tile grid of more than kMaxTiles tiles is refused, naming the tile size, the pixels and the
// smallest tile size that would do.
inline void check_tile_count(const TileGrid& grid) {
  if (grid.count() <= kMaxTiles) return;
  int enough = grid.size;
  while (TileGrid(grid.pixels, enough).count() > kMaxTiles) ++enough;
  throw Error("draw: tile_size " + std::to_string(grid.size) + " cuts the " + std::to_string(grid.pixels.width()) + "x" +
              std::to_string(grid.pixels.height()) + " pixels into " + std::to_string(grid.count()) +
              " tiles, more than " + std::to_string(kMaxTiles) + ": use a tile_size of at least " + std::to_string(enough));
}

// Memory a draw keeps for the next one on the same thread (a frame allocates nothing after the
// first: docs/pipeline.md's tiles and threads). Grown to the largest draw seen, never shrunk: a first touch of a page costs
// about 10 µs on these machines, so freeing and re-faulting the bins every frame cost more than
// binning itself. One per calling thread and type: helper threads work in the caller's.
template <class T>
T& kept_for_next_draw() {
  static thread_local T kept;
  return kept;
}

// Resizes `v` to n elements without giving back what it holds beyond them: std::vector's
// resize only allocates when n passes the capacity (and a smaller n frees nothing for
// trivially destructible elements; for inner vectors it would, hence keep_at_least below).
template <class T>
void keep_at_least(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

// The bins of steps 2 and 3, kept between draws (kept_for_next_draw).
template <int N>
struct TileBins {
  struct Chunk {
    std::vector<SetUpTriangle<N>> triangles;
    std::deque<FanWinding> windings;  // what the triangles' `winding` point to (a deque: never moved)
    std::vector<std::vector<std::uint32_t>> bins;  // per tile: indices into `triangles`, in order
    DrawStats stats;
  };
  std::vector<Chunk> chunks;  // the first chunks_per_batch are in use, each with grid.count() bins
  std::vector<DrawStats> tile_stats;
};

// Steps 2 and 3 above for `triangle_count` input triangles.
//   set_up(i, stats, emit): assembles, clips and sets up input triangle i, calling
//     emit(const Triangle<N>&, fan, clipped, winding) for each triangle to rasterize (draw.hpp's
//     set_up_primitive says what each argument is);
//   rasterize(const SetUpTriangle<N>&, tile rect, stats): rasterizes and shades it within the tile.
// Returns the statistics of both, summed.
template <int N, class SetUp, class Rasterize>
DrawStats draw_tiled(std::size_t triangle_count, const TileGrid& grid, int threads, SetUp&& set_up,
                     Rasterize&& rasterize) {
  TileBins<N>& kept = kept_for_next_draw<TileBins<N>>();
  const std::size_t chunks_per_batch = (std::min(triangle_count, kBatchTriangles) + kChunkTriangles - 1) / kChunkTriangles;
  keep_at_least(kept.chunks, chunks_per_batch);
  for (std::size_t c = 0; c < chunks_per_batch; ++c) {
    keep_at_least(kept.chunks[c].bins, grid.count());
    kept.chunks[c].stats = {};
  }
  kept.tile_stats.assign(grid.count(), DrawStats{});
  auto& chunks = kept.chunks;
  auto& tile_stats = kept.tile_stats;

  for (std::size_t batch = 0; batch < triangle_count; batch += kBatchTriangles) {
    const std::size_t batch_end = std::min(triangle_count, batch + kBatchTriangles);
    const std::size_t used_chunks = (batch_end - batch + kChunkTriangles - 1) / kChunkTriangles;
    parallel_for(used_chunks, threads, [&](std::size_t c) {  // assemble, clip, set up, bin
      auto& chunk = chunks[c];
      chunk.triangles.clear();
      chunk.windings.clear();
      for (std::size_t tile = 0; tile < grid.count(); ++tile) chunk.bins[tile].clear();
      const std::size_t begin = batch + c * kChunkTriangles, end = std::min(batch_end, begin + kChunkTriangles);
      DrawStats stats;  // counted here and added once: neighbouring chunks' stats share cache lines
      for (std::size_t i = begin; i < end; ++i) {
        const FanWinding* copy = nullptr;  // triangle i's, kept in the chunk
        set_up(i, stats, [&](const Triangle<N>& t, int fan, bool clipped, const FanWinding* winding) {
          const auto index = std::uint32_t(chunk.triangles.size());
          if (winding && !copy) copy = &chunk.windings.emplace_back(*winding);
          chunk.triangles.push_back({t, std::uint32_t(i), fan, clipped, winding ? copy : nullptr});
          grid.for_each_overlapped(t.bounds, [&](std::size_t tile) { chunk.bins[tile].push_back(index); });
        });
      }
      chunk.stats += stats;
    });
    parallel_for(grid.count(), threads, [&](std::size_t tile) {  // rasterize and shade, tile by tile
      const Rect rect = grid.tile(tile);
      DrawStats stats;  // as above: per fragment into a neighbour's cache line would be false sharing
      for (std::size_t c = 0; c < used_chunks; ++c)
        for (const std::uint32_t index : chunks[c].bins[tile]) rasterize(chunks[c].triangles[index], rect, stats);
      tile_stats[tile] += stats;
    });
  }
  DrawStats stats;
  for (std::size_t c = 0; c < chunks_per_batch; ++c) stats += chunks[c].stats;
  for (const DrawStats& s : tile_stats) stats += s;
  return stats;
}

}  // namespace glass
