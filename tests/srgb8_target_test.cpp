// The 8-bit sRGB colour target (ColorFormat::srgb8_alpha8, render_target.hpp): each write encoded
// once, exactly as saving the float target's image encodes it, the same bytes on every path and
// thread count; a read decodes with the exact 256-entry table; a PNG save writes the bytes as
// they are. The encoding's tables (image.hpp's Srgb8Tables) at every code boundary.
#include <array>
#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <scene/render.hpp>
#include <scene/scene_file.hpp>

#include "01_hello_texture/hello_texture.hpp"
#include "test_util.hpp"

namespace {

using glass::ColorFormat;
using glass::RenderTarget;
using glass::vec4;

std::filesystem::path tmp(const std::string& name) { return glass::testing::output_dir() / name; }

// The sRGB transfer function in double (IEC 61966-2-1), and its inverse: the code boundaries as
// exact mathematics puts them, independent of the float formula the tables are built from.
double srgb_to_linear_exact(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

// ---- the encoding ------------------------------------------------------------------------------

// Each boundary between code k and k + 1 is where 255 · sRGB(x) = k + 0.5: x_k = linear((k + 0.5) /
// 255). Every float from 8 ulps past it on either side encodes to the code exact mathematics gives
// (k below, k + 1 above); within the 8 ulps, where the formula's own float rounding decides, the
// table gives the formula's code. And the codes never step back.
TEST(Srgb8Encoding, EveryFloatNearEachCodeBoundaryEncodesToTheRightCode) {
  const glass::Srgb8Tables& t = glass::srgb8_tables();
  int checked = 0;
  for (int k = 0; k < 255; ++k) {
    const double boundary = srgb_to_linear_exact((k + 0.5) / 255.0);
    const float centre = float(boundary);
    float below = centre, above = centre;
    for (int i = 0; i < 64; ++i, below = std::nextafter(below, 0.0f), above = std::nextafter(above, 2.0f)) {
      for (const float x : {below, above}) {
        const std::uint8_t code = t.encode(x);
        ASSERT_EQ(code, glass::encode_srgb8(x)) << "k " << k << ", x " << x;
        ASSERT_EQ(code, glass::encode_srgb8_table(x)) << "k " << k << ", x " << x;
        if (i >= 8) {
          ASSERT_EQ(code, double(x) < boundary ? k : k + 1) << "k " << k << ", x " << x << ", boundary " << boundary;
          ++checked;
        }
      }
      ASSERT_LE(t.encode(below), t.encode(above));
    }
  }
  EXPECT_EQ(checked, 255 * 2 * 56);
  // The ends and the special values: clamped, NaN to 0.
  EXPECT_EQ(t.encode(-0.0f), 0);
  EXPECT_EQ(t.encode(-1.0f), 0);
  EXPECT_EQ(t.encode(std::numeric_limits<float>::denorm_min()), 0);
  EXPECT_EQ(t.encode(std::nanf("")), 0);
  EXPECT_EQ(t.encode(1.0f), 255);
  EXPECT_EQ(t.encode(7.0f), 255);
  EXPECT_EQ(t.encode(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(t.encode(-std::numeric_limits<float>::infinity()), 0);
}

// Alpha is linear: round(255 · a) to nearest, halves up, as lround; in integer steps
// (encode_unorm8), checked against lround at 64 floats either side of every half-way point.
TEST(Srgb8Encoding, AlphaRoundsToNearestAtEveryCodeBoundary) {
  for (int k = 0; k < 255; ++k) {
    const float centre = (float(k) + 0.5f) / 255.0f;
    float below = centre, above = centre;
    for (int i = 0; i < 64; ++i, below = std::nextafter(below, 0.0f), above = std::nextafter(above, 2.0f))
      for (const float a : {below, above})
        ASSERT_EQ(glass::encode_unorm8(a), std::lround(a * 255.0f)) << "k " << k << ", a " << a;
  }
  EXPECT_EQ(glass::encode_unorm8(0.5f), 128);
  EXPECT_EQ(glass::encode_unorm8(std::nanf("")), 0);
  EXPECT_EQ(glass::encode_unorm8(-2.0f), 0);
  EXPECT_EQ(glass::encode_unorm8(2.0f), 255);
}

// Every float of [0, 1], by hand (a few seconds in Release):
//   build/release/tests/srgb8_target_test --gtest_also_run_disabled_tests --gtest_filter='*Exhaustive*'
TEST(Srgb8Encoding, DISABLED_ExhaustiveAlphaEncodesEveryFloatOfZeroToOneAsLround) {
  std::uint64_t differ = 0;
  for (std::uint32_t bits = 0; bits <= std::bit_cast<std::uint32_t>(1.0f); ++bits) {
    const float a = std::bit_cast<float>(bits);
    differ += glass::encode_unorm8(a) != std::lround(a * 255.0f);
  }
  EXPECT_EQ(differ, 0u);
}

// The decode table is the byte's meaning (srgb_to_linear(k / 255), as load_image decodes a PNG),
// and encoding a decoded byte gives the byte back: a read then a write changes nothing.
TEST(Srgb8Encoding, TheEncodeOfEachOfThe256DecodedValuesIsItsByte) {
  const glass::Srgb8Tables& t = glass::srgb8_tables();
  for (int k = 0; k < 256; ++k) {
    EXPECT_EQ(t.decode[std::size_t(k)], glass::srgb_to_linear(float(k) / 255.0f)) << k;
    EXPECT_EQ(t.encode(t.decode[std::size_t(k)]), k) << k;
    EXPECT_EQ(glass::encode_unorm8(float(k) / 255.0f), k) << k;
    if (k > 0) {
      EXPECT_LT(t.decode[std::size_t(k - 1)], t.decode[std::size_t(k)]) << k;
    }
  }
  EXPECT_EQ(t.decode[0], 0.0f);
  EXPECT_EQ(t.decode[255], 1.0f);
}

// ---- the target ----------------------------------------------------------------------------------

TEST(Srgb8Target, AWriteIsEncodedOnceAndAReadDecodes) {
  RenderTarget t(3, 2, {.color_format = ColorFormat::srgb8_alpha8});
  EXPECT_EQ(t.color_format(), ColorFormat::srgb8_alpha8);
  EXPECT_EQ(t.read_color(2, 1), vec4(0, 0, 0, 1));  // a new target is opaque black, as a float one
  t.write_color(1, 0, vec4(glass::srgb_to_linear(128 / 255.0f), 2.0f, -1.0f, 0.5f));
  t.write_color(2, 1, vec4(std::nanf(""), 0.0031308f, 1.0f, 0.25f));
  const std::uint8_t* p = t.srgb8_image().at(1, 0);
  EXPECT_EQ(std::vector<int>(p, p + 4), (std::vector<int>{128, 255, 0, 128}));
  p = t.srgb8_image().at(2, 1);
  EXPECT_EQ(std::vector<int>(p, p + 4), (std::vector<int>{0, glass::encode_srgb8(0.0031308f), 255, 64}));
  const glass::Srgb8Tables& tables = glass::srgb8_tables();
  EXPECT_EQ(t.read_color(1, 0), vec4(tables.decode[128], 1.0f, 0.0f, 128 / 255.0f));
  EXPECT_EQ(t.read_image().at(1, 0), t.read_color(1, 0));
  // A float target reads and writes the same calls as its own floats.
  RenderTarget f(3, 2);
  f.write_color(1, 0, vec4(2.0f, -1.0f, 0.25f, 0.5f));
  EXPECT_EQ(f.read_color(1, 0), vec4(2.0f, -1.0f, 0.25f, 0.5f));
  EXPECT_EQ(f.color(1, 0), vec4(2.0f, -1.0f, 0.25f, 0.5f));
}

TEST(Srgb8Target, TheOtherFormatsAccessorsAreErrorsNamingTheFormat) {
  RenderTarget eight(2, 2, {.color_format = ColorFormat::srgb8_alpha8});
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const glass::Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(message([&] { (void)eight.color(0, 0); }), ::testing::HasSubstr("this target is srgb8_alpha8"));
  EXPECT_THAT(message([&] { (void)eight.image(); }), ::testing::HasSubstr("read_image"));
  RenderTarget f(2, 2);
  EXPECT_THAT(message([&] { (void)f.srgb8_image(); }), ::testing::HasSubstr("this target is rgba32f"));
  EXPECT_THAT(message([&] { RenderTarget bad(2, 2, {.color_format = ColorFormat(7)}); }),
              ::testing::HasSubstr("colour format 7"));
  EXPECT_EQ(glass::parse_color_format("srgb8_alpha8"), ColorFormat::srgb8_alpha8);
  EXPECT_EQ(glass::parse_color_format("rgba32f"), ColorFormat::rgba32f);
  EXPECT_EQ(glass::parse_color_format("srgb8"), std::nullopt);
}

// The wide path's block write (8 lanes encoded at once: with AVX2, by gathers) gives each lane
// write_color's bytes: for every float near every code boundary (colour and alpha), the special
// values, and a spread of bit patterns, in every channel, under partial and full lane masks.
TEST(Srgb8Target, TheBlockWriteEncodesEachLaneAsWriteColorDoes) {
  std::vector<float> values;
  const glass::Srgb8Tables& t = glass::srgb8_tables();
  for (int k = 0; k < 256; ++k)
    for (const float centre : {t.threshold[std::size_t(k)], t.decode[std::size_t(k)], (float(k) + 0.5f) / 255.0f}) {
      if (!std::isfinite(centre)) continue;
      float below = centre, above = centre;
      for (int i = 0; i < 4; ++i, below = std::nextafter(below, -1.0f), above = std::nextafter(above, 2.0f))
        values.push_back(below), values.push_back(above);
    }
  for (const float x : {0.0f, -0.0f, -1.0f, 1.0f, 7.0f, std::nanf(""), -std::nanf(""), std::numeric_limits<float>::infinity(),
                        -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::denorm_min(),
                        std::numeric_limits<float>::max(), -std::numeric_limits<float>::max()})
    values.push_back(x);
  for (std::uint32_t i = 1; i < 399; ++i) values.push_back(std::bit_cast<float>(i * 0x00A3D70Bu));  // across all 2^32
  while (values.size() % 8) values.push_back(0.5f);

  const int blocks = int(values.size() / 8);
  RenderTarget wide(8, 2 * blocks, {.depth = false, .color_format = ColorFormat::srgb8_alpha8});
  RenderTarget one(8, 2 * blocks, {.depth = false, .color_format = ColorFormat::srgb8_alpha8});
  for (int b = 0; b < blocks; ++b)
    for (int rotate = 0; rotate < 4; ++rotate) {  // each value in each channel
      alignas(32) float c[4][8];
      for (int ch = 0; ch < 4; ++ch)
        for (int lane = 0; lane < 8; ++lane) c[ch][lane] = values[std::size_t(8 * ((b + ch + rotate) % blocks) + lane)];
      const std::uint32_t lanes = rotate == 0 ? 0xFFu : rotate == 1 ? 0x5Au : rotate == 2 ? 0x0Fu : 0xF1u;
      const int x0 = 4 * (rotate % 2), y0 = 2 * b;
      // A block as rasterized (two quads side by side), or two quads paired from apart, swapped.
      const std::array<glass::ivec2, 2> quad = rotate == 3 ? std::array{glass::ivec2(6, y0), glass::ivec2(0, y0)}
                                                           : std::array{glass::ivec2(x0, y0), glass::ivec2(x0 + 2, y0)};
      wide.write_srgb8_block(quad, lanes, c);
      for (int lane = 0; lane < 8; ++lane) {
        const glass::ivec2 p = quad[std::size_t((lane >> 1) & 1)] + glass::ivec2(lane & 1, lane >> 2);
        if ((lanes >> lane) & 1u) one.write_color(p.x, p.y, c[0][lane], c[1][lane], c[2][lane], c[3][lane]);
      }
      ASSERT_EQ(wide.srgb8_image().bytes, one.srgb8_image().bytes) << "block " << b << ", rotation " << rotate;
    }
}

// The clear encodes its colour once and fills every pixel, streamed or not, at 1 and 2 threads.
TEST(Srgb8Target, ClearReachesEveryPixelAtAnyThreadCount) {
  for (int threads : {1, 2})
    for (const int side : {517, 1031}) {  // 517 x 515: ordinary stores; 1031 x 1029: streamed
      RenderTarget t(side, side - 2, {.color_format = ColorFormat::srgb8_alpha8});
      for (int y = 0; y < t.height(); ++y)
        for (int x = 0; x < t.width(); ++x) t.write_color(x, y, vec4(1, 1, 1, 0));
      const vec4 c(0.125f, -0.0f, 3.5f, 0.75f);
      t.clear(c, 0.25f, threads);
      const std::uint8_t want[4] = {glass::encode_srgb8(0.125f), 0, 255, 191};
      int wrong = 0;
      for (int y = 0; y < t.height(); ++y)
        for (int x = 0; x < t.width(); ++x) wrong += std::memcmp(t.srgb8_image().at(x, y), want, 4) != 0;
      EXPECT_EQ(wrong, 0) << threads << " thread(s), side " << side;
    }
}

// A PNG of an 8-bit target is its bytes as they are (read back raw, no decode); an EXR its
// decoded floats, exactly.
TEST(Srgb8Target, SavingWritesItsBytesAsTheyAreWithNoSecondRounding) {
  RenderTarget t(16, 16, {.color_format = ColorFormat::srgb8_alpha8});
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const int k = y * 16 + x;  // every byte value in every channel
      const glass::Srgb8Tables& tables = glass::srgb8_tables();
      t.write_color(x, y, vec4(tables.decode[std::size_t(k)], tables.decode[std::size_t(255 - k)],
                               float(k) / 255.0f * 0.999f, float(k) / 255.0f));
    }
  const auto png = tmp("srgb8_target.png");
  t.save(png);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the bytes as stored, not multiplied by alpha on read
  auto in = OIIO::ImageInput::open(png.string(), &config);
  ASSERT_TRUE(in);
  ASSERT_EQ(in->spec().nchannels, 4);
  std::vector<std::uint8_t> back(16 * 16 * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, back.data()));
  in->close();
  EXPECT_EQ(back, t.srgb8_image().bytes);
  for (int k = 0; k < 256; ++k) ASSERT_EQ(back[std::size_t(4 * k)], k) << k;

  const auto exr = tmp("srgb8_target.exr");
  t.save(exr);
  EXPECT_TRUE(glass::testing::same_pixels(glass::load_image(exr), t.read_image()));
}

// ---- drawing into it -----------------------------------------------------------------------------

// Lesson 1's cube (a scalar shader: the scalar path) drawn into an 8-bit target saves exactly
// the bytes of its golden image, which the float target's PNG save made: one encode, the same one.
TEST(Srgb8Target, LessonOnesCubeIsItsGoldenImageByteForByte) {
  const glass::Texture texture = glass::load_texture(GLASS_IMAGES_DIR "/textures/chelsea_256.png");
  RenderTarget t(640, 480, {.color_format = ColorFormat::srgb8_alpha8});
  hello_texture::draw_scene(t, texture);
  EXPECT_TRUE(glass::testing::matches_golden(t, "hello_texture"));
}

// The showcase (every shading model, textures, normal maps: the library's wide shaders) through
// render(): the scalar and the wide path, 1 and 2 threads, give the same bytes, and they are the
// bytes the float target's image encodes to (save_image's encode).
TEST(Srgb8Target, EveryPathAndThreadCountGivesTheSameBytesAsTheFloatImageEncoded) {
  const glass::Scene scene = glass::prepare_scene(glass::showcase_scene());
  glass::RenderOptions o;
  o.width = 320, o.height = 180, o.samples = 1;
  o.threads = 1, o.shading = glass::ShadingPath::scalar;
  const glass::RenderResult floats = glass::render(scene, o);
  ASSERT_FALSE(floats.srgb8);
  const glass::Srgb8Image want = glass::encode_srgb8_image(floats.image);
  o.color_format = ColorFormat::srgb8_alpha8;
  for (const auto shading : {glass::ShadingPath::scalar, glass::ShadingPath::wide})
    for (const int threads : {1, 2}) {
      o.shading = shading, o.threads = threads;
      const glass::RenderResult r = glass::render(scene, o);
      ASSERT_TRUE(r.srgb8);
      EXPECT_TRUE(r.srgb8->bytes == want.bytes) << (shading == glass::ShadingPath::wide ? "wide" : "scalar") << ", "
                                               << threads << " thread(s)";
      EXPECT_TRUE(glass::testing::same_pixels(r.image, glass::decode_srgb8_image(want)));
    }
}

// Supersampled, an 8-bit target resolves as GL resolves an sRGB buffer: the samples decoded,
// averaged in linear (as the float resolve averages), the mean encoded once.
TEST(Srgb8Target, SamplesResolveInLinearAndEncodeOnce) {
  const glass::Scene scene = glass::prepare_scene(glass::showcase_scene());
  glass::RenderOptions o;
  o.width = 96, o.height = 54, o.samples = 4, o.color_format = ColorFormat::srgb8_alpha8;
  const glass::RenderResult r = glass::render(scene, o);
  ASSERT_TRUE(r.srgb8);
  o.width = 192, o.height = 108, o.samples = 1;  // the samples themselves
  const glass::RenderResult fine = glass::render(scene, o);
  glass::Image mean(96, 54);
  for (int y = 0; y < 54; ++y)
    for (int x = 0; x < 96; ++x) {
      vec4 sum(0);
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) sum += fine.srgb8->color(2 * x + i, 2 * y + j);
      mean.at(x, y) = sum / 4.0f;
    }
  EXPECT_TRUE(r.srgb8->bytes == glass::encode_srgb8_image(mean).bytes);
  EXPECT_TRUE(glass::testing::same_pixels(r.image, glass::decode_srgb8_image(*r.srgb8)));
  // A debug view reads its values back: it draws into floats whatever the format.
  o.view = glass::View::depth;
  EXPECT_FALSE(glass::render(scene, o).srgb8);
}

// The scene file's key, and its errors.
TEST(Srgb8Target, TheSceneFileChoosesItByRenderColorFormat) {
  EXPECT_EQ(glass::parse_scene(R"({"render": {"color_format": "srgb8_alpha8"}})").settings.color_format,
            ColorFormat::srgb8_alpha8);
  EXPECT_EQ(glass::parse_scene(R"({"render": {"color_format": "rgba32f"}})").settings.color_format, ColorFormat::rgba32f);
  EXPECT_EQ(glass::parse_scene("{}").settings.color_format, ColorFormat::rgba32f);
  try {
    glass::parse_scene(R"({"render": {"color_format": "srgb8"}})", "test.json");
    FAIL() << "accepted";
  } catch (const glass::Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("render.color_format"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("one of: rgba32f, srgb8_alpha8"));
  }
}

}  // namespace
