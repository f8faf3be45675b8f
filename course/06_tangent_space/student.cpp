// Assignment 6: write these four functions (see handout.md). They compile as they are and
// return a wrong answer; the grader (grade_06_tangent_space) says what it checks.
#include "tangent_space.hpp"

namespace student {

TriangleTangents triangle_tangents([[maybe_unused]] glm::vec3 p1, [[maybe_unused]] glm::vec3 p2,
                                   [[maybe_unused]] glm::vec3 p3, [[maybe_unused]] glm::vec2 uv1,
                                   [[maybe_unused]] glm::vec2 uv2, [[maybe_unused]] glm::vec2 uv3) {
  return {};  // TODO: solve the 2x2 system for T and B
}

glm::vec4 orthonormalize([[maybe_unused]] glm::vec3 n, [[maybe_unused]] glm::vec3 t, [[maybe_unused]] glm::vec3 b) {
  return glm::vec4(0.0f);  // TODO: Gram-Schmidt, then the handedness
}

std::vector<glm::vec4> vertex_tangents([[maybe_unused]] const glass::Mesh& mesh) {
  return {};  // TODO: sum per vertex, then orthonormalize
}

glm::vec3 tangent_to_world([[maybe_unused]] glm::vec3 n, [[maybe_unused]] glm::vec4 tangent,
                           [[maybe_unused]] glm::vec3 m) {
  return glm::vec3(0.0f, 0.0f, 1.0f);  // TODO: TBN · m
}

}  // namespace student
