// Glass's sampler against a real texture engine: OpenImageIO's TextureSystem.
//
// A 16x8 RGB float EXR of random linear values (fixed seed) is written with OIIO's
// ImageOutput, loaded by Glass with load_texture(path, ColorRole::data) (EXR is linear,
// and the data role rules out any decode), and sampled by both at random coordinates.
//
// What is compared: level 0 only (OIIO: MipModeNoMIP, which ignores the derivatives;
// they are passed tiny anyway), bilinear (InterpBilinear) against sample_bilinear and
// closest (InterpClosest) against sample_nearest, for each wrap mode OIIO has an
// equivalent of: WrapClamp = clamp_to_edge, WrapPeriodic = repeat, WrapMirror =
// mirrored_repeat, WrapBlack = clamp_to_border with a transparent black border.
//
// The convention difference: OIIO's t runs down from the top of the image (t = 0 is the
// first scanline of the file), Glass's v up from the bottom (v = 0 is the last scanline;
// see texture.hpp). So Glass(u, v) is OIIO(s = u, t = 1 − v). (1 − v is exact for
// v >= ½ and within half an ulp of 1, 6e−8, otherwise: far inside the tolerance below.)
//
// What is NOT compared, and why:
//   - OIIO's mipmaps. OIIO reads them from the file (made by maketx, whose filters and
//     odd-size rules are its own) or builds them on the fly (automip) with its own
//     resize filter; Glass's exact area-weighted box filter is tested by hand in
//     mipmap_test.cpp instead.
//   - OIIO's minification filters (MipModeDefault, Trilinear, Aniso, bicubic). They
//     use an elliptical footprint from all four derivatives, with OIIO's own blur,
//     level choice and sample placement; GL's ρ = max of the two axes' lengths and
//     EXT_texture_filter_anisotropic's probes are different formulas by design, so
//     only the level-0 lookups they share are comparable.
//   - Alpha: the file has none; Glass fills 1, OIIO its `fill` value.
#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "test_util.hpp"

// Under AddressSanitizer (the asan preset): OpenImageIO 2.4's TextureSystem::destroy
// deletes its implementation through the base class with a sized delete, which ASan
// reports as new-delete-type-mismatch inside the library. Turned off for this program
// only; harmless in other builds, where nothing calls it.
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }

namespace {

using glass::vec2;
using glass::vec3;
using glass::vec4;
using glass::Wrap;

constexpr int kWidth = 16, kHeight = 8;

class TextureSystem : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One file per process: ctest runs this suite's tests as parallel processes, each
    // writing the texture in its set-up, and one must never read another's half-written file.
    path_ = new std::filesystem::path(glass::testing::output_dir() /
                                      ("texture_system_random_" + std::to_string(::getpid()) + ".exr"));
    pixels_ = new std::vector<float>(std::size_t(kWidth * kHeight * 3));
    std::mt19937 rng(20240607);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (float& p : *pixels_) p = unit(rng);
    auto out = OIIO::ImageOutput::create(path_->string());
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(kWidth, kHeight, 3, OIIO::TypeDesc::FLOAT);
    spec.attribute("oiio:ColorSpace", "Linear");
    ASSERT_TRUE(out->open(path_->string(), spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels_->data())) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();

    texture_ = new glass::Texture(glass::load_texture(*path_, glass::ColorRole::data));
    // A private texture system (not the process-wide shared one), so no other file or
    // test's cache is seen; level 0 of an untiled, unmipped file, read as it is.
    ts_ = OIIO::TextureSystem::create(false);
    ts_->attribute("automip", 0);
    ts_->attribute("accept_untiled", 1);
    ts_->attribute("accept_unmipped", 1);
    ts_->attribute("deduplicate", 0);
  }

  static void TearDownTestSuite() {
    OIIO::TextureSystem::destroy(ts_, /*teardown_imagecache=*/true);  // the private cache too
    delete texture_;
    delete pixels_;
    delete path_;
  }

  // The file's pixel (x, row), row 0 at the top.
  static vec3 file_pixel(int x, int row) {
    const float* p = &(*pixels_)[std::size_t((row * kWidth + x) * 3)];
    return {p[0], p[1], p[2]};
  }

  static vec3 oiio(vec2 uv, OIIO::TextureOpt::Wrap wrap, OIIO::TextureOpt::InterpMode interp) {
    OIIO::TextureOpt opt;
    opt.swrap = opt.twrap = wrap;
    opt.mipmode = OIIO::TextureOpt::MipModeNoMIP;
    opt.interpmode = interp;
    const float s = uv.x, t = 1.0f - uv.y;  // OIIO's t is down from the top; Glass's v up from the bottom
    const float tiny = 1e-6f;               // no filtering footprint to speak of (NoMIP ignores it anyway)
    float result[3] = {-1, -1, -1};
    const bool ok = ts_->texture(OIIO::ustring(path_->string()), opt, s, t, tiny, 0, 0, tiny, 3, result);
    EXPECT_TRUE(ok) << ts_->geterror();
    return {result[0], result[1], result[2]};
  }

  static vec3 glass_sample(vec2 uv, Wrap wrap, bool bilinear) {
    glass::SamplerState s;
    s.wrap_u = s.wrap_v = wrap;
    s.border_color = vec4(0);
    const glass::MipLevel& level = texture_->level(0);
    return vec3(bilinear ? glass::sample_bilinear(level, uv, s) : glass::sample_nearest(level, uv, s));
  }

  static float max_abs(vec3 a, vec3 b) {
    const vec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
  }

  static std::filesystem::path* path_;
  static std::vector<float>* pixels_;
  static glass::Texture* texture_;
  static OIIO::TextureSystem* ts_;
};

std::filesystem::path* TextureSystem::path_ = nullptr;
std::vector<float>* TextureSystem::pixels_ = nullptr;
glass::Texture* TextureSystem::texture_ = nullptr;
OIIO::TextureSystem* TextureSystem::ts_ = nullptr;

struct WrapPair {
  Wrap glass;
  OIIO::TextureOpt::Wrap oiio;
  const char* name;
};
const WrapPair kWrapPairs[] = {{Wrap::clamp_to_edge, OIIO::TextureOpt::WrapClamp, "clamp"},
                               {Wrap::repeat, OIIO::TextureOpt::WrapPeriodic, "periodic"},
                               {Wrap::mirrored_repeat, OIIO::TextureOpt::WrapMirror, "mirror"},
                               {Wrap::clamp_to_border, OIIO::TextureOpt::WrapBlack, "black"}};

// Measured on Debian 12's OIIO 2.4.7: the largest difference is 2.4e−7 inside the unit
// square and 1.0e−6 over (−2.5, 3.5) (float rounding of the bilinear weights, of t = 1 − v,
// and of the wrapped coordinate, whose ulp grows with |u|); asserted with a margin.
constexpr float kTolerance = 1e-5f;

TEST_F(TextureSystem, GlassLoadsTheExrExactlyWithRowZeroAtTheBottom) {
  ASSERT_EQ(texture_->width(), kWidth);
  ASSERT_EQ(texture_->height(), kHeight);
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i) {
      EXPECT_EQ(vec3(texture_->texel(i, j)), file_pixel(i, kHeight - 1 - j)) << i << "," << j;
      EXPECT_EQ(texture_->texel(i, j).a, 1.0f);
    }
}

TEST_F(TextureSystem, BothReadTheFilePixelAtATexelCentre) {
  for (int row = 0; row < kHeight; ++row)
    for (int x = 0; x < kWidth; ++x) {
      const vec2 uv((float(x) + 0.5f) / kWidth, 1.0f - (float(row) + 0.5f) / kHeight);
      EXPECT_LE(max_abs(oiio(uv, OIIO::TextureOpt::WrapClamp, OIIO::TextureOpt::InterpBilinear), file_pixel(x, row)), 1e-6f);
      EXPECT_LE(max_abs(glass_sample(uv, Wrap::clamp_to_edge, true), file_pixel(x, row)), 1e-6f);
    }
}

// Inside the unit square, where OIIO and GL agree on what a texture is; near the edges the
// wrap mode decides the blend (clamp holds the edge texel, periodic blends across the seam).
TEST_F(TextureSystem, BilinearAgreesWithOiioInsideTheUnitSquare) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  float worst = 0;
  for (const WrapPair& w : {kWrapPairs[0], kWrapPairs[1]})
    for (int k = 0; k < 5000; ++k) {
      // Drawn one call at a time, last first (GCC's order), so a seed names the same points under GCC and clang.
      const float v = unit(rng), u = unit(rng);
      const vec2 uv(u, v);
      const float d = max_abs(glass_sample(uv, w.glass, true), oiio(uv, w.oiio, OIIO::TextureOpt::InterpBilinear));
      worst = std::max(worst, d);
      ASSERT_LE(d, kTolerance) << w.name << " at (" << uv.x << ", " << uv.y << ")";
    }
  std::printf("Glass bilinear vs OIIO InterpBilinear inside (0,1): max abs difference %.3g\n", worst);
  RecordProperty("max_abs_difference", std::to_string(worst));
}

// Outside it too, for all four wrap modes: OIIO's clamp, periodic, mirror and black are
// GL's clamp_to_edge, repeat, mirrored_repeat and clamp_to_border (black border).
TEST_F(TextureSystem, BilinearAgreesWithOiioForEveryWrapModeBeyondTheUnitSquare) {
  std::mt19937 rng(100);
  std::uniform_real_distribution<float> coord(-2.5f, 3.5f);
  float worst = 0;
  for (const WrapPair& w : kWrapPairs)
    for (int k = 0; k < 5000; ++k) {
      const float v = coord(rng), u = coord(rng);  // last first, as above
      const vec2 uv(u, v);
      const float d = max_abs(glass_sample(uv, w.glass, true), oiio(uv, w.oiio, OIIO::TextureOpt::InterpBilinear));
      worst = std::max(worst, d);
      ASSERT_LE(d, kTolerance) << w.name << " at (" << uv.x << ", " << uv.y << ")";
    }
  std::printf("Glass bilinear vs OIIO InterpBilinear over (-2.5, 3.5), all wrap modes: max abs difference %.3g\n", worst);
}

// Closest texel against nearest, away from texel edges (where a rounding of u·width or
// of 1 − v could pick the neighbour): the same texel, exactly.
TEST_F(TextureSystem, NearestAgreesWithOiioClosestAwayFromTexelEdges) {
  std::mt19937 rng(101);
  std::uniform_real_distribution<float> inside(0.0f, 1.0f), beyond(-2.5f, 3.5f);
  const auto near_edge = [](float x) { return std::abs(x - std::round(x)) < 1e-3f; };  // in texels
  int compared = 0;
  for (const WrapPair& w : kWrapPairs)
    for (int k = 0; k < 4000; ++k) {
      std::uniform_real_distribution<float>& from = k % 2 ? inside : beyond;
      const float v = from(rng), u = from(rng);  // last first, as above
      const vec2 uv(u, v);
      if (near_edge(uv.x * kWidth) || near_edge(uv.y * kHeight)) continue;
      ++compared;
      const vec3 g = glass_sample(uv, w.glass, false), o = oiio(uv, w.oiio, OIIO::TextureOpt::InterpClosest);
      ASSERT_EQ(g, o) << w.name << " at (" << uv.x << ", " << uv.y << ")";
    }
  EXPECT_GT(compared, 15000);
}

}  // namespace
