#include "file_materials.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

#include "../error.hpp"
#include "scene_file.hpp"
#include "settings.hpp"

namespace glass {
namespace {

using detail::in_quotes;

// One key: its scene-file spelling and how it copies its field.
struct MaterialKey {
  const char* name;
  void (*copy)(MaterialDesc& to, const MaterialDesc& from);
};

#define GLASS_KEY(key, field) {key, [](MaterialDesc& to, const MaterialDesc& from) { to.field = from.field; }}
constexpr std::array<MaterialKey, 23> kKeys{{
    GLASS_KEY("shading", shading),
    GLASS_KEY("diffuse", material.diffuse),
    GLASS_KEY("specular", material.specular),
    GLASS_KEY("shininess", material.shininess),
    GLASS_KEY("specular_model", material.specular_model),
    GLASS_KEY("base_color", base_color),
    GLASS_KEY("normal_map", normal_map),
    GLASS_KEY("normal_map_convention", normal_map_convention),
    GLASS_KEY("height_map", height_map),
    GLASS_KEY("height_strength", height_strength),
    GLASS_KEY("tangents", tangents),
    GLASS_KEY("cull", cull),
    GLASS_KEY("metallic", metallic),
    GLASS_KEY("roughness", roughness),
    GLASS_KEY("metallic_roughness", metallic_roughness),
    GLASS_KEY("occlusion", occlusion),
    GLASS_KEY("occlusion_strength", occlusion_strength),
    GLASS_KEY("emissive", emissive),
    GLASS_KEY("emissive_map", emissive_map),
    GLASS_KEY("normal_scale", normal_scale),
    GLASS_KEY("opacity", opacity),
    GLASS_KEY("alpha_mode", alpha_mode),
    GLASS_KEY("alpha_cutoff", alpha_cutoff),
}};
#undef GLASS_KEY

constexpr std::array<const char*, kKeys.size()> key_names() {
  std::array<const char*, kKeys.size()> names{};
  for (std::size_t i = 0; i < kKeys.size(); ++i) names[i] = kKeys[i].name;
  return names;
}
constexpr std::array<const char*, kKeys.size()> kKeyNames = key_names();

// What the final shading cannot use, dropped (file_materials.hpp).
void drop_unusable(MaterialDesc& m) {
  if (m.shading != ShadingModel::pbr) m.metallic_roughness.reset(), m.occlusion.reset(), m.emissive_map.reset();
  if (m.shading != ShadingModel::pbr && m.shading != ShadingModel::normal_mapped) m.normal_map.reset(), m.height_map.reset();
  if (m.normal_map) m.height_map.reset();
  if (m.shading == ShadingModel::normal_mapped && !m.normal_map && !m.height_map) m.shading = ShadingModel::phong;
}

std::string material_name(int index, const std::string& name) {
  char number[32];  // snprintf: GCC 12's -Wrestrict misfires on "..." + std::to_string
  std::snprintf(number, sizeof number, "material %d", index);
  std::string s = number;
  if (!name.empty()) s.append(" ").append(in_quotes(name));
  return s;
}

// A texture the loader already read, shared by the slot.
std::optional<TextureSlot> slot(std::optional<Texture>& t, const SamplerState& sampler, const UvTransform& transform,
                                std::string origin) {
  if (!t) return std::nullopt;
  return TextureSlot{.path = {}, .texture = std::make_shared<const Texture>(std::move(*t)), .sampler = sampler,
                     .origin = std::move(origin), .transform = transform};
}

}  // namespace

std::span<const char* const> material_keys() { return kKeyNames; }

void override_material(MaterialDesc& to, const MaterialDesc& from, const std::vector<std::string>& keys,
                       const std::string& who) {
  for (const std::string& key : keys) {
    const auto it = std::find_if(kKeys.begin(), kKeys.end(), [&](const MaterialKey& k) { return key == k.name; });
    if (it == kKeys.end()) throw Error(who + ": material_overrides names " + in_quotes(key) + ", which is not a material key");
    it->copy(to, from);
  }
  drop_unusable(to);
}

MaterialDesc gltf_default_material() {
  MaterialDesc m;
  m.shading = ShadingModel::pbr;
  m.material = Material{.diffuse = vec3(1), .specular = vec3(0), .shininess = 32, .specular_model = Specular::none};
  m.cull = Cull::back;
  m.tangents = TangentMethod::mikktspace;
  return m;
}

MaterialDesc material_from_gltf(GltfMaterial&& g, int index, const std::filesystem::path& file,
                                std::vector<std::string>& warnings) {
  const std::string who = file.string() + ": " + material_name(index, g.name);
  MaterialDesc m = gltf_default_material();
  m.material.diffuse = vec3(g.base_color_factor);
  m.opacity = g.base_color_factor.a;
  m.metallic = g.metallic_factor, m.roughness = g.roughness_factor;
  m.emissive = g.emissive_factor * g.emissive_strength;  // KHR_materials_emissive_strength
  m.normal_scale = g.normal_scale;
  m.occlusion_strength = g.occlusion_strength;
  m.alpha_cutoff = g.alpha_cutoff;
  m.cull = g.double_sided ? Cull::none : Cull::back;
  if (g.alpha_mode == "MASK") {
    m.alpha_mode = AlphaMode::mask;
  } else if (g.alpha_mode == "BLEND") {
    m.alpha_mode = AlphaMode::blend;
    warnings.push_back(who + " is alphaMode BLEND: drawn opaque (Glass has no blending yet)");
  }
  m.base_color = slot(g.base_color_texture, g.base_color_sampler, g.base_color_transform, who + ", baseColorTexture");
  m.normal_map = slot(g.normal_texture, g.normal_sampler, g.normal_transform, who + ", normalTexture");
  m.metallic_roughness = slot(g.metallic_roughness_texture, g.metallic_roughness_sampler, g.metallic_roughness_transform,
                              who + ", metallicRoughnessTexture");
  m.occlusion = slot(g.occlusion_texture, g.occlusion_sampler, g.occlusion_transform, who + ", occlusionTexture");
  m.emissive_map = slot(g.emissive_texture, g.emissive_sampler, g.emissive_transform, who + ", emissiveTexture");
  if (g.unlit) {  // KHR_materials_unlit: Glass's unlit model, the base colour and its texture only
    m.shading = ShadingModel::unlit;
    if (m.alpha_mode == AlphaMode::mask)
      warnings.push_back(who + " is KHR_materials_unlit with alphaMode MASK: drawn without the mask (Glass's unlit "
                               "model draws every fragment)");
    drop_unusable(m);
  }
  return m;
}

MaterialDesc material_from_obj(const ObjMaterial& o, const std::filesystem::path& file,
                               std::vector<std::string>& warnings) {
  const std::string who = file.string() + ": material " + in_quotes(o.name);
  MaterialDesc m;
  m.shading = ShadingModel::phong;
  m.material = Material{.diffuse = o.diffuse, .specular = o.specular, .shininess = o.shininess,
                        .specular_model = Specular::blinn_phong};
  m.tangents = TangentMethod::mikktspace;
  const SamplerState trilinear{.mag_filter = Filter::linear, .min_filter = Filter::linear, .mip_filter = MipFilter::linear};
  const auto texture = [&](const std::filesystem::path& p, const char* key) {
    return TextureSlot{.path = p, .texture = {}, .sampler = trilinear, .origin = who + ", " + key};
  };
  if (!o.diffuse_map.empty()) m.base_color = texture(o.diffuse_map, "map_Kd");
  if (!o.normal_map.empty()) {
    m.shading = ShadingModel::normal_mapped;
    m.normal_map = texture(o.normal_map, "norm");
    if (!o.bump_map.empty()) warnings.push_back(who + " has both norm and map_Bump: the normal map is used");
  } else if (!o.bump_map.empty()) {
    m.shading = ShadingModel::normal_mapped;
    m.height_map = texture(o.bump_map, "map_Bump");
  }
  if (o.dissolve < 1.0f) {
    char d[32];
    std::snprintf(d, sizeof d, "%g", double(o.dissolve));
    warnings.push_back(who + " has d " + d + ": drawn opaque (Glass has no blending yet)");
  }
  return m;
}

std::vector<FileMesh> load_mesh_file(const std::filesystem::path& path, bool with_materials,
                                     std::vector<std::string>& warnings) {
  const std::string ext = lowercase_extension(path);
  std::vector<FileMesh> out;
  const auto add_warnings = [&](std::vector<std::string>& w) {
    for (std::string& line : w)
      if (std::find(warnings.begin(), warnings.end(), line) == warnings.end()) warnings.push_back(std::move(line));
  };
  if (ext == ".obj") {
    ObjModel model = load_obj(path);
    std::vector<std::string> w = std::move(model.warnings);
    std::vector<MaterialDesc> materials;
    if (with_materials)
      for (const ObjMaterial& m : model.materials) materials.push_back(material_from_obj(m, path, w));
    for (ObjMesh& m : model.meshes) {
      FileMesh f{std::make_shared<const Mesh>(std::move(m.mesh))};
      if (with_materials) f.material = m.material >= 0 ? materials[std::size_t(m.material)] : MaterialDesc{};
      f.material_name = m.material >= 0 ? in_quotes(model.materials[std::size_t(m.material)].name) : "no material";
      out.push_back(std::move(f));
    }
    add_warnings(w);
  } else if (ext == ".gltf" || ext == ".glb") {
    // Without the file's materials, no MikkTSpace here: render() generates tangents only for
    // materials that use them.
    GltfModel model =
        load_gltf(path, {.tangents = with_materials ? GltfTangents::if_normal_mapped : GltfTangents::never});
    std::vector<std::string> w = std::move(model.warnings);
    std::vector<MaterialDesc> materials;
    std::vector<std::string> names;
    for (const GltfMaterial& m : model.materials) names.push_back(m.name);
    if (with_materials)
      for (std::size_t i = 0; i < model.materials.size(); ++i)
        materials.push_back(material_from_gltf(std::move(model.materials[i]), int(i), path, w));
    for (GltfMesh& m : model.meshes) {
      FileMesh f{std::make_shared<const Mesh>(std::move(m.mesh))};
      if (with_materials) f.material = m.material >= 0 ? materials[std::size_t(m.material)] : gltf_default_material();
      f.material_name = m.material >= 0 ? material_name(m.material, names[std::size_t(m.material)]) : "no material";
      out.push_back(std::move(f));
    }
    add_warnings(w);
  } else {
    throw Error(in_quotes(path.string()) + " is neither .obj nor .gltf/.glb");
  }
  return out;
}

namespace {

// The bounding sphere model_scene frames: the centre of the bounds, the radius the farthest vertex's distance.
struct Bounds {
  vec3 centre{0};
  float radius = 0;
};

template <class Meshes, class MeshOf>
Bounds bounds_of(const Meshes& meshes, MeshOf&& mesh_of) {
  vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (const auto& m : meshes)
    for (const MeshVertex& v : mesh_of(m).vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
  Bounds b;
  b.centre = lo * 0.5f + hi * 0.5f;  // halves first: lo + hi overflows for vertices beyond ±1.7e38
  for (const auto& m : meshes)
    for (const MeshVertex& v : mesh_of(m).vertices) b.radius = std::max(b.radius, glm::length(v.position - b.centre));
  b.radius = std::max(b.radius, 1e-6f);
  return b;
}

// A model is framed only if its every vertex lies within the coordinates a camera may have
// (settings.hpp's kMaxCoordinate): beyond that the eye's distance and the far plane overflow.
void check_framable(const Bounds& b, const std::filesystem::path& path) {
  const bool finite = std::isfinite(b.centre.x) && std::isfinite(b.centre.y) && std::isfinite(b.centre.z) &&
                      std::isfinite(b.radius);
  if (!finite || glm::length(b.centre) + b.radius > kMaxCoordinate)
    throw Error(path.string() + ": its vertices reach " + number_text(glm::length(b.centre) + b.radius) +
                " from the origin; Glass frames a model only within " + number_text(kMaxCoordinate) +
                " (scale it down, or place a camera in a scene file)");
}

std::string camera_list(const std::vector<GltfCamera>& cameras) {
  std::string s;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    if (i) s.append(", ");
    s.append(std::to_string(i));
    if (!cameras[i].name.empty()) s.append(" ").append(in_quotes(cameras[i].name));
  }
  return s;
}

}  // namespace

Scene model_scene(const std::filesystem::path& path, const ModelSceneOptions& options) {
  const std::string ext = lowercase_extension(path);
  // The bounds, and a glTF file's cameras: its geometry only, no texture decoded (render() reads the file again).
  Bounds bounds;
  std::vector<GltfCamera> cameras;
  if (ext == ".gltf" || ext == ".glb") {
    GltfModel model = load_gltf(path, {.tangents = GltfTangents::never, .textures = false});
    bounds = bounds_of(model.meshes, [](const GltfMesh& m) -> const Mesh& { return m.mesh; });
    cameras = std::move(model.cameras);
  } else {
    std::vector<std::string> warnings;
    const std::vector<FileMesh> meshes = load_mesh_file(path, false, warnings);
    bounds = bounds_of(meshes, [](const FileMesh& f) -> const Mesh& { return *f.mesh; });
  }
  if (cameras.empty()) check_framable(bounds, path);
  if (options.camera && (*options.camera < 0 || std::size_t(*options.camera) >= cameras.size()))
    throw Error(path.string() + ": camera " + std::to_string(*options.camera) + " does not exist: the scene places " +
                std::to_string(cameras.size()) + " camera" + (cameras.size() == 1 ? "" : "s") +
                (cameras.empty() ? "" : " (" + camera_list(cameras) + ")"));
  Scene s;
  s.source_name = path.string();
  s.settings.width = 800, s.settings.height = 600, s.settings.samples = 4;
  s.settings.background = vec4(0.05f, 0.05f, 0.05f, 1.0f);
  const vec3 centre = bounds.centre;
  const float radius = bounds.radius;
  if (!cameras.empty()) {  // the file's own: the first the scene places, or the one asked for
    const GltfCamera& c = cameras[std::size_t(options.camera.value_or(0))];
    s.camera.eye = c.eye;
    // A step down −Z long enough not to round away at the eye's distance from the origin.
    s.camera.target = c.eye + c.forward * std::max(1.0f, glm::length(c.eye));
    s.camera.up = c.up;
    s.camera.near = c.znear;
    const float aspect = c.orthographic ? std::abs(c.xmag / c.ymag) : c.aspect_ratio.value_or(800.0f / 600.0f);
    // No zfar (an infinite projection): far enough for the whole bounding sphere.
    s.camera.far = c.zfar.value_or(std::max((glm::length(centre - c.eye) + radius) * 1.01f, c.znear * 2));
    if (c.orthographic) {
      s.camera.orthographic = true;
      s.camera.ortho_height = 2 * std::abs(c.ymag);
    } else {
      s.camera.fov_y_degrees = glm::degrees(c.yfov);
    }
    s.settings.width = int(std::clamp(std::lround(600.0f * aspect), 1L, 8192L));
  } else {
    // The bounding sphere fitted to the narrower field of view (the vertical one at 800x600): it
    // touches the frame's top and bottom, from the front, a little to the right and above.
    const float fov = 45.0f;
    const float half_y = glm::radians(fov) * 0.5f;
    const float half_x = std::atan(std::tan(half_y) * float(s.settings.width) / float(s.settings.height));
    const float distance = radius / std::sin(std::min(half_y, half_x));
    const vec3 toward_eye = glm::normalize(vec3(0.35f, 0.3f, 1.0f));
    s.camera.eye = centre + toward_eye * distance;
    s.camera.target = centre;
    s.camera.fov_y_degrees = fov;
    s.camera.near = std::max(distance - radius * 1.5f, distance * 1e-3f);
    s.camera.far = distance + radius * 1.5f;
  }
  // The file's camera is within glTF's ranges (gltf.cpp), but a node far out or a squashing
  // transform can still leave it one Glass cannot draw with: refused here, naming the camera.
  check_camera(s.camera, path.string() + (cameras.empty() ? ": the camera framing the model"
                                                          : ": camera " + std::to_string(options.camera.value_or(0))));
  // From over the camera's left shoulder: up and to the left of the eye, towards the centre.
  const vec3 forward = glm::normalize(s.camera.target - s.camera.eye);
  const vec3 up = glm::normalize(s.camera.up);
  const vec3 right = glm::normalize(glm::cross(forward, up));
  const float distance = std::max(glm::length(centre - s.camera.eye), radius);
  const vec3 light_at = s.camera.eye + (up - right * 0.6f) * distance;
  const float irradiance = ext == ".obj" ? 1.0f : 3.14159265f;
  s.lights.ambient = vec3(0.1f);
  s.lights.directionals.push_back({.direction = glm::normalize(centre - light_at), .color = vec3(irradiance)});
  s.objects.push_back(SceneObject{.name = path.filename().string(),
                                  .mesh = MeshFile{path},
                                  .transform = {},
                                  .material = {},
                                  .file_materials = true,
                                  .material_overrides = {}});
  return s;
}

}  // namespace glass
