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
  // Linear RGBA that multiplies the material's base colour (glTF's COLOR_0). White, the default,
  // changes nothing: render() interpolates it only for a mesh with a colour that is not white.
  vec4 color{1.0f};
};

struct Mesh {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle
};

}  // namespace glass
