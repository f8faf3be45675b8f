// Assignment 5: write these three functions (see handout.md). They compile as they are and
// return a wrong answer; the grader (grade_05_lighting) says what it checks.
#include "lighting.hpp"

namespace student {

glm::vec3 light_weighting([[maybe_unused]] glm::vec3 normal, [[maybe_unused]] glm::vec3 position,
                          [[maybe_unused]] glm::vec3 ambient, [[maybe_unused]] glm::vec3 light_position,
                          [[maybe_unused]] glm::vec3 light_color) {
  return glm::vec3(0.0f);  // TODO: ambient + light colour · max(n·l, 0)
}

float phong_specular([[maybe_unused]] glm::vec3 n, [[maybe_unused]] glm::vec3 l, [[maybe_unused]] glm::vec3 v,
                     [[maybe_unused]] float shininess) {
  return 0.0f;  // TODO: (r·v)^s
}

float blinn_phong_specular([[maybe_unused]] glm::vec3 n, [[maybe_unused]] glm::vec3 l, [[maybe_unused]] glm::vec3 v,
                           [[maybe_unused]] float shininess) {
  return 0.0f;  // TODO: (n·h)^s
}

}  // namespace student
