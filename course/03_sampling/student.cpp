// Assignment 3: write these three functions (see handout.md). They compile as they are and
// return a wrong answer; the grader (grade_03_sampling) says what it checks.
#include "sampling.hpp"

namespace student {

int wrap([[maybe_unused]] int i, [[maybe_unused]] int size, [[maybe_unused]] glass::Wrap wrap) {
  return 0;  // TODO: repeat and clamp_to_edge
}

glm::vec4 sample_nearest([[maybe_unused]] const glass::MipLevel& level, [[maybe_unused]] glm::vec2 uv,
                         [[maybe_unused]] glass::Wrap wrap) {
  return glm::vec4(0.0f);  // TODO: the texel whose square contains uv
}

glm::vec4 sample_bilinear([[maybe_unused]] const glass::MipLevel& level, [[maybe_unused]] glm::vec2 uv,
                          [[maybe_unused]] glass::Wrap wrap) {
  return glm::vec4(0.0f);  // TODO: the four nearest texels, weighted
}

}  // namespace student
