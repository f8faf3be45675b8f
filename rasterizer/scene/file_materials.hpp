// Mesh files drawn as their authors made them: each mesh of an OBJ or glTF file with the material
// the file gives it (SceneObject::file_materials), read as follows.
//
// glTF 2.0 (one material per primitive; load_gltf reads them): shading pbr, the metallic-roughness
// model of shading/pbr.hpp.
//   baseColorFactor            material.diffuse (rgb) and opacity (a); specular 0
//   baseColorTexture           base_color (sRGB, decoded by load_gltf), with its sampler
//   metallicFactor, roughnessFactor, metallicRoughnessTexture   metallic, roughness, metallic_roughness
//   normalTexture, its scale   normal_map, normal_scale (tangents: the file's, else MikkTSpace, as glTF says)
//   occlusionTexture, strength occlusion, occlusion_strength (the ambient term only)
//   emissiveFactor, emissiveTexture   emissive, emissive_map (sRGB); KHR_materials_emissive_strength
//                              multiplies emissive
//   KHR_materials_unlit        shading unlit: the base colour factor × its texture (× COLOR_0); the
//                              pbr textures dropped; a MASK is drawn without its mask, with a warning
//   a primitive's COLOR_0      the mesh's MeshVertex::color, multiplying the base colour (pbr: its alpha
//                              too) in the vertex_color variants of pbr, unlit and phong (render.hpp)
//   alphaMode, alphaCutoff     alpha_mode, alpha_cutoff; BLEND is drawn opaque, with a warning
//   doubleSided                cull none (back faces lit with the normal reversed), else cull back
//   no material                glTF's default: white, metallic 1, roughness 1, single-sided
// Samplers: gltf_sampler (gltf.hpp). KHR_texture_transform: each texture's UvTransform
// (TextureSlot::transform), applied by the pbr shader (a Blinn-Phong override draws it
// untransformed, with a warning). TEXCOORD_1 is not read (warned): TEXCOORD_0 is used.
//
// OBJ/MTL (one material per `usemtl` group; load_obj reads them): Blinn-Phong.
//   Kd, Ks, Ns                 material.diffuse, specular, shininess, as written (no sRGB conversion)
//   map_Kd                     base_color (sRGB)
//   norm                       normal_map (OpenGL convention, MikkTSpace tangents), shading normal_mapped
//   map_Bump / bump            height_map (a height map, strength 1), shading normal_mapped, if no norm
//   d (Tr)                     below 1: drawn opaque, with a warning (Glass has no blending yet)
//   no usemtl                  MaterialDesc's defaults (grey Phong)
// OBJ has no samplers: its textures repeat and are filtered trilinearly (glTF's default).
// Its texture files are loaded by render(); one that is missing or broken is an error naming the
// OBJ file, the material and the key.
//
// The scene's `material` may override the file's key by key (SceneObject::material_overrides, the
// scene file's spellings). After the overrides, what the final shading cannot use is dropped: pbr's
// own textures under another model, the normal and height maps under a model that is not
// normal_mapped or pbr; normal_mapped on a mesh the file gives no map is drawn phong (as glass
// render --shading normal_mapped treats an object without a map).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "../geometry/gltf.hpp"
#include "../mesh.hpp"
#include "../geometry/obj.hpp"
#include "scene.hpp"

namespace glass {

// A material's keys as scene files spell them, in the schema's order.
std::span<const char* const> material_keys();

// `to` with the fields named by `keys` (material_keys() spellings) taken from `from`. Throws
// glass::Error, starting with `who`, for a key that is not a material key.
void override_material(MaterialDesc& to, const MaterialDesc& from, const std::vector<std::string>& keys,
                       const std::string& who);

// The file's materials as MaterialDescs (above). Each texture slot's origin names the file, the
// material and the key. `warnings` receives what is drawn otherwise than the file says.
MaterialDesc material_from_gltf(GltfMaterial&& material, int index, const std::filesystem::path& file,
                                std::vector<std::string>& warnings);
MaterialDesc gltf_default_material();
MaterialDesc material_from_obj(const ObjMaterial& material, const std::filesystem::path& file,
                               std::vector<std::string>& warnings);

// One mesh of a mesh file, and its material from the file when asked for.
struct FileMesh {
  std::shared_ptr<const Mesh> mesh;
  std::optional<MaterialDesc> material{};
  std::string material_name{};  // "material 2 'Skin'" (glTF), "'Skin'" (OBJ), "no material"
};

// Every mesh of an .obj, .gltf or .glb file (load_obj, load_gltf), with its material from the
// file when `with_materials` (glTF's tangents then generated where a normal texture needs them).
// The loaders' warnings go into `warnings`. Throws glass::Error for a file that is not one of them.
std::vector<FileMesh> load_mesh_file(const std::filesystem::path& path, bool with_materials,
                                     std::vector<std::string>& warnings);

}  // namespace glass
