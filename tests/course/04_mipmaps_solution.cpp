// Assignment 4's reference solution, kept out of the student's folder. Compiled with COURSE_WRONG
// it is the deliberately wrong hand-in the suite grades too: the natural logarithm instead of
// log2, so every level of detail but 0 is too small by ln 2 (a footprint of 4 texels reads
// level 1.39, not 2) and distant texels alias.
#include <algorithm>
#include <cmath>

#include "mipmaps.hpp"

namespace student {

float level_of_detail(glm::vec2 duv_dx, glm::vec2 duv_dy, int width, int height) {
  const glm::vec2 size{float(width), float(height)};
  const float rho = std::max(glm::length(duv_dx * size), glm::length(duv_dy * size));
#ifndef COURSE_WRONG
  return std::log2(rho);
#else
  return std::log(rho);  // wrong: the natural logarithm
#endif
}

glm::vec4 trilinear(const glass::Texture& texture, glm::vec2 uv, float lod) {
  const int last = texture.level_count() - 1;
  const auto bilinear = [&](int d) { return glass::sample_bilinear(texture.level(d), uv, glass::SamplerState{}); };
  if (lod <= 0) return bilinear(0);
  if (lod >= float(last)) return bilinear(last);
  const int d = int(std::floor(lod));
  const float f = lod - float(d);
  return bilinear(d) * (1 - f) + bilinear(d + 1) * f;
}

}  // namespace student
