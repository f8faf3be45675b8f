// shading/shaders/normal_mapped.hpp: the tangent-space (the lecture's) and world-space
// normal-mapping shaders, against PhongShader and against each other, at render level.
//
// Differences are measured on the pixels both renders cover (the clear colour's alpha −1
// marks an uncovered pixel): `max` is the largest absolute difference of any channel, `rmse`
// the root mean square over all three channels of those pixels. Colours are linear, mostly in
// [0, 1]; one step of an 8-bit sRGB file is 0.0036 linear at sRGB mid-grey (linear 0.21),
// 0.006 at linear 0.5 and 0.0003 near black.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <type_traits>
#include <utility>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::mat3, glass::mat4, glass::vec2, glass::vec3, glass::vec4;
using glass::TangentSpaceNormalMapShader, glass::WorldSpaceNormalMapShader, glass::PhongShader;

constexpr int kSize = 128;
const vec4 kEmpty(-1);

bool covered(const glass::RenderTarget& t, int x, int y) { return t.color(x, y).a >= 0; }

struct Difference {
  float max = 0;     // largest |a − b| of any channel, over pixels both cover
  double rmse = 0;   // over the same pixels and channels
  int both = 0;      // pixels both cover
  int only_one = 0;  // pixels one covers and the other does not
};

Difference compare(const glass::RenderTarget& a, const glass::RenderTarget& b,
                   const std::function<bool(int, int)>& where = nullptr) {
  Difference d;
  double sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      if (where && !where(x, y)) continue;
      if (covered(a, x, y) != covered(b, x, y)) ++d.only_one;
      if (!covered(a, x, y) || !covered(b, x, y)) continue;
      ++d.both;
      for (int c = 0; c < 3; ++c) {
        const float e = std::abs(a.color(x, y)[c] - b.color(x, y)[c]);
        d.max = std::max(d.max, e);
        sum += double(e) * e;
      }
    }
  d.rmse = d.both ? std::sqrt(sum / (3.0 * d.both)) : 0;
  return d;
}

void print(const char* what, const Difference& d) {
  std::printf("  %-58s max %.6f  rmse %.6f  (%d px, %d covered by one only)\n", what, d.max, d.rmse, d.both, d.only_one);
}

// A sphere seen from the front, lit from up and to the left.
const glass::Camera kCamera{.eye = vec3(0, 0.3f, 3.2f), .target = vec3(0), .fov_y_degrees = 42};
const glass::Lights kLight{.ambient = vec3(0.05f),
                           .points = {{.position = vec3(-2.0f, 2.5f, 3.5f), .color = vec3(1.0f)}},
                           .directionals = {}};
const glass::Material kShiny{.diffuse = vec3(0.7f, 0.5f, 0.3f), .specular = vec3(0.5f), .shininess = 40};

glass::Mesh tangent_mesh(glass::Mesh m) {
  glass::generate_tangents(m);
  return m;
}
const glass::Mesh& fine_sphere() {
  static const glass::Mesh m = tangent_mesh(glass::make_uv_sphere(128, 64));
  return m;
}
const glass::Mesh& coarse_sphere() {
  static const glass::Mesh m = tangent_mesh(glass::make_uv_sphere(16, 8));
  return m;
}

// Heights for round bumps, 8 around the sphere and 4 from pole to pole (the 2:1 map makes
// them round on the sphere's 2:1 uv parametrisation), tiling (Wrap::repeat).
glass::Image bump_heights(int w = 128, int h = 64) {
  glass::Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float u = (float(x) + 0.5f) / float(w), v = (float(y) + 0.5f) / float(h);
      const float b = std::sin(2 * std::numbers::pi_v<float> * 8 * u) * std::sin(2 * std::numbers::pi_v<float> * 4 * v);
      img.at(x, y) = vec4(vec3(2.0f * b), 1.0f);  // ±2 texel widths
    }
  return img;
}

const glass::Texture& bumpy_map() {
  static const glass::Texture t(glass::height_to_normal_map(bump_heights(), 1.0f, {.wrap = glass::Wrap::repeat}));
  return t;
}
const glass::Texture& flat_map() {
  static const glass::Texture t(glass::Image(4, 4, vec4(0.5f, 0.5f, 1.0f, 1.0f)));
  return t;
}
glass::Sampler2D data_sampler(const glass::Texture& t) {
  return {&t, {.mag_filter = glass::Filter::linear, .min_filter = glass::Filter::linear,
               .mip_filter = glass::MipFilter::linear}};
}

// A shader of any of the three types with the common uniforms; `rotation` turns the mesh,
// the lights and the eye together and the camera with them (view_projection · R⁻¹), so the
// picture should not change.
template <class Shader>
Shader make(const glass::Lights& lights, const glass::Texture* map = nullptr, glass::Material material = kShiny,
            const mat4& rotation = mat4(1)) {
  Shader s;
  s.model = rotation;
  s.view_projection = kCamera.view_projection(1.0f) * glm::transpose(rotation);
  s.normals = glass::normal_matrix(rotation);
  s.lights = &lights;
  s.material = material;
  s.eye = vec3(rotation * vec4(kCamera.eye, 1.0f));
  if constexpr (!std::is_same_v<Shader, PhongShader>)
    if (map) s.normal_map = data_sampler(*map);
  return s;
}

template <class Shader>
glass::RenderTarget render(const glass::Mesh& mesh, const Shader& shader, int size = kSize) {
  glass::RenderTarget target(size, size);
  target.clear(kEmpty);
  glass::draw(target, mesh, shader, {.cull = glass::Cull::back});
  return target;
}

glass::Lights rotated(const glass::Lights& l, const mat4& r) {
  glass::Lights out = l;
  for (glass::PointLight& p : out.points) p.position = vec3(r * vec4(p.position, 1.0f));
  for (glass::DirectionalLight& d : out.directionals) d.direction = mat3(r) * d.direction;
  return out;
}

// ---------------------------------------------------------------------------------------------

// The flat map's normal is (0, 0, 1) in every frame: the geometric normal. World space then
// computes exactly Phong's n = normalize(interpolated N) (T·0 + B·0 + N·1 is N bit for bit)
// and calls the same shade(): the same image, bit for bit. Tangent space interpolates
// TBNᵀ(light − p) between vertex frames instead of rotating the interpolated vector by the
// pixel's frame. On a 128 × 64 sphere neighbouring frames are 2.8° apart: measured max 0.00077,
// RMSE 0.00013 against Phong; stated tolerance max 0.002 (about half an 8-bit step at
// mid-grey), RMSE 2e-4. On the 16 × 8 sphere (22.5° apart) world space is still exact and
// tangent space is off by up to 0.041 (tolerance 0.06): see the agreement test below.
TEST(NormalMapping, FlatMapReproducesPhong) {
  const glass::RenderTarget phong = render(fine_sphere(), make<PhongShader>(kLight));
  const glass::RenderTarget world = render(fine_sphere(), make<WorldSpaceNormalMapShader>(kLight, &flat_map()));
  const glass::RenderTarget tangent = render(fine_sphere(), make<TangentSpaceNormalMapShader>(kLight, &flat_map()));
  const Difference w = compare(world, phong), t = compare(tangent, phong);
  print("flat map, world space vs Phong, 128x64 sphere", w);
  print("flat map, tangent space vs Phong, 128x64 sphere", t);
  EXPECT_GT(w.both, 5000);
  EXPECT_EQ(w.only_one, 0);
  EXPECT_EQ(t.only_one, 0);  // the same vertex positions: the same coverage
  EXPECT_EQ(w.max, 0.0f);
  EXPECT_LE(t.max, 0.002f);
  EXPECT_LE(t.rmse, 2e-4);
  // No map at all is the flat map.
  EXPECT_EQ(compare(render(fine_sphere(), make<WorldSpaceNormalMapShader>(kLight)), phong).max, 0.0f);
  EXPECT_EQ(compare(render(fine_sphere(), make<TangentSpaceNormalMapShader>(kLight)), tangent).max, 0.0f);

  const glass::RenderTarget coarse = render(coarse_sphere(), make<PhongShader>(kLight));
  const Difference cw = compare(render(coarse_sphere(), make<WorldSpaceNormalMapShader>(kLight, &flat_map())), coarse);
  const Difference ct = compare(render(coarse_sphere(), make<TangentSpaceNormalMapShader>(kLight, &flat_map())), coarse);
  print("flat map, world space vs Phong, 16x8 sphere", cw);
  print("flat map, tangent space vs Phong, 16x8 sphere", ct);
  EXPECT_EQ(cw.max, 0.0f);
  EXPECT_LE(ct.max, 0.06f);
}

// Mesh, lights and eye rotated by R, the camera with them: every vector the shaders use is
// rotated, so only rounding changes (and the snapped vertex positions, by at most 1/256 px:
// coverage may change at a few silhouette pixels). Stated tolerance: max 1e-4 on common pixels
// (a twentieth of one 8-bit step; measured 4e-6), at most 1% of the pixels covered by one only.
TEST(NormalMapping, RotatingMeshLightAndEyeTogetherLeavesTheImageUnchanged) {
  const mat4 r = glm::rotate(mat4(1), glm::radians(37.0f), glm::normalize(vec3(1, 2, 0.5f)));
  const glass::Lights turned = rotated(kLight, r);
  for (const glass::Texture* map : {&flat_map(), &bumpy_map()}) {
    const auto check = [&](const char* what, const auto& before, const auto& after) {
      const Difference d = compare(render(coarse_sphere(), before), render(coarse_sphere(), after));
      print(what, d);
      EXPECT_GT(d.both, 5000);
      EXPECT_LE(d.max, 1e-4f) << what;
      EXPECT_LE(d.only_one, d.both / 100) << what;
    };
    const char* name = map == &flat_map() ? "flat" : "bumpy";
    std::printf(" %s map:\n", name);
    check("tangent space, rotated vs not", make<TangentSpaceNormalMapShader>(kLight, map),
          make<TangentSpaceNormalMapShader>(turned, map, kShiny, r));
    check("world space, rotated vs not", make<WorldSpaceNormalMapShader>(kLight, map),
          make<WorldSpaceNormalMapShader>(turned, map, kShiny, r));
  }
}

// A bump map changes the image: the same pixels, different colours.
TEST(NormalMapping, BumpyMapChangesTheImage) {
  const glass::RenderTarget phong = render(fine_sphere(), make<PhongShader>(kLight));
  for (const bool tangent_space : {true, false}) {
    const glass::RenderTarget bumpy =
        tangent_space ? render(fine_sphere(), make<TangentSpaceNormalMapShader>(kLight, &bumpy_map()))
                      : render(fine_sphere(), make<WorldSpaceNormalMapShader>(kLight, &bumpy_map()));
    const Difference d = compare(bumpy, phong);
    print(tangent_space ? "bumpy, tangent space vs Phong" : "bumpy, world space vs Phong", d);
    EXPECT_EQ(d.only_one, 0);
    EXPECT_GT(d.max, 0.2f);
    EXPECT_GT(d.rmse, 0.03);
    EXPECT_TRUE(glass::testing::all_finite(bumpy));
  }
}

// Screen positions (window pixels) of the mesh's vertices that face the eye.
std::vector<vec2> visible_vertices(const glass::Mesh& mesh, int size = kSize) {
  std::vector<vec2> out;
  const mat4 vp = kCamera.view_projection(1.0f);
  for (const glass::MeshVertex& v : mesh.vertices) {
    if (glm::dot(v.normal, glm::normalize(kCamera.eye - v.position)) < 0.2f) continue;
    const vec4 c = vp * vec4(v.position, 1.0f);
    out.push_back(vec2((c.x / c.w + 1) * 0.5f * float(size), (1 - c.y / c.w) * 0.5f * float(size)));
  }
  return out;
}
float distance_to_nearest(const std::vector<vec2>& points, int x, int y) {
  float d = 1e30f;
  for (const vec2 p : points) d = std::min(d, glm::length(p - vec2(float(x) + 0.5f, float(y) + 0.5f)));
  return d;
}

// Both are shaders of the same model; they differ only in where the interpolation happens.
// Tangent space interpolates TBNᵢᵀ(light − pᵢ) and TBNᵢᵀ(eye − pᵢ), each in its own vertex's
// frame; world space interpolates the frame and the world vectors. At a vertex the two are
// the same numbers; inside a triangle they agree to first order in the angle between the
// vertex frames. Measured (bumpy map, shiny material, 128 px):
//   128 × 64 sphere (frames 2.8° apart): max 0.0014, RMSE 0.00014; stated tolerance max 0.003
//     (under one 8-bit step at mid-grey), RMSE 3e-4;
//   16 × 8 sphere (22.5° apart): max 0.084, RMSE 0.0084. Where: at the vertices they still
//     agree (RMSE 0.0012 within 1 px of a visible vertex), inside the triangles they do not
//     (RMSE 0.0089 beyond 4 px); most in the highlight, where the exponent (40) magnifies a
//     small difference in direction: the largest difference with specular is 3.7 times the
//     largest without. Asserted: RMSE over 10 times the fine mesh's, far-from-vertex RMSE over
//     4 times the near-vertex one, shiny max over twice the matte max.
TEST(NormalMapping, TangentAndWorldSpaceAgreeOnAFineMeshAndWhereTheyDifferOnACoarseOne) {
  glass::Material matte = kShiny;
  matte.specular = vec3(0);
  const auto both = [&](const glass::Mesh& mesh, const glass::Material& m,
                        const std::function<bool(int, int)>& where = nullptr) {
    return compare(render(mesh, make<TangentSpaceNormalMapShader>(kLight, &bumpy_map(), m)),
                   render(mesh, make<WorldSpaceNormalMapShader>(kLight, &bumpy_map(), m)), where);
  };
  const Difference fine = both(fine_sphere(), kShiny), coarse = both(coarse_sphere(), kShiny);
  print("tangent vs world space, 128x64 sphere", fine);
  print("tangent vs world space, 16x8 sphere", coarse);
  EXPECT_GT(fine.both, 5000);
  EXPECT_EQ(fine.only_one, 0);
  EXPECT_LE(fine.max, 0.003f);
  EXPECT_LE(fine.rmse, 3e-4);
  EXPECT_GT(coarse.rmse, 10 * fine.rmse);

  const std::vector<vec2> vertices = visible_vertices(coarse_sphere());
  const Difference near = both(coarse_sphere(), kShiny, [&](int x, int y) { return distance_to_nearest(vertices, x, y) < 1; });
  const Difference far = both(coarse_sphere(), kShiny, [&](int x, int y) { return distance_to_nearest(vertices, x, y) > 4; });
  print("  16x8, within 1 px of a vertex", near);
  print("  16x8, beyond 4 px of every vertex", far);
  EXPECT_GT(near.both, 30);
  EXPECT_GT(far.rmse, 4 * near.rmse);
  const Difference coarse_matte = both(coarse_sphere(), matte);
  print("  16x8, no specular", coarse_matte);
  EXPECT_GT(coarse.max, 2 * coarse_matte.max);
}

// Two quads in the z = 0 plane facing +z: the left over x ∈ [−1, 0], the right over [0, 1],
// v = (y + 1)/2. u_left holds u at x = −1 and 0, u_right at x = 0 and 1. `shared`: the two
// quads share the vertices at x = 0 (so u_left[1] must equal u_right[0]), as a modeller exports
// a mirrored half; generate_tangents splits them where the handedness differs.
glass::Mesh quad_pair(vec2 u_left, vec2 u_right, bool shared) {
  glass::Mesh m;
  const auto vertex = [&](float x, float y, float u) {
    m.vertices.push_back({vec3(x, y, 0), vec3(0, 0, 1), vec2(u, (y + 1) / 2), vec4(0)});
    return std::uint32_t(m.vertices.size() - 1);
  };
  const std::uint32_t l0 = vertex(-1, -1, u_left[0]), l1 = vertex(-1, 1, u_left[0]);  // bottom, top
  const std::uint32_t e0 = vertex(0, -1, u_left[1]), e1 = vertex(0, 1, u_left[1]);
  const std::uint32_t f0 = shared ? e0 : vertex(0, -1, u_right[0]), f1 = shared ? e1 : vertex(0, 1, u_right[0]);
  const std::uint32_t r0 = vertex(1, -1, u_right[1]), r1 = vertex(1, 1, u_right[1]);
  m.indices = {l0, e0, e1, l0, e1, l1, f0, r0, r1, f0, r1, f1};  // counter-clockwise seen from +z
  return m;
}

// An asymmetric height field (so a mirror image is a different map), bumps and a slope.
glass::Image quad_heights(bool mirrored) {
  glass::Image img(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const int i = mirrored ? 63 - x : x;
      const float u = (float(i) + 0.5f) / 64, v = (float(y) + 0.5f) / 64;
      img.at(x, y) = vec4(vec3(3 * std::sin(13 * u * u + 2) * std::sin(9 * v) + 8 * u), 1.0f);
    }
  return img;
}

// Mirrored uvs: the right quad's u runs backwards (1 → 0 as x grows), so its tangent points to
// −x and generate_tangents gives it w = −1. Under a light and camera on the plane x = 0 the
// picture must be its own mirror image, and the mirrored quad must look exactly like an
// unmirrored quad carrying the mirrored map. Stated tolerance: max 1e-4 (rounding; the
// pixel grid is symmetric, 128 px wide); a shader that ignored w misses it by over 0.05.
TEST(NormalMapping, MirroredUvsShadeLikeTheUnmirroredQuad) {
  const glass::Texture map(glass::height_to_normal_map(quad_heights(false), 1.0f));
  const glass::Texture mirrored_map(glass::height_to_normal_map(quad_heights(true), 1.0f));
  glass::Mesh mirrored = quad_pair(vec2(0, 1), vec2(1, 0), true);
  EXPECT_EQ(mirrored.vertices.size(), 6u);
  EXPECT_EQ(glass::generate_tangents(mirrored).split_vertices, 2u);
  glass::Mesh unmirrored = quad_pair(vec2(0, 1), vec2(0, 1), false);
  glass::generate_tangents(unmirrored);
  const glass::Camera front{.eye = vec3(0, 0, 2.6f), .target = vec3(0), .fov_y_degrees = 42};
  const glass::Lights symmetric{.ambient = vec3(0.05f),
                                .points = {{.position = vec3(0, 0.4f, 1.5f), .color = vec3(1)}},
                                .directionals = {{.direction = vec3(0, -0.3f, -1), .color = vec3(0.3f)}}};
  const auto draw = [&](const auto& shader_type, const glass::Mesh& mesh, const glass::Texture& t) {
    auto s = shader_type;
    s.view_projection = front.view_projection(1.0f);
    s.lights = &symmetric;
    s.material = kShiny;
    s.eye = front.eye;
    s.normal_map = data_sampler(t);
    s.normal_map.state.wrap_u = s.normal_map.state.wrap_v = glass::Wrap::clamp_to_edge;
    return render(mesh, s);
  };
  const auto mirror_image = [](const glass::RenderTarget& t) {
    glass::RenderTarget m(t.width(), t.height());
    for (int y = 0; y < t.height(); ++y)
      for (int x = 0; x < t.width(); ++x) m.color(x, y) = t.color(t.width() - 1 - x, y);
    return m;
  };
  const auto right_half = [](int x, int) { return x >= kSize / 2; };
  const auto check = [&](const auto& shader, const char* name) {
    const glass::RenderTarget pair = draw(shader, mirrored, map);
    const Difference symmetry = compare(pair, mirror_image(pair));
    const Difference right = compare(pair, draw(shader, unmirrored, mirrored_map), right_half);
    std::printf(" %s:\n", name);
    print("mirrored pair vs its mirror image", symmetry);
    print("mirrored right quad vs unmirrored quad, mirrored map", right);
    EXPECT_EQ(symmetry.both, kSize * kSize) << name;
    EXPECT_LE(symmetry.max, 1e-4f) << name;
    EXPECT_EQ(right.both, kSize * kSize / 2) << name;
    EXPECT_LE(right.max, 1e-4f) << name;
    // The negative control: the handedness forced to +1 breaks the symmetry.
    glass::Mesh ignored = mirrored;
    for (glass::MeshVertex& v : ignored.vertices) v.tangent.w = 1;
    const glass::RenderTarget wrong = draw(shader, ignored, map);
    const Difference broken = compare(wrong, mirror_image(wrong));
    print("the same with w forced to +1", broken);
    EXPECT_GT(broken.max, 0.05f) << name;
  };
  check(TangentSpaceNormalMapShader{}, "tangent space");
  check(WorldSpaceNormalMapShader{}, "world space");
}

// A map baked in the DirectX convention (green = −y) and decoded with convention = directx is
// the OpenGL map's image: tolerance max 1e-5 (0.5 ± g/2 rounds differently from 0.5 ∓ g/2).
// Decoded as OpenGL instead, the bumps light from the wrong side: over 0.1 off.
TEST(NormalMapping, DirectXMapDecodedAsDirectXGivesTheOpenGLImage) {
  const glass::Texture dx(glass::height_to_normal_map(
      bump_heights(), 1.0f, {.wrap = glass::Wrap::repeat, .convention = glass::NormalMapConvention::directx}));
  const auto check = [&](auto shader, const char* name) {
    shader.normal_map = data_sampler(bumpy_map());
    const glass::RenderTarget gl = render(fine_sphere(), shader);
    shader.normal_map = data_sampler(dx);
    const glass::RenderTarget misread = render(fine_sphere(), shader);
    shader.convention = glass::NormalMapConvention::directx;
    const Difference d = compare(render(fine_sphere(), shader), gl), wrong = compare(misread, gl);
    std::printf(" %s:\n", name);
    print("DirectX map, convention = directx, vs OpenGL map", d);
    print("DirectX map, convention = opengl, vs OpenGL map", wrong);
    EXPECT_EQ(d.only_one, 0);
    EXPECT_LE(d.max, 1e-5f) << name;
    EXPECT_GT(wrong.max, 0.1f) << name;
  };
  check(make<TangentSpaceNormalMapShader>(kLight), "tangent space");
  check(make<WorldSpaceNormalMapShader>(kLight), "world space");
}

// A texel that decodes to no direction, (0.5, 0.5, 0.5) → (0, 0, 0), falls back to (0, 0, 1),
// the geometric normal: the flat map's image, bit for bit. A map with NaN and infinite
// texels (filtered into their neighbours) still gives a finite image.
TEST(NormalMapping, ZeroTexelFallsBackToTheGeometricNormal) {
  const glass::Texture zero(glass::Image(4, 4, vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  glass::Image bad_image = glass::height_to_normal_map(bump_heights(), 1.0f);
  for (int x = 0; x < bad_image.width; x += 3) {
    bad_image.at(x, x % bad_image.height) = vec4(std::nanf(""));
    bad_image.at(x, (x + 7) % bad_image.height) = vec4(std::numeric_limits<float>::infinity());
    bad_image.at(x, (x + 13) % bad_image.height) = vec4(0.5f, 0.5f, 0.5f, 1.0f);
  }
  const glass::Texture bad(bad_image);
  const auto check = [&](auto shader, const char* name) {
    shader.normal_map = data_sampler(flat_map());
    const glass::RenderTarget flat = render(coarse_sphere(), shader);
    shader.normal_map = data_sampler(zero);
    const Difference d = compare(render(coarse_sphere(), shader), flat);
    EXPECT_EQ(d.only_one, 0) << name;
    EXPECT_EQ(d.max, 0.0f) << name;
    shader.normal_map = data_sampler(bad);
    EXPECT_TRUE(glass::testing::all_finite(render(coarse_sphere(), shader))) << name;
  };
  check(make<TangentSpaceNormalMapShader>(kLight), "tangent space");
  check(make<WorldSpaceNormalMapShader>(kLight), "world space");
}

// Tangent space carries each light in its own varying: up to 4 point and 4 directional lights,
// all of them lit (the flat map against Phong, to the tolerance of FlatMapReproducesPhong);
// one more is a glass::Error. World space takes any number.
TEST(NormalMapping, TangentSpaceLightsUpToItsLimit) {
  glass::Lights many{.ambient = vec3(0.03f), .points = {}, .directionals = {}};
  // All in front of the sphere, so each one lights some of what the camera sees.
  const vec3 positions[4] = {{-2, 2, 3}, {2.5f, 1, 2.5f}, {0, -2.5f, 3}, {1.5f, 2.5f, 1.5f}};
  const vec3 directions[4] = {{0.6f, -0.5f, -1}, {-0.7f, 0.2f, -1}, {0.1f, 0.8f, -1}, {-0.2f, -0.9f, -0.6f}};
  for (int i = 0; i < 4; ++i) {
    many.points.push_back({.position = positions[i], .color = vec3(0.3f, 0.25f, 0.2f) * float(i + 1) * 0.5f,
                           .linear = 0.1f, .quadratic = 0.05f});
    many.directionals.push_back({.direction = directions[i], .color = vec3(0.1f, 0.12f, 0.15f) * float(i + 1) * 0.5f});
  }
  const glass::RenderTarget phong = render(fine_sphere(), make<PhongShader>(many));
  const Difference t = compare(render(fine_sphere(), make<TangentSpaceNormalMapShader>(many, &flat_map())), phong);
  const Difference w = compare(render(fine_sphere(), make<WorldSpaceNormalMapShader>(many, &flat_map())), phong);
  print("4 point + 4 directional, tangent space vs Phong", t);
  print("4 point + 4 directional, world space vs Phong", w);
  EXPECT_LE(t.max, 0.002f);
  EXPECT_EQ(w.max, 0.0f);
  // Each light matters: drop any one and tangent space's image changes.
  for (std::size_t i = 0; i < 8; ++i) {
    glass::Lights fewer = many;
    if (i < 4) fewer.points.erase(fewer.points.begin() + std::ptrdiff_t(i));
    else fewer.directionals.erase(fewer.directionals.begin() + std::ptrdiff_t(i - 4));
    EXPECT_GT(compare(render(coarse_sphere(), make<TangentSpaceNormalMapShader>(fewer, &flat_map())),
                      render(coarse_sphere(), make<TangentSpaceNormalMapShader>(many, &flat_map()))).max, 0.01f)
        << "light " << i;
  }
  glass::Lights too_many = many;
  too_many.points.push_back({});
  EXPECT_THROW(render(coarse_sphere(), make<TangentSpaceNormalMapShader>(too_many)), glass::Error);
  too_many = many;
  too_many.directionals.push_back({});
  EXPECT_THROW(render(coarse_sphere(), make<TangentSpaceNormalMapShader>(too_many)), glass::Error);
  EXPECT_TRUE(glass::testing::all_finite(render(coarse_sphere(), make<WorldSpaceNormalMapShader>(too_many))));
}

// base_color multiplies the diffuse colour: a constant texture c is Phong with diffuse × c,
// bit for bit in world space. Both maps go through texture_grad with the fragment's uv
// derivatives: sampled with a mipmap filter, their mip chains get built (texture() would
// read level 0 only and never build one).
TEST(NormalMapping, BaseColourAndMipmappedSampling) {
  const vec4 c(0.5f, 1.0f, 0.25f, 1.0f);
  const glass::Texture constant(glass::Image(8, 8, c));
  glass::Material tinted = kShiny;
  tinted.diffuse *= vec3(c);
  auto world = make<WorldSpaceNormalMapShader>(kLight, &flat_map());
  world.base_color = data_sampler(constant);
  EXPECT_EQ(compare(render(coarse_sphere(), world), render(coarse_sphere(), make<PhongShader>(kLight, nullptr, tinted))).max,
            0.0f);
  auto tangent = make<TangentSpaceNormalMapShader>(kLight, &flat_map());
  tangent.base_color = data_sampler(constant);
  EXPECT_LE(compare(render(fine_sphere(), tangent), render(fine_sphere(), make<PhongShader>(kLight, nullptr, tinted))).max,
            0.002f);

  for (const bool tangent_space : {true, false}) {
    const glass::Texture normals(glass::height_to_normal_map(bump_heights(512, 256), 1.0f, {.wrap = glass::Wrap::repeat}));
    const glass::Texture colours(glass::Image(512, 256, c));
    const auto draw = [&](auto s) {
      s.normal_map = data_sampler(normals);
      s.base_color = data_sampler(colours);
      return render(fine_sphere(), s, 64);
    };
    EXPECT_TRUE(glass::testing::all_finite(tangent_space ? draw(make<TangentSpaceNormalMapShader>(kLight))
                                                         : draw(make<WorldSpaceNormalMapShader>(kLight))));
    EXPECT_TRUE(normals.mipmaps_built());
    EXPECT_TRUE(colours.mipmaps_built());
  }
}

// A mirroring model matrix (x → −x) flips cross(N, T): the shaders multiply the handedness by
// sign(det mat3(model)) so B stays along +v. The reference is the same quad pair with the
// mirror baked into its positions (winding reversed, tangents generated afresh, so its w is
// −1 where the original's is +1): the same clip positions, so the same pixels, and the same
// frame, so the same colours. Stated tolerance: max 1e-5 (rounding; measured 0). Front faces turn
// clockwise under the mirror, so nothing is culled here.
TEST(NormalMapping, MirroringModelMatrixKeepsTheBitangentAlongV) {
  const glass::Texture map(glass::height_to_normal_map(quad_heights(false), 1.0f));
  glass::Mesh mesh = quad_pair(vec2(0, 0.5f), vec2(0.5f, 1), true);
  glass::generate_tangents(mesh);
  glass::Mesh baked = mesh;
  for (glass::MeshVertex& v : baked.vertices) v.position.x = -v.position.x;
  for (std::size_t i = 0; i < baked.indices.size(); i += 3) std::swap(baked.indices[i + 1], baked.indices[i + 2]);
  glass::generate_tangents(baked);
  const mat4 mirror = glm::scale(mat4(1), vec3(-1, 1, 1));
  const glass::Camera front{.eye = vec3(0.3f, 0.2f, 2.6f), .target = vec3(0), .fov_y_degrees = 42};
  const auto draw = [&](auto s, const glass::Mesh& m, const mat4& model) {
    s.model = model;
    s.normals = glass::normal_matrix(model);
    s.view_projection = front.view_projection(1.0f);
    s.eye = front.eye;
    s.normal_map = data_sampler(map);
    glass::RenderTarget target(kSize, kSize);
    target.clear(kEmpty);
    glass::draw(target, m, s, {.cull = glass::Cull::none});
    return target;
  };
  const auto check = [&](const auto& shader, const char* name) {
    const Difference d = compare(draw(shader, mesh, mirror), draw(shader, baked, mat4(1)));
    std::printf(" %s:\n", name);
    print("mirrored by the model matrix vs mirror baked in", d);
    EXPECT_GT(d.both, kSize * kSize / 2) << name;
    EXPECT_EQ(d.only_one, 0) << name;
    EXPECT_LE(d.max, 1e-5f) << name;
    // The negative control: the other handedness (what ignoring the determinant gives) is far off.
    glass::Mesh flipped = baked;
    for (glass::MeshVertex& v : flipped.vertices) v.tangent.w = -v.tangent.w;
    const Difference wrong = compare(draw(shader, flipped, mat4(1)), draw(shader, baked, mat4(1)));
    print("the baked mirror with w negated", wrong);
    EXPECT_GT(wrong.max, 0.05f) << name;
  };
  check(make<TangentSpaceNormalMapShader>(kLight), "tangent space");
  check(make<WorldSpaceNormalMapShader>(kLight), "world space");
}

}  // namespace
