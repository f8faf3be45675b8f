// Lesson 5 end to end: the golden four-panel sheet, and each panel's switches doing what
// the lecture's shader says, checked on the render.
#include <cstring>

#include "05_lit_texture/lit_texture.hpp"
#include "test_util.hpp"

namespace {

const glass::Texture& cat() {
  static const glass::Texture texture = glass::load_texture(GLASS_IMAGES_DIR "/textures/chelsea_256.png");
  return texture;
}

TEST(LitTexture, MatchesGoldenImage) {
  const glass::RenderTarget target = lit_texture::render(cat());
  EXPECT_TRUE(glass::testing::matches_golden(target, "lit_texture"));
  EXPECT_TRUE(glass::testing::all_finite(target));
}

// One panel alone, 200x150, into its own target.
glass::RenderTarget panel(bool lighting, bool textures, glass::DrawStats* stats = nullptr) {
  glass::RenderTarget t(200, 150);
  const glass::DrawStats s = lit_texture::draw_scene(t, cat(), lighting, textures, t.rect());
  if (stats) *stats = s;
  return t;
}

// The shader is written once over the lane type: each panel drawn one pixel at a time and 8 at a
// time (ShadingPath::wide) is the same image, bit for bit (tests/wide_fragment_test.cpp's
// counts show the wide instantiation running).
TEST(LitTexture, TheShaderWrittenOnceDrawsTheSameBitsOnBothPaths) {
  for (const lit_texture::Panel& p : lit_texture::kPanels) {
    glass::RenderTarget scalar(200, 150), wide(200, 150);
    lit_texture::draw_scene(scalar, cat(), p.use_lighting, p.use_textures, scalar.rect(), glass::ShadingPath::scalar);
    lit_texture::draw_scene(wide, cat(), p.use_lighting, p.use_textures, wide.rect(), glass::ShadingPath::wide);
    EXPECT_EQ(std::memcmp(&scalar.color(0, 0), &wide.color(0, 0), sizeof(glm::vec4) * 200 * 150), 0) << p.label;
  }
  static_assert(glass::has_wide_fragment<glass::LitTextureShader>);
}

TEST(LitTexture, WithoutEitherSwitchTheCubeIsWhite) {
  glass::DrawStats stats;
  const glass::RenderTarget t = panel(false, false, &stats);
  EXPECT_EQ(stats.triangles_rasterized, 6u);  // three faces seen, three culled
  int white = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x)
      if (t.color(x, y) == glm::vec4(1)) ++white;
      else ASSERT_EQ(t.color(x, y), glm::vec4(0.02f, 0.02f, 0.03f, 1.0f)) << x << "," << y;
  EXPECT_GT(white, 200 * 150 / 5);
}

TEST(LitTexture, LitTexturedIsTheTextureTimesTheWeighting) {
  // With lighting alone the colour is the weighting (on white); with textures alone the
  // texel; with both, their product, pixel for pixel.
  const glass::RenderTarget weighting = panel(true, false), texel = panel(false, true), both = panel(true, true);
  int checked = 0;
  for (int y = 0; y < both.height(); ++y)
    for (int x = 0; x < both.width(); ++x) {
      if (both.depth(x, y) == 1.0f) continue;  // background
      const glm::vec4 expected = glm::vec4(glm::vec3(texel.color(x, y)) * glm::vec3(weighting.color(x, y)), 1.0f);
      for (int k = 0; k < 4; ++k) ASSERT_NEAR(both.color(x, y)[k], expected[k], 1e-6f) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 200 * 150 / 5);
  // The lit weighting lies in [ambient, ambient + point colour] = [0.2, 1.0].
  for (int y = 0; y < weighting.height(); ++y)
    for (int x = 0; x < weighting.width(); ++x)
      if (weighting.depth(x, y) < 1.0f) {
        ASSERT_GE(weighting.color(x, y).g, 0.2f - 1e-6f);
        ASSERT_LE(weighting.color(x, y).g, 1.0f + 1e-6f);
      }
}

}  // namespace
