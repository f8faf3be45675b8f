// Assignment 2: write these three functions (see handout.md). They compile as they are and
// return a wrong answer; the grader (grade_02_perspective) says what it checks.
#include "perspective.hpp"

namespace student {

glm::vec3 screen_barycentrics([[maybe_unused]] std::array<std::int64_t, 3> edge_values,
                              [[maybe_unused]] std::int64_t area2) {
  return glm::vec3(0.0f);  // TODO: λ_i = E_i / area2
}

glm::vec3 perspective_weights([[maybe_unused]] glm::vec3 lambda, [[maybe_unused]] glm::vec3 inverse_w) {
  return glm::vec3(0.0f);  // TODO: μ_i = λ_i q_i / Σ λ_j q_j
}

float interpolate([[maybe_unused]] glm::vec3 weights, [[maybe_unused]] glm::vec3 values) {
  return 0.0f;  // TODO: the weighted sum
}

}  // namespace student
