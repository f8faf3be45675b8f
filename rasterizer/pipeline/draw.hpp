// draw<Shader>(): the whole pipeline, one stage a call, in the order of docs/pipeline.md's
// diagram (vertex stage, assembly, clipping, setup, tiles, rasterization, depth,
// interpolation, fragment stage, write).
#pragma once

#include <bit>
#include <optional>
#include <span>
#include <type_traits>

#include "../error.hpp"
#include "../mesh.hpp"
#include "assemble.hpp"
#include "clip.hpp"
#include "counters.hpp"
#include "debug_break.hpp"
#include "depth.hpp"
#include "fragment_stage.hpp"
#include "inline.hpp"
#include "interpolate.hpp"
#include "options.hpp"
#include "rasterize_halfspace.hpp"
#include "rasterize_scanline.hpp"
#include "render_target.hpp"
#include "setup.hpp"
#include "shader.hpp"
#include "stats.hpp"
#include "tiles.hpp"
#include "trace.hpp"
#include "trace_record.hpp"
#include "vertex_stage.hpp"
#include "wide_fragment.hpp"

namespace glass {

// The viewport (where NDC lands) and the pixels a draw may write (viewport ∩ scissor ∩ target).
inline Rect draw_viewport(const RenderTarget& target, const DrawOptions& options) {
  const Rect vp = options.viewport.value_or(target.rect());
  // In 64 bits: x1 − x0 and |x0| overflow int for INT_MIN (tests/settings_table_test.cpp).
  const std::int64_t width = std::int64_t(vp.x1) - vp.x0, height = std::int64_t(vp.y1) - vp.y0;
  const auto outside = [](std::int64_t v) { return v < -kMaxViewportSize || v > kMaxViewportSize; };
  if (width < 1 || height < 1 || width > kMaxViewportSize || height > kMaxViewportSize || outside(vp.x0) ||
      outside(vp.y0))
    throw Error("draw: viewport [" + std::to_string(vp.x0) + ", " + std::to_string(vp.x1) + ") x [" +
                std::to_string(vp.y0) + ", " + std::to_string(vp.y1) + ") is out of range");
  return vp;
}

inline Rect draw_pixels(const RenderTarget& target, const Rect& viewport, const DrawOptions& options) {
  Rect r = intersect(target.rect(), viewport);
  if (options.scissor) r = intersect(r, *options.scissor);
  return r;
}

// Which vertex of a clipped polygon its fan starts from. The polygon is convex, but its
// vertices snap to the subpixel grid, and where three of them are nearly in line (a vertex
// 1e-7 from the near plane, beside the cut points on that plane) the middle one can snap
// past the line: the fan from vertex 0 then holds a triangle of the opposite winding, a sliver
// that covers a pixel centre a second time (tests/property_test.cpp found one in 100,000).
// - A polygon with one such reflex vertex is still star-shaped from it, so the fan starts at the
//   first vertex from which every fan triangle keeps the polygon's winding (or is degenerate):
//   vertex 0 for every polygon that stays convex when snapped, so those keep their bits.
// - A polygon star-shaped from none of its vertices has snapped to one that crosses itself (a
//   needle from the centre of the viewport to the guard band, its five vertices within 0.01
//   pixel of one line). Its fan from vertex 0 is drawn, with `winding` filled in: each pixel is
//   then covered by its winding number (setup.hpp, FanWinding), once or not at all. Another
//   fan, the convex hull or ears would each move the polygon's edges off the edges its
//   neighbours share (tests/property_test.cpp's tetrahedra showed cracks); this fan does not.
template <int N>
int fan_apex(const ClipPolygon<N>& polygon, const Rect& viewport, int subpixel_bits, std::optional<FanWinding>& winding) {
  const int n = polygon.count;
  std::array<std::array<std::int64_t, 2>, kMaxClipVertices> w;
  for (int i = 0; i < n; ++i) w[std::size_t(i)] = snap_to_window(polygon.vertices[std::size_t(i)].position, viewport, subpixel_bits);
  const auto cross = [&](int a, int b, int c) {  // twice the signed area of (a, b, c): < 2^57 each
    const auto& p = w[std::size_t(a)];
    const auto& q = w[std::size_t(b)];
    const auto& r = w[std::size_t(c)];
    return (q[0] - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (q[1] - p[1]);
  };
  std::int64_t total = 0;  // the fan from 0's signed areas sum to the polygon's (< 2^61 for 10 vertices)
  for (int k = 1; k + 1 < n; ++k) total += cross(0, k, k + 1);
  for (int apex = 0; apex < n; ++apex) {
    bool same_winding = true;
    for (int k = 1; k + 1 < n && same_winding; ++k) {
      const std::int64_t c = cross(apex, (apex + k) % n, (apex + k + 1) % n);
      same_winding = total > 0 ? c >= 0 : c <= 0;
    }
    if (same_winding) return apex;
  }
  winding.emplace();
  for (int k = 1; k + 1 < n; ++k) winding->add(w[0], w[std::size_t(k)], w[std::size_t(k + 1)]);
  return 0;
}

// Counts setup's result in `stats`, and says whether the triangle goes on to the rasterizer: kept
// by setup, and its bounds hold a pixel centre (one between pixel centres is counted as
// rasterized, but the rasterizer would find nothing in it).
template <int N>
bool count_setup(SetupResult setup, const Triangle<N>& t, DrawStats& stats) {
  if (setup == SetupResult::culled) ++stats.triangles_culled;
  if (setup == SetupResult::zero_area) ++stats.triangles_zero_area;
  if (setup != SetupResult::ok) return false;
  ++stats.triangles_rasterized;
  return !t.bounds.empty();
}

// Primitive assembly, clipping and setup of input triangle i: calls emit(t, fan, clipped, winding)
// for each triangle of the clipped polygon's fan that setup keeps and whose bounds hold a pixel
// centre (winding: null, or the polygon's FanWinding, which the fan's pixels go through).
// `snapped` holds snap_vertex of each shaded vertex: a triangle of three simple vertices (nearly
// every one of a mesh in view) sets up from them, and its varyings are read only once it is
// known to face the right way and to hold a pixel centre; the others take assembly, rescaling
// and clipping. Both give the same triangle, bit for bit.
template <class V, class Emit>
void set_up_primitive(const std::vector<VertexOut<V>>& shaded, std::span<const SnappedVertex> snapped,
                      std::span<const std::uint32_t> indices, std::size_t i, const ClipPlanes& planes,
                      const Rect& viewport, Cull cull, int subpixel_bits, DrawStats& stats, Emit&& emit) {
  constexpr int N = varying_count<V>;
  const std::uint32_t i0 = indices[3 * i], i1 = indices[3 * i + 1], i2 = indices[3 * i + 2];
  if (snapped[i0].simple && snapped[i1].simple && snapped[i2].simple) [[likely]] {
    ++stats.triangles_in;
    Triangle<N> t;
    const SnappedVertex* v[3] = {&snapped[i0], &snapped[i1], &snapped[i2]};
    for (int k = 0; k < 3; ++k) {
      t.window[std::size_t(k)] = {v[k]->window[0], v[k]->window[1]};
      t.z[std::size_t(k)] = v[k]->z;
      t.q[std::size_t(k)] = v[k]->q;
    }
    bool swapped = false;
    if (!count_setup(setup_geometry(t, cull, swapped), t, stats)) return;
    const Floats<N> a = to_floats(shaded[i0].varyings);
    setup_varyings(t, a, to_floats(shaded[i1].varyings), to_floats(shaded[i2].varyings), a, swapped);
    emit(t, 0, false, nullptr);
    return;
  }
  auto corners = assemble_triangle(shaded, indices, i);  // primitive assembly
  ++stats.triangles_in;
  if (!is_finite(corners[0].position) || !is_finite(corners[1].position) || !is_finite(corners[2].position)) {
    ++stats.triangles_nonfinite;
    return;
  }
  rescale_tiny_w(corners);  // homogeneous: the same triangle, with w clear of the w >= kMinW plane
  ClipPolygon<N> polygon;  // clip
  const ClipResult clipped = clip_triangle(corners[0], corners[1], corners[2], planes, polygon);
  if (clipped == ClipResult::outside) {
    ++stats.triangles_outside;
    return;
  }
  if (clipped == ClipResult::clipped) ++stats.triangles_clipped;
  // Only for a polygon that snapped to one crossing itself: an optional, since a FanWinding is
  // 800 bytes, and zeroing one for every triangle cost Sphere400kPhong 6 % at 1 thread.
  std::optional<FanWinding> winding;
  const int n = polygon.count, apex = n > 3 ? fan_apex(polygon, viewport, subpixel_bits, winding) : 0;
  for (int k = 1; k + 1 < n; ++k) {  // the clipped polygon as a fan
    Triangle<N> t;                   // setup
    const SetupResult setup = setup_triangle(polygon.vertices[std::size_t(apex)], polygon.vertices[std::size_t((apex + k) % n)],
                                             polygon.vertices[std::size_t((apex + k + 1) % n)], corners[0].varyings, viewport,
                                             cull, t, subpixel_bits);
    if (!count_setup(setup, t, stats)) continue;
    emit(t, k - 1, clipped == ClipResult::clipped, winding ? &*winding : nullptr);
  }
}

// The rasterizer DrawOptions::rasterizer names; both cover the same pixels with the same values.
template <int N, class Emit>
void rasterize(const Triangle<N>& t, const Rect& rect, Rasterizer rasterizer, Emit&& emit) {
  if (rasterizer == Rasterizer::scanline)
    rasterize_scanline(t, rect, emit);
  else
    rasterize_halfspace(t, rect, emit);
}

// Rasterizes one set-up triangle within `rect`, and per covered pixel the depth test,
// interpolation, the fragment shader and the write (process_fragment).
template <class Shader, class V = varyings_of<Shader>>
void rasterize_and_shade(RenderTarget& target, const Shader& shader, const SetUpTriangle<varying_count<V>>& s,
                         const Rect& rect, const DrawOptions& options, bool depth_test,
                         const std::vector<VertexOut<V>>& shaded, std::span<const std::uint32_t> indices,
                         DrawStats& stats) {
  const auto fragment = [&](int x, int y, const EdgeValues& e) GLASS_INLINE_FRAGMENT {
    FragmentTrace* trace = nullptr;
    if (options.trace && x == options.trace->pixel.x && y == options.trace->pixel.y) [[unlikely]] {
      auto corners = assemble_triangle(shaded, indices, s.primitive);
      rescale_tiny_w(corners);
      trace = &begin_fragment_trace(*options.trace, options.label, s.primitive, s.fan, s.clipped, corners, s.triangle);
    }
    process_fragment(target, shader, s.triangle, x, y, e, options, depth_test, s.primitive, stats, trace);
  };
  if (s.winding) [[unlikely]] {  // a polygon that snapped to one crossing itself: its winding's pixels
    rasterize(s.triangle, rect, options.rasterizer, [&](int x, int y, const EdgeValues& e) {
      if (s.winding->keeps(s.fan, x, y)) fragment(x, y, e);
    });
    return;
  }
  rasterize(s.triangle, rect, options.rasterizer, fragment);
}

// A block with fewer covered pixels than this goes through the scalar path pixel by pixel:
// eight lanes cost about three scalar fragments (QuadPhong: 2.9x faster wide at 8 of 8), so a
// small triangle's block of one to three pixels is cheaper one pixel at a time. The same bits
// either way; only the time differs. Measured at 1 thread, thresholds 1, 2, 3, 4, 6 and 9 (9:
// every block scalar), ms: Sphere400kPhong 110, 104, 107, 101, 104, 108; SpherePhongTrilinear
// 108, 99, 99, 98, 105, 135; SphereGouraudTexture 82, 74, 76, 75, 82, 99 (before quads were packed).
inline constexpr int kWideMinCovered = 4;

// The same, in blocks of two quads through the wide path (wide_fragment.hpp): the same pixels,
// values and counts. A block with one covered quad is paired with the next such (QuadPacker),
// for a shader with varyings.
template <class Shader, class V = varyings_of<Shader>>
void rasterize_and_shade_wide(RenderTarget& target, const Shader& shader, const SetUpTriangle<varying_count<V>>& s,
                              const Rect& rect, const DrawOptions& options, bool depth_test, DrawStats& stats) {
  auto shade = [&](const QuadBlock& b) GLASS_INLINE_FRAGMENT {
    if (std::popcount(b.covered) >= kWideMinCovered) {
      process_block(target, shader, s.triangle, b, options, depth_test, s.primitive, stats);
      return;
    }
    for (std::uint32_t bits = b.covered; bits; bits &= bits - 1) {
      const int lane = std::countr_zero(bits);
      const EdgeValues e{b.edge[0][std::size_t(lane)], b.edge[1][std::size_t(lane)], b.edge[2][std::size_t(lane)]};
      process_fragment(target, shader, s.triangle, b.x(lane), b.y(lane), e, options, depth_test, s.primitive, stats,
                       nullptr);
    }
  };
  // Packing pays where a fragment costs something: at 1 thread it took the Phong + trilinear
  // sphere from 104/101/104 ms to 95/90/93 (with the texel gather) and the normal-mapped one from
  // 119/113/118 to 103/106/108, but made the flat-colour sphere, whose shader has no varyings
  // and costs next to nothing a pixel, slower (33.0/32.9/33.4 to 37.5/34.0/36.1): there a
  // block's fixed cost is all its cost, and the pixels of two lone quads are cheaper one by one.
  if constexpr (varying_count<V> == 0) {
    rasterize_quads(s.triangle, rect, shade);
  } else {
    QuadPacker<decltype(shade)> packer(shade);
    rasterize_quads(s.triangle, rect, packer);
    packer.finish();
  }
}

// Whether draw() takes the wide path (DrawOptions::shading says when).
template <class Shader>
bool takes_wide_path(const DrawOptions& options, int threads) {
  if constexpr (!has_wide_fragment<Shader>) {
    return false;
  } else {
    if (options.trace || options.rasterizer != Rasterizer::halfspace || detail::break_at.x >= 0) return false;
    if (options.shading == ShadingPath::scalar) return false;
    // automatic: not in the single-threaded mode, and not in an unoptimised (Debug) build, the
    // build to step through, where std::experimental::simd's layers of inline functions stay
    // calls and the wide path is the slower one (a Phong sphere at -O0: 1227 ms wide, 550 scalar).
#if defined(__OPTIMIZE__)
    constexpr bool optimised = true;
#else
    constexpr bool optimised = false;
#endif
    return options.shading == ShadingPath::wide || (threads != 1 && optimised);
  }
}

template <class Shader, class Vertex>
DrawStats draw(RenderTarget& target, std::span<const Vertex> vertices, std::span<const std::uint32_t> indices,
               const Shader& shader, const DrawOptions& options = {}) {
  static_assert(requires { typename Shader::Varyings; },
                "a shader declares its varyings: struct Varyings { ... };, or, written once over the lane type, "
                "template <class F> struct VaryingsOf { ... }; using Varyings = VaryingsOf<float>;");
  using V = varyings_of<Shader>;
  constexpr int N = varying_count<V>;
  static_assert(check_varyings<V>());
  static_assert(std::is_same_v<decltype(shader.vertex(vertices[0])), VertexOut<V>>,
                "the shader's vertex(const Vertex&) must return glass::VertexOut<Varyings>");
  static_assert(std::is_same_v<decltype(shader.fragment(std::declval<const Fragment<V>&>())), std::optional<vec4>>,
                "the shader's fragment(const glass::Fragment<Varyings>&) must return std::optional<glm::vec4>");
  static_assert(check_wide_fragment<Shader>());

  check_indices(indices, vertices.size());
  const Rect viewport = draw_viewport(target, options);
  const Rect pixels = draw_pixels(target, viewport, options);
  const ClipPlanes planes = make_clip_planes(guard_band(viewport.width()), guard_band(viewport.height()));
  const bool depth_test = options.depth_test && target.has_depth();
  const int threads = resolve_threads(options.threads);
  check_tile_size(options.tile_size);
  check_subpixel_bits(options.subpixel_bits);
  const TileGrid grid(pixels, options.tile_size);
  if (threads != 1) check_tile_count(grid);  // the single-threaded mode has no tiles
  const std::size_t triangle_count = indices.size() / 3;
  DrawStats stats;

  // vertex stage, into memory kept from this thread's last draw with these varyings (tiles.hpp)
  // and each vertex snapped to the window (setup.hpp's snap_vertex), kept as well
  auto& shaded = kept_for_next_draw<std::vector<VertexOut<V>>>();
  auto& snapped = kept_for_next_draw<std::vector<SnappedVertex>>();
  snapped.resize(vertices.size());
  run_vertex_stage(vertices, shader, threads, shaded, [&](std::size_t v, const VertexOut<V>& out) {
    snapped[v] = snap_vertex(out.clip_position, planes, viewport, options.subpixel_bits);
  });
  stats.vertices_shaded = shaded.size();
  const auto set_up = [&](std::size_t i, DrawStats& s, auto&& emit) {  // assemble, clip, set up
    set_up_primitive(shaded, std::span<const SnappedVertex>(snapped), indices, i, planes, viewport, options.cull,
                     options.subpixel_bits, s, emit);
  };
  const bool wide = takes_wide_path<Shader>(options, threads);
  const auto shade = [&](const SetUpTriangle<N>& t, const Rect& rect, DrawStats& s) {  // rasterize, shade, write
    if constexpr (has_wide_fragment<Shader>)
      if (wide && !t.winding) return rasterize_and_shade_wide(target, shader, t, rect, options, depth_test, s);
    rasterize_and_shade(target, shader, t, rect, options, depth_test, shaded, indices, s);
  };
  if (threads == 1) {  // the single-threaded mode: one triangle after the other, through every stage
    for (std::size_t i = 0; i < triangle_count; ++i)
      set_up(i, stats, [&](const Triangle<N>& t, int fan, bool clipped, const FanWinding* winding) {
        shade(SetUpTriangle<N>{t, std::uint32_t(i), fan, clipped, winding}, pixels, stats);
      });
  } else {  // tiles.hpp: set up and bin in parallel, then the tiles in parallel
    stats += draw_tiled<N>(triangle_count, grid, threads, set_up, shade);
  }
  counters().varying_floats_interpolated += stats.fragments_shaded * std::uint64_t(N);
  if (options.trace) ++options.trace->draws;
  return stats;
}

template <class Shader, class Vertex>
DrawStats draw(RenderTarget& target, const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices,
               const Shader& shader, const DrawOptions& options = {}) {
  return draw(target, std::span<const Vertex>(vertices), std::span<const std::uint32_t>(indices), shader, options);
}

template <class Shader>
DrawStats draw(RenderTarget& target, const Mesh& mesh, const Shader& shader, const DrawOptions& options = {}) {
  return draw(target, std::span<const MeshVertex>(mesh.vertices), std::span<const std::uint32_t>(mesh.indices), shader,
              options);
}

}  // namespace glass

// The library's own shaders (PhongShader, GouraudShader, FlatShader, LitTextureShader, both
// normal-mapping shaders, TangentFrameDebugShader, PbrShader) are drawn by draw<> instances
// compiled once, into the library (rasterizer/shading/shaders/library_draws_*.cpp): an optimised
// program that draws a PhongShader links that instance instead of compiling the whole pipeline
// again, several seconds of compile time per shader and translation unit. An unoptimised one
// (-O0: a Debug build, the program a student steps through in gdb) compiles its own, with its
// own debug information; so does one built with GLASS_COMPILE_EVERY_DRAW defined. A shader's
// header declares its instance with GLASS_DRAW_IN_LIBRARY; the library's .cpp defines it with
// GLASS_DRAW_INSTANCE. (A user's own shader is drawn by the instance its program compiles.)
#define GLASS_DRAW_SIGNATURE(Shader)                                                                    \
  DrawStats draw<Shader, MeshVertex>(RenderTarget&, std::span<const MeshVertex>, std::span<const std::uint32_t>, \
                                     const Shader&, const DrawOptions&)
#if defined(__OPTIMIZE__) && !defined(GLASS_COMPILE_EVERY_DRAW)
#define GLASS_DRAW_IN_LIBRARY(Shader) extern template GLASS_DRAW_SIGNATURE(Shader)
#else
#define GLASS_DRAW_IN_LIBRARY(Shader) static_assert(true)
#endif
#define GLASS_DRAW_INSTANCE(Shader) template GLASS_DRAW_SIGNATURE(Shader)
