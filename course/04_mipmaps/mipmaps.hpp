// Assignment 4: mipmaps. The functions you write, in student.cpp.
//
// A glass::Texture holds its mipmap chain: texture.level(0) is the texture, each level below
// half the size of the one above (rounded down, at least 1), down to 1x1 at
// texture.level_count() − 1. Assignment 3's bilinear filter is given, as Glass's:
// glass::sample_bilinear(texture.level(d), uv, glass::SamplerState{}) (repeat).
#pragma once

#include <glass.hpp>

namespace student {

// The level of detail λ = log2(ρ), where ρ is the longer of the pixel's two footprint axes
// measured in level-0 texels: ρ = max(|duv_dx · (width, height)|, |duv_dy · (width, height)|)
// (GL 4.6, equations 8.6 and 8.7). duv_dx and duv_dy are the derivatives of uv across one
// pixel to the right and one pixel down; they are never both zero here.
float level_of_detail(glm::vec2 duv_dx, glm::vec2 duv_dy, int width, int height);

// Trilinear filtering at level of detail `lod`: bilinear in the two levels around it, blended
// by lod's fraction. Below 0 (magnification), level 0 alone; at or past the last level, the
// last level alone.
glm::vec4 trilinear(const glass::Texture& texture, glm::vec2 uv, float lod);

}  // namespace student
