// Assignment 3: texture sampling. The functions you write, in student.cpp.
//
// Conventions (Glass's, GL's): a level has width × height texels, texel (i, j) with j counted
// from the bottom (v = 0), read as level.texel(i, j). Texel (i, j)'s centre is at
// ((i + 0.5) / width, (j + 0.5) / height) in (u, v). The same wrap mode applies to u and v.
#pragma once

#include <glass.hpp>

namespace student {

// Texel index i (any integer) brought into [0, size): repeat (i modulo size, also for
// negative i) or clamp_to_edge (the nearest of 0 and size − 1). Only those two modes are asked.
int wrap(int i, int size, glass::Wrap wrap);

// Nearest: the texel whose square contains (u, v): i = floor(u · width), j = floor(v · height),
// each index wrapped.
glm::vec4 sample_nearest(const glass::MipLevel& level, glm::vec2 uv, glass::Wrap wrap);

// Bilinear: the four texels around (u, v), weighted by how close their centres are, each
// index wrapped.
glm::vec4 sample_bilinear(const glass::MipLevel& level, glm::vec2 uv, glass::Wrap wrap);

}  // namespace student
