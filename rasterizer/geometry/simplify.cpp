#include "simplify.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <utility>
#include <numeric>
#include <string>

#include "../error.hpp"
#include "tangents.hpp"

namespace glass {

namespace {

void check_mesh(const Mesh& mesh, const char* who) {
  if (mesh.indices.size() % 3 != 0)
    throw Error(std::string(who) + ": indices must come in threes, got " + std::to_string(mesh.indices.size()));
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= mesh.vertices.size())
      throw Error(std::string(who) + ": index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
                  ", but there are " + std::to_string(mesh.vertices.size()) + " vertices");
}

// The angle at corner a of triangle (a, b, c), in [0, π]; 0 for a zero-length edge.
float corner_angle(vec3 a, vec3 b, vec3 c) {
  const vec3 e1 = b - a, e2 = c - a;
  const float l = glm::length(e1) * glm::length(e2);
  if (!(l > 0)) return 0;
  return std::acos(std::clamp(glm::dot(e1, e2) / l, -1.0f, 1.0f));
}

// Orders positions by their bits, so equal positions (bit for bit) are adjacent, whatever
// the addresses. Adding +0 first turns −0 into +0 (IEEE 754 round to nearest), so a pole
// whose vertices differ only in the sign of a zero is one position.
vec3 canonical(vec3 p) { return p + vec3(0.0f); }
bool position_less(vec3 a, vec3 b) {
  const vec3 ca = canonical(a), cb = canonical(b);
  return std::memcmp(&ca, &cb, sizeof(vec3)) < 0;
}
bool position_equal(vec3 a, vec3 b) {
  const vec3 ca = canonical(a), cb = canonical(b);
  return std::memcmp(&ca, &cb, sizeof(vec3)) == 0;
}

// A triangle is flipped when its face normal points against the input normals of its corners
// (their sum): meshoptimizer keeps input vertices, whose normals still say where "out" is.
bool flipped(const Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const vec3 pa = m.vertices[a].position, pb = m.vertices[b].position, pc = m.vertices[c].position;
  const vec3 face = glm::cross(pb - pa, pc - pa);
  return glm::dot(face, m.vertices[a].normal + m.vertices[b].normal + m.vertices[c].normal) < 0;
}
bool degenerate(const Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const vec3 pa = m.vertices[a].position, pb = m.vertices[b].position, pc = m.vertices[c].position;
  return !(glm::length(glm::cross(pb - pa, pc - pa)) > 0);
}

// Repairs flipped triangles by edge swaps (Lawson's flip): a flipped triangle (a, b, c) and the
// triangle (b, a, d) across one of its edges become (c, a, d) and (d, b, c), the quad's other
// diagonal, when neither new triangle is flipped or degenerate and the edge c–d is new.
// Triangles in index order, edges in corner order, passes until nothing changes (at most 8):
// deterministic. Edges are matched by vertex index, so a swap never crosses a uv seam (the two
// sides have different vertices): the uv layout is kept. Returns {repaired, left}.
std::pair<std::size_t, std::size_t> repair_flips(Mesh& m) {
  std::vector<std::uint32_t>& ix = m.indices;
  const std::size_t triangles = ix.size() / 3;
  std::size_t repaired = 0;
  for (int pass = 0; pass < 8; ++pass) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> edge;  // directed edge -> triangle
    for (std::size_t t = 0; t < triangles; ++t)
      for (std::size_t k = 0; k < 3; ++k) edge[{ix[3 * t + k], ix[3 * t + (k + 1) % 3]}] = t;
    bool changed = false;
    for (std::size_t t = 0; t < triangles; ++t) {
      if (!flipped(m, ix[3 * t], ix[3 * t + 1], ix[3 * t + 2])) continue;
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t a = ix[3 * t + k], b = ix[3 * t + (k + 1) % 3], c = ix[3 * t + (k + 2) % 3];
        const auto across = edge.find({b, a});
        if (across == edge.end() || across->second == t) continue;
        const std::size_t u = across->second;
        std::uint32_t d = 0;
        for (std::size_t j = 0; j < 3; ++j)
          if (ix[3 * u + j] != a && ix[3 * u + j] != b) d = ix[3 * u + j];
        if (d == c || edge.count({c, d}) || edge.count({d, c})) continue;
        if (flipped(m, c, a, d) || flipped(m, d, b, c) || degenerate(m, c, a, d) || degenerate(m, d, b, c)) continue;
        for (std::size_t j = 0; j < 3; ++j) edge.erase({ix[3 * t + j], ix[3 * t + (j + 1) % 3]});
        for (std::size_t j = 0; j < 3; ++j) edge.erase({ix[3 * u + j], ix[3 * u + (j + 1) % 3]});
        ix[3 * t] = c, ix[3 * t + 1] = a, ix[3 * t + 2] = d;
        ix[3 * u] = d, ix[3 * u + 1] = b, ix[3 * u + 2] = c;
        for (std::size_t j = 0; j < 3; ++j) edge[{ix[3 * t + j], ix[3 * t + (j + 1) % 3]}] = t;
        for (std::size_t j = 0; j < 3; ++j) edge[{ix[3 * u + j], ix[3 * u + (j + 1) % 3]}] = u;
        ++repaired;
        changed = true;
        break;
      }
    }
    if (!changed) break;
  }
  std::size_t left = 0;
  for (std::size_t t = 0; t < triangles; ++t) left += flipped(m, ix[3 * t], ix[3 * t + 1], ix[3 * t + 2]) ? 1 : 0;
  return {repaired, left};
}

}  // namespace

void recompute_normals(Mesh& mesh) {
  check_mesh(mesh, "recompute_normals");
  const std::size_t n = mesh.vertices.size();
  // Every vertex points at the first (lowest-index) vertex with its position: one sum per position.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return position_less(mesh.vertices[a].position, mesh.vertices[b].position);
  });
  std::vector<std::uint32_t> root(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && position_equal(mesh.vertices[order[i]].position, mesh.vertices[order[j]].position)) ++j;
    for (std::size_t k = i; k < j; ++k) root[order[k]] = order[i];  // stable: order[i] is the lowest index
    i = j;
  }
  // Summed in double, face by face in index order: deterministic.
  std::vector<glm::dvec3> sum(n, glm::dvec3(0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const vec3 p[3] = {mesh.vertices[i[0]].position, mesh.vertices[i[1]].position, mesh.vertices[i[2]].position};
    const vec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
    const float area2 = glm::length(face);
    if (!(area2 > 0) || !std::isfinite(area2)) continue;  // degenerate: no direction
    const glm::dvec3 unit = glm::dvec3(face / area2);
    for (int k = 0; k < 3; ++k)
      sum[root[i[k]]] += unit * double(corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]));
  }
  for (std::size_t v = 0; v < n; ++v) mesh.vertices[v].normal = unit_normal(vec3(sum[root[v]]));
}

SimplifyResult simplify(const Mesh& mesh, std::size_t target_triangles, SimplifyOptions options) {
  check_mesh(mesh, "simplify");
  if (target_triangles == 0) throw Error("simplify: target_triangles must be at least 1, got 0");
  if (!std::isfinite(options.target_error) || options.target_error < 0)
    throw Error("simplify: target_error must be finite and >= 0, got " + std::to_string(options.target_error));

  SimplifyResult result;
  SimplifyReport& report = result.report;
  report.triangles_before = mesh.indices.size() / 3;
  report.vertices_before = mesh.vertices.size();
  if (mesh.indices.empty()) return result;

  const float* positions = &mesh.vertices[0].position.x;
  std::vector<std::uint32_t> indices(mesh.indices.size());  // meshopt's worst case: all of them
  float error = 0;
  const std::size_t count = meshopt_simplify(
      indices.data(), mesh.indices.data(), mesh.indices.size(), positions, mesh.vertices.size(), sizeof(MeshVertex),
      std::min(target_triangles, report.triangles_before) * 3, options.target_error,
      options.lock_border ? unsigned(meshopt_SimplifyLockBorder) : 0u, &error);
  indices.resize(count);
  indices.shrink_to_fit();
  report.relative_error = error;
  report.absolute_error = error * meshopt_simplifyScale(positions, mesh.vertices.size(), sizeof(MeshVertex));

  // Keep only the vertices the triangles use, renumbered in order of first use (what
  // meshopt_optimizeVertexFetch does, without its full-size vertex buffer).
  constexpr std::uint32_t kUnused = ~0u;
  std::vector<std::uint32_t> remap(mesh.vertices.size(), kUnused);
  for (std::uint32_t& i : indices) {
    if (remap[i] == kUnused) {
      remap[i] = std::uint32_t(result.mesh.vertices.size());
      result.mesh.vertices.push_back(mesh.vertices[i]);
    }
    i = remap[i];
  }
  result.mesh.vertices.shrink_to_fit();
  result.mesh.indices = std::move(indices);
  report.flipped_before_repair = 0;
  for (std::size_t t = 0; t < result.mesh.indices.size(); t += 3)
    report.flipped_before_repair +=
        flipped(result.mesh, result.mesh.indices[t], result.mesh.indices[t + 1], result.mesh.indices[t + 2]) ? 1 : 0;
  if (options.repair_flips) {
    const auto [repaired, left] = repair_flips(result.mesh);
    report.flips_repaired = repaired;
    report.flipped_after = left;
  } else {
    report.flipped_after = report.flipped_before_repair;
  }
  if (options.normals == SimplifyNormals::recompute) recompute_normals(result.mesh);
  report.triangles_after = result.mesh.indices.size() / 3;
  report.vertices_after = result.mesh.vertices.size();
  return result;
}

}  // namespace glass
