// The stability suite, interpolation and shading: hard cases through glass::draw and shade(),
// each a named case with what must hold. Every render is checked with all_finite (no NaN or
// infinity reaches the colour or depth buffer from finite inputs).
//
// Reference values are computed in double (the ray through each pixel centre meeting the
// triangle's plane) or are exact (ambient only, or the same image bit for bit as a render whose
// input is the case's well-behaved twin).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::Lights;
using glass::Material;
using glass::Mesh;
using glass::RenderTarget;
using glass::Specular;
using glass::vec2;
using glass::vec3;
using glass::vec4;
using glass::testing::all_finite;
using glm::dvec3;

const vec4 kBackground(-1, -2, -3, -4);  // no shaded colour is negative
constexpr int kSize = 48;

bool finite(vec3 c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }

// ---------------------------------------------------------------------------------------
// Perspective-correct interpolation at a grazing angle.

// Writes the interpolated world position (the vertex position: model = identity) as the colour.
struct WorldPositionShader {
  struct Varyings {
    vec3 world;
  };
  glass::mat4 projection{1};
  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {projection * vec4(in.position, 1.0f), {in.position}};
  }
  std::optional<vec4> fragment(const glass::Fragment<Varyings>& f) const { return vec4(f.varyings.world, 1.0f); }
};

// A window point (pixels, y down, on the 1/256 grid so that snapping leaves it where it is) and
// the eye-space distance d = w of the vertex seen there.
struct WindowVertex {
  double x, y, w;
};

constexpr int kGrazingSize = 256;

struct GrazingTriangle {
  glass::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.005f, 200.0f);
  Mesh mesh;
  dvec3 corner[3];  // the float positions, in double

  explicit GrazingTriangle(const WindowVertex (&v)[3]) {
    for (int i = 0; i < 3; ++i) {
      // The eye point whose projection is the window point: camera at the origin looking along −z.
      const double nx = 2 * v[i].x / kGrazingSize - 1, ny = 1 - 2 * v[i].y / kGrazingSize;
      const vec3 p(float(nx * v[i].w / projection[0][0]), float(ny * v[i].w / projection[1][1]), float(-v[i].w));
      mesh.vertices.push_back({p, vec3(0, 0, 1), vec2(0), vec4(0)});
      mesh.indices.push_back(std::uint32_t(i));
      corner[i] = dvec3(p);
    }
  }

  // Where the ray through the centre of pixel (x, y) meets the triangle's plane, in double.
  dvec3 exact(int x, int y) const {
    const double nx = 2 * (x + 0.5) / kGrazingSize - 1, ny = 1 - 2 * (y + 0.5) / kGrazingSize;
    const dvec3 dir(nx / projection[0][0], ny / projection[1][1], -1.0);
    const dvec3 n = glm::cross(corner[1] - corner[0], corner[2] - corner[0]);
    return dir * (glm::dot(n, corner[0]) / glm::dot(n, dir));
  }

  // The largest |interpolated − exact| over the covered pixels, per component relative to that
  // component's range over the three vertices; and the number of covered pixels.
  std::pair<double, int> relative_error(glass::Interpolation mode, RenderTarget& target) const {
    target.clear(kBackground);
    glass::draw(target, mesh, WorldPositionShader{projection}, glass::DrawOptions{.interpolation = mode});
    dvec3 lo = glm::min(glm::min(corner[0], corner[1]), corner[2]), hi = glm::max(glm::max(corner[0], corner[1]), corner[2]);
    const dvec3 range = hi - lo;
    double worst = 0;
    int pixels = 0;
    for (int y = 0; y < kGrazingSize; ++y)
      for (int x = 0; x < kGrazingSize; ++x) {
        if (target.color(x, y) == kBackground) continue;
        ++pixels;
        const dvec3 e = glm::abs(dvec3(vec3(target.color(x, y))) - exact(x, y)) / range;
        worst = std::max({worst, e.x, e.y, e.z});
      }
    return {worst, pixels};
  }
};

// With w = 0.01 at one end of a triangle and w = 100 at the other (ratio 1e4, the triangle seen
// almost edge-on), every pixel's interpolated world position is within 1e-5 of the attribute's
// range of the exact one (the pixel's ray meeting the plane, in double). Why 2e-6: the vertices
// sit on the snapping grid, so the only error is float rounding: λ_i from exact integers (1 ulp),
// q_i = 1/w_i (1 ulp), μ_i = λ_i q_i / Σ (3 ulps), a_0 + μ_1Δ_1 + μ_2Δ_2 (2 ulps), and the
// float vertices' projections ~1e-5 pixel off the grid; no pixel centre lies within 0.5 pixel of
// the far end, where the screen-space gradient of a world attribute is largest. That is under
// 1e-6 (measured: 1.4e-7); 2e-6 leaves margin and is 10^5 times tighter than what noperspective
// gives (~1, also asserted, so the comparison can fail).
TEST(StabilityShading, PerspectiveCorrectAtGrazingAngleWithWRatio1e4MatchesTheRayCast) {
  const double g = 1.0 / 256;  // one grid step
  const WindowVertex near_base[3] = {{30 + 64 * g, 250 + 192 * g, 0.01}, {225 + 192 * g, 246 + 64 * g, 0.01},
                                     {140 + g, 21, 100}};  // the far vertex at a pixel corner
  const WindowVertex far_base[3] = {{20 + g, 30, 100}, {235 + g, 30, 100},  // the far edge along a pixel boundary
                                    {120 + 160 * g, 240 + 96 * g, 0.01}};
  RenderTarget target(kGrazingSize, kGrazingSize);
  for (const auto* v : {&near_base, &far_base}) {
    const GrazingTriangle triangle(*v);
    const auto [error, pixels] = triangle.relative_error(glass::Interpolation::perspective, target);
    EXPECT_TRUE(all_finite(target));
    EXPECT_GT(pixels, 5000) << "the triangle should cover much of the view";
    EXPECT_LT(error, 2e-6) << "perspective-correct world position, relative to its range";
    const auto [affine_error, affine_pixels] = triangle.relative_error(glass::Interpolation::noperspective, target);
    EXPECT_TRUE(all_finite(target));
    EXPECT_EQ(affine_pixels, pixels);
    EXPECT_GT(affine_error, 0.1) << "noperspective should be far off: the test must be able to fail";
    std::printf("  grazing triangle: %d pixels, max error %.3g of the range (noperspective %.3g)\n", pixels, error,
                affine_error);
  }
}

// ---------------------------------------------------------------------------------------
// Normalising vectors with no (representable) length.

// safe_normalize: zero, −0 and denormal vectors have no direction and give the fallback; a tiny
// vector whose squared length underflows, and a huge one whose squared length overflows, still
// have a direction and give it at unit length (to 1e-6); non-finite vectors give the fallback.
TEST(StabilityShading, SafeNormalizeOfZeroDenormalTinyAndHugeVectors) {
  const vec3 fallback(0, 1, 0);
  const float denormal = std::numeric_limits<float>::denorm_min(), inf = std::numeric_limits<float>::infinity();
  for (vec3 v : {vec3(0), vec3(-0.0f), vec3(denormal, 0, 0), vec3(1e-39f, -1e-40f, 1e-41f), vec3(1e-31f, 0, 0),
                 vec3(NAN, 1, 0), vec3(inf, 0, 0), vec3(-inf, inf, 0)})
    EXPECT_EQ(glass::safe_normalize(v, fallback), fallback) << v.x << " " << v.y << " " << v.z;
  for (vec3 v : {vec3(3e-23f, 0, 0), vec3(1e-22f, -1e-22f, 0), vec3(1e-20f, 2e-20f, -3e-20f), vec3(4e-29f, 0, 3e-29f),
                 vec3(1e20f, 0, 0), vec3(-3e38f, 3e38f, 1e38f), vec3(0.6f, 0, 0.8f)}) {
    const vec3 u = glass::safe_normalize(v, fallback);
    ASSERT_TRUE(finite(u));
    EXPECT_NEAR(glm::length(u), 1.0f, 1e-6f) << v.x << " " << v.y << " " << v.z;
    EXPECT_NEAR(glm::dot(u, vec3(glm::normalize(glm::dvec3(v)))), 1.0f, 1e-6f);  // along v
  }
}

// The scene the draws share: a quad in z = 0 facing +z, seen from (0, 0, 3).
struct QuadScene {
  glass::Camera camera;
  // Built by push_back, not from braced lists: GCC 12 warns -Wmaybe-uninitialized (a false
  // positive) on the initializer_list copy of a PointLight here, and CI builds with -Werror.
  Lights lights = [] {
    Lights l;
    l.ambient = vec3(0.1f, 0.2f, 0.3f);
    l.points.push_back(glass::PointLight{.position = vec3(0.5f, 0.5f, 2)});
    l.directionals.push_back(glass::DirectionalLight{.direction = vec3(-1, -1, -2), .color = vec3(0.5f)});
    return l;
  }();
  Material material{.diffuse = vec3(0.7f, 0.5f, 0.3f), .specular = vec3(0.5f), .shininess = 16};
  glass::mat4 view_projection() const { return camera.view_projection(1.0f); }
};

Mesh tangent_quad(vec3 normal = vec3(0, 0, 1)) {
  Mesh m = glass::make_quad();
  for (glass::MeshVertex& v : m.vertices) v.normal = normal;
  glass::generate_tangents(m);
  return m;
}

template <class Shader>
Shader make_shader(const QuadScene& s) {
  Shader shader;
  shader.view_projection = s.view_projection();
  shader.lights = &s.lights;
  shader.material = s.material;
  shader.eye = s.camera.eye;
  return shader;
}

template <class Shader>
RenderTarget render(const Mesh& m, const Shader& shader, glass::DrawOptions options = {}) {
  RenderTarget target(kSize, kSize);
  target.clear(kBackground);
  glass::draw(target, m, shader, options);
  return target;
}

::testing::AssertionResult same_image(const RenderTarget& a, const RenderTarget& b) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.color(x, y) != b.color(x, y))
        return ::testing::AssertionFailure() << "pixel " << x << "," << y << " differs: " << a.color(x, y).r << " "
                                             << a.color(x, y).g << " " << a.color(x, y).b << " vs " << b.color(x, y).r
                                             << " " << b.color(x, y).g << " " << b.color(x, y).b;
  return ::testing::AssertionSuccess();
}

// Every covered pixel is exactly `c`, and at least `min_covered` are covered.
::testing::AssertionResult every_covered_pixel_is(const RenderTarget& t, vec3 c, int min_covered = 100) {
  int covered = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x) {
      const vec4 p = t.color(x, y);
      if (p == kBackground) continue;
      ++covered;
      if (vec3(p) != c)
        return ::testing::AssertionFailure() << "pixel " << x << "," << y << " is " << p.r << " " << p.g << " " << p.b
                                             << ", want " << c.r << " " << c.g << " " << c.b;
    }
  if (covered < min_covered) return ::testing::AssertionFailure() << "only " << covered << " pixels covered";
  return ::testing::AssertionSuccess();
}

// The largest colour shade() can give with unit vectors: ambient·diffuse + Σ colour·(diffuse +
// specular) (lambert and both lobes are at most 1, attenuation at most 1 when constant >= 1).
vec3 colour_bound(const Lights& lights, const Material& m) {
  vec3 c = lights.ambient * m.diffuse;
  for (const auto& l : lights.points) c += l.color * (m.diffuse + m.specular);
  for (const auto& l : lights.directionals) c += l.color * (m.diffuse + m.specular);
  return c;
}

// Every covered pixel lies in [0, bound] (to 1e-6 relative) and at least `min_covered` are covered.
::testing::AssertionResult bounded(const RenderTarget& t, vec3 bound, int min_covered = 100) {
  int covered = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x) {
      const vec4 p = t.color(x, y);
      if (p == kBackground) continue;
      ++covered;
      for (int k = 0; k < 3; ++k)
        if (!(p[k] >= 0 && p[k] <= bound[k] * (1 + 1e-6f)))
          return ::testing::AssertionFailure() << "pixel " << x << "," << y << " channel " << k << " is " << p[k]
                                               << ", outside [0, " << bound[k] << "]";
    }
  if (covered < min_covered) return ::testing::AssertionFailure() << "only " << covered << " pixels covered";
  return ::testing::AssertionSuccess();
}

// Zero and denormal mesh normals shade as the fallback normal (0, 0, 1) does, and a tiny normal
// (its squared length underflows) as its unit direction does: the same image bit for bit, through
// PhongShader, GouraudShader and both normal-mapping shaders.
TEST(StabilityShading, ZeroDenormalAndTinyNormalsDrawAsTheirFallbackOrDirection) {
  const QuadScene s;
  const auto phong = make_shader<glass::PhongShader>(s);
  const auto gouraud = make_shader<glass::GouraudShader>(s);
  const auto tangent_space = make_shader<glass::TangentSpaceNormalMapShader>(s);
  const auto world_space = make_shader<glass::WorldSpaceNormalMapShader>(s);
  const auto check = [&](vec3 odd, vec3 twin) {
    SCOPED_TRACE(::testing::Message() << "normal " << odd.x << " " << odd.y << " " << odd.z);
    const Mesh a = tangent_quad(odd), b = tangent_quad(twin);
    const auto both = [&](const auto& shader) {
      const RenderTarget ra = render(a, shader), rb = render(b, shader);
      EXPECT_TRUE(all_finite(ra));
      EXPECT_TRUE(same_image(ra, rb));
      EXPECT_TRUE(bounded(ra, colour_bound(s.lights, s.material)));
    };
    both(phong);
    both(gouraud);
    both(tangent_space);
    both(world_space);
  };
  check(vec3(0), vec3(0, 0, 1));
  check(vec3(1e-39f, 0, 1e-40f), vec3(0, 0, 1));
  check(vec3(std::numeric_limits<float>::denorm_min()), vec3(0, 0, 1));
  check(vec3(0, 0, 1e-22f), vec3(0, 0, 1));
  check(vec3(3e-23f, 0, 4e-23f), vec3(0.6f, 0, 0.8f));
}

// ---------------------------------------------------------------------------------------
// Lights and eyes at the shaded point, exponents, grazing light, back faces.

// A point light at the shaded point has no direction and contributes nothing: shade() gives
// the ambient term alone, and so does every pixel of a flat-interpolated draw (every fragment at
// the first vertex, where the light is) through all four lit shaders. With the light in the quad's
// plane, inside it (shaded points ~1e-8 away), every pixel is finite and within the colour bound.
TEST(StabilityShading, LightAtTheShadedPointContributesNothing) {
  QuadScene s;
  const Mesh quad = tangent_quad();
  const vec3 p = quad.vertices[quad.indices[0]].position;
  s.lights = Lights{.ambient = vec3(0.25f, 0.5f, 0.75f), .points = {{.position = p}}, .directionals = {}};
  const vec3 ambient = s.lights.ambient * s.material.diffuse;
  EXPECT_EQ(glass::shade(s.lights, s.material, p, vec3(0, 0, 1), s.camera.eye), ambient);
  const glass::DrawOptions flat{.interpolation = glass::Interpolation::flat};
  EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::PhongShader>(s), flat), ambient));
  EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::TangentSpaceNormalMapShader>(s), flat), ambient));
  EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::WorldSpaceNormalMapShader>(s), flat), ambient));
  // Gouraud lights the vertices: the light's own vertex is ambient, the others lit; all finite.
  const RenderTarget gouraud = render(quad, make_shader<glass::GouraudShader>(s));
  EXPECT_TRUE(all_finite(gouraud));
  EXPECT_TRUE(bounded(gouraud, colour_bound(s.lights, s.material)));
  for (vec3 in_plane : {vec3(0), vec3(0.1f, -0.3f, 0), vec3(1e-8f, 1e-8f, 0)}) {
    s.lights.points[0].position = in_plane;
    const auto all = [&](const auto& shader) {
      const RenderTarget t = render(quad, shader);
      EXPECT_TRUE(all_finite(t));
      EXPECT_TRUE(bounded(t, colour_bound(s.lights, s.material)));
    };
    all(make_shader<glass::PhongShader>(s));
    all(make_shader<glass::GouraudShader>(s));
    all(make_shader<glass::TangentSpaceNormalMapShader>(s));
    all(make_shader<glass::WorldSpaceNormalMapShader>(s));
  }
}

// The eye at the shaded point has no direction to it: shade() then takes v = n, so it gives
// exactly what an eye straight along the normal gives; a flat-interpolated draw with the eye at
// the first vertex paints every pixel that colour (PhongShader, WorldSpaceNormalMapShader
// exactly, TangentSpaceNormalMapShader to 1e-6: its vectors are in tangent space).
TEST(StabilityShading, EyeAtTheShadedPointLooksAlongTheNormal) {
  QuadScene s;
  s.material.specular_model = Specular::phong;
  const Mesh quad = tangent_quad();
  const vec3 p = quad.vertices[quad.indices[0]].position, n(0, 0, 1);
  const vec3 expected = glass::shade(s.lights, s.material, p, n, p + n);
  ASSERT_TRUE(finite(expected));
  EXPECT_EQ(glass::shade(s.lights, s.material, p, n, p), expected);
  s.material.specular_model = Specular::blinn_phong;
  const vec3 blinn = glass::shade(s.lights, s.material, p, n, p + 5.0f * n);
  EXPECT_EQ(glass::shade(s.lights, s.material, p, n, p), blinn);
  auto phong = make_shader<glass::PhongShader>(s);
  auto world_space = make_shader<glass::WorldSpaceNormalMapShader>(s);
  auto tangent_space = make_shader<glass::TangentSpaceNormalMapShader>(s);
  phong.eye = world_space.eye = tangent_space.eye = p;
  const glass::DrawOptions flat{.interpolation = glass::Interpolation::flat};
  EXPECT_TRUE(every_covered_pixel_is(render(quad, phong, flat), blinn));
  EXPECT_TRUE(every_covered_pixel_is(render(quad, world_space, flat), blinn));
  const RenderTarget t = render(quad, tangent_space, flat);
  EXPECT_TRUE(all_finite(t));
  EXPECT_TRUE(bounded(t, blinn * (1 + 1e-6f)));
  EXPECT_FALSE(bounded(t, blinn * (1 - 1e-6f))) << "every pixel should be the eye-along-the-normal colour";
  // The eye at a vertex, perspective interpolation: finite and bounded (v = n only there).
  const auto all = [&](const auto& shader) {
    const RenderTarget r = render(quad, shader);
    EXPECT_TRUE(all_finite(r));
    EXPECT_TRUE(bounded(r, colour_bound(s.lights, s.material)));
  };
  auto gouraud = make_shader<glass::GouraudShader>(s);
  gouraud.eye = p;
  all(phong);
  all(gouraud);
  all(world_space);
  all(tangent_space);
}

// Specular exponent 0 is a constant lobe of 1 on the lit side (pow(0, 0) taken as 1) and 0 on
// the dark side; exponent 10,000 stays in [0, 1], is ~1 at the mirror direction and underflows
// to 0 away from it without NaN. Drawn on a sphere with both lobes, through all four lit shaders:
// finite and within the colour bound.
TEST(StabilityShading, SpecularExponentZeroAndTenThousand) {
  const vec3 n(0, 0, 1), l(0.6f, 0, 0.8f), mirror(-0.6f, 0, 0.8f), off(0, 0.6f, 0.8f);
  EXPECT_EQ(glass::phong_specular(n, l, off, 0), 1.0f);
  EXPECT_EQ(glass::blinn_phong_specular(n, l, off, 0), 1.0f);
  EXPECT_EQ(glass::phong_specular(n, -l, off, 0), 0.0f);
  EXPECT_EQ(glass::blinn_phong_specular(n, -l, off, 0), 0.0f);
  EXPECT_NEAR(glass::phong_specular(n, l, mirror, 10000), 1.0f, 1e-2f);
  EXPECT_NEAR(glass::blinn_phong_specular(n, l, mirror, 10000), 1.0f, 1e-2f);
  EXPECT_EQ(glass::phong_specular(n, l, off, 10000), 0.0f);
  EXPECT_EQ(glass::blinn_phong_specular(n, l, off, 10000), 0.0f);
  std::mt19937 rng(6);
  std::normal_distribution<float> g;
  for (int k = 0; k < 1000; ++k) {
    // Drawn one call at a time, last first (GCC's order), so a seed names the same vectors under GCC and clang.
    vec3 ra(0), rb(0);
    for (int c = 2; c >= 0; --c) ra[c] = g(rng);
    for (int c = 2; c >= 0; --c) rb[c] = g(rng);
    const vec3 a = glm::normalize(ra), b = glm::normalize(rb);
    for (float e : {0.0f, 10000.0f}) {
      const float p = glass::phong_specular(n, a, b, e), bp = glass::blinn_phong_specular(n, a, b, e);
      EXPECT_TRUE(p >= 0 && p <= 1) << p;
      EXPECT_TRUE(bp >= 0 && bp <= 1) << bp;
    }
  }
  QuadScene s;
  s.camera.eye = vec3(0.5f, 1, 3);
  Mesh sphere = glass::make_uv_sphere(24, 12);
  glass::generate_tangents(sphere);
  for (Specular model : {Specular::phong, Specular::blinn_phong})
    for (float e : {0.0f, 10000.0f}) {
      s.material.specular_model = model;
      s.material.shininess = e;
      const auto all = [&](const auto& shader) {
        const RenderTarget t = render(sphere, shader);
        EXPECT_TRUE(all_finite(t));
        EXPECT_TRUE(bounded(t, colour_bound(s.lights, s.material)));
      };
      all(make_shader<glass::PhongShader>(s));
      all(make_shader<glass::GouraudShader>(s));
      all(make_shader<glass::TangentSpaceNormalMapShader>(s));
      all(make_shader<glass::WorldSpaceNormalMapShader>(s));
    }
}

// n·l exactly 0 (a directional light along the surface) is the dark side's edge: no diffuse and
// no specular, even with exponent 0 (where a careless pow(0, 0) would give 1). shade() gives the
// ambient term exactly, and so does every pixel of a quad lit that way, through all four shaders.
TEST(StabilityShading, LightExactlyInTheSurfacePlaneGivesAmbientOnly) {
  QuadScene s;
  s.lights = Lights{.ambient = vec3(0.25f, 0.5f, 0.75f), .points = {},
                    .directionals = {{.direction = vec3(1, 0, 0)}, {.direction = vec3(0, -3, 0)}}};
  const vec3 ambient = s.lights.ambient * s.material.diffuse;
  for (Specular model : {Specular::phong, Specular::blinn_phong})
    for (float e : {0.0f, 1.0f, 10000.0f}) {
      s.material.specular_model = model;
      s.material.shininess = e;
      SCOPED_TRACE("exponent " + std::to_string(e));
      EXPECT_EQ(glass::shade(s.lights, s.material, vec3(0.3f, -0.2f, 0), vec3(0, 0, 1), s.camera.eye), ambient);
      const Mesh quad = tangent_quad();
      EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::PhongShader>(s)), ambient));
      EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::GouraudShader>(s)), ambient));
      EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::TangentSpaceNormalMapShader>(s)), ambient));
      EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::WorldSpaceNormalMapShader>(s)), ambient));
    }
}

// A surface whose normal faces away from the light and the eye (a back face seen from behind,
// or inward normals) is lit by the ambient term alone, exactly: shade(), and the quad drawn from
// behind with the lights behind it too (Cull::none) through all four shaders.
TEST(StabilityShading, BackFacingNormalsGetAmbientOnly) {
  QuadScene s;
  s.camera.eye = vec3(0.2f, -0.1f, -3);
  s.lights = Lights{.ambient = vec3(0.25f, 0.5f, 0.75f), .points = {{.position = vec3(0.3f, 0.2f, -2)}},
                    .directionals = {{.direction = vec3(0.1f, 0.2f, 1)}}};
  s.material.shininess = 0;  // the constant lobe would show any specular leaking to the dark side
  const vec3 ambient = s.lights.ambient * s.material.diffuse;
  EXPECT_EQ(glass::shade(s.lights, s.material, vec3(0), vec3(0, 0, 1), s.camera.eye), ambient);
  const Mesh quad = tangent_quad();  // normals +z, the eye and the lights on −z
  EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::PhongShader>(s)), ambient));
  EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::GouraudShader>(s)), ambient));
  EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::TangentSpaceNormalMapShader>(s)), ambient));
  EXPECT_TRUE(every_covered_pixel_is(render(quad, make_shader<glass::WorldSpaceNormalMapShader>(s)), ambient));
  // Inward normals seen from the front: the same.
  QuadScene front;
  front.lights = s.lights;
  front.lights.points[0].position.z = 2;
  front.lights.directionals[0].direction.z = -1;
  front.material = s.material;
  const Mesh inward = tangent_quad(vec3(0, 0, -1));
  EXPECT_TRUE(every_covered_pixel_is(render(inward, make_shader<glass::PhongShader>(front)), ambient));
  EXPECT_TRUE(every_covered_pixel_is(render(inward, make_shader<glass::GouraudShader>(front)), ambient));
  EXPECT_TRUE(every_covered_pixel_is(render(inward, make_shader<glass::TangentSpaceNormalMapShader>(front)), ambient));
  EXPECT_TRUE(every_covered_pixel_is(render(inward, make_shader<glass::WorldSpaceNormalMapShader>(front)), ambient));
}

// ---------------------------------------------------------------------------------------
// Normal-map texels that decode badly, through both normal-mapping shaders.

glass::Texture constant_map(vec4 texel, int size = 4) {
  glass::Image image(size, size);
  for (vec4& p : image.pixels) p = texel;
  return glass::Texture(image);
}

glass::SamplerState trilinear_anisotropic() {
  glass::SamplerState state;
  state.mip_filter = glass::MipFilter::linear;
  state.max_anisotropy = 16;
  return state;
}

template <class Shader>
Shader with_map(Shader shader, const glass::Texture* map) {
  shader.normal_map = glass::Sampler2D{map, trilinear_anisotropic()};
  return shader;
}

// A texel decoding to zero length ((0.5, 0.5, 0.5), and 8-bit storage's nearest, 128/255) has no
// direction: it lights as the geometric normal, i.e. the same image bit for bit as no map at all.
TEST(StabilityShading, NormalMapTexelDecodingToZeroLightsTheGeometricNormal) {
  const QuadScene s;
  const Mesh quad = tangent_quad();
  for (float c : {0.5f, 128.0f / 255.0f}) {
    SCOPED_TRACE("texel " + std::to_string(c));
    const glass::Texture zero = constant_map(vec4(c, c, c, 1));
    const auto check = [&](const auto& shader) {
      const RenderTarget mapped = render(quad, with_map(shader, &zero)), plain = render(quad, shader);
      EXPECT_TRUE(all_finite(mapped));
      EXPECT_TRUE(same_image(mapped, plain));
    };
    check(make_shader<glass::TangentSpaceNormalMapShader>(s));
    check(make_shader<glass::WorldSpaceNormalMapShader>(s));
  }
}

// A texel that is not unit length after decoding lights as its direction at unit length: a short
// texel ((0.5, 0, 0.5) decoded) gives the same image bit for bit as the texel twice as long
// ((1, 0, 1)), a long one ((1, 1, 1)) as its half; random non-unit texels stay within the bound.
TEST(StabilityShading, NormalMapTexelsNotUnitLengthLightAsTheirDirection) {
  const QuadScene s;
  const Mesh quad = tangent_quad();
  const auto pair = [&](vec3 a, vec3 b) {
    const glass::Texture ta = constant_map(glass::encode_normal(a)), tb = constant_map(glass::encode_normal(b));
    const auto check = [&](const auto& shader) {
      const RenderTarget ra = render(quad, with_map(shader, &ta)), rb = render(quad, with_map(shader, &tb));
      EXPECT_TRUE(all_finite(ra));
      EXPECT_TRUE(same_image(ra, rb));
      EXPECT_TRUE(bounded(ra, colour_bound(s.lights, s.material)));
    };
    check(make_shader<glass::TangentSpaceNormalMapShader>(s));
    check(make_shader<glass::WorldSpaceNormalMapShader>(s));
  };
  pair(vec3(0.5f, 0, 0.5f), vec3(1, 0, 1));
  pair(vec3(1, 1, 1), vec3(0.5f, 0.5f, 0.5f));
  pair(vec3(0, 0.25f, 0.25f), vec3(0, 1, 1));
  glass::Image noise(16, 16);
  std::mt19937 rng(66);
  std::uniform_real_distribution<float> unit(0, 1);
  for (vec4& p : noise.pixels) {  // last first (GCC's order), as above
    p = vec4(1);
    for (int c = 2; c >= 0; --c) p[c] = unit(rng);
  }
  const glass::Texture random(noise);
  for (const RenderTarget& t : {render(quad, with_map(make_shader<glass::TangentSpaceNormalMapShader>(s), &random)),
                                render(quad, with_map(make_shader<glass::WorldSpaceNormalMapShader>(s), &random))}) {
    EXPECT_TRUE(all_finite(t));
    EXPECT_TRUE(bounded(t, colour_bound(s.lights, s.material)));
  }
}

// A texel decoding to a normal opposite the surface ((0, 0, −1): pointing into it) faces away
// from every light in front of the surface: the ambient term alone, exactly, in both shaders.
TEST(StabilityShading, NormalMapTexelsOppositeTheSurfaceGetAmbientOnly) {
  QuadScene s;
  s.lights = Lights{.ambient = vec3(0.25f, 0.5f, 0.75f), .points = {{.position = vec3(0.2f, 0.1f, 2)}},
                    .directionals = {{.direction = vec3(0.3f, 0.1f, -1)}}};
  s.material.shininess = 0;
  const vec3 ambient = s.lights.ambient * s.material.diffuse;
  const Mesh quad = tangent_quad();
  const glass::Texture inward = constant_map(glass::encode_normal(vec3(0, 0, -1)));
  EXPECT_EQ(glass::decode_normal(glass::encode_normal(vec3(0, 0, -1))), vec3(0, 0, -1));
  EXPECT_TRUE(every_covered_pixel_is(render(quad, with_map(make_shader<glass::TangentSpaceNormalMapShader>(s), &inward)),
                                     ambient));
  EXPECT_TRUE(every_covered_pixel_is(render(quad, with_map(make_shader<glass::WorldSpaceNormalMapShader>(s), &inward)),
                                     ambient));
}

// The lecture's textured-and-lit shader (LitTextureShader) with a zero normal, a denormal one, and
// the light at the shaded point: GLSL leaves normalize(0) undefined; Glass must still write finite
// colours, the ambient-lit texel (no diffuse term) where there is no direction, and, for a real
// normal, the same image as before.
TEST(StabilityShading, LitTextureShaderWithZeroNormalOrLightAtThePoint) {
  const QuadScene s;
  const glass::Texture texture = constant_map(vec4(0.5f, 0.25f, 1.0f, 1.0f));
  glass::LitTextureShader shader;
  shader.view_projection = s.view_projection();
  shader.sampler = glass::Sampler2D{&texture, {}};
  const vec3 ambient = shader.ambient_color * vec3(0.5f, 0.25f, 1.0f);
  for (vec3 n : {vec3(0), vec3(1e-40f, 0, 0)})
    EXPECT_TRUE(every_covered_pixel_is(render(tangent_quad(n), shader), ambient));
  const Mesh quad = tangent_quad();
  shader.point_lighting_location = quad.vertices[quad.indices[0]].position;
  EXPECT_TRUE(every_covered_pixel_is(render(quad, shader, {.interpolation = glass::Interpolation::flat}), ambient));
  const RenderTarget t = render(quad, shader);
  EXPECT_TRUE(all_finite(t));
}

}  // namespace
