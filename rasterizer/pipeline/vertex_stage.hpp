// The vertex stage: the shader's vertex() once per vertex of the draw.
#pragma once

#include <span>
#include <vector>

#include "shader.hpp"

namespace glass {

template <class Shader, class Vertex>
std::vector<VertexOut<varyings_of<Shader>>> run_vertex_stage(std::span<const Vertex> vertices, const Shader& shader) {
  std::vector<VertexOut<varyings_of<Shader>>> out;
  out.reserve(vertices.size());
  for (const Vertex& v : vertices) out.push_back(shader.vertex(v));
  return out;
}

}  // namespace glass
