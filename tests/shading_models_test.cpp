// Lesson 4 end to end: the golden sheet, and the lesson's claims measured on the panels.
#include <algorithm>
#include <vector>

#include "04_shading_models/shading_models.hpp"
#include "test_util.hpp"

namespace {

using shading_models::Model;

TEST(ShadingModels, MatchesGoldenImage) {
  const glass::RenderTarget target = shading_models::render();
  EXPECT_TRUE(glass::testing::matches_golden(target, "shading_models"));
  EXPECT_TRUE(glass::testing::all_finite(target));
}

glass::RenderTarget panel(std::size_t object, Model m, glass::DrawStats* stats = nullptr) {
  glass::RenderTarget t(160, 160);
  const glass::DrawStats s = shading_models::draw_panel(t, shading_models::objects()[object], m, t.rect());
  if (stats) *stats = s;
  return t;
}

float brightest(const glass::RenderTarget& t) {
  float b = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x) b = std::max(b, t.color(x, y).g);
  return b;
}

TEST(ShadingModels, GouraudMissesTheSpheresHighlightThatPhongCatches) {
  // The red sphere's green channel: diffuse 0.18 at most, the white highlight up to 0.7 more.
  const float phong = brightest(panel(0, Model::phong)), gouraud = brightest(panel(0, Model::gouraud));
  EXPECT_GT(phong, 0.6f);
  EXPECT_LT(gouraud, phong - 0.2f) << "on 16x8 facets the vertices straddle the highlight";
}

TEST(ShadingModels, FlatShadingHasOneColourPerTriangle) {
  // At most as many distinct colours as triangles drawn (plus the background).
  glass::DrawStats stats;
  const glass::RenderTarget t = panel(0, Model::flat, &stats);
  std::vector<glm::vec4> colours;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x < t.width(); ++x)
      if (std::find(colours.begin(), colours.end(), t.color(x, y)) == colours.end()) colours.push_back(t.color(x, y));
  EXPECT_LE(colours.size(), stats.triangles_rasterized + 1);
  EXPECT_GT(colours.size(), 20u);
  // Gouraud and Phong vary smoothly: far more colours.
  const glass::RenderTarget g = panel(0, Model::gouraud);
  std::size_t distinct = 0;
  std::vector<glm::vec4> seen;
  for (int y = 0; y < g.height() && distinct <= 1000; y += 1)
    for (int x = 0; x < g.width() && distinct <= 1000; ++x)
      if (std::find(seen.begin(), seen.end(), g.color(x, y)) == seen.end()) seen.push_back(g.color(x, y)), ++distinct;
  EXPECT_GT(distinct, 1000u);
}

TEST(ShadingModels, AllModelsCoverTheSamePixels) {
  for (std::size_t o = 0; o < 2; ++o) {
    const glass::RenderTarget f = panel(o, Model::flat), g = panel(o, Model::gouraud), p = panel(o, Model::phong);
    for (int y = 0; y < f.height(); ++y)
      for (int x = 0; x < f.width(); ++x) {
        ASSERT_EQ(f.depth(x, y), p.depth(x, y)) << "object " << o << " at " << x << "," << y;
        ASSERT_EQ(g.depth(x, y), p.depth(x, y)) << "object " << o << " at " << x << "," << y;
      }
    EXPECT_TRUE(glass::testing::all_finite(f) && glass::testing::all_finite(g) && glass::testing::all_finite(p));
  }
}

}  // namespace
