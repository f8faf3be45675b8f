// Homogeneous clipping, in clip space before the divide by w (Sutherland and Hodgman,
// "Reentrant polygon clipping", 1974; Blinn and Newell, "Clipping using homogeneous
// coordinates", 1978).
//
// A clip-space point p = (x, y, z, w) is inside plane (n, offset) when dot(n, p) + offset >= 0.
// The planes:
//   w >= kMinW          nothing reaches the divide with w <= 0 (a vertex behind the eye)
//   z >= 0, z <= w      near and far (depth runs over [0, 1]: see math.hpp)
//   |x| <= g_x w, |y| <= g_y w   the guard band: keeps snapped window coordinates inside
//                                 the fixed-point range (see setup.hpp); g >= 1, so the
//                                 view volume itself is never cut at the sides
// Varyings are interpolated linearly in clip space along cut edges, which is
// perspective-correct because clip space is before the divide.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "varyings.hpp"

namespace glass {

template <int N>
struct ClipVertex {
  vec4 position;  // clip space
  Floats<N> varyings;
};

inline constexpr int kClipPlaneCount = 7;
inline constexpr int kMaxClipVertices = 3 + kClipPlaneCount;  // each plane adds at most one vertex
inline constexpr float kMinW = 1e-20f;

struct ClipPlane {
  vec4 normal;
  float offset = 0;
  float distance(const vec4& p) const { return normal.x * p.x + normal.y * p.y + normal.z * p.z + normal.w * p.w + offset; }
};

// The clip volume: its planes, and the guard band they were made from.
struct ClipPlanes {
  float guard_x = 1, guard_y = 1;
  std::array<ClipPlane, kClipPlaneCount> planes;
  const ClipPlane& operator[](int i) const { return planes[std::size_t(i)]; }
};

inline ClipPlanes make_clip_planes(float guard_x, float guard_y) {
  return {guard_x, guard_y, {{
      {{0, 0, 0, 1}, -kMinW},
      {{0, 0, 1, 0}},         // near: z >= 0
      {{0, 0, -1, 1}},        // far: z <= w
      {{1, 0, 0, guard_x}},   // x >= -g_x w
      {{-1, 0, 0, guard_x}},  // x <=  g_x w
      {{0, 1, 0, guard_y}},   // y >= -g_y w
      {{0, -1, 0, guard_y}},  // y <=  g_y w
  }}};
}

template <int N>
struct ClipPolygon {
  std::array<ClipVertex<N>, kMaxClipVertices> vertices;
  int count = 0;
};

enum class ClipResult { inside, outside, clipped };

// Which planes a point is outside of, one bit per plane (Cohen and Sutherland's outcode).
inline unsigned outcode(const ClipPlanes& planes, const vec4& p) {
  unsigned code = 0;
  for (int i = 0; i < kClipPlaneCount; ++i)
    if (!(planes[i].distance(p) >= 0)) code |= 1u << i;
  return code;
}

// The point where edge inside→outside crosses the plane, d_in >= 0 > d_out. Computed from
// the inside end, so the two triangles sharing an edge cut it at the same point, bit for bit;
// except when the inside end is more than 2^16 times farther from the plane than the outside
// end: t = d_in / (d_in − d_out) then rounds towards 1 (to 1 exactly past 2^24) and the "cut"
// lands beyond the plane, on the outside vertex, so it is computed from the outside end
// instead. Which end is used depends only on the edge and the plane, never on the triangle,
// so shared edges still cut identically.
template <int N>
ClipVertex<N> intersect_edge(const ClipVertex<N>& in, const ClipVertex<N>& out, float d_in, float d_out) {
  ClipVertex<N> v;
  if (d_out < 0 && d_in > -d_out * 0x1p16f) {
    const float s = d_out / (d_out - d_in);  // from the outside end: small, exact enough
    v.position = out.position + s * (in.position - out.position);
    for (int k = 0; k < N; ++k) v.varyings[k] = out.varyings[k] + s * (in.varyings[k] - out.varyings[k]);
    return v;
  }
  const float t = d_in / (d_in - d_out);
  v.position = in.position + t * (out.position - in.position);
  for (int k = 0; k < N; ++k) v.varyings[k] = in.varyings[k] + t * (out.varyings[k] - in.varyings[k]);
  return v;
}

// The same cut in double, for the edges where float overflows: a finite vertex can lie
// beyond float's range from a plane (w = 5e36 against a guard band of g = 8192: g·w = 4e40)
// or from the other end (x from −3e38 to 3e38), and the float cut is then NaN. In double
// nothing overflows (|distance| <= 3.4e38 · (1 + g) < 1e308), and the cut point lies between
// the edge's ends (t in [0, 1]), so it is finite again as a float.
template <int N>
ClipVertex<N> intersect_edge_wide(const ClipVertex<N>& in, const ClipVertex<N>& out, const ClipPlane& plane) {
  const auto distance = [&](const vec4& p) {
    return double(plane.normal.x) * p.x + double(plane.normal.y) * p.y + double(plane.normal.z) * p.z +
           double(plane.normal.w) * p.w + double(plane.offset);
  };
  const double d_in = distance(in.position), d_out = distance(out.position);
  const double t = d_in / (d_in - d_out);
  ClipVertex<N> v;
  for (int k = 0; k < 4; ++k)
    v.position[k] = float(double(in.position[k]) + t * (double(out.position[k]) - double(in.position[k])));
  for (int k = 0; k < N; ++k)
    v.varyings[k] = float(double(in.varyings[k]) + t * (double(out.varyings[k]) - double(in.varyings[k])));
  return v;
}

// intersect_edge, falling back to intersect_edge_wide where float overflowed (every finite
// input takes the float path bit for bit as before; only NaN or infinite results take the other).
template <int N>
ClipVertex<N> cut_edge(const ClipPlane& plane, const ClipVertex<N>& in, const ClipVertex<N>& out, float d_in,
                       float d_out) {
  ClipVertex<N> v = intersect_edge(in, out, d_in, d_out);
  bool finite = std::isfinite(d_in) && std::isfinite(d_out);
  for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(v.position[k]);
  for (int k = 0; k < N; ++k) finite = finite && std::isfinite(v.varyings[k]);
  return finite ? v : intersect_edge_wide(in, out, plane);
}

// One Sutherland-Hodgman pass: keeps the part of `in` inside `plane`.
// In exact arithmetic a convex polygon gains at most one vertex a plane, which is what
// kMaxClipVertices counts. Rounded cut points can make it slightly non-convex, or degenerate
// (a cut from x = −4e37 onto a w = 0 vertex lands on (0, 0, 0, 0), whose distance to every
// plane is 0), and then a pass can cross its plane more than twice: vertices beyond the
// capacity are dropped. Each vertex kept is inside the planes passed so far, so the polygon
// still is (found by fuzz/, the rasterizer target: it overflowed the array).
template <int N>
void clip_polygon_against(const ClipPlane& plane, const ClipPolygon<N>& in, ClipPolygon<N>& out) {
  out.count = 0;
  const auto keep = [&out](const ClipVertex<N>& v) {
    if (out.count < kMaxClipVertices) out.vertices[out.count++] = v;
  };
  for (int i = 0; i < in.count; ++i) {
    const ClipVertex<N>& a = in.vertices[i];
    const ClipVertex<N>& b = in.vertices[(i + 1) % in.count];
    const float da = plane.distance(a.position), db = plane.distance(b.position);
    const bool a_in = da >= 0, b_in = db >= 0;
    if (a_in) keep(a);
    if (a_in && !b_in) keep(cut_edge(plane, a, b, da, db));
    if (!a_in && b_in) keep(cut_edge(plane, b, a, db, da));
  }
}

// Each cut point is rounded to float, so it can land a rounding error outside a plane
// that was cut before it: a point cut at w = kMinW from w = 1 comes out with w = 0 (kMinW
// is far below float's resolution at 1), and setup's divide by w then gives infinities and
// overflows the fixed-point window coordinates. So the vertices of a cut polygon are moved
// onto the closed volume, which changes a clip-space coordinate by no more than that
// rounding error. It is a function of the vertex alone, so two triangles sharing an edge
// still agree on its cut points bit for bit.
inline vec4 clamp_to_volume(const ClipPlanes& planes, vec4 p) {
  const float gx = planes.guard_x, gy = planes.guard_y;
  p.w = std::max(p.w, kMinW);
  p.z = std::clamp(p.z, 0.0f, p.w);
  p.x = std::clamp(p.x, -(gx * p.w), gx * p.w);
  p.y = std::clamp(p.y, -(gy * p.w), gy * p.w);
  return p;
}

// Homogeneous coordinates name the same point when scaled by any positive factor, but the
// plane w >= kMinW is absolute: a triangle whose every |w| is below kMinW (all three points
// possibly in front of the eye) would be dropped whole, unlike the same triangle scaled up.
// So a triangle whose largest |w| is below 2^-32 is first scaled by a power of two, which
// is exact in float, to bring that w into [1, 2) (less if a coordinate would overflow).
// Ordinary triangles are left exactly as they are.
template <int N>
void rescale_tiny_w(std::array<ClipVertex<N>, 3>& v) {
  float max_w = 0, max_all = 0;
  for (const ClipVertex<N>& c : v)
    for (int k = 0; k < 4; ++k) {
      max_all = std::max(max_all, std::abs(c.position[k]));
      if (k == 3) max_w = std::max(max_w, std::abs(c.position[k]));
    }
  if (!(max_w < 0x1p-32f) || max_w == 0) return;
  int e_w = 0, e_all = 0;
  std::frexp(max_w, &e_w);  // max_w < 2^e_w
  std::frexp(max_all, &e_all);
  const int scale = std::min(1 - e_w, 127 - e_all);
  if (scale <= 0) return;  // a coordinate near float's top: no room to scale up
  for (ClipVertex<N>& c : v)
    for (int k = 0; k < 4; ++k) c.position[k] = std::ldexp(c.position[k], scale);
}

// Clips triangle (a, b, c) to the planes. `out` receives the convex polygon that
// remains (the triangle itself when it is inside), in the triangle's winding.
template <int N>
ClipResult clip_triangle(const ClipVertex<N>& a, const ClipVertex<N>& b, const ClipVertex<N>& c,
                         const ClipPlanes& planes, ClipPolygon<N>& out) {
  const unsigned ca = outcode(planes, a.position), cb = outcode(planes, b.position), cc = outcode(planes, c.position);
  out.vertices[0] = a, out.vertices[1] = b, out.vertices[2] = c;
  out.count = 3;
  if ((ca | cb | cc) == 0) return ClipResult::inside;
  if ((ca & cb & cc) != 0) {
    out.count = 0;
    return ClipResult::outside;
  }
  ClipPolygon<N> scratch;
  for (int i = 0; i < kClipPlaneCount && out.count > 0; ++i) {
    if (((ca | cb | cc) & (1u << i)) == 0) continue;
    clip_polygon_against(planes[i], out, scratch);
    out.count = scratch.count;
    for (int k = 0; k < scratch.count; ++k) out.vertices[k] = scratch.vertices[k];
  }
  if (out.count < 3) {
    out.count = 0;
    return ClipResult::outside;
  }
  for (int k = 0; k < out.count; ++k) out.vertices[k].position = clamp_to_volume(planes, out.vertices[k].position);
  return ClipResult::clipped;
}

}  // namespace glass
