// Triangle setup: perspective divide, viewport transform, snap to the sub-pixel grid,
// face culling, zero-area rejection, and the edge equations the rasterizer steps.
//
// Window coordinates: x to the right, y down (row 0 is the top row), in pixels; pixel
// (x, y) covers [x, x+1) × [y, y+1) and is sampled at its centre (x+0.5, y+0.5).
// Vertices snap to 1/256 pixel (8 fractional bits, as D3D11 and Vulkan implementations
// do), so coverage is decided by exact integer arithmetic: no two triangles sharing an
// edge can disagree about a pixel on it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>

#include "../error.hpp"
#include "clip.hpp"
#include "options.hpp"
#include "rect.hpp"

namespace glass {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelScale = std::int64_t{1} << kSubpixelBits;

// DrawOptions::subpixel_bits: fewer fractional bits snap vertices to a coarser grid (1/2^bits
// pixel), still expressed in 1/256 pixel units, so everything after the snap is unchanged and
// 8 bits is exactly the default path. An accuracy knob for teaching: at 0 bits every vertex
// jumps from pixel corner to pixel corner and slowly moving edges crawl.
inline void check_subpixel_bits(int bits) {
  if (bits < 0 || bits > kSubpixelBits)
    throw Error("draw: subpixel_bits " + std::to_string(bits) + " is out of range [0, " + std::to_string(kSubpixelBits) +
                "]");
}

// std::nearbyint(x) in the default rounding mode (to nearest, ties to even), inline: below 2^52
// adding and subtracting 2^52 leaves exactly x rounded to an integer (the addition's own
// rounding does it), so no call to libm's nearbyint, six of which were 3 % of a triangle's
// setup. Larger magnitudes (already integers) and NaN go to std::nearbyint.
inline double round_to_nearest_even(double x) {
  constexpr double k2to52 = 4503599627370496.0;
  if (x > 0 && x < k2to52) return (x + k2to52) - k2to52;
  if (x < 0 && x > -k2to52) return -((-x + k2to52) - k2to52);
  return std::nearbyint(x);  // also ±0, kept as it is
}

// x (in pixels) snapped to the nearest multiple of 1/2^bits pixel, in 1/256 pixel units. Scaling
// by a power of two is exact, so at 8 bits this is nearbyint(x · 256) · 1, the default snap.
inline std::int64_t snap_to_subpixels(double x, int bits) {
  return std::int64_t(round_to_nearest_even(x * double(std::int64_t{1} << bits))) *
         (std::int64_t{1} << (kSubpixelBits - bits));
}

// Window coordinates stay within ±kGuardBandPixels: with 8 fractional bits a snapped
// coordinate needs 28 bits, an edge function value at most 58, well inside int64.
inline constexpr double kGuardBandPixels = double(1 << 19);
inline constexpr int kMaxViewportSize = 16384;

// The guard band as a multiple of w in clip space (|x| <= g w), so that every point
// inside it lands within ±kGuardBandPixels of the window origin for any viewport Glass
// accepts (size <= kMaxViewportSize, origin within ±kMaxViewportSize).
inline float guard_band(int viewport_size) {
  return float(kGuardBandPixels / 2 / double(viewport_size));
}

// E(p) = a·p.x + b·p.y + c, in 1/256 pixel units: positive inside, zero on the edge.
struct EdgeEquation {
  std::int64_t a = 0, b = 0, c = 0;
  std::int64_t min_inside = 0;  // top-left rule: E >= 0 covers on a top or left edge, E >= 1 elsewhere
  std::int64_t at(std::int64_t x, std::int64_t y) const { return a * x + b * y + c; }
};

template <int N>
struct Triangle {
  std::array<std::array<std::int64_t, 2>, 3> window;  // snapped, in 1/256 pixel
  std::array<EdgeEquation, 3> edges;                  // edge i is opposite vertex i
  std::int64_t area2 = 0;                             // twice the area, in 1/256² pixel; > 0
  float inv_area2 = 0;
  std::array<float, 3> z{};  // window depth z/w, in [0, 1]
  std::array<float, 3> q{};  // 1/w, for perspective-correct interpolation
  std::array<Floats<N>, 3> varyings{};
  // a1 − a0 and a2 − a0 (and z1 − z0, z2 − z0): interpolating as a0 + μ1·Δ1 + μ2·Δ2
  // keeps a value that is the same at all three vertices exactly that value.
  std::array<Floats<N>, 2> varying_deltas{};
  std::array<float, 2> z_deltas{};
  Floats<N> provoking{};  // the first vertex of the original triangle, for flat interpolation
  bool front_facing = true;
  Rect bounds;  // pixels whose centres the snapped triangle's bounding box contains
};

enum class SetupResult { ok, culled, zero_area };

inline std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

// Top-left rule (D3D's): with the vertices ordered so the area is positive (clockwise
// on screen, as y points down), a top edge runs exactly horizontally to the right and
// a left edge runs up the screen.
inline bool is_top_left(std::int64_t dx, std::int64_t dy) { return (dy == 0 && dx > 0) || dy < 0; }

inline EdgeEquation make_edge(const std::array<std::int64_t, 2>& from, const std::array<std::int64_t, 2>& to) {
  const std::int64_t dx = to[0] - from[0], dy = to[1] - from[1];
  // E(p) = dx·(p.y − from.y) − dy·(p.x − from.x)
  EdgeEquation e{-dy, dx, dy * from[0] - dx * from[1], is_top_left(dx, dy) ? 0 : 1};
  return e;
}

// The edges of the snapped triangle w (positive area), edge i opposite vertex i.
inline std::array<EdgeEquation, 3> make_edges(const std::array<std::array<std::int64_t, 2>, 3>& w) {
  return {make_edge(w[1], w[2]), make_edge(w[2], w[0]), make_edge(w[0], w[1])};
}

// Whether pixel (x, y)'s centre, x·256 + 128, is inside all three edges (the top-left rule).
inline bool covers_centre(const std::array<EdgeEquation, 3>& edges, int x, int y) {
  const std::int64_t cx = std::int64_t(x) * kSubpixelScale + kSubpixelScale / 2;
  const std::int64_t cy = std::int64_t(y) * kSubpixelScale + kSubpixelScale / 2;
  return edges[0].at(cx, cy) >= edges[0].min_inside && edges[1].at(cx, cy) >= edges[1].min_inside &&
         edges[2].at(cx, cy) >= edges[2].min_inside;
}

// The pixels of a clipped polygon that snapped to one that crosses itself (draw.hpp,
// fan_apex): its fan from vertex 0, each triangle counted +1 or -1 by its winding. A pixel
// is covered where the sum, the polygon's winding number at the pixel centre, is not zero, by
// the first fan triangle of the sum's sign that covers it: so once, though the fan's triangles
// overlap. The sum across a shared edge is the same as before, since the fan is unchanged.
struct FanWinding {
  static constexpr int kMaxTriangles = kMaxClipVertices - 2;
  std::array<std::array<EdgeEquation, 3>, kMaxTriangles> edges{};
  std::array<int, kMaxTriangles> sign{};  // +1 or -1 as the triangle's area; 0 for no area
  int count = 0;

  // Whether fan triangle `fan` is the one that covers pixel (x, y).
  bool keeps(int fan, int x, int y) const {
    int winding = 0, first[2] = {-1, -1};  // the first covering triangle of sign -1, +1
    for (int j = 0; j < count; ++j) {
      if (sign[std::size_t(j)] == 0 || !covers_centre(edges[std::size_t(j)], x, y)) continue;
      winding += sign[std::size_t(j)];
      int& f = first[sign[std::size_t(j)] > 0];
      if (f < 0) f = j;
    }
    return winding != 0 && fan == first[winding > 0];
  }

  // Adds the triangle (a, b, c) of the fan, with its edges as setup_triangle makes them.
  void add(std::array<std::int64_t, 2> a, std::array<std::int64_t, 2> b, std::array<std::int64_t, 2> c) {
    const std::int64_t area2 = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (area2 < 0) std::swap(b, c);
    edges[std::size_t(count)] = make_edges({a, b, c});
    sign[std::size_t(count++)] = area2 > 0 ? 1 : area2 < 0 ? -1 : 0;
  }
};

// The clip-space point p (w >= kMinW, inside the guard band) in window coordinates, snapped to
// 1/2^subpixel_bits pixel, in 1/256 pixel units. The divide and the viewport transform in
// double: the snapped position is the correctly rounded one, and the same in every build.
inline std::array<std::int64_t, 2> snap_to_window(const vec4& p, const Rect& viewport, int subpixel_bits) {
  const double inv_w = 1.0 / double(p.w);
  const double x = viewport.x0 + (double(p.x) * inv_w + 1.0) * 0.5 * viewport.width();
  const double y = viewport.y0 + (1.0 - double(p.y) * inv_w) * 0.5 * viewport.height();
  GLASS_DCHECK(std::abs(x) <= 2 * kGuardBandPixels && std::abs(y) <= 2 * kGuardBandPixels,
               "window (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the guard band");
  return {snap_to_subpixels(x, subpixel_bits), snap_to_subpixels(y, subpixel_bits)};
}

// What setup needs of one vertex, computed once per vertex of a draw (snap_vertex), since a
// vertex of a mesh is shared by about six triangles: its snapped window position, depth and 1/w,
// exactly as setup_triangle computes them, and whether a triangle of three such vertices is
// drawn as it is. For the 6.5M-triangle sphere that halves the divides and the snaps.
struct SnappedVertex {
  std::array<std::int32_t, 2> window{};  // snapped, in 1/256 pixel (inside the guard band: 28 bits)
  float z = 0, q = 0;                    // window depth z/w in [0, 1], and 1/w
  // Finite, inside every clip plane, and w >= 2^-32: a triangle of three such vertices is not
  // rescaled (rescale_tiny_w leaves it), not clipped, and sets up from these values alone.
  bool simple = false;
};

inline constexpr float kRescaledBelowW = 0x1p-32f;  // rescale_tiny_w scales a triangle whose |w| are all below this

// The clip-space point p's window depth and 1/w, as setup stores them.
inline float window_depth(const vec4& p) { return float(std::clamp(double(p.z) * (1.0 / double(p.w)), 0.0, 1.0)); }
inline float inverse_w(const vec4& p) { return float(1.0 / double(p.w)); }

inline SnappedVertex snap_vertex(const vec4& p, const ClipPlanes& planes, const Rect& viewport, int subpixel_bits) {
  SnappedVertex s;
  s.simple = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w) &&
             p.w >= kRescaledBelowW && outcode(planes, p) == 0;
  if (!s.simple) return s;  // its triangles take the whole path: assembly, rescaling, clipping, setup
  const auto w = snap_to_window(p, viewport, subpixel_bits);
  s.window = {std::int32_t(w[0]), std::int32_t(w[1])};
  s.z = window_depth(p);
  s.q = inverse_w(p);
  return s;
}

// Setup's first half, from the vertices' window positions, depths and 1/w in t.window, t.z and
// t.q: the area, face culling and zero-area rejection, the winding made positive, the edges and
// the bounds. `swapped` says whether vertices 1 and 2 traded places, for setup_varyings.
template <int N>
SetupResult setup_geometry(Triangle<N>& t, Cull cull, bool& swapped) {
  const auto& w = t.window;
  t.area2 = (w[1][0] - w[0][0]) * (w[2][1] - w[0][1]) - (w[2][0] - w[0][0]) * (w[1][1] - w[0][1]);
  if (t.area2 == 0) return SetupResult::zero_area;
  // Counter-clockwise in NDC (y up) is clockwise on screen (y down): negative area here.
  t.front_facing = t.area2 < 0;
  if ((cull == Cull::back && !t.front_facing) || (cull == Cull::front && t.front_facing)) return SetupResult::culled;
  swapped = t.area2 < 0;
  if (swapped) {  // rasterize every triangle with positive area: swap b and c
    std::swap(t.window[1], t.window[2]);
    std::swap(t.z[1], t.z[2]);
    std::swap(t.q[1], t.q[2]);
    t.area2 = -t.area2;
  }
  t.inv_area2 = float(1.0 / double(t.area2));
  for (int i = 0; i < 2; ++i) t.z_deltas[i] = t.z[i + 1] - t.z[0];
  t.edges = make_edges(t.window);
  // Pixel x is a candidate when its centre, x·256 + 128, lies in [min, max].
  const auto lo = [](std::int64_t m) { return int(floor_div(m - kSubpixelScale / 2 + kSubpixelScale - 1, kSubpixelScale)); };
  const auto hi = [](std::int64_t m) { return int(floor_div(m - kSubpixelScale / 2, kSubpixelScale)) + 1; };
  t.bounds = {lo(std::min({w[0][0], w[1][0], w[2][0]})), lo(std::min({w[0][1], w[1][1], w[2][1]})),
              hi(std::max({w[0][0], w[1][0], w[2][0]})), hi(std::max({w[0][1], w[1][1], w[2][1]}))};
  return SetupResult::ok;
}

// Setup's second half: the varyings of vertices a, b and c (in setup_geometry's order once
// `swapped` is applied), their deltas, and the provoking vertex's for flat interpolation.
template <int N>
void setup_varyings(Triangle<N>& t, const std::type_identity_t<Floats<N>>& a, const std::type_identity_t<Floats<N>>& b,
                    const std::type_identity_t<Floats<N>>& c, const std::type_identity_t<Floats<N>>& provoking,
                    bool swapped) {
  t.varyings = {a, swapped ? c : b, swapped ? b : c};
  t.provoking = provoking;
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < N; ++k) t.varying_deltas[i][k] = t.varyings[i + 1][k] - t.varyings[0][k];
}

// Sets up the triangle (a, b, c), already clipped, with `provoking` the original
// triangle's first vertex. The winding is the one the vertex stage produced. Vertices snap
// to 1/2^subpixel_bits pixel (DrawOptions::subpixel_bits; 8, the default, is 1/256).
template <int N>
SetupResult setup_triangle(const ClipVertex<N>& a, const ClipVertex<N>& b, const ClipVertex<N>& c,
                           const std::type_identity_t<Floats<N>>& provoking, const Rect& viewport, Cull cull, Triangle<N>& t,
                           int subpixel_bits = kSubpixelBits) {
  const ClipVertex<N>* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    const vec4& p = v[i]->position;
    GLASS_DCHECK(p.w >= kMinW, "clip w = " + std::to_string(p.w) + ": the clipper let through a vertex behind the eye");
    t.window[i] = snap_to_window(p, viewport, subpixel_bits);
    t.z[i] = window_depth(p);
    t.q[i] = inverse_w(p);
  }
  bool swapped = false;
  const SetupResult r = setup_geometry(t, cull, swapped);
  if (r == SetupResult::ok) setup_varyings(t, a.varyings, b.varyings, c.varyings, provoking, swapped);
  return r;
}

}  // namespace glass
