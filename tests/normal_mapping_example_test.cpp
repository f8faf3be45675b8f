// Lesson 6 end to end (examples/06_normal_mapping): the two golden sheets, and the lesson's
// claims measured: the light's motion, the grooves under grazing light, the handedness, the
// tangent frame's colours, the procedural textures' determinism, the Moon map's convention.

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "06_normal_mapping/normal_mapping.hpp"
#include "test_util.hpp"

namespace {

using normal_mapping::DebugColumn;
using normal_mapping::Object;
using normal_mapping::Surface;

const Surface& bricks() {
  static const Surface s = normal_mapping::bricks();
  return s;
}
const Surface& moon() {
  static const Surface s = normal_mapping::moon();
  return s;
}

float luminance(glm::vec4 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

TEST(NormalMappingExample, FramesSheetMatchesGoldenImage) {
  const glass::RenderTarget target = normal_mapping::render_frames(bricks(), moon(), 120);
  EXPECT_TRUE(glass::testing::matches_golden(target, "normal_mapping"));
  EXPECT_TRUE(glass::testing::all_finite(target));
}

TEST(NormalMappingExample, DebugSheetMatchesGoldenImage) {
  const glass::RenderTarget target = normal_mapping::render_debug(bricks(), moon(), 100);
  EXPECT_TRUE(glass::testing::matches_golden(target, "normal_mapping_debug"));
  EXPECT_TRUE(glass::testing::all_finite(target));
}

// --- The light moving ------------------------------------------------------------------------

glass::RenderTarget lit_wall(int frame, int size = 96) {
  glass::RenderTarget t(size, size);
  const glass::Lights lights = normal_mapping::point_light(normal_mapping::light_position(frame));
  normal_mapping::draw_lit(t, normal_mapping::wall(), bricks(), lights, t.rect());
  return t;
}

float mean_luminance(const glass::RenderTarget& t, int x0, int x1) {
  double sum = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = x0; x < x1; ++x) sum += luminance(t.color(x, y));
  return float(sum / (double(t.height()) * double(x1 - x0)));
}

TEST(NormalMappingExample, TheWallChangesAsTheLightMoves) {
  std::vector<glass::RenderTarget> frames;
  for (int k = 0; k < normal_mapping::kFrames; ++k) frames.push_back(lit_wall(k));
  for (int k = 0; k + 1 < normal_mapping::kFrames; ++k) {
    const glass::RenderTarget &a = frames[std::size_t(k)], &b = frames[std::size_t(k + 1)];
    double diff = 0;
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x) diff += std::abs(luminance(a.color(x, y)) - luminance(b.color(x, y)));
    diff /= double(a.width()) * double(a.height());
    RecordProperty("mean_abs_luminance_change_" + std::to_string(k + 1), std::to_string(diff));
    EXPECT_GT(diff, 0.01) << "frames " << k + 1 << " and " << k + 2 << " differ too little";
    EXPECT_TRUE(glass::testing::all_finite(a));
  }
  // The light starts on the left and ends on the right: so does the brighter half of the wall.
  const int w = frames[0].width();
  RecordProperty("frame_1_left_over_right", std::to_string(mean_luminance(frames.front(), 0, w / 2) /
                                                            mean_luminance(frames.front(), w / 2, w)));
  RecordProperty("frame_6_right_over_left", std::to_string(mean_luminance(frames.back(), w / 2, w) /
                                                            mean_luminance(frames.back(), 0, w / 2)));
  EXPECT_GT(mean_luminance(frames.front(), 0, w / 2), 1.2f * mean_luminance(frames.front(), w / 2, w));
  EXPECT_GT(mean_luminance(frames.back(), w / 2, w), 1.2f * mean_luminance(frames.back(), 0, w / 2));
}

// --- Grazing light on the grooves --------------------------------------------------------------

// The wall seen straight on through an orthographic camera that frames it exactly: at 256 × 256
// pixels, pixel (x, y)'s centre is texel (x, y)'s centre of the 256 × 256 brick maps.
Object wall_texel_for_texel() {
  Object o = normal_mapping::wall();
  o.camera = {.eye = glm::vec3(0, 0, 3), .orthographic = true, .ortho_height = 2.0f};
  return o;
}

// A sun grazing the wall from +x (or −x) at `elevation_degrees`, no ambient.
glass::Lights grazing(float side, float elevation_degrees) {
  const float e = glm::radians(elevation_degrees);
  return {.ambient = glm::vec3(0), .points = {},
          .directionals = {{.direction = -glm::vec3(side * std::cos(e), 0, std::sin(e)), .color = glm::vec3(1)}}};
}

struct Regions {
  double face = 0, towards = 0, away = 0, mortar = 0;  // mean luminance
};
// Classifies texels by the bricks' layout and map: faces (more than a bevel inside the brick),
// mortar (in the groove), and the bevels tilted by more than 30° towards +x or −x.
Regions measure(const glass::RenderTarget& t) {
  const normal_mapping::Bricks layout;
  const glass::Image map = glass::height_to_normal_map(normal_mapping::brick_height(layout),
                                                       normal_mapping::kBrickStrength, {.wrap = glass::Wrap::repeat});
  double sum[4] = {}, count[4] = {};
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x) {
      const float edge = normal_mapping::brick_cell(layout, x, y).edge;
      const glm::vec3 n = glass::decode_normal(map.at(x, y));
      const int region = edge > layout.bevel + 1 ? 0 : n.x > 0.5f ? 1 : n.x < -0.5f ? 2 : edge < 0 ? 3 : -1;
      if (region < 0) continue;
      sum[region] += luminance(t.color(x, y));
      ++count[region];
    }
  for (double c : count) EXPECT_GT(c, 500) << "a region has too few texels to measure";
  return {sum[0] / count[0], sum[1] / count[1], sum[2] / count[2], sum[3] / count[3]};
}

TEST(NormalMappingExample, UnderGrazingLightTheGroovesFacingAwayAreInShade) {
  // With a white albedo only the normals vary: light grazing at 15° from +x lights the
  // faces by sin 15° ≈ 0.26; a bevel tilted 45° towards it by cos 30° ≈ 0.87 (measured 0.90,
  // specular included); one tilted away not at all. From −x, the same texels swap roles.
  const Object o = wall_texel_for_texel();
  for (float side : {1.0f, -1.0f}) {
    glass::RenderTarget t(256, 256);
    normal_mapping::draw_lit(t, o, bricks(), grazing(side, 15), t.rect(), {.albedo = false});
    const Regions r = measure(t);
    const double lit = side > 0 ? r.towards : r.away, shaded = side > 0 ? r.away : r.towards;
    EXPECT_LT(shaded, 0.25 * r.face) << "side " << side;
    EXPECT_GT(lit, 2.0 * r.face) << "side " << side;
    EXPECT_NEAR(r.face, std::sin(glm::radians(15.0f)), 0.08) << "side " << side;
    // What normal mapping cannot do: the groove's floor is as flat as the faces, and nothing
    // casts a shadow into it, so it is lit as they are (measured: 0.257 against 0.260).
    EXPECT_NEAR(r.mortar, r.face, 0.1 * r.face) << "side " << side;
    EXPECT_TRUE(glass::testing::all_finite(t));
  }
}

// --- The tangent frame as colours --------------------------------------------------------------

glass::RenderTarget debug_view(const Object& o, glass::TangentFrameView view, int size = 128) {
  glass::RenderTarget t(size, size);
  normal_mapping::draw_debug(t, o, bricks(), view, t.rect());
  return t;
}

bool covered(const glass::RenderTarget& t, int x, int y) { return t.depth(x, y) < 1.0f; }

// Every covered pixel of `view` decodes to `expected` (to 1e-5: float rounding only, no 8-bit
// storage in between), for the pixels with x in [x0, x1).
void expect_direction(const glass::RenderTarget& t, glm::vec3 expected, int x0, int x1, const char* what) {
  int n = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = x0; x < x1; ++x) {
      if (!covered(t, x, y)) continue;
      ++n;
      const glm::vec3 d = glass::decode_debug_direction(t.color(x, y));
      ASSERT_LT(glm::length(d - expected), 1e-5f)
          << what << " at " << x << "," << y << ": " << d.x << " " << d.y << " " << d.z;
    }
  EXPECT_GT(n, (x1 - x0) * t.height() / 2) << what << ": too few covered pixels";
}

TEST(NormalMappingExample, OnAQuadWithUAlongXTheFrameIsTheAxes) {
  const Object wall = normal_mapping::wall();
  const int s = 128;
  expect_direction(debug_view(wall, glass::TangentFrameView::tangent, s), {1, 0, 0}, 0, s, "T");
  expect_direction(debug_view(wall, glass::TangentFrameView::bitangent, s), {0, 1, 0}, 0, s, "B");
  expect_direction(debug_view(wall, glass::TangentFrameView::normal, s), {0, 0, 1}, 0, s, "N");
  // The saved 8-bit file holds the normal-map bytes: +x is (255, 128, 128).
  const glass::RenderTarget t = debug_view(wall, glass::TangentFrameView::tangent, s);
  const glm::vec4 c = t.color(s / 2, s / 2);
  EXPECT_EQ(glass::encode_srgb8(c.r), 255);
  EXPECT_EQ(glass::encode_srgb8(c.g), 128);
  EXPECT_EQ(glass::encode_srgb8(c.b), 128);
}

TEST(NormalMappingExample, OnTheMirroredQuadTheTangentPointsTheOtherWay) {
  const Object quads = normal_mapping::mirrored_quads();
  const int s = 128, margin = 2;  // keep off the middle edge, where the two halves meet
  const glass::RenderTarget t = debug_view(quads, glass::TangentFrameView::tangent, s);
  expect_direction(t, {-1, 0, 0}, 0, s / 2 - margin, "T, left (mirrored) half");
  expect_direction(t, {1, 0, 0}, s / 2 + margin, s, "T, right half");
  expect_direction(debug_view(quads, glass::TangentFrameView::bitangent, s), {0, 1, 0}, 0, s, "B");
}

struct HandednessCount {
  int right_handed = 0, mirrored = 0, other = 0;
};
HandednessCount count_handedness(const Object& o) {
  const glass::RenderTarget t = debug_view(o, glass::TangentFrameView::handedness);
  const glass::TangentFrameDebugShader colours;
  HandednessCount n;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x) {
      if (!covered(t, x, y)) continue;
      const glm::vec4 c = t.color(x, y);
      (c == colours.right_handed ? n.right_handed : c == colours.mirrored ? n.mirrored : n.other)++;
    }
  return n;
}

TEST(NormalMappingExample, TheHandednessViewShowsBothColoursOnlyOnTheMirroredMesh) {
  const HandednessCount mirrored = count_handedness(normal_mapping::mirrored_quads());
  EXPECT_EQ(mirrored.other, 0);
  const int total = mirrored.right_handed + mirrored.mirrored;
  EXPECT_GT(mirrored.mirrored, total * 2 / 5);
  EXPECT_GT(mirrored.right_handed, total * 2 / 5);
  for (const Object& o : {normal_mapping::wall(), normal_mapping::moon_sphere()}) {
    const HandednessCount n = count_handedness(o);
    EXPECT_EQ(n.mirrored, 0);
    EXPECT_EQ(n.other, 0);
    EXPECT_GT(n.right_handed, 5000);
  }
  // generate_tangents split the two vertices of the middle edge: 6 became 8.
  EXPECT_EQ(normal_mapping::mirrored_quads().mesh.vertices.size(), 8u);
}

TEST(NormalMappingExample, IgnoringHandednessRelightsOnlyTheMirroredHalf) {
  // "lit, w ignored" differs from "lit, normal map" on the left (mirrored) quad, not on the right one.
  const Object quads = normal_mapping::mirrored_quads();
  const int s = 128;
  glass::RenderTarget right_way(s, s), w_ignored(s, s);
  const glm::vec3 light = normal_mapping::debug_light(0);
  normal_mapping::draw_debug_panel(right_way, quads, bricks(), DebugColumn::lit_mapped, light, right_way.rect());
  normal_mapping::draw_debug_panel(w_ignored, quads, bricks(), DebugColumn::lit_no_handedness, light, w_ignored.rect());
  double left = 0, right = 0;
  for (int y = 0; y < s; ++y)
    for (int x = 0; x < s; ++x) {
      const float d = std::abs(luminance(right_way.color(x, y)) - luminance(w_ignored.color(x, y)));
      (x < s / 2 ? left : right) += d;
    }
  EXPECT_EQ(right, 0.0);
  EXPECT_GT(left / (s * s / 2), 0.005);
}

// --- The procedural textures -------------------------------------------------------------------

bool same(const glass::Image& a, const glass::Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec4)) == 0;
}

TEST(NormalMappingExample, TheProceduralBricksAreDeterministic) {
  const normal_mapping::Bricks b;
  EXPECT_TRUE(same(normal_mapping::brick_height(b), normal_mapping::brick_height(b)));
  EXPECT_TRUE(same(normal_mapping::brick_albedo(b), normal_mapping::brick_albedo(b)));
  normal_mapping::Bricks other = b;
  other.seed += 1;
  const glass::Image h0 = normal_mapping::brick_height(b), h1 = normal_mapping::brick_height(other);
  int differ = 0;
  for (std::size_t i = 0; i < h0.pixels.size(); ++i) differ += h0.pixels[i] != h1.pixels[i];
  EXPECT_GT(differ, int(h0.pixels.size()) / 2) << "the seed drives the noise";
  // Heights: the layout's shape plus noise of at most ±noise/2 (±noise in the mortar).
  for (int y = 0; y < b.size; ++y)
    for (int x = 0; x < b.size; ++x) {
      const float edge = normal_mapping::brick_cell(b, x, y).edge, h = h0.at(x, y).r;
      const float base = edge <= 0 ? 0.0f : std::min(1.0f, edge / b.bevel), bound = edge <= 0 ? b.noise : b.noise / 2;
      ASSERT_LE(std::abs(h - base), bound) << x << "," << y;
    }
  // 4 bricks per row, 8 rows, a groove 4 texels wide (2 on each side of a brick's edge).
  int mortar = 0;
  for (int y = 0; y < b.size; ++y)
    for (int x = 0; x < b.size; ++x) mortar += normal_mapping::brick_cell(b, x, y).edge < 0;
  // Per 64 × 32 brick, (64 · 32 − 60 · 28) / (64 · 32) = 18% is groove.
  EXPECT_EQ(mortar, b.size * b.size * (64 * 32 - 60 * 28) / (64 * 32));
}

// --- The Moon's map: which green? ---------------------------------------------------------------

TEST(NormalMappingExample, CurlTellsTheGreenConvention) {
  // A map made from heights with the OpenGL convention: curl-free read as OpenGL.
  const glass::Image bricks_map = glass::height_to_normal_map(
      normal_mapping::brick_height(), normal_mapping::kBrickStrength, {.wrap = glass::Wrap::repeat});
  EXPECT_LT(normal_mapping::curl_ratio(bricks_map, glass::NormalMapConvention::opengl), 0.05);
  EXPECT_GT(normal_mapping::curl_ratio(bricks_map, glass::NormalMapConvention::directx), 0.5);
  // The Moon's (a real, undocumented map): OpenGL too, by a wide margin.
  const glass::Image moon_map =
      glass::load_image(normal_mapping::textures_dir() / "moon_normal_512.png", glass::ColorRole::data);
  const double gl = normal_mapping::curl_ratio(moon_map, glass::NormalMapConvention::opengl);
  const double dx = normal_mapping::curl_ratio(moon_map, glass::NormalMapConvention::directx);
  RecordProperty("curl_ratio_opengl", std::to_string(gl));
  RecordProperty("curl_ratio_directx", std::to_string(dx));
  EXPECT_LT(gl, 0.4);
  EXPECT_GT(dx, 4 * gl);
}

}  // namespace
