// Lesson 2, the photo cube: "a photo cube of friends and family using only one texture".
//
// Six photos are packed into one atlas texture (a 3x2 grid of tiles) and each face's
// texture coordinates are mapped into its own tile, so the whole cube is one draw with one
// texture. The lesson is at the tiles' edges: a filter reads texels around the sample
// point, and a mipmap texel averages a patch of texels, so near an edge both would read
// the neighbouring photo unless the atlas is built to prevent it:
//   - Level 0 (bilinear): each face's UV rectangle is inset by half a level-0 texel
//     (0.5 / atlas width in u, 0.5 / atlas height in v), so a sample on the face's edge
//     sits on the centre of the photo's edge texel and its 2x2 read stays in the photo.
//     Without mipmaps, that inset is all an atlas needs.
//   - Level L reads texels 2^L times larger. The same inset would be half a level-L texel
//     (2^(L-1) level-0 texels): it grows with distance, crops the photo, and trilinear
//     reads two levels at once. So instead each photo is padded with a gutter of
//     kGutter = 2^(kMaxLod-1) replicated edge texels, each cell is a multiple of
//     2^kMaxLod texels wide (no texel of levels 0..kMaxLod straddles two cells), and the
//     sampler's max_lod is kMaxLod: a bilinear read at level L ≤ kMaxLod reaches at most
//     half a level-L texel past the photo, which is inside its own gutter. (The gutter
//     covers level 0 too; the inset stays, as the rule for atlases without mipmaps.)
#pragma once

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>

#include <glass.hpp>

namespace photo_cube {

inline constexpr int kTile = 192, kMaxLod = 5, kGutter = 1 << (kMaxLod - 1), kCell = kTile + 2 * kGutter;
inline constexpr int kColumns = 3, kRows = 2, kAtlasWidth = kColumns * kCell, kAtlasHeight = kRows * kCell;
static_assert(kCell % (1 << kMaxLod) == 0, "cells must align with the texels of level kMaxLod");

// One photo per face, in make_cube()'s face order: front, right, back, left, top, bottom.
inline const std::array<std::string, 6> kPhotos = {"chelsea_192.png", "astronaut_192.png", "camera_192.png",
                                                   "rocket_192.png",  "coffee_192.png",    "hubble_192.png"};

// Packs six kTile x kTile pictures (rows top to bottom) into the atlas: face f goes in
// cell (f mod 3, f div 3) from the top left, and clamping the read replicates its edge
// texels into the gutter around it.
inline glass::Image make_atlas(const std::array<glass::Image, 6>& photos) {
  glass::Image atlas(kAtlasWidth, kAtlasHeight);
  for (int face = 0; face < 6; ++face) {
    const glass::Image& photo = photos[std::size_t(face)];
    if (photo.width != kTile || photo.height != kTile)
      throw glass::Error("photo_cube: photo " + std::to_string(face) + " is " + std::to_string(photo.width) + "x" +
                         std::to_string(photo.height) + ", not " + std::to_string(kTile) + "x" + std::to_string(kTile));
    const int x0 = (face % kColumns) * kCell, y0 = (face / kColumns) * kCell;
    for (int y = 0; y < kCell; ++y)
      for (int x = 0; x < kCell; ++x)
        atlas.at(x0 + x, y0 + y) = photo.at(std::clamp(x - kGutter, 0, kTile - 1), std::clamp(y - kGutter, 0, kTile - 1));
  }
  return atlas;
}

inline std::array<glass::Image, 6> load_photos(const std::filesystem::path& dir) {
  std::array<glass::Image, 6> photos;
  for (std::size_t f = 0; f < 6; ++f) photos[f] = glass::load_image(dir / kPhotos[f]);
  return photos;
}

// The cube with each face's [0,1]² texture coordinates mapped onto its tile, inset by
// half a level-0 texel: from the centre of the photo's first texel to that of its last.
// (Atlas image coordinate y, down from the top, is v = 1 - y / height: v = 0 is the bottom.)
inline glass::Mesh make_photo_cube() {
  glass::Mesh cube = glass::make_cube();
  for (std::size_t i = 0; i < cube.vertices.size(); ++i) {
    const int face = int(i / 4);  // make_cube(): four vertices per face, in the order above
    const float x0 = float((face % kColumns) * kCell + kGutter) + 0.5f;
    const float y0 = float((face / kColumns) * kCell + kGutter) + 0.5f;  // the photo's top texel row
    const glm::vec2 uv = cube.vertices[i].uv;
    cube.vertices[i].uv = {(x0 + uv.x * (kTile - 1)) / kAtlasWidth,
                           1.0f - (y0 + (1.0f - uv.y) * (kTile - 1)) / kAtlasHeight};
  }
  return cube;
}

// Trilinear (GL's LINEAR_MIPMAP_LINEAR) so that faces seen small or at a slant do not
// shimmer; max_lod keeps it on the levels the gutters protect. (Anisotropic probes
// would spread past the footprint, beyond what the gutter covers: off here.)
inline glass::SamplerState atlas_sampler() {
  return {.mag_filter = glass::Filter::linear, .min_filter = glass::Filter::linear,
          .mip_filter = glass::MipFilter::linear, .wrap_u = glass::Wrap::clamp_to_edge,
          .wrap_v = glass::Wrap::clamp_to_edge, .max_lod = float(kMaxLod)};
}

// HelloTexture's shader, but the lookup gets the texture coordinate's exact screen-space
// derivatives (GLSL's textureGrad), from which the sampler picks the mipmap level.
struct PhotoCubeShader {
  struct Varyings {
    glm::vec2 texture_coord;
  };
  glm::mat4 model_view_projection;
  glass::Sampler2D sampler;

  glass::VertexOut<Varyings> vertex(const glass::MeshVertex& in) const {
    return {model_view_projection * glm::vec4(in.position, 1.0f), {in.uv}};
  }
  std::optional<glm::vec4> fragment(const glass::Fragment<Varyings>& f) const {
    return glass::texture_grad(sampler, f.varyings.texture_coord, f.dFdx().texture_coord, f.dFdy().texture_coord);
  }
};

inline const glm::vec4 kBackground(0.02f, 0.02f, 0.03f, 1.0f);

// Clears `target` and draws the cube twice, side by side: from above the front-right-top
// corner (cat, astronaut, coffee) and from below the opposite corner (the other three).
inline glass::DrawStats draw_scene(glass::RenderTarget& target, const glass::Texture& atlas,
                                   const glass::SamplerState& sampler = atlas_sampler()) {
  const int half = target.width() / 2;
  const float aspect = float(half) / float(target.height());
  const glm::mat4 projection = glm::perspective(glm::radians(40.0f), aspect, 0.1f, 100.0f);
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(-20.0f), glm::vec3(0, 1, 0));
  const glm::vec3 eyes[2] = {{2.6f, 2.4f, 4.2f}, {-2.6f, -2.4f, -4.2f}};

  target.clear(kBackground);
  const glass::Mesh cube = make_photo_cube();
  glass::DrawStats stats;
  for (int view = 0; view < 2; ++view) {
    const glm::mat4 look = glm::lookAt(eyes[view], glm::vec3(0.0f), glm::vec3(0, 1, 0));
    const PhotoCubeShader shader{projection * look * model, {&atlas, sampler}};
    const glass::Rect viewport{view * half, 0, (view + 1) * half, target.height()};
    stats += glass::draw(target, cube, shader, {.cull = glass::Cull::back, .viewport = viewport});
  }
  return stats;
}

inline glass::RenderTarget render(const glass::Texture& atlas, int width = 960, int height = 480,
                                  const glass::SamplerState& sampler = atlas_sampler()) {
  glass::RenderTarget target(width, height);
  draw_scene(target, atlas, sampler);
  return target;
}

}  // namespace photo_cube
