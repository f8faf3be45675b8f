// Assignment 5: lighting a fragment. The functions you write, in student.cpp.
//
// Vectors point away from the surface: n the normal, l towards the light, v towards the eye.
// Positions and normals are in world space.
#pragma once

#include <glass.hpp>

namespace student {

// The lecture's light weighting (lesson 5, the lit texture): the fragment's colour is the
// texel times ambient + light_color · max(n̂·l̂, 0), with n̂ the interpolated normal
// normalised and l̂ the unit direction from `position` to `light_position`.
glm::vec3 light_weighting(glm::vec3 normal, glm::vec3 position, glm::vec3 ambient, glm::vec3 light_position,
                          glm::vec3 light_color);

// Phong's specular lobe (1975): (r·v)^s with r = 2(n·l)n − l, the mirror direction of l, and
// max(r·v, 0); zero on the dark side (n·l <= 0). n, l and v are unit vectors; s > 0.
float phong_specular(glm::vec3 n, glm::vec3 l, glm::vec3 v, float shininess);

// Blinn-Phong's (1977): (n·h)^s with h the unit vector halfway between l and v, and
// max(n·h, 0); zero on the dark side. n, l and v are unit vectors; s > 0.
float blinn_phong_specular(glm::vec3 n, glm::vec3 l, glm::vec3 v, float shininess);

}  // namespace student
