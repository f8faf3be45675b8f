#include "tangents.hpp"

#include "../pipeline/counters.hpp"
#include "mikktspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "../error.hpp"

namespace glass {

namespace {

bool finite(vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// v / |v|, or nullopt when v has no direction: zero, denormal (every component under 1e-30), or
// anything not finite. Where |v|² under- or overflows float (|v| outside about [1e-19, 1e19]), v
// is scaled by its largest component first, so a tiny or huge vector still normalises to unit length.
std::optional<vec3> normalized(vec3 v) {
  if (!finite(v)) return std::nullopt;
  const float length = glm::length(v);
  if (length >= 1e-18f && length <= 1e18f) return v / length;
  const float m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(m >= 1e-30f)) return std::nullopt;
  const vec3 s = v / m;  // largest component ±1: |s| in [1, √3]
  return s / glm::length(s);
}

}  // namespace

TriangleTangents triangle_tangents(vec3 p1, vec3 p2, vec3 p3, vec2 uv1, vec2 uv2, vec2 uv3) {
  const vec3 dp1 = p2 - p1, dp2 = p3 - p1;
  const vec2 duv1 = uv2 - uv1, duv2 = uv3 - uv1;
  const float det = duv1.x * duv2.y - duv1.y * duv2.x;
  // Relative tests (written so that NaN counts as degenerate): the sine of the angle between
  // the two edges, in uv space and in position space.
  if (!(std::abs(det) > kUvAreaEpsilon * glm::length(duv1) * glm::length(duv2))) return {};
  if (!(glm::length(glm::cross(dp1, dp2)) > kPositionAreaEpsilon * glm::length(dp1) * glm::length(dp2))) return {};
  const vec3 t = (duv2.y * dp1 - duv1.y * dp2) / det;
  const vec3 b = (duv2.x * dp1 - duv1.x * dp2) / -det;
  if (!finite(t) || !finite(b)) return {};
  return {t, b, false};
}

vec3 unit_normal(vec3 n) { return normalized(n).value_or(vec3(0, 0, 1)); }

vec3 orthonormal_tangent_from_normal(vec3 n) {
  n = unit_normal(n);
  // Duff et al. 2017: sign = copysign(1, n.z) keeps 1/(sign + n.z) away from 1/0 without a branch.
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  return vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);  // b2 = (b, sign + n.y² a, −n.y)
}

std::optional<vec4> orthonormalize(vec3 n_in, vec3 t, vec3 b) {
  const std::optional<vec3> n = normalized(n_in);
  if (!n || !finite(t) || !finite(b)) return std::nullopt;
  const vec3 t1 = t - *n * glm::dot(*n, t);
  if (!(glm::length(t1) > kTangentEpsilon * glm::length(t))) return std::nullopt;
  const std::optional<vec3> t2 = normalized(t1);
  if (!t2) return std::nullopt;
  // The second pass removes what rounding left of n in t1 (large when t was nearly along n).
  const std::optional<vec3> unit_t = normalized(*t2 - *n * glm::dot(*n, *t2));
  if (!unit_t) return std::nullopt;
  const vec3 b1 = b - *n * glm::dot(*n, b) - *unit_t * glm::dot(*unit_t, b);
  const float w = glm::dot(glm::cross(*n, *unit_t), b1) < 0 ? -1.0f : 1.0f;
  return vec4(*unit_t, w);
}

vec3 bitangent(vec3 n, vec4 tangent) { return glm::cross(unit_normal(n), vec3(tangent)) * tangent.w; }

TangentReport generate_tangents(Mesh& mesh) {
  std::vector<MeshVertex>& vertices = mesh.vertices;
  std::vector<std::uint32_t>& indices = mesh.indices;
  if (indices.size() % 3)
    throw Error("generate_tangents: needs indices in threes; got " + std::to_string(indices.size()));
  for (std::size_t c = 0; c < indices.size(); ++c)
    if (indices[c] >= vertices.size())
      throw Error("generate_tangents: index " + std::to_string(c) + " is " + std::to_string(indices[c]) + ", but the mesh has " +
                  std::to_string(vertices.size()) + " vertices");
  TangentReport report;

  // Step 1: each triangle's T and B.
  std::vector<TriangleTangents> triangles(indices.size() / 3);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const MeshVertex &a = vertices[indices[3 * f]], &b = vertices[indices[3 * f + 1]], &c = vertices[indices[3 * f + 2]];
    triangles[f] = triangle_tangents(a.position, b.position, c.position, a.uv, b.uv, c.uv);
    report.degenerate_triangles += triangles[f].degenerate;
  }

  // Each corner's handedness, sign(dot(cross(N, T), B)); 0 for a corner that contributes nothing.
  std::vector<signed char> sign(indices.size(), 0);
  std::vector<std::uint32_t> plus(vertices.size(), 0), minus(vertices.size(), 0);
  for (std::size_t c = 0; c < indices.size(); ++c) {
    const TriangleTangents& tri = triangles[c / 3];
    const std::optional<vec3> n = normalized(vertices[indices[c]].normal);
    if (tri.degenerate || !n) continue;
    sign[c] = glm::dot(glm::cross(*n, tri.tangent), tri.bitangent) < 0 ? -1 : 1;
    ++(sign[c] > 0 ? plus : minus)[indices[c]];
  }

  // Split the vertices used by both handednesses: the minority's corners move to a copy.
  // Ties move the w = −1 corners.
  const std::size_t original_count = vertices.size();
  std::vector<std::uint32_t> copy_of(original_count, 0);  // 0: not split (a copy is never vertex 0)
  std::vector<signed char> minority(original_count, 0);
  for (std::size_t v = 0; v < original_count; ++v) {
    if (!plus[v] || !minus[v]) continue;
    if (vertices.size() >= std::numeric_limits<std::uint32_t>::max())
      throw Error("generate_tangents: splitting vertex " + std::to_string(v) + " needs more than 2^32 - 1 vertices");
    minority[v] = minus[v] <= plus[v] ? -1 : 1;
    copy_of[v] = std::uint32_t(vertices.size());
    vertices.push_back(vertices[v]);
    ++report.split_vertices;
  }
  for (std::size_t c = 0; c < indices.size(); ++c)
    if (sign[c] && sign[c] == minority[indices[c]]) indices[c] = copy_of[indices[c]];

  // Step 2: each vertex sums its triangles' T and B, in index order.
  std::vector<vec3> t(vertices.size(), vec3(0)), b(vertices.size(), vec3(0));
  std::vector<signed char> w(vertices.size(), 0);
  for (std::size_t c = 0; c < indices.size(); ++c) {
    if (!sign[c]) continue;
    t[indices[c]] += triangles[c / 3].tangent;
    b[indices[c]] += triangles[c / 3].bitangent;
    w[indices[c]] = sign[c];
  }

  // Steps 3 and 4: Gram-Schmidt and handedness, or the frame from the normal alone.
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const std::optional<vec4> frame = w[v] ? orthonormalize(vertices[v].normal, t[v], b[v]) : std::nullopt;
    if (frame) {
      vertices[v].tangent = vec4(vec3(*frame), float(w[v]));
    } else {
      vertices[v].tangent = vec4(orthonormal_tangent_from_normal(vertices[v].normal), 1.0f);
      ++report.fallback_vertices;
    }
  }
  counters().tangent_frames_generated += vertices.size();
  return report;
}

mat3 tangent_frame(vec3 n, vec3 t, float w) {
  const Frame<vec3> f = tangent_frame_of(n, t, w);
  return mat3(f.t, f.b, f.n);
}

TangentReport generate_tangents(Mesh& mesh, TangentMethod method) {
  switch (method) {
    case TangentMethod::lecture: return generate_tangents(mesh);
    case TangentMethod::mikktspace: return generate_tangents_mikktspace(mesh);
  }
  throw Error("generate_tangents: unknown TangentMethod " + std::to_string(int(method)));
}

}  // namespace glass
