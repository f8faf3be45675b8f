// Procedural shapes with their normals and texture coordinates.
#pragma once

#include "mesh.hpp"

namespace glass {

// An axis-aligned cube centred on the origin: 24 vertices (each face its own four, with
// the face's normal), 12 triangles. Each face carries the whole texture, upright when
// the face is seen from outside with +y (or, for the top and bottom faces, −z) up.
Mesh make_cube(float half_extent = 1.0f);

// A quad in the z = 0 plane over [-1, 1]², facing +z, uv [0, 1]².
Mesh make_quad();

}  // namespace glass
