// Assignment 6's reference solution, kept out of the student's folder. Compiled with COURSE_WRONG
// it is the deliberately wrong hand-in the suite grades too: the handedness from
// cross(T, N) instead of cross(N, T), so w has the wrong sign everywhere, B points along −v,
// and a normal map's bumps are lit upside down along v.
#include <cmath>

#include "tangent_space.hpp"

namespace student {

TriangleTangents triangle_tangents(glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, glm::vec2 uv1, glm::vec2 uv2, glm::vec2 uv3) {
  const glm::vec3 dp1 = p2 - p1, dp2 = p3 - p1;
  const glm::vec2 duv1 = uv2 - uv1, duv2 = uv3 - uv1;
  const float det = duv1.x * duv2.y - duv1.y * duv2.x;  // Cramer's rule on the 2x2 system
  return {(duv2.y * dp1 - duv1.y * dp2) / det, (duv1.x * dp2 - duv2.x * dp1) / det};
}

glm::vec4 orthonormalize(glm::vec3 n, glm::vec3 t, glm::vec3 b) {
  const glm::vec3 N = glm::normalize(n);
  const glm::vec3 T = glm::normalize(t - N * glm::dot(N, t));
#ifndef COURSE_WRONG
  const float w = glm::dot(glm::cross(N, T), b) < 0 ? -1.0f : 1.0f;
#else
  const float w = glm::dot(glm::cross(T, N), b) < 0 ? -1.0f : 1.0f;  // wrong: the cross product's order
#endif
  return glm::vec4(T, w);
}

std::vector<glm::vec4> vertex_tangents(const glass::Mesh& mesh) {
  std::vector<glm::vec3> t(mesh.vertices.size(), glm::vec3(0)), b(mesh.vertices.size(), glm::vec3(0));
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t k[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    const glass::MeshVertex &a = mesh.vertices[k[0]], &c = mesh.vertices[k[1]], &d = mesh.vertices[k[2]];
    const TriangleTangents tb = triangle_tangents(a.position, c.position, d.position, a.uv, c.uv, d.uv);
    for (const std::uint32_t v : k) t[v] += tb.tangent, b[v] += tb.bitangent;
  }
  std::vector<glm::vec4> out;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) out.push_back(orthonormalize(mesh.vertices[v].normal, t[v], b[v]));
  return out;
}

glm::vec3 tangent_to_world(glm::vec3 n, glm::vec4 tangent, glm::vec3 m) {
  const glm::vec3 N = glm::normalize(n);
  const glm::vec3 T = glm::normalize(glm::vec3(tangent) - N * glm::dot(N, glm::vec3(tangent)));
  const glm::vec3 B = glm::cross(N, T) * (tangent.w < 0 ? -1.0f : 1.0f);
  return glm::normalize(T * m.x + B * m.y + N * m.z);
}

}  // namespace student
