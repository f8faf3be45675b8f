// shading/shaders/: flat, Gouraud, Phong and the lecture's LitTextureShader, at render
// level (glass::draw into a float RenderTarget), against shade() and the formulas.
#include <cmath>
#include <functional>

#include "test_util.hpp"

namespace {

using glass::mat3, glass::mat4, glass::vec3, glass::vec4;

constexpr int kSize = 64;
const vec4 kEmpty(-1);  // the clear colour: alpha −1 marks an uncovered pixel

bool covered(const glass::RenderTarget& t, int x, int y) { return t.color(x, y).a >= 0; }

// Calls f(x, y) for every covered pixel; returns how many there were.
int for_covered(const glass::RenderTarget& t, const std::function<void(int, int)>& f) {
  int n = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x)
      if (covered(t, x, y)) f(x, y), ++n;
  return n;
}

float max_diff(vec3 a, vec3 b) { return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}); }

// A shader's own interpolated world position, as a colour: the same vertex stage (and so
// the same interpolation) as the shader it wraps.
template <class Shader>
struct PositionOf : Shader {
  std::optional<vec4> fragment(const glass::Fragment<typename Shader::Varyings>& f) const {
    return vec4(f.varyings.world_position, 1.0f);
  }
};

template <class Shader>
glass::RenderTarget render(const glass::Mesh& mesh, const Shader& shader, glass::DrawOptions options = {}) {
  glass::RenderTarget target(kSize, kSize);
  target.clear(kEmpty);
  glass::draw(target, mesh, shader, options);
  return target;
}

// The floor plane (y = 0, [−1, 1]²) seen from above and in front, in perspective.
const glass::Camera kCamera{.eye = vec3(0.3f, 2.0f, 2.2f), .target = vec3(0), .fov_y_degrees = 50};

template <class Shader>
Shader floor_shader(const glass::Lights& lights, glass::Material material) {
  Shader s;
  s.view_projection = kCamera.view_projection(1.0f);
  s.lights = &lights;
  s.material = material;
  s.eye = kCamera.eye;
  return s;
}

const glass::Lights kSun{.ambient = vec3(0.1f, 0.15f, 0.2f), .points = {},
                         .directionals = {{.direction = vec3(-0.3f, -1.0f, -0.2f), .color = vec3(0.9f, 0.8f, 0.7f)}}};

TEST(PhongShader, PlaneUnderADirectionalLightIsAmbientPlusDiffuse) {
  const glass::Material m{.diffuse = vec3(0.8f, 0.6f, 0.4f), .specular_model = glass::Specular::none};
  const glass::RenderTarget t = render(glass::make_plane(4, 4), floor_shader<glass::PhongShader>(kSun, m));
  const vec3 l = glm::normalize(vec3(0.3f, 1.0f, 0.2f));
  const vec3 expected = kSun.ambient * m.diffuse + kSun.directionals[0].color * m.diffuse * glm::dot(vec3(0, 1, 0), l);
  const int n = for_covered(t, [&](int x, int y) { ASSERT_LT(max_diff(vec3(t.color(x, y)), expected), 1e-6f) << x << "," << y; });
  EXPECT_GT(n, kSize * kSize / 4);
}

TEST(PhongShader, SpecularMatchesShadeAtEachPixelsInterpolatedPosition) {
  const glass::Material m{.diffuse = vec3(0.5f), .specular = vec3(0.6f), .shininess = 16};
  const glass::Lights lights{.ambient = vec3(0.05f), .points = {{.position = vec3(0.2f, 0.8f, 0.3f)}}, .directionals = {}};
  const auto shader = floor_shader<glass::PhongShader>(lights, m);
  const glass::RenderTarget t = render(glass::make_plane(), shader);
  const glass::RenderTarget p = render(glass::make_plane(), PositionOf<glass::PhongShader>{shader});
  float brightest = 0;
  const int n = for_covered(t, [&](int x, int y) {
    const vec3 world(p.color(x, y));
    ASSERT_NEAR(world.y, 0.0f, 1e-6f);
    // Independently of the pipeline: the view ray through the pixel centre meets y = 0 here.
    const mat4 inv = glm::inverse(kCamera.view_projection(1.0f));
    const vec3 ndc(2 * (x + 0.5f) / kSize - 1, 1 - 2 * (y + 0.5f) / kSize, 0.5f);
    const vec4 h = inv * vec4(ndc, 1);
    const vec3 dir = glm::normalize(vec3(h) / h.w - kCamera.eye);
    const vec3 hit = kCamera.eye - dir * (kCamera.eye.y / dir.y);
    ASSERT_LT(glm::distance(hit, world), 1e-4f) << x << "," << y;
    const vec3 expected = glass::shade(lights, m, world, vec3(0, 1, 0), kCamera.eye);
    ASSERT_LT(max_diff(vec3(t.color(x, y)), expected), 1e-6f) << x << "," << y;
    brightest = std::max(brightest, t.color(x, y).r);
  });
  EXPECT_GT(n, kSize * kSize / 4);
  EXPECT_GT(brightest, 0.9f) << "the highlight (up to 0.6) should be on the plane, above the diffuse (at most 0.525)";
}

TEST(GouraudShader, AgreesWithPhongOnAFlatPlaneUnderADirectionalLight) {
  const glass::Material m{.diffuse = vec3(0.7f, 0.5f, 0.9f), .specular_model = glass::Specular::none};
  const glass::Mesh plane = glass::make_plane(3, 2);
  const glass::RenderTarget phong = render(plane, floor_shader<glass::PhongShader>(kSun, m));
  const glass::RenderTarget gouraud = render(plane, floor_shader<glass::GouraudShader>(kSun, m));
  const int n = for_covered(phong, [&](int x, int y) {
    ASSERT_TRUE(covered(gouraud, x, y));
    ASSERT_LT(max_diff(vec3(phong.color(x, y)), vec3(gouraud.color(x, y))), 1e-6f) << x << "," << y;
  });
  EXPECT_EQ(n, for_covered(gouraud, [](int, int) {}));
}

TEST(GouraudShader, MissesAHighlightInsideATriangleThatPhongCatches) {
  // The point light just above the middle of one big quad: the highlight falls between vertices.
  const glass::Material m{.diffuse = vec3(0.3f), .specular = vec3(1), .shininess = 64};
  const glass::Lights lights{.ambient = vec3(0), .points = {{.position = vec3(0, 0.5f, 0.3f)}}, .directionals = {}};
  const glass::RenderTarget phong = render(glass::make_plane(), floor_shader<glass::PhongShader>(lights, m));
  const glass::RenderTarget gouraud = render(glass::make_plane(), floor_shader<glass::GouraudShader>(lights, m));
  float phong_max = 0, gouraud_max = 0;
  for_covered(phong, [&](int x, int y) { phong_max = std::max(phong_max, phong.color(x, y).r); });
  for_covered(gouraud, [&](int x, int y) { gouraud_max = std::max(gouraud_max, gouraud.color(x, y).r); });
  EXPECT_GT(phong_max, 1.0f);
  EXPECT_LT(gouraud_max, 0.5f);
}

// Lit once: in the vertex stage, one evaluation per light and vertex shaded, none per fragment.
TEST(FlatShader, LightsEachVertexOnceAndNoFragment) {
  const glass::Mesh sphere = glass::make_uv_sphere(24, 12);
  glass::Lights lights;
  lights.ambient = vec3(0.1f), lights.points = {{.position = vec3(2, 2, 3)}, {.position = vec3(-2, 1, 3)}};
  const glass::Camera camera{.eye = vec3(0, 0.5f, 4), .target = vec3(0), .fov_y_degrees = 40};
  glass::FlatShader shader;
  shader.view_projection = camera.view_projection(1.0f), shader.lights = &lights, shader.eye = camera.eye;
  glass::RenderTarget target(96, 96);
  const glass::SimulationCounters before = glass::counters();
  const glass::DrawStats stats = glass::draw(target, sphere, shader, {.cull = glass::Cull::back, .threads = 1});
  const glass::SimulationCounters added = glass::counters() - before;
  EXPECT_GT(stats.fragments_shaded, stats.vertices_shaded);
  EXPECT_EQ(added.lighting_evaluations, 2 * stats.vertices_shaded);
}

// A sphere's triangles, one at a time: vertices with different normals and positions.
TEST(FlatShader, EachTriangleIsConstantAndLitAsAtItsFirstVertex) {
  const glass::Mesh sphere = glass::make_uv_sphere(12, 6);
  const mat4 model = glm::scale(glm::rotate(mat4(1), 0.4f, vec3(0, 1, 0)), vec3(1, 0.8f, 1.2f));
  const glass::Lights lights{.ambient = vec3(0.1f), .points = {{.position = vec3(2, 2, 3), .linear = 0.2f}},
                             .directionals = {{.direction = vec3(1, -0.5f, 0), .color = vec3(0.3f)}}};
  const glass::Camera camera{.eye = vec3(0, 0.5f, 4), .target = vec3(0), .fov_y_degrees = 40};
  glass::FlatShader shader{.model = model, .view_projection = camera.view_projection(1.0f),
                           .normals = glass::normal_matrix(model), .lights = &lights,
                           .material = {.specular = vec3(0.5f), .shininess = 8}, .eye = camera.eye};
  const auto lit_at = [&](std::uint32_t i) {
    const glass::MeshVertex& v = sphere.vertices[i];
    return glass::shade(lights, shader.material, vec3(model * vec4(v.position, 1)),
                        glass::safe_normalize(shader.normals * v.normal), camera.eye);
  };
  int triangles_seen = 0, differing = 0;
  for (std::size_t k = 0; k < sphere.indices.size(); k += 3) {
    glass::Mesh one;
    for (std::size_t j = 0; j < 3; ++j) one.vertices.push_back(sphere.vertices[sphere.indices[k + j]]);
    one.indices = {0, 1, 2};
    const glass::RenderTarget t = render(one, shader, {.cull = glass::Cull::back, .interpolation = glass::Interpolation::flat});
    const vec3 expected = lit_at(sphere.indices[k]);
    const int n = for_covered(t, [&](int x, int y) { ASSERT_EQ(vec3(t.color(x, y)), expected) << "triangle " << k / 3; });
    if (n == 0) continue;
    ++triangles_seen;
    // The test means something only where the other vertices would light it differently.
    if (max_diff(expected, lit_at(sphere.indices[k + 1])) > 1e-3f && max_diff(expected, lit_at(sphere.indices[k + 2])) > 1e-3f)
      ++differing;
  }
  EXPECT_GE(triangles_seen, 20);
  EXPECT_GE(differing, 20);
}

TEST(PhongShader, PointLightFallsOffAsTheFormulaSays) {
  const glass::PointLight light{.position = vec3(0.1f, 0.6f, -0.2f), .color = vec3(1),
                                .constant = 1, .linear = 0.7f, .quadratic = 1.8f};
  const glass::Lights lights{.ambient = vec3(0), .points = {light}, .directionals = {}};
  const glass::Material m{.diffuse = vec3(1), .specular_model = glass::Specular::none};
  const auto shader = floor_shader<glass::PhongShader>(lights, m);
  const glass::RenderTarget t = render(glass::make_plane(2, 2), shader);
  const glass::RenderTarget p = render(glass::make_plane(2, 2), PositionOf<glass::PhongShader>{shader});
  float lo = 1e9f, hi = 0;
  for (int y = 4; y < kSize; y += 7)
    for (int x = 3; x < kSize; x += 6) {
      if (!covered(t, x, y)) continue;
      const vec3 world(p.color(x, y));
      const float d = glm::distance(light.position, world);
      // n·l = height / d for the floor; attenuation 1 / (1 + 0.7 d + 1.8 d²).
      const float expected = (light.position.y / d) / (1 + 0.7f * d + 1.8f * d * d);
      EXPECT_NEAR(t.color(x, y).g, expected, 1e-6f) << x << "," << y << " at d = " << d;
      lo = std::min(lo, expected), hi = std::max(hi, expected);
    }
  EXPECT_GT(hi, 4 * lo) << "the samples should span a real falloff";
}

// LitTextureShader on a quad filling an orthographic view: pixel (x, y) is world
// (−1 + (x+0.5)/32, 1 − (y+0.5)/32, 0), and the 2x2 texture's texels cover 32x32 pixels each.
struct LitTextureCase {
  glass::Texture texture;
  glass::LitTextureShader shader;
};
LitTextureCase lit_texture_case() {
  glass::Image picture(2, 2);  // rows top to bottom
  picture.at(0, 0) = vec4(1.0f, 0.5f, 0.25f, 1.0f);
  picture.at(1, 0) = vec4(0.2f, 0.9f, 0.4f, 0.5f);
  picture.at(0, 1) = vec4(0.1f, 0.2f, 0.8f, 0.25f);
  picture.at(1, 1) = vec4(0.6f, 0.6f, 0.6f, 0.0f);
  LitTextureCase c{glass::Texture(picture), {}};
  const glass::Camera camera{.eye = vec3(0, 0, 3), .orthographic = true, .ortho_height = 2};
  c.shader.view_projection = camera.view_projection(1.0f);
  c.shader.ambient_color = vec3(0.2f, 0.25f, 0.3f);
  c.shader.point_lighting_location = vec3(-0.5f, 0.3f, 1.0f);
  c.shader.point_lighting_color = vec3(0.8f, 0.7f, 0.6f);
  return c;
}

TEST(LitTextureShader, EachSwitchGivesTheLecturesFormula) {
  LitTextureCase c = lit_texture_case();
  const glass::SamplerState nearest{.mag_filter = glass::Filter::nearest, .min_filter = glass::Filter::nearest};
  for (bool lighting : {false, true})
    for (bool textures : {false, true}) {
      c.shader.use_lighting = lighting;
      c.shader.use_textures = textures;
      c.shader.sampler = {&c.texture, nearest};
      const glass::RenderTarget t = render(glass::make_quad(), c.shader);
      ASSERT_EQ(for_covered(t, [](int, int) {}), kSize * kSize) << "the quad fills the view";
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          const vec3 p(-1 + (x + 0.5f) / 32, 1 - (y + 0.5f) / 32, 0);
          const vec3 weighting = lighting ? c.shader.ambient_color +
                                                c.shader.point_lighting_color *
                                                    glm::dot(vec3(0, 0, 1), glm::normalize(c.shader.point_lighting_location - p))
                                          : vec3(1);
          const vec4 texel = textures ? c.texture.texel(x / 32, 1 - y / 32) : vec4(1);
          const vec4 expected(vec3(texel) * weighting, texel.a);
          const vec4 got = t.color(x, y);
          ASSERT_LT(max_diff(vec3(got), vec3(expected)), 1e-5f)
              << "lighting " << lighting << " textures " << textures << " at " << x << "," << y;
          ASSERT_EQ(got.a, expected.a) << "alpha comes from the texture (or 1)";
        }
    }
}

TEST(LitTextureShader, LightingOffTexturesOffIsWhiteAndLightBehindIsAmbient) {
  LitTextureCase c = lit_texture_case();
  c.shader.use_lighting = false;
  c.shader.use_textures = false;
  const glass::RenderTarget white = render(glass::make_quad(), c.shader);
  for_covered(white, [&](int x, int y) { ASSERT_EQ(white.color(x, y), vec4(1)); });
  c.shader.use_lighting = true;
  c.shader.point_lighting_location = vec3(0, 0, -1);  // behind the quad: max(n·l, 0) = 0
  const glass::RenderTarget ambient = render(glass::make_quad(), c.shader);
  for_covered(ambient, [&](int x, int y) { ASSERT_EQ(ambient.color(x, y), vec4(c.shader.ambient_color, 1)); });
}

}  // namespace
