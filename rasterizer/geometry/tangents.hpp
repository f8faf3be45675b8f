// Per-vertex tangent frames for normal mapping, by the lecture's method, one step a function:
//
//   1. triangle_tangents: each triangle's T and B from its positions and uvs (T along +u, B along +v);
//   2. generate_tangents: each vertex sums the T and B of the triangles around it;
//   3. orthonormalize: Gram-Schmidt against the vertex normal, then normalise;
//   4. the handedness w = ±1 = sign(dot(cross(N, T), B)) goes into MeshVertex::tangent.w, so a
//      shader rebuilds B = cross(N, T.xyz) · T.w (bitangent() below).
//
// Mirrored uv islands. A triangle's handedness is taken at each of its corners,
// sign(dot(cross(N_vertex, T), B)) (0 counts as +1). Triangles of opposite handedness are never
// averaged into one tangent: a vertex used by both kinds is split. The vertex is duplicated
// (appended at the end of mesh.vertices, in ascending order of the original vertex's index) and
// the corners of the minority handedness, counted in triangles, are re-indexed to the copy; on a
// tie the w = −1 corners move. The original keeps the majority. Deterministic: the result depends
// only on the mesh, never on addresses or threads.
//
// Degenerate input never gives NaN or a zero tangent:
//   - A triangle is degenerate, and contributes to no vertex, when its uv area is zero or tiny
//     relative to its uv edges, |det| <= kUvAreaEpsilon · |Δuv1| · |Δuv2| (det the 2×2 uv
//     determinant, i.e. the sine of the angle between the uv edges is at most kUvAreaEpsilon:
//     coincident uvs, collinear uvs, uv slivers); when its positions are likewise collinear,
//     |cross(Δp1, Δp2)| <= kPositionAreaEpsilon · |Δp1| · |Δp2| (repeated vertices, position
//     slivers); or when anything it computes is not finite. Both tests are relative, so a tiny
//     but well-shaped triangle (a small uv island, a dense mesh) is still used.
//   - A vertex whose summed tangent has no usable part orthogonal to its normal (no
//     non-degenerate triangle, a tangent along the normal, sums that cancel) gets the fallback
//     frame built from the normal alone (Duff et al. 2017), with w = +1. So does a vertex no
//     triangle uses, and a vertex whose normal is zero-length or not finite: its frame is built
//     from (0, 0, 1) (unit_normal), i.e. tangent (1, 0, 0, +1), and its corners take no part in
//     the handedness split.
//   - Otherwise w is the handedness its corners share (the split made it common).
// TangentReport counts all three.
//
// Preconditions (glass::Error, with the values): indices come in threes and are in range.
#pragma once

#include <cstddef>
#include <optional>

#include "../normalize.hpp"
#include "../wide.hpp"
#include "../mesh.hpp"

namespace glass {

// Relative thresholds (see above): sines of the angle between a triangle's two edges, in uv and in
// position space. Float rounding of the 2×2 determinant is ~1e-7 of |Δuv1|·|Δuv2|; 1e-6 leaves margin.
inline constexpr float kUvAreaEpsilon = 1e-6f;
inline constexpr float kPositionAreaEpsilon = 1e-6f;
// A summed tangent whose part orthogonal to N is at most this fraction of its length is "along N".
inline constexpr float kTangentEpsilon = 1e-3f;

struct TriangleTangents {
  vec3 tangent{0.0f};    // T, along +u; zero when degenerate
  vec3 bitangent{0.0f};  // B, along +v; zero when degenerate
  bool degenerate = true;
};

// Step 1. With Δp1 = p2 − p1, Δp2 = p3 − p1 and the uv differences (Δu1, Δv1), (Δu2, Δv2):
//   det = Δu1·Δv2 − Δv1·Δu2,  T = (Δv2·Δp1 − Δv1·Δp2) / det,  B = (Δu2·Δp1 − Δu1·Δp2) / −det.
// Not normalised: the lecture sums them as they come.
TriangleTangents triangle_tangents(vec3 p1, vec3 p2, vec3 p3, vec2 uv1, vec2 uv2, vec2 uv3);

// n normalised (to unit length even when tiny or huge), or (0, 0, 1) when n is zero-length (every
// component under 1e-30: zero or denormal) or not finite.
vec3 unit_normal(vec3 n);

// The first vector of Duff, Burgess, Christensen, Hery, Kensler, Liani and Villemin, "Building an
// Orthonormal Basis, Revisited", JCGT 6(1), 2017, the branchless copysign version: for a unit n,
// b1 with (b1, cross(n, b1), n) a right-handed orthonormal basis. Continuous except where n.z
// changes sign. n is passed through unit_normal first.
vec3 orthonormal_tangent_from_normal(vec3 n);

// Step 3. Gram-Schmidt: with n normalised, t ← t − n(n·t), normalised; then
// b ← b − n(n·b) − t(t·b), and w = sign(dot(cross(n, t), b)), +1 when that is 0. t is normalised
// before b is projected (so t(t·b) is the projection), and projected out of n twice (re-orthogonalisation)
// so it is orthogonal to n to float precision even when t was nearly along n. nullopt when t has no usable part orthogonal to n (kTangentEpsilon) or is not
// finite, or when n is zero-length or not finite: the caller falls back to
// orthonormal_tangent_from_normal.
std::optional<vec4> orthonormalize(vec3 n, vec3 t, vec3 b);

// B from a stored tangent: cross(unit_normal(n), tangent.xyz) · tangent.w.
vec3 bitangent(vec3 n, vec4 tangent);

// The orthonormal frame a shader rebuilds from an interpolated (unnormalised) normal n, tangent t
// and handedness w, as the columns T, B, N of a mat3 (TBN: tangent space to the space n and t are
// in; its transpose goes back):
//   N = unit_normal(n);  T = normalize(t − N(N·t)), or orthonormal_tangent_from_normal(N) when t
//   has no usable part orthogonal to N (kTangentEpsilon, or t zero);  B = cross(N, T) · (w < 0 ? −1 : +1).
// The normal-mapping shaders call it per vertex or per fragment; the baker (bake.hpp) uses the
// same frame, so a baked map reads back as it was baked.
mat3 tangent_frame(vec3 n, vec3 t, float w);

// The same frame as three columns, written once over the lane type (wide.hpp): V is a glm::vec3
// (tangent_frame above is this at V = vec3) or a WVec3, 8 interpolated frames at once, the same
// bits per lane. frame * v is TBN · v as GLM's mat3 * vec3 computes it. Where T has no usable
// part orthogonal to N (rare), that lane takes orthonormal_tangent_from_normal.
template <class V>
struct Frame {
  V t, b, n;
  V operator*(V v) const { return t * v.x + b * v.y + n * v.z; }
};
template <class V>
inline Frame<V> tangent_frame_of(V n, V t, lane_t<V> w, mask_t<V> active = mask_t<V>(true)) {
  using F = lane_t<V>;
  const V normal = safe_normalize(n, V(vec3(0, 0, 1)), active);  // unit_normal(n)
  const V along = t - normal * dot(normal, t);
  const F len = length(along);
  const auto usable = isfinite(len) && len > kTangentEpsilon * length(t);
  const F handedness = select(w < 0.0f, F(-1.0f), F(1.0f));
  const auto rare = active && !usable;
  if (none_of(rare)) [[likely]] {
    const V tangent = along / len;
    return {tangent, cross(normal, tangent) * handedness, normal};
  }
  V tangent = along / len;
  for_each_lane(rare, [&](int i) { set_lane(tangent, i, orthonormal_tangent_from_normal(lane(normal, i))); });
  return {tangent, cross(normal, tangent) * handedness, normal};
}

struct TangentReport {
  std::size_t degenerate_triangles = 0;  // triangles that contributed nothing
  std::size_t fallback_vertices = 0;     // vertices given the frame from their normal alone
  std::size_t split_vertices = 0;        // vertices duplicated for handedness (= vertices added)
};

// Steps 1 to 4 over the whole mesh: fills every vertex's tangent (unit, orthogonal to its
// normal, w = ±1), splitting vertices shared by mirrored triangles (so mesh.vertices may grow
// and mesh.indices may change, never their count).
TangentReport generate_tangents(Mesh& mesh);

// Which generator fills the tangents: the lecture's method above (the default, the teaching
// path), or the MikkTSpace-compatible one (mikktspace.hpp), which assets baked by Blender and
// most tools, and glTF without TANGENT attributes, assume.
enum class TangentMethod { lecture, mikktspace };
TangentReport generate_tangents(Mesh& mesh, TangentMethod method);

}  // namespace glass
