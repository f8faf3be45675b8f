// The two rasterizers side by side on the same set-up triangles at 1920x1080: half-space
// (rasterize_halfspace.hpp) and scanline (rasterize_scanline.hpp), coverage alone, with a
// trivial emit (the sum of x + y), so the numbers are the cost of finding the pixels.
//   build/benchmarks/glass_benchmarks --benchmark_filter=Rasterize --benchmark_min_time=0.5
// Triangle sets, fixed seeds: small (~10 px², a 100,000-triangle mesh at 1080p), medium
// (~1,000 px²), large (~100,000 px²) and slivers (300 px long, about a pixel wide, any
// direction: the bounding box is mostly outside).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "glass.hpp"
#include "pipeline/rasterize_halfspace.hpp"
#include "pipeline/rasterize_scanline.hpp"

namespace {

constexpr int kWidth = 1920, kHeight = 1080;
const glass::Rect kFrame{0, 0, kWidth, kHeight};

struct TriangleSet {
  const char* name;
  std::vector<glass::Triangle<0>> triangles;
  std::int64_t pixels = 0;  // covered pixels in all, as the half-space rasterizer counts them
};

glass::vec4 to_clip(glm::dvec2 p) { return {float(2 * p.x / kWidth - 1), float(1 - 2 * p.y / kHeight), 0.5f, 1}; }

// `count` triangles of about `area` px² each with centres in the frame: random shapes
// (three points in the unit disc, none too flat) scaled to the area, or (sliver) a
// `length`-pixel needle of that area in a random direction.
TriangleSet make_set(const char* name, unsigned seed, int count, double area, bool sliver) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1), px(0, kWidth), py(0, kHeight), turn(0, 2 * std::numbers::pi);
  TriangleSet set{name, {}, 0};
  while (int(set.triangles.size()) < count) {
    const glm::dvec2 centre{px(rng), py(rng)};
    glm::dvec2 v[3];
    if (sliver) {
      const double length = 300, a = turn(rng);
      const glm::dvec2 along{std::cos(a), std::sin(a)}, across{-along.y, along.x};
      v[0] = centre - along * (length / 2), v[1] = centre + along * (length / 2);
      v[2] = centre + along * (length * unit(rng) / 2) + across * (2 * area / length);
    } else {
      for (glm::dvec2& p : v) do p = {unit(rng), unit(rng)}; while (glm::dot(p, p) > 1);
      const double a = std::abs((v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y)) / 2;
      if (a < 0.2) continue;  // (a unit-disc triangle has at most 1.3)
      const glm::dvec2 mean = (v[0] + v[1] + v[2]) / 3.0;
      for (glm::dvec2& p : v) p = centre + (p - mean) * std::sqrt(area / a);
    }
    glass::Triangle<0> t;
    if (glass::setup_triangle<0>({to_clip(v[0]), {}}, {to_clip(v[1]), {}}, {to_clip(v[2]), {}}, {}, kFrame,
                                 glass::Cull::none, t) != glass::SetupResult::ok)
      continue;
    glass::rasterize_halfspace(t, kFrame, [&](int, int, const glass::EdgeValues&) { ++set.pixels; });
    set.triangles.push_back(t);
  }
  return set;
}

const std::vector<TriangleSet>& sets() {
  static const std::vector<TriangleSet> s{make_set("small", 1, 100000, 10, false),
                                          make_set("medium", 2, 10000, 1000, false),
                                          make_set("large", 3, 200, 100000, false),
                                          make_set("sliver", 4, 10000, 300, true)};
  return s;
}

template <class Rasterize>
void run(benchmark::State& state, const TriangleSet& set, Rasterize rasterize) {
  std::int64_t pixels = 0, sum = 0;
  for (auto _ : state) {
    pixels = 0;
    for (const glass::Triangle<0>& t : set.triangles)
      rasterize(t, kFrame, [&](int x, int y, const glass::EdgeValues&) { ++pixels, sum += x + y; });
    benchmark::DoNotOptimize(sum);
  }
  if (pixels != set.pixels) state.SkipWithError("the rasterizers covered different pixels");
  state.counters["pixels/s"] = benchmark::Counter(double(set.pixels), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles/s"] =
      benchmark::Counter(double(set.triangles.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["px/triangle"] = double(set.pixels) / double(set.triangles.size());
}

// BM_Rasterize<halfspace>/small, BM_Rasterize<scanline>/small, ...: each set with both,
// one after the other, so that a run compares them under the same conditions.
[[maybe_unused]] const bool registered = [] {
  for (const char* name : {"small", "medium", "large", "sliver"}) {
    const auto set = [name]() -> const TriangleSet& {
      for (const TriangleSet& s : sets())
        if (std::string(s.name) == name) return s;
      return sets().front();
    };
    benchmark::RegisterBenchmark((std::string("BM_Rasterize<halfspace>/") + name).c_str(), [set](benchmark::State& s) {
      run(s, set(), [](const auto& t, const glass::Rect& r, auto&& emit) { glass::rasterize_halfspace(t, r, emit); });
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("BM_Rasterize<scanline>/") + name).c_str(), [set](benchmark::State& s) {
      run(s, set(), [](const auto& t, const glass::Rect& r, auto&& emit) { glass::rasterize_scanline(t, r, emit); });
    })->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
