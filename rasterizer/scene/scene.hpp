// A scene: what glass::render() draws, and what a scene file (scene_file.hpp) describes.
// Plain aggregates with defaults, so a course can also build one in C++:
//
//   glass::Scene scene;
//   scene.objects.push_back({.name = "ball", .mesh = glass::ShapeSphere{.segments = 64}});
//   scene.lights.points.push_back({.position = {2, 2, 2}});
//
// Relative file paths are relative to `base_dir` (a scene file's folder).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "../mesh.hpp"
#include "../geometry/tangents.hpp"
#include "../math.hpp"
#include "../pipeline/options.hpp"
#include "../pipeline/render_target.hpp"
#include "../shading/camera.hpp"
#include "../shading/lights.hpp"
#include "../shading/normal_map.hpp"
#include "../shading/reflectance.hpp"
#include "../texture/sampler.hpp"
#include "../texture/texture.hpp"
#include "../texture/uv_transform.hpp"

namespace glass {

// Procedural shapes (shapes.hpp), with make_*'s parameters and defaults.
struct ShapeCube { float half_extent = 1.0f; };
struct ShapeQuad {};
struct ShapeSphere { int segments = 32, rings = 16; float radius = 1.0f; };
struct ShapePlane { int nx = 1, nz = 1; float half_extent = 1.0f; };
struct ShapeTorus { float major = 1.0f, minor = 0.35f; int segments = 48, sides = 24; };
// A mesh file: .obj (load_obj) or .gltf/.glb (load_gltf); every mesh in it, drawn with the object's
// material, or with the file's own materials when the object says so (SceneObject::file_materials).
struct MeshFile { std::filesystem::path path{}; };

// A file name's extension in lower case (".glb" for DUCK.GLB): how Glass tells the kinds of file.
inline std::string lowercase_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext;
}
// .obj, .gltf or .glb, in any case: a mesh file.
inline bool is_mesh_file(const std::filesystem::path& path) {
  const std::string ext = lowercase_extension(path);
  return ext == ".obj" || ext == ".gltf" || ext == ".glb";
}

using MeshSource =
    std::variant<ShapeCube, ShapeQuad, ShapeSphere, ShapePlane, ShapeTorus, MeshFile, std::shared_ptr<const Mesh>>;

// Which shading model a material uses (the lecture's four, plus none):
enum class ShadingModel {
  unlit,          // the diffuse colour (times the base-colour texture): no lighting at all
  flat,           // lit per fragment with the triangle's first vertex's position and normal
  gouraud,        // lit at the vertices, the light interpolated
  phong,          // normal interpolated, lit per fragment
  normal_mapped,  // Phong with the normal from a normal (or height) map in tangent space
  pbr,            // glTF's metallic-roughness BRDF (shading/pbr.hpp), per fragment; a normal map optional
};

// What a pbr material's alpha (opacity × the base-colour texel's alpha) does, as glTF's alphaMode:
enum class AlphaMode {
  opaque,  // ignored: every fragment is drawn, alpha 1
  mask,    // a fragment whose alpha is below alpha_cutoff is discarded; the others are opaque
  blend,   // Glass has no blending yet: drawn as opaque, and render() warns (RenderResult::warnings)
};

// A texture a material uses: a file (loaded sRGB for colour, linear for data), or one in memory.
struct TextureSlot {
  std::filesystem::path path{};
  std::shared_ptr<const Texture> texture{};  // used instead of `path` when set
  SamplerState sampler{};
  std::string origin{};  // who names it, for messages (a file's material: "model.obj: material 'stone', map_Kd")
  UvTransform transform{};  // applied by shading pbr (a glTF file's KHR_texture_transform); elsewhere warned about
};

struct MaterialDesc {
  ShadingModel shading = ShadingModel::phong;
  Material material{};                      // diffuse (pbr: the base colour), specular, shininess; specular_model none: no specular
  std::optional<TextureSlot> base_color{};  // multiplies the diffuse colour (loaded sRGB)
  std::optional<TextureSlot> normal_map{};  // tangent-space normals (requires shading normal_mapped or pbr)
  NormalMapConvention normal_map_convention = NormalMapConvention::opengl;
  std::optional<TextureSlot> height_map{};  // bump map: converted once to a normal map (height_to_normal_map)
  float height_strength = 1.0f;           // height_to_normal_map's strength
  TangentMethod tangents = TangentMethod::lecture;  // when the mesh has none and the material needs them
  Cull cull = Cull::none;
  // The rest is glTF's metallic-roughness material, read by shading pbr only (render() refuses its
  // textures on another model). Factors are multiplied by their textures' texels.
  float metallic = 1.0f, roughness = 1.0f;           // glTF's defaults: a rough metal
  std::optional<TextureSlot> metallic_roughness{};   // data: G scales roughness, B metallic
  std::optional<TextureSlot> occlusion{};            // data: R, on the ambient term only
  float occlusion_strength = 1.0f;                   // occlusion = 1 + strength · (R − 1)
  vec3 emissive{0, 0, 0};                            // linear, added as it is
  std::optional<TextureSlot> emissive_map{};         // sRGB, multiplies emissive
  float normal_scale = 1.0f;                         // the decoded normal's x and y times this, renormalised
  float opacity = 1.0f;                              // the base colour's alpha (glTF baseColorFactor.a, OBJ d)
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;                         // AlphaMode::mask's threshold
};

// Model transform: matrix, when set; otherwise T · Rz · Ry · Rx · S (rotations in degrees,
// about the object's own axes: x first, then y, then z).
struct Transform {
  vec3 translate{0, 0, 0};
  vec3 rotate_degrees{0, 0, 0};
  vec3 scale{1, 1, 1};
  std::optional<mat4> matrix{};
  mat4 to_matrix() const {
    if (matrix) return *matrix;
    mat4 m = glm::translate(mat4(1), translate);
    m = glm::rotate(m, glm::radians(rotate_degrees.z), vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotate_degrees.y), vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotate_degrees.x), vec3(1, 0, 0));
    return glm::scale(m, scale);
  }
};

struct SceneObject {
  std::string name{};
  MeshSource mesh = ShapeCube{};
  Transform transform{};
  MaterialDesc material{};
  // A mesh file's own materials, one per glTF primitive or OBJ material group (file_materials.hpp tells
  // how each is read), instead of `material`. A scene file sets it for a mesh file that gives no
  // material, or "material": "from_file". Then `material_overrides` names the keys of `material`
  // (scene-file spellings, e.g. "shading", "roughness", "cull") that replace the file's, key by key.
  bool file_materials = false;
  std::vector<std::string> material_overrides{};
};

// What an image shows: the shaded colour, or one of the debug views.
enum class View {
  color,         // the scene as lit
  depth,         // window depth, near white to far black (on the range of depths present)
  normals,       // world-space shading normal, n·0.5 + 0.5
  tangents,      // world-space tangent T, t·0.5 + 0.5 (black without tangents)
  bitangents,    // world-space bitangent B
  handedness,    // tangent w: +1 green, −1 red, no tangent black
  uvs,           // (u, v, 0), wrapped into [0, 1)
  mip_level,     // the base-colour (else normal-map) texture's level of detail, a colour per level
  overdraw,      // fragments per pixel (all generated, before the depth test), a heat ramp
  triangle_ids,  // a colour per triangle (hashed from draw and primitive index)
  wireframe,     // the colour image with triangle edges drawn over it
  quads,         // 2x2-quad lanes shaded per pixel, covered and helper, before the depth test, a heat ramp
};

struct RenderSettings {
  int width = 640, height = 480;
  int samples = 1;  // supersampling: 1, 4, 16 or 64 samples per pixel on a regular grid, box-filtered
  int threads = 0;  // 0: the machine's cores
  vec4 background{0, 0, 0, 1};  // linear RGBA
  bool depth_test = true;       // false: no depth buffer is allocated, triangles draw in order
  // The target's colour (render_target.hpp): linear floats, or 8-bit sRGB as a window's buffer
  // (each write encoded once; samples resolved in linear, then encoded; RenderResult::srgb8).
  // The debug views other than wireframe draw into floats either way (they read their values back).
  ColorFormat color_format = ColorFormat::rgba32f;
};

struct SceneOutput {
  std::filesystem::path path{};  // .png, .exr, ...: relative to the working directory
  View view = View::color;
};

struct Scene {
  Camera camera{};
  Lights lights{};
  std::vector<SceneObject> objects{};
  RenderSettings settings{};
  std::vector<SceneOutput> outputs{};
  std::filesystem::path base_dir{};  // relative asset paths start here (a scene file's folder)
  std::string source_name{};         // where the scene came from, for messages ("scene.json")
};

// The name of a view as scene files and the command line spell it ("triangle_ids"), and back.
// parse_view throws glass::Error listing the names.
const char* view_name(View view);
View parse_view(const std::string& name);
const char* view_description(View view);  // one line, as `glass views` prints it
const char* shading_model_name(ShadingModel model);

}  // namespace glass

namespace glass {
// The built-in showcase (what `glass render` with no scene file draws): every shading
// model side by side, textures made in code, so it needs no file.
Scene showcase_scene();
}  // namespace glass
