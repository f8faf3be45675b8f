// The MikkTSpace-compatible generator (mikktspace.hpp), step by step as the header numbers them.
// The arithmetic follows the reference's order of operations (v·(1/|v|), sums left to right,
// acos in double), so that, compiled with -ffp-contract=off, it rounds as the reference does.
#include "mikktspace.hpp"

#include "../pipeline/counters.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "../error.hpp"

namespace glass {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// The reference's default angular threshold is 180°: its cosine, (float)cos(π) = −1.
constexpr float kThresholdCos = -1.0f;

// The reference's zero test: |x| > FLT_MIN (false for NaN).
bool not_zero(float x) { return std::abs(x) > std::numeric_limits<float>::min(); }
bool not_zero(vec3 v) { return not_zero(v.x) || not_zero(v.y) || not_zero(v.z); }
bool finite(vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

float dot3(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
float length3(vec3 v) { return std::sqrt(dot3(v, v)); }
// v normalised when not zero, else v unchanged (the reference's `if (VNotZero(v)) v = Normalize(v)`).
vec3 normalize_if_not_zero(vec3 v) { return not_zero(v) ? v * (1.0f / length3(v)) : v; }
// v projected onto the plane ⟂ n (unit), then normalised when not zero.
vec3 project(vec3 n, vec3 v) { return normalize_if_not_zero(v - n * dot3(n, v)); }

bool usable_normal(vec3 n) {
  const float length = glm::length(n);
  return length > 0 && std::isfinite(length) && finite(n);
}

struct Triangle {
  std::array<std::uint32_t, 3> vertex{};  // welded vertex of each corner
  std::array<std::uint32_t, 3> neighbour{kNone, kNone, kNone};  // across edge k = corner k → k+1
  std::array<std::uint32_t, 3> group{kNone, kNone, kNone};      // each corner's group
  vec3 os{0.0f}, ot{0.0f};  // unit +u and +v directions (step 3); zero when not computed
  bool degenerate = false;  // step 2
  bool good = false;        // step 3; false = "group with anything"
  bool orient = false;      // orientation preserving (uv area > 0)
};

struct Group {
  std::uint32_t vertex = 0;  // the welded vertex it is around
  bool orient = false;
  std::size_t first = 0, count = 0;  // its triangles in joining order: Groups::triangles[first, first + count)
};

// One group grows at a time, so their triangles lie in one array, each group's contiguous.
struct Groups {
  std::vector<Group> groups;
  std::vector<std::uint32_t> triangles;
};

// Step 1: each vertex's welded representative, the smallest vertex index with equal
// position, normal and uv. Keys are the attributes' bits with −0 made +0, sorted with the index
// as the last key, so the order is total and the result independent of the sort's internals.
std::vector<std::uint32_t> weld(const std::vector<MeshVertex>& vertices) {
  struct Key {
    std::array<std::uint32_t, 8> bits;
    std::uint32_t index;
  };
  auto bits = [](float x) {
    if (x == 0.0f) x = 0.0f;  // −0 == +0, as in the reference's float comparison
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  std::vector<std::uint32_t> representative(vertices.size());
  std::vector<Key> keys;
  keys.reserve(vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const MeshVertex& m = vertices[v];
    representative[v] = std::uint32_t(v);
    const float a[8] = {m.position.x, m.position.y, m.position.z, m.normal.x, m.normal.y, m.normal.z, m.uv.x, m.uv.y};
    if (std::any_of(std::begin(a), std::end(a), [](float x) { return std::isnan(x); })) continue;  // NaN ≠ anything
    Key k{{}, std::uint32_t(v)};
    for (int i = 0; i < 8; ++i) k.bits[i] = bits(a[i]);
    keys.push_back(k);
  }
  std::sort(keys.begin(), keys.end(),
            [](const Key& a, const Key& b) { return a.bits != b.bits ? a.bits < b.bits : a.index < b.index; });
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].bits == keys[i - 1].bits) representative[keys[i].index] = representative[keys[i - 1].index];
  return representative;
}

// Step 3 for one triangle (the reference's InitTriInfo).
void triangle_frame(Triangle& t, const std::vector<MeshVertex>& vertices) {
  const MeshVertex &a = vertices[t.vertex[0]], &b = vertices[t.vertex[1]], &c = vertices[t.vertex[2]];
  const float du1 = b.uv.x - a.uv.x, dv1 = b.uv.y - a.uv.y;
  const float du2 = c.uv.x - a.uv.x, dv2 = c.uv.y - a.uv.y;
  const vec3 dp1 = b.position - a.position, dp2 = c.position - a.position;
  const float area = du1 * dv2 - dv1 * du2;
  const vec3 os = dv2 * dp1 - dv1 * dp2;    // eq. 18
  const vec3 ot = -du2 * dp1 + du1 * dp2;   // eq. 19
  t.orient = area > 0;
  if (!not_zero(area)) return;
  const float abs_area = std::abs(area), length_os = length3(os), length_ot = length3(ot);
  const float s = t.orient ? 1.0f : -1.0f;
  if (not_zero(length_os)) t.os = os * (s / length_os);
  if (not_zero(length_ot)) t.ot = ot * (s / length_ot);
  t.good = not_zero(length_os / abs_area) && not_zero(length_ot / abs_area) && finite(t.os) && finite(t.ot) &&
           not_zero(t.os) && not_zero(t.ot);
  if (!t.good) t.os = t.ot = vec3(0.0f);
}

// Step 4's neighbours (the reference's BuildNeighborsFast): edges sorted by (smaller vertex,
// larger vertex, triangle); each still-unpaired edge pairs with the first later one of the same
// two vertices that runs the other way and is unpaired too.
void find_neighbours(std::vector<Triangle>& triangles, const std::vector<std::uint32_t>& kept) {
  struct Edge {
    std::uint32_t lo, hi, triangle, k;
  };
  std::vector<Edge> edges;
  edges.reserve(kept.size() * 3);
  for (std::uint32_t f : kept)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t a = triangles[f].vertex[k], b = triangles[f].vertex[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), f, k});
    }
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
    if (a.lo != b.lo) return a.lo < b.lo;
    if (a.hi != b.hi) return a.hi < b.hi;
    return a.triangle < b.triangle;  // distinct: a non-degenerate triangle has each edge once
  });
  for (std::size_t i = 0; i < edges.size(); ++i) {
    Triangle& ta = triangles[edges[i].triangle];
    const std::uint32_t ka = edges[i].k;
    if (ta.neighbour[ka] != kNone) continue;
    const std::uint32_t from = ta.vertex[ka], to = ta.vertex[(ka + 1) % 3];
    for (std::size_t j = i + 1; j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi; ++j) {
      Triangle& tb = triangles[edges[j].triangle];
      const std::uint32_t kb = edges[j].k;
      if (tb.vertex[kb] == to && tb.vertex[(kb + 1) % 3] == from && tb.neighbour[kb] == kNone) {
        ta.neighbour[ka] = edges[j].triangle;
        tb.neighbour[kb] = edges[i].triangle;
        break;
      }
    }
  }
}

int corner_at(const Triangle& t, std::uint32_t vertex) {
  for (int k = 0; k < 3; ++k)
    if (t.vertex[k] == vertex) return k;
  return -1;
}

// Step 4's groups (the reference's Build4RuleGroups and AssignRecur). The reference recurses
// into the neighbour across edge k, then across edge k−1; an explicit stack (pushed in reverse)
// visits in the same order without deep recursion on high-valence vertices.
Groups build_groups(std::vector<Triangle>& triangles, const std::vector<std::uint32_t>& kept) {
  Groups out;
  std::vector<std::uint32_t> stack;
  for (std::uint32_t f : kept) {
    for (int k = 0; k < 3; ++k) {
      if (!triangles[f].good || triangles[f].group[k] != kNone) continue;
      const std::uint32_t g = std::uint32_t(out.groups.size());
      Group group{triangles[f].vertex[k], triangles[f].orient, out.triangles.size(), 1};
      out.triangles.push_back(f);
      triangles[f].group[k] = g;
      stack.assign({triangles[f].neighbour[(k + 2) % 3], triangles[f].neighbour[k]});
      while (!stack.empty()) {
        const std::uint32_t t = stack.back();
        stack.pop_back();
        if (t == kNone) continue;
        Triangle& tri = triangles[t];
        const int c = corner_at(tri, group.vertex);
        if (c < 0 || tri.group[c] != kNone) continue;  // in this group already, or in another
        // A not-good triangle takes the orientation of the first group to reach it (the
        // reference's one order dependence, made deterministic by the fixed order here).
        if (!tri.good && tri.group[0] == kNone && tri.group[1] == kNone && tri.group[2] == kNone)
          tri.orient = group.orient;
        if (tri.orient != group.orient) continue;
        out.triangles.push_back(t);
        ++group.count;
        tri.group[c] = g;
        stack.push_back(tri.neighbour[(c + 2) % 3]);
        stack.push_back(tri.neighbour[c]);
      }
      out.groups.push_back(group);
    }
  }
  return out;
}

// Step 5 for one (sub)group: the angle-weighted sum of the projected os (the reference's EvalTspace).
vec3 group_tangent(const std::vector<std::uint32_t>& members, const std::vector<Triangle>& triangles,
                   const std::vector<MeshVertex>& vertices, std::uint32_t vertex, vec3 n) {
  vec3 sum(0.0f);
  for (std::uint32_t f : members) {
    const Triangle& t = triangles[f];
    if (!t.good) continue;
    const int c = corner_at(t, vertex);
    const vec3 os = project(n, t.os);
    const vec3 p0 = vertices[t.vertex[(c + 2) % 3]].position, p1 = vertices[t.vertex[c]].position,
               p2 = vertices[t.vertex[(c + 1) % 3]].position;
    const vec3 e1 = project(n, p0 - p1), e2 = project(n, p2 - p1);
    const float cosine = std::clamp(dot3(e1, e2), -1.0f, 1.0f);
    const float angle = float(std::acos(double(cosine)));
    sum = sum + angle * os;
  }
  return normalize_if_not_zero(sum);
}

}  // namespace

TangentReport generate_tangents_mikktspace(Mesh& mesh) {
  std::vector<MeshVertex>& vertices = mesh.vertices;
  std::vector<std::uint32_t>& indices = mesh.indices;
  if (indices.size() % 3)
    throw Error("generate_tangents_mikktspace: needs indices in threes; got " + std::to_string(indices.size()));
  for (std::size_t c = 0; c < indices.size(); ++c)
    if (indices[c] >= vertices.size())
      throw Error("generate_tangents_mikktspace: index " + std::to_string(c) + " is " + std::to_string(indices[c]) +
                  ", but the mesh has " + std::to_string(vertices.size()) + " vertices");
  if (indices.size() / 3 >= kNone)
    throw Error("generate_tangents_mikktspace: " + std::to_string(indices.size() / 3) + " triangles are too many");
  TangentReport report;

  // Steps 1 to 3.
  const std::vector<std::uint32_t> welded = weld(vertices);
  std::vector<Triangle> triangles(indices.size() / 3);
  std::vector<std::uint32_t> kept;  // the non-degenerate triangles, in order
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    Triangle& t = triangles[f];
    for (int k = 0; k < 3; ++k) t.vertex[k] = welded[indices[3 * f + k]];
    const vec3 p0 = vertices[t.vertex[0]].position, p1 = vertices[t.vertex[1]].position,
               p2 = vertices[t.vertex[2]].position;
    t.degenerate = p0 == p1 || p0 == p2 || p1 == p2;
    if (!t.degenerate) {
      triangle_frame(t, vertices);
      kept.push_back(std::uint32_t(f));
    }
    report.degenerate_triangles += !t.good;
  }

  // Step 4.
  find_neighbours(triangles, kept);
  const Groups groups = build_groups(triangles, kept);

  // Step 5: each corner's (tangent, sign); nullopt where it needs the frame from the normal.
  std::vector<std::optional<vec4>> corner(indices.size());
  std::vector<bool> grouped(indices.size(), false);  // in a group (its result may still be nullopt)
  std::vector<std::uint32_t> sorted, members, subgroup_members;
  std::vector<std::size_t> subgroup_first;  // subgroup s is subgroup_members[subgroup_first[s], [s + 1])
  std::vector<vec3> projected_os, projected_ot;
  std::vector<std::optional<vec4>> subgroup_frames;
  for (const Group& group : groups.groups) {
    const auto begin = groups.triangles.begin() + std::ptrdiff_t(group.first);
    const auto end = begin + std::ptrdiff_t(group.count);
    const vec3 n = unit_normal(vertices[group.vertex].normal);
    const bool normal_ok = usable_normal(vertices[group.vertex].normal);
    sorted.assign(begin, end);
    std::sort(sorted.begin(), sorted.end());
    projected_os.clear();
    projected_ot.clear();
    for (std::uint32_t t : sorted) {
      projected_os.push_back(project(n, triangles[t].os));
      projected_ot.push_back(project(n, triangles[t].ot));
    }
    subgroup_members.clear();
    subgroup_first.assign(1, 0);
    subgroup_frames.clear();
    for (auto it = begin; it != end; ++it) {
      const std::uint32_t f = *it;
      const Triangle& tf = triangles[f];
      const std::size_t i = std::size_t(std::lower_bound(sorted.begin(), sorted.end(), f) - sorted.begin());
      // The reference's subgroup of f: the group's triangles whose projected os and ot are both
      // within the angular threshold of f's (with 180°, all but opposites), and any not-good one;
      // in ascending order, as the reference sorts them.
      members.clear();
      for (std::size_t j = 0; j < sorted.size(); ++j)
        if (!tf.good || !triangles[sorted[j]].good || i == j ||
            (dot3(projected_os[i], projected_os[j]) > kThresholdCos &&
             dot3(projected_ot[i], projected_ot[j]) > kThresholdCos))
          members.push_back(sorted[j]);
      std::size_t s = 0;
      while (s < subgroup_frames.size() &&
             !std::equal(members.begin(), members.end(), subgroup_members.begin() + std::ptrdiff_t(subgroup_first[s]),
                         subgroup_members.begin() + std::ptrdiff_t(subgroup_first[s + 1])))
        ++s;
      if (s == subgroup_frames.size()) {
        subgroup_members.insert(subgroup_members.end(), members.begin(), members.end());
        subgroup_first.push_back(subgroup_members.size());
        // Glass: re-projected and checked (orthonormalize; its w is not used), else the fallback.
        const vec3 t = group_tangent(members, triangles, vertices, group.vertex, n);
        const std::optional<vec4> frame = normal_ok ? orthonormalize(n, t, t) : std::nullopt;
        const float w = group.orient ? 1.0f : -1.0f;
        subgroup_frames.push_back(frame ? std::optional(vec4(vec3(*frame), w)) : std::nullopt);
      }
      const std::size_t at = 3 * std::size_t(f) + std::size_t(corner_at(tf, group.vertex));
      corner[at] = subgroup_frames[s];
      grouped[at] = true;
    }
  }

  // Step 6: a degenerate triangle's corners copy the first non-degenerate corner at their vertex.
  // Then (Glass) a corner in no group and still without a tangent copies the first corner at its
  // vertex that got one from a group, where the reference would write (1, 0, 0) with w = −1.
  std::vector<std::uint32_t> first_corner(vertices.size(), kNone), first_grouped(vertices.size(), kNone);
  for (std::uint32_t f : kept)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t v = triangles[f].vertex[k];
      if (first_corner[v] == kNone) first_corner[v] = 3 * f + k;
      if (first_grouped[v] == kNone && corner[3 * f + k]) first_grouped[v] = 3 * f + k;
    }
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = triangles[f].vertex[k];
      if (!usable_normal(vertices[v].normal)) continue;
      std::optional<vec4>& c = corner[3 * f + k];
      if (triangles[f].degenerate && first_corner[v] != kNone) c = corner[first_corner[v]];
      if (!c && !grouped[3 * f + k] && first_grouped[v] != kNone) c = corner[first_grouped[v]];
    }

  // Store per vertex, splitting vertices whose corners disagree (see the header).
  const std::size_t original_count = vertices.size();
  std::vector<std::uint32_t> start(original_count + 1, 0), by_vertex(indices.size());
  for (std::uint32_t v : indices) ++start[v + 1];
  for (std::size_t v = 0; v < original_count; ++v) start[v + 1] += start[v];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < indices.size(); ++c) by_vertex[fill[indices[c]]++] = std::uint32_t(c);
  }
  std::vector<bool> fallback(original_count, false);
  std::vector<std::optional<vec4>> results;  // the distinct results at one vertex, in corner order
  std::vector<std::uint32_t> targets;        // the vertex each of them goes to
  for (std::size_t v = 0; v < original_count; ++v) {
    const vec4 from_normal(orthonormal_tangent_from_normal(vertices[v].normal), 1.0f);
    results.clear();
    targets.clear();
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const std::uint32_t c = by_vertex[i];
      std::size_t r = 0;
      while (r < results.size() && results[r] != corner[c]) ++r;
      if (r == results.size()) {
        if (r == 0) {
          targets.push_back(std::uint32_t(v));
        } else {
          if (vertices.size() >= kNone)
            throw Error("generate_tangents_mikktspace: splitting vertex " + std::to_string(v) +
                        " needs more than 2^32 - 1 vertices");
          targets.push_back(std::uint32_t(vertices.size()));
          vertices.push_back(vertices[v]);
          fallback.push_back(false);
          ++report.split_vertices;
        }
        results.push_back(corner[c]);
      }
      indices[c] = targets[r];
    }
    if (results.empty()) {  // no triangle uses v
      results.push_back(std::nullopt);
      targets.push_back(std::uint32_t(v));
    }
    for (std::size_t r = 0; r < results.size(); ++r) {
      vertices[targets[r]].tangent = results[r].value_or(from_normal);
      fallback[targets[r]] = !results[r];
    }
  }
  report.fallback_vertices = std::size_t(std::count(fallback.begin(), fallback.end(), true));
  counters().tangent_frames_generated += vertices.size();
  return report;
}

}  // namespace glass
