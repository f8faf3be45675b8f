// fuzz_gltf: load_gltf on a .gltf or .glb file made of the input's bytes (see fuzz_targets.hpp).
#include <cstring>

#include <error.hpp>
#include <geometry/gltf.hpp>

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
  return 0;
}

}  // namespace glass::fuzz
