// Assets as authored (rasterizer/scene/file_materials.hpp, scene/pbr_scene_shader.hpp):
//   - the scene layer's pbr variants draw what the reference PbrShader draws, bit for bit, and
//     simulate only what a material uses (the counters);
//   - alpha MASK discards, a double-sided material lights its back faces, BLEND warns;
//   - a glTF file's materials reach the image: factors times textures, samplers, overrides by key;
//   - an OBJ file's MTL materials, and its missing textures named with the file and material;
//   - model_scene frames a mesh file.
// Every asset is small and written here (test_output/file_materials/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glass.hpp>
#include <scene/settings.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "gltf_asset.hpp"
#include "test_util.hpp"

namespace glass {
namespace {

namespace fs = std::filesystem;

fs::path dir() {
  const fs::path d = testing::output_dir() / "file_materials";
  fs::create_directories(d);
  return d;
}

using testing::same_pixels;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A texture made in code: f(x, y) for each texel, row 0 the top.
template <class F>
std::shared_ptr<const Texture> texture_of(int w, int h, F&& f) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y) = f(x, y);
  return std::make_shared<const Texture>(img);
}

// Every pbr texture, made in code: a base colour checker whose left half has alpha 0.25, metallic
// and roughness in stripes, a darkening occlusion, a faint emissive and a bumpy normal map.
struct Maps {
  std::shared_ptr<const Texture> base = texture_of(16, 16, [](int x, int y) {
    const bool on = ((x / 4) + (y / 4)) % 2 == 0;
    return vec4(on ? vec3(0.9f, 0.6f, 0.2f) : vec3(0.3f, 0.5f, 0.8f), x < 8 ? 0.25f : 1.0f);
  });
  std::shared_ptr<const Texture> metallic_roughness =
      texture_of(8, 8, [](int x, int y) { return vec4(0, 0.2f + 0.1f * float(y), x < 4 ? 0.0f : 1.0f, 1); });
  std::shared_ptr<const Texture> occlusion = texture_of(8, 8, [](int x, int) { return vec4(0.5f + 0.06f * float(x)); });
  std::shared_ptr<const Texture> emissive = texture_of(4, 4, [](int x, int y) { return vec4(0.1f * float(x), 0.05f * float(y), 0, 1); });
  std::shared_ptr<const Texture> normal = texture_of(16, 16, [](int x, int y) {
    const vec3 n = glm::normalize(vec3(std::sin(float(x)), std::cos(float(y)), 2.0f));
    return encode_normal(n);
  });
};

const Maps& maps() {
  static const Maps m;
  return m;
}

TextureSlot slot(std::shared_ptr<const Texture> t) {
  return TextureSlot{.path = {}, .texture = std::move(t), .sampler = {.mip_filter = MipFilter::linear}, .origin = {}};
}

// A pbr sphere and a double-sided quad turned away from the camera, with the textures `textured`
// and `mapped` ask for, lit by `points` point and `directionals` directional lights.
Scene pbr_scene(bool textured, bool mapped, int points, int directionals, AlphaMode alpha = AlphaMode::opaque) {
  Scene s;
  s.settings.width = 80, s.settings.height = 60;
  s.settings.background = vec4(0.02f, 0.03f, 0.04f, 1);
  s.camera.eye = {0.4f, 0.5f, 3.4f};
  s.lights.ambient = vec3(0.2f);
  for (int i = 0; i < points; ++i)
    s.lights.points.push_back({.position = {2.0f - 3.0f * float(i), 2, 2.5f}, .color = {2.5f, 2.3f, 2.0f}, .linear = 0.1f});
  for (int i = 0; i < directionals; ++i) s.lights.directionals.push_back({.direction = {-0.3f, -1, -0.5f}, .color = vec3(1.2f)});
  MaterialDesc m;
  m.shading = ShadingModel::pbr;
  m.material.diffuse = {0.8f, 0.7f, 0.6f};
  m.metallic = 0.4f, m.roughness = 0.35f, m.emissive = {0.05f, 0.02f, 0};
  m.opacity = 0.9f, m.alpha_mode = alpha, m.alpha_cutoff = 0.5f;
  if (textured) {
    m.base_color = slot(maps().base);
    m.metallic_roughness = slot(maps().metallic_roughness);
    m.occlusion = slot(maps().occlusion), m.occlusion_strength = 0.8f;
    m.emissive_map = slot(maps().emissive);
  }
  if (mapped) m.normal_map = slot(maps().normal), m.normal_scale = 0.7f, m.tangents = TangentMethod::mikktspace;
  SceneObject ball{.name = "ball", .mesh = ShapeSphere{.segments = 24, .rings = 12}, .transform = {}, .material = m};
  ball.transform.translate = {-0.5f, 0, 0}, ball.transform.rotate_degrees = {10, 30, 0};
  ball.material.cull = Cull::back;
  SceneObject quad{.name = "quad", .mesh = ShapeQuad{}, .transform = {}, .material = m};
  quad.transform.translate = {1.1f, 0, 0}, quad.transform.rotate_degrees = {0, 160, 0}, quad.transform.scale = vec3(0.6f);
  quad.material.cull = Cull::none;  // double-sided: its back faces the camera
  s.objects = {ball, quad};
  return s;
}

RenderResult by_reference(const Scene& scene) {
  return render_with(scene, {}, [](const ObjectContext& c) { return pbr_shader(c); });
}

// ---- the pbr variants ----

TEST(PbrScene, EveryVariantDrawsWhatTheReferenceShaderDrawsBitForBit) {
  for (bool textured : {false, true})
    for (bool mapped : {false, true})
      for (int points : {0, 2})
        for (int directionals : {0, 1}) {
          const Scene scene = pbr_scene(textured, mapped, points, directionals);
          const RenderResult r = render(scene);
          std::string expected = "pbr";
          if (textured) expected += "+texture";
          if (points) expected += "+point";
          if (directionals) expected += "+directional";
          if (mapped) expected += "+normal_map";
          ASSERT_EQ(r.variants.size(), 2u);
          EXPECT_EQ(r.variants[0], expected);
          EXPECT_TRUE(same_pixels(r.image, by_reference(scene).image)) << expected;
        }
}

// The pbr variants' fragment() is written once over the lane type: the wide path (8 lanes, two
// threads) gives the scalar path's bits, statistics and counters, MASK's discards included.
TEST(PbrScene, EveryVariantGivesTheScalarBitsOnTheWidePath) {
  for (bool textured : {false, true})
    for (bool mapped : {false, true})
      for (AlphaMode alpha : {AlphaMode::opaque, AlphaMode::mask}) {
        const Scene scene = pbr_scene(textured, mapped, 2, 1, alpha);
        SCOPED_TRACE(std::string(textured ? "textured" : "untextured") + (mapped ? ", normal map" : "") +
                     (alpha == AlphaMode::mask ? ", mask" : ""));
        RenderOptions options{.threads = 2};
        options.shading = ShadingPath::scalar;
        render(scene, options);  // the mip chains are built (and counted) on first use: not in the comparison
        const RenderResult scalar = render(scene, options);
        options.shading = ShadingPath::wide;
        const RenderResult wide = render(scene, options);
        EXPECT_GT(scalar.stats.fragments_shaded, 1000u);
        EXPECT_TRUE(same_pixels(scalar.image, wide.image));
        EXPECT_EQ(scalar.stats, wide.stats);
        EXPECT_EQ(scalar.counters, wide.counters);
        if (textured && alpha == AlphaMode::mask) {
          EXPECT_GT(wide.stats.fragments_discarded, 100u);
        }
      }
}

TEST(PbrScene, AlphaMaskDiscardsAndTheOtherModesDrawEveryFragment) {
  const Scene opaque = pbr_scene(true, false, 1, 0, AlphaMode::opaque);
  const Scene mask = pbr_scene(true, false, 1, 0, AlphaMode::mask);
  const RenderResult o = render(opaque), m = render(mask);
  EXPECT_TRUE(same_pixels(m.image, by_reference(mask).image));
  // The texture's left half has alpha 0.25 × opacity 0.9, below the cutoff 0.5: fewer fragments
  // reach the target, and every pixel that changed shows the background (or what was behind).
  EXPECT_EQ(o.stats.fragments_discarded, 0u);
  EXPECT_GT(m.stats.fragments_discarded, m.stats.fragments_shaded / 8);
  EXPECT_LT(m.stats.fragments_discarded, m.stats.fragments_shaded * 3 / 4);
  std::size_t background = 0;
  for (std::size_t i = 0; i < m.image.pixels.size(); ++i)
    if (m.image.pixels[i] != o.image.pixels[i]) background += m.image.pixels[i] == opaque.settings.background;
  EXPECT_GT(background, 50u);
  // BLEND: drawn as opaque (no blending yet), and said so.
  Scene blend = pbr_scene(true, false, 1, 0, AlphaMode::blend);
  const RenderResult b = render(blend);
  EXPECT_TRUE(same_pixels(b.image, o.image));
  ASSERT_EQ(b.warnings.size(), 2u);
  EXPECT_TRUE(contains(b.warnings[0], "objects[0] ('ball'): alpha_mode blend is drawn opaque")) << b.warnings[0];
  EXPECT_TRUE(o.warnings.empty());
}

TEST(PbrScene, ADoubleSidedMaterialLightsItsBackFacesWithTheNormalReversed) {
  Scene scene = pbr_scene(false, false, 1, 0);
  scene.objects.erase(scene.objects.begin());  // the quad alone, its back to the camera and the light
  scene.lights.ambient = vec3(0);
  const RenderResult two_sided = render(scene);
  float brightest = 0;
  for (const vec4& p : two_sided.image.pixels) brightest = std::max(brightest, p.r);
  EXPECT_GT(brightest, 0.1f);  // lit from the front of its back face
  scene.objects[0].material.cull = Cull::back;
  const RenderResult culled = render(scene);
  EXPECT_EQ(culled.stats.fragments_shaded, 0u);
}

TEST(PbrScene, WhatAMaterialDoesNotUseIsNotSimulated) {
  const auto counted = [](const Scene& s) { return render(s).counters; };
  // No textures: nothing sampled, no uvs; no normal map: no tangents generated.
  const SimulationCounters plain = counted(pbr_scene(false, false, 1, 0));
  EXPECT_EQ(plain.texture_samples, 0u);
  EXPECT_EQ(plain.tangent_frames_generated, 0u);
  EXPECT_GT(plain.lighting_evaluations, 0u);
  // No lights: no BRDF evaluated.
  EXPECT_EQ(counted(pbr_scene(false, false, 0, 0)).lighting_evaluations, 0u);
  // Two point lights cost twice one.
  const SimulationCounters two = counted(pbr_scene(false, false, 2, 0));
  EXPECT_EQ(two.lighting_evaluations, 2 * plain.lighting_evaluations);
  // Each bound texture is one sample a fragment: base colour alone, then all four.
  Scene base_only = pbr_scene(true, false, 1, 0);
  for (SceneObject& o : base_only.objects)
    o.material.metallic_roughness.reset(), o.material.occlusion.reset(), o.material.emissive_map.reset();
  const SimulationCounters one = counted(base_only);
  const SimulationCounters four = counted(pbr_scene(true, false, 1, 0));
  EXPECT_GT(one.texture_samples, 0u);
  EXPECT_EQ(four.texture_samples, 4 * one.texture_samples);
  EXPECT_EQ(four.tangent_frames_generated, 0u);
  // A normal map: its one sample a fragment, and tangents for the meshes.
  const SimulationCounters mapped = counted(pbr_scene(false, true, 1, 0));
  EXPECT_EQ(mapped.texture_samples, one.texture_samples);
  EXPECT_GT(mapped.tangent_frames_generated, 0u);
}

TEST(PbrScene, PbrTexturesOnAnotherModelAreRefusedNamingTheObject) {
  Scene scene = pbr_scene(true, false, 1, 0);
  scene.objects[0].material.shading = ShadingModel::phong;
  EXPECT_TRUE(contains(error_of([&] { render(scene); }),
                       "objects[0] ('ball'): a metallic_roughness, occlusion or emissive_map texture needs shading pbr"));
  scene = pbr_scene(false, false, 1, 0);
  scene.objects[0].material.roughness = std::nanf("");
  EXPECT_TRUE(contains(error_of([&] { render(scene); }), "material.roughness = nan: must lie from 0 to 1"));
}

// ---- glTF files ----

using gltf_asset::Asset;
using gltf_asset::Prim;

// The unit quad facing +z, uvs upright, in glTF's terms.
Prim gltf_quad(int material) {
  Prim p;
  p.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  p.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  p.indices = {0, 1, 2, 0, 2, 3};
  p.material = material;
  return p;
}

// A 1x1 PNG of one colour, beside the glTF files.
std::string png(const std::string& name, vec4 rgba) {
  Image img(1, 1);
  img.at(0, 0) = rgba;
  save_image(dir() / name, img);
  return name;
}

// The numbers a PNG holds (byte / 255), as glTF reads them before any decoding.
vec4 stored(const std::string& name) { return load_image(dir() / name, ColorRole::data).at(0, 0); }

// A quad with a textured metallic-roughness material: every factor and texture the spec has.
fs::path textured_gltf(const std::string& name, const std::string& material_extra = "") {
  Asset a;
  a.prims = {gltf_quad(0)};
  a.materials = R"([{"name":"painted","pbrMetallicRoughness":{"baseColorFactor":[1,0.5,0.25,1],)"
                R"("baseColorTexture":{"index":0},"metallicFactor":0,"roughnessFactor":0.5,)"
                R"("metallicRoughnessTexture":{"index":1}},"occlusionTexture":{"index":2,"strength":0.5},)"
                R"("emissiveFactor":[0.5,0.25,0],"emissiveTexture":{"index":3})" +
                material_extra + "}]";
  a.textures = R"([{"source":0,"sampler":0},{"source":1},{"source":2},{"source":3,"sampler":1}])";
  a.extra = R"("samplers":[{"magFilter":9728,"minFilter":9986,"wrapS":33071,"wrapT":33648},{}],)";
  a.images = "[{\"uri\":\"" + png("base.png", vec4(0.6f, 0.8f, 1.0f, 1)) + "\"},{\"uri\":\"" +
             png("mr.png", vec4(0, 0.6f, 1, 1)) + "\"},{\"uri\":\"" + png("ao.png", vec4(0.4f, 0, 0, 1)) +
             "\"},{\"uri\":\"" + png("glow.png", vec4(0.2f, 0.4f, 0.6f, 1)) + "\"}]";
  return gltf_asset::write_gltf(dir(), name, a);
}

Scene file_scene(const fs::path& file, const std::string& material_json = "") {
  const std::string text = R"({"camera": {"eye": [0, 0, 3]}, "lights": {"ambient": [1, 1, 1]},
    "objects": [{"name": "asset", "mesh": {"file": ")" + file.string() + "\"}" +
                           (material_json.empty() ? "" : ", \"material\": " + material_json) +
                           R"(}], "render": {"width": 32, "height": 32}})";
  return parse_scene(text, "test.json", {});
}

TEST(FileMaterials, AGltfMaterialIsReadWithEveryFactorTextureAndSampler) {
  const Scene scene = file_scene(textured_gltf("painted"));
  ASSERT_TRUE(scene.objects[0].file_materials);  // a mesh file without a material: the file's
  const Scene prepared = prepare_scene(scene);
  ASSERT_EQ(prepared.objects.size(), 1u);
  const MaterialDesc& m = prepared.objects[0].material;
  EXPECT_EQ(m.shading, ShadingModel::pbr);
  EXPECT_EQ(m.material.diffuse, vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(m.opacity, 1.0f);
  EXPECT_EQ(m.metallic, 0.0f);
  EXPECT_EQ(m.roughness, 0.5f);
  EXPECT_EQ(m.occlusion_strength, 0.5f);
  EXPECT_EQ(m.emissive, vec3(0.5f, 0.25f, 0));
  EXPECT_EQ(m.cull, Cull::back);  // not double-sided
  EXPECT_EQ(m.alpha_mode, AlphaMode::opaque);
  ASSERT_TRUE(m.base_color && m.metallic_roughness && m.occlusion && m.emissive_map);
  EXPECT_FALSE(m.normal_map);
  // Sampler 0: NEAREST magnification, NEAREST_MIPMAP_LINEAR, clamp and mirrored repeat.
  EXPECT_EQ(m.base_color->sampler.mag_filter, Filter::nearest);
  EXPECT_EQ(m.base_color->sampler.min_filter, Filter::nearest);
  EXPECT_EQ(m.base_color->sampler.mip_filter, MipFilter::linear);
  EXPECT_EQ(m.base_color->sampler.wrap_u, Wrap::clamp_to_edge);
  EXPECT_EQ(m.base_color->sampler.wrap_v, Wrap::mirrored_repeat);
  // No sampler, and an empty one: repeat, linear, trilinear.
  for (const TextureSlot* t : {&*m.metallic_roughness, &*m.emissive_map}) {
    EXPECT_EQ(t->sampler.wrap_u, Wrap::repeat);
    EXPECT_EQ(t->sampler.min_filter, Filter::linear);
    EXPECT_EQ(t->sampler.mip_filter, MipFilter::linear);
  }
}

TEST(FileMaterials, AGltfMaterialsFactorsTimesItsTexelsReachThePixel) {
  // No lights, ambient 1: a pixel is emissive · E + base · B · occlusion, each factor times its texel.
  const RenderResult r = render(file_scene(textured_gltf("painted_pixel")));
  ASSERT_EQ(r.variants, std::vector<std::string>{"pbr+texture"});
  const auto decoded = [](vec4 c) { return vec3(srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)); };
  const vec3 base = vec3(1, 0.5f, 0.25f) * decoded(stored("base.png"));  // sRGB, decoded
  const float occlusion = 1.0f + 0.5f * (stored("ao.png").r - 1.0f);    // data, as stored
  const vec3 emissive = vec3(0.5f, 0.25f, 0) * decoded(stored("glow.png"));
  const vec3 expected = emissive + base * occlusion;
  const vec4 centre = r.image.at(16, 16);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], expected[c], 2e-6f) << c;
}

TEST(FileMaterials, KhrMaterialsUnlitIsGlassUnlitAndEmissiveStrengthScalesTheEmissive) {
  {  // Unlit: the base colour factor times its texel, nothing else (the pbr textures dropped).
    const fs::path file = textured_gltf("unlit", R"(,"extensions":{"KHR_materials_unlit":{}})");
    const Scene prepared = prepare_scene(file_scene(file));
    const MaterialDesc& m = prepared.objects[0].material;
    EXPECT_EQ(m.shading, ShadingModel::unlit);
    EXPECT_TRUE(m.base_color);
    EXPECT_FALSE(m.metallic_roughness || m.occlusion || m.emissive_map);
    const RenderResult r = render(file_scene(file));
    ASSERT_EQ(r.variants, std::vector<std::string>{"unlit+texture"});
    const vec4 t = stored("base.png");
    const vec3 base = vec3(1, 0.5f, 0.25f) * vec3(srgb_to_linear(t.r), srgb_to_linear(t.g), srgb_to_linear(t.b));
    const vec4 centre = r.image.at(16, 16);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], base[c], 2e-6f) << c;
  }
  {
    const fs::path file =
        textured_gltf("emissive_strength", R"(,"extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":6}})");
    const Scene prepared = prepare_scene(file_scene(file));
    EXPECT_EQ(prepared.objects[0].material.emissive, vec3(3, 1.5f, 0));  // emissiveFactor (0.5, 0.25, 0) × 6
  }
  {  // COLOR_0 multiplies the base colour: the file's mesh draws through the vertex_color variant.
    Asset a;
    a.prims = {gltf_quad(-1)};
    a.prims[0].colors.assign(4, vec4(0.5f, 0.25f, 1, 1));
    const RenderResult r = render(file_scene(gltf_asset::write_gltf(dir(), "vertex_colors", a)));
    ASSERT_EQ(r.variants, std::vector<std::string>{"pbr+vertex_color"});
    // No lights, ambient 1: a pixel is emissive (0) + 1 · base · occlusion (1), the base colour times COLOR_0.
    a.prims[0].colors.clear();
    const RenderResult white = render(file_scene(gltf_asset::write_gltf(dir(), "vertex_colors_white", a)));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(r.image.at(16, 16)[c], white.image.at(16, 16)[c] * vec3(0.5f, 0.25f, 1)[c]) << c;
  }
}

TEST(FileMaterials, TheScenesMaterialOverridesTheFilesKeyByKey) {
  const fs::path file = textured_gltf("overridden");
  const Scene scene = file_scene(file, R"({"from_file": true, "roughness": 0.9, "cull": "none", "emissive": [0, 0, 0]})");
  ASSERT_TRUE(scene.objects[0].file_materials);
  EXPECT_EQ(scene.objects[0].material_overrides, (std::vector<std::string>{"cull", "roughness", "emissive"}));
  const MaterialDesc m = prepare_scene(scene).objects[0].material;
  EXPECT_EQ(m.roughness, 0.9f);
  EXPECT_EQ(m.cull, Cull::none);
  EXPECT_EQ(m.emissive, vec3(0));
  EXPECT_EQ(m.metallic, 0.0f);                          // the file's
  EXPECT_EQ(m.material.diffuse, vec3(1, 0.5f, 0.25f));  // the file's
  // "shading": "phong" keeps the base colour and its texture, and drops what Blinn-Phong cannot use.
  const MaterialDesc phong = prepare_scene(file_scene(file, R"({"from_file": true, "shading": "phong"})")).objects[0].material;
  EXPECT_EQ(phong.shading, ShadingModel::phong);
  EXPECT_TRUE(phong.base_color);
  EXPECT_FALSE(phong.metallic_roughness || phong.occlusion || phong.emissive_map);
  EXPECT_EQ(render(file_scene(file, R"({"from_file": true, "shading": "phong"})")).variants[0], "phong+texture");
  // "from_file" as the whole material; a scene material without it replaces the file's.
  EXPECT_TRUE(file_scene(file, R"("from_file")").objects[0].file_materials);
  const Scene replaced = file_scene(file, R"({"shading": "phong", "diffuse": [0.1, 0.2, 0.3]})");
  EXPECT_FALSE(replaced.objects[0].file_materials);
  EXPECT_EQ(render(replaced).variants[0], "phong");
  MaterialDesc target;
  EXPECT_TRUE(contains(error_of([&] { override_material(target, {}, {"difuse"}, "who"); }),
                       "who: material_overrides names 'difuse', which is not a material key"));
}

TEST(FileMaterials, NoMaterialIsGltfsDefaultAndAMaskOrBlendIsHonouredOrSaid) {
  Asset a;
  a.prims = {gltf_quad(-1), gltf_quad(0)};
  a.prims[1].positions = {{2, -1, 0}, {4, -1, 0}, {4, 1, 0}, {2, 1, 0}};
  a.materials = R"([{"name":"glass","alphaMode":"BLEND","doubleSided":true}])";
  const fs::path file = gltf_asset::write_gltf(dir(), "default_and_blend", a);
  std::vector<std::string> warnings;
  const Scene prepared = prepare_scene(file_scene(file), &warnings);
  ASSERT_EQ(prepared.objects.size(), 2u);
  const MaterialDesc& d = prepared.objects[0].material;
  EXPECT_EQ(d.shading, ShadingModel::pbr);
  EXPECT_EQ(d.material.diffuse, vec3(1));
  EXPECT_EQ(d.metallic, 1.0f);
  EXPECT_EQ(d.roughness, 1.0f);
  EXPECT_EQ(d.cull, Cull::back);
  EXPECT_EQ(prepared.objects[1].material.alpha_mode, AlphaMode::blend);
  EXPECT_EQ(prepared.objects[1].material.cull, Cull::none);
  ASSERT_FALSE(warnings.empty());
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return contains(w, "default_and_blend.gltf: material 0 'glass' is alphaMode BLEND: drawn opaque");
  }));
}

TEST(FileMaterials, OutOfRangeFactorsAndBadSamplersAreErrorsNamingTheFileAndMaterial) {
  const auto error_for = [](const std::string& name, const std::string& material, const std::string& extra = "") {
    Asset a;
    a.prims = {gltf_quad(0)};
    a.materials = "[" + material + "]";
    a.extra = extra;
    const fs::path file = gltf_asset::write_gltf(dir(), name, a);
    return error_of([&] { load_gltf(file); });
  };
  EXPECT_TRUE(contains(error_for("metal_2", R"({"name":"m","pbrMetallicRoughness":{"metallicFactor":2}})"),
                       "metal_2.gltf: material 0 'm': metallicFactor 2 is outside glTF's range [0, 1]"));
  EXPECT_TRUE(contains(error_for("base_huge", R"({"pbrMetallicRoughness":{"baseColorFactor":[1,1,1.5,1]}})"),
                       "base_huge.gltf: material 0: baseColorFactor 1.5 is outside glTF's range [0, 1]"));
  EXPECT_TRUE(contains(error_for("glow_negative", R"({"emissiveFactor":[0,-1,0]})"),
                       "glow_negative.gltf: material 0: emissiveFactor -1 must be finite and at least 0"));
  EXPECT_TRUE(contains(error_for("alpha_mode", R"({"alphaMode":"CLIP"})"),
                       "alpha_mode.gltf: material 0: alphaMode 'CLIP' is not OPAQUE, MASK or BLEND"));
  EXPECT_TRUE(contains(error_for("cutoff", R"({"alphaMode":"MASK","alphaCutoff":-0.5})"),
                       "cutoff.gltf: material 0: alphaCutoff -0.5 must be finite and at least 0"));
  png("base.png", vec4(0.6f, 0.8f, 1.0f, 1));
  EXPECT_TRUE(contains(error_for("wrap", R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}})",
                                 R"("samplers":[{"wrapS":12345}],"textures":[{"source":0,"sampler":0}],"images":[{"uri":"base.png"}],)"),
                       "wrap.gltf: sampler 0 (the baseColorTexture of material 0): wrapS 12345 is not a glTF wrap mode"));
}

TEST(FileMaterials, GltfSamplersMapToSamplerStates) {
  const std::pair<int, std::pair<Filter, MipFilter>> mins[] = {
      {9728, {Filter::nearest, MipFilter::none}},   {9729, {Filter::linear, MipFilter::none}},
      {9984, {Filter::nearest, MipFilter::nearest}}, {9985, {Filter::linear, MipFilter::nearest}},
      {9986, {Filter::nearest, MipFilter::linear}},  {9987, {Filter::linear, MipFilter::linear}},
      {-1, {Filter::linear, MipFilter::linear}}};
  for (const auto& [code, expected] : mins) {
    const SamplerState s = gltf_sampler(10497, 33071, 9728, code, "s");
    EXPECT_EQ(s.min_filter, expected.first) << code;
    EXPECT_EQ(s.mip_filter, expected.second) << code;
    EXPECT_EQ(s.mag_filter, Filter::nearest);
    EXPECT_EQ(s.wrap_u, Wrap::repeat);
    EXPECT_EQ(s.wrap_v, Wrap::clamp_to_edge);
  }
  EXPECT_EQ(gltf_sampler(33648, 10497, -1, -1, "s").wrap_u, Wrap::mirrored_repeat);
  EXPECT_EQ(gltf_sampler(33648, 10497, -1, -1, "s").mag_filter, Filter::linear);
  EXPECT_TRUE(contains(error_of([] { gltf_sampler(10497, 10497, 9984, -1, "s"); }), "s: magFilter 9984 is not a glTF filter"));
  EXPECT_TRUE(contains(error_of([] { gltf_sampler(10497, 10497, -1, 1, "s"); }), "s: minFilter 1 is not a glTF filter"));
}

// KHR_texture_transform: read per texture, mapped into Glass's uv space, applied by the pbr shader.
TEST(FileMaterials, KhrTextureTransformIsReadAndApplied) {
  // The map in Glass's uv space is F·M·F, F(u, v) = (u, 1 − v): checked against that composition
  // in double, M = T·R·S with R's rows (cos, sin), (−sin, cos) (the direction the gallery's
  // TextureTransformTest marks green).
  const auto reference = [](vec2 offset, double rotation, vec2 scale, vec2 uv) {
    const double u = uv.x, v = 1.0 - uv.y;                                    // F
    const double su = scale.x * u, sv = scale.y * v;                           // S
    const double ru = std::cos(rotation) * su + std::sin(rotation) * sv;       // R: rows (c, s), (−s, c)
    const double rv = -std::sin(rotation) * su + std::cos(rotation) * sv;
    return glm::dvec2(ru + offset.x, 1.0 - (rv + offset.y));                   // T, then F
  };
  for (const auto& [offset, rotation, scale] : std::vector<std::tuple<vec2, float, vec2>>{
           {{0.5f, 0}, 0, {1, 1}}, {{0, 0.5f}, 0, {1, 1}}, {{0, 0}, 0.39269908f, {1, 1}},
           {{0, 0}, 0, {1.5f, 1.5f}}, {{-0.2f, -0.1f}, 0.3f, {1.5f, 1.5f}}, {{0.25f, 2}, -2.5f, {-3, 0.5f}}})
    for (const vec2 uv : {vec2(0, 0), vec2(1, 0), vec2(0.3f, 0.8f), vec2(-1.5f, 2.25f)}) {
      const vec2 got = gltf_uv_transform(offset, rotation, scale).apply(uv);
      const glm::dvec2 want = reference(offset, rotation, scale, uv);
      EXPECT_NEAR(got.x, want.x, 1e-5) << rotation;
      EXPECT_NEAR(got.y, want.y, 1e-5) << rotation;
    }
  const UvTransform v_offset = gltf_uv_transform({0, 0.5f}, 0, {1, 1});  // exact: half a picture down in glTF is down in Glass
  EXPECT_EQ(v_offset.linear, glm::mat2(1.0f));
  EXPECT_EQ(v_offset.offset, vec2(0, -0.5f));
  EXPECT_TRUE(gltf_uv_transform({0, 0}, 0, {1, 1}).identity());

  // A quad whose texture is red on the left, green on the right, clamped and nearest: offset by
  // half the picture in u, its left half reads green; without the extension, red.
  Image two(2, 1);
  two.at(0, 0) = vec4(1, 0, 0, 1), two.at(1, 0) = vec4(0, 1, 0, 1);
  save_image(dir() / "red_green.png", two);
  const auto quad_file = [](const std::string& name, const std::string& transform) {
    Asset a;
    a.prims = {gltf_quad(0)};
    a.materials = R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0)" + transform + R"(}}}])";
    a.textures = R"([{"source":0,"sampler":0}])";
    a.extra = R"("extensionsUsed":["KHR_texture_transform"],"samplers":[{"magFilter":9728,"minFilter":9728,"wrapS":33071,"wrapT":33071}],)";
    a.images = R"([{"uri":"red_green.png"}])";
    return gltf_asset::write_gltf(dir(), name, a);
  };
  const fs::path moved = quad_file("transformed", R"(,"extensions":{"KHR_texture_transform":{"offset":[0.5,0]}})");
  const GltfModel model = load_gltf(moved);
  EXPECT_EQ(model.materials.at(0).base_color_transform.offset, vec2(0.5f, 0));
  for (const std::string& w : model.warnings) EXPECT_FALSE(contains(w, "KHR_texture_transform")) << w;
  const vec4 left_moved = render(file_scene(moved)).image.at(10, 16);
  const vec4 left_plain = render(file_scene(quad_file("untransformed", ""))).image.at(10, 16);
  EXPECT_GT(left_moved.g, 10 * left_moved.r) << left_moved.r << " " << left_moved.g;
  EXPECT_GT(left_plain.r, 10 * left_plain.g) << left_plain.r << " " << left_plain.g;
  // Its numbers are checked; under a Blinn-Phong override it is not applied, and said so.
  EXPECT_TRUE(contains(error_of([&] { load_gltf(quad_file("bad_transform", R"(,"extensions":{"KHR_texture_transform":{"scale":[1]}})")); }),
                       "the KHR_texture_transform of the baseColorTexture of material 0: scale needs 2 numbers"));
  std::vector<std::string> warnings;
  prepare_scene(file_scene(moved, R"({"from_file": true, "shading": "phong"})"), &warnings);
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return contains(w, "baseColorTexture: its uv transform (KHR_texture_transform) is applied by shading pbr only");
  }));
}

// ---- OBJ files ----

fs::path write_obj(const std::string& name, const std::string& mtl) {
  const fs::path obj = dir() / (name + ".obj");
  std::ofstream(dir() / (name + ".mtl")) << mtl;
  std::ofstream(obj) << "mtllib " << name << ".mtl\n"
                     << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                     << "usemtl " << name << "\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";
  return obj;
}

TEST(FileMaterials, AnObjFilesMtlMaterialIsItsBlinnPhongMaterial) {
  png("obj_base.png", vec4(0.5f, 0.5f, 0.5f, 1));
  const fs::path obj = write_obj("stone", "newmtl stone\nKd 0.5 0.25 1\nKs 0.25 0.25 0.25\nNs 40\nd 0.5\nmap_Kd .\\obj_base.png\n");
  std::vector<std::string> warnings;
  const Scene prepared = prepare_scene(file_scene(obj), &warnings);
  const MaterialDesc& m = prepared.objects[0].material;
  EXPECT_EQ(m.shading, ShadingModel::phong);
  EXPECT_EQ(m.material.diffuse, vec3(0.5f, 0.25f, 1));
  EXPECT_EQ(m.material.specular, vec3(0.25f));
  EXPECT_EQ(m.material.shininess, 40.0f);
  EXPECT_EQ(m.material.specular_model, Specular::blinn_phong);
  ASSERT_TRUE(m.base_color);  // the backslash read as a folder separator, the texture loaded
  EXPECT_TRUE(m.base_color->texture);
  EXPECT_EQ(m.base_color->sampler.mip_filter, MipFilter::linear);
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return contains(w, "stone.obj: material 'stone' has d 0.5: drawn opaque");
  }));
  EXPECT_EQ(render(file_scene(obj)).variants[0], "phong+texture+specular");
  // norm: a normal map, shading normal_mapped with tangents made for it.
  png("obj_normal.png", vec4(0.5f, 0.5f, 1, 1));
  const Scene mapped = file_scene(write_obj("bumpy", "newmtl bumpy\nKd 1 1 1\nnorm obj_normal.png\n"));
  EXPECT_EQ(prepare_scene(mapped).objects[0].material.shading, ShadingModel::normal_mapped);
  EXPECT_EQ(render(mapped).variants[0], "normal_mapped");
}

// An OBJ's vertex colours (`v x y z r g b`) multiply its MTL diffuse as glTF's COLOR_0 multiplies
// the base colour: the phong variant with the colour varying, chosen only for the coloured file.
TEST(FileMaterials, AnObjFilesVertexColoursMultiplyItsDiffuse) {
  const fs::path obj = dir() / "coloured.obj";
  std::ofstream(dir() / "coloured.mtl") << "newmtl coloured\nKd 1 0.5 1\n";
  std::ofstream(obj) << "mtllib coloured.mtl\nv -1 -1 0 1 1 0\nv 1 -1 0 1 1 0\nv 1 1 0 1 1 0\nv -1 1 0 1 1 0\nvn 0 0 1\n"
                        "usemtl coloured\nf 1//1 2//1 3//1 4//1\n";
  const RenderResult r = render(file_scene(obj));  // lit by ambient 1 alone: diffuse × colour
  EXPECT_EQ(r.variants[0], "phong+vertex_color");
  EXPECT_EQ(r.image.at(16, 16), vec4(1, 0.5f, 0, 1));  // (1, 0.5, 1) × (1, 1, 0)
  EXPECT_EQ(render(file_scene(write_obj("uncoloured", "newmtl uncoloured\nKd 1 0.5 1\n"))).variants[0], "phong");
}

TEST(FileMaterials, AMissingTextureOfAFilesMaterialNamesTheFileTheMaterialAndTheKey) {
  const fs::path obj = write_obj("lost", "newmtl lost\nKd 1 1 1\nmap_Kd no_such_texture.png\n");
  const std::string e = error_of([&] { render(file_scene(obj)); });
  EXPECT_TRUE(contains(e, "lost.obj: material 'lost', map_Kd: cannot read image")) << e;
  EXPECT_TRUE(contains(e, "no_such_texture.png")) << e;
  // Without the file's materials the texture is never read.
  EXPECT_EQ(render(file_scene(obj, R"({"diffuse": [1, 1, 1]})")).variants[0], "phong");
}

// ---- model_scene ----

TEST(FileMaterials, AMeshFileAloneIsFramedAndLit) {
  const fs::path file = textured_gltf("framed");
  const Scene scene = load_scene(file);  // a mesh file: model_scene
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_TRUE(scene.objects[0].file_materials);
  EXPECT_EQ(scene.lights.directionals.size(), 1u);
  EXPECT_NEAR(scene.lights.directionals[0].color.r, 3.14159265f, 1e-6f);
  EXPECT_EQ(scene.camera.target, vec3(0));
  RenderOptions small;
  small.width = 80, small.height = 60, small.samples = 1;
  const RenderResult r = render(scene, small);
  // The quad fills the middle and stays inside the picture: the centre drawn, every edge background.
  EXPECT_NE(r.image.at(40, 30), scene.settings.background);
  for (int x = 0; x < 80; ++x) {
    EXPECT_EQ(r.image.at(x, 0), scene.settings.background) << x;
    EXPECT_EQ(r.image.at(x, 59), scene.settings.background) << x;
  }
  std::size_t drawn = 0;
  for (const vec4& p : r.image.pixels) drawn += p != scene.settings.background;
  EXPECT_GT(drawn, r.image.pixels.size() / 6);
  EXPECT_EQ(load_scene(write_obj("framed_obj", "newmtl framed_obj\nKd 1 1 1\n")).lights.directionals[0].color, vec3(1));
}

TEST(FileMaterials, AMeshFileIsFramedByItsBoundingSphereFittedToTheFieldOfView) {
  // The bounding sphere (centre of the bounds, radius to the farthest vertex) just fits the vertical
  // field of view: distance = radius / sin(22.5°).
  const Scene scene = load_scene(textured_gltf("framed_sphere"));  // the quad (−1, −1) to (1, 1), z = 0
  EXPECT_EQ(scene.camera.fov_y_degrees, 45.0f);
  EXPECT_NEAR(glm::distance(scene.camera.eye, scene.camera.target), std::sqrt(2.0f) / std::sin(glm::radians(22.5f)), 1e-5f);
  // An octahedron of radius 1: the sphere of its farthest vertex, not of its bounds' corners (√3).
  const fs::path octahedron = dir() / "octahedron.obj";
  std::ofstream(octahedron) << "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                               "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
  const Scene o = load_scene(octahedron);
  EXPECT_NEAR(glm::distance(o.camera.eye, o.camera.target), 1 / std::sin(glm::radians(22.5f)), 1e-5f);
  // Drawn, its top and bottom vertices come within a few pixels of the frame's edges.
  const RenderResult r = render(o, {.width = 80, .height = 60, .samples = 1});
  int top = 60, bottom = -1;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x)
      if (r.image.at(x, y) != o.settings.background) top = std::min(top, y), bottom = std::max(bottom, y);
  EXPECT_GT(bottom - top + 1, 60 * 0.8) << top << " to " << bottom;
}

TEST(FileMaterials, AGltfFilesOwnCameraIsTheDefaultAndCameraNPicksAnother) {
  Asset a;
  a.prims = {gltf_quad(-1)};
  a.nodes = R"([{"mesh":0},{"camera":0,"translation":[0,0,4]},{"camera":1,"translation":[0,0,3]}])";
  a.scenes = R"([{"nodes":[0,1,2]}])";
  a.extra = R"("cameras":[{"name":"front","type":"perspective","perspective":{"yfov":0.5,"znear":0.5,"aspectRatio":2}},)"
            R"({"name":"plan","type":"orthographic","orthographic":{"xmag":1.5,"ymag":1,"znear":0.1,"zfar":10}}],)";
  const fs::path file = gltf_asset::write_gltf(dir(), "two_cameras", a);
  const Scene first = load_scene(file);
  EXPECT_EQ(first.camera.eye, vec3(0, 0, 4));
  EXPECT_EQ(first.camera.target, vec3(0, 0, 0));  // down −Z, by the eye's distance from the origin (4)
  EXPECT_NEAR(first.camera.fov_y_degrees, glm::degrees(0.5f), 1e-5f);
  EXPECT_EQ(first.camera.near, 0.5f);
  EXPECT_GT(first.camera.far, 5.0f);  // no zfar: beyond the farthest point of the bounds
  EXPECT_EQ(first.settings.width, 1200);  // aspectRatio 2 at 600 pixels high
  EXPECT_EQ(first.settings.height, 600);
  const Scene plan = load_scene(file, {.camera = 1});
  EXPECT_TRUE(plan.camera.orthographic);
  EXPECT_EQ(plan.camera.ortho_height, 2.0f);
  EXPECT_EQ(plan.camera.far, 10.0f);
  EXPECT_EQ(plan.settings.width, 900);  // xmag / ymag = 1.5
  // The ortho view 2 high sees the quad 2 high: it fills the image's height exactly.
  const RenderResult r = render(plan, {.width = 30, .height = 20, .samples = 1});
  EXPECT_NE(r.image.at(15, 0), plan.settings.background);
  EXPECT_NE(r.image.at(15, 19), plan.settings.background);
  EXPECT_EQ(r.image.at(0, 10), plan.settings.background);  // 3 wide: the quad's 2 leave the sides
  const std::string e = error_of([&] { load_scene(file, {.camera = 2}); });
  EXPECT_TRUE(contains(e, file.string() + ": camera 2 does not exist: the scene places 2 cameras (0 'front', 1 'plan')")) << e;
  EXPECT_TRUE(contains(error_of([&] { load_scene(textured_gltf("no_cameras"), {.camera = 0}); }), "the scene places 0 cameras"));
}

TEST(FileMaterials, AFileCameraOrModelBeyondWhatACameraMayHaveIsRefusedNamingIt) {
  // Within glTF's ranges, yet no camera Glass can draw with: a node 1e30 out (its eye beyond
  // kMaxCoordinate; 1e100 is not even a float), and a matrix whose Y column lies along −Z (up
  // along the view). Before, model_scene handed such cameras on (found by fuzz/gltf).
  Asset a;
  a.prims = {gltf_quad(-1)};
  a.scenes = R"([{"nodes":[0,1]}])";
  a.extra = R"("cameras":[{"type":"perspective","perspective":{"yfov":0.5,"znear":0.5}}],)";
  for (const char* translation : {"1e30", "1e100"}) {
    a.nodes = std::string(R"([{"mesh":0},{"camera":0,"translation":[0,0,)") + translation + "]}]";
    const fs::path far = gltf_asset::write_gltf(dir(), std::string("far_camera_") + translation, a);
    const std::string e = error_of([&] { load_scene(far); });
    EXPECT_TRUE(contains(e, far.string() + ": camera 0: camera.eye")) << e;
  }
  a.nodes = R"([{"mesh":0},{"camera":0,"matrix":[1,0,0,0, 0,0,-1,0, 0,0,1,0, 0,0,3,1]}])";
  const fs::path along = gltf_asset::write_gltf(dir(), "up_along_view", a);
  const std::string e = error_of([&] { load_scene(along); });
  EXPECT_TRUE(contains(e, along.string() + ": camera 0: camera.up")) << e;
  EXPECT_TRUE(contains(e, "parallel to the view direction")) << e;
  // No camera, and vertices 3e38 out (every one finite): refused, not framed by infinities.
  const fs::path huge = dir() / "huge.obj";
  std::ofstream(huge) << "v -3e38 0 0\nv 3e38 0 0\nv 0 3e38 0\nf 1 2 3\n";
  const std::string h = error_of([&] { load_scene(huge); });
  EXPECT_TRUE(contains(h, huge.string() + ": its vertices reach")) << h;
  EXPECT_TRUE(contains(h, "Glass frames a model only within 1e+18")) << h;
  // 1e17 out still frames.
  const fs::path big = dir() / "big.obj";
  std::ofstream(big) << "v -1e17 0 0\nv 1e17 0 0\nv 0 1e17 0\nf 1 2 3\n";
  EXPECT_NO_THROW(check_camera(load_scene(big).camera));
}

// ---- the gallery: real assets from a Debian package, as their authors made them ----

// examples/gallery/<name>.json rendered as the scene says, pixel for pixel its golden image
// (images/golden/gallery_<name>.png). The assets come from Debian's assimp-testmodels, which
// scripts/setup.sh installs; without it the test fails saying so.
void expect_gallery_golden(const std::string& name, const std::string& variant) {
  ASSERT_TRUE(fs::exists("/usr/share/assimp/models"))
      << "the gallery's assets come from Debian's assimp-testmodels: bash scripts/setup.sh installs it";
  const Scene scene = load_scene(fs::path(GLASS_GALLERY_DIR) / (name + ".json"));
  const RenderResult r = render(scene);
  EXPECT_TRUE(std::find(r.variants.begin(), r.variants.end(), variant) != r.variants.end()) << variant;
  EXPECT_TRUE(testing::matches_golden(testing::as_target(r.image), "gallery_" + name));
}

TEST(Gallery, ClearCoatTestAsAuthoredIsItsGolden) {
  expect_gallery_golden("clearcoat", "pbr+texture+point+directional");  // and normal-mapped rows:
  const RenderResult r = render(load_scene(fs::path(GLASS_GALLERY_DIR) / "clearcoat.json"), {.width = 44, .height = 48});
  EXPECT_TRUE(std::find(r.variants.begin(), r.variants.end(), "pbr+point+directional+normal_map") != r.variants.end());
  EXPECT_EQ(r.variants.size(), 27u);  // one a primitive
  EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return contains(w, "extension 'KHR_materials_clearcoat'") && contains(w, "is ignored");
  }));
}

// Khronos's TextureTransformTest: each square shows its green marker (or "correct" picture) only
// when offset, rotation and scale are applied as the extension says.
TEST(Gallery, TextureTransformTestAsAuthoredIsItsGolden) {
  expect_gallery_golden("texture_transform", "pbr+texture+directional");
}

TEST(Gallery, TheSpiderAsAuthoredIsItsGolden) { expect_gallery_golden("spider", "phong+texture+directional"); }

TEST(Gallery, TheSpiderInPbrIsItsGolden) { expect_gallery_golden("spider_pbr", "pbr+texture+directional"); }

}  // namespace
}  // namespace glass
