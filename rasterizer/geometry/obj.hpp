// Wavefront OBJ (and MTL) loading, through tinyobjloader.
//
// What you get: one Mesh per material used (ObjModel::meshes, in ascending material
// index, faces without a material first), each an indexed triangle list ready for draw().
//   - Polygons are triangulated (a quad splits along its shorter diagonal, tinyobjloader's
//     rule); the winding of the file is kept, so counter-clockwise files stay front-facing.
//   - A vertex is one distinct (position, uv, normal) index triple of the file: corners that
//     share a position but not a normal or uv are split (a cube with per-face normals has
//     24 vertices, not 8), identical triples are shared. Vertices appear in the order
//     their triples are first met, so the result is deterministic.
//   - Corners without a normal get the angle-weighted average of the face normals around
//     their position (Thürmer and Wüthrich 1998), over all faces of the file; smoothing
//     groups (`s`) are ignored. File normals are normalised.
//   - Corners without a uv get (0, 0) and the mesh's has_uvs is false. OBJ's v = 0 is the
//     bottom of the picture, as in Glass, so uvs are taken as written.
//   - Tangents are left zero.
//
// Materials keep the MTL's numbers as written: Kd and Ks are usually meant as sRGB-ish
// display values; Glass does not convert them (convert with srgb_to_linear if you treat
// them as sRGB). Texture paths are resolved relative to the MTL file that defines them, a
// backslash read as a folder separator (`map_Kd .\wood.jpg`, as Windows tools write it);
// the textures themselves are not loaded or checked (the scene layer loads them: file_materials.hpp).
//
// Errors (glass::Error, naming the file and, where there is one, the line as `file:line`):
// a file that cannot be opened; a malformed `v`, `vt`, `vn` or `f` line (too few or bad
// numbers, NaN or infinity, a face of fewer than three corners); a
// face index that is zero or out of range (relative indices included); an `mtllib` file
// that cannot be found or read and a `usemtl` naming a material no MTL file defines (a
// missing material is an error, not a silent default); and a file with no faces at all
// (an empty mesh is almost always a truncated or wrong file). Lines (`l`), points (`p`)
// and unknown keywords are skipped, with a warning for `l` and `p`. A normal of zero length
// (real files have them: assimp's spider.obj) is no normal: the corners that use it get the
// computed one, with a warning naming its line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "../mesh.hpp"

namespace glass {

struct ObjMaterial {
  std::string name;
  vec3 diffuse{0.0f};          // Kd, as written (not converted from sRGB)
  vec3 specular{0.0f};         // Ks, as written
  float shininess = 1.0f;      // Ns, the Phong exponent (defaults as tinyobjloader's)
  std::filesystem::path diffuse_map;   // map_Kd; empty when absent
  std::filesystem::path normal_map;    // norm
  std::filesystem::path bump_map;      // map_Bump / bump (a height map, by convention)
  float dissolve = 1.0f;               // d (or 1 − Tr): the opacity; Glass draws every material opaque
};

struct ObjMesh {
  Mesh mesh;
  int material = -1;      // index into ObjModel::materials; -1 = no usemtl
  bool has_uvs = false;   // every corner had a vt index (otherwise missing uvs are 0)
  bool has_normals = false;  // every corner had a vn index (otherwise some were computed)
};

struct ObjModel {
  std::vector<ObjMesh> meshes;        // one per material used, never empty
  std::vector<ObjMaterial> materials;  // in the order the MTL files define them
  std::vector<std::string> warnings;   // what tinyobjloader and the checks let pass
};

ObjModel load_obj(const std::filesystem::path& path);

}  // namespace glass
