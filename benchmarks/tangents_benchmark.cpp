// The price of the tangent generators, side by side on one mesh: the lecture method (the
// default) and the MikkTSpace-compatible one (angle weights, welding, per-vertex groups).
#include <benchmark/benchmark.h>

#include <glass.hpp>

static void BM_GenerateTangents(benchmark::State& state) {
  const auto method = glass::TangentMethod(state.range(0));
  const glass::Mesh sphere = glass::make_uv_sphere(512, 256);  // 261,120 triangles
  for (auto _ : state) {
    state.PauseTiming();
    glass::Mesh mesh = sphere;
    state.ResumeTiming();
    benchmark::DoNotOptimize(glass::generate_tangents(mesh, method));
  }
  state.SetLabel(method == glass::TangentMethod::lecture ? "lecture" : "mikktspace");
  state.counters["triangles/s"] = benchmark::Counter(double(sphere.indices.size() / 3),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_GenerateTangents)
    ->Arg(int(glass::TangentMethod::lecture))
    ->Arg(int(glass::TangentMethod::mikktspace))
    ->Unit(benchmark::kMillisecond);
