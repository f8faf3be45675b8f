// Mesh simplification: a thin wrapper round meshoptimizer's meshopt_simplify (0.18), the
// edge-collapse simplifier with quadric error metrics (Garland and Heckbert 1997).
//
// What meshopt_simplify does, and what that means here:
//   - It collapses edges, moving a vertex onto one of its neighbours: every vertex it keeps is
//     an input vertex, unchanged. So the result's positions, uvs and tangents are the input's
//     (a subset of mesh.vertices), and a uv layout survives as long as no collapse crosses it.
//   - uv seams. A seam is a pair of vertices with the same position and different uvs (each
//     side of the cut its own). meshopt_simplify finds them itself: it welds vertices with
//     bit-identical positions for its topology, and lets a seam vertex collapse only along its
//     seam, onto the next seam vertex, both sides together, so the cut stays closed and each
//     side keeps its own uvs. A position where more than two uv wedges meet (a corner of three
//     uv islands) is locked: it never moves. So: give seam duplicates bit-identical positions
//     (+0 and −0 differ there) and the uv layout is kept; do not weld them beforehand
//     (meshopt_generateShadowIndexBuffer by position would merge the two sides' uvs).
//   - A known limit of 0.18: its flip check looks at one collapse at a time, so a series of
//     collapses can still fold a triangle over its neighbour, now and then (2 to 20 triangles
//     of 500 on the lesson's mesh; zeux/meshoptimizer#346, fixed in 0.21 by #710's angle
//     cutoff). The result stays closed (no seam opens), but an edge there may have four
//     triangles, and a flipped triangle is culled as a back face (a hole) and drags the
//     recomputed normals round. So, with options.repair_flips (the default), a triangle counts
//     as flipped when its face normal points against the sum of its corners' input normals
//     (the kept vertices keep theirs: they still say where "out" is), and each is mended by an
//     edge swap with a neighbour across an edge they share by vertex index (so never across a
//     uv seam) when the swapped pair faces out. Flips the swap cannot mend (along seams, in
//     the lesson) stay; SimplifyReport counts what was found, mended and left.
//   - It stops at or a little under target_triangles (each pass collapses a batch of edges),
//     or above it when options.target_error (relative to the mesh's extent) would be exceeded
//     or topology forbids more collapses (a closed mesh cannot go below a handful of triangles).
//     SimplifyReport says where it stopped and the error it reached.
//   - Unused vertices are then dropped and the rest renumbered in order of first use
//     (as meshopt_optimizeVertexFetch orders them), so the result holds only what its triangles use.
//
// Normals. By default (options.normals = SimplifyNormals::recompute) the result's normals are
// recomputed from its own faces, angle-weighted (Thürmer and Wüthrich 1998) and shared by every
// vertex with the same position (bit for bit, −0 = +0; so a uv seam shows no crease). Why not
// keep the high-poly normals of the kept vertices: those are the detail's normals at one point of a
// bumpy surface, tilted at random relative to the coarse faces; the low-poly mesh must shade as
// the smooth surface its faces describe, and a normal-map baker (bake.hpp) casts along this
// interpolated normal and stores the detail relative to it. SimplifyNormals::keep keeps the
// input's.
// Tangents are kept as they come: call generate_tangents on the result (its faces changed).
//
// Preconditions (glass::Error, with the values): indices in threes and in range,
// target_triangles >= 1, a finite target_error >= 0.
#pragma once

#include <cstddef>

#include "../mesh.hpp"

namespace glass {

enum class SimplifyNormals { recompute, keep };

struct SimplifyOptions {
  // The largest deformation meshoptimizer may make, relative to the mesh's extent
  // (meshopt_simplifyScale: its largest side). 1 (the default) lets the triangle count decide.
  float target_error = 1.0f;
  bool lock_border = false;  // meshopt_SimplifyLockBorder: keep open borders where they are
  SimplifyNormals normals = SimplifyNormals::recompute;
  bool repair_flips = true;  // edge swaps for meshoptimizer 0.18's flipped triangles (see above)
};

struct SimplifyReport {
  std::size_t triangles_before = 0, triangles_after = 0;
  std::size_t vertices_before = 0, vertices_after = 0;
  float relative_error = 0;  // meshoptimizer's result_error: deformation / extent
  float absolute_error = 0;  // relative_error × meshopt_simplifyScale, in the mesh's units
  std::size_t flipped_before_repair = 0;  // triangles facing against their corners' input normals
  std::size_t flips_repaired = 0;         // edge swaps made
  std::size_t flipped_after = 0;          // flipped triangles left
};

struct SimplifyResult {
  Mesh mesh;
  SimplifyReport report;
};

// Simplifies `mesh` towards `target_triangles` (see above). A mesh already at or under the
// target comes back with its triangles unchanged (unused vertices still dropped).
SimplifyResult simplify(const Mesh& mesh, std::size_t target_triangles, SimplifyOptions options = {});

// Replaces every normal with the angle-weighted sum of the normals of the faces around it,
// normalised: each face contributes its unit normal times its interior angle at the vertex.
// Vertices with the same position (bit for bit, −0 = +0) share one sum (seams and poles show no crease). A
// vertex no usable face touches keeps (0, 0, 1), never NaN. Preconditions as for simplify.
void recompute_normals(Mesh& mesh);

}  // namespace glass
