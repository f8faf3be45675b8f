// Mipmaps: the chain of ever-halved copies of a texture that minification reads from
// (Williams, "Pyramidal parametrics", 1983).
#pragma once

#include <algorithm>

#include <vector>

#include "../math.hpp"

namespace glass {

// One level: texels in linear RGBA, row 0 at v = 0 (see texture.hpp).
struct MipLevel {
  int width = 0, height = 0;
  std::vector<vec4> texels;
  const vec4& texel(int i, int j) const { return texels[std::size_t(j) * std::size_t(width) + std::size_t(i)]; }
};

// The size of the level below: floor(size / 2), at least 1 (GL 4.6, equation 8.24).
inline int next_mip_size(int size) { return size > 1 ? size / 2 : 1; }

// The number of levels down to 1x1: floor(log2(max(width, height))) + 1 (inline: trilinear
// sampling asks for it every sample).
inline int mip_level_count(int width, int height) {
  int levels = 1;
  for (int size = std::max(width, height); size > 1; size /= 2) ++levels;
  return levels;
}

// The next level, box-filtered in linear colour. Each destination texel averages the
// source area it covers exactly, weighting partly covered source texels by the part
// covered, so odd sizes need no special case: 5 texels to 2 weigh (1, 1, ½) and (½, 1, 1).
MipLevel downsample(const MipLevel& source);

}  // namespace glass
