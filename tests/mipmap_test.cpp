// rasterizer/texture/mipmap and the chain in texture: how many levels, their sizes (GL 4.6,
// equation 8.24: floor(size / 2), at least 1), their contents (the exact area-weighted box
// filter of mipmap.hpp, computed here by hand), filtering in linear colour, and when the
// chain is built.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "test_util.hpp"

namespace {

using glass::MipLevel;
using glass::vec4;

MipLevel make_level(int width, int height, const std::vector<float>& red) {
  MipLevel level;
  level.width = width, level.height = height;
  for (float r : red) level.texels.push_back(vec4(r, -r, 2 * r, 1));
  return level;
}

// Random texels, multiples of 1/256 in [0, 1] when `dyadic` (sums of four and their
// quarter are then exact in float), else any float in [0, 1).
MipLevel random_level(int width, int height, unsigned seed, bool dyadic = false) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> k(0, 256);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  MipLevel level;
  level.width = width, level.height = height;
  for (int n = 0; n < width * height; ++n) {
    const auto value = [&] { return dyadic ? float(k(rng)) / 256 : unit(rng); };
    vec4 texel(0);  // drawn one call at a time, last first (GCC's order), so a seed names the same texels under GCC and clang
    for (int c = 3; c >= 0; --c) texel[c] = value();
    level.texels.push_back(texel);
  }
  return level;
}

glass::Image image_of(const MipLevel& level) {  // texel row j is picture row height − 1 − j
  glass::Image picture(level.width, level.height);
  for (int j = 0; j < level.height; ++j)
    for (int i = 0; i < level.width; ++i) picture.at(i, level.height - 1 - j) = level.texel(i, j);
  return picture;
}

glm::dvec4 mean(const MipLevel& level) {
  glm::dvec4 sum(0);
  for (const vec4& t : level.texels) sum += glm::dvec4(t);
  return sum / double(level.texels.size());
}

std::string size_of(const MipLevel& level) { return std::to_string(level.width) + "x" + std::to_string(level.height); }

TEST(MipLevelCount, CountsLevelsDownToOneByOne) {
  EXPECT_EQ(glass::mip_level_count(1, 1), 1);
  EXPECT_EQ(glass::mip_level_count(4, 4), 3);     // 4, 2, 1
  EXPECT_EQ(glass::mip_level_count(5, 3), 3);     // 5x3, 2x1, 1x1
  EXPECT_EQ(glass::mip_level_count(256, 1), 9);   // 256 … 1
  EXPECT_EQ(glass::mip_level_count(1, 7), 3);     // 7, 3, 1
  EXPECT_EQ(glass::mip_level_count(2, 1), 2);
  EXPECT_EQ(glass::mip_level_count(3, 3), 2);
  EXPECT_EQ(glass::mip_level_count(1024, 768), 11);
  EXPECT_EQ(glass::mip_level_count(1023, 1), 10);  // floor(log2(1023)) + 1
}

TEST(MipChain, NextSizeIsHalfRoundedDownAtLeastOne) {
  EXPECT_EQ(glass::next_mip_size(1), 1);
  EXPECT_EQ(glass::next_mip_size(2), 1);
  EXPECT_EQ(glass::next_mip_size(3), 1);
  EXPECT_EQ(glass::next_mip_size(5), 2);
  EXPECT_EQ(glass::next_mip_size(7), 3);
  EXPECT_EQ(glass::next_mip_size(256), 128);
}

TEST(MipChain, LevelSizesForPowerOfTwoAndOddSizes) {
  const std::pair<std::pair<int, int>, std::vector<std::string>> chains[] = {
      {{8, 4}, {"8x4", "4x2", "2x1", "1x1"}},
      {{4, 4}, {"4x4", "2x2", "1x1"}},
      {{5, 3}, {"5x3", "2x1", "1x1"}},
      {{7, 1}, {"7x1", "3x1", "1x1"}},
      {{1, 7}, {"1x7", "1x3", "1x1"}},
      {{256, 1}, {"256x1", "128x1", "64x1", "32x1", "16x1", "8x1", "4x1", "2x1", "1x1"}},
      {{1, 1}, {"1x1"}},
  };
  for (const auto& [size, names] : chains) {
    const glass::Texture t(image_of(random_level(size.first, size.second, 1)));
    ASSERT_EQ(t.level_count(), int(names.size())) << size.first << "x" << size.second;
    for (int n = 0; n < t.level_count(); ++n) EXPECT_EQ(size_of(t.level(n)), names[std::size_t(n)]) << "level " << n;
  }
}

TEST(Mipmap, FourByFourToTwoByTwoIsTheExactAverageOfEachBlock) {
  const MipLevel source = random_level(4, 4, 2, true);
  const MipLevel next = glass::downsample(source);
  ASSERT_EQ(size_of(next), "2x2");
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const vec4 want = (source.texel(2 * i, 2 * j) + source.texel(2 * i + 1, 2 * j) + source.texel(2 * i, 2 * j + 1) +
                         source.texel(2 * i + 1, 2 * j + 1)) * 0.25f;  // exact: multiples of 1/1024
      EXPECT_EQ(next.texel(i, j), want) << i << "," << j;
    }
}

// 5 texels to 2: destination texel 0 covers source [0, 2.5), texel 1 covers [2.5, 5), so
// they weigh (1, 1, ½) and (½, 1, 1), divided by 2.5. 3 rows to 1: all three equally, ⅓.
TEST(Mipmap, FiveByThreeWeighsPartlyCoveredTexelsByTheCoveredPart) {
  // One texel at 1, the rest 0: the destination reads that texel's weight.
  const auto impulse = [](int i, int j) {
    std::vector<float> red(15, 0.0f);
    red[std::size_t(j * 5 + i)] = 1;
    return glass::downsample(make_level(5, 3, red));
  };
  const double third = 1.0 / 3;
  const double weights[2][5] = {{1 / 2.5, 1 / 2.5, 0.5 / 2.5, 0, 0}, {0, 0, 0.5 / 2.5, 1 / 2.5, 1 / 2.5}};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i) {
      const MipLevel next = impulse(i, j);
      ASSERT_EQ(size_of(next), "2x1");
      for (int d = 0; d < 2; ++d)
        EXPECT_NEAR(next.texel(d, 0).r, weights[d][i] * third, 1e-7) << "source " << i << "," << j << " → " << d;
    }
  EXPECT_NEAR(impulse(2, 1).texel(0, 0).r, 1.0 / 15, 1e-7);  // ½ / 2.5 · ⅓, by hand
  EXPECT_NEAR(impulse(0, 0).texel(0, 0).r, 2.0 / 15, 1e-7);  // 1 / 2.5 · ⅓

  // Random texels, all channels: the same weights, summed in double.
  const MipLevel source = random_level(5, 3, 3);
  const MipLevel next = glass::downsample(source);
  for (int d = 0; d < 2; ++d) {
    glm::dvec4 want(0);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 5; ++i) want += glm::dvec4(source.texel(i, j)) * (weights[d][i] * third);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(next.texel(d, 0)[c], want[c], 1e-6) << "texel " << d << " channel " << c;
  }
}

// A level one texel wide keeps that width: only the long axis shrinks. 1x8 → 1x4 averages
// pairs; 1x7 → 1x3 spreads 7/3 source texels over each: weights (3, 3, 1)/7, (2, 3, 2)/7,
// (1, 3, 3)/7.
TEST(Mipmap, OneTexelWideLevelsShrinkOnlyAlongTheLongAxis) {
  const MipLevel tall = make_level(1, 8, {1, 3, 5, 7, 2, 4, 6, 8});
  const MipLevel tall_next = glass::downsample(tall);
  ASSERT_EQ(size_of(tall_next), "1x4");
  const float pairs[4] = {2, 6, 3, 7};
  for (int j = 0; j < 4; ++j) EXPECT_EQ(tall_next.texel(0, j).r, pairs[j]) << j;

  const MipLevel wide_next = glass::downsample(make_level(8, 1, {1, 3, 5, 7, 2, 4, 6, 8}));
  ASSERT_EQ(size_of(wide_next), "4x1");
  for (int i = 0; i < 4; ++i) EXPECT_EQ(wide_next.texel(i, 0).r, pairs[i]) << i;

  const std::vector<float> seven = {7, 14, 21, 28, 35, 42, 49};
  const MipLevel seven_next = glass::downsample(make_level(1, 7, seven));
  ASSERT_EQ(size_of(seven_next), "1x3");
  const double w[3][7] = {{3, 3, 1, 0, 0, 0, 0}, {0, 0, 2, 3, 2, 0, 0}, {0, 0, 0, 0, 1, 3, 3}};
  for (int d = 0; d < 3; ++d) {
    double want = 0;
    for (int s = 0; s < 7; ++s) want += w[d][s] / 7 * seven[std::size_t(s)];
    EXPECT_NEAR(seven_next.texel(0, d).r, want, 1e-5) << d;
  }
  EXPECT_NEAR(seven_next.texel(0, 0).r, 12.0f, 1e-5);  // (3·7 + 3·14 + 21) / 7, by hand
}

// Each destination texel's weights sum to 1, for every size: a constant stays that constant,
// at every level of the chain, odd sizes included.
TEST(Mipmap, AConstantTextureStaysConstantAtEverySize) {
  const vec4 c(0.3f, 0.7f, 0.1f, 0.9f);
  for (int w = 1; w <= 33; ++w)
    for (int h = 1; h <= 33; h += (w % 2 == 0 ? 1 : 4)) {
      MipLevel level;
      level.width = w, level.height = h;
      level.texels.assign(std::size_t(w * h), c);
      for (int n = 1; n < glass::mip_level_count(w, h); ++n) {
        level = glass::downsample(level);
        for (const vec4& t : level.texels)
          for (int k = 0; k < 4; ++k) ASSERT_FLOAT_EQ(t[k], c[k]) << w << "x" << h << " level " << n;
      }
    }
}

// The box filter preserves the mean of the texture at every level: exactly the mean of each
// 2x2 block for power-of-two sizes, and (the area weights sum to the source texel's area)
// for odd sizes too. To float rounding.
TEST(Mipmap, BoxFilteringPreservesTheMean) {
  for (auto [w, h] : {std::pair{32, 16}, {64, 64}, {5, 3}, {13, 9}, {7, 1}, {1, 31}}) {
    MipLevel level = random_level(w, h, unsigned(w * 100 + h));
    const glm::dvec4 m = mean(level);
    for (int n = 1; n < glass::mip_level_count(w, h); ++n) {
      level = glass::downsample(level);
      const glm::dvec4 mn = mean(level);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(mn[k], m[k], 1e-6) << w << "x" << h << " level " << n << " channel " << k;
    }
    EXPECT_EQ(size_of(level), "1x1");
  }
}

// Filtering is of linear colour: black and white average to linear ½ (which displays as
// sRGB 188), not to the sRGB midpoint 128 (linear 0.216).
TEST(MipColour, FilteringHappensInLinearColour) {
  glass::Image picture(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) picture.at(x, y) = (x + y) % 2 ? vec4(1, 1, 1, 1) : vec4(0, 0, 0, 1);
  const glass::Texture t(picture);
  for (const vec4& texel : t.level(1).texels) EXPECT_EQ(texel, vec4(0.5f, 0.5f, 0.5f, 1));
  EXPECT_EQ(t.level(2).texel(0, 0), vec4(0.5f, 0.5f, 0.5f, 1));
  EXPECT_EQ(glass::encode_srgb8(t.level(1).texel(0, 0).r), 188);

  // The same checkerboard through an 8-bit sRGB file: decoded at load, then filtered.
  const std::filesystem::path png = glass::testing::output_dir() / "mipmap_checkerboard.png";
  glass::save_image(png, picture);
  const glass::Texture loaded = glass::load_texture(png);
  EXPECT_EQ(loaded.texel(0, 0), vec4(1, 1, 1, 1));  // picture (0, 3), bottom-left: white
  for (const vec4& texel : loaded.level(1).texels) EXPECT_EQ(texel, vec4(0.5f, 0.5f, 0.5f, 1));
}

TEST(TextureMipmaps, BuiltOnlyWhenALevelAboveZeroIsRequested) {
  const glass::Texture t(image_of(random_level(16, 8, 4)));
  EXPECT_FALSE(t.mipmaps_built());
  EXPECT_EQ(size_of(t.level(0)), "16x8");
  glass::Sampler2D sampler{&t, {}};
  glass::texture(sampler, {0.3f, 0.4f});  // level 0, magnification: no mipmaps needed
  EXPECT_FALSE(t.mipmaps_built());
  EXPECT_EQ(size_of(t.level(1)), "8x4");
  EXPECT_TRUE(t.mipmaps_built());
}

TEST(TextureMipmaps, MipFilterNoneNeverBuildsThem) {
  const glass::Texture t(image_of(random_level(16, 8, 5)));
  for (int aniso : {1, 16}) {
    glass::Sampler2D sampler{&t, {}};
    sampler.state.mip_filter = glass::MipFilter::none;
    sampler.state.max_anisotropy = aniso;
    // Heavy minification, isotropic and anisotropic, and an explicit λ.
    EXPECT_TRUE(std::isfinite(glass::texture_grad(sampler, {0.3f, 0.4f}, {2.0f, 0}, {0, 2.0f}).r));
    EXPECT_TRUE(std::isfinite(glass::texture_grad(sampler, {0.3f, 0.4f}, {2.0f, 0}, {0, 0.01f}).r));
    EXPECT_TRUE(std::isfinite(glass::texture_lod(sampler, {0.3f, 0.4f}, 3.0f).r));
  }
  EXPECT_FALSE(t.mipmaps_built());
  glass::Sampler2D trilinear{&t, {}};
  trilinear.state.mip_filter = glass::MipFilter::linear;
  glass::texture_grad(trilinear, {0.3f, 0.4f}, {2.0f, 0}, {0, 2.0f});
  EXPECT_TRUE(t.mipmaps_built());
}

TEST(TextureMipmaps, LevelPastTheEndIsTheOneByOneLevel) {
  const glass::Texture t(image_of(random_level(16, 8, 6)));
  const MipLevel& last = t.level(t.level_count() - 1);
  EXPECT_EQ(size_of(last), "1x1");
  EXPECT_EQ(&t.level(t.level_count()), &last);
  EXPECT_EQ(&t.level(1000), &last);
  EXPECT_EQ(&t.level(-3), &t.level(0));  // and before the start, the base
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(last.texel(0, 0)[k], mean(t.level(0))[k], 1e-6);
}

// Copies share the chain; the first requests, from several threads at once, build it once.
TEST(TextureMipmaps, ConcurrentFirstRequestsAndCopiesShareOneChain) {
  const glass::Texture t(image_of(random_level(64, 32, 7)));
  const glass::Texture copy = t;
  std::vector<const MipLevel*> seen(8, nullptr);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < seen.size(); ++k)
    threads.emplace_back([&, k] { seen[k] = &(k % 2 ? copy : t).level(3); });
  for (std::thread& thread : threads) thread.join();
  for (const MipLevel* level : seen) EXPECT_EQ(level, seen[0]);
  EXPECT_TRUE(t.mipmaps_built());
  EXPECT_TRUE(copy.mipmaps_built());
  EXPECT_EQ(size_of(*seen[0]), "8x4");
  EXPECT_EQ(&t.level(0), &copy.level(0));
}

}  // namespace
