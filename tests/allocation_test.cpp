// No allocation in the steady state: a draw repeated with the same sizes allocates nothing
// after the first (docs/pipeline.md, tiles and threads: memory in the hot path is kept and reused;
// tiles.hpp's kept_for_next_draw). Every operator new in this program, on any thread, is
// counted while a test asks for it; the tenth of ten identical draws must count zero.
#include <atomic>
#include <cstdlib>
#include <new>

#include "scene/scene_shader.hpp"
#include "test_util.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<std::size_t> allocations{0};

void* allocate(std::size_t size, std::size_t alignment = 0) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  void* p = alignment > alignof(std::max_align_t) ? std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment)
                                                  : std::malloc(size);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

// The replaceable allocation functions ([new.delete]): every form a library may call.
void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t a) { return allocate(size, std::size_t(a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return allocate(size, std::size_t(a)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

using namespace glass;

// operator new calls, on every thread, while f runs.
template <class F>
std::size_t allocations_during(F&& f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations.load();
}

struct Case {
  int threads;
  Rasterizer rasterizer;
  int tile_size;
};

std::string name_of(const Case& c) {
  return std::to_string(c.threads) + " thread(s), " + (c.rasterizer == Rasterizer::scanline ? "scanline" : "half-space") +
         ", tiles of " + std::to_string(c.tile_size);
}

const Case kCases[] = {{1, Rasterizer::halfspace, 128}, {2, Rasterizer::halfspace, 128}, {2, Rasterizer::scanline, 128},
                       {2, Rasterizer::halfspace, 16}};

// 10 identical draws of `shader` on `mesh`; returns the allocations of the tenth.
template <class Shader>
std::size_t tenth_draw_allocations(const Mesh& mesh, const Shader& shader, const Case& c, DrawStats* last = nullptr) {
  RenderTarget target(320, 240);
  DrawOptions options;
  options.threads = c.threads, options.rasterizer = c.rasterizer, options.tile_size = c.tile_size;
  for (int i = 0; i < 9; ++i) {
    target.clear();
    draw(target, mesh, shader, options);
  }
  DrawStats stats;
  const std::size_t n = allocations_during([&] {
    target.clear();
    stats = draw(target, mesh, shader, options);
  });
  if (last) *last = stats;
  return n;
}

TEST(Allocation, TheCounterSeesAnAllocation) {  // the test could fail: a vector's growth counts
  const std::size_t n = allocations_during([] {
    std::vector<int> v(1000);
    static int* volatile sink = nullptr;  // the vector must exist: the compiler may not elide it
    sink = v.data();
    EXPECT_NE(sink, nullptr);
  });
  EXPECT_GE(n, 1u);
}

// More triangles than a batch (65,536): two batches, 32 chunks each, and tiles across a sphere.
TEST(Allocation, ARepeatedPhongDrawAllocatesNothing) {
  const Mesh sphere = make_uv_sphere(200, 180);  // 2·200·179 = 71,600 triangles
  ASSERT_GT(sphere.indices.size() / 3, kBatchTriangles);
  Lights lights;
  lights.points.push_back(PointLight{.position = vec3(2, 3, 4), .color = vec3(1)});
  PhongShader shader;
  shader.view_projection = glm::perspective(glm::radians(45.0f), 320.0f / 240.0f, 0.1f, 10.0f) *
                           glm::lookAt(vec3(0, 0, 3), vec3(0), vec3(0, 1, 0));
  shader.lights = &lights;
  shader.material.specular = vec3(0.5f);
  for (const Case& c : kCases) {
    DrawStats stats;
    EXPECT_EQ(tenth_draw_allocations(sphere, shader, c, &stats), 0u) << name_of(c);
    EXPECT_GT(stats.fragments_shaded, 10000u) << name_of(c);  // it drew something
  }
}

// The scene layer's textured variant: trilinear sampling through texture_grad, mip chain built
// by the first draw, none after.
TEST(Allocation, ARepeatedTexturedSceneShaderDrawAllocatesNothing) {
  const Mesh cube = make_cube();
  Image checks(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) checks.at(x, y) = ((x / 8 + y / 8) % 2) ? vec4(1) : vec4(0.2f, 0.3f, 0.8f, 1);
  const Texture texture(checks);
  Lights lights;
  lights.points.push_back(PointLight{.position = vec3(2, 3, 4), .color = vec3(1)});
  constexpr Features f{.model = ShadingModel::phong, .textured = true, .specular = true};  // the point light is a run-time loop
  SceneShader<f> shader;
  shader.view_projection = glm::perspective(glm::radians(45.0f), 320.0f / 240.0f, 0.1f, 10.0f) *
                           glm::lookAt(vec3(2, 1.5f, 3), vec3(0), vec3(0, 1, 0));
  shader.lights = &lights;
  shader.material.specular = vec3(0.5f);
  shader.base_color = Sampler2D{&texture, {.mip_filter = MipFilter::linear}};
  for (const Case& c : kCases) {
    DrawStats stats;
    EXPECT_EQ(tenth_draw_allocations(cube, shader, c, &stats), 0u) << name_of(c);
    EXPECT_GT(stats.fragments_shaded, 1000u) << name_of(c);
  }
}

}  // namespace
