// "Simulate only the effects a scene calls for", proved with the counters: an effect a
// scene does not use costs zero of every counter it would run up, and one it uses costs what
// the stage does (counted independently from DrawStats and the mesh).
#include <gtest/gtest.h>

#include <glass.hpp>
#include <scene/render.hpp>

namespace glass {
namespace {

Scene one_object(ShadingModel model, int points = 1, int directionals = 0) {
  Scene scene;
  scene.settings.width = 80, scene.settings.height = 60;
  scene.camera.eye = {0, 0.5f, 3};
  for (int i = 0; i < points; ++i) scene.lights.points.push_back({.position = {2, 2, 2 + float(i)}});
  for (int i = 0; i < directionals; ++i) scene.lights.directionals.push_back({});
  SceneObject o{.name = "ball", .mesh = ShapeSphere{.segments = 16, .rings = 8}, .transform = {}, .material = {}};
  o.material.shading = model;
  scene.objects.push_back(o);
  return scene;
}

std::shared_ptr<const Texture> checker(int size) {
  Image img(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) img.at(x, y) = (x + y) % 2 ? vec4(1) : vec4(0.2f, 0.2f, 0.2f, 1);
  return std::make_shared<const Texture>(img);
}

TEST(Counters, AMaterialWithoutTexturesSamplesNothingAndInterpolatesNoUvs) {
  const RenderResult r = render(one_object(ShadingModel::phong));
  ASSERT_GT(r.stats.fragments_shaded, 100u);
  EXPECT_EQ(r.counters.texture_samples, 0u);
  EXPECT_EQ(r.counters.texels_fetched, 0u);
  EXPECT_EQ(r.counters.mip_levels_built, 0u);
  // Phong's varyings are world position and normal: 6 floats a fragment, no uv, no derivatives.
  EXPECT_EQ(r.counters.varying_floats_interpolated, 6 * r.stats.fragments_shaded);
}

TEST(Counters, ATexturedMaterialSamplesOncePerFragment) {
  Scene scene = one_object(ShadingModel::phong);
  scene.objects[0].material.base_color = TextureSlot{.path = {}, .texture = checker(16), .sampler = {}};
  const RenderResult r = render(scene);
  EXPECT_EQ(r.counters.texture_samples, r.stats.fragments_shaded);
  // Bilinear at level 0 (no mipmaps asked for): four texels a sample, no mip level built.
  EXPECT_EQ(r.counters.texels_fetched, 4 * r.stats.fragments_shaded);
  EXPECT_EQ(r.counters.mip_levels_built, 0u);
  // 8 floats (position, normal, uv), plus dFdx and dFdy of all 8 for the level of detail.
  EXPECT_EQ(r.counters.varying_floats_interpolated, (8 + 16) * r.stats.fragments_shaded);
}

TEST(Counters, MipLevelsAreBuiltOnlyForTexturesSampledWithMipmaps) {
  Scene scene = one_object(ShadingModel::unlit);
  scene.objects[0].material.base_color =
      TextureSlot{.path = {}, .texture = checker(64), .sampler = {.mip_filter = MipFilter::linear}};
  EXPECT_EQ(render(scene).counters.mip_levels_built, 6u);  // 32, 16, 8, 4, 2, 1
  scene.objects[0].material.base_color->texture = checker(64);  // a new texture, no chain yet
  scene.objects[0].material.base_color->sampler.mip_filter = MipFilter::none;
  EXPECT_EQ(render(scene).counters.mip_levels_built, 0u);
}

TEST(Counters, WithoutLightsNoLightingIsEvaluated) {
  for (ShadingModel model : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong, ShadingModel::unlit}) {
    const RenderResult r = render(one_object(model, 0, 0));
    EXPECT_EQ(r.counters.lighting_evaluations, 0u) << shading_model_name(model);
    EXPECT_GT(r.stats.fragments_shaded, 100u);
  }
}

TEST(Counters, LightingIsEvaluatedOncePerLightWhereTheModelLights) {
  // Per fragment for Phong, per vertex for Gouraud and flat (flat lights each vertex once in the
  // vertex stage and its fragments take the provoking vertex's colour), never for unlit.
  for (int points : {1, 2}) {
    for (int directionals : {0, 1}) {
      const std::uint64_t lights = std::uint64_t(points + directionals);
      const RenderResult phong = render(one_object(ShadingModel::phong, points, directionals));
      EXPECT_EQ(phong.counters.lighting_evaluations, lights * phong.stats.fragments_shaded);
      const RenderResult flat = render(one_object(ShadingModel::flat, points, directionals));
      EXPECT_EQ(flat.counters.lighting_evaluations, lights * flat.stats.vertices_shaded);
      EXPECT_GT(flat.stats.fragments_shaded, flat.stats.vertices_shaded);  // so the two counts differ
      const RenderResult gouraud = render(one_object(ShadingModel::gouraud, points, directionals));
      EXPECT_EQ(gouraud.counters.lighting_evaluations, lights * gouraud.stats.vertices_shaded);
      EXPECT_EQ(render(one_object(ShadingModel::unlit, points, directionals)).counters.lighting_evaluations, 0u);
    }
  }
}

TEST(Counters, TangentsAreGeneratedOnlyForNormalMappedMaterials) {
  const Mesh sphere = make_uv_sphere(16, 8);
  for (ShadingModel model : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong, ShadingModel::unlit})
    EXPECT_EQ(render(one_object(model)).counters.tangent_frames_generated, 0u) << shading_model_name(model);
  Scene mapped = one_object(ShadingModel::normal_mapped);
  mapped.objects[0].material.normal_map = TextureSlot{.path = {}, .texture = checker(8), .sampler = {}};
  const RenderResult r = render(mapped);
  EXPECT_EQ(r.counters.tangent_frames_generated, sphere.vertices.size());
  // A mesh that brings its tangents gets none generated.
  Mesh with = sphere;
  generate_tangents(with, TangentMethod::lecture);
  mapped.objects[0].mesh = std::make_shared<const Mesh>(with);
  EXPECT_EQ(render(mapped).counters.tangent_frames_generated, 0u);
}

TEST(Counters, ADepthBufferIsAllocatedOnlyWithTheDepthTest) {
  Scene scene = one_object(ShadingModel::phong);
  EXPECT_EQ(render(scene).counters.depth_buffers_allocated, 1u);
  scene.settings.depth_test = false;
  EXPECT_EQ(render(scene).counters.depth_buffers_allocated, 0u);
}

TEST(Counters, AnUnlitUntexturedMaterialInterpolatesNothing) {
  const RenderResult r = render(one_object(ShadingModel::unlit));
  EXPECT_EQ(r.variants, std::vector<std::string>{"unlit"});
  EXPECT_EQ(r.counters.varying_floats_interpolated, 0u);
  EXPECT_EQ(r.counters.texture_samples + r.counters.lighting_evaluations + r.counters.tangent_frames_generated, 0u);
}

TEST(Counters, QuadDerivativesCountTwoPixelsOfFloats) {
  // Counting lives in Fragment, so it holds for any shader, not only the scene's.
  struct S {
    struct Varyings {
      vec2 uv;
    };
    VertexOut<Varyings> vertex(const MeshVertex& v) const { return {vec4(v.position, 1), {v.uv}}; }
    std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
      return vec4(f.dFdx_quad().uv + f.dFdy().uv, 0, 1);
    }
  };
  RenderTarget target(16, 16);
  const SimulationCounters before = counters();
  const DrawStats stats = draw(target, make_quad(), S{});
  const SimulationCounters used = counters() - before;
  EXPECT_EQ(used.varying_floats_interpolated, (2 + 4 + 2) * stats.fragments_shaded);
}

}  // namespace
}  // namespace glass
