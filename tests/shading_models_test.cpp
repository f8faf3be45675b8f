// Lesson 4 end to end: the golden sheet, and the lesson's claims measured on the panels.
#include <algorithm>
#include <cmath>
#include <cstdio>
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
    const glass::RenderTarget n = panel(o, Model::normal_mapped);
    for (int y = 0; y < f.height(); ++y)
      for (int x = 0; x < f.width(); ++x) {
        ASSERT_EQ(f.depth(x, y), p.depth(x, y)) << "object " << o << " at " << x << "," << y;
        ASSERT_EQ(g.depth(x, y), p.depth(x, y)) << "object " << o << " at " << x << "," << y;
        ASSERT_EQ(n.depth(x, y), p.depth(x, y)) << "object " << o << " at " << x << "," << y;
      }
    EXPECT_TRUE(glass::testing::all_finite(f) && glass::testing::all_finite(g) && glass::testing::all_finite(p) &&
                glass::testing::all_finite(n));
  }
}

// The normal-mapped panel: Phong's silhouette (AllModelsCoverTheSamePixels), different
// colours inside it, and detail finer than the facets. Detail is measured as the mean
// |Δ luminance| between horizontally adjacent pixels both inside the silhouette, at 160 px.
// Phong's shading varies smoothly: 0.0044 a pixel on the sphere, 0.011 on the torus (steeper
// at its inner rim); the dimples' rims and shadowed sides change faster: 0.0175 and 0.0315.
// Asserted: over 3 times Phong's on the sphere, over 2 times on the torus, and at least half
// of the covered pixels more than 0.004 (about one 8-bit step at sRGB mid-grey) from Phong (measured
// 80% and 78%).
float luminance(glm::vec4 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
bool inside(const glass::RenderTarget& t, int x, int y) { return t.depth(x, y) < 1.0f; }

float mean_gradient(const glass::RenderTarget& t) {
  double sum = 0;
  int n = 0;
  for (int y = 0; y < t.height(); ++y)
    for (int x = 0; x + 1 < t.width(); ++x)
      if (inside(t, x, y) && inside(t, x + 1, y)) sum += std::abs(luminance(t.color(x + 1, y)) - luminance(t.color(x, y))), ++n;
  return n ? float(sum / n) : 0.0f;
}

TEST(ShadingModels, NormalMappingAddsDetailInsidePhongsSilhouette) {
  // generate_tangents split no vertex (no mirrored uvs): the other columns draw the same meshes.
  EXPECT_EQ(shading_models::objects()[0].mesh.vertices.size(), glass::make_uv_sphere(16, 8).vertices.size());
  EXPECT_EQ(shading_models::objects()[1].mesh.vertices.size(), glass::make_torus(0.75f, 0.38f, 32, 12).vertices.size());
  for (std::size_t o = 0; o < 2; ++o) {
    const glass::RenderTarget p = panel(o, Model::phong), n = panel(o, Model::normal_mapped);
    int covered = 0, different = 0;
    for (int y = 0; y < p.height(); ++y)
      for (int x = 0; x < p.width(); ++x) {
        if (!inside(p, x, y)) continue;
        ++covered;
        const glm::vec4 d = glm::abs(n.color(x, y) - p.color(x, y));
        if (std::max({d.r, d.g, d.b}) > 0.004f) ++different;
      }
    const float detail_phong = mean_gradient(p), detail_mapped = mean_gradient(n);
    std::printf("object %zu: %d of %d covered pixels differ from Phong; mean |d luminance| Phong %.4f, mapped %.4f\n", o,
                different, covered, detail_phong, detail_mapped);
    EXPECT_GT(covered, 4000);
    EXPECT_GT(different, covered / 2) << "object " << o;
    EXPECT_GT(detail_mapped, (o == 0 ? 3.0f : 2.0f) * detail_phong) << "object " << o;
  }
}

}  // namespace
