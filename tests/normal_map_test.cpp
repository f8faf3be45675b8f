// rasterizer/shading/normal_map: decoding (exact texels, the DirectX green flip,
// renormalisation, the zero-length and non-finite fallbacks), and height_to_normal_map
// (flat maps, ramps along +u and +v with their magnitudes, borders, strength 0), then the
// round trip through Texture, a sampler, and an EXR file loaded as data.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <shading/normal_map.hpp>

#include "test_util.hpp"

namespace {

using glass::Image;
using glass::NormalMapConvention;
using glass::vec3;
using glass::vec4;

constexpr float kTol = 1e-6f;

void expect_eq(vec3 a, vec3 b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}

void expect_near(vec3 a, vec3 b, float tol = kTol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(DecodeNormal, FlatTexelIsExactlyZZeroOne) {
  expect_eq(glass::decode_normal(vec4(0.5f, 0.5f, 1.0f, 1.0f)), vec3(0, 0, 1));
  expect_eq(glass::decode_normal(vec4(0.5f, 0.5f, 1.0f, 1.0f), NormalMapConvention::directx), vec3(0, 0, 1));
}

TEST(DecodeNormal, AxisTexelsDecodeToAxes) {
  expect_eq(glass::decode_normal(vec4(1.0f, 0.5f, 0.5f, 1)), vec3(1, 0, 0));
  expect_eq(glass::decode_normal(vec4(0.0f, 0.5f, 0.5f, 1)), vec3(-1, 0, 0));
  expect_eq(glass::decode_normal(vec4(0.5f, 1.0f, 0.5f, 1)), vec3(0, 1, 0));
  expect_eq(glass::decode_normal(vec4(0.5f, 0.0f, 0.5f, 1)), vec3(0, -1, 0));
  expect_eq(glass::decode_normal(vec4(0.5f, 0.5f, 0.0f, 1)), vec3(0, 0, -1));
}

TEST(DecodeNormal, KnownTiltedTexels) {
  // (0.6, 0, 0.8) and (0, −0.6, 0.8) are unit: rgb = n/2 + 1/2.
  expect_near(glass::decode_normal(vec4(0.8f, 0.5f, 0.9f, 1)), vec3(0.6f, 0, 0.8f));
  expect_near(glass::decode_normal(vec4(0.5f, 0.2f, 0.9f, 1)), vec3(0, -0.6f, 0.8f));
}

TEST(DecodeNormal, DirectXFlipsGreenOnly) {
  expect_eq(glass::decode_normal(vec4(0.5f, 1.0f, 0.5f, 1), NormalMapConvention::directx), vec3(0, -1, 0));
  expect_near(glass::decode_normal(vec4(0.5f, 0.2f, 0.9f, 1), NormalMapConvention::directx), vec3(0, 0.6f, 0.8f));
  expect_near(glass::decode_normal(vec4(0.8f, 0.5f, 0.9f, 1), NormalMapConvention::directx), vec3(0.6f, 0, 0.8f));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int k = 0; k < 100; ++k) {
    vec4 t(1);  // drawn one call at a time, last first (GCC's order), so a seed names the same texels under GCC and clang
    for (int c = 2; c >= 0; --c) t[c] = unit(rng);
    const vec3 gl = glass::decode_normal(t), dx = glass::decode_normal(t, NormalMapConvention::directx);
    EXPECT_EQ(dx.x, gl.x);
    EXPECT_EQ(dx.y, -gl.y);
    EXPECT_EQ(dx.z, gl.z);
  }
}

TEST(DecodeNormal, ShortTexelsAreRenormalised) {
  expect_eq(glass::decode_normal(vec4(0.75f, 0.5f, 0.5f, 1)), vec3(1, 0, 0));  // (0.5, 0, 0)
  expect_eq(glass::decode_normal(vec4(0.5f, 0.5f, 0.75f, 1)), vec3(0, 0, 1));
  // The bilinear average of (1, 0, 0) and (0, 0, 1) texels: (0.5, 0, 0.5) before renormalising.
  const float r = 1.0f / std::sqrt(2.0f);
  expect_near(glass::decode_normal(vec4(0.75f, 0.5f, 0.75f, 1)), vec3(r, 0, r));
  // Just above the threshold still has a direction: (0.05, 0, 0).
  expect_near(glass::decode_normal(vec4(0.525f, 0.5f, 0.5f, 1)), vec3(1, 0, 0));
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int k = 0; k < 1000; ++k) {
    vec4 t(1);
    for (int c = 2; c >= 0; --c) t[c] = unit(rng);  // last first, as above
    const vec3 n = glass::decode_normal(t);
    EXPECT_NEAR(glm::length(n), 1.0f, kTol);
  }
}

TEST(DecodeNormal, ZeroLengthTexelGivesTheFallback) {
  expect_eq(glass::decode_normal(vec4(0.5f, 0.5f, 0.5f, 1)), vec3(0, 0, 1));
  const vec3 fallback(0, 1, 0);
  expect_eq(glass::decode_normal(vec4(0.5f, 0.5f, 0.5f, 1), NormalMapConvention::opengl, fallback), fallback);
  // 8-bit storage's nearest "zero", (128, 128, 128)/255, and its neighbours.
  for (float c : {127.0f / 255, 128.0f / 255})
    expect_eq(glass::decode_normal(vec4(c, c, c, 1), NormalMapConvention::directx, fallback), fallback);
  expect_eq(glass::decode_normal(vec4(0.505f, 0.5f, 0.5f, 1), NormalMapConvention::opengl, fallback), fallback);
}

TEST(DecodeNormal, NonFiniteTexelsGiveTheFallback) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  const vec3 fallback(0, 1, 0);
  for (float bad : {nan, inf, -inf, 3e38f})  // 3e38 × 2 overflows to infinity
    for (int c = 0; c < 3; ++c) {
      vec4 t(0.5f, 0.5f, 1.0f, 1.0f);
      t[c] = bad;
      for (auto conv : {NormalMapConvention::opengl, NormalMapConvention::directx}) {
        expect_eq(glass::decode_normal(t, conv, fallback), fallback);
        const vec3 d = glass::decode_normal(t, conv);
        EXPECT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z)) << c;
      }
    }
  // Alpha is not part of the normal.
  expect_eq(glass::decode_normal(vec4(0.5f, 0.5f, 1.0f, nan), NormalMapConvention::opengl, fallback), vec3(0, 0, 1));
}

TEST(EncodeNormal, RoundTripsThroughDecode) {
  std::mt19937 rng(3);
  std::normal_distribution<float> g;
  for (int k = 0; k < 1000; ++k) {
    vec3 r(0);
    for (int c = 2; c >= 0; --c) r[c] = g(rng);  // last first, as above
    const vec3 n = glm::normalize(r);
    for (auto conv : {NormalMapConvention::opengl, NormalMapConvention::directx})
      expect_near(glass::decode_normal(glass::encode_normal(n, conv), conv), n);
  }
  const vec4 dx = glass::encode_normal(vec3(0, 1, 0), NormalMapConvention::directx);
  EXPECT_EQ(dx.g, 0.0f);  // DirectX stores +v as dark green
}

// ---------------------------------------------------------------------------------------
// height_to_normal_map

// A w×h height map, rows top to bottom, height f(x, row) in red; green and blue hold noise
// that must be ignored.
template <class F>
Image heights(int w, int h, F f) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.at(x, y) = vec4(f(x, y), 0.3f * float(x), -7.0f * float(y), 0.25f);
  return image;
}

void expect_flat(const Image& map) {
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const vec4 p = map.at(x, y);
      EXPECT_EQ(p, vec4(0.5f, 0.5f, 1.0f, 1.0f)) << x << "," << y << ": " << p.r << " " << p.g << " " << p.b << " " << p.a;
    }
}

vec3 tilt(float sx, float sy) { return glm::normalize(vec3(sx, sy, 1)); }

TEST(HeightToNormalMap, FlatHeightsGiveAFlatMap) {
  const Image flat = heights(5, 4, [](int, int) { return 0.37f; });
  for (auto wrap : {glass::Wrap::clamp_to_edge, glass::Wrap::repeat, glass::Wrap::mirrored_repeat}) {
    const Image map = glass::height_to_normal_map(flat, 3.0f, {.wrap = wrap});
    ASSERT_EQ(map.width, 5);
    ASSERT_EQ(map.height, 4);
    expect_flat(map);
  }
  expect_flat(glass::height_to_normal_map(flat, 3.0f, {.convention = NormalMapConvention::directx}));
}

TEST(HeightToNormalMap, StrengthZeroIsFlat) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  const Image noise = heights(7, 6, [&](int, int) { return u(rng); });
  expect_flat(glass::height_to_normal_map(noise, 0.0f));
  expect_flat(glass::height_to_normal_map(noise, 0.0f, {.wrap = glass::Wrap::repeat}));
}

TEST(HeightToNormalMap, RampTowardsPlusUTiltsTowardsMinusU) {
  const float k = 0.1f, strength = 4.0f;  // slope k per texel; strength·k = 0.4
  const Image map = glass::height_to_normal_map(heights(6, 3, [&](int x, int) { return k * float(x); }), strength);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 6; ++x) {
      const vec3 n = glass::decode_normal(map.at(x, y));
      EXPECT_LT(n.x, 0.0f);
      EXPECT_EQ(n.y, 0.0f);
      // Interior: central difference k; the clamped edge columns see half of it.
      const float slope = (x == 0 || x == 5) ? k / 2 : k;
      expect_near(n, tilt(-strength * slope, 0), 1e-5f);
      EXPECT_EQ(map.at(x, y).a, 1.0f);
    }
  EXPECT_NEAR(glass::decode_normal(map.at(2, 1)).x, -0.4f / std::sqrt(1.16f), 1e-5f);
}

TEST(HeightToNormalMap, RampTowardsPlusVTiltsTowardsMinusV) {
  // +v is towards row 0 (the top of the Image): the height rises towards the top rows.
  const int h = 5;
  const float k = 0.25f, strength = 2.0f;
  const Image ramp = heights(3, h, [&](int, int y) { return k * float(h - 1 - y); });
  const Image map = glass::height_to_normal_map(ramp, strength);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 3; ++x) {
      const vec3 n = glass::decode_normal(map.at(x, y));
      EXPECT_LT(n.y, 0.0f) << "row " << y;
      EXPECT_EQ(n.x, 0.0f);
      const float slope = (y == 0 || y == h - 1) ? k / 2 : k;
      expect_near(n, tilt(0, -strength * slope), 1e-5f);
    }
  // DirectX output stores the same normal with green the other way up.
  const Image dx = glass::height_to_normal_map(ramp, strength, {.convention = NormalMapConvention::directx});
  EXPECT_GT(dx.at(1, 2).g, 0.5f);
  EXPECT_LT(map.at(1, 2).g, 0.5f);
  expect_near(glass::decode_normal(dx.at(1, 2), NormalMapConvention::directx), glass::decode_normal(map.at(1, 2)));
}

TEST(HeightToNormalMap, RepeatWrapsTheDifferencesAcrossTheBorder) {
  // A ramp 0, 1, 2, 3 along x: repeating, column 0 sees h(1) − h(3) = −2, so dh/dx = −1.
  const Image ramp = heights(4, 2, [](int x, int) { return float(x); });
  const Image map = glass::height_to_normal_map(ramp, 1.0f, {.wrap = glass::Wrap::repeat});
  expect_near(glass::decode_normal(map.at(0, 0)), tilt(1.0f, 0), 1e-5f);
  expect_near(glass::decode_normal(map.at(3, 1)), tilt(1.0f, 0), 1e-5f);  // (h(0) − h(2)) / 2
  expect_near(glass::decode_normal(map.at(1, 0)), tilt(-1.0f, 0), 1e-5f);
  // Repeating along y too: a map only two rows high sees the same row both ways: no y slope.
  EXPECT_EQ(glass::decode_normal(map.at(1, 0)).y, 0.0f);
}

TEST(HeightToNormalMap, BadInputs) {
  const Image ramp = heights(4, 4, [](int x, int) { return float(x); });
  EXPECT_THROW(glass::height_to_normal_map(ramp, std::nanf("")), glass::Error);
  EXPECT_THROW(glass::height_to_normal_map(ramp, std::numeric_limits<float>::infinity()), glass::Error);
  EXPECT_THROW(glass::height_to_normal_map(ramp, 1.0f, {.wrap = glass::Wrap::clamp_to_border}), glass::Error);
  const Image empty = glass::height_to_normal_map(Image(), 1.0f);
  EXPECT_EQ(empty.width, 0);
  EXPECT_TRUE(empty.pixels.empty());
  // A NaN height poisons only its neighbours' differences, and they fall back to flat; a huge
  // slope still tilts (no overflow to a fallback).
  Image holes = heights(5, 5, [](int, int) { return 0.0f; });
  holes.at(2, 2).r = std::nanf("");
  holes.at(4, 0).r = 1e30f;
  const Image map = glass::height_to_normal_map(holes, 1e8f);
  for (const vec4& p : map.pixels) EXPECT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
  EXPECT_EQ(map.at(1, 2), vec4(0.5f, 0.5f, 1.0f, 1.0f));
  EXPECT_EQ(map.at(2, 2), vec4(0.5f, 0.5f, 1.0f, 1.0f));  // its own differences skip it: flat around it
  EXPECT_NEAR(glass::decode_normal(map.at(3, 0)).x, -1.0f, 1e-6f);
}

// Heights rising along both +u (a per texel) and +v (b per texel, towards row 0).
Image double_ramp(int w, int h, float a, float b) {
  return heights(w, h, [&](int x, int y) { return a * float(x) + b * float(h - 1 - y); });
}

TEST(HeightToNormalMap, RoundTripThroughTextureAndSampler) {
  const int w = 6, h = 5;
  const float a = 0.2f, b = -0.3f, strength = 1.5f;
  const glass::Texture texture(glass::height_to_normal_map(double_ramp(w, h, a, b), strength));
  glass::Sampler2D sampler{&texture, {}};  // linear: exact at texel centres
  for (int j = 1; j < h - 1; ++j)
    for (int i = 1; i < w - 1; ++i) {
      const vec3 expected = tilt(-strength * a, -strength * b);  // x < 0, y > 0 (b < 0)
      expect_near(glass::decode_normal(texture.texel(i, j)), expected, 1e-5f);
      const glass::vec2 centre((float(i) + 0.5f) / float(w), (float(j) + 0.5f) / float(h));
      expect_near(glass::decode_normal(glass::texture(sampler, centre)), expected, 1e-5f);
    }
  // Texel row j = 0 (v = 0) is the Image's bottom row: its edge difference in v is halved.
  expect_near(glass::decode_normal(texture.texel(2, 0)), tilt(-strength * a, -strength * b / 2), 1e-5f);
}

TEST(HeightToNormalMap, RoundTripThroughAFloatFileLoadedAsData) {
  const int w = 4, h = 4;
  const float a = -0.5f, b = 0.5f, strength = 1.0f;
  const auto path = glass::testing::output_dir() / "normal_map_round_trip.exr";
  glass::save_image(path, glass::height_to_normal_map(double_ramp(w, h, a, b), strength));
  const glass::Texture texture = glass::load_texture(path, glass::ColorRole::data);
  expect_near(glass::decode_normal(texture.texel(1, 2)), tilt(-strength * a, -strength * b), 1e-5f);
  expect_near(glass::decode_normal(texture.texel(2, 1)), tilt(-strength * a, -strength * b), 1e-5f);
}

}  // namespace
