// Assignment 2: perspective-correct interpolation. The functions you write, in student.cpp.
//
// At a pixel centre inside a triangle Glass has the three edge values E_0, E_1, E_2 (edge i is
// opposite vertex i; assignment 1's edge functions, in 1/256² pixel) and twice the triangle's
// area, area2 = E_0 + E_1 + E_2 > 0. The vertices' clip-space w give q_i = 1/w_i.
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace student {

// The screen-space barycentrics λ_i = E_i / area2 (they add up to 1).
glm::vec3 screen_barycentrics(std::array<std::int64_t, 3> edge_values, std::int64_t area2);

// The perspective-correct weights μ_i from λ and q_i = 1/w_i: a varying is affine in screen
// space only after dividing by w, so μ_i = λ_i q_i / Σ_j λ_j q_j.
glm::vec3 perspective_weights(glm::vec3 lambda, glm::vec3 inverse_w);

// A varying at the pixel from its values at the three vertices and the weights.
float interpolate(glm::vec3 weights, glm::vec3 values);

}  // namespace student
