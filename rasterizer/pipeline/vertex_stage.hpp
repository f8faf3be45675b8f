// The vertex stage: the shader's vertex() once per vertex of the draw, in parallel over
// ranges of vertices when the draw has threads (tiles.hpp); each vertex's result lands in
// its own slot, so the output is the same for any thread count.
#pragma once

#include <span>
#include <vector>

#include "shader.hpp"
#include "tiles.hpp"

namespace glass {

inline constexpr std::size_t kVertexChunk = 4096;  // vertices one thread shades at a time

// Shades every vertex into `out`, resized to vertices.size(): a vector kept from an earlier
// draw with that capacity is reused without allocating (draw() keeps one per thread). Then
// after(i, out[i]), while the vertex is in cache (draw() snaps it to the window there).
struct NothingAfter {
  template <class Out>
  void operator()(std::size_t, const Out&) const {}
};

template <class Shader, class Vertex, class After = NothingAfter>
void run_vertex_stage(std::span<const Vertex> vertices, const Shader& shader, int threads,
                      std::vector<VertexOut<varyings_of<Shader>>>& out, After&& after = {}) {
  out.resize(vertices.size());
  parallel_for((vertices.size() + kVertexChunk - 1) / kVertexChunk, threads, [&](std::size_t chunk) {
    const std::size_t end = std::min(vertices.size(), (chunk + 1) * kVertexChunk);
    for (std::size_t i = chunk * kVertexChunk; i < end; ++i) {
      out[i] = shader.vertex(vertices[i]);
      after(i, out[i]);
    }
  });
}

template <class Shader, class Vertex>
std::vector<VertexOut<varyings_of<Shader>>> run_vertex_stage(std::span<const Vertex> vertices, const Shader& shader,
                                                             int threads = 1) {
  std::vector<VertexOut<varyings_of<Shader>>> out;
  run_vertex_stage(vertices, shader, threads, out);
  return out;
}

}  // namespace glass
