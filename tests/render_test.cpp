// glass::render(): each material's compile-time variant draws what the hand-written shader
// draws, bit for bit; supersampling is a box filter over a finer render; render_with draws a
// caller's shader on the same scene; bad options are errors naming the value.
#include <gmock/gmock.h>
#include <fstream>
#include <gtest/gtest.h>

#include <glass.hpp>
#include <scene/render.hpp>
#include <scene/scene_file.hpp>
#include <scene/scene_shader.hpp>

#include "test_util.hpp"

namespace glass {
namespace {

Scene sphere_scene(ShadingModel model, vec3 specular = vec3(0.5f), int points = 1, int directionals = 1) {
  Scene scene;
  scene.settings.width = 96, scene.settings.height = 72;
  scene.camera.eye = {0.3f, 0.4f, 3.2f};
  scene.lights.ambient = vec3(0.1f);
  for (int i = 0; i < points; ++i)
    scene.lights.points.push_back({.position = {2.0f - float(i), 2, 2}, .color = {0.8f, 0.7f, 0.6f}, .linear = 0.1f});
  for (int i = 0; i < directionals; ++i)
    scene.lights.directionals.push_back({.direction = {-0.3f, -1, -0.5f}, .color = {0.3f, 0.3f, 0.4f}});
  SceneObject ball{.name = "ball", .mesh = ShapeSphere{.segments = 24, .rings = 12}};
  ball.transform.rotate_degrees = {10, 20, 0};
  ball.material.shading = model;
  ball.material.material.diffuse = {0.7f, 0.5f, 0.3f};
  ball.material.material.specular = specular;
  ball.material.material.shininess = 24;
  scene.objects.push_back(ball);
  return scene;
}

// The same scene drawn by hand: the shader the lessons use, its uniforms from the scene.
template <class Shader>
Image draw_by_hand(const Scene& scene, Shader shader, Interpolation interpolation = Interpolation::perspective,
                   std::optional<Mesh> mesh_override = std::nullopt) {
  RenderTarget target(scene.settings.width, scene.settings.height);
  target.clear(scene.settings.background);
  const SceneObject& o = scene.objects[0];
  const ShapeSphere s = std::get<ShapeSphere>(o.mesh);
  const Mesh mesh = mesh_override ? *mesh_override : make_uv_sphere(s.segments, s.rings, s.radius);
  shader.model = o.transform.to_matrix();
  shader.view_projection =
      scene.camera.view_projection(float(scene.settings.width) / float(scene.settings.height));
  shader.normals = normal_matrix(shader.model);
  shader.lights = &scene.lights;
  shader.material = o.material.material;
  shader.eye = scene.camera.eye;
  draw(target, mesh, shader, DrawOptions{.interpolation = interpolation});
  return target.image();
}

using testing::same_pixels;

bool any_lit_pixel(const Image& image) {
  for (const vec4& p : image.pixels)
    if (p.r > 0.2f) return true;
  return false;
}

TEST(Render, PhongVariantEqualsPhongShaderBitForBit) {
  const Scene scene = sphere_scene(ShadingModel::phong);
  const RenderResult r = render(scene);
  ASSERT_TRUE(any_lit_pixel(r.image));
  EXPECT_EQ(r.variants, std::vector<std::string>{"phong+specular+point+directional"});
  EXPECT_TRUE(same_pixels(r.image, draw_by_hand(scene, PhongShader{})));
}

TEST(Render, FlatVariantEqualsPhongShaderDrawnFlatBitForBit) {
  // Flat is lit once per vertex now (FlatShader, the scene's flat variant), and still gives
  // exactly what lighting every fragment with the provoking vertex's inputs gave.
  const Scene scene = sphere_scene(ShadingModel::flat);
  const Image phong_drawn_flat = draw_by_hand(scene, PhongShader{}, Interpolation::flat);
  ASSERT_TRUE(any_lit_pixel(phong_drawn_flat));
  EXPECT_TRUE(same_pixels(render(scene).image, phong_drawn_flat));
  EXPECT_TRUE(same_pixels(draw_by_hand(scene, FlatShader{}), phong_drawn_flat));  // any interpolation mode
  EXPECT_TRUE(same_pixels(draw_by_hand(scene, FlatShader{}, Interpolation::flat), phong_drawn_flat));
}

TEST(Render, GouraudVariantEqualsGouraudShaderBitForBit) {
  const Scene scene = sphere_scene(ShadingModel::gouraud);
  EXPECT_TRUE(same_pixels(render(scene).image, draw_by_hand(scene, GouraudShader{})));
}

TEST(Render, VariantsWithoutSpecularOrALightTypeEqualTheFullShader) {
  // Leaving a term out at compile time must not change a bit of what remains.
  for (const auto& [specular, points, directionals] :
       std::vector<std::tuple<vec3, int, int>>{{vec3(0), 1, 1}, {vec3(0.5f), 0, 1}, {vec3(0.5f), 2, 0}, {vec3(0), 0, 0}}) {
    for (ShadingModel model : {ShadingModel::phong, ShadingModel::gouraud}) {
      const Scene scene = sphere_scene(model, specular, points, directionals);
      const Image by_hand = model == ShadingModel::phong ? draw_by_hand(scene, PhongShader{})
                                                         : draw_by_hand(scene, GouraudShader{});
      const RenderResult r = render(scene);
      EXPECT_TRUE(same_pixels(r.image, by_hand)) << r.variants[0];
    }
  }
  EXPECT_EQ(render(sphere_scene(ShadingModel::phong, vec3(0), 0, 0)).variants, std::vector<std::string>{"phong"});
  Scene none = sphere_scene(ShadingModel::phong);
  none.objects[0].material.material.specular_model = Specular::none;
  EXPECT_EQ(render(none).variants, std::vector<std::string>{"phong+point+directional"});
}

TEST(Render, NormalMappedVariantEqualsWorldSpaceNormalMapShaderBitForBit) {
  Scene scene = sphere_scene(ShadingModel::normal_mapped);
  Image heights(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) heights.at(x, y) = vec4(float((x * 7 + y * 3) % 11) / 11.0f);
  const auto map = std::make_shared<const Texture>(height_to_normal_map(heights, 2.0f));
  scene.objects[0].material.normal_map = TextureSlot{.texture = map, .sampler = {.mip_filter = MipFilter::linear}};
  const RenderResult r = render(scene);
  EXPECT_EQ(r.variants, std::vector<std::string>{"normal_mapped+specular+point+directional"});
  Mesh mesh = make_uv_sphere(24, 12);
  generate_tangents(mesh, TangentMethod::lecture);
  WorldSpaceNormalMapShader shader;
  shader.normal_map = Sampler2D{map.get(), scene.objects[0].material.normal_map->sampler};
  EXPECT_TRUE(same_pixels(r.image, draw_by_hand(scene, shader, Interpolation::perspective, mesh)));
}

TEST(Render, AWhiteTextureChangesNoBitOfThePhongImage) {
  // diffuse × 1 is diffuse: the textured variant computes exactly the untextured one's light.
  const Scene plain = sphere_scene(ShadingModel::phong);
  Scene textured = plain;
  Image white(4, 4, vec4(1));
  textured.objects[0].material.base_color = TextureSlot{.texture = std::make_shared<const Texture>(white)};
  const RenderResult r = render(textured);
  EXPECT_EQ(r.variants, std::vector<std::string>{"phong+texture+specular+point+directional"});
  EXPECT_TRUE(same_pixels(r.image, render(plain).image));
  EXPECT_GT(r.counters.texture_samples, 0u);
}

TEST(Render, UnlitDrawsTheDiffuseColourTimesTheTexture) {
  Scene scene = sphere_scene(ShadingModel::unlit);
  const RenderResult r = render(scene);
  EXPECT_EQ(r.variants, std::vector<std::string>{"unlit"});
  const vec4 centre = r.image.at(48, 36);
  EXPECT_EQ(centre, vec4(0.7f, 0.5f, 0.3f, 1.0f));
  Image half(2, 2, vec4(0.5f, 0.5f, 0.5f, 1));
  scene.objects[0].material.base_color = TextureSlot{.texture = std::make_shared<const Texture>(half)};
  EXPECT_EQ(render(scene).image.at(48, 36), vec4(0.35f, 0.25f, 0.15f, 1.0f));
}

bool drawn(const Image& image, vec4 background) {
  for (const vec4& p : image.pixels)
    if (p != background) return true;
  return false;
}

// A sphere mesh with every vertex's colour `c` (MeshVertex::color).
std::shared_ptr<const Mesh> sphere_colored(vec4 c) {
  Mesh m = make_uv_sphere(24, 12);
  for (MeshVertex& v : m.vertices) v.color = c;
  return std::make_shared<const Mesh>(std::move(m));
}

TEST(Render, VertexColoursMultiplyTheBaseColourInUnlitPhongAndPbr) {
  // One colour at every vertex: interpolated exactly (a_0 + μ(a_1 − a_0) with equal a_i), so the
  // image is the one of a material whose colour is the product, bit for bit; a white texture
  // multiplies by 1 (with the uv varyings of the textured variants).
  const vec4 c(0.5f, 0.75f, 0.25f, 1.0f);
  for (const ShadingModel model : {ShadingModel::unlit, ShadingModel::phong, ShadingModel::pbr})
    for (const bool textured : {false, true}) {
      SCOPED_TRACE(std::string(shading_model_name(model)) + (textured ? " textured" : ""));
      Scene colored = sphere_scene(model);
      if (textured)
        colored.objects[0].material.base_color = TextureSlot{.texture = std::make_shared<const Texture>(Image(4, 4, vec4(1)))};
      Scene product = colored;
      colored.objects[0].mesh = sphere_colored(c);
      product.objects[0].mesh = sphere_colored(vec4(1));  // white: no vertex_color variant
      product.objects[0].material.material.diffuse *= vec3(c);
      const RenderResult a = render(colored), b = render(product);
      ASSERT_EQ(a.variants.size(), 1u);
      EXPECT_EQ(a.variants[0], b.variants[0] + "+vertex_color");
      EXPECT_TRUE(same_pixels(a.image, b.image));
      EXPECT_TRUE(drawn(a.image, colored.settings.background));
      // The colour's varying (rgb; pbr rgba) is interpolated only in the coloured variant: the
      // counter grows by a whole multiple of its floats for each fragment shaded.
      const std::uint64_t extra = model == ShadingModel::pbr ? 4 : 3;
      const std::uint64_t more = a.counters.varying_floats_interpolated - b.counters.varying_floats_interpolated;
      EXPECT_GT(more, 0u);
      EXPECT_EQ(more % (extra * a.stats.fragments_shaded), 0u) << more;
    }
}

TEST(Render, AVertexColoursAlphaDecidesAPbrMaskAndOtherModelsWarn) {
  Scene scene = sphere_scene(ShadingModel::pbr);
  scene.objects[0].material.alpha_mode = AlphaMode::mask;
  scene.objects[0].material.alpha_cutoff = 0.5f;
  scene.objects[0].mesh = sphere_colored(vec4(1, 1, 1, 0.25f));  // below the cutoff: every fragment discarded
  const RenderResult masked = render(scene);
  for (const vec4& p : masked.image.pixels) ASSERT_EQ(p, scene.settings.background);
  scene.objects[0].mesh = sphere_colored(vec4(1, 1, 1, 0.75f));
  EXPECT_TRUE(drawn(render(scene).image, scene.settings.background));

  Scene flat = sphere_scene(ShadingModel::flat);
  const Image plain = render(flat).image;
  flat.objects[0].mesh = sphere_colored(vec4(1, 0, 0, 1));
  const RenderResult r = render(flat);
  EXPECT_TRUE(same_pixels(r.image, plain));  // not drawn under flat
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0], ::testing::HasSubstr("objects[0] ('ball'): its vertex colours (glTF's COLOR_0, OBJ's v x y z r g b) are not drawn under shading flat"));
}

TEST(Render, AMeshFileIsKnownByItsExtensionInAnyCase) {
  const std::filesystem::path obj = testing::output_dir() / "UPPER_CASE_QUAD.OBJ";
  std::ofstream(obj) << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n";
  Scene scene = sphere_scene(ShadingModel::unlit);
  scene.objects[0].mesh = MeshFile{obj};
  const RenderResult r = render(scene);
  EXPECT_EQ(r.image.at(48, 36), vec4(0.7f, 0.5f, 0.3f, 1.0f));
}

TEST(Render, SupersamplingIsABoxFilterOverTheFinerRender) {
  Scene scene = sphere_scene(ShadingModel::phong);
  for (int samples : {4, 16}) {
    const int f = samples == 4 ? 2 : 4;
    const RenderResult coarse = render(scene, {.samples = samples});
    const RenderResult fine = render(scene, {.width = 96 * f, .height = 72 * f});
    ASSERT_EQ(coarse.image.width, 96);
    for (int y = 0; y < 72; ++y)
      for (int x = 0; x < 96; ++x) {
        vec4 sum(0);
        for (int j = 0; j < f; ++j)
          for (int i = 0; i < f; ++i) sum += fine.image.at(x * f + i, y * f + j);
        ASSERT_EQ(coarse.image.at(x, y), sum / float(f * f)) << "pixel " << x << ", " << y << ", samples " << samples;
      }
    EXPECT_EQ(coarse.stats.fragments_shaded, fine.stats.fragments_shaded);
  }
  // At the silhouette the samples are mixed: values strictly between background and surface.
  const RenderResult aa = render(scene, {.samples = 16});
  int partial = 0;
  for (const vec4& p : aa.image.pixels) partial += p.r > 0.001f && p.r < 0.05f;
  EXPECT_GT(partial, 10);
}

TEST(Render, RenderWithDrawsTheCallersShaderOnTheSameScene) {
  const Scene scene = sphere_scene(ShadingModel::phong);
  const RenderResult reference = render(scene);
  int made = 0;
  const RenderResult mine = render_with(scene, {}, [&](const ObjectContext& c) {
    ++made;
    PhongShader s;
    s.model = c.model, s.view_projection = c.view_projection, s.normals = c.normals;
    s.lights = &c.lights, s.material = c.material, s.eye = c.eye;
    return s;
  });
  EXPECT_EQ(made, 1);
  EXPECT_TRUE(same_pixels(mine.image, reference.image));
  EXPECT_EQ(mine.stats, reference.stats);
}

TEST(Render, ObjectsDrawInOrderWithTheDepthTest) {
  Scene scene = sphere_scene(ShadingModel::unlit);
  SceneObject front{.name = "front", .mesh = ShapeCube{.half_extent = 0.3f}};
  front.transform.translate = {0, 0, 1.2f};
  front.material.shading = ShadingModel::unlit;
  front.material.material.diffuse = {0, 1, 0};
  scene.objects.insert(scene.objects.begin(), front);  // drawn first, nearer: stays in front
  const RenderResult r = render(scene);
  EXPECT_EQ(r.image.at(48, 36), vec4(0, 1, 0, 1));
  scene.settings.depth_test = false;  // without it, the sphere drawn later covers the cube
  EXPECT_EQ(render(scene).image.at(48, 36), vec4(0.7f, 0.5f, 0.3f, 1));
}

// RenderOptions::rasterizer reaches every draw, and the scanline image is the half-space one's bits.
TEST(Render, TheRasterizerOptionReachesEveryDrawAndChangesNoBit) {
  const Scene scene = sphere_scene(ShadingModel::phong);
  const RenderOptions scanline{.rasterizer = Rasterizer::scanline};
  const auto job = detail::begin_render(scene, scanline);
  for (std::size_t i = 0; i < job->objects.size(); ++i)
    EXPECT_EQ(detail::object_draw_options(*job, i).rasterizer, Rasterizer::scanline);
  EXPECT_EQ(detail::object_draw_options(*detail::begin_render(scene, {}), 0).rasterizer, Rasterizer::halfspace);
  EXPECT_EQ(render(scene, scanline).image.pixels, render(scene).image.pixels);
}

// prepare_scene (glass view's, once per load) changes no bit: two scene files with everything
// it prepares (an OBJ, a glTF file, photo textures, a tangent-space normal map, a height map),
// and the showcase (textures and a normal map made in code), drawn in colour, in a view that
// shows the tangents, and in triangle ids (which number the
// triangles across draws), and traced; then the prepared scene's renders load and make nothing.
TEST(Render, APreparedSceneRendersTheSameBitsWithoutPreparingAgain) {
  for (const char* file : {"gltf_or_obj.json", "normal_mapped.json", "the showcase"}) {
    SCOPED_TRACE(file);
    const Scene scene = std::string(file) == "the showcase" ? showcase_scene() : load_scene(std::string(GLASS_SCENES_DIR) + "/" + file);
    const Scene prepared = prepare_scene(scene);
    for (const View view : {View::color, View::tangents, View::triangle_ids}) {
      SCOPED_TRACE(view_name(view));
      const RenderOptions options{.width = 160, .height = 90, .samples = 1, .view = view, .trace_pixel = ivec2(80, 45)};
      const RenderResult a = render(scene, options), b = render(prepared, options);
      EXPECT_EQ(a.image.pixels, b.image.pixels);
      EXPECT_EQ(a.stats, b.stats);
      EXPECT_EQ(a.trace->to_json(), b.trace->to_json());
    }
    const RenderResult again = render(prepared, {.width = 160, .height = 90});
    EXPECT_EQ(again.counters.tangent_frames_generated, 0u);
    EXPECT_EQ(again.counters.mip_levels_built, 0u);
  }
  const Scene with_maps = load_scene(std::string(GLASS_SCENES_DIR) + "/normal_mapped.json");
  const RenderResult first = render(with_maps, {.width = 160, .height = 90});
  EXPECT_GT(first.counters.tangent_frames_generated, 0u) << "the unprepared scene does make them";
  EXPECT_GT(first.counters.mip_levels_built, 0u);
}

TEST(Render, BadOptionsAreErrorsNamingTheValue) {
  Scene scene = sphere_scene(ShadingModel::phong);
  scene.source_name = "ball.json";
  EXPECT_THAT(testing::error_of([&] { render(scene, {.samples = 3}); }), ::testing::HasSubstr("samples must be 1, 4, 16 or 64"));
  EXPECT_THAT(testing::error_of([&] { render(scene, {.width = 0}); }), ::testing::HasSubstr("ball.json: image size 0x72 is out of range"));
  EXPECT_THAT(testing::error_of([&] { render(scene, {.width = 9000, .samples = 4}); }), ::testing::HasSubstr("needs a 18000x144 target"));
  EXPECT_THAT(testing::error_of([&] { render(scene, {.threads = -1}); }), ::testing::HasSubstr("threads must be 0"));
  EXPECT_THAT(testing::error_of([&] { render(scene, {.trace_pixel = ivec2(96, 0)}); }), ::testing::HasSubstr("traced pixel (96, 0) is outside the 96x72 image"));
  EXPECT_THAT(testing::error_of([&] { render(scene, {.samples = 4, .trace_pixel = ivec2(1, 1)}); }), ::testing::HasSubstr("render it with samples 1"));
  scene.objects[0].material.shading = ShadingModel::normal_mapped;
  EXPECT_THAT(testing::error_of([&] { render(scene); }), ::testing::HasSubstr("ball.json: objects[0] ('ball'): shading normal_mapped needs a normal_map"));
  scene.objects[0].material.shading = ShadingModel::phong;
  scene.objects[0].material.base_color = TextureSlot{.path = "no/such/texture.png"};
  EXPECT_THAT(testing::error_of([&] { render(scene); }), ::testing::HasSubstr("no/such/texture.png"));
  scene.objects[0].material.base_color.reset();
  scene.objects[0].mesh = MeshFile{"model.stl"};
  EXPECT_THAT(testing::error_of([&] { render(scene); }), ::testing::HasSubstr("is neither .obj nor .gltf/.glb"));
}

}  // namespace
}  // namespace glass
