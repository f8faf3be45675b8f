// Primitive assembly: indexed triangle lists. Indices are checked before anything is
// drawn, so a bad index list leaves the target untouched.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>

#include "../error.hpp"
#include "clip.hpp"
#include "shader.hpp"

namespace glass {

inline void check_indices(std::span<const std::uint32_t> indices, std::size_t vertex_count) {
  if (indices.size() % 3 != 0)
    throw Error("draw: " + std::to_string(indices.size()) + " indices is not a whole number of triangles");
  // The largest index first, in a loop without a branch the compiler vectorises (the 6.5M-triangle
  // sphere has 19.7M indices); the loop that names the first bad
  // index runs only when there is one.
  std::uint32_t largest = 0;
  for (const std::uint32_t index : indices) largest = std::max(largest, index);
  if (indices.empty() || largest < vertex_count) return;
  for (std::size_t i = 0; i < indices.size(); ++i)
    if (indices[i] >= vertex_count)
      throw Error("draw: index " + std::to_string(indices[i]) + " at position " + std::to_string(i) +
                  " is out of range for " + std::to_string(vertex_count) + " vertices");
}

inline bool is_finite(const vec4& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
}

// Triangle `t` of the list, as the clipper takes it.
template <class V>
std::array<ClipVertex<varying_count<V>>, 3> assemble_triangle(const std::vector<VertexOut<V>>& shaded,
                                                              std::span<const std::uint32_t> indices, std::size_t t) {
  std::array<ClipVertex<varying_count<V>>, 3> tri;
  for (int k = 0; k < 3; ++k) {
    const VertexOut<V>& v = shaded[indices[3 * t + std::size_t(k)]];
    tri[std::size_t(k)] = {v.clip_position, to_floats(v.varyings)};
  }
  return tri;
}

}  // namespace glass
