// rasterizer/texture/sampler and texture: the v convention, nearest and bilinear, wrap modes.
#include "test_util.hpp"

namespace {

using glass::vec2;
using glass::vec4;
using glass::Wrap;

// A 4x2 picture, rows top to bottom as in a file: the top row reads 0..3, the bottom 10..13
// (in the red channel), so texel (i, j) with j from the bottom is 10 + i for j = 0.
glass::Texture make_texture() {
  glass::Image picture(4, 2);
  for (int i = 0; i < 4; ++i) {
    picture.at(i, 0) = vec4(float(i), 0, 0, 1);
    picture.at(i, 1) = vec4(float(10 + i), 0, 0, 1);
  }
  return glass::Texture(picture);
}

float nearest(vec2 uv, Wrap w = Wrap::repeat) { return glass::sample_nearest(make_texture(), uv, w, w).r; }
float bilinear(vec2 uv, Wrap w = Wrap::repeat) { return glass::sample_bilinear(make_texture(), uv, w, w).r; }

// Texel centre (i + 0.5) / 4, (j + 0.5) / 2.
vec2 centre(int i, int j) { return {(float(i) + 0.5f) / 4.0f, (float(j) + 0.5f) / 2.0f}; }

TEST(Texture, VZeroIsTheBottomOfThePicture) {
  const glass::Texture t = make_texture();
  EXPECT_EQ(t.texel(0, 0).r, 10.0f);  // bottom-left of the picture
  EXPECT_EQ(t.texel(3, 1).r, 3.0f);   // top-right
}

TEST(SampleNearest, TexelCentresAndEdgesGiveThatTexel) {
  for (Wrap w : {Wrap::repeat, Wrap::clamp_to_edge}) {
    EXPECT_EQ(nearest(centre(0, 0), w), 10.0f);
    EXPECT_EQ(nearest(centre(2, 1), w), 2.0f);
    EXPECT_EQ(nearest({0.25f, 0.0f}, w), 11.0f);  // the left edge of texel 1 belongs to it
    EXPECT_EQ(nearest({0.0f, 0.5f}, w), 0.0f);    // lower-left corner of the top-left texel
  }
}

TEST(SampleNearest, RepeatWrapsNegativeAndLargeCoordinates) {
  EXPECT_EQ(nearest({-0.875f, 0.25f}), 10.0f);     // ≡ u = 0.125
  EXPECT_EQ(nearest({-0.125f, 0.25f}), 13.0f);     // ≡ u = 0.875
  EXPECT_EQ(nearest({1.0f, 0.25f}), 10.0f);        // u = 1 is u = 0 again
  EXPECT_EQ(nearest({1e6f + 0.625f, 0.25f}), 12.0f);
  EXPECT_EQ(nearest({0.625f, -1e6f + 0.75f}), 2.0f);
}

TEST(SampleNearest, ClampToEdgeHoldsTheBorderTexels) {
  EXPECT_EQ(nearest({-5.0f, 0.25f}, Wrap::clamp_to_edge), 10.0f);
  EXPECT_EQ(nearest({1.0f, 0.25f}, Wrap::clamp_to_edge), 13.0f);
  EXPECT_EQ(nearest({1e30f, 1e30f}, Wrap::clamp_to_edge), 3.0f);
}

TEST(SampleBilinear, TexelCentresAreExact) {
  for (Wrap w : {Wrap::repeat, Wrap::clamp_to_edge})
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i) EXPECT_EQ(bilinear(centre(i, j), w), make_texture().texel(i, j).r) << i << "," << j;
}

TEST(SampleBilinear, BetweenCentresIsTheWeightedAverage) {
  EXPECT_EQ(bilinear({0.25f, 0.25f}), 10.5f);             // halfway between texels 0 and 1 of the bottom row
  EXPECT_EQ(bilinear({0.3125f, 0.25f}), 10.75f);          // a quarter texel on
  EXPECT_EQ(bilinear({0.125f, 0.5f}), (10.0f + 0.0f) / 2);  // halfway between the rows
}

TEST(SampleBilinear, RepeatBlendsAcrossTheSeam) {
  EXPECT_EQ(bilinear({0.0f, 0.25f}), (13.0f + 10.0f) / 2);    // left edge: last and first column
  EXPECT_EQ(bilinear({-1.0f, 0.25f}), (13.0f + 10.0f) / 2);
  EXPECT_NEAR(bilinear({1e6f + 0.25f, 0.25f}), 10.5f, 1e-2f);  // u's fraction keeps ~1/16 texel of precision here
}

TEST(SampleBilinear, ClampToEdgeDoesNotBlendAcrossTheSeam) {
  EXPECT_EQ(bilinear({0.0f, 0.25f}, Wrap::clamp_to_edge), 10.0f);
  EXPECT_EQ(bilinear({1.0f, 0.25f}, Wrap::clamp_to_edge), 13.0f);
  EXPECT_EQ(bilinear({-7.0f, 1e9f}, Wrap::clamp_to_edge), 0.0f);
}

TEST(Sample, NonFiniteCoordinatesGiveAFiniteTexel) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  for (Wrap w : {Wrap::repeat, Wrap::clamp_to_edge})
    for (vec2 uv : {vec2(nan, 0.25f), vec2(inf, -inf), vec2(nan, nan)}) {
      EXPECT_TRUE(std::isfinite(nearest(uv, w)));
      EXPECT_TRUE(std::isfinite(bilinear(uv, w)));
    }
}

TEST(Sample, TextureUsesTheMagnificationFilter) {
  const glass::Texture t = make_texture();
  glass::Sampler2D s{&t, {}};
  EXPECT_EQ(glass::texture2D(s, {0.25f, 0.25f}).r, 10.5f);  // default: linear
  s.state.mag_filter = glass::Filter::nearest;
  EXPECT_EQ(glass::texture(s, {0.25f, 0.25f}).r, 11.0f);
}

}  // namespace
