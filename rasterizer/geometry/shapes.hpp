// Procedural shapes with their normals and texture coordinates. Every shape winds its
// triangles counter-clockwise seen from outside, and its normals are unit length and
// never NaN (poles and seams included).
#pragma once

#include "../mesh.hpp"

namespace glass {

// An axis-aligned cube centred on the origin: 24 vertices (each face its own four, with
// the face's normal), 12 triangles. Each face carries the whole texture, upright when
// the face is seen from outside with +y (or, for the top and bottom faces, −z) up.
Mesh make_cube(float half_extent = 1.0f);

// A quad in the z = 0 plane over [-1, 1]², facing +z, uv [0, 1]².
Mesh make_quad();

// A UV sphere of `radius` about the origin: `segments` around the y axis (≥ 3), `rings`
// from pole to pole (≥ 2). u = longitude / 2π, 0 at −z, growing towards −x (to the right
// seen from outside, so a texture is not mirrored);
// v = 0 at the south pole (−y), 1 at the north. The seam (u = 0 and u = 1) has two
// columns of vertices with the same positions; each pole has one vertex per segment,
// with u at the middle of its segment, so no triangle is degenerate.
Mesh make_uv_sphere(int segments = 32, int rings = 16, float radius = 1.0f);

// A grid of nx × nz cells in the y = 0 plane over [−half_extent, half_extent]², facing +y;
// u along +x, v along −z (so the texture is upright seen from above with −z ahead).
Mesh make_plane(int nx = 1, int nz = 1, float half_extent = 1.0f);

// A torus about the y axis: the tube's centre circle has radius `major`, the tube `minor`.
Mesh make_torus(float major = 1.0f, float minor = 0.35f, int segments = 48, int sides = 24);

}  // namespace glass
