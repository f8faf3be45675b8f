// Lesson 3: the golden contact sheet, and the four filters ranked by their distance from
// a supersampled reference.
//
// The metric: RMSE in linear RGB (the three channels of every pixel in the rows whose
// centres lie below the horizon) between a filter's 256x192 render and the reference,
// the same view with 16x16 samples per pixel (bilinear from level 0), box-averaged.
#include <cmath>
#include <iostream>

#include "03_texture_filtering/texture_filtering.hpp"
#include "test_util.hpp"

namespace {

const glass::Texture& checker() {
  static const glass::Texture texture = texture_filtering::make_checkerboard();
  return texture;
}

double rmse_below_horizon(const glass::Image& a, const glass::Image& b) {
  const int first = int(std::ceil(texture_filtering::horizon_y(a.height) - 0.5f));
  double sum = 0;
  for (int y = first; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) sum += std::pow(double(a.at(x, y)[c]) - double(b.at(x, y)[c]), 2);
  return std::sqrt(sum / (3.0 * a.width * (a.height - first)));
}

TEST(TextureFiltering, MatchesGoldenImage) {
  const glass::Image sheet = texture_filtering::render_sheet(checker());
  glass::RenderTarget target(sheet.width, sheet.height, {.depth = false});
  for (int y = 0; y < sheet.height; ++y)
    for (int x = 0; x < sheet.width; ++x) target.color(x, y) = sheet.at(x, y);
  EXPECT_TRUE(glass::testing::matches_golden(target, "texture_filtering"));
  EXPECT_TRUE(glass::testing::all_finite(target));
}

TEST(TextureFiltering, HorizonRowIsWhereTheGroundEnds) {
  const glass::RenderTarget panel = texture_filtering::render_panel(checker(), {}, 256, 192);
  const int horizon = int(texture_filtering::horizon_y(192));
  for (int x = 0; x < 256; ++x) {
    EXPECT_EQ(panel.color(x, horizon - 2), texture_filtering::kSky) << "sky above, column " << x;
    EXPECT_NE(panel.color(x, horizon + 2), texture_filtering::kSky) << "ground below, column " << x;
  }
}

TEST(TextureFiltering, EachBetterFilterIsCloserToTheReference) {
  const int w = 256, h = 192;
  const glass::Image reference = texture_filtering::render_reference(checker(), w, h, 16);
  double error[4];
  const auto filterings = texture_filtering::filterings();
  for (std::size_t i = 0; i < 4; ++i) {
    error[i] = rmse_below_horizon(texture_filtering::render_panel(checker(), filterings[i].state, w, h).image(), reference);
    std::cout << "RMSE " << filterings[i].label << ": " << error[i] << "\n";
    RecordProperty("rmse_" + std::to_string(i), std::to_string(error[i]));
  }
  EXPECT_GT(error[0], error[1]) << "nearest vs bilinear";
  EXPECT_GT(error[1], error[2]) << "bilinear vs trilinear";
  EXPECT_GT(error[2], error[3]) << "trilinear vs anisotropic 16x";
}

}  // namespace
