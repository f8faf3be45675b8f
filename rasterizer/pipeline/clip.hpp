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

// The point where edge inside→outside crosses the plane, d_in >= 0 > d_out. Always
// computed from the inside end, so the two triangles sharing an edge cut it at the
// same point, bit for bit.
template <int N>
ClipVertex<N> intersect_edge(const ClipVertex<N>& in, const ClipVertex<N>& out, float d_in, float d_out) {
  const float t = d_in / (d_in - d_out);
  ClipVertex<N> v;
  v.position = in.position + t * (out.position - in.position);
  for (int k = 0; k < N; ++k) v.varyings[k] = in.varyings[k] + t * (out.varyings[k] - in.varyings[k]);
  return v;
}

// One Sutherland-Hodgman pass: keeps the part of `in` inside `plane`.
template <int N>
void clip_polygon_against(const ClipPlane& plane, const ClipPolygon<N>& in, ClipPolygon<N>& out) {
  out.count = 0;
  for (int i = 0; i < in.count; ++i) {
    const ClipVertex<N>& a = in.vertices[i];
    const ClipVertex<N>& b = in.vertices[(i + 1) % in.count];
    const float da = plane.distance(a.position), db = plane.distance(b.position);
    const bool a_in = da >= 0, b_in = db >= 0;
    if (a_in) out.vertices[out.count++] = a;
    if (a_in && !b_in) out.vertices[out.count++] = intersect_edge(a, b, da, db);
    if (!a_in && b_in) out.vertices[out.count++] = intersect_edge(b, a, db, da);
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
