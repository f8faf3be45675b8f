// glTF 2.0 loading (.gltf with external or data-URI buffers, and .glb), through tinygltf.
//
// What you get: one GltfMesh per (node, triangle primitive) of the scene, in the order a
// depth-first walk of the scene meets them (a node's meshes before its children's, children
// in the order listed), each an indexed triangle list ready for draw(), in world space.
//   - The scene is the file's `scene`, else scenes[0]; with no scenes at all, every root node
//     (a node nobody lists as a child); with no nodes either, every mesh once, untransformed.
//   - Node transforms are baked in: each node's world matrix W = parent's W × local, the
//     local matrix being `matrix` or T × R × S (glTF 2.0, "Transformations"). Positions go
//     through W, normals through the inverse transpose of its upper 3×3 (then normalised),
//     tangents through the upper 3×3 (then normalised; M t stays orthogonal to M^-T n, since
//     (M t)·(M^-T n) = t·n).
//   - Mirroring (det W < 0). glTF ("Meshes"): the determinant's sign decides the winding, so
//     a mirrored node's triangles are clockwise; Glass wants counter-clockwise front faces,
//     so the second and third index of each triangle are swapped. The mirror also reverses
//     the handedness of the frame: with T' = M T, B' = M B, N' = M^-T N, cross(N', T') = −B'
//     when det M < 0 (e.g. M = diag(−1, 1, 1), T = x, N = z, B = y: cross(z, −x) = −y), so
//     tangent.w is negated. GltfMesh::mirrored says it happened. A node whose W is singular
//     (a zero scale, often an animation's "hidden") is skipped with a warning.
//   - Cameras: each node with a camera gives a GltfCamera (below), in walk order.
//   - Skins, morph targets, animations and lights are ignored (a warning for skins and morph
//     targets, which would change the shape).
//
// Primitives. Modes TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (converted to triangles by
// the spec's formulas, "Meshes", strips alternating so every triangle keeps the winding);
// POINTS and LINES* are skipped with a warning. Indexed (u8, u16, u32 indices) or not.
// Attributes read: POSITION, NORMAL, TANGENT, TEXCOORD_0, of any component type the
// accessor reader knows (float; normalised or plain (u)int8/(u)int16, decoded by the spec's
// normalised-integer equations, as KHR_mesh_quantization allows), so normalised u8/u16 uvs
// work; and COLOR_0 (VEC3 or VEC4 of float or normalised u8/u16, as glTF allows; another type is
// an error) into MeshVertex::color, linear, alpha 1 for VEC3, each component finite and ≥ 0
// (values above 1 are kept). Other TEXCOORD_n are ignored; COLOR_1 and on warn. An accessor without a bufferView reads as
// zeros (as the spec says); sparse accessors are refused.
//   - UV: glTF's (0, 0) is the top-left of the image, Glass's v = 0 the bottom (texture.hpp),
//     so v_glass = 1 − v_gltf; u is kept. A texel keeps its place in the picture.
//   - Tangent handedness is kept: w_glass = w_gltf (only the mirroring above negates it).
//     Why, although v flips: glTF defines bitangent = cross(normal, tangent.xyz) × w
//     ("Meshes") as the +Y axis of the normal texture, and +Y is "up" in the image
//     ("Normal Texture": "+X is right and +Y is up"), i.e. towards row 0, which is
//     DEcreasing v_gltf. So glTF's bitangent is −∂p/∂v_gltf = +∂p/∂v_glass, exactly Glass's
//     bitangent (along +v: normal_encoding.hpp, tangents.hpp). The flip of v and the "up" of the
//     image cancel; an upright, unmirrored mapping has w = +1 in both. (Had glTF's bitangent
//     been +∂p/∂v_gltf, w would flip; it is not.) gltf_test checks it against the lecture
//     generator run on the loaded (flipped) uvs, for both handednesses.
//   - Missing NORMAL: glTF ("Meshes") says clients MUST compute flat normals and then ignore
//     any TANGENT. Each triangle gets its own three vertices with its face normal (a
//     degenerate triangle gets (0, 0, 1)); has_normals is false.
//   - Missing TEXCOORD_0: uvs are (0, 0), has_uvs is false.
//   - Missing TANGENT (or ignored, or with a zero-length or non-finite tangent, which warns):
//     generate_tangents(mesh, TangentMethod::mikktspace) in the mesh's own space, before the
//     node transform (glTF: "clients SHOULD calculate tangents using default MikkTSpace
//     algorithms"), when GltfOptions::tangents says so: by default only for a primitive
//     whose material has a normal texture (the only use glTF gives them); otherwise tangents
//     stay zero (mesh.hpp). tangents_generated says which. Generation may split vertices.
//   - Normals and tangents from the file are normalised; a zero-length or non-finite normal
//     becomes (0, 0, 1) with a warning. tangent.w is taken as its sign (0 counts as +1).
//
// Materials (GltfModel::materials, in file order; GltfMesh::material indexes them, −1 = none,
// which glTF renders as the default material: white, metallic 1, roughness 1):
//   - base_color_factor: linear RGBA, as glTF defines it (no conversion).
//   - base_color_texture: sRGB-decoded to linear, always, as glTF requires ("MUST contain
//     8-bit values encoded with the sRGB transfer function"): read as numbers and decoded
//     with srgb_to_linear, not through ColorRole::color, which would believe a PNG tagged
//     linear (gAMA). Alpha is linear.
//   - normal_texture: numbers (ColorRole::data, never sRGB-decoded), with normal_scale;
//     glTF's normal maps use the OpenGL convention (+Y up), NormalMapConvention::opengl.
//   - metallic_roughness_texture and occlusion_texture: numbers (ColorRole::data); emissive_texture
//     sRGB-decoded as the base colour's. Factors, alpha mode, cutoff and double-sided as written.
//     The scene layer draws them (scene/file_materials.hpp); load_gltf itself only reads them.
//   - Factors are checked: baseColorFactor, metallicFactor, roughnessFactor, occlusion strength
//     and alphaCutoff within glTF's ranges ([0, 1], the cutoff ≥ 0), emissiveFactor finite and
//     ≥ 0, the normal scale finite; an alphaMode not OPAQUE, MASK or BLEND is an error.
//   Textures are Glass Textures (v = 0 at the bottom), loaded once per (image, role) through
//   load_image (OpenImageIO): external files relative to the .gltf (with %XX decoded);
//   data-URI and bufferView images (PNG or JPEG, told by their first bytes) through a
//   temporary file in temp_directory_path(), removed after reading.
//   tinygltf decodes no image (a custom image loader keeps the encoded bytes). Samplers become
//   SamplerStates (gltf_sampler, below). KHR_texture_transform (offset, rotation, scale) becomes
//   each texture's UvTransform (uv_transform.hpp), its numbers checked finite; the extension may be
//   required. A texture read through TEXCOORD_n with n > 0 (its own texCoord, or the extension's)
//   warns: only TEXCOORD_0 is loaded, and that is used.
//
// Errors (glass::Error, each starting with the file's name, then what and where, as
// `primitive 0 of mesh 'm'` or `accessor 3`): a missing file; what tinygltf cannot parse
// (its message); an extensionsRequired entry Glass does not support (named, with a word on
// the Draco, meshopt and Basis Universal compressions; read from the JSON before tinygltf parses
// the file, whose own error on a Draco file names no extension); a COLOR_0 of a type glTF does
// not allow, or NaN, infinite or negative; a KHR_materials_emissive_strength that is not a
// finite number ≥ 0; a camera out of glTF's ranges (GltfCamera); a Draco-compressed primitive without
// an uncompressed fallback; an accessor, buffer view or index out of its bounds or of the
// wrong type; sparse accessors; NaN or infinite positions or TEXCOORD_0s; a missing or
// unreadable texture (naming the texture's file or source and the glTF file); a node graph
// with a cycle; and a scene with no triangle primitive at all. What is skipped or ignored
// goes into warnings (each once), among them every extensionsUsed entry Glass ignores. A .glb
// is told by its magic "glTF", whatever the file's name.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "../texture/sampler.hpp"
#include "../texture/texture.hpp"
#include "../texture/uv_transform.hpp"
#include "../mesh.hpp"

namespace glass {

// An accessor without a bufferView reads as zeros, so no byte in the file bounds its count: Glass
// refuses more than this many elements in one (2^24: 800 MB of vertices), rather than allocating
// whatever a broken or hostile file claims.
inline constexpr std::size_t kMaxGltfZeroAccessorCount = std::size_t(1) << 24;

// When a primitive without (usable) TANGENTs gets MikkTSpace tangents.
enum class GltfTangents {
  if_normal_mapped,  // its material has a normal texture (glTF's reading; the default)
  always,            // every triangle primitive
  never,             // none: tangents stay zero
};

struct GltfOptions {
  GltfTangents tangents = GltfTangents::if_normal_mapped;
  bool textures = true;  // false: no image is read (the materials' textures stay empty), for the bounds or cameras only
};

struct GltfMaterial {
  std::string name;
  vec4 base_color_factor{1.0f};               // linear RGBA, multiplies the texture
  std::optional<Texture> base_color_texture;  // linear (decoded from sRGB)
  std::optional<Texture> normal_texture;      // data, OpenGL convention (+Y up)
  float normal_scale = 1.0f;                  // scales the decoded normal's x and y (glTF's normalTexture.scale)
  float metallic_factor = 1.0f;
  float roughness_factor = 1.0f;
  std::optional<Texture> metallic_roughness_texture;  // data: G roughness, B metallic
  std::optional<Texture> occlusion_texture;           // data: R
  float occlusion_strength = 1.0f;
  vec3 emissive_factor{0.0f};
  float emissive_strength = 1.0f;  // KHR_materials_emissive_strength: multiplies emissive_factor (finite, ≥ 0)
  bool unlit = false;              // KHR_materials_unlit: the base colour (factor × texture × COLOR_0), unlit
  std::optional<Texture> emissive_texture;  // linear (decoded from sRGB)
  std::string alpha_mode = "OPAQUE";        // OPAQUE, MASK or BLEND
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  // Each texture's KHR_texture_transform, in Glass's uv space (gltf_uv_transform); identity without.
  UvTransform base_color_transform{}, normal_transform{}, metallic_roughness_transform{}, occlusion_transform{},
      emissive_transform{};
  // Each texture's glTF sampler as Glass's (gltf_sampler): wrap S/T, mag, min and mip filters.
  SamplerState base_color_sampler{}, normal_sampler{}, metallic_roughness_sampler{}, occlusion_sampler{},
      emissive_sampler{};
  // Where each texture came from (a file path, or e.g. "image 0 (data URI)"), for messages.
  std::string base_color_source, normal_source, metallic_roughness_source, occlusion_source, emissive_source;
};

// A glTF sampler (its wrapS, wrapT, magFilter and minFilter codes) as Glass's SamplerState:
//   wrap 10497 REPEAT, 33648 MIRRORED_REPEAT, 33071 CLAMP_TO_EDGE;
//   mag 9728 NEAREST, 9729 LINEAR; undefined (−1): linear;
//   min 9728 NEAREST, 9729 LINEAR: level 0 only (no mipmapping, as GL reads them);
//       9984 NEAREST_MIPMAP_NEAREST, 9985 LINEAR_MIPMAP_NEAREST, 9986 NEAREST_MIPMAP_LINEAR,
//       9987 LINEAR_MIPMAP_LINEAR: that filter within a level, and between levels;
//       undefined (−1): trilinear (glTF leaves it to the viewer; every common one mipmaps).
// A texture without a sampler gets glTF's default: repeat, and the undefined filters above.
// A code glTF does not define throws glass::Error naming it and `where`.
SamplerState gltf_sampler(int wrap_s, int wrap_t, int mag_filter, int min_filter, const std::string& where);

struct GltfMesh {
  Mesh mesh;                        // world space, counter-clockwise front faces
  std::string name;                 // the glTF mesh's name ("" if none)
  int mesh_index = -1;              // into the file's meshes
  int primitive_index = -1;         // into that mesh's primitives
  int node = -1;                    // the node that placed it; −1 when there was no node
  int material = -1;                // into GltfModel::materials; −1 = glTF's default material
  bool has_normals = false;         // NORMAL was read (otherwise flat normals were computed)
  bool has_uvs = false;             // TEXCOORD_0 was read (otherwise uvs are 0)
  bool has_tangents = false;        // TANGENT was read and used
  bool has_colors = false;          // COLOR_0 was read (otherwise every vertex's colour is white)
  bool tangents_generated = false;  // generate_tangents(…, mikktspace) filled them
  bool mirrored = false;            // det of the node's world matrix < 0: winding and w flipped
};

// A camera the scene places (glTF "Cameras"): it looks down its node's −Z with +Y up, in world
// space here. Its numbers are checked as glTF defines them: a perspective camera's yfov (radians)
// and znear finite and > 0, aspectRatio (if given) finite and > 0, zfar (if given) finite and
// > znear; an orthographic one's xmag and ymag finite and not 0, znear finite and ≥ 0, zfar finite
// and > znear. A type that is neither is an error; each names the file and the camera.
struct GltfCamera {
  std::string name;                   // the camera's ("" if none)
  int index = -1;                     // into the file's cameras
  int node = -1;                      // the node that places it
  bool orthographic = false;
  float yfov = 0;                     // perspective: the vertical field of view, radians
  std::optional<float> aspect_ratio;  // perspective: width / height, if the file says
  float xmag = 0, ymag = 0;           // orthographic: half the view's width and height
  float znear = 0;
  std::optional<float> zfar;          // perspective without one: an infinite far plane
  vec3 eye{0}, forward{0, 0, -1}, up{0, 1, 0};  // world space, forward and up unit length
};

struct GltfModel {
  std::vector<GltfCamera> cameras;      // in the order the scene's walk meets their nodes (as meshes)
  std::vector<GltfMesh> meshes;         // never empty
  std::vector<GltfMaterial> materials;  // in file order
  std::vector<std::string> warnings;    // tinygltf's and the loader's, each naming the file
};

GltfModel load_gltf(const std::filesystem::path& path, const GltfOptions& options = {});

}  // namespace glass
