// Per-vertex tangent frames compatible with MikkTSpace (Morten S. Mikkelsen, "Simulation of
// Wrinkled Surfaces Revisited", 2008, and his reference mikktspace.h/.c, 2011, zlib licence),
// the frames Blender and most bakers write normal maps against, and the ones glTF 2.0 says a
// client SHOULD generate when a mesh has no TANGENT attribute. Written here from the published
// description and the reference's algorithm; no reference code is compiled into Glass. The
// lecture method (tangents.hpp) stays the default and the teaching path.
//
// What is computed, for a mesh of triangles (the reference's steps, in its order):
//
//   1. Weld. Two corners are one vertex when they use the same Glass vertex, or when their
//      vertices' position, normal and uv are equal (float ==, so −0 equals +0; a vertex with a
//      NaN anywhere welds with no other vertex). Identity only: a welded class's attributes are
//      equal, so which vertex stands for it changes nothing.
//   2. Degenerate triangles: two corners at equal positions. They take no part in steps 3 to 5.
//   3. Per triangle (reference eq. 18 and 19): with Δp1 = p2 − p1, Δp2 = p3 − p1 and the uv
//      differences (Δu1, Δv1), (Δu2, Δv2),
//        area = Δu1·Δv2 − Δv1·Δu2       (twice the signed uv area),
//        os = Δv2·Δp1 − Δv1·Δp2,  ot = −Δu2·Δp1 + Δu1·Δp2,
//      the directions of +u and +v on the triangle (the lecture's T and B times det, so along
//      them up to sign). The triangle preserves orientation when area > 0. When |area| > FLT_MIN,
//      os and ot are normalised and multiplied by sign(area), so they point along +u and +v;
//      the triangle is "good" when also |os|/|area| and |ot|/|area| exceed FLT_MIN (and, in
//      Glass only, everything is finite). A triangle that is not good ("group with anything")
//      contributes nothing, but adopts the orientation of the first group that reaches it.
//   4. Groups (the reference's "4 rules"). Triangles are neighbours across an edge whose two
//      welded vertices they share with opposite winding (where more than two triangles share an
//      edge, each in triangle order pairs with the first later, still unpaired one that runs it
//      the other way). Around each welded vertex, its corners
//      are grouped by connectivity through such edges and by orientation: a group grows from a
//      good triangle's corner, depth first across the two edges at that corner, and stops at a
//      triangle of the other orientation. Groups are made in triangle order, corner 0, 1, 2.
//   5. Each group's tangent: with n the vertex normal (normalised), each good triangle in the
//      group adds os projected onto the plane ⟂ n and normalised, weighted by its angle at the
//      corner (the angle between its two edges there, both projected onto that plane: acos of
//      their clamped dot product), in ascending triangle order; the sum is normalised. The sign
//      is +1 when the group preserves orientation, −1 when not. Strictly, as in the reference,
//      each triangle f of the group sums over its subgroup: the group's triangles whose projected
//      os and ot are both within the angular threshold of f's (and any not-good one). With the
//      reference's default threshold, 180° (genTangSpaceDefault), that is the whole group unless
//      a projected os or ot is opposite f's (cosine −1 in float: within about 2e-4 rad).
//   6. Corners of a degenerate triangle copy the result of the first corner (in triangle order)
//      of a non-degenerate triangle at the same welded vertex.
//
// Sign convention. The bitangent is cross(N, T.xyz) · w, as in glTF and in mesh.hpp, and w comes
// from the sign of the uv area alone (not from N). Glass's uvs have v = 0 at the bottom, as
// Blender's do when it bakes with MikkTSpace, so these are the frames such a bake assumes, with no
// sign flip. (glTF's v runs down and is flipped at load; MikkTSpace fed unflipped glTF uvs would
// negate every w.)
//
// Where Glass differs from the reference. Only where the reference hands back no tangent of its
// own (its default (1, 0, 0) with w = −1, which need not be orthogonal to N, or a zero vector):
//   - A corner in no group and still without a tangent after step 6 (a not-good triangle's
//     corner no group reached, e.g. a zero-uv-area triangle sharing only a vertex with good ones;
//     a degenerate triangle's corner whose source had none) copies the first corner, in triangle
//     order, at the same welded vertex that got a tangent from a group. So such a triangle does
//     not split the vertex.
//   - A corner left without a tangent even so, or whose group's sum is zero or has no usable
//     part orthogonal to N (kTangentEpsilon), or whose vertex normal is zero-length or not
//     finite, gets the frame from the normal alone (orthonormal_tangent_from_normal, Duff et al.
//     2017) with w = +1, as the lecture method does.
//   - A triangle whose numbers overflow (a non-finite os or ot, or one that normalises to zero)
//     is not good; the reference would go on with NaN or zero.
// And, changing results by float rounding only:
//   - Every tangent is finally projected off n once more and normalised (orthonormalize in
//     tangents.hpp), so that it is orthogonal to N to float precision (moves it ~1e-7 rad).
//   - Normals are normalised before projecting (the reference assumes unit normals).
// Not needed in Glass: meshes are triangles only, so the reference's quad handling (splitting
// along the shorter uv diagonal, averaging the two triangles' frames) never arises; magnitudes
// (fMagS, fMagT) and the reference's bitangent are not kept: Glass stores (tangent.xyz, w), the
// reference's "basic" output (setTSpaceBasic).
//
// Measured against the reference's own output (per corner, wherever it gives a tangent):
// identical signs, and within 1e-7 rad on spheres, tori, cubes, planes, mirrored, jittered and
// degenerate meshes, 2e-6 rad on a random non-manifold soup whose normals lean far from its
// faces (tests/mikktspace_test.cpp holds two such tables of the reference's output).
//
// Storing per vertex. MikkTSpace answers per corner; Glass stores one tangent per vertex. The
// corners of a Glass vertex whose (tangent, w) differ (mirrored uv islands meeting there, or
// corners in separate groups) are split: for each vertex in ascending index order, the first
// result in corner order stays on the vertex and each further distinct result, in the order of
// its first corner, goes to a copy appended at the end of mesh.vertices, its corners re-indexed
// to it. mesh.indices never changes length. A vertex no triangle uses gets the frame from its
// normal alone, w = +1.
//
// Determinism: the result depends only on the mesh (values and order), never on addresses,
// threads or hash order; every sort is on a total order of distinct keys. Same mesh, same bits.
//
// TangentReport: degenerate_triangles counts the triangles that contributed no tangent (step 2
// degenerate, or not good in step 3); fallback_vertices the vertices, after splitting, given the
// frame from the normal alone; split_vertices the copies appended.
//
// Preconditions (glass::Error, with the values): indices come in threes and are in range.
#pragma once

#include "tangents.hpp"

namespace glass {

TangentReport generate_tangents_mikktspace(Mesh& mesh);

}  // namespace glass
