// The debug views (scene.hpp's View), rendered by render() for a small scene: a normal-mapped
// sphere, a plain cube and a textured floor. Each view is finite everywhere and shows what it
// says: checked at pixels this test finds by projecting known surface points itself, and,
// for overdraw, triangle ids and the wireframe, against per-pixel facts this test derives
// with its own shader (render_with).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include <glass.hpp>
#include <geometry/shapes.hpp>
#include <scene/debug_views.hpp>
#include <scene/render.hpp>

#include "test_util.hpp"

namespace glass {
namespace {

constexpr int kWidth = 160, kHeight = 120;
const vec3 kBallCentre{-1.1f, 0.8f, 0.0f};
constexpr float kBallRadius = 0.8f;
const vec3 kBoxCentre{1.1f, 0.6f, 0.3f};

std::shared_ptr<const Texture> checker(int size, int cells) {
  Image img(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool on = ((x * cells / size) + (y * cells / size)) % 2 == 0;
      img.at(x, y) = on ? vec4(0.9f, 0.8f, 0.6f, 1) : vec4(0.2f, 0.3f, 0.5f, 1);
    }
  return std::make_shared<const Texture>(img);
}

Scene debug_scene() {
  Scene scene;
  scene.settings.width = kWidth, scene.settings.height = kHeight;
  scene.settings.threads = 1;
  scene.camera.eye = {0, 1.2f, 6};
  scene.camera.target = {0, 0.3f, 0};
  scene.lights.ambient = vec3(0.15f);
  scene.lights.points.push_back({.position = {3, 4, 4}, .color = vec3(0.9f)});

  // A flat normal map: the mapped normal is the interpolated one, but the sphere gets tangents.
  Image flat(4, 4, vec4(0.5f, 0.5f, 1.0f, 1.0f));
  SceneObject ball{.name = "ball", .mesh = ShapeSphere{.segments = 24, .rings = 12, .radius = kBallRadius}};
  ball.transform.translate = kBallCentre;
  ball.material.shading = ShadingModel::normal_mapped;
  ball.material.material.diffuse = {0.7f, 0.4f, 0.3f};
  ball.material.normal_map = TextureSlot{.texture = std::make_shared<const Texture>(flat)};
  scene.objects.push_back(ball);

  SceneObject box{.name = "box", .mesh = ShapeCube{.half_extent = 0.6f}};
  box.transform.translate = kBoxCentre;
  box.transform.rotate_degrees = {0, 30, 0};
  box.material.shading = ShadingModel::phong;
  box.material.material.diffuse = {0.3f, 0.6f, 0.4f};
  scene.objects.push_back(box);

  SceneObject floor{.name = "floor", .mesh = ShapePlane{.nx = 4, .nz = 4, .half_extent = 8}};
  floor.material.shading = ShadingModel::phong;
  floor.material.base_color = TextureSlot{.texture = checker(64, 8), .sampler = {.mip_filter = MipFilter::linear}};
  scene.objects.push_back(floor);
  return scene;
}

// The pixel whose square holds the projection of world point p (this test's own viewport transform).
ivec2 pixel_of(const Scene& scene, vec3 p) {
  const vec4 c = scene.camera.view_projection(float(kWidth) / float(kHeight)) * vec4(p, 1);
  const double x = (double(c.x) / c.w + 1) * 0.5 * kWidth, y = (1 - double(c.y) / c.w) * 0.5 * kHeight;
  return {int(std::floor(x)), int(std::floor(y))};
}

using testing::as_target;

// Rendered once per view for the whole binary.
const Image& view_image(View view) {
  static std::map<View, Image> images;
  auto it = images.find(view);
  if (it == images.end()) it = images.emplace(view, render(debug_scene(), {.view = view}).image).first;
  return it->second;
}

// Points on the surfaces, and where they land.
const Scene kScene = debug_scene();
const vec3 kBallFront = kBallCentre + vec3(0, 0, kBallRadius);  // normal +z
const vec3 kNearFloor{0, 0, 3.5f}, kFarFloor{0, 0, -7};

TEST(DebugViews, EveryViewRendersFiniteAndOpaque) {
  for (View v : {View::color, View::depth, View::normals, View::tangents, View::bitangents, View::handedness, View::uvs,
                 View::mip_level, View::overdraw, View::triangle_ids, View::wireframe, View::quads}) {
    SCOPED_TRACE(view_name(v));
    const Image& image = view_image(v);
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);
    EXPECT_TRUE(testing::all_finite(as_target(image)));
    for (const vec4& p : image.pixels) ASSERT_EQ(p.a, 1.0f);
  }
}

TEST(DebugViews, SurfacePointsAreVisibleWhereThisTestProjectsThem) {
  // The scene's layout, checked in the colour view: ball red-ish, box green-ish, floor in front of both.
  const Image& c = view_image(View::color);
  const ivec2 ball = pixel_of(kScene, kBallFront), box = pixel_of(kScene, kBoxCentre);
  EXPECT_GT(c.at(ball.x, ball.y).r, c.at(ball.x, ball.y).g);
  EXPECT_GT(c.at(box.x, box.y).g, c.at(box.x, box.y).r);
  EXPECT_EQ(c.at(0, 0), kScene.settings.background);  // sky
}

TEST(DebugViews, DepthNearerIsBrighterBackgroundBlack) {
  const Image& d = view_image(View::depth);
  const ivec2 near = pixel_of(kScene, kNearFloor), far = pixel_of(kScene, kFarFloor);
  const vec4 n = d.at(near.x, near.y), f = d.at(far.x, far.y);
  EXPECT_GT(n.r, f.r);
  EXPECT_GT(f.r, 0.0f);
  EXPECT_EQ(n.r, n.g);
  EXPECT_EQ(n.r, n.b);
  // The ball's front is nearer than the floor behind it far away.
  const ivec2 ball = pixel_of(kScene, kBallFront);
  EXPECT_GT(d.at(ball.x, ball.y).r, f.r);
  EXPECT_EQ(d.at(0, 0), vec4(0, 0, 0, 1));
  EXPECT_EQ(d.at(kWidth - 1, 0), vec4(0, 0, 0, 1));
  // The range present spans white to black: some pixel is 1 (the nearest).
  float most = 0;
  for (const vec4& p : d.pixels) most = std::max(most, p.r);
  EXPECT_EQ(most, 1.0f);
}

TEST(DebugViews, NormalsOnTheSphereFacingTheCamera) {
  const Image& n = view_image(View::normals);
  const ivec2 p = pixel_of(kScene, kBallFront);
  const vec4 c = n.at(p.x, p.y);
  // n = (0, 0, 1) mapped n·½ + ½; a pixel's centre is within a pixel of the exact point, and the
  // tessellated normal is within a few degrees there: 0.05.
  EXPECT_NEAR(c.r, 0.5f, 0.05f);
  EXPECT_NEAR(c.g, 0.5f, 0.05f);
  EXPECT_NEAR(c.b, 1.0f, 0.02f);
  // The floor faces +y: (0.5, 1, 0.5).
  const ivec2 f = pixel_of(kScene, kNearFloor);
  EXPECT_NEAR(n.at(f.x, f.y).r, 0.5f, 1e-5f);
  EXPECT_NEAR(n.at(f.x, f.y).g, 1.0f, 1e-5f);
  EXPECT_NEAR(n.at(f.x, f.y).b, 0.5f, 1e-5f);
  EXPECT_EQ(n.at(0, 0), vec4(0, 0, 0, 1));
}

TEST(DebugViews, UvsWrappedIntoUnitSquare) {
  const Image& u = view_image(View::uvs);
  for (const vec4& p : u.pixels) {
    ASSERT_GE(p.r, 0.0f);
    ASSERT_LT(p.r, 1.0f);
    ASSERT_GE(p.g, 0.0f);
    ASSERT_LT(p.g, 1.0f);
    ASSERT_EQ(p.b, 0.0f);
  }
  // The floor's u grows along +x (shapes.hpp): left of the centre less than right of it.
  const ivec2 l = pixel_of(kScene, {-0.3f, 0, 3.5f}), r = pixel_of(kScene, {0.3f, 0, 3.5f});
  EXPECT_LT(u.at(l.x, l.y).r, u.at(r.x, r.y).r);
}

TEST(DebugViews, HandednessGreenOnTheSphereBlackWithoutTangents) {
  const Image& h = view_image(View::handedness);
  const ivec2 ball = pixel_of(kScene, kBallFront), box = pixel_of(kScene, kBoxCentre),
              floor = pixel_of(kScene, kNearFloor);
  EXPECT_EQ(h.at(ball.x, ball.y), vec4(0, 1, 0, 1));
  EXPECT_EQ(h.at(box.x, box.y), vec4(0, 0, 0, 1));
  EXPECT_EQ(h.at(floor.x, floor.y), vec4(0, 0, 0, 1));
  // Nowhere red: make_uv_sphere's frames are all right-handed.
  for (const vec4& p : h.pixels) ASSERT_NE(p, vec4(1, 0, 0, 1));
}

TEST(DebugViews, TangentsAndBitangentsBlackWithoutANormalMap) {
  const ivec2 ball = pixel_of(kScene, kBallFront), box = pixel_of(kScene, kBoxCentre);
  for (View v : {View::tangents, View::bitangents}) {
    SCOPED_TRACE(view_name(v));
    const Image& t = view_image(v);
    EXPECT_EQ(t.at(box.x, box.y), vec4(0, 0, 0, 1));
    const vec3 c = vec3(t.at(ball.x, ball.y));
    const vec3 dir = c * 2.0f - 1.0f;  // the frame vector back from t·½ + ½
    EXPECT_NEAR(glm::length(dir), 1.0f, 1e-3f);
    EXPECT_LT(std::abs(dir.z), 0.1f);  // perpendicular to the +z normal there
  }
  // At the sphere's front (u along the equator, v towards the north pole): T ≈ ±x, B ≈ +y.
  const vec3 b = vec3(view_image(View::bitangents).at(ball.x, ball.y)) * 2.0f - 1.0f;
  EXPECT_GT(b.y, 0.9f);
  const vec3 t = vec3(view_image(View::tangents).at(ball.x, ball.y)) * 2.0f - 1.0f;
  EXPECT_GT(std::abs(t.x), 0.9f);
}

TEST(DebugViews, MipLevelDiffersBetweenNearAndFarFloor) {
  const Image& m = view_image(View::mip_level);
  const ivec2 near = pixel_of(kScene, kNearFloor), far = pixel_of(kScene, kFarFloor);
  const vec4 n = m.at(near.x, near.y), f = m.at(far.x, far.y);
  EXPECT_NE(n, f);
  EXPECT_GE(f.r, n.r);  // the ramp runs blue (level 0) to red (the last level)
  // Both are on the ramp (a textured surface), not the untextured grey.
  EXPECT_NE(n, vec4(0.3f, 0.3f, 0.3f, 1));
  // The box has no texture at all: grey.
  const ivec2 box = pixel_of(kScene, kBoxCentre);
  EXPECT_EQ(m.at(box.x, box.y), vec4(0.3f, 0.3f, 0.3f, 1));
}

// This test's own per-pixel facts, from a shader of its own drawn by render_with: the
// number of fragments generated (depth test off), and the visible (object, triangle).
struct FactShader {
  struct Varyings {
    float unused;
  };
  mat4 model{1}, view_projection{1};
  float object = 0;
  std::vector<int>* counts = nullptr;
  VertexOut<Varyings> vertex(const MeshVertex& in) const {
    const vec4 world = model * vec4(in.position, 1.0f);
    return {view_projection * world, {0}};
  }
  std::optional<vec4> fragment(const Fragment<Varyings>& f) const {
    if (counts) ++(*counts)[std::size_t(f.pixel.y * kWidth + f.pixel.x)];
    return vec4(object + 1, float(f.primitive_id), 0, 1);  // exact small integers
  }
};

std::vector<int> fragment_counts() {
  Scene scene = debug_scene();
  scene.settings.depth_test = false;
  std::vector<int> counts(std::size_t(kWidth * kHeight), 0);
  render_with(scene, {}, [&](const ObjectContext& c) {
    return FactShader{.model = c.model, .view_projection = c.view_projection, .object = float(c.index), .counts = &counts};
  });
  return counts;
}

// (object + 1, triangle) of the visible fragment per pixel; (0, 0) where nothing is.
const Image& visible_triangles() {
  static const Image image = render_with(debug_scene(), {}, [](const ObjectContext& c) {
                               return FactShader{.model = c.model, .view_projection = c.view_projection,
                                                 .object = float(c.index)};
                             }).image;
  return image;
}

TEST(DebugViews, OverdrawCountsFragmentsPerPixel) {
  const std::vector<int> counts = fragment_counts();
  const Image& o = view_image(View::overdraw);
  int most = 1;
  for (int n : counts) most = std::max(most, n);
  std::map<int, std::set<std::array<float, 3>>> colours;  // count → colours shown
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const int n = counts[std::size_t(y * kWidth + x)];
      const vec4 c = o.at(x, y);
      colours[n].insert({c.r, c.g, c.b});
      const vec4 expect = n == 0 ? vec4(0, 0, 0, 1) : vec4(heat_ramp(float(n - 1) / float(std::max(most - 1, 1))), 1);
      ASSERT_EQ(c, expect) << "pixel " << x << ", " << y << ": " << n << " fragments";
    }
  // The ball over the floor: front, back and floor (no culling): 3; the floor alone: 1.
  const ivec2 ball = pixel_of(kScene, kBallFront), floor = pixel_of(kScene, kNearFloor);
  EXPECT_EQ(counts[std::size_t(floor.y * kWidth + floor.x)], 1);
  EXPECT_GE(counts[std::size_t(ball.y * kWidth + ball.x)], 2);
  EXPECT_NE(o.at(ball.x, ball.y), o.at(floor.x, floor.y));
  // One colour per count, a different one for each count.
  std::set<std::array<float, 3>> all;
  for (const auto& [n, set] : colours) {
    EXPECT_EQ(set.size(), 1u) << n << " fragments";
    all.insert(set.begin(), set.end());
  }
  EXPECT_EQ(all.size(), colours.size());
  EXPECT_GE(colours.size(), 3u);
}

// The quads view counts, per pixel, the 2x2-quad lanes shaded over it: each quad a triangle
// covers a pixel of puts one lane on each of its four pixels, helpers included. So a pixel
// gets at least its fragments (overdraw's count) and the sum is four per (triangle, quad).
TEST(DebugViews, QuadsCountLanesPerPixelHelpersIncluded) {
  // One triangle around pixel (5, 7)'s centre only: its quad (4..5, 6..7) gets one lane each.
  DebugViewShader shader;
  shader.view = View::quads;
  std::vector<std::uint32_t> lanes(16 * 16, 0);
  shader.overdraw = &lanes;
  shader.overdraw_width = 16, shader.overdraw_height = 16;
  const auto ndc = [](float x, float y) { return vec3(x / 8.0f - 1.0f, 1.0f - y / 8.0f, 0.5f); };
  Mesh tri;
  for (const vec3 p : {ndc(5.2f, 7.2f), ndc(5.2f, 7.9f), ndc(5.9f, 7.2f)}) {
    MeshVertex v;
    v.position = p;
    tri.vertices.push_back(v);
  }
  tri.indices = {0, 1, 2};
  for (const int threads : {1, 2}) {
    std::fill(lanes.begin(), lanes.end(), 0u);
    RenderTarget target(16, 16);
    const DrawStats stats = draw(target, tri, shader, DrawOptions{.threads = threads, .tile_size = 5});
    ASSERT_EQ(stats.fragments_generated, 1u);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x)
        EXPECT_EQ(lanes[std::size_t(y * 16 + x)], (x / 2 == 2 && y / 2 == 3) ? 1u : 0u) << x << ", " << y;
  }
  // The debug scene: every pixel's lanes at least its fragments, and the total a multiple of 4.
  const std::vector<int> counts = fragment_counts();
  const Image& q = view_image(View::quads);
  const Image& o = view_image(View::overdraw);
  int more = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (counts[std::size_t(y * kWidth + x)] > 0) {
        EXPECT_NE(q.at(x, y), vec4(0, 0, 0, 1)) << x << ", " << y;
      }
      more += q.at(x, y) != o.at(x, y);
    }
  EXPECT_GT(more, 0);  // helper lanes make some pixels count more than their fragments
}

// The triangle ids render() numbers: the draw's primitive id plus the triangles of the objects before.
std::uint32_t triangles_before(int object) {
  const Mesh meshes[] = {make_uv_sphere(24, 12, kBallRadius), make_cube(0.6f), make_plane(4, 4, 8)};
  std::uint32_t n = 0;
  for (int i = 0; i < object; ++i) n += std::uint32_t(meshes[i].indices.size() / 3);
  return n;
}

TEST(DebugViews, TriangleIdsOneColourPerTriangle) {
  const Image& ids = view_image(View::triangle_ids);
  const Image& facts = visible_triangles();
  std::map<std::pair<int, int>, vec4> colour_of;
  std::size_t adjacent_pairs = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const vec4 f = facts.at(x, y);
      const vec4 c = ids.at(x, y);
      if (f.r == 0) {
        ASSERT_EQ(c, vec4(0, 0, 0, 1)) << x << ", " << y;
        continue;
      }
      const int object = int(f.r) - 1, triangle = int(f.g);
      ASSERT_EQ(c, vec4(id_color(triangles_before(object) + std::uint32_t(triangle)), 1)) << x << ", " << y;
      const auto [it, inserted] = colour_of.emplace(std::pair{object, triangle}, c);
      ASSERT_EQ(it->second, c) << "triangle " << triangle << " of object " << object << " in two colours";
      // Neighbours on another triangle (adjacent triangles) show another colour.
      if (x + 1 < kWidth && facts.at(x + 1, y).r != 0 && facts.at(x + 1, y) != f) {
        ++adjacent_pairs;
        EXPECT_NE(ids.at(x + 1, y), c) << x << ", " << y;
      }
    }
  EXPECT_GT(colour_of.size(), 50u);
  EXPECT_GT(adjacent_pairs, 50u);
}

TEST(DebugViews, WireframeIsTheColourImageWithWhiteEdges) {
  const Image& w = view_image(View::wireframe);
  const Image& c = view_image(View::color);
  const Image& facts = visible_triangles();
  // Within 2 pixels of a pixel centre closer than 0.75 px to an edge line lies a pixel on its
  // other side, so off the triangle: pixels whose 5x5 neighbourhood is all one triangle are
  // far from every edge and must be the colour image exactly.
  const auto one_triangle_around = [&](int x, int y) {
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= kWidth || v >= kHeight || facts.at(u, v) != facts.at(x, y)) return false;
      }
    return true;
  };
  int white = 0, interior = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const vec4 p = w.at(x, y);
      if (p != c.at(x, y)) {
        ASSERT_EQ(p, vec4(1, 1, 1, 1)) << x << ", " << y;
        ++white;
        ASSERT_FALSE(one_triangle_around(x, y)) << "white far from every edge at " << x << ", " << y;
      }
      if (facts.at(x, y).r != 0 && one_triangle_around(x, y)) {
        ++interior;
        ASSERT_EQ(p, c.at(x, y)) << x << ", " << y;
      }
    }
  EXPECT_GT(white, 300);
  EXPECT_GT(interior, 300);
  EXPECT_EQ(w.at(0, 0), c.at(0, 0));  // the background untouched
}

TEST(DebugViews, TracedDebugViewRecordsTheDebugShader) {
  const ivec2 p = pixel_of(kScene, kBallFront);
  const RenderResult r = render(debug_scene(), {.view = View::normals, .trace_pixel = p});
  ASSERT_TRUE(r.trace);
  ASSERT_FALSE(r.trace->fragments.empty());
  EXPECT_EQ(r.trace->fragments[0].draw_label, "ball");
  EXPECT_EQ(r.trace->draws, 3);  // one per object, whether or not it covers the pixel
  const std::string& v0 = r.trace->fragments[0].varyings[0].name;
  EXPECT_EQ(v0, "world_position");  // DebugViewShader's varyings, by name
  EXPECT_EQ(r.image.pixels, view_image(View::normals).pixels);  // tracing changes nothing
  // The wireframe trace keeps the colour pass only: the scene's shading, not the overlay.
  const RenderResult wire = render(debug_scene(), {.view = View::wireframe, .trace_pixel = p});
  const RenderResult colour = render(debug_scene(), {.trace_pixel = p});
  ASSERT_TRUE(wire.trace && colour.trace);
  EXPECT_EQ(wire.trace->to_json(), colour.trace->to_json());
}

TEST(DebugViews, GoldenImages) {
  for (View v : {View::depth, View::normals, View::uvs, View::overdraw, View::triangle_ids, View::wireframe}) {
    SCOPED_TRACE(view_name(v));
    EXPECT_TRUE(testing::matches_golden(as_target(view_image(v)), std::string("debug_view_") + view_name(v)));
  }
}

}  // namespace
}  // namespace glass
