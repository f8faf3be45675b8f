// rasterizer/pipeline/render_target: sizes, clearing, saving whole files or none.
#include <cstring>
#include "test_util.hpp"

namespace {

using glass::vec4;

std::filesystem::path tmp(const std::string& name) { return glass::testing::output_dir() / name; }

TEST(RenderTarget, AbsurdSizesAreRefusedWithTheValue) {
  for (auto [w, h] : {std::pair{0, 10}, {10, 0}, {-3, 4}, {100000, 100000}}) {
    try {
      glass::RenderTarget t(w, h);
      FAIL() << w << "x" << h << " accepted";
    } catch (const glass::Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(w) + "x" + std::to_string(h)), std::string::npos)
          << e.what();
    }
  }
}

TEST(RenderTarget, ClearSetsColourAndDepth) {
  glass::RenderTarget t(3, 2);
  t.clear(vec4(0.25f, 0.5f, 0.75f, 1.0f), 0.5f);
  EXPECT_EQ(t.color(2, 1), vec4(0.25f, 0.5f, 0.75f, 1.0f));
  EXPECT_EQ(t.depth(2, 1), 0.5f);
  EXPECT_TRUE(t.has_depth());
  EXPECT_FALSE(glass::RenderTarget(3, 2, {.depth = false}).has_depth());
}

// The clear runs in 65,536-pixel bands on the pool, with streaming stores from 2^20 pixels on:
// every pixel of a target above that and not a multiple of a band, and of a small one, at 1 and
// 2 threads, with and without depth.
TEST(RenderTarget, ClearReachesEveryPixelAtAnyThreadCount) {
  for (int threads : {1, 2})
    for (bool depth : {true, false})
      for (const int side : {517, 1031}) {  // 517 x 515: ordinary stores; 1031 x 1029: streamed, 16 bands and a part
        glass::RenderTarget t(side, side - 2, {.depth = depth});
        for (int y = 0; y < t.height(); ++y)
          for (int x = 0; x < t.width(); ++x) t.color(x, y) = vec4(9);
        const vec4 c(0.125f, -0.0f, 3.5f, 0.75f);
        t.clear(c, 0.25f, threads);
        int wrong = 0;
        for (int y = 0; y < t.height(); ++y)
          for (int x = 0; x < t.width(); ++x) {
            wrong += std::memcmp(&t.color(x, y), &c, sizeof c) != 0;  // bits: -0 stays -0
            if (depth) wrong += t.depth(x, y) != 0.25f;
          }
        EXPECT_EQ(wrong, 0) << threads << " thread(s), depth " << depth << ", side " << side;
      }
}

TEST(RenderTarget, PngIsSrgbEncodedWithLinearAlpha) {
  glass::RenderTarget t(2, 1);
  t.color(0, 0) = vec4(glass::srgb_to_linear(128 / 255.0f), 0.0f, 1.0f, 0.5f);
  t.color(1, 0) = vec4(2.0f, -1.0f, std::nanf(""), 1.0f);
  const auto p = tmp("target.png");
  t.save(p);
  const glass::Image back = glass::load_image(p, glass::ColorRole::data);  // the stored numbers
  // Compared as bytes: OpenImageIO's byte-to-float conversion may differ from b / 255 by an ulp.
  const auto bytes = [](vec4 c) { return glm::ivec4(glm::round(c * 255.0f)); };
  EXPECT_EQ(bytes(back.at(0, 0)), glm::ivec4(128, 0, 255, 128));
  EXPECT_EQ(bytes(back.at(1, 0)), glm::ivec4(255, 0, 0, 255));  // clamped; NaN stored as 0
}

TEST(RenderTarget, ExrKeepsLinearFloatsExactly) {
  glass::RenderTarget t(2, 2);
  t.color(1, 1) = vec4(3.5f, 0.001f, 0.123456f, 0.25f);
  const auto p = tmp("target.exr");
  t.save(p);
  EXPECT_EQ(glass::load_image(p).at(1, 1), vec4(3.5f, 0.001f, 0.123456f, 0.25f));
}

TEST(RenderTarget, AFailedSaveThrowsAndLeavesNoFile) {
  glass::RenderTarget t(4, 4);
  const auto dir = tmp("no_such_dir");
  std::filesystem::remove_all(dir);
  EXPECT_THROW(t.save(dir / "x.png"), glass::Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));

  // A folder of its own: other test processes write into test_output/ meanwhile.
  const auto own = tmp("failed_save");
  std::filesystem::remove_all(own);
  std::filesystem::create_directories(own);
  EXPECT_THROW(t.save(own / "x.unknown"), glass::Error);
  EXPECT_TRUE(std::filesystem::is_empty(own)) << "a file was left behind";
}

TEST(RenderTarget, SavingReplacesAnExistingFileWhole) {
  const auto p = tmp("replace.png");
  glass::RenderTarget a(8, 8), b(4, 2);
  a.save(p);
  b.clear(vec4(1, 1, 1, 1));
  b.save(p);
  const glass::Image back = glass::load_image(p);
  EXPECT_EQ(back.width, 4);
  EXPECT_EQ(back.at(3, 1), vec4(1, 1, 1, 1));
}

}  // namespace
