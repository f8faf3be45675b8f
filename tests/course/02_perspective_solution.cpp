// Assignment 2's reference solution, kept out of the student's folder. Compiled with COURSE_WRONG
// it is the deliberately wrong hand-in the suite grades too: affine interpolation, the screen
// barycentrics used as the weights, which is right only where the three w are equal.
#include "perspective.hpp"

namespace student {

glm::vec3 screen_barycentrics(std::array<std::int64_t, 3> edge_values, std::int64_t area2) {
  const float inv = float(1.0 / double(area2));
  return glm::vec3(float(edge_values[0]), float(edge_values[1]), float(edge_values[2])) * inv;
}

glm::vec3 perspective_weights(glm::vec3 lambda, glm::vec3 inverse_w) {
#ifndef COURSE_WRONG
  const glm::vec3 r = lambda * inverse_w;  // λ_i q_i: affine in screen space
  return r / (r.x + r.y + r.z);
#else
  (void)inverse_w;
  return lambda;  // wrong: affine, as if every w were the same
#endif
}

float interpolate(glm::vec3 weights, glm::vec3 values) {
  return values.x + weights.y * (values.y - values.x) + weights.z * (values.z - values.x);
}

}  // namespace student
