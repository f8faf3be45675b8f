// Glass's one door to GLM. Every Glass file includes GLM through here, so the
// depth convention is decided in exactly one place.
#pragma once

// Depth in normalised device coordinates runs over [0, 1] (as in Vulkan and
// Direct3D), not GL's [-1, 1]: the near plane is z = 0 in clip space, the far
// plane z = w. The glass CMake target defines this macro for everything that links
// it; a translation unit that included GLM first without it would silently get
// the other convention, so refuse to compile instead.
#ifndef GLM_FORCE_DEPTH_ZERO_TO_ONE
#error "Glass needs GLM_FORCE_DEPTH_ZERO_TO_ONE (link the glass::glass CMake target, which defines it)"
#endif

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace glass {
using glm::ivec2;
using glm::mat3;
using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

// Glass treats varyings as arrays of floats, which needs GLM's packed layout
// (no SIMD over-alignment). GLM_FORCE_DEFAULT_ALIGNED_GENTYPES would break it.
static_assert(sizeof(vec3) == 3 * sizeof(float) && alignof(vec4) == alignof(float),
              "Glass needs GLM's packed vector layout: do not define GLM_FORCE_DEFAULT_ALIGNED_GENTYPES");
}  // namespace glass
