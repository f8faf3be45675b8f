// fuzz_gltf: load_gltf on a .gltf or .glb file made of the input's bytes (see fuzz_targets.hpp),
// then, for a file it loads, a 16x16 render of it with its own materials (file_materials.hpp:
// every factor, texture, sampler, alpha mode and side the fuzzer makes reaches the pbr variants),
// whose every pixel must be finite.
#include <cmath>
#include <cstring>
#include <optional>

#include <error.hpp>
#include <geometry/gltf.hpp>
#include <scene/render.hpp>
#include <scene/scene_file.hpp>
#include <scene/settings.hpp>

#include "fuzz_util.hpp"

namespace glass::fuzz {

int fuzz_gltf(const std::uint8_t* data, std::size_t size) {
  static const ScratchDir dir("gltf");
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::filesystem::path file = dir.path() / (binary ? "in.glb" : "in.gltf");
  write_file(file, data, size);

  // Both tangent policies: the default (MikkTSpace only under a normal texture) and always,
  // so tangent generation sees every primitive the fuzzer makes.
  for (const GltfTangents tangents : {GltfTangents::if_normal_mapped, GltfTangents::always}) {
    GltfModel model;
    try {
      model = load_gltf(file, GltfOptions{.tangents = tangents});
    } catch (const Error&) {
      return 0;  // refused, with a message: allowed
    }
    check(!model.meshes.empty(), "load_gltf returned no meshes");
    for (std::size_t i = 0; i < model.meshes.size(); ++i) {
      const GltfMesh& part = model.meshes[i];
      const std::string who = cat("gltf mesh ", std::to_string(i));
      if (part.material < -1 || part.material >= int(model.materials.size()))
        check(false, cat(who, " has material ", std::to_string(part.material), " of ",
                         std::to_string(model.materials.size())));
      check_mesh(part.mesh, who);
    }
  }

  // model_scene: the file's first camera (or the framing) must be a camera render() accepts;
  // a file whose camera or bounds cannot give one is refused by model_scene itself, naming it.
  std::optional<Scene> framed;
  try {
    framed = model_scene(file);
  } catch (const Error&) {
  }
  if (framed) {
    try {
      check_camera(framed->camera, "model_scene's camera");
    } catch (const Error& e) {
      check(false, cat("model_scene made a camera render() refuses: ", e.what()));
    }
    check(framed->settings.width >= 1 && framed->settings.height >= 1, "model_scene made an empty image");
  }

  Scene scene;
  scene.camera.eye = {0.5f, 0.5f, 3}, scene.camera.target = {0.5f, 0.5f, 0};
  scene.lights.ambient = vec3(0.1f);
  scene.lights.points.push_back({.position = {1, 2, 3}, .color = vec3(3)});
  scene.lights.directionals.push_back({.direction = {-1, -1, -1}, .color = vec3(1)});
  scene.objects.push_back({.name = "fuzzed", .mesh = MeshFile{file}, .transform = {}, .material = {},
                           .file_materials = true, .material_overrides = {}});
  scene.settings.width = scene.settings.height = 16, scene.settings.threads = 1;
  RenderResult r;
  try {
    r = render(scene);
  } catch (const Error&) {
    return 0;  // a texture a material names that cannot be read, say: refused with a message
  }
  for (const vec4& p : r.image.pixels)
    check(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a),
          "a render with the file's materials has a non-finite pixel");
  return 0;
}

}  // namespace glass::fuzz
