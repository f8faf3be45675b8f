// Lesson 1 end to end: the golden image, and the same bytes every time.
#include <cstring>
#include <fstream>
#include <iterator>

#include "01_hello_texture/hello_texture.hpp"
#include "test_util.hpp"

namespace {

const glass::Texture& cat() {
  static const glass::Texture texture = glass::load_texture(GLASS_IMAGES_DIR "/textures/chelsea_256.png");
  return texture;
}

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(HelloTexture, MatchesGoldenImage) {
  const glass::RenderTarget target = hello_texture::render(cat());
  EXPECT_TRUE(glass::testing::matches_golden(target, "hello_texture"));
  EXPECT_TRUE(glass::testing::all_finite(target));
}

TEST(HelloTexture, ShowsThreeFrontFacesAndCullsTheOtherThree) {
  glass::DrawStats stats;
  hello_texture::render(cat(), 640, 480, &stats);
  EXPECT_EQ(stats.triangles_in, 12u);
  EXPECT_EQ(stats.triangles_culled, 6u);  // the camera sees the front, right and top faces
  EXPECT_EQ(stats.triangles_rasterized, 6u);
  EXPECT_GT(stats.fragments_shaded, 640u * 480u / 5);  // the cube fills a good part of the frame
}

TEST(HelloTexture, RenderingTwiceGivesTheSameBytes) {
  const glass::RenderTarget a = hello_texture::render(cat());
  const glass::RenderTarget b = hello_texture::render(cat());
  const auto& pa = a.image().pixels;
  const auto& pb = b.image().pixels;
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(pa[0])), 0) << "colour buffers differ";
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) ASSERT_EQ(a.depth(x, y), b.depth(x, y)) << "depth at " << x << "," << y;

  const auto dir = glass::testing::output_dir();
  a.save(dir / "hello_texture_a.png");
  b.save(dir / "hello_texture_b.png");
  EXPECT_EQ(file_bytes(dir / "hello_texture_a.png"), file_bytes(dir / "hello_texture_b.png"));
}

}  // namespace
