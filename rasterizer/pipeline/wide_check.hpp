// "The wide path equals the scalar path", in one line of a test:
//
//   EXPECT_EQ(glass::wide_scalar_difference(mesh, student_shader), "");
//
// draws the same mesh with the same options twice, once with ShadingPath::scalar (the path a
// student steps through) and once with ShadingPath::wide (single-threaded both times unless
// options.threads says otherwise), and returns "" when every pixel's colour and depth are the
// same bits and the statistics and simulation counters are equal, else what differs first.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include "../mesh.hpp"
#include "draw.hpp"

namespace glass {

struct WideScalarRun {
  RenderTarget target;
  DrawStats stats;
  SimulationCounters counters;
};

template <class Shader, class Vertex>
WideScalarRun draw_with_path(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices,
                             const Shader& shader, DrawOptions options, ShadingPath path, int width, int height,
                             float clear_depth) {
  WideScalarRun run{RenderTarget(width, height), {}, {}};
  run.target.clear(vec4(0, 0, 0, 1), clear_depth, 1);
  options.shading = path;
  const SimulationCounters before = counters();
  run.stats = draw(run.target, vertices, indices, shader, options);
  run.counters = counters() - before;
  return run;
}

template <class Shader, class Vertex>
std::string wide_scalar_difference(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices,
                                   const Shader& shader, DrawOptions options = {.threads = 1}, int width = 128,
                                   int height = 128, float clear_depth = 1.0f) {
  if constexpr (!has_wide_fragment<Shader>) {
    return "the shader has no wide fragment() (pipeline/wide_fragment.hpp says how to write one)";
  } else {
    const WideScalarRun a = draw_with_path(vertices, indices, shader, options, ShadingPath::scalar, width, height, clear_depth);
    const WideScalarRun b = draw_with_path(vertices, indices, shader, options, ShadingPath::wide, width, height, clear_depth);
    std::ostringstream out;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const vec4 ca = a.target.color(x, y), cb = b.target.color(x, y);
        const float da = a.target.depth(x, y), db = b.target.depth(x, y);
        if (std::memcmp(&ca, &cb, sizeof(vec4)) != 0 || std::bit_cast<std::uint32_t>(da) != std::bit_cast<std::uint32_t>(db)) {
          out.precision(9);
          out << "pixel (" << x << ", " << y << "): scalar colour (" << ca.r << ", " << ca.g << ", " << ca.b << ", "
              << ca.a << ") depth " << da << ", wide colour (" << cb.r << ", " << cb.g << ", " << cb.b << ", " << cb.a
              << ") depth " << db;
          return out.str();
        }
      }
    if (!(a.stats == b.stats)) {
      out << "statistics differ: scalar\n" << a.stats << "\nwide\n" << b.stats;
      return out.str();
    }
    if (!(a.counters == b.counters)) {
      out << "counters differ: scalar\n" << a.counters << "\nwide\n" << b.counters;
      return out.str();
    }
    return "";
  }
}

template <class Shader>
std::string wide_scalar_difference(const Mesh& mesh, const Shader& shader, DrawOptions options = {.threads = 1},
                                   int width = 128, int height = 128) {
  return wide_scalar_difference(std::span<const MeshVertex>(mesh.vertices), std::span<const std::uint32_t>(mesh.indices),
                                shader, options, width, height);
}

}  // namespace glass
