// fuzz_obj: load_obj on an OBJ (and MTL) file made of the input's bytes (see fuzz_targets.hpp).
#include <algorithm>
#include <cstring>

#include <error.hpp>
#include <geometry/obj.hpp>

#include "fuzz_util.hpp"

namespace glass::fuzz {

int fuzz_obj(const std::uint8_t* data, std::size_t size) {
  static const ScratchDir dir("obj");
  const std::filesystem::path obj = dir.path() / "in.obj", mtl = dir.path() / "m.mtl";
  const std::uint8_t* nul = std::find(data, data + size, std::uint8_t{0});
  write_file(obj, data, std::size_t(nul - data));
  std::error_code ec;
  std::filesystem::remove(mtl, ec);  // the previous input's MTL must not leak into this one
  if (nul != data + size) write_file(mtl, nul + 1, std::size_t(data + size - nul - 1));

  ObjModel model;
  try {
    model = load_obj(obj);
  } catch (const Error&) {
    return 0;  // refused, with a message: allowed
  }
  check(!model.meshes.empty(), "load_obj returned no meshes");
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    const ObjMesh& part = model.meshes[i];
    const std::string who = cat("obj mesh ", std::to_string(i));
    if (part.material < -1 || part.material >= int(model.materials.size()))
      check(false,
            cat(who, " has material ", std::to_string(part.material), " of ", std::to_string(model.materials.size())));
    if (i > 0 && part.material <= model.meshes[i - 1].material)
      check(false, cat(who, ": meshes not in ascending material order"));
    check_mesh(part.mesh, who);
  }
  return 0;
}

}  // namespace glass::fuzz
