// Glass's images against Mesa's llvmpipe (benchmarks/gl_renderer.hpp) on three standard scenes
// (benchmarks/standard_scenes.hpp), at 480x270 to stay fast: the same mesh, camera, texture
// mip chain, light and formulas, drawn by two independent rasterizers. Skipped where no EGL
// surfaceless display with llvmpipe can be made (install libegl-mesa0 libgl1-mesa-dri).
//
// Tolerances, over 8-bit sRGB RGB (what Glass saves), from measurement (Mesa 22.3.6, LLVM 15,
// 2026-12-12) with a margin:
//   SphereFlat            measured: identical (PSNR inf, 0 pixels off by > 1). Both snap vertices to
//                         8 sub-pixel bits and sample at pixel centres; only an edge through a pixel
//                         centre exactly could go to a different triangle (GL leaves the tie rule
//                         to the implementation), so allow 0.1% of pixels off by > 1.
//   SpherePhongTrilinear  measured: PSNR 59.3 dB, 0.85% of pixels off by > 1, none by > 8, at most 6.
//                         llvmpipe chooses its own level of detail (texture()): λ from differences over
//                         the 2x2 quad and a piecewise-linear log2 (up to 0.086 low), so its blend between
//                         two mip levels differs from Glass's, most on the one-texel grid lines (bands
//                         of the same λ fraction show in the difference image). Required: PSNR >= 50 dB,
//                         <= 3% off by > 1, <= 0.1% off by > 8.
//   ... with Glass's λ    (GlLod::exact: the shader computes Glass's λ and calls textureLod) measured:
//                         PSNR 70.2 dB, 0.014% off by > 1 (18 pixels), none by > 8: the rest is float
//                         rounding (pow, inversesqrt, fused multiply-adds). Required: PSNR >= 65 dB,
//                         <= 0.1% off by > 1, none by > 8; a λ only 0.1 off (lod_bias) fails it
//                         (50.8 dB, 10% off by > 1).
//   QuadPhong             measured: PSNR 98 dB, 0 pixels off by > 1 (float rounding only).
//                         Required: PSNR >= 80 dB, <= 0.01% off by > 1, none off by > 8.
//   SpherePbr             glTF's metallic-roughness BRDF, pbr.hpp against the same formulas in GLSL:
//                         measured (2026-12-18) PSNR 87.3 dB, 0 pixels off by > 1, largest difference 1
//                         level (float rounding: sqrt, the divisions, fused multiply-adds). Required as
//                         QuadPhong: PSNR >= 80 dB, <= 0.01% off by > 1, none by > 8. Rejected: the
//                         roughness 0.05 higher (45.5 dB, 6.3% off by > 1), the metallic 0.05 higher
//                         (46.4 dB, 25% off by > 1).
// Each tolerance must reject a wrong image, and does (measured): the flat colour 3% brighter
// (PSNR 44.6, 32% of pixels off by > 1); the sphere's light moved by 0.5 (39.6 dB, 24%, 3.4% by > 8)
// or its texture one mip level blurrier (32.6 dB, 28%, 16% by > 8); the quad's light moved by 0.05
// (42.6 dB, 56% off by > 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "01_hello_texture/hello_texture.hpp"
#include "gl_renderer.hpp"
#include "standard_scenes.hpp"

namespace {

using glass::bench::Agreement;
using glass::bench::StandardScene;

constexpr int kWidth = 480, kHeight = 270;

struct Tolerance {
  double min_psnr_db = 0;
  double max_share_over_1 = 1;
  double max_share_over_8 = 1;
};

bool agrees(const Agreement& a, const Tolerance& t) {
  return a.psnr_db >= t.min_psnr_db && a.share_over_1 <= t.max_share_over_1 && a.share_over_8 <= t.max_share_over_8;
}

std::string describe(const Agreement& a) {
  return "PSNR " + std::to_string(a.psnr_db) + " dB, " + std::to_string(100 * a.share_over_1) + "% off by > 1, " +
         std::to_string(100 * a.share_over_8) + "% off by > 8, largest difference " + std::to_string(a.max_difference);
}

constexpr Tolerance kFlat{.min_psnr_db = 0, .max_share_over_1 = 0.001, .max_share_over_8 = 0.001};
constexpr Tolerance kPhongTrilinear{.min_psnr_db = 50, .max_share_over_1 = 0.03, .max_share_over_8 = 0.001};
constexpr Tolerance kPhongTrilinearSameLod{.min_psnr_db = 65, .max_share_over_1 = 0.001, .max_share_over_8 = 0};
constexpr Tolerance kPhongQuad{.min_psnr_db = 80, .max_share_over_1 = 0.0001, .max_share_over_8 = 0};
constexpr Tolerance kPbr{.min_psnr_db = 80, .max_share_over_1 = 0.0001, .max_share_over_8 = 0};

// gcc defines __SANITIZE_ADDRESS__ under -fsanitize=address; clang 14 only answers __has_feature.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLASS_CLANG_ASAN 1
#endif
#endif
#ifndef GLASS_CLANG_ASAN
#define GLASS_CLANG_ASAN 0
#endif

class LlvmpipeAgreement : public testing::Test {
 protected:
  static void SetUpTestSuite() {
#if defined(__SANITIZE_ADDRESS__) || GLASS_CLANG_ASAN
    // LLVM's JIT (llvmpipe compiles its shaders at run time) registers the new code's unwind
    // tables while holding the unwinder's lock and allocates there; ASan's slow unwinder, which
    // scripts/asan.sh turns on for full leak stacks (fast_unwind_on_malloc=0), takes the same lock
    // inside malloc: the process deadlocks (seen with gdb). Glass's side of this test runs under
    // the sanitizers in every other test; the comparison itself runs in the Release suite.
    skip_reason_ = "not under AddressSanitizer: llvmpipe's JIT deadlocks with ASan's slow unwinder";
    return;
#endif
    setenv("LP_NUM_THREADS", "1", 0);  // tests run in parallel processes: one thread each, unless told otherwise
    try {
      gl_ = new glass::bench::GlRenderer(kWidth, kHeight);
      if (!gl_->is_llvmpipe()) skip_reason_ = "the OpenGL renderer is " + gl_->renderer() + ", not llvmpipe";
    } catch (const std::exception& e) {
      skip_reason_ = std::string("no llvmpipe: ") + e.what();
    }
  }
  // The renderer is kept to the process's end, never destroyed: eglTerminate unloads Mesa's
  // driver, which leaves 112 bytes behind that LeakSanitizer (the asan preset) reports and, the
  // library being unloaded, cannot name for a suppression.
  void SetUp() override {
    if (!skip_reason_.empty()) GTEST_SKIP() << skip_reason_;
  }

  static glass::Image glass_image(const StandardScene& scene) {
    glass::RenderTarget target(scene.width, scene.height);
    glass::bench::draw_standard_scene(scene, target);
    return target.image();
  }
  static glass::Image gl_image(const StandardScene& scene,
                               glass::bench::GlLod lod = glass::bench::GlLod::implicit) {
    gl_->load(scene, lod);
    gl_->draw_frame();
    gl_->finish();
    return gl_->read_image();
  }
  // Saves both images and their difference when a comparison fails, for a look.
  static void save_on_failure(const std::string& name, const glass::Image& a, const glass::Image& b) {
    if (!testing::Test::HasFailure()) return;
    const std::string dir = GLASS_TEST_OUTPUT_DIR;
    std::filesystem::create_directories(dir);
    glass::save_image(dir + "/llvmpipe_agreement_" + name + "_glass.png", a);
    glass::save_image(dir + "/llvmpipe_agreement_" + name + "_llvmpipe.png", b);
    glass::save_image(dir + "/llvmpipe_agreement_" + name + "_diff.png", glass::bench::difference_image(a, b));
  }

  // Glass's image of `scene` agrees with llvmpipe's `expected` within `t` (both saved if not).
  void expect_agrees(const std::string& name, const StandardScene& scene, const glass::Image& expected,
                     const Tolerance& t) {
    const glass::Image actual = glass_image(scene);
    const Agreement a = glass::bench::compare_images(actual, expected);
    RecordProperty("agreement", describe(a));
    EXPECT_TRUE(agrees(a, t)) << describe(a);
    save_on_failure(name, actual, expected);
  }
  // ... and a deliberately wrong Glass image does not: the tolerance is able to fail.
  void expect_rejected(const std::string& what, const StandardScene& wrong, const glass::Image& expected,
                       const Tolerance& t) {
    const Agreement a = glass::bench::compare_images(glass_image(wrong), expected);
    RecordProperty(what + "_agreement", describe(a));
    EXPECT_FALSE(agrees(a, t)) << what << ": " << describe(a);
  }

  static glass::bench::GlRenderer* gl_;
  static std::string skip_reason_;
};
glass::bench::GlRenderer* LlvmpipeAgreement::gl_ = nullptr;
std::string LlvmpipeAgreement::skip_reason_;

TEST_F(LlvmpipeAgreement, FlatSphereMatchesPixelForPixel) {
  StandardScene scene = glass::bench::make_standard_scene("SphereFlat", kWidth, kHeight);
  const glass::Image expected = gl_image(scene);
  expect_agrees("SphereFlat", scene, expected, kFlat);
  scene.material.diffuse *= 1.03f;  // the colour 3% brighter (a few levels)
  expect_rejected("brighter", scene, expected, kFlat);
}

TEST_F(LlvmpipeAgreement, PhongTrilinearSphereAgrees) {
  StandardScene scene = glass::bench::make_standard_scene("SpherePhongTrilinear", kWidth, kHeight);
  const glass::Image expected = gl_image(scene);
  expect_agrees("SpherePhongTrilinear", scene, expected, kPhongTrilinear);
  // The light moved by 0.5 (of its 5.8 from the centre), and, separately, the texture read one
  // mip level blurrier (lod_bias 1), as a wrong level of detail would.
  StandardScene moved = scene;
  moved.lights.points[0].position.x += 0.5f;
  expect_rejected("wrong_light", moved, expected, kPhongTrilinear);
  scene.sampler.lod_bias = 1.0f;
  expect_rejected("wrong_lod", scene, expected, kPhongTrilinear);
}

// With Glass's level of detail passed to llvmpipe (textureLod, GlLod::exact), what is left of
// the difference is float rounding: the test then sees a λ a tenth of a level off.
TEST_F(LlvmpipeAgreement, PhongTrilinearSphereWithGlassLodAgreesClosely) {
  StandardScene scene = glass::bench::make_standard_scene("SpherePhongTrilinear", kWidth, kHeight);
  const glass::Image expected = gl_image(scene, glass::bench::GlLod::exact);
  expect_agrees("SpherePhongTrilinearSameLod", scene, expected, kPhongTrilinearSameLod);
  scene.sampler.lod_bias = 0.1f;
  expect_rejected("wrong_lod", scene, expected, kPhongTrilinearSameLod);
}

TEST_F(LlvmpipeAgreement, PhongQuadAgrees) {
  StandardScene scene = glass::bench::make_standard_scene("QuadPhong", kWidth, kHeight);
  const glass::Image expected = gl_image(scene);
  expect_agrees("QuadPhong", scene, expected, kPhongQuad);
  scene.lights.points[0].position.x += 0.05f;  // the light moved a little (0.05 of the quad's half width)
  expect_rejected("wrong_light", scene, expected, kPhongQuad);
}

// glTF's metallic-roughness BRDF (shading/pbr.hpp) against the same formulas in GLSL
// (gl_renderer.cpp's PBR): a rough red dielectric with a little metal and one point light.
TEST_F(LlvmpipeAgreement, PbrSphereAgrees) {
  StandardScene scene = glass::bench::make_standard_scene("SpherePbr", kWidth, kHeight);
  const glass::Image expected = gl_image(scene);
  expect_agrees("SpherePbr", scene, expected, kPbr);
  StandardScene rougher = scene;
  rougher.pbr.roughness += 0.05f;  // 0.4 to 0.45: the highlight wider and dimmer
  expect_rejected("wrong_roughness", rougher, expected, kPbr);
  scene.pbr.metallic += 0.05f;  // 0.25 to 0.3
  expect_rejected("wrong_metallic", scene, expected, kPbr);
}

// Each format against its twin: Glass's 8-bit target (ColorFormat::srgb8_alpha8) against
// llvmpipe's SRGB8_ALPHA8 buffer, on the Phong quad. Measured (2026-12-24, 1920x1080 in
// llvmpipe_compare): 58.8 dB, no pixel off by more than 1 level. Glass encodes each value to its
// nearest level; llvmpipe's conversion on write is an approximation a level off at some values,
// so the PSNR is below the float buffers' (98 dB) while no pixel moves by more than a level.
// Required: PSNR >= 50 dB, <= 0.01% off by > 1, none by > 8; the light moved by 0.05 fails it.
TEST_F(LlvmpipeAgreement, PhongQuadAgreesOnEightBitTargets) {
  static glass::bench::GlRenderer* gl8 = nullptr;  // kept to the process's end, as gl_
  if (!gl8) {
    try {
      gl8 = new glass::bench::GlRenderer(kWidth, kHeight, {.color = glass::bench::GlColorBuffer::srgb8});
    } catch (const std::exception& e) {
      GTEST_SKIP() << "no llvmpipe SRGB8_ALPHA8 buffer: " << e.what();
    }
  }
  StandardScene scene = glass::bench::make_standard_scene("QuadPhong", kWidth, kHeight);
  gl8->load(scene);
  gl8->draw_frame();
  gl8->finish();
  const glass::Image expected = gl8->read_image();
  const auto glass8 = [](const StandardScene& s) {
    glass::RenderTarget target(s.width, s.height, {.color_format = glass::ColorFormat::srgb8_alpha8});
    glass::bench::draw_standard_scene(s, target);
    return target.read_image();
  };
  constexpr Tolerance kEightBit{.min_psnr_db = 50, .max_share_over_1 = 0.0001, .max_share_over_8 = 0};
  const Agreement a = glass::bench::compare_images(glass8(scene), expected);
  RecordProperty("agreement", describe(a));
  EXPECT_TRUE(agrees(a, kEightBit)) << describe(a);
  EXPECT_LE(a.max_difference, 1) << describe(a);
  scene.lights.points[0].position.x += 0.05f;
  EXPECT_FALSE(agrees(glass::bench::compare_images(glass8(scene), expected), kEightBit));
}

// The comparison itself: identical images agree exactly, and a one-level change shows.
TEST(LlvmpipeAgreementMeasure, CountsLevels) {
  const float level_100 = glass::srgb_to_linear(100.0f / 255), level_110 = glass::srgb_to_linear(110.0f / 255);
  glass::Image a(4, 1, glass::vec4(level_100, level_100, level_100, 1)), b = a;
  const Agreement same = glass::bench::compare_images(a, b);
  EXPECT_TRUE(std::isinf(same.psnr_db));
  EXPECT_EQ(same.share_over_1, 0.0);
  b.pixels[1].g = level_110;  // 10 levels brighter in one channel of one pixel
  const Agreement differ = glass::bench::compare_images(a, b);
  EXPECT_EQ(differ.max_difference, 10);
  EXPECT_EQ(differ.share_over_1, 0.25);
  EXPECT_EQ(differ.share_over_8, 0.25);
  EXPECT_NEAR(differ.psnr_db, 10 * std::log10(255.0 * 255.0 / (100.0 / 12)), 1e-9);
}

// The benchmark's cube is lesson 1's: the same image as hello_texture::draw_scene, bit for bit
// (so what the comparison measures is the example a student runs).
TEST(StandardScenes, HelloTextureCubeIsLessonOne) {
  const StandardScene scene = glass::bench::make_standard_scene("HelloTextureCube", kWidth, kHeight);
  glass::RenderTarget target(kWidth, kHeight);
  glass::bench::draw_standard_scene(scene, target);
  const glass::RenderTarget lesson = hello_texture::render(scene.base_color, kWidth, kHeight);
  EXPECT_TRUE(target.image().pixels == lesson.image().pixels);
}

}  // namespace
