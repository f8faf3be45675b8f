// Pipeline benchmarks: build/benchmarks/glass_benchmarks (Release).
#include <benchmark/benchmark.h>

#include "01_hello_texture/hello_texture.hpp"

static void BM_HelloTexture(benchmark::State& state) {
  const glass::Texture texture = glass::load_texture(GLASS_IMAGES_DIR "/textures/chelsea_256.png");
  const int width = int(state.range(0)), height = width * 3 / 4;
  glass::RenderTarget target(width, height);  // allocated once: the benchmark times clear + draw
  glass::DrawStats stats;
  for (auto _ : state) {
    stats = hello_texture::draw_scene(target, texture);
    benchmark::DoNotOptimize(target.color(0, 0));
  }
  state.counters["fragments/s"] =
      benchmark::Counter(double(stats.fragments_shaded), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_HelloTexture)->Arg(640)->Arg(1920)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
