// Assignment 3's reference solution, kept out of the student's folder. Compiled with COURSE_WRONG
// it is the deliberately wrong hand-in the suite grades too: bilinear filtering without the
// half-texel shift, so texel centres sit at integer coordinates and every sample is half a
// texel off (nearest is not affected).
#include <algorithm>
#include <cmath>

#include "sampling.hpp"

namespace student {

int wrap(int i, int size, glass::Wrap wrap) {
  if (wrap == glass::Wrap::clamp_to_edge) return std::clamp(i, 0, size - 1);
  return ((i % size) + size) % size;  // C++'s % keeps the sign of i
}

glm::vec4 sample_nearest(const glass::MipLevel& level, glm::vec2 uv, glass::Wrap w) {
  const int i = int(std::floor(uv.x * float(level.width))), j = int(std::floor(uv.y * float(level.height)));
  return level.texel(wrap(i, level.width, w), wrap(j, level.height, w));
}

glm::vec4 sample_bilinear(const glass::MipLevel& level, glm::vec2 uv, glass::Wrap w) {
#ifndef COURSE_WRONG
  const float x = uv.x * float(level.width) - 0.5f, y = uv.y * float(level.height) - 0.5f;  // texel centres at integers
#else
  const float x = uv.x * float(level.width), y = uv.y * float(level.height);  // wrong: no half-texel shift
#endif
  const float x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
  const int i0 = wrap(int(x0), level.width, w), i1 = wrap(int(x0) + 1, level.width, w);
  const int j0 = wrap(int(y0), level.height, w), j1 = wrap(int(y0) + 1, level.height, w);
  const glm::vec4 bottom = level.texel(i0, j0) * (1 - fx) + level.texel(i1, j0) * fx;
  const glm::vec4 top = level.texel(i0, j1) * (1 - fx) + level.texel(i1, j1) * fx;
  return bottom * (1 - fy) + top * fy;
}

}  // namespace student
