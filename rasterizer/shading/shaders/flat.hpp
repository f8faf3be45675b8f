// Flat shading: the whole triangle lit as at its first vertex, with that vertex's normal.
//
// It is Phong's shader unchanged: the difference is in the pipeline, not the shader. Draw
// it with DrawOptions{.interpolation = Interpolation::flat} and every fragment receives the
// provoking (first) vertex's position and normal, so the per-fragment lighting is the same
// over the whole triangle.
#pragma once

#include "phong.hpp"

namespace glass {

using FlatShader = PhongShader;

}  // namespace glass
