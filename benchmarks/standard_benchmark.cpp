// The standard scenes (standard_scenes.hpp) at 1920x1080, at 1 and 2 threads:
//   build/release/benchmarks/glass_benchmarks --benchmark_filter=BM_Standard
// Each iteration is one frame, with the half-space or the scanline rasterizer: clear + draw into a target allocated once. The time is ms per
// frame; fragments/s counts fragment() calls, triangles/s the mesh's triangles.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "standard_scenes.hpp"

namespace {

// Built once per scene, on first use (the 400,000-triangle sphere and the textures take a moment).
const glass::bench::StandardScene& scene(const std::string& name) {
  static std::map<std::string, std::unique_ptr<glass::bench::StandardScene>> scenes;
  auto& s = scenes[name];
  if (!s) s = std::make_unique<glass::bench::StandardScene>(glass::bench::make_standard_scene(name));
  return *s;
}

void run_standard(benchmark::State& state, const std::string& name) {
  const glass::bench::StandardScene& s = scene(name);
  glass::RenderTarget target(s.width, s.height);
  glass::DrawOptions options;
  options.threads = int(state.range(0));
  options.rasterizer = state.range(1) ? glass::Rasterizer::scanline : glass::Rasterizer::halfspace;
  glass::DrawStats stats = glass::bench::draw_standard_scene(s, target, options);  // warm-up: builds the mip chains
  for (auto _ : state) {
    stats = glass::bench::draw_standard_scene(s, target, options);
    benchmark::DoNotOptimize(target.color(0, 0));
  }
  state.counters["fragments/s"] =
      benchmark::Counter(double(stats.fragments_shaded), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles/s"] =
      benchmark::Counter(double(stats.triangles_in), benchmark::Counter::kIsIterationInvariantRate);
}

// BM_Standard_<scene>/threads:T/scanline:S, e.g. BM_Standard_SpherePhongTrilinear/threads:1/scanline:0
// (scanline:1 draws with Rasterizer::scanline instead of the half-space rasterizer: the same image).
const bool registered = [] {
  for (const std::string& name : glass::bench::standard_scene_names())
    benchmark::RegisterBenchmark(("BM_Standard_" + name).c_str(),
                                 [name](benchmark::State& state) { run_standard(state, name); })
        ->ArgsProduct({{1, 2}, {0, 1}})
        ->ArgNames({"threads", "scanline"})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  return true;
}();

}  // namespace
