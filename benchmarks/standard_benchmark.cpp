// The standard scenes (standard_scenes.hpp) at 1920x1080, at 1 and 2 threads:
//   build/release/benchmarks/glass_benchmarks --benchmark_filter=BM_Standard
// Each iteration is one frame, clear + draw into a target allocated once, by one of three paths
// (the same image): path:0 the scalar path with the half-space rasterizer, path:1 the scalar path
// with the scanline rasterizer, path:2 the wide path (4x2 blocks in SIMD lanes; the scalar path for
// a shader without a wide fragment()). The time is ms per frame; fragments/s counts fragments
// shaded, triangles/s the mesh's triangles. BM_Standard_<scene> draws into the default float
// target (ColorFormat::rgba32f, 16 bytes a pixel); BM_StandardSrgb8_<scene> into an 8-bit sRGB one
// (ColorFormat::srgb8_alpha8, 4 bytes a pixel, each write encoded), the scalar and the wide path.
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

void run_standard(benchmark::State& state, const std::string& name, glass::ColorFormat format) {
  const glass::bench::StandardScene& s = scene(name);
  glass::RenderTarget target(s.width, s.height, {.color_format = format});
  glass::DrawOptions options;
  options.threads = int(state.range(0));
  options.rasterizer = state.range(1) == 1 ? glass::Rasterizer::scanline : glass::Rasterizer::halfspace;
  options.shading = state.range(1) == 2 ? glass::ShadingPath::wide : glass::ShadingPath::scalar;
  glass::DrawStats stats = glass::bench::draw_standard_scene(s, target, options);  // warm-up: builds the mip chains
  for (auto _ : state) {
    stats = glass::bench::draw_standard_scene(s, target, options);
    benchmark::DoNotOptimize(target.read_color(0, 0));
  }
  state.counters["fragments/s"] =
      benchmark::Counter(double(stats.fragments_shaded), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles/s"] =
      benchmark::Counter(double(stats.triangles_in), benchmark::Counter::kIsIterationInvariantRate);
}

// BM_Standard_<scene>/threads:T/path:P, e.g. BM_Standard_QuadPhong/threads:1/path:2 (the wide path).
const bool registered = [] {
  for (const std::string& name : glass::bench::standard_scene_names())
    benchmark::RegisterBenchmark(("BM_Standard_" + name).c_str(),
                                 [name](benchmark::State& state) { run_standard(state, name, glass::ColorFormat::rgba32f); })
        ->ArgsProduct({{1, 2}, {0, 1, 2}})
        ->ArgNames({"threads", "path"})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  for (const std::string& name : glass::bench::standard_scene_names())
    benchmark::RegisterBenchmark(("BM_StandardSrgb8_" + name).c_str(), [name](benchmark::State& state) {
      run_standard(state, name, glass::ColorFormat::srgb8_alpha8);
    })
        ->ArgsProduct({{1, 2}, {0, 2}})
        ->ArgNames({"threads", "path"})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  return true;
}();

}  // namespace
