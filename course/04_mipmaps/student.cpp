// Assignment 4: write these two functions (see handout.md). They compile as they are and
// return a wrong answer; the grader (grade_04_mipmaps) says what it checks.
#include "mipmaps.hpp"

namespace student {

float level_of_detail([[maybe_unused]] glm::vec2 duv_dx, [[maybe_unused]] glm::vec2 duv_dy,
                      [[maybe_unused]] int width, [[maybe_unused]] int height) {
  return 0.0f;  // TODO: log2 of the longer footprint axis, in texels
}

glm::vec4 trilinear([[maybe_unused]] const glass::Texture& texture, [[maybe_unused]] glm::vec2 uv,
                    [[maybe_unused]] float lod) {
  return glm::vec4(0.0f);  // TODO: bilinear in levels floor(lod) and floor(lod) + 1, blended
}

}  // namespace student
