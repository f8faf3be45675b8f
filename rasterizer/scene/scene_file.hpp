// Scene files: JSON (nlohmann-json), documented in examples/scenes/README.md.
//
// Every error is a glass::Error naming the file, the line and column, and the key:
//   scene.json:12:5: objects[0].material: unknown key 'difuse' (did you mean 'diffuse'?)
// Unknown keys are errors, not ignored; so are wrong types, values out of range, missing
// required keys, and a JSON syntax error.
#pragma once

#include <filesystem>
#include <string>

#include "scene.hpp"

namespace glass {

// Reads and checks a scene file. Asset paths inside it (meshes, textures) are relative to
// its folder (scene.base_dir); they are loaded by render(), not here. A mesh file (.obj, .gltf,
// .glb, told by its extension) instead of a scene file gives model_scene(path).
Scene load_scene(const std::filesystem::path& path);

// The one-line way to look at an asset: the mesh file drawn with its own materials
// (SceneObject::file_materials), a perspective camera framing its bounds from the front, a little
// to the right and above (45° field of view, near and far around the bounds), and a default light:
// ambient 0.1 and one directional light from over the camera's left shoulder, of irradiance π for
// a glTF file (a white pbr surface facing it is 1) and 1 for an OBJ file (Blinn-Phong, whose
// diffuse · E · n·l is 1 there too). 800x600, 4 samples a pixel, a dark grey background; no
// outputs (glass render writes out/<name>.png). The file is read here once for its bounds, and
// again by render(). Throws glass::Error as load_obj or load_gltf do.
Scene model_scene(const std::filesystem::path& path);

// The same from text; `name` is used in messages and `base_dir` for relative paths.
Scene parse_scene(const std::string& text, const std::string& name = "<scene>",
                  const std::filesystem::path& base_dir = {});

}  // namespace glass
