#include "shapes.hpp"

namespace glass {

namespace {

// Appends the face with centre c·h, facing n, with `right` and `up` spanning it as
// seen from outside: corners (−r −u), (r −u), (r u), (−r u), counter-clockwise.
void add_face(Mesh& m, vec3 n, vec3 right, vec3 up, float h) {
  const auto base = std::uint32_t(m.vertices.size());
  const vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const vec3 corner[4] = {-right - up, right - up, right + up, -right + up};
  for (int i = 0; i < 4; ++i) m.vertices.push_back({(n + corner[i]) * h, n, uv[i], vec4(0)});
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

}  // namespace

Mesh make_cube(float h) {
  Mesh m;
  add_face(m, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, h);    // front (+z)
  add_face(m, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}, h);   // right (+x)
  add_face(m, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}, h);  // back (−z)
  add_face(m, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, h);   // left (−x)
  add_face(m, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}, h);   // top (+y)
  add_face(m, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}, h);   // bottom (−y)
  return m;
}

Mesh make_quad() {
  Mesh m;
  add_face(m, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 1.0f);
  for (MeshVertex& v : m.vertices) v.position.z = 0;
  return m;
}

}  // namespace glass
