// rasterizer/pipeline/wide_fragment: the wide path gives the scalar path's bits. Every
// comparison is raw: colour and depth buffers as bits, DrawStats, SimulationCounters.
// The scalar path (ShadingPath::scalar) is the reference; each case draws both ways.
#include <atomic>
#include <cstring>
#include <filesystem>
#include <random>

#include "hard_cases.hpp"
#include "test_util.hpp"

namespace {

using glass::DrawOptions;
using glass::ShadingPath;
using glass::vec2;
using glass::vec3;
using glass::vec4;

struct Buffers {
  std::vector<float> color, depth;
  glass::DrawStats stats;
  glass::SimulationCounters counters;
};

constexpr int kWidth = 160, kHeight = 120;

// Draws `draws` times; with CompareOp::equal the first draw uses less, so that the second
// meets depths to be equal to (ties at every pixel of every triangle drawn twice).
template <class Shader, class Vertex>
Buffers draw(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices, const Shader& shader,
             DrawOptions options, ShadingPath path, int draws = 1) {
  glass::RenderTarget target(kWidth, kHeight);
  target.clear(vec4(0, 0, 0, 1), options.depth_compare == glass::CompareOp::greater ? 0.0f : 1.0f);
  options.shading = path;
  const glass::SimulationCounters before = glass::counters();
  Buffers b;
  for (int i = 0; i < draws; ++i) {
    DrawOptions o = options;
    if (i == 0 && draws > 1 && o.depth_compare == glass::CompareOp::equal) o.depth_compare = glass::CompareOp::less;
    b.stats += glass::draw(target, vertices, indices, shader, o);
  }
  b.counters = glass::counters() - before;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const vec4 c = target.color(x, y);
      b.color.insert(b.color.end(), {c.r, c.g, c.b, c.a});
      b.depth.push_back(target.depth(x, y));
    }
  return b;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

std::string first_difference(const std::vector<float>& a, const std::vector<float>& b, int per_pixel) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(float)) != 0) {
      const std::size_t p = i / std::size_t(per_pixel);
      return "pixel (" + std::to_string(p % kWidth) + ", " + std::to_string(p / kWidth) + ") component " +
             std::to_string(i % std::size_t(per_pixel)) + ": scalar " + std::to_string(a[i]) + ", wide " +
             std::to_string(b[i]);
    }
  return "";
}

void expect_identical(const Buffers& scalar, const Buffers& wide) {
  EXPECT_TRUE(same_bits(scalar.color, wide.color)) << "colour: " << first_difference(scalar.color, wide.color, 4);
  EXPECT_TRUE(same_bits(scalar.depth, wide.depth)) << "depth: " << first_difference(scalar.depth, wide.depth, 1);
  EXPECT_EQ(scalar.stats, wide.stats);
  EXPECT_EQ(scalar.counters, wide.counters);
}

// The hard-case scene's options, each with several thread counts and tile sizes for the wide path.
const std::pair<const char*, DrawOptions> kHardCaseOptions[] = {
    {"less", {}},
    {"less_equal", {.depth_compare = glass::CompareOp::less_equal}},
    {"greater, back faces culled", {.cull = glass::Cull::back, .depth_compare = glass::CompareOp::greater}},
    {"equal (depth ties)", {.depth_compare = glass::CompareOp::equal}},
    {"no depth write", {.depth_write = false}},
    {"no depth test", {.depth_test = false}},
    {"noperspective", {.interpolation = glass::Interpolation::noperspective}},
    {"flat", {.interpolation = glass::Interpolation::flat}},
    {"4 subpixel bits", {.subpixel_bits = 4}},
    {"viewport and scissor off the origin, odd", {.viewport = glass::Rect{-17, 9, 150, 131}, .scissor = glass::Rect{5, 3, 141, 100}}},
};

TEST(WideFragment, TheHardCaseSceneGivesTheScalarBitsInEveryMode) {
  for (const unsigned seed : {8u, 9u}) {
    const hard_cases_scene::Scene scene = hard_cases_scene::hard_cases(seed);
    for (const auto& [name, options] : kHardCaseOptions) {
      SCOPED_TRACE(std::string(name) + ", seed " + std::to_string(seed));
      DrawOptions o = options;
      o.threads = 1;
      const Buffers scalar = draw(scene.vertices, scene.indices, hard_cases_scene::HardCaseShader{}, o, ShadingPath::scalar, 2);
      EXPECT_GT(scalar.stats.fragments_shaded, 0u);
      for (const auto& [threads, tile] : {std::pair{1, 64}, {2, 4}, {2, 5}, {3, 13}, {2, 128}}) {
        SCOPED_TRACE("threads " + std::to_string(threads) + ", tile " + std::to_string(tile));
        o.threads = threads, o.tile_size = tile;
        expect_identical(scalar, draw(scene.vertices, scene.indices, hard_cases_scene::HardCaseShader{}, o,
                                      ShadingPath::wide, 2));
      }
    }
  }
}

// Random lit meshes: slivers, tiny and large triangles, normals of every length (zero
// included), point lights on the surface, behind it and far away, every specular model and
// shininess 0 to 2048.
struct LitScene {
  std::vector<glass::MeshVertex> vertices;
  std::vector<std::uint32_t> indices;
  glass::Lights lights;
  glass::Material material;
  glm::mat4 view_projection{1};
};

LitScene random_lit_scene(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-1.5f, 1.5f), unit(0, 1), small(-0.02f, 0.02f);
  LitScene s;
  // Drawn one call at a time, each constructor's arguments and add's last first (GCC's order), so
  // a seed names the same scene under GCC and clang.
  const auto random_pos = [&] {
    vec3 p(0);
    for (int k = 2; k >= 0; --k) p[k] = pos(rng);
    return p;
  };
  const auto random_small = [&](int n) {  // the first n coordinates, the others 0
    vec3 p(0);
    for (int k = n - 1; k >= 0; --k) p[k] = small(rng);
    return p;
  };
  const auto vertex = [&](vec3 p) {
    glass::MeshVertex v;
    v.position = p;
    const float kind = unit(rng);
    v.normal = kind < 0.05f ? vec3(0) : kind < 0.1f ? vec3(1e-25f, 0, 0) : kind < 0.15f ? vec3(3e20f, -1e20f, 0)
                                                                       : random_pos();
    return v;
  };
  const auto add = [&](vec3 a, vec3 b, vec3 c) {
    for (const vec3 p : {a, b, c}) {
      s.indices.push_back(std::uint32_t(s.vertices.size()));
      s.vertices.push_back(vertex(p));
    }
  };
  for (int i = 0; i < 300; ++i) {
    const vec3 c = random_pos(), b = random_pos(), a = random_pos();
    add(a, b, c);
  }
  for (int i = 0; i < 300; ++i) {  // slivers and tiny triangles
    const vec3 a = random_pos();
    const vec3 b = i % 2 ? a + random_small(2) : random_pos();
    add(a, b, a + random_small(3));
  }
  s.lights.ambient = vec3(0.05f, 0.07f, 0.1f);
  s.lights.points.push_back({vec3(2, 2, 3), vec3(1, 0.9f, 0.8f), 1.0f, 0.1f, 0.02f});
  s.lights.points.push_back({s.vertices[7].position, vec3(0.5f, 0.5f, 1)});  // on the surface: d = 0 at a vertex
  s.lights.points.push_back({vec3(0, 0, -30), vec3(0.3f), 0.0f, 0.0f, 0.0f});  // no attenuation terms: k = 0
  s.lights.directionals.push_back({vec3(-1, -1, -1), vec3(0.2f, 0.3f, 0.2f)});
  s.lights.directionals.push_back({vec3(0), vec3(0.1f)});  // no direction
  for (int k = 2; k >= 0; --k) s.material.diffuse[k] = unit(rng);
  s.material.specular = vec3(0.6f);
  s.view_projection = glm::perspective(1.0f, float(kWidth) / kHeight, 0.1f, 20.0f) *
                      glm::lookAt(vec3(0.3f, 0.2f, 3.5f), vec3(0), vec3(0, 1, 0));
  return s;
}

template <class Shader>
Shader lit_shader(const LitScene& s, glass::Specular model, float shininess) {
  Shader shader;
  shader.view_projection = s.view_projection;
  shader.lights = &s.lights;
  shader.material = s.material;
  shader.material.specular_model = model;
  shader.material.shininess = shininess;
  shader.eye = vec3(0.3f, 0.2f, 3.5f);
  return shader;
}

template <class Shader>
void expect_lit_scenes_identical() {
  for (const unsigned seed : {1u, 2u, 3u}) {
    const LitScene s = random_lit_scene(seed);
    for (const glass::Specular model : {glass::Specular::none, glass::Specular::phong, glass::Specular::blinn_phong})
      for (const float shininess : {0.0f, 1.0f, 7.5f, 32.0f, 2048.0f}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + ", specular model " + std::to_string(int(model)) +
                     ", shininess " + std::to_string(shininess));
        const Shader shader = lit_shader<Shader>(s, model, shininess);
        const Buffers scalar = draw(s.vertices, s.indices, shader, {.threads = 1}, ShadingPath::scalar);
        EXPECT_GT(scalar.stats.fragments_shaded, 10000u);
        expect_identical(scalar, draw(s.vertices, s.indices, shader, {.threads = 1}, ShadingPath::wide));
        expect_identical(scalar, draw(s.vertices, s.indices, shader, {.threads = 2, .tile_size = 16}, ShadingPath::wide));
        if (model != glass::Specular::none) break;  // the lobe's exponent matters only with a lobe
      }
  }
}

TEST(WideFragment, PhongShaderGivesTheScalarBits) { expect_lit_scenes_identical<glass::PhongShader>(); }
TEST(WideFragment, GouraudShaderGivesTheScalarBits) { expect_lit_scenes_identical<glass::GouraudShader>(); }
TEST(WideFragment, FlatShaderGivesTheScalarBits) { expect_lit_scenes_identical<glass::FlatShader>(); }

// The lecture's lit-texture shader, its two uniforms on and off, on a textured sphere with
// a point light inside it for some fragments (no direction: the scalar branch gives no diffuse).
TEST(WideFragment, LitTextureShaderGivesTheScalarBits) {
  glass::Image checker(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) checker.at(x, y) = ((x / 8 + y / 8) % 2) ? vec4(0.9f, 0.8f, 0.2f, 1) : vec4(0.1f, 0.3f, 0.7f, 0.5f);
  const glass::Texture texture(checker);
  glass::LitTextureShader shader;
  shader.view_projection = glm::perspective(1.0f, float(kWidth) / kHeight, 0.1f, 10.0f) *
                           glm::lookAt(vec3(0.2f, 0.3f, 2.6f), vec3(0), vec3(0, 1, 0));
  shader.point_lighting_location = vec3(0.3f, 0.2f, 0.9f);
  shader.sampler = glass::Sampler2D{&texture, {}};
  glass::Mesh sphere = glass::make_uv_sphere(48, 24);
  for (const bool lighting : {true, false})
    for (const bool textures : {true, false}) {
      SCOPED_TRACE(std::string("lighting ") + (lighting ? "on" : "off") + ", textures " + (textures ? "on" : "off"));
      shader.use_lighting = lighting, shader.use_textures = textures;
      const Buffers scalar = draw(sphere.vertices, sphere.indices, shader, {.threads = 1}, ShadingPath::scalar);
      EXPECT_GT(scalar.stats.fragments_shaded, 5000u);
      expect_identical(scalar, draw(sphere.vertices, sphere.indices, shader, {.threads = 2}, ShadingPath::wide));
    }
}

// The normal-mapping shaders (world and tangent space) and the tangent-frame debug shader: a
// bumpy height map's normals, mip-mapped and anisotropic sampling, with and without a
// base-colour texture, point and directional lights.
glass::Image bumpy_normal_map() {
  glass::Image heights(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) heights.at(x, y) = vec4(std::sin(float(x) * 0.7f) * std::cos(float(y) * 0.4f) * 2.0f);
  return glass::height_to_normal_map(heights, 3.0f);
}
glass::Image colour_ramp() {
  glass::Image colours(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) colours.at(x, y) = vec4(float(x) / 31.0f, float(y) / 31.0f, 0.5f, 1.0f);
  return colours;
}

struct NormalMappedScene {
  glass::Texture map{bumpy_normal_map()}, base{colour_ramp()};
  glass::Lights lights;
  glass::Mesh sphere = glass::make_uv_sphere(48, 24);
  glm::mat4 view_projection = glm::perspective(1.0f, float(kWidth) / kHeight, 0.1f, 10.0f) *
                              glm::lookAt(vec3(0.4f, 0.3f, 2.4f), vec3(0), vec3(0, 1, 0));
  NormalMappedScene() {
    lights.ambient = vec3(0.05f);
    lights.points.push_back({vec3(1.5f, 1.0f, 2.0f), vec3(1.0f, 0.9f, 0.8f), 1.0f, 0.05f, 0.01f});
    lights.points.push_back({vec3(-2.0f, 0.5f, 1.0f), vec3(0.3f, 0.3f, 0.6f)});
    lights.directionals.push_back({vec3(0, -1, -0.5f), vec3(0.3f)});
    glass::generate_tangents(sphere);
  }
};

template <class Shader, class Configure>
void expect_normal_mapped_identical(Configure&& configure) {
  const NormalMappedScene scene;
  for (const int aniso : {1, 16})
    for (const bool textured : {false, true}) {
      SCOPED_TRACE("anisotropy " + std::to_string(aniso) + (textured ? ", base colour" : ", no base colour"));
      const glass::SamplerState state{.mip_filter = glass::MipFilter::linear, .max_anisotropy = aniso};
      Shader shader;
      shader.view_projection = scene.view_projection;
      shader.normal_map = glass::Sampler2D{&scene.map, state};
      configure(shader, scene, textured ? glass::Sampler2D{&scene.base, state} : glass::Sampler2D{});
      const auto& v = scene.sphere.vertices;
      const auto& i = scene.sphere.indices;
      draw(v, i, shader, {.threads = 1}, ShadingPath::scalar);  // builds the mip chains once
      const Buffers scalar = draw(v, i, shader, {.threads = 1}, ShadingPath::scalar);
      EXPECT_GT(scalar.stats.fragments_shaded, 5000u);
      expect_identical(scalar, draw(v, i, shader, {.threads = 2}, ShadingPath::wide));
    }
}

template <class Shader>
void light_it(Shader& shader, const NormalMappedScene& scene, const glass::Sampler2D& base) {
  shader.eye = vec3(0.4f, 0.3f, 2.4f);
  shader.lights = &scene.lights;
  shader.material.specular = vec3(0.4f);
  shader.base_color = base;
}

TEST(WideFragment, WorldSpaceNormalMapShaderGivesTheScalarBits) {
  expect_normal_mapped_identical<glass::WorldSpaceNormalMapShader>(light_it<glass::WorldSpaceNormalMapShader>);
}

TEST(WideFragment, TangentSpaceNormalMapShaderGivesTheScalarBits) {
  expect_normal_mapped_identical<glass::TangentSpaceNormalMapShader>(light_it<glass::TangentSpaceNormalMapShader>);
}

TEST(WideFragment, TangentFrameDebugShaderGivesTheScalarBitsInEveryView) {
  for (const glass::TangentFrameView view : {glass::TangentFrameView::tangent, glass::TangentFrameView::bitangent,
                                             glass::TangentFrameView::normal, glass::TangentFrameView::handedness,
                                             glass::TangentFrameView::mapped_normal}) {
    SCOPED_TRACE("view " + std::to_string(int(view)));
    expect_normal_mapped_identical<glass::TangentFrameDebugShader>(
        [view](glass::TangentFrameDebugShader& s, const NormalMappedScene&, const glass::Sampler2D&) { s.view = view; });
  }
}

// glTF's metallic-roughness shader: every texture (base colour with an alpha that MASK discards
// in some lanes of a block, metallic-roughness, occlusion, emissive, the normal map), uv
// transforms, a normal scale, roughness 0 (no highlight: D is 0) and 0.6, and back faces of a
// double-sided material drawn over the front ones (depth test always).
TEST(WideFragment, PbrShaderGivesTheScalarBits) {
  const NormalMappedScene scene;
  glass::Image spots(32, 32), surface(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      spots.at(x, y) = vec4(0.9f, 0.6f, 0.3f, ((x / 3 + y / 5) % 3) ? 1.0f : 0.2f);
      surface.at(x, y) = vec4(float(y) / 31.0f, float(x) / 31.0f, float((x * 7 + y * 3) % 32) / 31.0f, 1.0f);
    }
  const glass::Texture base(spots), material(surface), emissive(colour_ramp());
  const glass::SamplerState state{.mip_filter = glass::MipFilter::linear};
  int cases = 0, discarding = 0;
  for (const bool textured : {false, true})
    for (const float cutoff : {-1.0f, 0.5f})
      for (const float roughness : {0.0f, 0.6f})
        for (const glass::CompareOp depth : {glass::CompareOp::less, glass::CompareOp::always}) {
          SCOPED_TRACE(std::string(textured ? "textured" : "factors only") + ", cutoff " + std::to_string(cutoff) +
                       ", roughness " + std::to_string(roughness) + (depth == glass::CompareOp::always ? ", back faces" : ""));
          glass::PbrShader shader;
          shader.view_projection = scene.view_projection;
          shader.normals = glass::normal_matrix(shader.model);
          shader.lights = &scene.lights;
          shader.eye = vec3(0.4f, 0.3f, 2.4f);
          shader.material = {.base_color = vec3(0.8f, 0.7f, 0.9f), .metallic = 0.3f, .roughness = roughness,
                             .emissive = vec3(0.02f, 0.01f, 0.0f)};
          shader.opacity = 0.9f;
          shader.alpha_cutoff = cutoff;
          shader.two_sided = true;
          if (textured) {
            shader.maps.base_color = {&base, state};
            shader.maps.metallic_roughness = {&material, state};
            shader.maps.occlusion = {&material, state};
            shader.maps.emissive = {&emissive, state};
            shader.maps.normal = {&scene.map, state};
            shader.maps.normal_scale = roughness == 0.0f ? 1.0f : 0.6f;
            shader.maps.occlusion_strength = 0.8f;
            shader.maps.base_color_uv = glass::gltf_uv_transform(vec2(0.1f, 0.2f), 0.3f, vec2(2.0f, 1.5f));
            shader.maps.normal_uv = glass::gltf_uv_transform(vec2(0.0f), 0.0f, vec2(3.0f, 2.0f));
          }
          const auto& v = scene.sphere.vertices;
          const auto& i = scene.sphere.indices;
          const DrawOptions options{.depth_compare = depth};
          DrawOptions one = options, two = options;
          one.threads = 1, two.threads = 2;
          draw(v, i, shader, one, ShadingPath::scalar);  // builds the mip chains once
          const Buffers scalar = draw(v, i, shader, one, ShadingPath::scalar);
          EXPECT_GT(scalar.stats.fragments_shaded, 4000u);
          discarding += scalar.stats.fragments_discarded > 0;
          expect_identical(scalar, draw(v, i, shader, two, ShadingPath::wide));
          ++cases;
        }
  EXPECT_EQ(cases, 16);
  EXPECT_GE(discarding, 4);  // MASK discarded fragments in every textured case with a cutoff
}

// Every scene file in examples/scenes through render(), both ways: the scene layer's
// variants (each with its wide fragment()), at two threads.
TEST(WideFragment, EverySceneFileRendersTheSameBothWays) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(GLASS_SCENES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const glass::Scene scene = glass::load_scene(entry.path().string());
    glass::RenderOptions options{.width = 160, .height = 120, .threads = 2};
    options.shading = ShadingPath::scalar;
    const glass::RenderResult scalar = glass::render(scene, options);
    options.shading = ShadingPath::wide;
    const glass::RenderResult wide = glass::render(scene, options);
    ASSERT_EQ(scalar.image.width, wide.image.width);
    bool same = true;
    for (int y = 0; y < scalar.image.height; ++y)
      for (int x = 0; x < scalar.image.width; ++x)
        same = same && std::memcmp(&scalar.image.at(x, y), &wide.image.at(x, y), sizeof(vec4)) == 0;
    EXPECT_TRUE(same);
    EXPECT_EQ(scalar.stats, wide.stats);
    glass::SimulationCounters a = scalar.counters, b = wide.counters;
    EXPECT_EQ(a, b);
    ++scenes;
  }
  EXPECT_GE(scenes, 5);
}

// A sphere whose vertex colours (MeshVertex::color, glTF's COLOR_0) change over it, alpha too.
std::shared_ptr<const glass::Mesh> colored_sphere() {
  glass::Mesh m = glass::make_uv_sphere(24, 12);
  for (glass::MeshVertex& v : m.vertices)
    v.color = vec4(0.5f + 0.5f * v.position.x, 0.5f + 0.5f * v.position.y, 0.75f, 0.5f + 0.5f * v.position.z);
  return std::make_shared<const glass::Mesh>(std::move(m));
}

// Every vertex_color variant (render_variants.hpp's table: unlit, phong and pbr, with and without
// a texture, phong with and without specular, pbr with and without a normal map and a MASK that the
// colours' alpha decides) through render(), both ways, at two threads.
TEST(WideFragment, EveryVertexColourVariantRendersTheSameBothWays) {
  glass::Image texels(8, 8), bumps(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      texels.at(x, y) = vec4(0.3f + 0.08f * float(x), 0.9f - 0.1f * float(y), 0.5f, 1);
      bumps.at(x, y) = vec4(0.5f + 0.05f * float(x - 4), 0.5f + 0.05f * float(y - 4), 1, 1);
    }
  const auto texture = [](const glass::Image& i) {
    return glass::TextureSlot{.texture = std::make_shared<const glass::Texture>(i)};
  };
  int variants = 0;
  for (const glass::ShadingModel model : {glass::ShadingModel::unlit, glass::ShadingModel::phong, glass::ShadingModel::pbr})
    for (const bool textured : {false, true})
      for (const bool other_axis : {false, true}) {  // phong: specular; pbr: a normal map and MASK; unlit: none
        if (model == glass::ShadingModel::unlit && other_axis) continue;
        glass::Scene scene;
        scene.settings.width = 96, scene.settings.height = 72;
        scene.camera.eye = {0.3f, 0.4f, 3.2f};
        scene.lights.ambient = vec3(0.1f);
        scene.lights.points.push_back({.position = {2, 2, 2}, .color = {0.8f, 0.7f, 0.6f}, .linear = 0.1f});
        glass::SceneObject ball{.name = "ball", .mesh = colored_sphere()};
        glass::MaterialDesc& m = ball.material;
        m.shading = model;
        m.material.diffuse = {0.9f, 0.8f, 0.7f};
        m.material.specular = vec3(model == glass::ShadingModel::phong && other_axis ? 0.5f : 0.0f);
        if (textured) m.base_color = texture(texels);
        if (model == glass::ShadingModel::pbr && other_axis) {
          m.normal_map = texture(bumps);
          m.alpha_mode = glass::AlphaMode::mask;
          m.alpha_cutoff = 0.4f;
        }
        scene.objects.push_back(ball);
        SCOPED_TRACE(std::string(glass::shading_model_name(model)) + (textured ? " textured" : "") +
                     (other_axis ? " (specular or normal map)" : ""));
        glass::RenderOptions options{.threads = 2};
        options.shading = ShadingPath::scalar;
        const glass::RenderResult scalar = glass::render(scene, options);
        options.shading = ShadingPath::wide;
        const glass::RenderResult wide = glass::render(scene, options);
        ASSERT_EQ(scalar.variants.size(), 1u);
        EXPECT_NE(scalar.variants[0].find("+vertex_color"), std::string::npos) << scalar.variants[0];
        EXPECT_EQ(scalar.variants, wide.variants);
        EXPECT_TRUE(std::memcmp(scalar.image.pixels.data(), wide.image.pixels.data(),
                                scalar.image.pixels.size() * sizeof(vec4)) == 0);
        EXPECT_EQ(scalar.stats, wide.stats);
        EXPECT_EQ(scalar.counters, wide.counters);
        EXPECT_GT(scalar.stats.fragments_shaded, 1000u);
        ++variants;
      }
  EXPECT_EQ(variants, 10);
}

// The contract's own example (shader.hpp's header), and a user shader with only a
// scalar fragment(): the first takes the wide path when asked, the second never does.
std::atomic<int> wide_calls{0};
struct NormalColour {
  struct Varyings {
    vec3 normal;
  };
  struct WideVaryings {
    glass::WVec3 normal;
  };
  glm::mat4 view_projection{1};
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {view_projection * vec4(in.position, 1), {in.normal}};
  }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const {
    return vec4(glm::normalize(f.varyings.normal) * 0.5f + 0.5f, 1.0f);
  }
  glass::WideColor fragment(const glass::WideFragment<Varyings, WideVaryings>& f) const {
    ++wide_calls;
    // glm::normalize is v * inversesqrt(dot(v, v)), inversesqrt 1 / sqrt: the same here.
    const glass::WFloat inv = 1.0f / glass::sqrt(glass::dot(f.varyings.normal, f.varyings.normal));
    const glass::WVec3 n = f.varyings.normal * inv;
    return {glass::WVec4(n * glass::WFloat(0.5f) + glass::WVec3(vec3(0.5f)), 1.0f)};
  }
};
static_assert(glass::has_wide_fragment<NormalColour>);
struct ScalarOnly {
  struct Varyings {};
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const { return {vec4(in.position, 1), {}}; }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>&) const { return vec4(1); }
};
static_assert(!glass::has_wide_fragment<ScalarOnly>);
static_assert(glass::has_wide_fragment<glass::LitTextureShader>);

// A user's shader written once over the lane type (shader.hpp's form): one fragment() body, both
// paths, the same bits. Blinn-Phong on a texel, as a student would write it against the library.
std::atomic<int> written_once_wide_calls{0};
struct WrittenOnce {
  template <class F>
  struct VaryingsOf {
    glass::Vec3<F> position;
    glass::Vec3<F> normal;
    glass::Vec2<F> uv;
  };
  using Varyings = VaryingsOf<float>;
  glm::mat4 view_projection{1};
  const glass::Lights* lights = nullptr;
  glass::Material material{.specular = vec3(0.4f)};
  vec3 eye{0, 0, 3};
  glass::Sampler2D sampler;
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {view_projection * vec4(in.position, 1), {in.position, in.normal, in.uv}};
  }
  template <class Frag>
  glass::FragmentColor<Frag> fragment(const Frag& f) const {
    using F = typename Frag::Lane;
    using V = glass::Vec3<F>;
    if constexpr (glass::is_wide<F>) ++written_once_wide_calls;
    const V n = glass::safe_normalize(f.varyings.normal, V(vec3(0, 0, 1)), f.active);
    const glass::Vec4<F> texel = glass::texture_grad(sampler, f.varyings.uv, f.dFdx().uv, f.dFdy().uv, f.active);
    const V diffuse = material.diffuse * glass::xyz(texel);
    // A branch on a lane value is a select: the lanes facing away are darkened.
    const V lit = glass::shade(*lights, material, diffuse, f.varyings.position, n, eye, f.active);
    const V c = glass::select(dot(n, V(vec3(0, 0, 1))) < 0.0f, lit * 0.5f, lit);
    return {glass::Vec4<F>(c, F(1.0f))};
  }
};
static_assert(glass::has_wide_fragment<WrittenOnce>);
// Every library shader with a wide path has it from its one fragment() body.
static_assert(glass::has_wide_fragment<glass::PhongShader> && glass::has_wide_fragment<glass::GouraudShader> &&
              glass::has_wide_fragment<glass::FlatShader> && glass::has_wide_fragment<glass::WorldSpaceNormalMapShader> &&
              glass::has_wide_fragment<glass::TangentSpaceNormalMapShader> &&
              glass::has_wide_fragment<glass::TangentFrameDebugShader> && glass::has_wide_fragment<glass::PbrShader>);

TEST(WideFragment, AShaderWrittenOnceGivesTheSameBitsOnBothPaths) {
  glass::Image checks(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) checks.at(x, y) = ((x / 4 + y / 4) % 2) ? vec4(1) : vec4(0.2f, 0.4f, 0.8f, 1);
  const glass::Texture texture(checks);
  glass::Lights lights;
  lights.points.push_back(glass::PointLight{.position = vec3(1, 2, 3)});
  lights.directionals.push_back(glass::DirectionalLight{.direction = vec3(0, -1, -1), .color = vec3(0.3f)});
  WrittenOnce shader;
  shader.view_projection = glm::perspective(1.0f, 1.0f, 0.1f, 10.0f) * glm::lookAt(vec3(0, 0, 3), vec3(0), vec3(0, 1, 0));
  shader.lights = &lights;
  shader.sampler = {&texture, {.mip_filter = glass::MipFilter::linear}};
  const glass::Mesh sphere = glass::make_uv_sphere(24, 12);
  glass::RenderTarget warm(16, 16);
  glass::draw(warm, sphere, shader);  // the mip chain is built (and counted) on first use: not in the comparison
  written_once_wide_calls = 0;
  EXPECT_EQ(glass::wide_scalar_difference(sphere, shader), "");
  EXPECT_GT(written_once_wide_calls, 100);  // the wide instantiation ran
}

TEST(WideFragment, AUserShaderWithAWideFragmentAgreesInOneLine) {
  NormalColour shader;
  shader.view_projection = glm::perspective(1.0f, 1.0f, 0.1f, 10.0f) * glm::lookAt(vec3(0, 0, 3), vec3(0), vec3(0, 1, 0));
  const glass::Mesh sphere = glass::make_uv_sphere(24, 12);
  wide_calls = 0;
  EXPECT_EQ(glass::wide_scalar_difference(sphere, shader), "");
  EXPECT_GT(wide_calls, 100);  // the wide path ran
}

// A wide fragment() that gets one lane wrong is caught, with the pixel named.
struct OffByOneLane : NormalColour {
  using NormalColour::fragment;
  glass::WideColor fragment(const glass::WideFragment<Varyings, WideVaryings>& f) const {
    glass::WideColor c = NormalColour::fragment(f);
    c.color.x[5] = std::nextafter(float(c.color.x[5]), 2.0f);
    return c;
  }
};

TEST(WideFragment, AWideFragmentThatDiffersIsCaughtAtItsPixel) {
  OffByOneLane shader;
  shader.view_projection = glm::perspective(1.0f, 1.0f, 0.1f, 10.0f) * glm::lookAt(vec3(0, 0, 3), vec3(0), vec3(0, 1, 0));
  const std::string d = glass::wide_scalar_difference(glass::make_uv_sphere(24, 12), shader);
  EXPECT_NE(d.find("pixel ("), std::string::npos) << d;
}

TEST(WideFragment, TheSingleThreadedModeAndTracesKeepTheScalarPath) {
  NormalColour shader;
  shader.view_projection = glm::perspective(1.0f, 1.0f, 0.1f, 10.0f) * glm::lookAt(vec3(0, 0, 3), vec3(0), vec3(0, 1, 0));
  const glass::Mesh sphere = glass::make_uv_sphere(24, 12);
  glass::RenderTarget target(64, 64);
  wide_calls = 0;
  glass::draw(target, sphere, shader, {.threads = 1});  // automatic: the single-threaded mode is scalar
  EXPECT_EQ(wide_calls, 0);
  glass::PixelTrace trace{.pixel = {32, 32}};
  glass::draw(target, sphere, shader, {.threads = 2, .shading = ShadingPath::wide, .trace = &trace});
  EXPECT_EQ(wide_calls, 0);
  glass::draw(target, sphere, shader, {.threads = 2, .rasterizer = glass::Rasterizer::scanline});
  EXPECT_EQ(wide_calls, 0);
  target.clear(vec4(0, 0, 0, 1), 1.0f);  // (the draws above left the sphere's depth: nothing would pass)
  glass::draw(target, sphere, shader, {.threads = 2});  // automatic with threads: wide, in an optimised build
#if defined(__OPTIMIZE__)
  EXPECT_GT(wide_calls, 0);
#else
  EXPECT_EQ(wide_calls, 0);  // a Debug build keeps the scalar path unless asked (draw.hpp)
#endif
}

}  // namespace
