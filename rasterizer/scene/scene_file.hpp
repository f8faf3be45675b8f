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
// its folder (scene.base_dir); they are loaded by render(), not here.
Scene load_scene(const std::filesystem::path& path);

// The same from text; `name` is used in messages and `base_dir` for relative paths.
Scene parse_scene(const std::string& text, const std::string& name = "<scene>",
                  const std::filesystem::path& base_dir = {});

}  // namespace glass
