// "What a scene does not use costs nothing", timed. Three ways to draw the same lit,
// untextured sphere (640x480, 64x32 segments, one point light, specular):
//   SceneVariant   glass::render(): the material picks SceneShader<phong+specular+point>
//   HandWritten    the same steps by hand with PhongShader, a shader that never had a texture
//   RuntimeFlags   the lecture's way: one shader with uUseTextures/uUseLighting-style uniforms,
//                  every feature compiled in and switched off by per-fragment branches
// SceneVariant / HandWritten should be 1 within noise; RuntimeFlags shows what the branches
// and the unused varyings would cost. Run side by side in one process:
//   build/release/benchmarks/glass_benchmarks --benchmark_filter=ZeroCost
// (scripts/zero_cost_benchmark.sh prints the ratios.)
#include <benchmark/benchmark.h>

#include <glass.hpp>
#include <scene/render.hpp>

namespace {

using namespace glass;

Scene sphere_scene(bool textured) {
  Scene scene;
  scene.settings.width = 640, scene.settings.height = 480;
  scene.camera.eye = {0, 0, 2.6f};
  scene.lights.ambient = vec3(0.1f);
  scene.lights.points.push_back({.position = {2, 2, 2}});
  SceneObject ball{.name = "ball", .mesh = ShapeSphere{.segments = 64, .rings = 32}, .transform = {}, .material = {}};
  ball.material.material.specular = vec3(0.4f);
  if (textured) {
    Image img(256, 256);
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x) img.at(x, y) = ((x / 16 + y / 16) % 2) ? vec4(1) : vec4(0.3f, 0.3f, 0.3f, 1);
    ball.material.base_color = TextureSlot{.path = {}, .texture = std::make_shared<const Texture>(img), .sampler = {}};
  }
  scene.objects.push_back(ball);
  return scene;
}

// Every effect the lecture's uber-shader could have, each behind a uniform flag; fragment()
// written once over the lane type, so that it takes the wide path as the other two do.
struct RuntimeFlagsShader {
  template <class F>
  struct VaryingsOf {
    Vec3<F> world_position;
    Vec3<F> normal;
    Vec2<F> uv;
    Vec4<F> tangent;
  };
  using Varyings = VaryingsOf<float>;
  mat4 model{1}, view_projection{1};
  mat3 normals{1};
  const Lights* lights = nullptr;
  Material material{};
  vec3 eye{0, 0, 3};
  bool use_texture = false, use_lighting = true, use_normal_map = false;
  Sampler2D base_color{}, normal_map{};

  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    return {view_projection * world, {vec3(world), normals * in.normal, in.uv, in.tangent}};
  }
  template <class Frag>
  FragmentColor<Frag> fragment(const Frag& f) const {
    using F = typename Frag::Lane;
    using V = Vec3<F>;
    const auto& in = f.varyings;
    V diffuse(material.diffuse);
    V n = safe_normalize(in.normal, V(vec3(0, 0, 1)), f.active);
    if (use_texture || use_normal_map) {
      const Vec2<F> dx = f.dFdx().uv, dy = f.dFdy().uv;
      if (use_texture) diffuse = material.diffuse * xyz(texture_grad(base_color, in.uv, dx, dy, f.active));
      if (use_normal_map)
        n = tangent_frame_of(n, xyz(in.tangent), in.tangent.w, f.active) *
            decode_normal(texture_grad(normal_map, in.uv, dx, dy, f.active));
    }
    if (!use_lighting) return {Vec4<F>(diffuse, F(1.0f))};
    return {Vec4<F>(shade(*lights, material, diffuse, in.world_position, n, eye, f.active), F(1.0f))};
  }
};

// render()'s steps by hand: the mesh made, a target made and cleared, one draw, the image copied.
template <class Shader>
Image by_hand(const Scene& scene, Shader shader) {
  const Mesh mesh = make_uv_sphere(64, 32);
  RenderTarget target(scene.settings.width, scene.settings.height);
  target.clear(scene.settings.background);
  shader.model = scene.objects[0].transform.to_matrix();
  shader.view_projection = scene.camera.view_projection(float(scene.settings.width) / float(scene.settings.height));
  shader.normals = normal_matrix(shader.model);
  shader.lights = &scene.lights;
  shader.material = scene.objects[0].material.material;
  shader.eye = scene.camera.eye;
  draw(target, mesh, shader);
  return target.image();
}

void BM_ZeroCost_SceneVariant(benchmark::State& state) {
  const Scene scene = sphere_scene(false);
  for (auto _ : state) benchmark::DoNotOptimize(render(scene).image.pixels.data());
}
void BM_ZeroCost_HandWritten(benchmark::State& state) {
  const Scene scene = sphere_scene(false);
  for (auto _ : state) benchmark::DoNotOptimize(by_hand(scene, PhongShader{}).pixels.data());
}
void BM_ZeroCost_RuntimeFlags(benchmark::State& state) {
  const Scene scene = sphere_scene(false);
  for (auto _ : state) benchmark::DoNotOptimize(by_hand(scene, RuntimeFlagsShader{}).pixels.data());
}
// For scale: the same sphere with the texture it did not have.
void BM_ZeroCost_SceneVariantTextured(benchmark::State& state) {
  const Scene scene = sphere_scene(true);
  for (auto _ : state) benchmark::DoNotOptimize(render(scene).image.pixels.data());
}

// A pixel trace on: one branch per fragment, and the traced pixel's records.
void BM_ZeroCost_SceneVariantTraced(benchmark::State& state) {
  const Scene scene = sphere_scene(false);
  RenderOptions options;
  options.trace_pixel = ivec2(320, 240);
  for (auto _ : state) benchmark::DoNotOptimize(render(scene, options).image.pixels.data());
}

}  // namespace

BENCHMARK(BM_ZeroCost_SceneVariant)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZeroCost_HandWritten)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZeroCost_RuntimeFlags)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZeroCost_SceneVariantTextured)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZeroCost_SceneVariantTraced)->Unit(benchmark::kMillisecond);
