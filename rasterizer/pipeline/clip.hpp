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
// The planes by index, in the order make_clip_planes lists them and the clipper cuts at them.
inline constexpr int kPlaneMinW = 0;       // w >= kMinW
inline constexpr int kPlaneNear = 1;       // z >= 0
inline constexpr int kPlaneFar = 2;        // z <= w
inline constexpr int kFirstGuardPlane = 3;  // 3 to 6: x >= -g_x w, x <= g_x w, y >= -g_y w, y <= g_y w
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
      {{0, 0, 0, 1}, -kMinW},  // kPlaneMinW: w >= kMinW
      {{0, 0, 1, 0}},         // kPlaneNear: z >= 0
      {{0, 0, -1, 1}},        // kPlaneFar: z <= w
      {{1, 0, 0, guard_x}},   // kFirstGuardPlane: x >= -g_x w
      {{-1, 0, 0, guard_x}},  // x <=  g_x w
      {{0, 1, 0, guard_y}},   // y >= -g_y w
      {{0, -1, 0, guard_y}},  // y <=  g_y w
  }}};
}

template <int N>
struct ClipPolygon {
  std::array<ClipVertex<N>, kMaxClipVertices> vertices;
  // exact_edge[i]: the edge from vertex i to the next is a piece of a triangle edge with an end
  // far beyond the guard band, cut exactly there (see "Exact cuts" below).
  std::array<bool, kMaxClipVertices> exact_edge{};
  int count = 0;
};

enum class ClipResult { inside, outside, clipped };

// Which side of the plane p is on: the distance in double, whose sign is exact (its at most
// two nonzero terms are exact products, and rounding their sum keeps its sign). The float
// distance can round x + g·w to the wrong side when x ≈ −g·w.
inline bool inside(const ClipPlane& plane, const vec4& p) {
  double d = double(plane.offset);
  for (int k = 0; k < 4; ++k) d += double(plane.normal[k]) * double(p[k]);
  return d >= 0;
}

// Which planes a point is outside of, one bit per plane (Cohen and Sutherland's outcode).
inline unsigned outcode(const ClipPlanes& planes, const vec4& p) {
  unsigned code = 0;
  for (int i = 0; i < kClipPlaneCount; ++i)
    if (!inside(planes[i], p)) code |= 1u << i;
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

// --- Exact cuts --------------------------------------------------------------------------
//
// The float cut above is accurate to float's rounding of the edge's own coordinates, which is
// enough when the edge is of ordinary size next to the w of its ends. It fails beyond that:
// a triangle around the viewport with its vertices at x = ±1e15 NDC computes x + g·w as x
// (float's spacing at 1e15 is 6.7e7, the guard band g a few thousand), cuts at x = 0 instead
// of x = −g·w, and misses pixels; a vertex at w = 3e38 beside one at w = 1 cuts points off
// their plane that the clamp then squashes into a polygon that is no longer convex.
//
// Such edges are cut exactly instead. Every clip coordinate is a float, and for every plane
// here the distance n·p + offset has at most two terms that are not zero, each a product of two
// floats: exact in double (24 + 24 bits), so the distances are kept as exact sums of doubles
// (Shewchuk's expansions: "Adaptive precision floating-point arithmetic and fast robust
// geometric predicates", 1997, with Knuth's TwoSum and the product's error from an explicit
// fma). The cut point (d_in·out − d_out·in) / (d_in − d_out) is then formed exactly,
// coordinate by coordinate, as such a sum, rounded once to double, divided in double and
// rounded to float: each coordinate is within float's rounding of the true point on the
// true edge, whatever the magnitudes (nothing overflows or underflows a double: |d·p| ≤ 1e83).
//
// Which edges:
// - those whose largest coordinate exceeds kExactCutRatio times the w that sets the cut's scale
//   (the smaller w for the guard band and far planes, whose cuts lie between the ends' w; the
//   larger for the w and near planes, whose cut w is fixed by the plane);
// - at the guard band, every piece of a triangle's edge that has an end in front of the eye
//   more than kFarBeyondGuardBand times the guard band out (far_beyond_guard_band). Two such
//   edges meeting out there are nearly parallel where they cross the band, 2^17 pixels from
//   the viewport, and float's rounding of a cut on a piece of them (cut at another plane
//   first, so of ordinary length) moves it along the band by pixels: the pieces then cross
//   inside it, a bow tie whose fan covers pixels twice (tests/property_test.cpp,
//   RandomExtremeTetrahedraAreWatertight, found one in 100,000). The polygon carries, for each
//   of its edges, whether it is a piece of such a triangle edge (ClipPolygon::exact_edge);
// - every edge whose float cut overflowed.
// Each test is a function of the triangle edge and the plane alone, so two triangles sharing an
// edge still cut it identically, and ordinary triangles keep the float cut's bits: no golden
// image changed (cutting every edge at the guard band exactly did change one: the ground plane
// of images/golden/texture_filtering.png, whose guard-band cuts have ratios up to 64,272).
inline constexpr float kExactCutRatio = 0x1p16f;

// An exact sum of doubles, nonoverlapping and in increasing magnitude (zeros dropped).
struct ExactSum {
  std::array<double, 16> terms{};  // a cut adds at most 8 terms; each add keeps at most one more
  int count = 0;
  // Shewchuk's Grow-Expansion: adds x exactly.
  void add(double x) {
    int kept = 0;
    for (int i = 0; i < count; ++i) {
      const double sum = x + terms[std::size_t(i)];
      const double b_virtual = sum - x, a_virtual = sum - b_virtual;  // TwoSum (Knuth)
      const double error = (x - a_virtual) + (terms[std::size_t(i)] - b_virtual);
      x = sum;
      if (error != 0) terms[std::size_t(kept++)] = error;
    }
    count = kept;
    if (x != 0 || count == 0) terms[std::size_t(count++)] = x;
  }
  // Adds a·b exactly: the rounded product and its error, which fma gives exactly.
  void add_product(double a, double b) {
    const double p = a * b;
    add(p);
    add(std::fma(a, b, -p));
  }
  // Adds s·f exactly for every term of s.
  void add_scaled(const ExactSum& s, double f) {
    for (int i = 0; i < s.count; ++i) add_product(s.terms[std::size_t(i)], f);
  }
  // The sum rounded to double (to within a few units in the last place), smallest terms first.
  double value() const {
    double v = 0;
    for (int i = 0; i < count; ++i) v += terms[std::size_t(i)];
    return v;
  }
};

// The plane's distance to p, exactly.
inline ExactSum exact_distance(const ClipPlane& plane, const vec4& p) {
  ExactSum d;
  for (int k = 0; k < 4; ++k)
    if (plane.normal[k] != 0) d.add(double(plane.normal[k]) * double(p[k]));  // float × float: exact
  if (plane.offset != 0) d.add(double(plane.offset));
  return d;
}

// The edge in → out cut exactly at the plane (d_in >= 0 > d_out exactly), rounded to float.
template <int N>
ClipVertex<N> intersect_edge_exact(const ClipVertex<N>& in, const ClipVertex<N>& out, const ClipPlane& plane) {
  const ExactSum d_in = exact_distance(plane, in.position), d_out = exact_distance(plane, out.position);
  ExactSum denominator = d_in;  // d_in − d_out > 0
  for (int i = 0; i < d_out.count; ++i) denominator.add(-d_out.terms[std::size_t(i)]);
  const double den = denominator.value();
  const auto cut = [&](float a_in, float a_out) {  // (d_in·a_out − d_out·a_in) / (d_in − d_out)
    ExactSum numerator;
    numerator.add_scaled(d_in, double(a_out));
    numerator.add_scaled(d_out, -double(a_in));
    return float(numerator.value() / den);
  };
  ClipVertex<N> v;
  for (int k = 0; k < 4; ++k) v.position[k] = cut(in.position[k], out.position[k]);
  for (int k = 0; k < N; ++k) v.varyings[k] = cut(in.varyings[k], out.varyings[k]);
  return v;
}

inline constexpr double kFarBeyondGuardBand = 256;

// Is p in front of the eye and more than kFarBeyondGuardBand times the guard band out?
inline bool far_beyond_guard_band(const ClipPlanes& planes, const vec4& p) {
  const double reach = kFarBeyondGuardBand * double(p.w);
  return p.w > 0 && (std::abs(double(p.x)) > reach * planes.guard_x || std::abs(double(p.y)) > reach * planes.guard_y);
}

// Does the edge a–b need the exact cut at plane `plane_index` by the ratio rule (see above)?
inline bool needs_exact_cut(int plane_index, const vec4& a, const vec4& b) {
  float largest = 0;
  for (int k = 0; k < 4; ++k) largest = std::max({largest, std::abs(a[k]), std::abs(b[k])});
  const float scale = plane_index <= kPlaneNear ? std::max(std::abs(a.w), std::abs(b.w)) : std::min(std::abs(a.w), std::abs(b.w));
  return !(largest <= kExactCutRatio * scale);
}

// The cut of edge in → out at plane `plane_index`: exact where needs_exact_cut says so or the
// float cut overflowed (a finite vertex can lie beyond float's range from a plane: w = 5e36
// against g = 8192, g·w = 4e40); else the float cut, bit for bit as before.
template <int N>
ClipVertex<N> cut_edge(const ClipPlanes& planes, int plane_index, const ClipVertex<N>& in, const ClipVertex<N>& out,
                       float d_in, float d_out, bool exact_edge) {
  const ClipPlane& plane = planes[plane_index];
  if ((exact_edge && plane_index >= kFirstGuardPlane) || needs_exact_cut(plane_index, in.position, out.position) ||
      !(d_in >= 0 && d_out < 0))
    return intersect_edge_exact(in, out, plane);
  ClipVertex<N> v = intersect_edge(in, out, d_in, d_out);
  bool finite = std::isfinite(d_in) && std::isfinite(d_out);
  for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(v.position[k]);
  for (int k = 0; k < N; ++k) finite = finite && std::isfinite(v.varyings[k]);
  return finite ? v : intersect_edge_exact(in, out, plane);
}

// One Sutherland-Hodgman pass: keeps the part of `in` inside `plane`.
// In exact arithmetic a convex polygon gains at most one vertex a plane, which is what
// kMaxClipVertices counts. Rounded cut points can make it slightly non-convex, or degenerate
// (a cut from x = −4e37 onto a w = 0 vertex lands on (0, 0, 0, 0), whose distance to every
// plane is 0), and then a pass can cross its plane more than twice: vertices beyond the
// capacity are dropped. Each vertex kept is inside the planes passed so far, so the polygon
// still is (found by fuzz/, the rasterizer target: it overflowed the array).
template <int N>
void clip_polygon_against(const ClipPlanes& planes, int plane_index, const ClipPolygon<N>& in, ClipPolygon<N>& out) {
  const ClipPlane& plane = planes[plane_index];
  out.count = 0;
  // Each vertex kept with whether the edge from it is a piece of an exact_edge: a → b and a → cut
  // are pieces of a → b, the cut → b entering again too; the edge leaving an exit cut lies on the plane.
  const auto keep = [&out](const ClipVertex<N>& v, bool exact_edge) {
    if (out.count < kMaxClipVertices) out.vertices[out.count] = v, out.exact_edge[out.count++] = exact_edge;
  };
  for (int i = 0; i < in.count; ++i) {
    const ClipVertex<N>& a = in.vertices[i];
    const ClipVertex<N>& b = in.vertices[(i + 1) % in.count];
    const bool exact = in.exact_edge[i];
    const float da = plane.distance(a.position), db = plane.distance(b.position);
    const bool a_in = inside(plane, a.position), b_in = inside(plane, b.position);
    if (a_in) keep(a, exact);
    if (a_in && !b_in) keep(cut_edge(planes, plane_index, a, b, da, db, exact), false);
    if (!a_in && b_in) keep(cut_edge(planes, plane_index, b, a, db, da, exact), exact);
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
  const bool far[3] = {far_beyond_guard_band(planes, a.position), far_beyond_guard_band(planes, b.position),
                       far_beyond_guard_band(planes, c.position)};
  for (int k = 0; k < 3; ++k) out.exact_edge[k] = far[k] || far[(k + 1) % 3];
  ClipPolygon<N> scratch;
  for (int i = 0; i < kClipPlaneCount && out.count > 0; ++i) {
    if (((ca | cb | cc) & (1u << i)) == 0) continue;
    clip_polygon_against(planes, i, out, scratch);
    out.count = scratch.count;
    for (int k = 0; k < scratch.count; ++k) out.vertices[k] = scratch.vertices[k], out.exact_edge[k] = scratch.exact_edge[k];
  }
  if (out.count < 3) {
    out.count = 0;
    return ClipResult::outside;
  }
  for (int k = 0; k < out.count; ++k) out.vertices[k].position = clamp_to_volume(planes, out.vertices[k].position);
  return ClipResult::clipped;
}

}  // namespace glass
