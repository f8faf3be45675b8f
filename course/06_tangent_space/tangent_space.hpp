// Assignment 6: the tangent frame, the lecture's way, then normal mapping in tangent space.
// The functions you write, in student.cpp.
//
// T points along +u of the texture and B along +v, N is the vertex normal. A tangent is stored
// per vertex as glm::vec4(T, w): T unit length and orthogonal to N, and the handedness w = ±1,
// so that B = cross(N, T) · w (w = −1 where the texture is mirrored).
#pragma once

#include <vector>

#include <glass.hpp>

namespace student {

struct TriangleTangents {
  glm::vec3 tangent{0.0f};    // T, along +u; not normalised
  glm::vec3 bitangent{0.0f};  // B, along +v; not normalised
};

// Step 1: the triangle's T and B from the differences of its positions and uvs, solving
//   Δp1 = Δu1·T + Δv1·B,  Δp2 = Δu2·T + Δv2·B
// with Δp1 = p2 − p1, Δp2 = p3 − p1, (Δu1, Δv1) = uv2 − uv1, (Δu2, Δv2) = uv3 − uv1.
TriangleTangents triangle_tangents(glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, glm::vec2 uv1, glm::vec2 uv2, glm::vec2 uv3);

// Step 3: Gram-Schmidt. With N = normalize(n): T = normalize(t − N(N·t)); and the handedness
// w = +1 if (N, T, b) is right-handed (dot(cross(N, T), b) >= 0), else −1. Returns (T, w).
glm::vec4 orthonormalize(glm::vec3 n, glm::vec3 t, glm::vec3 b);

// Steps 1 to 4 over a mesh: each vertex sums the T and B of the triangles it belongs to, then
// orthonormalises them against its normal. One tangent per vertex, in the mesh's order. (The
// grader's meshes have no mirrored seams and no degenerate triangles.)
std::vector<glm::vec4> vertex_tangents(const glass::Mesh& mesh);

// Normal mapping: the normal a normal map's texel means, in the space n and tangent are in.
// n and tangent.xyz are interpolated (so neither unit nor quite orthogonal): rebuild
// N = normalize(n), T = normalize(t − N(N·t)), B = cross(N, T) · w, then return the unit
// vector TBN · m, where m is the decoded tangent-space normal.
glm::vec3 tangent_to_world(glm::vec3 n, glm::vec4 tangent, glm::vec3 m);

}  // namespace student
