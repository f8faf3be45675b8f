#include "bake.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include "../error.hpp"
#include "tangents.hpp"

namespace glass {

namespace {

void check_mesh(const Mesh& mesh, const char* which) {
  if (mesh.indices.size() % 3 != 0)
    throw Error(std::string("bake_normal_map: the ") + which + " mesh's indices must come in threes, got " +
                std::to_string(mesh.indices.size()));
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= mesh.vertices.size())
      throw Error(std::string("bake_normal_map: the ") + which + " mesh's index " + std::to_string(i) + " is " +
                  std::to_string(mesh.indices[i]) + ", but it has " + std::to_string(mesh.vertices.size()) +
                  " vertices");
}

// The bounding-volume hierarchy described in bake.hpp. A node is a leaf when count > 0 (its
// triangles are order[first .. first + count)); otherwise its children are nodes first and first + 1.
struct Node {
  vec3 lo{0};
  std::uint32_t first = 0;
  vec3 hi{0};
  std::uint32_t count = 0;
};
static_assert(sizeof(Node) == 32);

class Bvh {
 public:
  explicit Bvh(const Mesh& mesh) : mesh_(mesh) {
    const std::size_t n = mesh.indices.size() / 3;
    if (n == 0) return;
    if (n > std::numeric_limits<std::uint32_t>::max() / 2)
      throw Error("bake_normal_map: too many high-poly triangles for the BVH: " + std::to_string(n));
    std::vector<vec3> centroid(n);
    for (std::size_t t = 0; t < n; ++t) {
      const auto [a, b, c] = corners(std::uint32_t(t));
      centroid[t] = (a + b + c) / 3.0f;
    }
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0u);
    nodes_.reserve(2 * (n / kLeafSize + 1));
    nodes_.push_back({});
    struct Task {
      std::uint32_t node, begin, end;
    };
    std::vector<Task> stack{{0, 0, std::uint32_t(n)}};
    while (!stack.empty()) {
      const Task task = stack.back();
      stack.pop_back();
      if (task.end - task.begin <= kLeafSize) {
        nodes_[task.node].first = task.begin;
        nodes_[task.node].count = task.end - task.begin;
        continue;
      }
      vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
      for (std::uint32_t i = task.begin; i < task.end; ++i) {
        lo = glm::min(lo, centroid[order_[i]]);
        hi = glm::max(hi, centroid[order_[i]]);
      }
      const vec3 extent = hi - lo;
      const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
      const std::uint32_t middle = task.begin + (task.end - task.begin) / 2;
      // A total order (centroid, then index): the halves are the same sets with any nth_element.
      std::nth_element(order_.begin() + task.begin, order_.begin() + middle, order_.begin() + task.end,
                       [&](std::uint32_t a, std::uint32_t b) {
                         const float ca = centroid[a][axis], cb = centroid[b][axis];
                         return ca < cb || (ca == cb && a < b);
                       });
      const auto left = std::uint32_t(nodes_.size());
      nodes_[task.node].first = left;
      nodes_.push_back({});
      nodes_.push_back({});
      stack.push_back({left + 1, middle, task.end});
      stack.push_back({left, task.begin, middle});
    }
    // Boxes bottom-up: children come after their parent, so walk backwards. Padded a little so
    // that a triangle's own intersection test, not the box's rounding, decides an edge-on hit.
    for (std::size_t k = nodes_.size(); k-- > 0;) {
      Node& node = nodes_[k];
      vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
      if (node.count > 0) {
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
          const auto [a, b, c] = corners(order_[i]);
          lo = glm::min(lo, glm::min(a, glm::min(b, c)));
          hi = glm::max(hi, glm::max(a, glm::max(b, c)));
        }
        const vec3 pad = (hi - lo) * 1e-4f + (glm::abs(lo) + glm::abs(hi)) * 1e-6f;
        lo -= pad;
        hi += pad;
      } else {
        lo = glm::min(nodes_[node.first].lo, nodes_[node.first + 1].lo);
        hi = glm::max(nodes_[node.first].hi, nodes_[node.first + 1].hi);
      }
      node.lo = lo;
      node.hi = hi;
    }
  }

  std::size_t node_count() const { return nodes_.size(); }

  struct Hit {
    std::uint32_t triangle = 0;
    float s = 0, u = 0, v = 0;  // P + sN; barycentrics of corners 1 and 2
  };

  // The hit of the line origin + s·direction, |s| <= reach, with the smallest |s| (ties: the
  // lowest triangle index), or nullopt.
  std::optional<Hit> nearest(vec3 origin, vec3 direction, float reach) const {
    if (nodes_.empty()) return std::nullopt;
    std::optional<Hit> best;
    float best_key = reach;  // |s| of the best hit so far; nodes beyond it are skipped
    struct Entry {
      std::uint32_t node;
      float key;
    };
    std::array<Entry, 128> stack;
    std::size_t top = 0;
    const float root = box_key(nodes_[0], origin, direction, reach);
    if (root > reach) return std::nullopt;
    stack[top++] = {0, root};
    while (top > 0) {
      const Entry e = stack[--top];
      if (e.key > best_key) continue;
      const Node& node = nodes_[e.node];
      if (node.count > 0) {
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
          const std::uint32_t t = order_[i];
          Hit h;
          if (!intersect(t, origin, direction, h)) continue;
          const float key = std::abs(h.s);
          if (key > reach) continue;
          if (!best || key < best_key || (key == best_key && t < best->triangle)) {
            best = h;
            best_key = key;
          }
        }
        continue;
      }
      const float k0 = box_key(nodes_[node.first], origin, direction, reach);
      const float k1 = box_key(nodes_[node.first + 1], origin, direction, reach);
      // Nearer child on top of the stack, so it is searched first and prunes the other.
      const Entry near_child{k0 <= k1 ? node.first : node.first + 1, std::min(k0, k1)};
      const Entry far_child{k0 <= k1 ? node.first + 1 : node.first, std::max(k0, k1)};
      if (top + 2 > stack.size()) throw Error("bake_normal_map: BVH deeper than its traversal stack");
      if (far_child.key <= best_key) stack[top++] = far_child;
      if (near_child.key <= best_key) stack[top++] = near_child;
    }
    return best;
  }

 private:
  static constexpr std::uint32_t kLeafSize = 4;

  std::array<vec3, 3> corners(std::uint32_t t) const {
    const std::uint32_t* i = &mesh_.indices[std::size_t(t) * 3];
    return {mesh_.vertices[i[0]].position, mesh_.vertices[i[1]].position, mesh_.vertices[i[2]].position};
  }

  // The smallest |s| at which the line meets the box within |s| <= reach; +infinity for none.
  static float box_key(const Node& node, vec3 o, vec3 d, float reach) {
    float s0 = -reach, s1 = reach;
    for (int a = 0; a < 3; ++a) {
      if (d[a] == 0) {
        if (o[a] < node.lo[a] || o[a] > node.hi[a]) return std::numeric_limits<float>::infinity();
        continue;
      }
      float near = (node.lo[a] - o[a]) / d[a], far = (node.hi[a] - o[a]) / d[a];
      if (near > far) std::swap(near, far);
      s0 = std::max(s0, near);
      s1 = std::min(s1, far);
    }
    if (!(s0 <= s1)) return std::numeric_limits<float>::infinity();
    return s0 > 0 ? s0 : (s1 < 0 ? -s1 : 0.0f);
  }

  // Möller and Trumbore 1997, both faces: origin + s·d = (1 − u − v)·a + u·b + v·c.
  bool intersect(std::uint32_t t, vec3 o, vec3 d, Hit& hit) const {
    const auto [a, b, c] = corners(t);
    const vec3 e1 = b - a, e2 = c - a;
    const vec3 p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (det == 0 || !std::isfinite(det)) return false;  // the line is parallel to the triangle
    const float inv = 1.0f / det;
    const vec3 q = o - a;
    const float u = glm::dot(q, p) * inv;
    if (!(u >= 0 && u <= 1)) return false;
    const vec3 r = glm::cross(q, e1);
    const float v = glm::dot(d, r) * inv;
    if (!(v >= 0 && u + v <= 1)) return false;
    hit = {t, glm::dot(e2, r) * inv, u, v};
    return std::isfinite(hit.s);
  }

  const Mesh& mesh_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

enum Mark : std::uint8_t { kBackground = 0, kCovered = 1, kPadded = 2 };

}  // namespace

Image bake_normal_map(const Mesh& high, const Mesh& low, int size, BakeOptions options, BakeReport* report_out) {
  check_mesh(high, "high-poly");
  check_mesh(low, "low-poly");
  if (size < 1 || size > kMaxImageSize)
    throw Error("bake_normal_map: size must be in 1.." + std::to_string(kMaxImageSize) + ", got " +
                std::to_string(size));
  if (!std::isfinite(options.max_distance) || !(options.max_distance > 0))
    throw Error("bake_normal_map: max_distance must be finite and > 0, got " + std::to_string(options.max_distance));
  if (options.padding < 0)
    throw Error("bake_normal_map: padding must be >= 0, got " + std::to_string(options.padding));
  if (!low.vertices.empty() &&
      std::all_of(low.vertices.begin(), low.vertices.end(), [](const MeshVertex& v) { return v.tangent == vec4(0); }))
    throw Error("bake_normal_map: the low-poly mesh has no tangents (all zero): call generate_tangents first");

  BakeReport report;
  report.max_distance = options.max_distance;
  const vec4 flat = encode_normal(vec3(0, 0, 1), options.convention);
  Image image(size, size, flat);
  std::vector<std::uint8_t> mark(std::size_t(size) * std::size_t(size), kBackground);
  const Bvh bvh(high);
  report.bvh_nodes = bvh.node_count();

  for (std::size_t t = 0; t + 2 < low.indices.size(); t += 3) {
    const MeshVertex* v[3] = {&low.vertices[low.indices[t]], &low.vertices[low.indices[t + 1]],
                              &low.vertices[low.indices[t + 2]]};
    const glm::dvec2 a(v[0]->uv), b(v[1]->uv), c(v[2]->uv);
    const double area = cross2(b - a, c - a);
    if (area == 0 || !std::isfinite(area)) continue;
    const double n = size;
    const auto clamp_index = [size](double x) { return int(std::clamp(x, 0.0, double(size - 1))); };
    const int x0 = clamp_index(std::floor(std::min({a.x, b.x, c.x}) * n - 0.5));
    const int x1 = clamp_index(std::ceil(std::max({a.x, b.x, c.x}) * n - 0.5));
    const int y0 = clamp_index(std::floor((1 - std::max({a.y, b.y, c.y})) * n - 0.5));
    const int y1 = clamp_index(std::ceil((1 - std::min({a.y, b.y, c.y})) * n - 0.5));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        std::uint8_t& m = mark[std::size_t(y) * std::size_t(size) + std::size_t(x)];
        if (m != kBackground) continue;  // an earlier triangle has it
        const glm::dvec2 p((x + 0.5) / n, 1 - (y + 0.5) / n);
        // Barycentrics, divided by the signed area: a mirrored island (area < 0) works alike.
        const double w0 = cross2(c - b, p - b) / area, w1 = cross2(a - c, p - c) / area, w2 = cross2(b - a, p - a) / area;
        if (!(w0 >= 0 && w1 >= 0 && w2 >= 0)) continue;
        m = kCovered;
        ++report.texels_covered;
        const float b0 = float(w0), b1 = float(w1), b2 = float(w2);
        const vec3 position = b0 * v[0]->position + b1 * v[1]->position + b2 * v[2]->position;
        const vec4 tangent = b0 * v[0]->tangent + b1 * v[1]->tangent + b2 * v[2]->tangent;
        const mat3 tbn = tangent_frame(b0 * v[0]->normal + b1 * v[1]->normal + b2 * v[2]->normal, vec3(tangent), tangent.w);
        const std::optional<Bvh::Hit> hit = bvh.nearest(position, tbn[2], options.max_distance);
        if (!hit) {
          ++report.misses;
          continue;  // stays flat
        }
        ++report.hits;
        report.max_hit_distance = std::max(report.max_hit_distance, std::abs(hit->s));
        const std::uint32_t* h = &high.indices[std::size_t(hit->triangle) * 3];
        const vec3 normal = unit_normal((1 - hit->u - hit->v) * high.vertices[h[0]].normal +
                                        hit->u * high.vertices[h[1]].normal + hit->v * high.vertices[h[2]].normal);
        image.at(x, y) = encode_normal(glm::transpose(tbn) * normal, options.convention);
      }
  }

  // Dilation: each round reads the marks as the previous round left them.
  for (int round = 0; round < options.padding; ++round) {
    const std::vector<std::uint8_t> before = mark;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        if (before[std::size_t(y) * std::size_t(size) + std::size_t(x)] != kBackground) continue;
        vec4 sum(0);
        int count = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= size || ny >= size) continue;
            if (before[std::size_t(ny) * std::size_t(size) + std::size_t(nx)] == kBackground) continue;
            sum += image.at(nx, ny);
            ++count;
          }
        if (count == 0) continue;
        image.at(x, y) = sum / float(count);
        mark[std::size_t(y) * std::size_t(size) + std::size_t(x)] = kPadded;
        ++report.texels_padded;
      }
  }
  if (report_out) *report_out = report;
  return image;
}

}  // namespace glass
