// Lesson 2: the golden image, and the atlas property the lesson is about: no face ever
// reads a texel of a neighbouring tile, at any size the cube is drawn.
#include <array>
#include <set>

#include "02_photo_cube/photo_cube.hpp"
#include "test_util.hpp"

namespace {

const glass::Texture& photo_atlas() {
  static const glass::Texture texture(photo_cube::make_atlas(photo_cube::load_photos(GLASS_IMAGES_DIR "/textures")));
  return texture;
}

// Six flat colours, so that any mix of two tiles (or of a tile and anything else) shows.
const std::array<glm::vec4, 6> kFlat = {{{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}, {0, 1, 1, 1}, {1, 0, 1, 1}}};

glass::Texture flat_atlas() {
  std::array<glass::Image, 6> tiles;
  for (std::size_t f = 0; f < 6; ++f) tiles[f] = glass::Image(photo_cube::kTile, photo_cube::kTile, kFlat[f]);
  return glass::Texture(photo_cube::make_atlas(tiles));
}

// Counts the pixels that are neither the background nor (within 1e-6) one tile's colour,
// and collects which tile colours appear.
struct Census {
  int foreign = 0;
  std::set<int> tiles;
};
Census census(const glass::RenderTarget& target) {
  Census c;
  for (int y = 0; y < target.height(); ++y)
    for (int x = 0; x < target.width(); ++x) {
      const glm::vec4 p = target.color(x, y);
      if (p == photo_cube::kBackground) continue;
      int match = -1;
      for (int f = 0; f < 6; ++f)
        if (glm::all(glm::lessThanEqual(glm::abs(p - kFlat[std::size_t(f)]), glm::vec4(1e-6f)))) match = f;
      if (match < 0) ++c.foreign;
      else c.tiles.insert(match);
    }
  return c;
}

TEST(PhotoCube, MatchesGoldenImage) {
  const glass::RenderTarget target = photo_cube::render(photo_atlas());
  EXPECT_TRUE(glass::testing::matches_golden(target, "photo_cube"));
  EXPECT_TRUE(glass::testing::all_finite(target));
}

TEST(PhotoCube, AtlasIsTheSixPhotosInTheirCellsWithReplicatedGutters) {
  const auto photos = photo_cube::load_photos(GLASS_IMAGES_DIR "/textures");
  const glass::Image atlas = photo_cube::make_atlas(photos);
  ASSERT_EQ(atlas.width, 3 * photo_cube::kCell);
  ASSERT_EQ(atlas.height, 2 * photo_cube::kCell);
  const int g = photo_cube::kGutter, t = photo_cube::kTile;
  for (int f = 0; f < 6; ++f) {
    const int x0 = (f % 3) * photo_cube::kCell, y0 = (f / 3) * photo_cube::kCell;
    const glass::Image& p = photos[std::size_t(f)];
    EXPECT_EQ(atlas.at(x0 + g + 7, y0 + g + 11), p.at(7, 11)) << "face " << f;
    EXPECT_EQ(atlas.at(x0, y0), p.at(0, 0)) << "face " << f << ": corner of the gutter";
    EXPECT_EQ(atlas.at(x0 + 2 * g + t - 1, y0 + g + 5), p.at(t - 1, 5)) << "face " << f << ": right gutter";
  }
}

TEST(PhotoCube, NoFaceReadsItsNeighboursTileAtAnySize) {
  const glass::Texture atlas = flat_atlas();
  // From large (mostly level 0 and 1) to tiny (the cube a few pixels wide: max_lod clamps).
  for (auto [w, h] : {std::pair{960, 480}, {240, 120}, {64, 32}, {24, 12}}) {
    const Census c = census(photo_cube::render(atlas, w, h));
    EXPECT_EQ(c.foreign, 0) << w << "x" << h << ": pixels mixing two tiles";
    EXPECT_EQ(c.tiles.size(), 6u) << w << "x" << h << ": all six faces are seen";
  }
}

// The same check catches bleeding when there is some: without the max_lod clamp the
// coarsest levels average several cells, and a tiny cube reads them.
TEST(PhotoCube, WithoutTheLodClampTinyCubesDoBleed) {
  glass::SamplerState unclamped = photo_cube::atlas_sampler();
  unclamped.max_lod = 1000;
  EXPECT_GT(census(photo_cube::render(flat_atlas(), 24, 12, unclamped)).foreign, 0);
}

TEST(PhotoCube, RefusesPhotosOfTheWrongSize) {
  std::array<glass::Image, 6> tiles;
  for (auto& t : tiles) t = glass::Image(photo_cube::kTile, photo_cube::kTile);
  tiles[3] = glass::Image(100, 100);
  EXPECT_THROW(photo_cube::make_atlas(tiles), glass::Error);
}

}  // namespace
