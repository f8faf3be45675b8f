// Meshes: indexed triangle lists, counter-clockwise front faces.
#pragma once

#include <cstdint>
#include <vector>

#include "math.hpp"

namespace glass {

struct MeshVertex {
  vec3 position;
  vec3 normal;
  vec2 uv;       // v = 0 at the bottom of a texture (see texture.hpp)
  vec4 tangent;  // xyz tangent, w = ±1 handedness; zero until generated
};

struct Mesh {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle
};

}  // namespace glass
